//! Apex states: where a step starts (appendix b, d).
//!
//! At an apex the COM moves horizontally (vy = 0), and vx follows from the
//! system energy: a walking apex in single support is the pair (Δx, y), a
//! running apex in flight the height y. A pair that cannot be an apex is an
//! [`ApexError`].

use super::dynamics::State;
use super::params::Params;
use glam::DVec2;
use serde::{Deserialize, Serialize};
use std::fmt;

/// A walking apex state (appendix b).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WalkingApex {
    /// Δx = x_COM − x_foot of the stance leg (m); positive when the COM is ahead.
    pub dx: f64,
    /// Apex height y (m).
    pub y: f64,
}

/// Why an apex state cannot start a step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum ApexError {
    /// Δx or y is NaN or infinite.
    NotFinite,
    /// y ≤ 0: the COM is not above the ground.
    BelowGround {
        /// The apex height (m).
        y: f64,
    },
    /// The stance leg would be longer than its rest length.
    LegTooLong {
        /// Leg length sqrt(Δx² + y²) (m).
        length: f64,
        /// Rest length l0 (m).
        l0: f64,
    },
    /// An apex below the touchdown height y_TD: the swing leg would be in the ground.
    BelowTouchdown {
        /// The apex height (m).
        y: f64,
        /// y_TD (m).
        y_td: f64,
    },
    /// The energy does not cover the potential and elastic energy at this state.
    EnergyTooLow {
        /// Es (J).
        energy: f64,
        /// Potential + elastic energy at the apex (J).
        needed: f64,
    },
}

impl fmt::Display for ApexError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ApexError::NotFinite => write!(f, "apex state must be finite numbers"),
            ApexError::BelowGround { y } => write!(f, "invalid y = {y}: allowed range is y > 0 m"),
            ApexError::LegTooLong { length, l0 } => write!(
                f,
                "invalid apex: stance leg length sqrt(dx^2 + y^2) = {length} m exceeds l0 = {l0} m"
            ),
            ApexError::BelowTouchdown { y, y_td } => write!(
                f,
                "invalid y = {y}: an apex needs y >= y_TD = l0 sin(alpha) = {y_td} m"
            ),
            ApexError::EnergyTooLow { energy, needed } => write!(
                f,
                "invalid apex: energy {energy} J is below the {needed} J of potential and spring energy there"
            ),
        }
    }
}

impl std::error::Error for ApexError {}

/// The COM state of a walking apex: stance foot at x = 0, vx from Es (appendix b).
pub fn walking_start(p: &Params, apex: WalkingApex) -> Result<State, ApexError> {
    apex_state(p, apex.dx, Some(0.0), apex.y)
}

/// The COM state of a running apex at x = 0 in flight.
pub fn running_start(p: &Params, y: f64) -> Result<State, ApexError> {
    apex_state(p, 0.0, None, y)
}

/// The COM state of an apex at `(x, y)` with `vy = 0` and `vx > 0` from the
/// system energy: in single support on a foot at `foot`, or in flight (`None`).
pub fn apex_state(p: &Params, x: f64, foot: Option<f64>, y: f64) -> Result<State, ApexError> {
    if !x.is_finite() || !y.is_finite() || foot.is_some_and(|f| !f.is_finite()) {
        return Err(ApexError::NotFinite);
    }
    if y <= 0.0 {
        return Err(ApexError::BelowGround { y });
    }
    // Below y_TD the swing leg would already be through the ground.
    if y < p.touchdown_height() {
        return Err(ApexError::BelowTouchdown {
            y,
            y_td: p.touchdown_height(),
        });
    }
    let elastic = match foot {
        Some(f) => {
            let length = (x - f).hypot(y);
            if length > p.leg_length() {
                return Err(ApexError::LegTooLong {
                    length,
                    l0: p.leg_length(),
                });
            }
            let c = p.leg_length() - length;
            0.5 * p.stiffness() * c * c
        }
        None => 0.0,
    };
    let needed = elastic + p.body_weight() * y;
    let vx2 = 2.0 * (p.energy() - needed) / p.mass();
    if vx2.is_nan() || vx2 <= 0.0 {
        return Err(ApexError::EnergyTooLow {
            energy: p.energy(),
            needed,
        });
    }
    Ok(State {
        pos: DVec2::new(x, y),
        vel: DVec2::new(vx2.sqrt(), 0.0),
    })
}
