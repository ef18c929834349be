//! Continuous dynamics of the bipedal spring–mass model (paper, appendix a).
//!
//! The body is a point mass at the COM `(x, y)`; each leg in stance is a
//! massless linear spring from its foot point `(x_f, 0)` to the COM. The force
//! of one stance leg on the COM is `F = k (l0 / l − 1) (x − x_f, y)` with
//! `l = |(x − x_f, y)|`; swing legs exert none.

use super::params::Params;
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// One of the two legs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Leg {
    /// Drawn black in the paper's figure 2.
    Left,
    /// Drawn white in the paper's figure 2.
    Right,
}

impl Leg {
    /// The other leg.
    pub fn other(self) -> Leg {
        match self {
            Leg::Left => Leg::Right,
            Leg::Right => Leg::Left,
        }
    }
    /// 0 for left, 1 for right.
    pub fn index(self) -> usize {
        match self {
            Leg::Left => 0,
            Leg::Right => 1,
        }
    }
    /// Both legs, left first.
    pub const BOTH: [Leg; 2] = [Leg::Left, Leg::Right];
}

/// Position and velocity of the COM.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// COM position (m); y is the height above ground.
    pub pos: DVec2,
    /// COM velocity (m/s).
    pub vel: DVec2,
}

impl State {
    /// Packs into the integrator's vector `[x, y, vx, vy]`.
    pub fn to_array(self) -> [f64; 4] {
        [self.pos.x, self.pos.y, self.vel.x, self.vel.y]
    }
    /// Unpacks the integrator's vector `[x, y, vx, vy]`.
    pub fn from_array(v: [f64; 4]) -> State {
        State {
            pos: DVec2::new(v[0], v[1]),
            vel: DVec2::new(v[2], v[3]),
        }
    }
}

/// Foot points of the stance legs: `Some(x_f)` in stance, `None` in swing.
pub type Feet = [Option<f64>; 2];

/// Force (N) of one stance leg with foot at `(foot, 0)` on the COM at `pos`.
#[inline]
pub fn leg_force(p: &Params, pos: DVec2, foot: f64) -> DVec2 {
    let d = DVec2::new(pos.x - foot, pos.y);
    let l = d.length();
    d * (p.stiffness() * (p.leg_length() / l - 1.0))
}

/// Length (m) of a stance leg with foot at `(foot, 0)`.
#[inline]
pub fn leg_length(pos: DVec2, foot: f64) -> f64 {
    DVec2::new(pos.x - foot, pos.y).length()
}

/// Time derivative of `[x, y, vx, vy]` for the given stance feet (appendix a):
/// `m ẍ = Σ F_x`, `m ÿ = Σ F_y − m g`.
#[inline]
pub fn derivative(p: &Params, feet: &Feet, s: &[f64; 4]) -> [f64; 4] {
    let pos = DVec2::new(s[0], s[1]);
    let k_per_m = p.stiffness() / p.mass();
    let mut acc = DVec2::new(0.0, -p.gravity());
    for foot in feet.iter().flatten() {
        let d = DVec2::new(pos.x - foot, pos.y);
        acc += d * (k_per_m * (p.leg_length() / d.length() - 1.0));
    }
    [s[2], s[3], acc.x, acc.y]
}

/// Energies (J) of a state; the gravitational reference is the ground.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Energies {
    /// Forward kinetic energy ½ m vx².
    pub kinetic_x: f64,
    /// Vertical kinetic energy ½ m vy².
    pub kinetic_y: f64,
    /// Gravitational potential energy m g y.
    pub potential: f64,
    /// Elastic energy ½ k (l0 − l)² of each stance leg (left, right).
    pub elastic: [f64; 2],
}

impl Energies {
    /// The system energy Es: the sum of all terms.
    pub fn total(&self) -> f64 {
        self.kinetic_x + self.kinetic_y + self.potential + self.elastic[0] + self.elastic[1]
    }
}

/// The energies of `state` with stance feet `feet`.
pub fn energies(p: &Params, feet: &Feet, state: &State) -> Energies {
    let m = p.mass();
    let mut elastic = [0.0; 2];
    for (e, foot) in elastic.iter_mut().zip(feet) {
        if let Some(f) = foot {
            let c = p.leg_length() - leg_length(state.pos, *f);
            *e = 0.5 * p.stiffness() * c * c;
        }
    }
    Energies {
        kinetic_x: 0.5 * m * state.vel.x * state.vel.x,
        kinetic_y: 0.5 * m * state.vel.y * state.vel.y,
        potential: m * p.gravity() * state.pos.y,
        elastic,
    }
}

/// Ground reaction force (N) under each leg: the reaction to the leg force on
/// the COM, i.e. the same vector (the legs are massless). Zero in swing.
pub fn ground_reaction(p: &Params, feet: &Feet, pos: DVec2) -> [DVec2; 2] {
    let mut out = [DVec2::ZERO; 2];
    for (o, foot) in out.iter_mut().zip(feet) {
        if let Some(f) = foot {
            *o = leg_force(p, pos, *f);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn force_is_along_leg_and_zero_at_rest_length() {
        let p = Params::paper(69.0, 14_000.0, 816.0).unwrap();
        let rest = DVec2::new(0.6, 0.8); // |rest| = 1 = l0
        assert!(leg_force(&p, rest, 0.0).length() < 1e-9);
        let pos = DVec2::new(0.3, 0.9);
        let f = leg_force(&p, pos, 0.0);
        assert!(f.perp_dot(pos).abs() < 1e-9, "force along the leg");
        let l = pos.length();
        assert!((f.length() - p.stiffness() * (1.0 - l)).abs() < 1e-9);
    }

    #[test]
    fn derivative_is_minus_gradient_of_potential() {
        // Independent check: central differences of the potential energy.
        let p = Params::paper(69.0, 14_000.0, 816.0).unwrap();
        let feet: Feet = [Some(-0.2), Some(0.25)];
        let s = [0.01, 0.93, 1.1, -0.1];
        let pot = |x: f64, y: f64| {
            let st = State::from_array([x, y, 0.0, 0.0]);
            let e = energies(&p, &feet, &st);
            e.potential + e.elastic[0] + e.elastic[1]
        };
        let h = 1e-6;
        let gx = (pot(s[0] + h, s[1]) - pot(s[0] - h, s[1])) / (2.0 * h);
        let gy = (pot(s[0], s[1] + h) - pot(s[0], s[1] - h)) / (2.0 * h);
        let d = derivative(&p, &feet, &s);
        assert!((d[2] + gx / p.mass()).abs() < 1e-6);
        assert!((d[3] + gy / p.mass()).abs() < 1e-6);
        assert_eq!([d[0], d[1]], [s[2], s[3]]);
    }
}
