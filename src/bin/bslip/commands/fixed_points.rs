//! `bslip fixed-points`: every distinct fixed point of the apex return map
//! (walking R(Δx, y), running R(y)) with its eigenvalues, stability (also in
//! words, `model::studies::stability`) and the scalars of its gait, as a
//! table or JSON (with `best`, the index of the one `pattern`, the scan and
//! the page show). With `--y` (and `--dx` for walking), a Newton start used
//! where the search finds no stable fixed point, as the page uses the gait
//! of the parameters before (`model::studies::scan::fixed_points_at`).

use crate::failure::Failure;
use crate::output::apex::{apex_line, ApexOut};
use crate::output::fixed_points::{fixed_point_lines, header, symmetry, FixedPointJson};
use crate::output::numbers::fixed;
use crate::usage::allowed::{DX_ALLOWED, Y_ALLOWED};
use crate::usage::flags::ParamArgs;
use crate::usage::parse::{named, number, positive};
use bslip::model::maps::fixed_points::{FoundBy, SearchConfig};
use bslip::model::maps::gait::Gait;
use bslip::model::plant::apex::{running_start, walking_start, WalkingApex};
use bslip::model::plant::params::Params;
use bslip::model::studies::report::{best_index, FixedPointReport, ParamsReport};
use bslip::model::studies::scan::{fixed_points_at, Guess, ScanSettings};
use clap::Args;
use serde::Serialize;
use std::fmt::Write as _;

/// Arguments of `bslip fixed-points`.
#[derive(Args, Debug, Clone, Copy)]
pub struct FixedPointsArgs {
    #[command(flatten)]
    params: ParamArgs,
    /// Which gait's return map to search.
    #[arg(long, default_value_t = Gait::Walking, value_parser = named(Gait::BOTH, Gait::as_str))]
    gait: Gait,
    /// A Newton start's Δx (m), used where the search finds no stable fixed point (walking; with --y).
    #[arg(long, value_name = "M", allow_hyphen_values = true, requires = "y", value_parser = number(DX_ALLOWED))]
    dx: Option<f64>,
    /// A Newton start's apex height y (m), used where the search finds no stable fixed point.
    #[arg(long, value_name = "M", allow_hyphen_values = true, value_parser = positive(Y_ALLOWED))]
    y: Option<f64>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// The `--json` document.
#[derive(Serialize)]
struct FixedPointsJson<'a> {
    params: ParamsReport,
    fixed_points: Vec<FixedPointJson<'a>>,
    best: Option<usize>,
}

/// Runs `fixed-points`.
pub fn run(args: &FixedPointsArgs) -> Result<String, Failure> {
    let p = args.params.params()?;
    let reports = fixed_points_at(&p, &ScanSettings::new(args.gait.into()), &start(&p, args)?);
    if args.json {
        let doc = FixedPointsJson {
            params: ParamsReport::of(&p),
            fixed_points: reports.iter().map(FixedPointJson::of).collect(),
            best: best_index(&reports),
        };
        Ok(format!(
            "{}\n",
            serde_json::to_string_pretty(&doc).expect("serializable")
        ))
    } else {
        Ok(table(&p, &reports))
    }
}

/// The Newton start of `--dx/--y`, refused with the range it breaks where
/// it is no apex of `p`'s gait.
fn start(p: &Params, args: &FixedPointsArgs) -> Result<Guess, Failure> {
    let mut guess = Guess::default();
    let Some(y) = args.y else {
        return Ok(guess);
    };
    let refuse = |e| Failure::Usage(apex_line(&e, ApexOut { dx: args.dx, y }));
    match (args.gait, args.dx) {
        (Gait::Walking, None) => {
            return Err(Failure::Usage(format!(
                "missing --dx: a walking start needs it with --y ({DX_ALLOWED})"
            )))
        }
        (Gait::Walking, Some(dx)) => {
            walking_start(p, WalkingApex { dx, y }).map_err(refuse)?;
            guess.walking.push([dx, y]);
        }
        (Gait::Running, Some(_)) => {
            return Err(Failure::Usage(
                "invalid --dx: allowed with --gait walking only (a running apex has no dx)".into(),
            ))
        }
        (Gait::Running, None) => {
            running_start(p, y).map_err(refuse)?;
            guess.running.push(y);
        }
    }
    Ok(guess)
}

fn table(p: &Params, reports: &[FixedPointReport]) -> String {
    let mut out = header(p);
    if reports.is_empty() {
        let _ = writeln!(out, "no fixed point found");
        return out;
    }
    for (i, r) in reports.iter().enumerate() {
        out.push_str(&fixed_point_lines(&format!("#{}", i + 1), &r.fixed_point));
        if r.fixed_point.found_by == FoundBy::NewtonFromGuess {
            let _ = writeln!(
                out,
                "   found by Newton from --dx/--y: the search from {} seeds finds no stable fixed point here",
                SearchConfig::default().seeds
            );
        }
        if let Some(s) = &r.summary {
            let _ = writeln!(
                out,
                "   speed {} m/s, step {} m in {} s, double support {} s, duty {}, {} GRF peak(s), {}, recovery {} %",
                fixed(s.speed, 4),
                fixed(s.step_length, 4),
                fixed(s.step_time, 4),
                fixed(s.double_support_time, 4),
                fixed(s.duty_factor, 3),
                s.peaks,
                symmetry(s.symmetric),
                fixed(s.recovery_percent, 1)
            );
        }
    }
    out
}
