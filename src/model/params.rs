//! Model parameters (paper §2) and their validation.
//!
//! A [`Params`] value is always valid: the only way to build one is
//! [`Params::new`], which checks every field and names the first bad one in a
//! [`ParamError`].

use serde::{Deserialize, Serialize};
use std::fmt;

/// Default body mass m (kg), paper §2.
pub const DEFAULT_MASS: f64 = 80.0;
/// Default leg rest length l0 (m), paper §2.
pub const DEFAULT_LEG_LENGTH: f64 = 1.0;
/// Default gravitational acceleration g (m/s²), paper §2.
pub const DEFAULT_GRAVITY: f64 = 9.81;

/// The raw, unvalidated parameter set as a user states it (angle in degrees).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParamSpec {
    /// Angle of attack α0 of the swing leg to the ground, in degrees.
    pub alpha0_deg: f64,
    /// Leg stiffness k in N/m.
    pub stiffness: f64,
    /// System energy Es in J (kinetic + gravitational + elastic; ground level y = 0).
    pub energy: f64,
    /// Body mass m in kg.
    pub mass: f64,
    /// Leg rest length l0 in m.
    pub leg_length: f64,
    /// Gravitational acceleration g in m/s².
    pub gravity: f64,
}

impl ParamSpec {
    /// A spec with the paper's m, l0 and g.
    pub fn new(alpha0_deg: f64, stiffness: f64, energy: f64) -> Self {
        ParamSpec {
            alpha0_deg,
            stiffness,
            energy,
            mass: DEFAULT_MASS,
            leg_length: DEFAULT_LEG_LENGTH,
            gravity: DEFAULT_GRAVITY,
        }
    }
}

/// Which parameter was rejected.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ParamName {
    /// α0
    Alpha0,
    /// k
    Stiffness,
    /// Es
    Energy,
    /// m
    Mass,
    /// l0
    LegLength,
    /// g
    Gravity,
}

impl ParamName {
    /// The name as used by the CLI and the page.
    pub fn as_str(self) -> &'static str {
        match self {
            ParamName::Alpha0 => "alpha",
            ParamName::Stiffness => "k",
            ParamName::Energy => "energy",
            ParamName::Mass => "mass",
            ParamName::LegLength => "leg-length",
            ParamName::Gravity => "gravity",
        }
    }

    /// The allowed range, in words with units.
    pub fn allowed(self) -> &'static str {
        match self {
            ParamName::Alpha0 => "0 < alpha < 90 deg",
            ParamName::Stiffness => "k > 0 N/m",
            ParamName::Energy => "energy > 0 J",
            ParamName::Mass => "mass > 0 kg",
            ParamName::LegLength => "leg-length > 0 m",
            ParamName::Gravity => "gravity > 0 m/s^2",
        }
    }
}

/// A parameter outside its allowed range (or not a finite number).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParamError {
    /// The rejected parameter.
    pub name: ParamName,
    /// The value given.
    pub value: f64,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid {} = {}: allowed range is {}",
            self.name.as_str(),
            self.value,
            self.name.allowed()
        )
    }
}

impl std::error::Error for ParamError {}

/// A validated parameter set. Angles are stored in radians.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Params {
    spec: ParamSpec,
    alpha0: f64,
    touchdown_height: f64,
    touchdown_offset: f64,
}

impl Params {
    /// Validates `spec`: every value finite; m, l0, g, k, Es > 0; 0° < α0 < 90°.
    pub fn new(spec: ParamSpec) -> Result<Params, ParamError> {
        let checks = [
            (
                ParamName::Alpha0,
                spec.alpha0_deg,
                spec.alpha0_deg > 0.0 && spec.alpha0_deg < 90.0,
            ),
            (ParamName::Stiffness, spec.stiffness, spec.stiffness > 0.0),
            (ParamName::Energy, spec.energy, spec.energy > 0.0),
            (ParamName::Mass, spec.mass, spec.mass > 0.0),
            (ParamName::LegLength, spec.leg_length, spec.leg_length > 0.0),
            (ParamName::Gravity, spec.gravity, spec.gravity > 0.0),
        ];
        for (name, value, ok) in checks {
            if !value.is_finite() || !ok {
                return Err(ParamError { name, value });
            }
        }
        let alpha0 = spec.alpha0_deg.to_radians();
        Ok(Params {
            spec,
            alpha0,
            touchdown_height: spec.leg_length * alpha0.sin(),
            touchdown_offset: spec.leg_length * alpha0.cos(),
        })
    }

