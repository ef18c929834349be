//! The one line on stderr that an argument clap refuses becomes (exit code
//! 2): the flag, what was wrong and the allowed values. clap's own
//! rendering spans several lines (a list of missing arguments, a usage
//! block, tips).

use crate::usage::allowed::{allowed_of, COMMANDS};
use crate::usage::lines::{basin_error_line, scan_error_line};
use crate::usage::parse::echo;
use bslip::model::plant::params::ParamName;
use bslip::model::studies::basin::BasinError;
use bslip::model::studies::scan::ScanError;
use clap::error::{ContextKind, ContextValue, ErrorKind};
use std::error::Error as _;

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
                (Some(scan), _) => scan_error_line(scan, &|_| flag.to_string()),
                (None, Some(basin)) => basin_error_line(basin, &raw),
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
    // The thing a flag names (`--vary` names a parameter, not "a vary").
    let noun = |flag: &str| match flag {
        "vary" => "parameter to vary".to_string(),
        "show" => "quantity to show".to_string(),
        other => other.replace('-', " "),
    };
    let not = match flag.strip_prefix("--") {
        Some(name) => format!("not a {}; ", noun(name)),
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
