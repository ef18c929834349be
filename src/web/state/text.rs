//! Numbers and messages as the page writes them: compact (a number from a
//! URL never turns into hundreds of digits), without negative zeros, and
//! plain text (the caller sets it as text, never as HTML).

use bslip::model::maps::failure::StepFailure;
use bslip::model::plant::apex::ApexError;

/// `v` in at most about a dozen characters: the shortest text that reads
/// back as `v` when that is short, else 6 significant digits; exponent form
/// below 1e-4 and from 1e6 on. Zero (also −0) is "0", infinities "∞", "−∞".
pub fn num(v: f64) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 {
            "∞".into()
        } else {
            "−∞".into()
        };
    }
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if (1e-4..1e6).contains(&a) {
        let short = format!("{v}");
        if short.len() <= 10 {
            return short;
        }
        // 6 significant digits, trailing zeros dropped.
        let digits = (5 - a.log10().floor() as i32).clamp(0, 9) as usize;
        let s = format!("{v:.digits$}");
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        };
        return no_negative_zero(s);
    }
    let short = format!("{v:e}");
    if short.len() <= 10 {
        return short;
    }
    let s = format!("{v:.5e}");
    // Trim the mantissa's trailing zeros: "1.50000e-7" → "1.5e-7".
    match s.split_once('e') {
        Some((m, e)) if m.contains('.') => {
            format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
        }
        _ => s,
    }
}

/// `v` with `digits` decimals; a value that rounds to zero prints without a
/// minus sign ("0.0000", never "-0.0000").
pub fn fixed(v: f64, digits: usize) -> String {
    no_negative_zero(format!("{v:.digits$}"))
}

/// Like [`fixed`] with an explicit sign ("+0.0120", "−0.0500"); a value that
/// rounds to zero is "0.0000" without a sign.
pub fn signed(v: f64, digits: usize) -> String {
    let s = fixed(v, digits);
    if is_zero_text(&s) {
        s
    } else if let Some(rest) = s.strip_prefix('-') {
        format!("−{rest}")
    } else {
        format!("+{s}")
    }
}

/// [`num`] with an explicit sign ("+5", "−2.5"); zero is "0".
pub fn signed_num(v: f64) -> String {
    if v > 0.0 {
        format!("+{}", num(v))
    } else if v < 0.0 {
        format!("−{}", num(-v))
    } else {
        num(v)
    }
}

fn is_zero_text(s: &str) -> bool {
    s.chars().all(|c| matches!(c, '0' | '.' | '-'))
}

fn no_negative_zero(s: String) -> String {
    match s.strip_prefix('-') {
        Some(rest) if is_zero_text(rest) => rest.to_string(),
        _ => s,
    }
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
