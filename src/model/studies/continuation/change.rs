//! What a branch does at a change, as typed values: the kind, the
//! parameter value, the state and the eigenvalues there, and the
//! stability on either side. The sentences are built from these
//! ([`super::words`]); nothing here is text.

use super::problem::Period;
use crate::model::maps::failure::{FailureKind, StepFailure};
use crate::model::maps::gait::Gait;
use crate::model::maps::linalg::Complex;
use crate::model::maps::param::Param;
use crate::model::plant::params::{ParamError, ParamSpec};
use serde::{Deserialize, Serialize};

/// Why a branch ends.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "why")]
pub enum EndCause {
    /// Past the end the gait's step fails (appendix b): an event grazes.
    /// `failure` is the failure of the step from the branch's extension
    /// just past the end.
    Step {
        /// The failure (which event, when).
        failure: StepFailure,
    },
    /// The map is defined on both sides but the branch cannot be followed
    /// past this point: the map is not smooth here (e.g. a new apex appears
    /// within the step and ends it earlier).
    NotSmooth,
    /// The parameters leave their allowed range.
    Params {
        /// The rejected parameter.
        error: ParamError,
    },
}

impl EndCause {
    /// The kind of the step's failure, if a step fails.
    pub fn failure_kind(&self) -> Option<FailureKind> {
        match self {
            EndCause::Step { failure } => Some(failure.kind()),
            _ => None,
        }
    }

    /// A machine-readable name: the failure's code (`took_off`, …),
    /// `not_smooth` or `params`.
    pub fn code(&self) -> &'static str {
        match self {
            EndCause::Step { failure } => failure.code(),
            EndCause::NotSmooth => "not_smooth",
            EndCause::Params { .. } => "params",
        }
    }
}

/// The kind of a change.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum ChangeKind {
    /// An eigenvalue crosses +1 where the branch turns back in the
    /// parameter: two fixed points meet and vanish.
    Fold,
    /// An eigenvalue crosses −1: a period-two gait branches off.
    PeriodDoubling,
    /// A complex pair crosses the unit circle, turning by `angle_deg` per
    /// step (arg λ, 0–180°).
    NeimarkSacker {
        /// arg λ of the pair's upper member (deg).
        angle_deg: f64,
    },
    /// An eigenvalue crosses +1 while the branch goes on in the parameter:
    /// another branch crosses this one here and they exchange stability.
    /// On a symmetric branch it is the branch of asymmetric gaits
    /// (symmetry breaking; in this model the asymmetric branch passes
    /// through Δx = 0, a transcritical crossing rather than a mirror pair:
    /// see `docs/continuation.md`).
    Pitchfork,
    /// The branch ends because the step itself fails past it.
    BranchEnd {
        /// Why.
        cause: EndCause,
    },
}

impl Change {
    /// Whether its two-parameter curve lies on the symmetric branch (a
    /// branch point always does).
    pub fn on_symmetric_branch(&self) -> bool {
        self.period == Period::One && (self.symmetric || self.kind == ChangeKind::Pitchfork)
    }
}

impl ChangeKind {
    /// The machine-readable name: `fold`, `period_doubling`,
    /// `neimark_sacker`, `pitchfork`, `branch_end`.
    pub fn code(&self) -> &'static str {
        match self {
            ChangeKind::Fold => "fold",
            ChangeKind::PeriodDoubling => "period_doubling",
            ChangeKind::NeimarkSacker { .. } => "neimark_sacker",
            ChangeKind::Pitchfork => "pitchfork",
            ChangeKind::BranchEnd { .. } => "branch_end",
        }
    }
}

/// A located change of a branch.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Change {
    /// What happens.
    #[serde(flatten)]
    pub kind: ChangeKind,
    /// The gait of the branch.
    pub gait: Gait,
    /// One step or two per period.
    pub period: Period,
    /// The parameter varied.
    pub param: Param,
    /// Its value at the change (deg, N/m or J).
    pub value: f64,
    /// All parameters at the change.
    pub params: ParamSpec,
    /// Δx* (walking).
    pub dx: Option<f64>,
    /// y* (m).
    pub y: f64,
    /// The eigenvalues there (walking two, running one), larger modulus first.
    pub eigenvalues: Vec<Complex>,
    /// The eigenvector (Δx, y) of the eigenvalue on the unit circle
    /// (walking; complex for a complex pair).
    pub eigenvector: Option<[Complex; 2]>,
    /// max |λ| there.
    pub max_abs_eigenvalue: f64,
    /// The branch followed is the symmetric one (Δx* = 0 held). (A
    /// branch point met on an asymmetric branch is located where it
    /// crosses the symmetric one: its Δx* is 0 there too, or, for a
    /// multi-peak gait whose apex is off midstance, its mirror offset σ
    /// is: `super::mirror`.)
    pub symmetric: bool,
    /// Stable just before the change, in the direction the branch was followed.
    pub stable_before: bool,
    /// Stable just after it (a branch end: nothing after it).
    pub stable_after: bool,
    /// The parameter grew (+1) or fell (−1) along the branch as it came to
    /// the change (at a fold: the gaits exist on the side it came from).
    pub direction: f64,
}
