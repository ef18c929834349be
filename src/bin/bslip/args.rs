//! What every command shares: the value parsers of the numeric flags, the
//! body flags (m, l0, g), and the one line on stderr that a usage error
//! becomes (exit code 2).
//!
//! Every numeric flag takes hyphen values (`allow_hyphen_values`), so that
//! each number the CLI prints — `-0.05376`, `-1.5e-9`, `-inf` — reaches the
//! flag's own parser, which names the flag and its allowed range, instead of
//! being taken for an unknown short option. Numbers in error lines are
//! printed in the short form of [`Compact`]; an echoed argument is cut to
//! [`MAX_ECHO`] characters.

use crate::cli::Failure;
use bslip::model::plant::params::{Body, Compact, ParamError, ParamName, ParamSpec, Params};
use bslip::model::studies::basin::BasinError;
use bslip::model::studies::scan::ScanError;
use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::Args;
use std::error::Error as _;
use std::str::FromStr;

/// Longest echo of an argument in an error line (characters).
pub const MAX_ECHO: usize = 24;

/// The commands, for the line that asks for one.
const COMMANDS: &str = "fixed-points, step, pattern, scan, basin, figure, continue, boundaries";

/// m, l0 and g (the paper's values by default).
#[derive(Args, Debug, Clone, Copy)]
pub struct BodyArgs {
    /// Body mass m (kg), 1e-6 to 1e6.
    #[arg(long, value_name = "KG", allow_hyphen_values = true, default_value_t = Body::PAPER.mass, value_parser = param(ParamName::Mass))]
    pub mass: f64,
    /// Leg rest length l0 (m), 1e-6 to 1e6.
    #[arg(long, value_name = "M", allow_hyphen_values = true, default_value_t = Body::PAPER.leg_length, value_parser = param(ParamName::LegLength))]
    pub leg_length: f64,
    /// Gravitational acceleration g (m/s²), with 1e-3 s <= sqrt(l0/g) <= 1e6 s.
    #[arg(long, value_name = "M_PER_S2", allow_hyphen_values = true, default_value_t = Body::PAPER.gravity, value_parser = param(ParamName::Gravity))]
    pub gravity: f64,
}

impl BodyArgs {
    /// The body of these flags.
    pub fn body(&self) -> Body {
        Body {
            mass: self.mass,
            leg_length: self.leg_length,
            gravity: self.gravity,
        }
    }

    /// The parameters of this body with α0 (deg), k (N/m) and Es (J), or
    /// the usage error naming the flags (the flag of Es is `--energy`).
    pub fn params(&self, alpha0_deg: f64, stiffness: f64, energy: f64) -> Result<Params, Failure> {
        let spec = self.body().spec(alpha0_deg, stiffness, energy);
        Params::new(spec).map_err(|e| Failure::Usage(param_line(&e, &spec)))
    }
}

/// The model parameters of `fixed-points`, `step` and `pattern`: α0, k, Es
/// and the body.
#[derive(Args, Debug, Clone, Copy)]
pub struct ParamArgs {
    /// Angle of attack α0 (degrees).
    #[arg(long, value_name = "DEG", allow_hyphen_values = true, value_parser = param(ParamName::Alpha0))]
    pub alpha: f64,
    /// Leg stiffness k (N/m).
    #[arg(long, value_name = "N_PER_M", allow_hyphen_values = true, value_parser = param(ParamName::Stiffness))]
    pub k: f64,
    /// System energy Es (J).
    #[arg(long, value_name = "J", allow_hyphen_values = true, value_parser = param(ParamName::Energy))]
    pub energy: f64,
    #[command(flatten)]
    pub body: BodyArgs,
}

impl ParamArgs {
    /// The validated parameters, or the usage error naming the flags.
    pub fn params(&self) -> Result<Params, Failure> {
        self.body.params(self.alpha, self.k, self.energy)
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
/// checked by `Params::new`, whose error [`param_line`] turns into a line).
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

/// `text`, cut to [`MAX_ECHO`] characters (`…` marks a cut).
pub fn echo(text: &str) -> String {
    if text.chars().count() <= MAX_ECHO {
        text.to_string()
    } else {
        let head: String = text.chars().take(MAX_ECHO - 1).collect();
        format!("{head}…")
    }
}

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
            Compact(e.value),
            inputs.join(", "),
            e.name.allowed()
        )
    } else {
        format!(
            "invalid {} {}: allowed range is {}",
            flag(e.name),
            Compact(e.value),
            e.name.allowed()
        )
    }
}

