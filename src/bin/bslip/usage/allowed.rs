//! The allowed values of the flags, in the words that `--help` and the
//! error lines use (the model's parameters state theirs:
//! `ParamName::allowed`).

use bslip::model::plant::params::ParamName;

/// The commands, for the line that asks for one.
pub const COMMANDS: &str = "fixed-points, step, pattern, scan, basin, figure, continue, boundaries";

/// The allowed apex heights of `step` and `continue`, in words.
pub const Y_ALLOWED: &str = "y >= y_TD = l0 sin(alpha) m (walking: dx^2 + y^2 <= l0^2)";
/// The allowed Δx of `step` and `continue`, in words.
pub const DX_ALLOWED: &str = "a finite number of metres with dx^2 + y^2 <= l0^2";
/// The allowed values of `--to` (`continue`, `figure bifurcation`), in words.
pub const TO_ALLOWED: &str = "a value of the varied parameter in its range, other than the start";
/// The allowed Δx axis of a basin, in words.
pub const DX_AXIS_ALLOWED: &str = "FROM:TO:STEP or one value, finite numbers of metres";
/// The allowed y axis of a basin, in words.
pub const Y_AXIS_ALLOWED: &str = "FROM:TO:STEP or one value, every y > 0 m";
/// The allowed capture radius of a basin, in words.
pub const RADIUS_ALLOWED: &str = "0 < radius <= 0.1 (units of l0)";
/// The largest capture radius of a basin (units of l0): a cell that lies
/// within it counts as arrived before its first step, so a radius of the
/// whole section would count cells whose first step fails.
pub const MAX_RADIUS: f64 = 0.1;
/// The allowed form of a window flag of `boundaries`, in words.
pub const RANGE_ALLOWED: &str = "FROM:TO with FROM < TO";
/// The figures of `bslip figure`, in words.
pub const FIGURES_ALLOWED: &str = "3, 4a, 4b, basin or bifurcation";

/// The allowed values of a flag as `--help` would state them, for the line
/// that says the flag is missing.
pub fn allowed_of(flag: &str) -> Option<&'static str> {
    let name = flag.trim_start_matches('-');
    ParamName::INPUTS
        .into_iter()
        .find(|n| n.as_str() == name)
        .map(|n| n.allowed())
        .or(match name {
            "y" => Some(Y_ALLOWED),
            "dx" => Some(DX_ALLOWED),
            "out" => Some("a file to write"),
            "<WHICH>" => Some(FIGURES_ALLOWED),
            "vary" => Some("alpha, k or energy"),
            "to" => Some(TO_ALLOWED),
            _ => None,
        })
}
