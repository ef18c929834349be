//! How bslip writes numbers, one formatter for the CLI and the page (no
//! I/O; the page's language-dependent forms are `i18n::number`'s):
//!
//! - [`Compact`]: a number as a user would type it, the shortest text that
//!   parses back to the same `f64` (`14000`, `0.97`, `1.5e-9`);
//! - [`fixed`], [`signed`], [`imaginary`]: fixed decimals with no negative
//!   zero (`-0.000` is `0.000`), signed columns whose zero has no sign;
//! - [`four_digits`], [`short`], [`at_least`]: computed numbers in four
//!   decimals or six significant digits, lower bounds rounded up;
//! - [`brief`], [`signed_brief`]: a number in at most about a dozen
//!   characters, with `∞` for infinities (the page's readouts and
//!   messages);
//! - [`typographic_minus`]: a leading `-` as the minus sign `−` (U+2212)
//!   the page shows in signed values.

use std::fmt;

/// A number in a short form that parses back to the same `f64`: Rust's
/// shortest round-trip digits, positional (`14000`, `0.97`) unless the
/// exponent form is more than two characters shorter (`1e308`, `1.5e-9`,
/// never 309 digits). At most 24 characters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Compact(pub f64);

impl fmt::Display for Compact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let plain = format!("{}", self.0);
        let exp = format!("{:e}", self.0);
        f.write_str(if plain.len() <= exp.len() + 2 {
            &plain
        } else {
            &exp
        })
    }
}

/// Whether a formatted number has only zero digits (`0.000`, `-0.000`).
fn is_zero(text: &str) -> bool {
    text.bytes().all(|b| matches!(b, b'0' | b'.' | b'-' | b'+'))
}

/// `text` without the minus sign of a number that has only zero digits.
fn no_negative_zero(text: String) -> String {
    if is_zero(&text) {
        text.trim_start_matches('-').to_string()
    } else {
        text
    }
}

/// `v` with `decimals` decimals; a value that rounds to zero has no sign.
pub fn fixed(v: f64, decimals: usize) -> String {
    no_negative_zero(format!("{v:.decimals$}"))
}

/// [`fixed`] with an explicit `+` on positive values (a signed column); a
/// value that rounds to zero, and NaN, have no sign.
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
pub const DIGITS: usize = 6;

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

/// `v` in at most about a dozen characters: the shortest text that reads
/// back as `v` when that is short, else 6 significant digits; exponent form
/// below 1e-4 and from 1e6 on. Zero (also −0) is "0", infinities "∞", "−∞".
pub fn brief(v: f64) -> String {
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

/// [`brief`] with an explicit sign (`+5`, `-2.5`); zero is "0".
pub fn signed_brief(v: f64) -> String {
    if v > 0.0 {
        format!("+{}", brief(v))
    } else if v < 0.0 {
        format!("-{}", brief(-v))
    } else {
        brief(v)
    }
}

/// `text` with a leading `-` as the minus sign `−` (U+2212).
pub fn typographic_minus(text: String) -> String {
    match text.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None => text,
    }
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
        assert_eq!(brief(-0.0), "0");
        assert_eq!(brief(-1e-300), "-1e-300");
        assert_eq!(signed_brief(-2.5), "-2.5");
        assert_eq!(signed_brief(0.0), "0");
        assert_eq!(typographic_minus(signed(-0.0537, 3)), "−0.054");
        assert_eq!(typographic_minus(signed(-1e-9, 3)), "0.000");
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

    #[test]
    fn every_compact_and_brief_number_reads_back() {
        // Compact is exact; brief is exact where it is short, else within
        // six significant digits.
        for v in [
            14000.0,
            0.97,
            1.5e-9,
            1e308,
            -0.05376,
            69.123456789,
            1e-5,
            123456.789,
        ] {
            let c: f64 = Compact(v).to_string().parse().unwrap();
            assert_eq!(c, v);
            assert!(Compact(v).to_string().len() <= 24);
            let b: f64 = brief(v).parse().unwrap();
            assert!((b - v).abs() <= 5e-6 * v.abs(), "{v}: {}", brief(v));
            assert!(brief(v).len() <= 12, "{v}: {}", brief(v));
        }
    }
}