fn input_value(spec: &ParamSpec, name: ParamName) -> f64 {
    spec.get(name).unwrap_or(f64::NAN)
}

/// The allowed values of a flag as `--help` would state them, for the line
/// that says the flag is missing.
fn allowed_of(flag: &str) -> Option<&'static str> {
    let name = flag.trim_start_matches('-');
    ParamName::INPUTS
        .into_iter()
        .find(|n| n.as_str() == name)
        .map(|n| n.allowed())
        .or(match name {
            "y" => Some(crate::step_cmd::Y_ALLOWED),
            "dx" => Some(crate::step_cmd::DX_ALLOWED),
            "out" => Some("a file to write"),
            "<WHICH>" => Some("3, 4a, 4b, basin or bifurcation"),
            "vary" => Some("alpha, k or energy"),
            "to" => Some(crate::continue_cmd::TO_ALLOWED),
            _ => None,
        })
}

fn strings(e: &clap::Error, kind: ContextKind) -> Vec<String> {
    match e.get(kind) {
        Some(ContextValue::String(s)) => vec![s.clone()],
        Some(ContextValue::Strings(v)) => v.clone(),
        Some(ContextValue::StyledStr(s)) => vec![s.to_string()],
        Some(ContextValue::StyledStrs(v)) => v.iter().map(|s| s.to_string()).collect(),
        _ => Vec::new(),
    }
}

/// The flag of a clap argument description (`--alpha <DEG>` → `--alpha`).
fn flag_of(arg: &str) -> &str {
    arg.split_whitespace().next().unwrap_or(arg)
}

/// One line for a clap error (without the `error: ` prefix): the argument,
/// what was wrong and the allowed values. clap's own rendering spans several
/// lines (a list of missing arguments, a usage block, tips).
pub fn usage_line(e: &clap::Error) -> String {
    let first = |kind| strings(e, kind).into_iter().next().unwrap_or_default();
    let line = match e.kind() {
        ErrorKind::ValueValidation | ErrorKind::InvalidValue => {
            let flag = first(ContextKind::InvalidArg);
            let flag = flag_of(&flag);
            let raw = first(ContextKind::InvalidValue);
            let value = echo(&raw);
            let source = e.source();
            let scan = source.and_then(|s| s.downcast_ref::<ScanError>());
            let basin = source.and_then(|s| s.downcast_ref::<BasinError>());
            match (scan, basin) {
                // The model's typed errors of an axis, in flag syntax.
                (Some(scan), _) => crate::scan_cmd::scan_error_line(scan, &|_| flag.to_string()),
                (None, Some(basin)) => crate::basin_cmd::basin_error_line(basin, &raw),
                (None, None) => {
                    let why = match source {
                        Some(s) => s.to_string(),
                        None => {
                            let valid = strings(e, ContextKind::ValidValue);
                            if valid.is_empty() && raw.is_empty() {
                                return needs_value(flag, None, &[], "a value");
                            }
                            if valid.is_empty() {
                                "not allowed".to_string()
                            } else {
                                return not_one_of(flag, &raw, &valid);
                            }
                        }
                    };
                    format!("invalid {flag} '{value}': {why}")
                }
            }
        }
        ErrorKind::MissingRequiredArgument => {
            let missing: Vec<String> = strings(e, ContextKind::InvalidArg)
                .iter()
                .map(|a| {
                    let flag = flag_of(a);
                    match allowed_of(flag) {
                        Some(allowed) => format!("{flag} ({allowed})"),
                        None => flag.to_string(),
                    }
                })
                .collect();
            format!("missing required argument {}", missing.join(", "))
        }
        ErrorKind::MissingSubcommand | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            format!("missing command: one of {COMMANDS} (bslip --help)")
        }
        ErrorKind::InvalidSubcommand => format!(
            "unknown command '{}': one of {COMMANDS}",
            echo(&first(ContextKind::InvalidSubcommand))
        ),
        ErrorKind::UnknownArgument => {
            let raw = first(ContextKind::InvalidArg);
            let arg = echo(&raw);
            match strings(e, ContextKind::SuggestedArg).first() {
                Some(s) => format!("unknown argument '{arg}' (did you mean '{}'?)", echo(s)),
                None if !raw.starts_with('-') => format!(
                    "unexpected value '{arg}': each flag takes one value (is the flag before it missing its value?)"
                ),
                None => format!("unknown argument '{arg}' (bslip <command> --help lists them)"),
            }
        }
        ErrorKind::ArgumentConflict => {
            let arg = flag_of(&first(ContextKind::InvalidArg)).to_string();
            let prior: Vec<String> = strings(e, ContextKind::PriorArg)
                .iter()
                .map(|a| flag_of(a).to_string())
                .collect();
            if prior.is_empty() || prior == [arg.clone()] {
                format!("{arg} is given more than once: allowed once")
            } else {
                format!("{arg} cannot be used with {}", prior.join(", "))
            }
        }
        _ => {
            // Any other clap error: its message up to the usage block, on one line.
            let text = e.render().to_string();
            let msg: Vec<&str> = text
                .lines()
                .take_while(|l| !l.trim().is_empty() && !l.starts_with("Usage:"))
                .map(str::trim)
                .collect();
            let msg = msg.join(" ");
            msg.strip_prefix("error: ").unwrap_or(&msg).to_string()
        }
    };
    line.replace(['\n', '\r'], " ")
}

