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

/// Why an apex state cannot start a run, in the words on screen.
pub fn apex_error(e: &ApexError) -> String {
    super::words::tr(&bslip::words::apex_error(e))
}

/// A failed step, in the words on screen.
pub fn step_failure(f: &StepFailure) -> String {
    super::words::tr(&bslip::words::step_failure(f))
}
