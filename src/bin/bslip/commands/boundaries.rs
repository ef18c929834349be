//! `bslip boundaries`: every stability and existence boundary of walking in
//! an (α0, k) window at one Es as typed polylines
//! (`model::studies::continuation::boundaries`): the model's independent
//! jobs run here in parallel with rayon — the coarse cells, the segments,
//! each round of traces — then merged.

use crate::failure::Failure;
use crate::output::numbers::fixed;
use crate::runners::boundaries::compute;
use crate::usage::flags::BodyArgs;
use crate::usage::parse::{integer, param, range};
use crate::usage::requests::boundaries_config;
use bslip::format::Compact;
use bslip::model::plant::params::{ParamName, Params};
use bslip::model::studies::continuation::{Boundaries, CurveEnd, Window};
use clap::Args;
use serde::Serialize;
use std::fmt::Write as _;
use std::io::{IsTerminal, Write};

/// Arguments of `bslip boundaries`.
#[derive(Args, Debug, Clone, Copy)]
pub struct BoundariesArgs {
    /// System energy Es (J).
    #[arg(long, value_name = "J", allow_hyphen_values = true, value_parser = param(ParamName::Energy))]
    pub energy: f64,
    /// The window's α0 range (deg).
    #[arg(long, value_name = "FROM:TO", default_value = "60:80", allow_hyphen_values = true, value_parser = range(ParamName::Alpha0))]
    pub alpha: (f64, f64),
    /// The window's k range (N/m).
    #[arg(long, value_name = "FROM:TO", default_value = "5000:30000", allow_hyphen_values = true, value_parser = range(ParamName::Stiffness))]
    pub k: (f64, f64),
    /// A coarse cell every N fine cells (0.25°, 250 N/m) in α0 and k. 8:
    /// fast (figure 4b at 816 J); below 8, the careful setting (50 seeds,
    /// tolerance 1e-12, more branches followed) for narrow domains such as
    /// 780 J's multi-peak walking (4).
    #[arg(long, value_name = "N", default_value_t = 8, allow_hyphen_values = true, value_parser = integer("stride", 1, 40))]
    pub stride: u32,
    #[command(flatten)]
    pub body: BodyArgs,
    /// CSV output: one row per curve point.
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct PointOut {
    alpha_deg: f64,
    k: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    dx: Option<f64>,
    y: f64,
    bounds_stability: bool,
    eigenvalues: Vec<bslip::model::maps::linalg::Complex>,
}

#[derive(Serialize)]
struct CurveOut<'a> {
    kind: &'static str,
    gait: bslip::model::maps::gait::Gait,
    symmetric: bool,
    period: bslip::model::studies::continuation::Period,
    ends: [&'static str; 2],
    end_detail: &'a [CurveEnd; 2],
    seed: (f64, f64),
    change: &'a bslip::model::studies::continuation::ChangeKind,
    points: Vec<PointOut>,
}

#[derive(Serialize)]
struct BoundariesJson<'a> {
    energy: f64,
    window: Window,
    curves: Vec<CurveOut<'a>>,
}

/// A curve's end in a word.
pub fn end_code(e: &CurveEnd) -> &'static str {
    match e {
        CurveEnd::Window => "window",
        CurveEnd::Grazes { .. } => "grazes",
        CurveEnd::Meets { plus_one: true } => "meets_plus_one",
        CurveEnd::Meets { plus_one: false } => "meets_minus_one",
        CurveEnd::Turns => "turns",
        CurveEnd::Closed => "closed",
        CurveEnd::PointLimit => "point_limit",
        CurveEnd::Lost => "lost",
    }
}

/// A curve's end in words.
pub fn end_words(e: &CurveEnd) -> String {
    match e {
        CurveEnd::Window => "leaves the window".into(),
        CurveEnd::Grazes { cause } => format!("ends at a grazing edge ({})", cause.code()),
        CurveEnd::Meets { plus_one: true } => {
            "meets a curve of lambda = +1 (the pair turns real)".into()
        }
        CurveEnd::Meets { plus_one: false } => {
            "meets a curve of lambda = -1 (the pair turns real)".into()
        }
        CurveEnd::Turns => "meets a fold (the branch turns back there)".into(),
        CurveEnd::Closed => "closes on itself".into(),
        CurveEnd::PointLimit => "stopped at the most points allowed".into(),
        CurveEnd::Lost => "could not be followed further (a singular point)".into(),
    }
}