/// The line for a value not among a flag's `valid` names: `--gait` says
/// that it is not a gait.
fn not_one_of(flag: &str, raw: &str, valid: &[String]) -> String {
    let not = match flag.strip_prefix("--") {
        Some(noun) => format!("not a {noun}; "),
        None => String::new(),
    };
    format!(
        "invalid {flag} '{}': {not}allowed values are {}",
        echo(raw),
        valid.join(", ")
    )
}

/// The line for a flag given without its value: `next` the flag that
/// follows it instead (none at the end), `valid` its names if it has them,
/// else `what` (its value's name and the command's help).
fn needs_value(flag: &str, next: Option<&str>, valid: &[String], what: &str) -> String {
    let is_param = ParamName::INPUTS
        .iter()
        .any(|n| flag.strip_prefix("--") == Some(n.as_str()));
    let allowed = match allowed_of(flag) {
        Some(a) if is_param => format!("allowed range is {a}"),
        Some(a) => format!("allowed: {a}"),
        None if !valid.is_empty() => format!("allowed values are {}", valid.join(", ")),
        None => what.to_string(),
    };
    match next {
        Some(next) => format!(
            "{flag} needs a value, but the flag '{}' follows it; {allowed}",
            echo(next)
        ),
        None => format!("{flag} needs a value; {allowed}"),
    }
}

/// A flag's value that clap would not see as one, found in the arguments
/// themselves when clap has refused them (it reports what comes after: the
/// `14000` of `--alpha --k 14000`, whose `--k` it took for α0's value, or
/// the `-i` of `--gait -inf`). The first of: a flag that takes a value
/// followed by another flag of its command or by nothing (the flag needs a
/// value), or a flag of named values (`--gait`) followed by a word with a
/// hyphen (not one of them).
pub fn value_line(cmd: &clap::Command, args: &[std::ffi::OsString]) -> Option<String> {
    let words: Vec<&str> = args.iter().map(|a| a.to_str()).collect::<Option<_>>()?;
    let sub = cmd.find_subcommand(words.get(1)?)?;
    let long = |word: &str| {
        let name = word.strip_prefix("--")?;
        sub.get_arguments().find(|a| a.get_long() == Some(name))
    };
    let is_flag = |word: &str| word == "-h" || word == "--help" || long(word).is_some();
    let mut i = 2;
    while i < words.len() {
        let word = words[i];
        if word == "--" {
            break;
        }
        let Some(a) = long(word).filter(|a| a.get_action().takes_values()) else {
            i += 1;
            continue;
        };
        let valid: Vec<String> = a
            .get_possible_values()
            .iter()
            .map(|v| v.get_name().to_string())
            .collect();
        let names: Vec<String> = a
            .get_value_names()
            .unwrap_or_default()
            .iter()
            .map(|n| n.to_string())
            .collect();
        let what = format!(
            "usage: {word} <{}> (bslip {} --help)",
            names.join(" "),
            sub.get_name()
        );
        match words.get(i + 1) {
            None => return Some(needs_value(word, None, &valid, &what)),
            Some(next) if is_flag(next) => {
                return Some(needs_value(word, Some(next), &valid, &what))
            }
            Some(next)
                if next.starts_with('-')
                    && !a.is_allow_hyphen_values_set()
                    && !valid.is_empty() =>
            {
                return Some(not_one_of(word, next, &valid))
            }
            Some(_) => i += 2,
        }
    }
    None
}
