//! Two-parameter continuation of a located change in the plane of α0 and
//! k at fixed Es: the curve along which it persists, followed in both
//! directions from the change to the window's edge or to where it ends,
//! with the reason.
//!
//! - A change of the eigenvalues (fold, branch point, period doubling,
//!   Neimark–Sacker) solves F = 0 together with its test function ψ = 0 in
//!   (u, α0, k) by pseudo-arclength continuation ([`super::system::ChangeCurve`]).
//!   A Neimark–Sacker curve ends where its pair turns real: at λ = +1 it
//!   meets a fold or branch-point curve, at λ = −1 a period-doubling curve.
//! - A branch end where the apex itself becomes impossible (the stance leg
//!   at rest length at the apex, the apex at touchdown height) is such a
//!   curve too, with that margin as ψ.
//! - Any other branch end (a step that fails past it: double support
//!   vanishes, the leading leg lifts first, …) is traced as an edge: each
//!   next point is located by continuing the branch across the edge along
//!   the normal of the curve so far, and bisecting where it ends
//!   ([`super::system::Across`]).

//!
//! Each half (one way from the change, [`Way`]) is traced on its own
//! ([`trace_half`]), so that two workers can trace a curve's halves at once;
//! [`join_halves`] makes the curve of them as [`trace_curve`] traces it,
//! one half after the other.
//!
//! This file: the entries ([`trace_curve`], [`trace_half`],
//! [`join_halves`]); the curve as data is `plane_curve.rs`'s, the two
//! tracers `test_curve.rs` and `edge_curve.rs`.

use super::branch::SYMMETRIC_START;
use super::change::{Change, ChangeKind, EndCause};
use super::config::ContinuationConfig;
use super::edge_curve::trace_edge;
use super::plane_curve::{join, PLANE};
pub use super::plane_curve::{Curve, CurveEnd, CurveError, CurvePoint, Window};
use super::problem::{Orbit, Problem};
use super::system::CurveTest;
use super::test_curve::trace_test;
use super::test_functions::TestKind;
use crate::model::maps::failure::StepFailure;
use crate::model::maps::gait::Gait;
use crate::model::plant::apex::ApexError;
use crate::model::plant::params::Params;

/// The problem of a change in the plane.
fn plane_problem(change: &Change, cfg: &ContinuationConfig) -> Result<Problem, CurveError> {
    let base = Params::new(change.params).map_err(|error| CurveError::Params { error })?;
    // A symmetric gait with its apex off midstance (Δx* ≠ 0: multi-peak
    // gaits) is followed on the mirror-symmetric problem.
    let at_midstance = change.dx.unwrap_or(0.0).abs() < SYMMETRIC_START * base.leg_length();
    let orbit = match (change.gait, change.on_symmetric_branch()) {
        (Gait::Running, _) => Orbit::Running,
        (Gait::Walking, true) if at_midstance => Orbit::SymmetricWalking,
        (Gait::Walking, true) => Orbit::MirrorWalking,
        (Gait::Walking, false) => Orbit::Walking,
    };
    Ok(Problem {
        base,
        orbit,
        period: change.period,
        free: PLANE.to_vec(),
        solver: cfg.solver,
    })
}

/// The test function of a change, if it is traced as a test-function curve.
fn curve_test(kind: &ChangeKind) -> Option<CurveTest> {
    match kind {
        ChangeKind::Fold | ChangeKind::Pitchfork => Some(CurveTest::Eigen(TestKind::PlusOne)),
        ChangeKind::PeriodDoubling => Some(CurveTest::Eigen(TestKind::MinusOne)),
        ChangeKind::NeimarkSacker { .. } => Some(CurveTest::Eigen(TestKind::ComplexPair)),
        ChangeKind::BranchEnd {
            cause:
                EndCause::Step {
                    failure: StepFailure::InvalidApex(a),
                },
        } => match a {
            ApexError::LegTooLong { .. } => Some(CurveTest::LegAtRest),
            ApexError::BelowTouchdown { .. } => Some(CurveTest::ApexAtTouchdown),
            _ => None,
        },
        ChangeKind::BranchEnd { .. } => None,
    }
}

/// Which way from its seed a half of a curve goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Way {
    /// The first half traced (the curve's points after the seed).
    Forward,
    /// The second (the points before the seed, in reverse).
    Backward,
}

impl Way {
    /// Both, in the order [`trace_curve`] traces them.
    pub const BOTH: [Way; 2] = [Way::Forward, Way::Backward];

    fn sign(self) -> f64 {
        match self {
            Way::Forward => 1.0,
            Way::Backward => -1.0,
        }
    }
}

/// One half of a curve, traced one way from its seed.
#[derive(Clone, Debug, PartialEq)]
pub struct CurveHalf {
    /// The seed's point (the same for both halves).
    pub seed: CurvePoint,
    /// The points after the seed, in the order traced.
    pub points: Vec<CurvePoint>,
    /// How this half ends.
    pub end: CurveEnd,
}

impl CurveHalf {
    /// Whether the curve needs its other half: not when this one came back
    /// round to the seed (a closed curve is traced one way only).
    pub fn needs_backward(&self) -> bool {
        !matches!(self.end, CurveEnd::Closed)
    }
}

