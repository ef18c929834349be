//! Locating a change between two points of a branch or curve: the zero of
//! a test function by the Illinois variant of the secant method, and the
//! end of a branch by bisection on whether the branch can be reached. Both
//! move along the arclength σ of the step that bracketed the change (the
//! hyperplane t · (x − x_a) = σ), so a fold, where the parameter turns,
//! is found as easily as any other change.

use super::change::EndCause;
use super::config::ContinuationConfig;
use super::linear::{axpy, Vector};
use super::problem::{Eval, EvalError};
use super::tracer::{correct, point_at, CorrectorFailure, Point, System};

/// Most iterations of a location.
const MAX_ITERATIONS: usize = 80;

/// The point between `from` (σ = 0, test value `psi_from`) and `to`
/// (σ = `sigma_to`, `psi_to`, of the other sign) where `psi` vanishes,
/// along the tangent `t` at `from`: to a bracket of
/// [`ContinuationConfig::locate_tol`] in σ. If a correction fails on the
/// way, the best point so far.
#[allow(clippy::too_many_arguments)]
pub fn locate_zero<S: System>(
    sys: &S,
    cfg: &ContinuationConfig,
    from: &Point,
    t: &Vector,
    psi_from: f64,
    to: &Point,
    sigma_to: f64,
    psi_to: f64,
    psi: &dyn Fn(&Eval) -> f64,
) -> Point {
    let (mut a, mut fa) = (0.0, psi_from);
    let (mut b, mut fb) = (sigma_to, psi_to);
    // Which end was kept last (Illinois: halve its value when kept twice).
    let mut kept: Option<bool> = None;
    // The point with the smallest |ψ| met (near the zero the test
    // function's noise, about 1e-9, can exceed the bracket's slope).
    let mut best = if psi_from.abs() <= psi_to.abs() {
        (psi_from.abs(), from.clone())
    } else {
        (psi_to.abs(), to.clone())
    };
    for _ in 0..MAX_ITERATIONS {
        if (b - a).abs() <= cfg.locate_tol || fa == 0.0 || fb == 0.0 {
            break;
        }
        let s = (a * fb - b * fa) / (fb - fa);
        // Keep the trial inside the bracket (rounding near convergence).
        let s = if s > a.min(b) && s < a.max(b) {
            s
        } else {
            0.5 * (a + b)
        };
        let Ok(pt) = point_at(sys, cfg, &from.x, t, s) else {
            break;
        };
        let fs = psi(&pt.eval);
        if fs.abs() < best.0 {
            best = (fs.abs(), pt.clone());
        }
        if (fs < 0.0) == (fa < 0.0) {
            a = s;
            fa = fs;
            if kept == Some(false) {
                fb *= 0.5;
            }
            kept = Some(false);
        } else {
            b = s;
            fb = fs;
            if kept == Some(true) {
                fa *= 0.5;
            }
            kept = Some(true);
        }
    }
    best.1
}

/// The end of a branch between `from` (reached) and the arclength
/// `sigma_fail` along `t` (not reached): bisection on whether a correction
/// from the predicted point converges, to a bracket of
/// [`ContinuationConfig::locate_tol`] in σ. Returns the last point reached
/// and why the branch does not go on: the failure of the step from the
/// predicted point just past the end, or [`EndCause::NotSmooth`] where the
/// map is defined there and yet no correction converges.
pub fn locate_end<S: System>(
    sys: &S,
    cfg: &ContinuationConfig,
    from: &Point,
    t: &Vector,
    sigma_fail: f64,
) -> (Point, EndCause) {
    let (mut lo, mut hi) = (0.0, sigma_fail);
    let mut best = from.clone();
    for _ in 0..MAX_ITERATIONS {
        if hi - lo <= cfg.locate_tol {
            break;
        }
        let mid = 0.5 * (lo + hi);
        match point_at(sys, cfg, &from.x, t, mid) {
            Ok(pt) => {
                lo = mid;
                best = pt;
            }
            Err(_) => hi = mid,
        }
    }
    // What fails just past the end: the map at the predicted point there.
    let cause = cause_at(sys, cfg, &axpy(&from.x, hi, t), t);
    (best, cause)
}

/// Why the branch does not go on at `past`, a predicted point just past
/// its end (hyperplane normal `t`): the failure of the map there, or of a
/// correction from there, or [`EndCause::NotSmooth`] where both are
/// defined and yet the branch does not reach it.
pub fn cause_at<S: System>(
    sys: &S,
    cfg: &ContinuationConfig,
    past: &Vector,
    t: &Vector,
) -> EndCause {
    match sys.evaluate(past) {
        Err(EvalError::Step(failure)) => EndCause::Step { failure },
        Err(EvalError::Params(error)) => EndCause::Params { error },
        Ok(_) => match correct(sys, cfg, past, t) {
            Err(CorrectorFailure::Eval {
                error: EvalError::Step(failure),
                ..
            }) => EndCause::Step { failure },
            _ => EndCause::NotSmooth,
        },
    }
}
