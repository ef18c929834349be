//! Apex return maps and their derivatives (appendix b, d).
//!
//! Walking: `R: (Δx, y)_i → (Δx, y)_{i+1}`. Running: `R: y_i → y_{i+1}`.
//! Derivatives are central differences with a step `h = tol^(1/3) · l0`,
//! which balances the truncation error `O(h²)` against the map's numerical
//! noise `O(tol / h)`.

use super::hybrid::SolverConfig;
use super::linalg::Mat2;
use super::params::Params;
use super::step::{running_step, walking_step, StepFailure, WalkingApex};

/// The walking apex return map.
pub fn walking_map(p: &Params, cfg: &SolverConfig, s: [f64; 2]) -> Result<[f64; 2], StepFailure> {
    let step = walking_step(p, cfg, WalkingApex { dx: s[0], y: s[1] })?;
    Ok([step.apex.dx, step.apex.y])
}

/// The running apex return map.
pub fn running_map(p: &Params, cfg: &SolverConfig, y: f64) -> Result<f64, StepFailure> {
    Ok(running_step(p, cfg, y)?.y)
}

/// Central-difference step for derivatives of the maps (m).
pub fn difference_step(p: &Params, cfg: &SolverConfig) -> f64 {
    cfg.tol.cbrt() * p.leg_length()
}

/// Jacobian `DR` of a 2-D map at `s` by central differences with step `h`.
/// When a perturbed step fails (a failure boundary within `h`), retries with
/// smaller steps down to `h / 100`.
pub fn jacobian2<M>(map: &M, s: [f64; 2], h: f64) -> Result<Mat2, StepFailure>
where
    M: Fn([f64; 2]) -> Result<[f64; 2], StepFailure>,
{
    let mut last = None;
    let mut h = h;
    for _ in 0..3 {
        match central2(map, s, h) {
            Ok(j) => return Ok(j),
            Err(e) => last = Some(e),
        }
        h *= 0.1;
    }
    Err(last.expect("at least one attempt"))
}

fn central2<M>(map: &M, s: [f64; 2], h: f64) -> Result<Mat2, StepFailure>
where
    M: Fn([f64; 2]) -> Result<[f64; 2], StepFailure>,
{
    let mut j = [[0.0; 2]; 2];
    for col in 0..2 {
        let mut plus = s;
        let mut minus = s;
        plus[col] += h;
        minus[col] -= h;
        let fp = map(plus)?;
        let fm = map(minus)?;
        for row in 0..2 {
            j[row][col] = (fp[row] - fm[row]) / (2.0 * h);
        }
    }
    Ok(j)
}

/// Derivative of a 1-D map at `y` by central differences (same retry rule).
pub fn derivative1<M>(map: &M, y: f64, h: f64) -> Result<f64, StepFailure>
where
    M: Fn(f64) -> Result<f64, StepFailure>,
{
    let mut last = None;
    let mut h = h;
    for _ in 0..3 {
        match (map(y + h), map(y - h)) {
            (Ok(a), Ok(b)) => return Ok((a - b) / (2.0 * h)),
            (Err(e), _) | (_, Err(e)) => last = Some(e),
        }
        h *= 0.1;
    }
    Err(last.expect("at least one attempt"))
}
