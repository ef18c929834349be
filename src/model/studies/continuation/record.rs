//! What a continuation records: the branch ([`Branch`]), its points
//! ([`BranchPoint`]), why it stopped ([`BranchStop`]), and why one could
//! not start ([`ContinuationError`]). Made by `branch.rs`.

use super::change::{Change, ChangeKind, EndCause};
use super::problem::{Eval, Orbit, Period, Problem};
use crate::model::maps::failure::StepFailure;
use crate::model::maps::fixed_points::{FixedPoint, FoundBy};
use crate::model::maps::gait::Gait;
use crate::model::maps::linalg::Complex;
use crate::model::maps::param::Param;
use crate::model::plant::params::{ParamError, ParamSpec};
use serde::{Deserialize, Serialize};
use std::fmt;

/// A point of a branch: a fixed point at one parameter value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BranchPoint {
    /// The varied parameter's value (deg, N/m or J).
    pub value: f64,
    /// Δx* (walking).
    pub dx: Option<f64>,
    /// y* (m).
    pub y: f64,
    /// Period two: the apex (Δx, y) after the first step, where the second
    /// step starts (walking: Δx from the new stance foot; running: Δx 0).
    pub second: Option<[f64; 2]>,
    /// The eigenvalues (of R, or of R∘R for period two), larger modulus first.
    pub eigenvalues: Vec<Complex>,
    /// max |λ|.
    pub max_abs_eigenvalue: f64,
    /// Every |λ| < 1.
    pub stable: bool,
    /// |R^period(s) − s| (m).
    pub residual: f64,
}

impl BranchPoint {
    pub(super) fn of(problem: &Problem, param: Param, e: &Eval) -> BranchPoint {
        let eigenvalues = e.eigenvalues(problem.orbit);
        let max_abs = eigenvalues.iter().map(|l| l.abs()).fold(0.0, f64::max);
        let r = problem.residual(e);
        let walking = problem.orbit.gait() == Gait::Walking;
        BranchPoint {
            value: param.value(&e.params),
            dx: walking.then_some(e.state[0]),
            y: e.state[1],
            second: (problem.period == Period::Two).then(|| e.images[0]),
            max_abs_eigenvalue: max_abs,
            stable: max_abs < 1.0,
            eigenvalues,
            residual: r[0].hypot(r[1]).max(problem.symmetry_residual(e).abs()),
        }
    }

    /// The fixed point this is, for the analyses of `maps` and `studies`
    /// (period one: of R; period two: the eigenvalues are those of R∘R).
    pub fn fixed_point(&self, gait: Gait) -> FixedPoint {
        FixedPoint {
            gait,
            dx: self.dx,
            y: self.y,
            eigenvalues: self.eigenvalues.clone(),
            eigenvectors: Vec::new(),
            max_abs_eigenvalue: self.max_abs_eigenvalue,
            stable: self.stable,
            residual: self.residual,
            found_by: FoundBy::NewtonFromGuess,
            seeds: Vec::new(),
        }
    }
}

/// Why a branch stopped.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "stop")]
pub enum BranchStop {
    /// It reached the target value; its last point is there.
    Reached,
    /// It turned back (at folds) and left the window at the start's side;
    /// its last point is there.
    LeftWindow,
    /// It ended: the last change is its [`ChangeKind::BranchEnd`].
    Ended,
    /// It came back to its start (a closed branch).
    Closed,
    /// It has the most points allowed.
    PointLimit,
    /// A period-two branch met a period-one gait (at that gait's period
    /// doubling, the last change): the two steps became one.
    PeriodOne,
    /// A symmetric branch lost its symmetry: R_y(0, y) − y is no longer
    /// zero (its last point is the last symmetric one).
    SymmetryLost {
        /// |R_y(0, y) − y| (m) at the first point that was not symmetric.
        residual: f64,
    },
}

/// A branch of fixed points.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Branch {
    /// The orbit followed.
    pub orbit: Orbit,
    /// One step or two per period.
    pub period: Period,
    /// The parameter varied.
    pub param: Param,
    /// The parameters at the start.
    pub start: ParamSpec,
    /// The points, in the order followed.
    pub points: Vec<BranchPoint>,
    /// The changes located between them, in the order met.
    pub changes: Vec<Change>,
    /// Why it stopped (`None` while it is followed).
    pub stop: Option<BranchStop>,
}

impl Branch {
    /// The gait.
    pub fn gait(&self) -> Gait {
        self.orbit.gait()
    }
}

/// Why a branch could not be started.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "why")]
pub enum ContinuationError {
    /// The parameters at the start or the target are invalid.
    Params {
        /// The rejected parameter.
        error: ParamError,
    },
    /// The step from the start state fails.
    Step {
        /// The failure.
        failure: StepFailure,
    },
    /// Newton from the start state does not converge to a fixed point.
    NoFixedPoint,
    /// The target equals the start value.
    EmptyRange,
}

impl fmt::Display for ContinuationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ContinuationError::Params { error } => write!(f, "{error}"),
            ContinuationError::Step { failure } => {
                write!(f, "no fixed point to start from: the step {failure}")
            }
            ContinuationError::NoFixedPoint => {
                write!(
                    f,
                    "no fixed point to start from: Newton from the start state does not converge"
                )
            }
            ContinuationError::EmptyRange => write!(f, "the target equals the start value"),
        }
    }
}

impl std::error::Error for ContinuationError {}

/// Whether `cause` is a step failure of `kind` (for tests and words).
pub fn ends_with(change: &Change, kind: crate::model::maps::failure::FailureKind) -> bool {
    matches!(change.kind, ChangeKind::BranchEnd { cause: EndCause::Step { failure } } if failure.kind() == kind)
}
