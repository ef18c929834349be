//! The flags that more than one command takes: the body (m, l0, g), the
//! model parameters (α0, k, Es and the body), a basin's grid and its
//! attractors' Newton start.

use crate::failure::Failure;
use crate::usage::allowed::{DX_ALLOWED, MAX_RADIUS, RADIUS_ALLOWED, Y_ALLOWED};
use crate::usage::lines::param_line;
use crate::usage::parse::{coordinate, integer, number, param, positive, positive_up_to};
use bslip::model::plant::params::{Body, ParamName, Params};
use bslip::model::studies::basin::{BasinSettings, MAX_STEPS};
use bslip::model::studies::scan::Axis;
use clap::Args;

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

/// The grid and the rule of a basin: shared by `basin` and `figure basin`.
#[derive(Args, Debug, Clone, Copy)]
pub struct BasinGridArgs {
    /// Basin: Δx axis (m), FROM:TO:STEP or one value [default: ±l0 cos α0 in 101 values]; walking only. Bifurcation: the start state's Δx (with --y).
    #[arg(long, value_name = "FROM:TO:STEP", allow_hyphen_values = true, value_parser = coordinate("dx"))]
    pub dx: Option<Axis>,
    /// Basin: apex height axis y (m), FROM:TO:STEP or one value [default: y_TD to l0 (running: to Es/(m g)) in 101 values]. Bifurcation: the start state's y.
    #[arg(long, value_name = "FROM:TO:STEP", allow_hyphen_values = true, value_parser = coordinate("y"))]
    pub y: Option<Axis>,
    /// Basin: N, the most steps of the map per cell.
    #[arg(long, value_name = "N", default_value_t = BasinSettings::default().steps, allow_hyphen_values = true, value_parser = integer("steps", 1, MAX_STEPS))]
    pub steps: u32,
    /// Basin: distance to a stable fixed point that counts as arrived (units of l0).
    #[arg(long, value_name = "R", default_value_t = BasinSettings::default().radius, allow_hyphen_values = true, value_parser = positive_up_to(MAX_RADIUS, RADIUS_ALLOWED))]
    pub radius: f64,
}

/// A Newton start for a basin's attractors, used where the search finds no
/// stable fixed point (as `fixed-points --dx --y`; a basin's `--dx`/`--y`
/// are its grid).
#[derive(Args, Debug, Clone, Copy)]
pub struct StartArgs {
    /// Attractors: a Newton start's Δx (m), used where the search finds no stable fixed point (walking; with --start-y).
    #[arg(long = "start-dx", value_name = "M", allow_hyphen_values = true, requires = "start_y", value_parser = number(DX_ALLOWED))]
    pub start_dx: Option<f64>,
    /// Attractors: a Newton start's apex height y (m), used where the search finds no stable fixed point.
    #[arg(long = "start-y", value_name = "M", allow_hyphen_values = true, value_parser = positive(Y_ALLOWED))]
    pub start_y: Option<f64>,
}
