//! `bslip continue`: one-parameter continuation of a fixed point
//! (`model::studies::continuation`) from the most stable one (or from
//! `--dx/--y`) in α0, k or Es to `--to`: the branch point by point, and
//! every change it meets, in words and numbers; as a table, CSV or JSON.

use crate::failure::Failure;
use crate::output::branch::{points, PointJson};
use crate::output::fixed_points::{header, symmetry};
use crate::output::numbers::{fixed, imaginary, signed};
use crate::runners::branch::follow;
use crate::usage::allowed::{DX_ALLOWED, TO_ALLOWED, Y_ALLOWED};
use crate::usage::flags::ParamArgs;
use crate::usage::parse::{named, number, positive};
use bslip::format::Compact;
use bslip::model::maps::gait::Gait;
use bslip::model::maps::linalg::Complex;
use bslip::model::maps::param::Param;
use bslip::model::plant::params::Params;
use bslip::model::studies::continuation::{
    sentence, Branch, BranchStop, Change, ChangeKind, Orbit, Period,
};
use bslip::model::studies::report::ParamsReport;
use clap::Args;
use serde::Serialize;
use std::fmt::Write as _;

/// Arguments of `bslip continue`.
#[derive(Args, Debug, Clone, Copy)]
pub struct ContinueArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    /// The parameter to vary: alpha (deg), k (N/m) or energy (J).
    #[arg(long, value_parser = named(Param::ALL, Param::as_str))]
    pub vary: Param,
    /// The value to continue to (deg, N/m or J: the varied parameter's unit).
    #[arg(long, value_name = "VALUE", allow_hyphen_values = true, value_parser = number(TO_ALLOWED))]
    pub to: f64,
    /// Walking (apex in single support) or running (apex in flight).
    #[arg(long, default_value_t = Gait::Walking, value_parser = named(Gait::BOTH, Gait::as_str))]
    pub gait: Gait,
    /// Start near this Δx (m) instead of the most stable fixed point (walking; with --y).
    #[arg(long, value_name = "M", allow_hyphen_values = true, requires = "y", value_parser = number(DX_ALLOWED))]
    pub dx: Option<f64>,
    /// Start near this apex height y (m) instead of the most stable fixed point.
    #[arg(long, value_name = "M", allow_hyphen_values = true, value_parser = positive(Y_ALLOWED))]
    pub y: Option<f64>,
    /// CSV output: one row per branch point, then one per change.
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
}

/// A change as printed: its kind's code, the numbers and the sentence.
#[derive(Serialize)]
pub struct ChangeJson<'a> {
    pub kind: &'static str,
    pub value: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dx: Option<f64>,
    pub y: f64,
    pub eigenvalues: &'a [Complex],
    pub sentence: String,
    pub max_abs_eigenvalue: f64,
    pub stable_before: bool,
    pub stable_after: bool,
    /// +1: the parameter grew as the branch came to the change, −1: it fell.
    pub direction: f64,
    /// Neimark–Sacker: the turn per step (deg).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub angle_deg: Option<f64>,
    /// A branch end: the failure of the step past it (`took_off`, …,
    /// `not_smooth`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cause: Option<&'static str>,
    pub symmetric: bool,
    /// The change's typed values in full.
    pub detail: &'a Change,
}

impl<'a> ChangeJson<'a> {
    pub fn of(c: &'a Change) -> ChangeJson<'a> {
        ChangeJson {
            kind: c.kind.code(),
            value: c.value,
            dx: c.dx,
            y: c.y,
            eigenvalues: &c.eigenvalues,
            sentence: sentence(c),
            max_abs_eigenvalue: c.max_abs_eigenvalue,
            stable_before: c.stable_before,
            stable_after: c.stable_after,
            direction: c.direction,
            angle_deg: match c.kind {
                ChangeKind::NeimarkSacker { angle_deg } => Some(angle_deg),
                _ => None,
            },
            cause: match &c.kind {
                ChangeKind::BranchEnd { cause } => Some(cause.code()),
                _ => None,
            },
            symmetric: c.symmetric,
            detail: c,
        }
    }
}

#[derive(Serialize)]
struct ContinueJson<'a> {
    vary: &'static str,
    gait: Gait,
    orbit: Orbit,
    period: Period,
    start: ParamsReport,
    to: f64,
    stop: Option<BranchStop>,
    branch: Vec<PointJson>,
    changes: Vec<ChangeJson<'a>>,
}

/// Runs `continue`.
pub fn run(args: &ContinueArgs) -> Result<String, Failure> {
    let p = args.params.params()?;
    let branch = follow(&p, args.gait, args.vary, args.to, (args.dx, args.y))?;
    let pts = points(&branch);
    if args.json {
        let doc = ContinueJson {
            vary: args.vary.as_str(),
            gait: args.gait,
            orbit: branch.orbit,
            period: branch.period,
            start: ParamsReport::of(&p),
            to: args.to,
            stop: branch.stop,
            branch: pts,
            changes: branch.changes.iter().map(ChangeJson::of).collect(),
        };
        return Ok(format!(
            "{}\n",
            serde_json::to_string_pretty(&doc).expect("serializable")
        ));
    }
    if args.csv {
        return Ok(csv(&branch, &pts));
    }
    Ok(table(&p, args, &branch, &pts))
}

