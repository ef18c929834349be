//! Branch switching at a period doubling: where an eigenvalue of a
//! period-one gait passes −1, a period-two gait (a fixed point of R∘R that
//! R does not fix: two different steps in turn) branches off along the
//! eigenvector v of λ = −1 (NOTES; Kuznetsov, *Elements of applied
//! bifurcation theory*, §4.5). Its branch starts at the point of R∘R's
//! fixed points in the hyperplane through s* + ε v orthogonal to (v, 0),
//! and is continued like any other branch, with the eigenvalues of D(R∘R).

use super::branch::Continuation;
use super::change::{Change, ChangeKind};
use super::config::ContinuationConfig;
use super::linear::Vector;
use super::problem::{Orbit, Period, Problem};
use super::record::ContinuationError;
use super::system::FixedPoints;
use super::tracer::{correct, CorrectorFailure};
use crate::model::maps::gait::Gait;
use crate::model::plant::params::Params;

/// The first offsets ε (units of l0) tried along the eigenvector.
const OFFSETS: [f64; 3] = [2e-3, 5e-4, 8e-3];

/// The period-two branch born at the period doubling `change`, within the
/// parameter window `window` (deg, N/m or J) of the change's parameter,
/// heading away from the period-one branch on either side of it (`+v`
/// first, then `−v`).
pub fn period_two_branch(
    change: &Change,
    window: (f64, f64),
    cfg: &ContinuationConfig,
) -> Result<Continuation, ContinuationError> {
    if change.kind != ChangeKind::PeriodDoubling || change.period != Period::One {
        return Err(ContinuationError::NoFixedPoint);
    }
    let params = Params::new(change.params).map_err(|error| ContinuationError::Params { error })?;
    let orbit = match change.gait {
        Gait::Walking => Orbit::Walking,
        Gait::Running => Orbit::Running,
    };
    let problem = Problem {
        base: params,
        orbit,
        period: Period::Two,
        free: vec![change.param],
        solver: cfg.solver,
    };
    let d = orbit.dim();
    let n = d + 1;
    let sys = FixedPoints::new(problem, cfg);
    // v in the map's coordinates (walking: the real eigenvector of −1).
    let v: [f64; 2] = match (orbit, change.eigenvector) {
        (Orbit::Walking, Some(e)) => [e[0].re, e[1].re],
        _ => [1.0, 0.0],
    };
    let star = sys
        .problem
        .point([change.dx.unwrap_or(0.0), change.y], &params);
    let tol = 1e3 * cfg.residual_tol * params.leg_length();
    let unit = sys.problem.unit(change.param);
    let q = |lim: f64| lim / unit;
    for eps in OFFSETS {
        for sign in [1.0, -1.0] {
            let mut t: Vector = [0.0; 4];
            t[..d].copy_from_slice(&v[..d]);
            let mut pred = star;
            for i in 0..d {
                pred[i] += sign * eps * v[i];
                t[i] *= sign;
            }
            let pt = match correct(&sys, cfg, &pred, &t) {
                Ok((pt, _)) => pt,
                Err(CorrectorFailure::Eval { .. }) | Err(_) => continue,
            };
            // Not the period-one gait: R moves the state, R∘R does not.
            let first = pt.eval.images[0];
            let moved = (first[0] - pt.eval.state[0]).hypot(first[1] - pt.eval.state[1]);
            if moved < tol.max(0.1 * eps) {
                continue;
            }
            let (lo, hi) = (q(window.0.min(window.1)), q(window.0.max(window.1)));
            let qx = pt.x[n - 1];
            if qx < lo || qx > hi {
                continue;
            }
            // Away from the period-one gait: along ±v.
            return Continuation::from_point(sys.clone(), cfg, pt, &t, (lo, hi), true);
        }
    }
    Err(ContinuationError::NoFixedPoint)
}
