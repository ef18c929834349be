//! How the CLI writes the numbers of its text, CSV and error lines: fixed
//! decimals with no negative zero (`-0.000` is `0.000`), signed columns whose
//! zero has no sign, and computed numbers (not the user's, which are echoed
//! in [`Compact`] form) in six significant digits, lower bounds rounded up.
//! (JSON gives every number in full, as serde_json writes it.)

use bslip::model::plant::params::{Compact, Params};

/// α0, k and Es as given: `alpha = 69 deg, k = 14000 N/m, energy = 816 J`.
pub fn given(p: &Params) -> String {
    format!(
        "alpha = {} deg, k = {} N/m, energy = {} J",
        Compact(p.alpha0_deg()),
        Compact(p.stiffness()),
        Compact(p.energy())
    )
}

/// Whether a formatted number has only zero digits (`0.000`, `-0.000`).
fn is_zero(text: &str) -> bool {
    text.bytes().all(|b| matches!(b, b'0' | b'.' | b'-' | b'+'))
}

/// `v` with `decimals` decimals; a value that rounds to zero has no sign.
pub fn fixed(v: f64, decimals: usize) -> String {
    let text = format!("{v:.decimals$}");
    if is_zero(&text) {
        text.trim_start_matches('-').to_string()
    } else {
        text
    }
}

/// [`fixed`] with an explicit `+` on positive values (a signed column); a
/// value that rounds to zero has no sign.
pub fn signed(v: f64, decimals: usize) -> String {
    let text = fixed(v, decimals);
    if text.starts_with('-') || is_zero(&text) || v.is_nan() {
        text
    } else {
        format!("+{text}")
    }
}

/// The imaginary part of a complex number after its real part: `+0.556859i`,
/// `-0.556859i`; one that rounds to zero is `+0.000000i`.
pub fn imaginary(v: f64, decimals: usize) -> String {
    let text = fixed(v, decimals);
    if text.starts_with('-') {
        format!("{text}i")
    } else {
        format!("+{text}i")
    }
}

/// Four decimals (`17.8389`), or four in exponent form outside 0.01–1e6.
pub fn four_digits(v: f64) -> String {
    if (1e-2..1e6).contains(&v.abs()) {
        fixed(v, 4)
    } else {
        format!("{v:.4e}")
    }
}

/// Significant digits of [`short`] and [`at_least`].
const DIGITS: usize = 6;

/// `v` rounded to [`DIGITS`] significant digits (nearest).
fn rounded(v: f64) -> f64 {
    format!("{v:.prec$e}", prec = DIGITS - 1)
        .parse()
        .unwrap_or(v)
}

/// A computed number in short form: six significant digits, in
/// [`Compact`] form (`3924`, `1.1091`, `7.77e-7`).
pub fn short(v: f64) -> String {
    if !v.is_finite() {
        return Compact(v).to_string();
    }
    Compact(rounded(v) + 0.0).to_string()
}

/// A computed lower bound in short form: [`short`], but rounded up, so that
/// the number printed is not below `v` (a user who types the printed y_TD
/// clears it): `0.933581` for 0.93358042….
pub fn at_least(v: f64) -> String {
    if !v.is_finite() || v == 0.0 {
        return short(v);
    }
    let mut r = rounded(v);
    if r < v {
        // One unit of the last digit up.
        let exponent = v.abs().log10().floor() as i32;
        r = rounded(r + 10f64.powi(exponent + 1 - DIGITS as i32));
    }
    Compact(r).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_has_no_sign() {
        assert_eq!(fixed(-0.0, 9), "0.000000000");
        assert_eq!(fixed(-1e-12, 9), "0.000000000");
        assert_eq!(fixed(-0.04, 1), "0.0");
        assert_eq!(fixed(-0.06, 1), "-0.1");
        assert_eq!(signed(1e-12, 9), "0.000000000");
        assert_eq!(signed(-1e-12, 4), "0.0000");
        assert_eq!(signed(0.0537, 3), "+0.054");
        assert_eq!(signed(-0.0537, 3), "-0.054");
        assert_eq!(format!("{:>9}", signed(-1e-9, 4)), "   0.0000");
        assert_eq!(imaginary(-0.5568591, 6), "-0.556859i");
        assert_eq!(imaginary(-1e-9, 6), "+0.000000i");
        assert_eq!(four_digits(17.83894), "17.8389");
        assert_eq!(four_digits(1e-3), "1.0000e-3");
    }

    #[test]
    fn computed_numbers_in_six_digits_bounds_rounded_up() {
        assert_eq!(at_least(0.9335804264972017), "0.933581");
        assert_eq!(at_least(1.1090987332063813), "1.1091");
        assert_eq!(at_least(3924.0), "3924");
        assert_eq!(short(3924.0000000000005), "3924");
        assert_eq!(short(-1e-300), "-1e-300");
        assert_eq!(short(-0.0), "0");
        assert_eq!(at_least(1.0000000001), "1.00001");
        assert_eq!(at_least(1e308), "1e308");
        assert_eq!(at_least(1.5e-9), "1.5e-9");
        for v in [
            0.9335804264972017,
            1.1090987332063813,
            3924.0000000000005,
            7.77e-7,
        ] {
            assert!(at_least(v).parse::<f64>().unwrap() >= v);
        }
    }
}
