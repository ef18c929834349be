//! `bslip fixed-points`: every distinct fixed point of the apex return map
//! (walking R(Δx, y), running R(y)) with its eigenvalues, stability (also in
//! words, `model::studies::stability`) and the scalars of its gait, as a
//! table or JSON (with `best`, the index of the one `pattern`, the scan and
//! the page show). With `--y` (and `--dx` for walking), a Newton start used
//! where the search finds no stable fixed point, as the page uses the gait
//! of the parameters before (`model::studies::scan::fixed_points_at`).

use crate::failure::Failure;
use crate::output::apex::ApexFlags;
use crate::output::fixed_points::{fixed_point_lines, header, symmetry, FixedPointJson};
use crate::output::numbers::fixed;
use crate::usage::allowed::{DX_ALLOWED, Y_ALLOWED};
use crate::usage::flags::ParamArgs;
use crate::usage::parse::{named, number, positive};
use crate::usage::requests::newton_start;
use bslip::model::maps::fixed_points::{FoundBy, SearchConfig};
use bslip::model::maps::gait::Gait;
use bslip::model::plant::params::Params;
use bslip::model::studies::report::{best_index, FixedPointReport, ParamsReport};
use bslip::model::studies::scan::{fixed_points_at, ScanSettings};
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
    let start = newton_start(&p, args.gait, args.dx, args.y, ApexFlags::PLAIN)?;
    let reports = fixed_points_at(&p, &ScanSettings::new(args.gait.into()), &start);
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