/// The eigenvalues as `a+bi, c-di`.
pub fn eigen_text(eig: &[Complex]) -> String {
    eig.iter()
        .map(|l| {
            if l.im == 0.0 {
                fixed(l.re, 6)
            } else {
                format!("{}{}", fixed(l.re, 6), imaginary(l.im, 6))
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// Why the branch stopped, in words.
pub fn stop_words(stop: Option<BranchStop>) -> &'static str {
    match stop {
        Some(BranchStop::Reached) => "reached the target",
        Some(BranchStop::LeftWindow) => "turned back and left the range at the start's side",
        Some(BranchStop::Ended) => "ended (see the last change)",
        Some(BranchStop::Closed) => "came back to its start",
        Some(BranchStop::PointLimit) => "stopped at the most points allowed",
        Some(BranchStop::PeriodOne) => "met a period-one gait",
        Some(BranchStop::SymmetryLost { .. }) => "stopped: the symmetric branch lost its symmetry",
        None => "in progress",
    }
}

fn opt<T: ToString>(v: Option<T>) -> String {
    v.map(|v| v.to_string()).unwrap_or_else(|| "-".into())
}

fn table(p: &Params, args: &ContinueArgs, b: &Branch, pts: &[PointJson]) -> String {
    let mut out = header(p);
    let orbit = match b.orbit {
        Orbit::SymmetricWalking => "walking, symmetric branch (dx = 0)",
        Orbit::MirrorWalking => "walking, symmetric branch (apex off midstance)",
        Orbit::Walking => "walking",
        Orbit::Running => "running",
    };
    let _ = writeln!(
        out,
        "{orbit}: {} from {} to {} {}, {} points, {}",
        args.vary.as_str(),
        Compact(args.vary.value(p)),
        Compact(args.to),
        args.vary.unit(),
        b.points.len(),
        stop_words(b.stop)
    );
    let _ = writeln!(
        out,
        "{:>14} {:>13} {:>12} {:>12}  {:<8}  {:>8} {:>5}  {:<10}  eigenvalues",
        format!("{} ({})", args.vary.as_str(), args.vary.unit()),
        "dx (m)",
        "y (m)",
        "|lambda|max",
        "stable",
        "speed",
        "peaks",
        "symmetry"
    );
    for pt in pts {
        let _ = writeln!(
            out,
            "{:>14} {:>13} {:>12} {:>12}  {:<8}  {:>8} {:>5}  {:<10}  {}",
            fixed(pt.value, 6),
            pt.dx.map(|d| signed(d, 9)).unwrap_or_else(|| "-".into()),
            fixed(pt.y, 9),
            fixed(pt.max_abs_eigenvalue, 6),
            if pt.stable { "STABLE" } else { "unstable" },
            pt.speed.map(|s| fixed(s, 4)).unwrap_or_else(|| "-".into()),
            opt(pt.peaks),
            pt.symmetric.map(symmetry).unwrap_or("-"),
            eigen_text(&pt.eigenvalues)
        );
    }
    if b.changes.is_empty() {
        let _ = writeln!(out, "no change on the way");
    } else {
        let _ = writeln!(out, "changes:");
    }
    for c in &b.changes {
        let _ = writeln!(
            out,
            "  {} at {} = {} {}: dx = {}, y = {} m, eigenvalues {}\n    {}",
            c.kind.code(),
            c.param.as_str(),
            fixed(c.value, 9),
            c.param.unit(),
            c.dx.map(|d| signed(d, 9)).unwrap_or_else(|| "-".into()),
            fixed(c.y, 9),
            eigen_text(&c.eigenvalues),
            sentence(c)
        );
    }
    out
}

/// The CSV header of `bslip continue --csv`.
pub const CSV_HEADER: &str = "row,value,dx,y,max_abs_eigenvalue,stable,eig1_re,eig1_im,eig2_re,eig2_im,speed,peaks,symmetric,sentence";

fn csv(b: &Branch, pts: &[PointJson]) -> String {
    let mut out = format!("{CSV_HEADER}\n");
    let eig = |e: &[Complex], i: usize| {
        e.get(i)
            .map(|l| (fixed(l.re, 9), fixed(l.im, 9)))
            .unwrap_or_default()
    };
    let num = |v: Option<f64>, d| v.map(|x| fixed(x, d)).unwrap_or_default();
    for pt in pts {
        let (a, b2) = (eig(&pt.eigenvalues, 0), eig(&pt.eigenvalues, 1));
        let _ = writeln!(
            out,
            "point,{},{},{},{},{},{},{},{},{},{},{},{},",
            fixed(pt.value, 9),
            num(pt.dx, 9),
            fixed(pt.y, 9),
            fixed(pt.max_abs_eigenvalue, 9),
            pt.stable,
            a.0,
            a.1,
            b2.0,
            b2.1,
            num(pt.speed, 6),
            pt.peaks.map(|v| v.to_string()).unwrap_or_default(),
            pt.symmetric.map(|v| v.to_string()).unwrap_or_default()
        );
    }
    for c in &b.changes {
        let (a, b2) = (eig(&c.eigenvalues, 0), eig(&c.eigenvalues, 1));
        let stable = c.stable_after;
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},,,{},\"{}\"",
            c.kind.code(),
            fixed(c.value, 9),
            num(c.dx, 9),
            fixed(c.y, 9),
            fixed(c.max_abs_eigenvalue, 9),
            stable,
            a.0,
            a.1,
            b2.0,
            b2.1,
            c.symmetric,
            sentence(c).replace('"', "\"\"")
        );
    }
    out
}
