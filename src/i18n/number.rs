//! Numbers in a language's own way: the typed [`Number`] a message
//! argument carries (its value and how many digits to show), the two
//! traits the page implements with the browser's `Intl`
//! ([`NumberFormat`]: `Intl.NumberFormat`, [`PluralRules`]:
//! `Intl.PluralRules`), and [`Cldr`], a native implementation of both for
//! the six languages that follows CLDR (Unicode's locale data, which `Intl`
//! implements): the decimal separator, the minus sign, the plural
//! categories. `tests/i18n.rs` checks [`Cldr`] against a table that
//! `tools/i18n/check-intl.mjs` checks against `Intl` itself.
//!
//! Rounding is that of `Intl.NumberFormat`: the shortest decimal that reads
//! back as the `f64` (Rust's own `{:e}`), rounded half away from zero on its
//! decimal digits (1.005 → "1.01", 0.125 → "0.13"). No digit grouping (the
//! page writes 14000 N/m as today, in every language).

use super::lang::Lang;

/// How the sign is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sign {
    /// A minus for a negative number that does not round to zero, nothing
    /// otherwise (never "-0"): `Intl`'s `signDisplay: "negative"`.
    Auto,
    /// "+" for a positive number, "−" (U+2212) for a negative one, nothing
    /// for one that rounds to zero: `Intl`'s `signDisplay: "exceptZero"`,
    /// with the typographic minus the page uses for signed values.
    ExceptZero,
}

/// How many digits are shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Digits {
    /// Between `min` and `max` digits after the decimal separator
    /// (`minimumFractionDigits`, `maximumFractionDigits`); `min` ≤ `max` ≤ 20.
    Fraction {
        /// Fewest fraction digits (trailing zeros kept up to here).
        min: u8,
        /// Most fraction digits (rounded there).
        max: u8,
    },
    /// At most this many significant digits (`maximumSignificantDigits`,
    /// 1–21), trailing zeros dropped.
    Significant(u8),
}

/// A number argument of a message: the value and how to show it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Number {
    /// The value.
    pub value: f64,
    /// The digits shown.
    pub digits: Digits,
    /// The sign shown.
    pub sign: Sign,
    /// Scientific notation ("1,5E-7"): `notation: "scientific"`.
    pub scientific: bool,
}

impl Number {
    /// `value` with exactly `decimals` fraction digits (the page's `fixed`).
    pub fn fixed(value: f64, decimals: u8) -> Number {
        let d = decimals.min(20);
        Number {
            value,
            digits: Digits::Fraction { min: d, max: d },
            sign: Sign::Auto,
            scientific: false,
        }
    }

    /// A whole number (a count of steps, cells, workers).
    pub fn int(value: impl Into<f64>) -> Number {
        Number::fixed(value.into(), 0)
    }

    /// `value` with `decimals` fraction digits and an explicit sign
    /// ("+0.0120", "−0.0500", "0.0000"; the page's `signed`).
    pub fn signed(value: f64, decimals: u8) -> Number {
        Number {
            sign: Sign::ExceptZero,
            ..Number::fixed(value, decimals)
        }
    }

    /// `value` in at most six significant digits, in scientific notation
    /// below 1e-4 and from 1e6 on (the page's compact `num`, for values
    /// read from a link: "1E308", never 309 digits).
    pub fn compact(value: f64) -> Number {
        let a = value.abs();
        Number {
            value,
            digits: Digits::Significant(6),
            sign: Sign::Auto,
            scientific: a != 0.0 && a.is_finite() && !(1e-4..1e6).contains(&a),
        }
    }
}

/// A CLDR plural category.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Plural {
    /// `zero`
    Zero,
    /// `one`
    One,
    /// `two`
    Two,
    /// `few`
    Few,
    /// `many`
    Many,
    /// `other`
    Other,
}

impl Plural {
    /// Every category.
    pub const ALL: [Plural; 6] = [
        Plural::Zero,
        Plural::One,
        Plural::Two,
        Plural::Few,
        Plural::Many,
        Plural::Other,
    ];

