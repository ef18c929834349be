//! The parameters a derivative or a continuation can vary: the angle of
//! attack α0, the leg stiffness k and the system energy Es (paper §3: with
//! m, l0 and g fixed, the model's three independent parameters).
//!
//! Each is measured in the unit the CLI and the page use: α0 in degrees,
//! k in N/m, Es in J. Derivatives by a parameter ([`super::sensitivity`])
//! are per that unit.

use crate::model::plant::params::{ParamError, ParamName, ParamSpec, Params};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// A parameter of the model that can be varied.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Param {
    /// The angle of attack α0 (degrees).
    Alpha0,
    /// The leg stiffness k (N/m).
    Stiffness,
    /// The system energy Es (J).
    Energy,
}

impl Param {
    /// The three, in the order of the CLI's flags.
    pub const ALL: [Param; 3] = [Param::Alpha0, Param::Stiffness, Param::Energy];

    /// The name of its flag (`alpha`, `k`, `energy`), as [`ParamName::as_str`].
    pub fn as_str(self) -> &'static str {
        self.name().as_str()
    }

    /// The input of a [`ParamSpec`] it is.
    pub fn name(self) -> ParamName {
        match self {
            Param::Alpha0 => ParamName::Alpha0,
            Param::Stiffness => ParamName::Stiffness,
            Param::Energy => ParamName::Energy,
        }
    }

    /// Its symbol in words and figures: `α0`, `k`, `Es`.
    pub fn symbol(self) -> &'static str {
        match self {
            Param::Alpha0 => "α0",
            Param::Stiffness => "k",
            Param::Energy => "Es",
        }
    }

    /// Its unit: `deg`, `N/m`, `J`.
    pub fn unit(self) -> &'static str {
        match self {
            Param::Alpha0 => "deg",
            Param::Stiffness => "N/m",
            Param::Energy => "J",
        }
    }

    /// Its value in `p` (α0 in degrees).
    pub fn value(self, p: &Params) -> f64 {
        match self {
            Param::Alpha0 => p.alpha0_deg(),
            Param::Stiffness => p.stiffness(),
            Param::Energy => p.energy(),
        }
    }

    /// `spec` with this parameter set to `value`.
    pub fn set(self, spec: ParamSpec, value: f64) -> ParamSpec {
        let mut s = spec;
        match self {
            Param::Alpha0 => s.alpha0_deg = value,
            Param::Stiffness => s.stiffness = value,
            Param::Energy => s.energy = value,
        }
        s
    }

    /// `p` with this parameter set to `value`, validated.
    pub fn with(self, p: &Params, value: f64) -> Result<Params, ParamError> {
        Params::new(self.set(p.spec(), value))
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A parameter name that is not one of `alpha`, `k`, `energy`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownParam {
    /// The name given.
    pub name: String,
}

impl fmt::Display for UnknownParam {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown parameter {:?}: expected alpha, k or energy",
            self.name
        )
    }
}

impl std::error::Error for UnknownParam {}

impl FromStr for Param {
    type Err = UnknownParam;
    fn from_str(s: &str) -> Result<Param, UnknownParam> {
        Param::ALL
            .into_iter()
            .find(|p| p.as_str() == s)
            .ok_or_else(|| UnknownParam {
                name: s.to_string(),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_values_and_setting() {
        let p = Params::paper(69.0, 14_000.0, 816.0).unwrap();
        for (param, v, new) in [
            (Param::Alpha0, 69.0, 70.5),
            (Param::Stiffness, 14_000.0, 15_000.0),
            (Param::Energy, 816.0, 820.0),
        ] {
            assert_eq!(param.value(&p), v);
            assert_eq!(param.as_str().parse::<Param>(), Ok(param));
            let q = param.with(&p, new).unwrap();
            assert_eq!(param.value(&q), new);
            // The others are unchanged.
            for other in Param::ALL.into_iter().filter(|o| *o != param) {
                assert_eq!(other.value(&q), other.value(&p));
            }
        }
        assert!(Param::Alpha0.with(&p, 90.0).is_err());
        assert!("mass".parse::<Param>().is_err());
    }
}
