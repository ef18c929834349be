//! Each change in words, built from its typed values ([`Change`]): the CLI
//! prints these and the page shows them under its branch plot. The words
//! are a separate step so that a translation can build its own sentences
//! from the same numbers (in the style of [`crate::model::studies::stability`]).

use super::change::{Change, ChangeKind, EndCause};
use crate::model::maps::failure::StepFailure;
use crate::model::maps::param::Param;
use crate::model::plant::apex::ApexError;

/// A parameter value as the sentences write it: `α0 = 71.30°`,
/// `k = 14.39 kN/m`, `Es = 816.0 J`.
pub fn value_text(param: Param, value: f64) -> String {
    match param {
        Param::Alpha0 => format!("α0 = {value:.2}°"),
        Param::Stiffness => format!("k = {:.2} kN/m", value / 1000.0),
        Param::Energy => format!("Es = {value:.1} J"),
    }
}

/// Which side of the change lies ahead, in words (`above`, `below`).
fn ahead(direction: f64) -> &'static str {
    if direction < 0.0 {
        "below"
    } else {
        "above"
    }
}

/// What happens past the end of a branch, by the failure of the step.
pub fn end_words(cause: &EndCause) -> &'static str {
    match cause {
        EndCause::Step { failure } => match failure {
            StepFailure::TookOff { .. } => {
                "the double support shrinks to nothing: past it the stance leg takes off before the other leg lands"
            }
            StepFailure::LeadingLegLifted { .. } => {
                "past it the leading leg would lift off before the trailing leg in double support"
            }
            StepFailure::Fell { .. } => {
                "past it the model falls: the swing leg lands again, or the next apex lies below the touchdown height"
            }
            StepFailure::TurnedBack { .. } => "past it the forward speed drops to zero and the model turns back",
            StepFailure::DoubleSupport { .. } => "past it the second leg touches down during stance",
            StepFailure::NoApex { .. } => "past it the step reaches no apex",
            StepFailure::InvalidApex(ApexError::LegTooLong { .. }) => {
                "the stance leg reaches its rest length at the apex: past it the apex would need a leg longer than l0"
            }
            StepFailure::InvalidApex(ApexError::BelowTouchdown { .. }) => {
                "the apex sinks to the touchdown height l0 sin α0: past it the swing leg would be in the ground"
            }
            StepFailure::InvalidApex(ApexError::EnergyTooLow { .. }) => {
                "the forward speed at the apex drops to zero"
            }
            StepFailure::InvalidApex(_) | StepFailure::Numerical(_) => "past it the step cannot be computed",
        },
        EndCause::NotSmooth => {
            "the step's sequence of events changes there (e.g. a new apex appears), and the branch cannot be followed past it"
        }
        EndCause::Params { .. } => "the parameters leave their allowed range",
    }
}

/// The change in one sentence a student can follow.
pub fn sentence(c: &Change) -> String {
    let at = value_text(c.param, c.value);
    let side = ahead(c.direction);
    let gait = match c.period {
        super::problem::Period::One => c.gait.as_str().to_string(),
        super::problem::Period::Two => format!("period-two {}", c.gait.as_str()),
    };
    match c.kind {
        ChangeKind::NeimarkSacker { angle_deg } => {
            let turn = format!("{angle_deg:.0}°");
            match (c.stable_before, c.stable_after) {
                (true, false) => format!(
                    "at {at} the complex pair of eigenvalues leaves the unit circle: {side} it, a disturbance no longer dies out but circles the fixed point in a growing spiral of {turn} per step"
                ),
                (false, true) => format!(
                    "at {at} the complex pair of eigenvalues enters the unit circle: {side} it, a disturbance spirals back into the fixed point, {turn} per step"
                ),
                _ => format!(
                    "at {at} the complex pair of eigenvalues crosses the unit circle, turning {turn} per step"
                ),
            }
        }
        ChangeKind::PeriodDoubling => {
            let fate = if c.stable_before && !c.stable_after {
                format!("{side} it, a disturbance changes side every step and grows, and the {gait} gait loses its stability")
            } else if !c.stable_before && c.stable_after {
                format!("{side} it, a disturbance changes side every step and dies out: the {gait} gait is stable")
            } else {
                format!("the {gait} gait is unstable on both sides")
            };
            format!(
                "at {at} an eigenvalue passes −1: a period-two gait, alternating two different steps, branches off; {fate}"
            )
        }
        ChangeKind::Fold => {
            let other = if c.stable_before {
                "an unstable one"
            } else {
                "another one"
            };
            let beyond = if c.direction < 0.0 { "below" } else { "above" };
            format!(
                "at {at} this {gait} gait meets {other} and both vanish (an eigenvalue reaches +1): {beyond} {at} there is no such gait"
            )
        }
        ChangeKind::Pitchfork => {
            let which = if c.symmetric {
                "the symmetric gait meets a branch of asymmetric gaits"
            } else {
                "this asymmetric gait crosses the symmetric gait"
            };
            let fate = match (c.stable_before, c.stable_after) {
                (true, false) => format!(
                    "{side} it this gait is unstable and the other takes over its stability"
                ),
                (false, true) => format!("{side} it this gait is the stable one"),
                _ => "neither is stable here".to_string(),
            };
            format!(
                "at {at} {which} and the two exchange stability (an eigenvalue passes +1): {fate}"
            )
        }
        ChangeKind::BranchEnd { cause } => {
            format!("at {at} the {gait} gait ends: {}", end_words(&cause))
        }
    }
}
