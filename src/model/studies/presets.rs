//! The literature's parameter sets: the walking examples A, B and C of the
//! paper's figure 3 (Geyer, Seyfarth & Blickhan 2006; m = 80 kg, l0 = 1 m,
//! g = 9.81 m/s², Es = 816 J) and a point of the stable running domain of
//! its figure 4a (spring–mass running, Seyfarth et al. 2002: about 5 m/s).
//! One table for the CLI, the page and the tests.

use crate::model::maps::gait::Gait;
use crate::model::plant::params::{Body, ParamError, ParamSpec, Params};

/// A named parameter set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Preset {
    /// Its name: `A`, `B`, `C` or `running` (in the URL, on the buttons).
    pub name: &'static str,
    /// α0 (deg).
    pub alpha_deg: f64,
    /// k (N/m).
    pub stiffness: f64,
    /// Es (J).
    pub energy: f64,
    /// The gait it shows.
    pub gait: Gait,
    /// What it is, in a few words.
    pub description: &'static str,
}

impl Preset {
    /// The spec with the paper's body (m, l0, g).
    pub fn spec(&self) -> ParamSpec {
        ParamSpec::new(self.alpha_deg, self.stiffness, self.energy)
    }
    /// The parameters with the paper's body.
    pub fn params(&self) -> Params {
        Params::new(self.spec()).expect("the presets are valid")
    }
    /// The parameters with another body (m, l0, g).
    pub fn params_with(&self, body: Body) -> Result<Params, ParamError> {
        Params::new(body.spec(self.alpha_deg, self.stiffness, self.energy))
    }
}

/// Example A: symmetric, double-peak vertical GRF (figure 3A).
pub const A: Preset = Preset {
    name: "A",
    alpha_deg: 69.0,
    stiffness: 14_000.0,
    energy: 816.0,
    gait: Gait::Walking,
    description: "symmetric walking, M-shaped vertical force",
};

/// Example B: asymmetric, first GRF peak higher (figure 3B).
pub const B: Preset = Preset {
    name: "B",
    alpha_deg: 73.0,
    stiffness: 14_000.0,
    energy: 816.0,
    gait: Gait::Walking,
    description: "asymmetric walking, first force peak higher",
};

/// Example C: symmetric, small amplitude, flat force pattern (figure 3C).
pub const C: Preset = Preset {
    name: "C",
    alpha_deg: 76.5,
    stiffness: 20_000.0,
    energy: 816.0,
    gait: Gait::Walking,
    description: "flat walking, small vertical excursion",
};

/// Spring–mass running at about 5 m/s.
pub const RUNNING: Preset = Preset {
    name: "running",
    alpha_deg: 68.0,
    stiffness: 20_000.0,
    energy: 1785.0,
    gait: Gait::Running,
    description: "spring-mass running at about 5 m/s",
};

/// Every preset, in the order of the buttons.
pub const PRESETS: [Preset; 4] = [A, B, C, RUNNING];

/// The walking examples of figure 3.
pub const FIGURE_3: [Preset; 3] = [A, B, C];

/// The preset called `name` (case-insensitive).
pub fn preset(name: &str) -> Option<Preset> {
    PRESETS
        .iter()
        .copied()
        .find(|p| p.name.eq_ignore_ascii_case(name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_are_valid_and_found_by_name() {
        for p in PRESETS {
            assert_eq!(preset(p.name), Some(p));
            assert_eq!(preset(&p.name.to_uppercase()), Some(p));
            let params = p.params();
            assert_eq!(params.alpha0_deg(), p.alpha_deg);
            assert_eq!(params.energy(), p.energy);
        }
        assert_eq!(preset("D"), None);
        assert!(FIGURE_3.iter().all(|p| p.gait == Gait::Walking));
    }
}
