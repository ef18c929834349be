//! An apex as the commands print it ([`ApexOut`]), and the line refusing
//! one that cannot start a step ([`apex_line`]), named by its flags
//! ([`ApexFlags`]): `step`'s start, `fixed-points`' and `basin`'s Newton
//! starts.

use crate::output::numbers::{at_least, short};
use bslip::format::Compact;
use bslip::model::plant::apex::ApexError;
use serde::Serialize;

/// An apex as printed: Δx (walking only) and y (m).
#[derive(Clone, Copy, Serialize)]
pub struct ApexOut {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dx: Option<f64>,
    pub y: f64,
}

/// The flags that give an apex: Δx and y.
#[derive(Clone, Copy)]
pub struct ApexFlags {
    pub dx: &'static str,
    pub y: &'static str,
}

impl ApexFlags {
    /// `--dx`, `--y` (`step`, `fixed-points`).
    pub const PLAIN: ApexFlags = ApexFlags {
        dx: "--dx",
        y: "--y",
    };
    /// `--start-dx`, `--start-y` (`basin`, whose `--dx`/`--y` are its grid).
    pub const START: ApexFlags = ApexFlags {
        dx: "--start-dx",
        y: "--start-y",
    };
}

/// The line of an apex that cannot start a step, naming its `flags` and
/// what they must satisfy (the user's numbers as given, the model's in
/// short form).
pub fn apex_line(e: &ApexError, start: ApexOut, flags: ApexFlags) -> String {
    let (fdx, fy) = (flags.dx, flags.y);
    let y = Compact(start.y);
    let at = match start.dx {
        Some(dx) => format!("{fdx} {} {fy} {y}", Compact(dx)),
        None => format!("{fy} {y}"),
    };
    match *e {
        ApexError::NotFinite => format!("invalid {at}: allowed values are finite numbers"),
        ApexError::BelowGround { .. } => format!("invalid {fy} {y}: allowed range is y > 0 m"),
        ApexError::LegTooLong { length, l0 } => format!(
            "invalid {at}: the stance leg sqrt(dx^2 + y^2) = {} m exceeds l0 = {} m; allowed range is dx^2 + y^2 <= l0^2",
            at_least(length),
            Compact(l0)
        ),
        ApexError::BelowTouchdown { y_td, .. } => format!(
            "invalid {fy} {y}: allowed range is y >= y_TD = l0 sin(alpha) = {} m",
            at_least(y_td)
        ),
        ApexError::EnergyTooLow { energy, needed } => format!(
            "invalid {at}: the potential and spring energy there, {} J, leave nothing of --energy {} J for the speed; allowed range is m g y + k (l0 - sqrt(dx^2 + y^2))^2 / 2 < energy",
            short(needed),
            Compact(energy)
        ),
    }
}
