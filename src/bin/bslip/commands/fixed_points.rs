//! `bslip fixed-points`: every distinct fixed point of the apex return map
//! (walking R(Δx, y), running R(y)) with its eigenvalues, stability (also in
//! words, `model::studies::stability`) and the scalars of its gait, as a
//! table or JSON (with `best`, the index of the one `pattern`, the scan and
//! the page show).

use crate::failure::Failure;
use crate::output::fixed_points::{fixed_point_lines, header, symmetry, FixedPointJson};
use crate::output::numbers::fixed;
use crate::usage::flags::ParamArgs;
use crate::usage::parse::named;
use bslip::model::maps::fixed_points::SearchConfig;
use bslip::model::maps::gait::Gait;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::Params;
use bslip::model::studies::report::{
    best_index, fixed_point_reports, FixedPointReport, ParamsReport,
};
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
    let reports = fixed_point_reports(
        &p,
        &SolverConfig::default(),
        &SearchConfig::default(),
        args.gait.into(),
    );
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
