//! The error lines of the model's typed errors, in flag syntax: the flag,
//! the value as given (in the short form of [`Compact`], or echoed) and the
//! allowed range.

use crate::usage::allowed::{DX_AXIS_ALLOWED, RADIUS_ALLOWED, Y_AXIS_ALLOWED};
use crate::usage::parse::echo;
use bslip::format::{short, Compact};
use bslip::model::plant::params::{ParamError, ParamName, ParamSpec};
use bslip::model::studies::basin::{BasinError, MAX_BASIN_CELLS, MAX_STEPS};
use bslip::model::studies::scan::{AxisProblem, ScanError, MAX_AXIS_VALUES};

/// The error line of a rejected parameter set, in flag syntax: the flag, its
/// value and range; for a derived quantity its formula, value, the flags it
/// comes from with their values, and its range.
pub fn param_line(e: &ParamError, spec: &ParamSpec) -> String {
    param_line_with(e, spec, &|n| format!("--{}", n.as_str()))
}

/// [`param_line`] with the flags of the parameters named by `flag` (e.g.
/// `--running-energy` for Es).
pub fn param_line_with(
    e: &ParamError,
    spec: &ParamSpec,
    flag: &dyn Fn(ParamName) -> String,
) -> String {
    if let Some(formula) = e.name.formula() {
        let inputs: Vec<String> = e
            .name
            .inputs()
            .iter()
            .map(|n| format!("{} {}", flag(*n), Compact(input_value(spec, *n))))
            .collect();
        format!(
            "invalid {} = {formula} = {} from {}: allowed range is {}",
            e.name.as_str(),
            short(e.value),
            inputs.join(", "),
            e.name.allowed()
        )
    } else {
        format!(
            "invalid {} {}: allowed range is {}",
            flag(e.name),
            short(e.value),
            e.name.allowed()
        )
    }
}

fn input_value(spec: &ParamSpec, name: ParamName) -> f64 {
    spec.get(name).unwrap_or(f64::NAN)
}

/// The line of a rejected axis, naming its flag (`flag` of its parameter):
/// `invalid --alpha 60:95:1: every value must lie in 0 < alpha < 90 deg`;
/// where the problem is not the range, the allowed values follow. Other
/// scan errors: `usage::grids::scan_grid` words them (they need the whole grid).
pub fn scan_error_line(e: &ScanError, flag: &dyn Fn(ParamName) -> String) -> String {
    match e {
        ScanError::Axis {
            axis,
            text,
            problem,
        } => {
            let shown = if text.is_empty() {
                "''".into()
            } else {
                echo(text)
            };
            let mut line = format!(
                "invalid {} {shown}: {}",
                flag(*axis),
                problem.describe(*axis)
            );
            if *problem != AxisProblem::OutOfRange {
                line.push_str(&format!(
                    "; allowed: FROM:TO:STEP or one value, {}",
                    axis.allowed()
                ));
            }
            line
        }
        other => other.to_string(),
    }
}

/// The line of a rejected basin axis or setting, naming its flag; `text` is
/// the value as given (for an axis).
pub fn basin_error_line(e: &BasinError, text: &str) -> String {
    match e {
        BasinError::Axis {
            coordinate,
            problem,
        } => {
            let (allowed, range) = match *coordinate {
                "y" => (Y_AXIS_ALLOWED, "y > 0 m"),
                _ => (DX_AXIS_ALLOWED, "finite numbers of metres"),
            };
            let shown = if text.is_empty() {
                "''".into()
            } else {
                echo(text)
            };
            match problem {
                AxisProblem::OutOfRange => {
                    format!("invalid --{coordinate} {shown}: every value must lie in {range}")
                }
                AxisProblem::TooManyValues => format!(
                    "invalid --{coordinate} {shown}: too many values; allowed: at most {MAX_AXIS_VALUES} values per axis, {MAX_BASIN_CELLS} cells per basin",
                ),
                other => format!("invalid --{coordinate} {shown}: {}; allowed: {allowed}", other.words()),
            }
        }
        BasinError::Steps { steps } => {
            format!("invalid --steps {steps}: allowed range is 1 <= steps <= {MAX_STEPS}")
        }
        BasinError::Radius { radius } => format!(
            "invalid --radius {}: allowed range is {RADIUS_ALLOWED}",
            Compact(*radius)
        ),
        BasinError::TooManyCells { cells } => {
            format!("invalid grid: {cells} cells; allowed are at most {MAX_BASIN_CELLS} cells per basin")
        }
    }
}
