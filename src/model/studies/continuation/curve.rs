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
//! This file: the entry ([`trace_curve`]); the curve as data is
//! `plane_curve.rs`'s, the two tracers `test_curve.rs` and `edge_curve.rs`.

use super::branch::SYMMETRIC_START;
use super::change::{Change, ChangeKind, EndCause};
use super::config::ContinuationConfig;
use super::edge_curve::trace_edge;
use super::plane_curve::PLANE;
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

/// The curve of `change` in the (α0, k) plane at its Es, within `window`.
pub fn trace_curve(
    change: &Change,
    window: &Window,
    cfg: &ContinuationConfig,
) -> Result<Curve, CurveError> {
    let problem = plane_problem(change, cfg)?;
    let (points, ends) = match curve_test(&change.kind) {
        Some(test) => trace_test(change, problem.clone(), test, window, cfg)?,
        None => trace_edge(change, problem.clone(), window, cfg)?,
    };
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