/// The half of the curve of `change` that goes `way` from it, within
/// `window`. Each half corrects the seed itself, so either can be traced
/// alone.
pub fn trace_half(
    change: &Change,
    window: &Window,
    cfg: &ContinuationConfig,
    way: Way,
) -> Result<CurveHalf, CurveError> {
    let problem = plane_problem(change, cfg)?;
    let (seed, points, end) = match curve_test(&change.kind) {
        Some(test) => trace_test(change, problem, test, window, cfg, way.sign())?,
        None => trace_edge(change, problem, window, cfg, way.sign())?,
    };
    Ok(CurveHalf { seed, points, end })
}

/// The curve of `change` from its halves as [`trace_curve`] makes it: the
/// forward half's failure is the curve's; a forward half that closed is the
/// whole curve (`backward` is not asked for); else the backward half's
/// failure is the curve's, or the curve is the backward half reversed, the
/// seed, then the forward half.
pub fn join_halves(
    change: &Change,
    cfg: &ContinuationConfig,
    forward: Result<CurveHalf, CurveError>,
    backward: impl FnOnce() -> Result<CurveHalf, CurveError>,
) -> Result<Curve, CurveError> {
    let problem = plane_problem(change, cfg)?;
    let f = forward?;
    let both = f.needs_backward();
    let mut halves = vec![(f.points, f.end)];
    if both {
        let b = backward()?;
        halves.push((b.points, b.end));
    }
    let (points, ends) = join(f.seed, halves);
    Ok(Curve {
        kind: change.kind,
        gait: change.gait,
        period: change.period,
        symmetric: matches!(
            problem.orbit,
            Orbit::SymmetricWalking | Orbit::MirrorWalking
        ),
        energy: change.params.energy,
        points,
        ends,
        seed: (change.params.alpha0_deg, change.params.stiffness),
    })
}

/// The curve of `change` in the (α0, k) plane at its Es, within `window`:
/// its forward half, then, unless that closed, its backward half.
pub fn trace_curve(
    change: &Change,
    window: &Window,
    cfg: &ContinuationConfig,
) -> Result<Curve, CurveError> {
    let forward = trace_half(change, window, cfg, Way::Forward);
    join_halves(change, cfg, forward, || {
        trace_half(change, window, cfg, Way::Backward)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::maps::param::Param;
    use crate::model::plant::params::Body;
    use crate::model::studies::continuation::Period;
    use crate::model::studies::presets::A;

    fn point(alpha_deg: f64) -> CurvePoint {
        CurvePoint {
            alpha_deg,
            k: 14_000.0,
            dx: Some(0.0),
            y: 0.97,
            eigenvalues: Vec::new(),
            bounds_stability: true,
        }
    }

    fn half(from: f64, end: CurveEnd) -> CurveHalf {
        CurveHalf {
            seed: point(69.0),
            points: vec![point(from), point(from + 0.5 * (from - 69.0))],
            end,
        }
    }

    #[test]
    fn halves_join_as_traced_one_after_the_other() {
        let change = Change {
            kind: ChangeKind::NeimarkSacker { angle_deg: 30.0 },
            gait: Gait::Walking,
            period: Period::One,
            param: Param::Alpha0,
            value: A.alpha_deg,
            params: Body::PAPER.spec(A.alpha_deg, A.stiffness, A.energy),
            dx: Some(0.0),
            y: 0.97,
            eigenvalues: Vec::new(),
            eigenvector: None,
            max_abs_eigenvalue: 1.0,
            symmetric: true,
            stable_before: true,
            stable_after: false,
            direction: 1.0,
        };
        let cfg = ContinuationConfig::default();
        let alphas = |c: &Curve| c.points.iter().map(|p| p.alpha_deg).collect::<Vec<_>>();
        // Both halves: the backward one reversed, the seed, the forward one.
        let forward = half(70.0, CurveEnd::Window);
        let backward = half(68.0, CurveEnd::Turns);
        let c = join_halves(&change, &cfg, Ok(forward.clone()), || Ok(backward.clone())).unwrap();
        assert_eq!(alphas(&c), [67.5, 68.0, 69.0, 70.0, 70.5]);
        assert_eq!(c.ends, [CurveEnd::Turns, CurveEnd::Window]);
        assert_eq!(c.seed, (A.alpha_deg, A.stiffness));
        assert!(c.symmetric);
        // A forward half that closed is the whole curve: the backward one
        // is not asked for.
        let closed = half(70.0, CurveEnd::Closed);
        let c = join_halves(&change, &cfg, Ok(closed), || -> Result<CurveHalf, _> {
            panic!("the backward half of a closed curve")
        })
        .unwrap();
        assert_eq!(alphas(&c), [69.0, 70.0, 70.5]);
        assert_eq!(c.ends, [CurveEnd::Closed, CurveEnd::Closed]);
        // Either half's failure is the curve's.
        let failed = join_halves(&change, &cfg, Err(CurveError::NoSeed), || {
            Ok(backward.clone())
        });
        assert_eq!(failed, Err(CurveError::NoSeed));
        let failed = join_halves(&change, &cfg, Ok(forward), || Err(CurveError::NotInPlane));
        assert_eq!(failed, Err(CurveError::NotInPlane));
    }
}
