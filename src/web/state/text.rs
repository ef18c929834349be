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

/// Why an apex state cannot start a run, in the words on screen.
pub fn apex_error(e: &ApexError) -> String {
    super::words::tr(&bslip::words::apex_error(e))
}

/// A failed step, in the words on screen.
pub fn step_failure(f: &StepFailure) -> String {
    super::words::tr(&bslip::words::step_failure(f))
}
