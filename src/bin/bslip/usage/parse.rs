//! The value parsers of the flags, each refusing a value with the flag's
//! allowed range (clap puts the flag's name in front).
//!
//! Every numeric flag takes hyphen values (`allow_hyphen_values`), so that
//! each number the CLI prints — `-0.05376`, `-1.5e-9`, `-inf` — reaches the
//! flag's own parser, which names the flag and its allowed range, instead of
//! being taken for an unknown short option. An echoed argument is cut to
//! [`MAX_ECHO`] characters.

use crate::usage::allowed::RANGE_ALLOWED;
use bslip::model::plant::params::ParamName;
use bslip::model::studies::basin::BasinError;
use bslip::model::studies::scan::{Axis, AxisProblem, ScanError};
use clap::builder::{PossibleValuesParser, TypedValueParser};
use std::str::FromStr;

/// Longest echo of an argument in an error line (characters).
pub const MAX_ECHO: usize = 24;

/// `text`, cut to [`MAX_ECHO`] characters (`…` marks a cut).
pub fn echo(text: &str) -> String {
    if text.chars().count() <= MAX_ECHO {
        text.to_string()
    } else {
        let head: String = text.chars().take(MAX_ECHO - 1).collect();
        format!("{head}…")
    }
}

/// A value parser for a name of the model (a [`Gait`], a [`GaitChoice`]):
/// `--help` lists `values` by `name`, a value not among them is refused by
/// clap naming them, and one among them is parsed by the model's `FromStr`.
///
/// [`Gait`]: bslip::model::maps::gait::Gait
/// [`GaitChoice`]: bslip::model::maps::gait::GaitChoice
pub fn named<T, const N: usize>(
    values: [T; N],
    name: fn(T) -> &'static str,
) -> impl TypedValueParser<Value = T>
where
    T: FromStr + Clone + Send + Sync + 'static,
    T::Err: std::error::Error + Send + Sync + 'static,
{
    PossibleValuesParser::new(values.map(name)).try_map(|s| s.parse::<T>())
}

/// A value parser for a model parameter: any finite number (the range is
/// checked by `Params::new`, whose error `usage::lines::param_line` turns
/// into a line).
pub fn param(name: ParamName) -> impl Fn(&str) -> Result<f64, String> + Clone {
    number(name.allowed())
}

/// A value parser for a finite number, whose error states `allowed`.
pub fn number(allowed: &'static str) -> impl Fn(&str) -> Result<f64, String> + Clone {
    move |s: &str| match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!("not a finite number; allowed range is {allowed}")),
        Err(_) => Err(format!("not a number; allowed range is {allowed}")),
    }
}

/// A value parser for a positive finite number, whose error states `allowed`.
pub fn positive(allowed: &'static str) -> impl Fn(&str) -> Result<f64, String> + Clone {
    let finite = number(allowed);
    move |s: &str| match finite(s)? {
        v if v > 0.0 => Ok(v),
        _ => Err(format!("allowed range is {allowed}")),
    }
}

/// A value parser for a finite number in `(0, most]`, whose error states
/// `allowed`.
pub fn positive_up_to(
    most: f64,
    allowed: &'static str,
) -> impl Fn(&str) -> Result<f64, String> + Clone {
    let finite = number(allowed);
    move |s: &str| match finite(s)? {
        v if v > 0.0 && v <= most => Ok(v),
        _ => Err(format!("allowed range is {allowed}")),
    }
}

/// A value parser for an integer in `lo..=hi`, whose error states the range.
pub fn integer(
    name: &'static str,
    lo: u32,
    hi: u32,
) -> impl Fn(&str) -> Result<u32, String> + Clone {
    move |s: &str| match s.trim().parse::<u32>() {
        Ok(v) if (lo..=hi).contains(&v) => Ok(v),
        _ => Err(format!(
            "not an integer in range; allowed range is {lo} <= {name} <= {hi}"
        )),
    }
}

/// A value parser for an axis (`FROM:TO:STEP` or one value) of the
/// parameter `name`: the model's parser, whose typed error
/// `usage::lines::scan_error_line` puts in flag syntax.
pub fn axis(name: ParamName) -> impl Fn(&str) -> Result<Axis, ScanError> + Clone {
    move |s: &str| Axis::parse(name, s)
}

/// A value parser for the axis of the apex coordinate `coordinate` (`dx`
/// or `y`): `FROM:TO:STEP` or one value, a list of values by the model's
/// rules (`Axis::shape_problem`), y above the ground. Its error is the
/// model's [`BasinError`], which `usage::lines::basin_error_line` words.
pub fn coordinate(coordinate: &'static str) -> impl Fn(&str) -> Result<Axis, BasinError> + Clone {
    move |text: &str| {
        let err = |problem| BasinError::Axis {
            coordinate,
            problem,
        };
        let numbers: Result<Vec<f64>, _> = text.split(':').map(|s| s.trim().parse()).collect();
        let axis = match numbers.map_err(|_| err(AxisProblem::Syntax))?[..] {
            [v] => Axis::single(v),
            [from, to, step] => Axis { from, to, step },
            _ => return Err(err(AxisProblem::Syntax)),
        };
        if let Some(problem) = axis.shape_problem() {
            return Err(err(problem));
        }
        if coordinate == "y" && axis.from <= 0.0 {
            return Err(err(AxisProblem::OutOfRange));
        }
        Ok(axis)
    }
}

/// A value parser for a window `FROM:TO` of the parameter `name`.
pub fn range(name: ParamName) -> impl Fn(&str) -> Result<(f64, f64), String> + Clone {
    move |s: &str| {
        let bad = |why: &str| format!("{why}; allowed: {RANGE_ALLOWED}, {}", name.allowed());
        let (a, b) = s.split_once(':').ok_or_else(|| bad("expected FROM:TO"))?;
        if b.contains(':') {
            return Err(bad("a window has two values, FROM:TO, and no step"));
        }
        let num = |t: &str| t.trim().parse::<f64>().ok().filter(|v| v.is_finite());
        let (Some(a), Some(b)) = (num(a), num(b)) else {
            return Err(bad("FROM and TO must be finite numbers"));
        };
        if a >= b {
            return Err(bad("FROM must be below TO"));
        }
        let ok = |v: f64| match name {
            ParamName::Alpha0 => v > 0.0 && v < 90.0,
            _ => v > 0.0,
        };
        if !ok(a) || !ok(b) {
            return Err(format!("every value must lie in {}", name.allowed()));
        }
        Ok((a, b))
    }
}
