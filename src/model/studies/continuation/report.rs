//! The gait at each point of a branch, as the CLI prints it and the page
//! plots it: the parameters there and the gait's scalars (speed, peaks,
//! symmetry) from the stance analysis of figure 3 (`studies::analysis`).

use super::record::{Branch, BranchPoint};
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::{ParamError, Params};
use crate::model::studies::analysis::GaitSummary;
use crate::model::studies::report::{analyse_fixed_point, SUMMARY_SAMPLES};

/// The parameters at a point of `branch`.
pub fn params_at(branch: &Branch, point: &BranchPoint) -> Result<Params, ParamError> {
    Params::new(branch.param.set(branch.start, point.value))
}

/// The gait's scalars at a point of `branch` (period two: of its first
/// step), `None` where the gait cannot be analysed.
pub fn point_summary(
    branch: &Branch,
    point: &BranchPoint,
    solver: &SolverConfig,
) -> Option<GaitSummary> {
    let p = params_at(branch, point).ok()?;
    analyse_fixed_point(
        &p,
        solver,
        &point.fixed_point(branch.gait()),
        SUMMARY_SAMPLES,
    )
    .map(|a| a.summary)
}
