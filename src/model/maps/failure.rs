//! The typed outcome of a failed step (appendix b): why a step did not
//! reach the next apex. Never the input state.

use crate::model::plant::apex::ApexError;
use crate::model::plant::hybrid::SimError;
use serde::{Deserialize, Serialize};
use std::fmt;

/// How a step failed (appendix b).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum StepFailure {
    /// The start state is not a valid apex.
    InvalidApex(ApexError),
    /// The forward velocity reversed.
    TurnedBack {
        /// When (s).
        time: f64,
    },
    /// A walking step entered flight: the stance leg took off in single support.
    TookOff {
        /// When (s).
        time: f64,
    },
    /// The model fell: the next apex was below y_TD, the swing leg landed before
    /// the apex, or the COM reached the ground.
    Fell {
        /// When (s).
        time: f64,
        /// COM height then (m).
        y: f64,
    },
    /// In double support the leading leg lifted before the trailing leg.
    LeadingLegLifted {
        /// When (s).
        time: f64,
    },
    /// A running step touched down with the second leg (double support).
    DoubleSupport {
        /// When (s).
        time: f64,
    },
    /// No apex within [`super::step::STEP_TIME_LIMIT`].
    NoApex {
        /// The time bound (s).
        limit: f64,
    },
    /// The numerics failed (should not happen for valid parameters).
    Numerical(SimError),
}

/// The kind of a [`StepFailure`], without its details: one colour in a
/// basin map, one word in a legend.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FailureKind {
    /// Not a valid apex state.
    InvalidApex,
    /// The forward velocity reversed.
    TurnedBack,
    /// The stance leg took off in single support.
    TookOff,
    /// The model fell.
    Fell,
    /// The leading leg lifted first in double support.
    LeadingLegLifted,
    /// The second leg touched down in a running step.
    DoubleSupport,
    /// No apex within the time limit.
    NoApex,
    /// The numerics failed.
    Numerical,
}

impl FailureKind {
    /// Every kind, in the order of a legend.
    pub const ALL: [FailureKind; 8] = [
        FailureKind::Fell,
        FailureKind::TookOff,
        FailureKind::TurnedBack,
        FailureKind::LeadingLegLifted,
        FailureKind::DoubleSupport,
        FailureKind::NoApex,
        FailureKind::InvalidApex,
        FailureKind::Numerical,
    ];

    /// The machine-readable name (as [`StepFailure::code`]).
    pub fn code(self) -> &'static str {
        match self {
            FailureKind::InvalidApex => "invalid_apex",
            FailureKind::TurnedBack => "turned_back",
            FailureKind::TookOff => "took_off",
            FailureKind::Fell => "fell",
            FailureKind::LeadingLegLifted => "leading_leg_lifted",
            FailureKind::DoubleSupport => "double_support",
            FailureKind::NoApex => "no_apex",
            FailureKind::Numerical => "numerical",
        }
    }

    /// A few words for a legend.
    pub fn label(self) -> &'static str {
        match self {
            FailureKind::InvalidApex => "not an apex state",
            FailureKind::TurnedBack => "turns back",
            FailureKind::TookOff => "takes off",
            FailureKind::Fell => "falls",
            FailureKind::LeadingLegLifted => "leading leg lifts first",
            FailureKind::DoubleSupport => "lands on both legs",
            FailureKind::NoApex => "no apex",
            FailureKind::Numerical => "numerical failure",
        }
    }
}

impl StepFailure {
    /// Its kind.
    pub fn kind(&self) -> FailureKind {
        match self {
            StepFailure::InvalidApex(_) => FailureKind::InvalidApex,
            StepFailure::TurnedBack { .. } => FailureKind::TurnedBack,
            StepFailure::TookOff { .. } => FailureKind::TookOff,
            StepFailure::Fell { .. } => FailureKind::Fell,
            StepFailure::LeadingLegLifted { .. } => FailureKind::LeadingLegLifted,
            StepFailure::DoubleSupport { .. } => FailureKind::DoubleSupport,
            StepFailure::NoApex { .. } => FailureKind::NoApex,
            StepFailure::Numerical(_) => FailureKind::Numerical,
        }
    }

    /// A short machine-readable name (its kind's).
    pub fn code(&self) -> &'static str {
        self.kind().code()
    }
}

impl fmt::Display for StepFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepFailure::InvalidApex(e) => write!(f, "{e}"),
            StepFailure::TurnedBack { time } => write!(f, "turned backward at t = {time:.4} s"),
            StepFailure::TookOff { time } => {
                write!(f, "took off in single support at t = {time:.4} s")
            }
            StepFailure::Fell { time, y } => {
                write!(f, "fell at t = {time:.4} s (COM height {y:.4} m)")
            }
            StepFailure::LeadingLegLifted { time } => {
                write!(f, "the leading leg lifted first at t = {time:.4} s")
            }
            StepFailure::DoubleSupport { time } => {
                write!(
                    f,
                    "second leg touched down in a running step at t = {time:.4} s"
                )
            }
            StepFailure::NoApex { limit } => write!(f, "no apex within {limit:.2} s"),
            StepFailure::Numerical(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for StepFailure {}

impl From<SimError> for StepFailure {
    fn from(e: SimError) -> Self {
        StepFailure::Numerical(e)
    }
}
