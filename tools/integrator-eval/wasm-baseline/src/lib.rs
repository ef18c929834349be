//! wasm size probe, the floor: no integrator, one evaluation of bslip's
//! right-hand side at the walking apex, through the same signature as the
//! two integrating probes.

use bslip::model::dynamics::{derivative, Feet};
use bslip::model::params::Params;
use wasm_bindgen::prelude::*;

const FEET: Feet = [Some(0.0), None];

/// `[0, d/dt (x, y, vx, vy)]` at the apex; NaNs for invalid parameters.
#[wasm_bindgen]
pub fn touchdown(alpha_deg: f64, k: f64, energy: f64, y_apex: f64, tol: f64) -> Box<[f64]> {
    let nan = vec![f64::NAN; 5].into_boxed_slice();
    let Ok(p) = Params::paper(alpha_deg, k, energy) else {
        return nan;
    };
    let (m, l0, g) = (p.mass(), p.leg_length(), p.gravity());
    let vx = (2.0 * energy / m - (k / m) * (l0 - y_apex) * (l0 - y_apex) - 2.0 * g * y_apex).sqrt();
    let d = derivative(&p, &FEET, &[0.0, y_apex, vx, 0.0]);
    vec![tol * 0.0, d[0], d[1], d[2], d[3]].into_boxed_slice()
}
