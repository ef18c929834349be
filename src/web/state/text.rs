//! Numbers and messages as the page writes them: compact (a number from a
//! URL never turns into hundreds of digits), without negative zeros, and
//! plain text (the caller sets it as text, never as HTML). The digits are
//! the library's one formatter's (`bslip::format`, shared with the CLI).

use bslip::format;
use bslip::model::maps::failure::StepFailure;
use bslip::model::plant::apex::ApexError;

/// `v` in at most about a dozen characters ([`format::brief`]): zero (also
/// −0) is "0", infinities "∞", "−∞".
pub fn num(v: f64) -> String {
    format::brief(v)
}

/// `v` with `digits` decimals; a value that rounds to zero prints without a
/// minus sign ("0.0000", never "-0.0000").
pub fn fixed(v: f64, digits: usize) -> String {
    format::fixed(v, digits)
}

/// Like [`fixed`] with an explicit sign ("+0.0120", "−0.0500"); a value that
/// rounds to zero is "0.0000" without a sign.
pub fn signed(v: f64, digits: usize) -> String {
    format::typographic_minus(format::signed(v, digits))
}

/// [`num`] with an explicit sign ("+5", "−2.5"); zero is "0".
pub fn signed_num(v: f64) -> String {
    format::typographic_minus(format::signed_brief(v))
}

/// Why an apex state cannot start a run, in the page's words.
pub fn apex_error(e: &ApexError) -> String {
    match *e {
        ApexError::NotFinite => "the apex state is not a finite number".into(),
        ApexError::BelowGround { y } => {
            format!("the apex y = {} m is not above the ground", fixed(y, 3))
        }
        ApexError::LegTooLong { length, l0 } => format!(
            "the stance leg would be {} m long, longer than its rest length l0 = {} m",
            fixed(length, 4),
            num(l0)
        ),
        ApexError::BelowTouchdown { y, y_td } => format!(
            "the apex y = {} m is below the touchdown height y_TD = l0 sin α0 = {} m (the swing leg would be in the ground)",
            fixed(y, 3),
            fixed(y_td, 4)
        ),
        ApexError::EnergyTooLow { energy, needed } => format!(
            "Es = {} J is below the {} J of potential and spring energy at that apex",
            num(energy),
            fixed(needed, 1)
        ),
    }
}

/// A failed step, in the page's words.
pub fn step_failure(f: &StepFailure) -> String {
    match f {
        StepFailure::InvalidApex(e) => apex_error(e),
        StepFailure::TurnedBack { time } => {
            format!("turned backward at t = {} s", fixed(*time, 4))
        }
        StepFailure::TookOff { time } => {
            format!("took off in single support at t = {} s", fixed(*time, 4))
        }
        StepFailure::Fell { time, y } => format!(
            "fell at t = {} s (COM height {} m)",
            fixed(*time, 4),
            fixed(*y, 4)
        ),
        StepFailure::LeadingLegLifted { time } => {
            format!("the leading leg lifted first at t = {} s", fixed(*time, 4))
        }
        StepFailure::DoubleSupport { time } => format!(
            "the second leg touched down in a running step at t = {} s",
            fixed(*time, 4)
        ),
        StepFailure::NoApex { limit } => format!("no apex within {} s", fixed(*limit, 2)),
        StepFailure::Numerical(e) => e.to_string(),
    }
}