/// Runs `boundaries`.
pub fn run(args: &BoundariesArgs, out: &mut dyn Write) -> Result<(), Failure> {
    let cfg = boundaries_config(args.energy, args.alpha, args.k, args.stride, &args.body)?;
    let b = compute(&cfg, std::io::stderr().is_terminal())?;
    if args.json {
        let doc = BoundariesJson {
            energy: args.energy,
            window: cfg.window,
            curves: b
                .curves
                .iter()
                .map(|c| CurveOut {
                    kind: c.kind.code(),
                    gait: c.gait,
                    symmetric: c.symmetric,
                    period: c.period,
                    ends: [end_code(&c.ends[0]), end_code(&c.ends[1])],
                    end_detail: &c.ends,
                    seed: c.seed,
                    change: &c.kind,
                    points: c
                        .points
                        .iter()
                        .map(|p| PointOut {
                            alpha_deg: p.alpha_deg,
                            k: p.k,
                            dx: p.dx,
                            y: p.y,
                            bounds_stability: p.bounds_stability,
                            eigenvalues: p.eigenvalues.clone(),
                        })
                        .collect(),
                })
                .collect(),
        };
        serde_json::to_writer(&mut *out, &doc).map_err(std::io::Error::from)?;
        writeln!(out)?;
        return Ok(());
    }
    if args.csv {
        writeln!(
            out,
            "curve,kind,symmetric,alpha_deg,k,dx,y,bounds_stability"
        )?;
        for (i, c) in b.curves.iter().enumerate() {
            for p in &c.points {
                writeln!(
                    out,
                    "{},{},{},{},{},{},{},{}",
                    i + 1,
                    c.kind.code(),
                    c.symmetric,
                    fixed(p.alpha_deg, 9),
                    fixed(p.k, 6),
                    p.dx.map(|d| fixed(d, 9)).unwrap_or_default(),
                    fixed(p.y, 9),
                    p.bounds_stability
                )?;
            }
        }
        return Ok(());
    }
    out.write_all(table(args, &b).as_bytes())?;
    Ok(())
}

fn table(args: &BoundariesArgs, b: &Boundaries) -> String {
    let p = Params::new(args.body.body().spec(args.alpha.0, args.k.0, args.energy));
    let mut out = format!(
        "boundaries of walking at energy = {} J, alpha {}:{} deg, k {}:{} N/m: {} curves{}\n",
        Compact(args.energy),
        Compact(args.alpha.0),
        Compact(args.alpha.1),
        Compact(args.k.0),
        Compact(args.k.1),
        b.curves.len(),
        if p.is_ok() {
            ""
        } else {
            " (invalid parameters)"
        }
    );
    for (i, c) in b.curves.iter().enumerate() {
        let ext = |f: fn(&bslip::model::studies::continuation::CurvePoint) -> f64| {
            let v: Vec<f64> = c.points.iter().map(f).collect();
            (
                v.iter().copied().fold(f64::INFINITY, f64::min),
                v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            )
        };
        let (a0, a1) = ext(|p| p.alpha_deg);
        let (k0, k1) = ext(|p| p.k);
        let _ = writeln!(
            out,
            "#{} {} ({}{}): {} points, alpha {}-{} deg, k {}-{} kN/m; one end {}, the other {}",
            i + 1,
            c.kind.code(),
            if c.symmetric { "symmetric " } else { "" },
            c.gait.as_str(),
            c.points.len(),
            fixed(a0, 2),
            fixed(a1, 2),
            fixed(k0 / 1000.0, 2),
            fixed(k1 / 1000.0, 2),
            end_words(&c.ends[0]),
            end_words(&c.ends[1])
        );
    }
    out
}