    /// Its name, as a variant key in a catalogue and as `Intl.PluralRules`
    /// names it.
    pub fn key(self) -> &'static str {
        match self {
            Plural::Zero => "zero",
            Plural::One => "one",
            Plural::Two => "two",
            Plural::Few => "few",
            Plural::Many => "many",
            Plural::Other => "other",
        }
    }

    /// The category called `key` (as `Intl.PluralRules.select` returns it).
    pub fn from_key(key: &str) -> Option<Plural> {
        Plural::ALL.into_iter().find(|p| p.key() == key)
    }
}

/// A language's number format: the page implements it with
/// `Intl.NumberFormat(lang.tag(), {useGrouping: false, …})`.
pub trait NumberFormat {
    /// `n` as `lang` writes it, before the sign rule of [`Sign::ExceptZero`]
    /// puts U+2212 for the minus (the caller does that: [`apply_sign`]).
    fn format(&self, lang: Lang, n: &Number) -> String;
}

/// A language's plural rules: the page implements it with
/// `Intl.PluralRules(lang.tag(), {minimumFractionDigits, …})`, so that the
/// category is that of the number as shown ("1.0" is `other` in English).
pub trait PluralRules {
    /// The category of `n` as shown with its digits.
    fn plural(&self, lang: Lang, n: &Number) -> Plural;
}

/// The typographic minus of [`Sign::ExceptZero`]: a leading ASCII minus of
/// `formatted` becomes U+2212 (`Intl` and [`Cldr`] write U+002D for all six
/// languages).
pub fn apply_sign(n: &Number, formatted: String) -> String {
    match (n.sign, formatted.strip_prefix('-')) {
        (Sign::ExceptZero, Some(rest)) => format!("−{rest}"),
        _ => formatted,
    }
}

/// CLDR's number symbols and plural rules for the six languages, natively
/// (what `Intl` does in the browser): for tests, and wherever there is no
/// `Intl`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Cldr;

/// A decimal: digits (no leading zeros, at least one) with the place value
/// of the first one, 10^`exp`; `digits` empty is zero.
#[derive(Clone, Debug, PartialEq)]
struct Decimal {
    digits: Vec<u8>,
    exp: i32,
}

impl Decimal {
    /// The shortest decimal that reads back as `a` (finite, ≥ 0).
    fn of(a: f64) -> Decimal {
        if a == 0.0 {
            return Decimal {
                digits: Vec::new(),
                exp: 0,
            };
        }
        let s = format!("{a:e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let digits = m.bytes().filter(u8::is_ascii_digit).map(|b| b - b'0');
        Decimal {
            digits: digits.collect(),
            exp: e.parse().unwrap_or(0),
        }
    }

    /// Rounded half away from zero to keep `keep` leading digits (may be
    /// ≤ 0: rounds to zero or to one unit of the place after).
    fn round_to(&mut self, keep: i64) {
        if keep >= self.digits.len() as i64 {
            return;
        }
        if keep < 0 {
            self.digits.clear();
            return;
        }
        let k = keep as usize;
        let up = self.digits[k] >= 5;
        self.digits.truncate(k);
        if up {
            // Add one at the last kept place, carrying.
            let mut i = k;
            loop {
                if i == 0 {
                    self.digits.insert(0, 1);
                    self.exp += 1;
                    break;
                }
                i -= 1;
                if self.digits[i] == 9 {
                    self.digits[i] = 0;
                } else {
                    self.digits[i] += 1;
                    break;
                }
            }
        }
        while self.digits.last() == Some(&0) {
            self.digits.pop();
        }
        if self.digits.is_empty() {
            self.exp = 0;
        }
    }

    /// Rounded to `f` fraction digits.
    fn round_fraction(&mut self, f: u8) {
        let keep = self.exp as i64 + f as i64 + 1;
        if keep <= 0 && !self.digits.is_empty() {
            // Below the last place shown: zero, or one unit of it when the
            // first digit is at the place after it and ≥ 5.
            let up = keep == 0 && self.digits[0] >= 5;
            self.digits.clear();
            self.exp = 0;
            if up {
                self.digits.push(1);
                self.exp = -(f as i32);
            }
            return;
        }
        self.round_to(keep);
    }

    /// The integer part's digits ("0" for none) and the fraction's digits.
    fn split(&self) -> (String, String) {
        let mut int = String::new();
        let mut frac = String::new();
        if self.digits.is_empty() {
            return ("0".into(), frac);
        }
        let digit = |i: i64| -> char {
            if i >= 0 && (i as usize) < self.digits.len() {
                (b'0' + self.digits[i as usize]) as char
            } else {
                '0'
            }
        };
        let e = self.exp as i64;
        if e >= 0 {
            for i in 0..=e {
                int.push(digit(i));
            }
        } else {
            int.push('0');
        }
        let last = self.digits.len() as i64 - 1;
        for place in 1..=(last - e).max(0) {
            frac.push(digit(e + place));
        }
        (int, frac)
    }
}

impl Cldr {
    /// The decimal separator.
    pub fn decimal_separator(lang: Lang) -> char {
        match lang {
            Lang::En | Lang::ZhHans => '.',
            Lang::De | Lang::Es | Lang::Fr | Lang::PtBr => ',',
        }
    }

