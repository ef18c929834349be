//! The most stable gait at one parameter set, analysed over its stance.

use crate::output::numbers::given;
use bslip::model::maps::fixed_points::SearchConfig;
use bslip::model::maps::gait::Gait;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::Params;
use bslip::model::studies::analysis::Analysis;
use bslip::model::studies::report::{
    analyse_fixed_point, best, fixed_point_reports, FixedPointReport,
};

/// The most stable fixed point of `gait` at `p` ([`best`]) and its gait
/// analysed with `samples` points over the stance, or why there is none.
pub fn most_stable(
    p: &Params,
    gait: Gait,
    samples: usize,
) -> Result<(FixedPointReport, Analysis), String> {
    let cfg = SolverConfig::default();
    let reports = fixed_point_reports(p, &cfg, &SearchConfig::default(), gait.into());
    let Some(best) = best(&reports) else {
        return Err(format!("no stable {gait} fixed point at {}", given(p)));
    };
    let a = analyse_fixed_point(p, &cfg, &best.fixed_point, samples)
        .ok_or_else(|| "the fixed point's gait could not be analysed".to_string())?;
    Ok((best.clone(), a))
}