    /// The paper's defaults (m = 80 kg, l0 = 1 m, g = 9.81 m/s²) with α0 in degrees, k in N/m, Es in J.
    pub fn paper(alpha0_deg: f64, stiffness: f64, energy: f64) -> Result<Params, ParamError> {
        Params::new(ParamSpec::new(alpha0_deg, stiffness, energy))
    }

    /// The spec this was built from.
    pub fn spec(&self) -> ParamSpec {
        self.spec
    }
    /// α0 in radians.
    pub fn alpha0(&self) -> f64 {
        self.alpha0
    }
    /// α0 in degrees.
    pub fn alpha0_deg(&self) -> f64 {
        self.spec.alpha0_deg
    }
    /// k in N/m.
    pub fn stiffness(&self) -> f64 {
        self.spec.stiffness
    }
    /// Es in J.
    pub fn energy(&self) -> f64 {
        self.spec.energy
    }
    /// m in kg.
    pub fn mass(&self) -> f64 {
        self.spec.mass
    }
    /// l0 in m.
    pub fn leg_length(&self) -> f64 {
        self.spec.leg_length
    }
    /// g in m/s².
    pub fn gravity(&self) -> f64 {
        self.spec.gravity
    }
    /// Body weight m g in N.
    pub fn body_weight(&self) -> f64 {
        self.spec.mass * self.spec.gravity
    }
    /// Touchdown height y_TD = l0 sin α0 (paper §2).
    pub fn touchdown_height(&self) -> f64 {
        self.touchdown_height
    }
    /// Horizontal distance l0 cos α0 from the COM to a landing foot.
    pub fn touchdown_offset(&self) -> f64 {
        self.touchdown_offset
    }
    /// Dimensionless stiffness k̂ = k l0 / (m g) (paper §3).
    pub fn k_hat(&self) -> f64 {
        self.spec.stiffness * self.spec.leg_length / self.body_weight()
    }
    /// Dimensionless energy Ês = Es / (m g l0) (paper §3).
    pub fn energy_hat(&self) -> f64 {
        self.spec.energy / (self.body_weight() * self.spec.leg_length)
    }
    /// Natural time scale sqrt(l0 / g) in s.
    pub fn time_scale(&self) -> f64 {
        (self.spec.leg_length / self.spec.gravity).sqrt()
    }
    /// The same parameters with another energy (still valid if `energy` is).
    pub fn with_energy(&self, energy: f64) -> Result<Params, ParamError> {
        Params::new(ParamSpec {
            energy,
            ..self.spec
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_each_bad_field_by_name() {
        let good = ParamSpec::new(69.0, 14_000.0, 816.0);
        type Breaker = fn(&mut ParamSpec);
        let cases: [(Breaker, ParamName); 12] = [
            (|s| s.alpha0_deg = 0.0, ParamName::Alpha0),
            (|s| s.alpha0_deg = 90.0, ParamName::Alpha0),
            (|s| s.alpha0_deg = f64::NAN, ParamName::Alpha0),
            (|s| s.stiffness = -1.0, ParamName::Stiffness),
            (|s| s.stiffness = f64::INFINITY, ParamName::Stiffness),
            (|s| s.energy = 0.0, ParamName::Energy),
            (|s| s.mass = 0.0, ParamName::Mass),
            (|s| s.mass = f64::NAN, ParamName::Mass),
            (|s| s.leg_length = -0.5, ParamName::LegLength),
            (|s| s.leg_length = f64::NEG_INFINITY, ParamName::LegLength),
            (|s| s.gravity = 0.0, ParamName::Gravity),
            (|s| s.gravity = f64::NAN, ParamName::Gravity),
        ];
        for (break_it, name) in cases {
            let mut spec = good;
            break_it(&mut spec);
            let err = Params::new(spec).unwrap_err();
            assert_eq!(err.name, name);
            let text = err.to_string();
            assert!(text.contains(name.as_str()), "{text}");
            assert!(text.contains(name.allowed()), "{text}");
        }
        assert!(Params::new(good).is_ok());
    }

    #[test]
    fn dimensionless_groups() {
        let p = Params::paper(69.0, 14_000.0, 816.0).unwrap();
        assert!((p.k_hat() - 14_000.0 / (80.0 * 9.81)).abs() < 1e-12);
        assert!((p.energy_hat() - 816.0 / (80.0 * 9.81)).abs() < 1e-12);
        let y_td = p.touchdown_height();
        let off = p.touchdown_offset();
        assert!((y_td.hypot(off) - 1.0).abs() < 1e-15);
    }
}