    /// `a` (finite, ≥ 0) rounded as `n` says: its decimal and the number of
    /// fraction digits shown (for plain notation).
    fn rounded(a: f64, n: &Number) -> (Decimal, usize) {
        let mut d = Decimal::of(a);
        match n.digits {
            Digits::Fraction { min, max } => {
                let max = max.clamp(min, 20);
                d.round_fraction(max);
                let (_, frac) = d.split();
                (d, frac.len().max(min as usize))
            }
            Digits::Significant(s) => {
                d.round_to(s.clamp(1, 21) as i64);
                let (_, frac) = d.split();
                let len = frac.len();
                (d, len)
            }
        }
    }
}

impl NumberFormat for Cldr {
    fn format(&self, lang: Lang, n: &Number) -> String {
        let v = n.value;
        let plus = n.sign == Sign::ExceptZero;
        if v.is_nan() {
            return "NaN".into();
        }
        if v.is_infinite() {
            return match (v > 0.0, plus) {
                (true, true) => "+∞".into(),
                (true, false) => "∞".into(),
                (false, _) => "-∞".into(),
            };
        }
        let sep = Cldr::decimal_separator(lang);
        let body = if n.scientific && v != 0.0 {
            let mut d = Decimal::of(v.abs());
            let s = match n.digits {
                Digits::Significant(s) => s.clamp(1, 21) as i64,
                Digits::Fraction { max, .. } => max as i64 + 1,
            };
            d.round_to(s);
            let mut m = String::new();
            for (i, digit) in d.digits.iter().enumerate() {
                if i == 1 {
                    m.push(sep);
                }
                m.push((b'0' + digit) as char);
            }
            if m.is_empty() {
                m.push('0');
            }
            format!("{m}E{}", d.exp)
        } else {
            let (d, shown) = Cldr::rounded(v.abs(), n);
            let (int, mut frac) = d.split();
            while frac.len() < shown {
                frac.push('0');
            }
            if frac.is_empty() {
                int
            } else {
                format!("{int}{sep}{frac}")
            }
        };
        let zero = !body.bytes().any(|b| (b'1'..=b'9').contains(&b));
        if zero {
            body
        } else if v < 0.0 {
            format!("-{body}")
        } else if plus {
            format!("+{body}")
        } else {
            body
        }
    }
}

impl PluralRules for Cldr {
    fn plural(&self, lang: Lang, n: &Number) -> Plural {
        if !n.value.is_finite() {
            return Plural::Other;
        }
        // CLDR's operands of the number as shown: i the integer digits, v
        // the count of visible fraction digits, n the absolute value.
        let (d, shown) = Cldr::rounded(n.value.abs(), n);
        let (int, frac) = d.split();
        let v = shown.max(frac.len());
        let i: u64 = int.parse().unwrap_or(u64::MAX);
        let is_int = frac.bytes().all(|b| b == b'0');
        let exactly_one = i == 1 && is_int;
        let many = i != 0 && i.is_multiple_of(1_000_000) && v == 0;
        match lang {
            Lang::En | Lang::De if i == 1 && v == 0 => Plural::One,
            Lang::En | Lang::De => Plural::Other,
            Lang::Es if exactly_one => Plural::One,
            Lang::Fr | Lang::PtBr if i <= 1 => Plural::One,
            Lang::Es | Lang::Fr | Lang::PtBr if many => Plural::Many,
            Lang::Es | Lang::Fr | Lang::PtBr => Plural::Other,
            Lang::ZhHans => Plural::Other,
        }
    }
}
