//! Apex return maps and their derivatives (appendix b, d).
//!
//! Walking: `R: (Δx, y)_i → (Δx, y)_{i+1}`. Running: `R: y_i → y_{i+1}`.
//! Derivatives are exact: the variational equations along the step
//! ([`super::variational`]), not differences.

use super::failure::StepFailure;
use super::linalg::Mat2;
use super::step::{running_step, walking_step};
use super::variational::{running_step_derivative, walking_step_jacobian};
use crate::model::plant::apex::WalkingApex;
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::Params;

/// The walking apex return map.
pub fn walking_map(p: &Params, cfg: &SolverConfig, s: [f64; 2]) -> Result<[f64; 2], StepFailure> {
    let step = walking_step(p, cfg, WalkingApex { dx: s[0], y: s[1] })?;
    Ok([step.apex.dx, step.apex.y])
}

/// The running apex return map.
pub fn running_map(p: &Params, cfg: &SolverConfig, y: f64) -> Result<f64, StepFailure> {
    Ok(running_step(p, cfg, y)?.y)
}

/// The walking map at `s` and its Jacobian `DR` there (rows Δx', y';
/// columns Δx, y).
pub fn walking_map_jacobian(
    p: &Params,
    cfg: &SolverConfig,
    s: [f64; 2],
) -> Result<([f64; 2], Mat2), StepFailure> {
    let (step, jac) = walking_step_jacobian(p, cfg, WalkingApex { dx: s[0], y: s[1] })?;
    Ok(([step.apex.dx, step.apex.y], jac))
}

/// The running map at `y` and its derivative dR/dy there.
pub fn running_map_derivative(
    p: &Params,
    cfg: &SolverConfig,
    y: f64,
) -> Result<(f64, f64), StepFailure> {
    let (step, d) = running_step_derivative(p, cfg, y)?;
    Ok((step.y, d))
}
