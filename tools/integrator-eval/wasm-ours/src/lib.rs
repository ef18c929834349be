//! wasm size probe: bslip's `Hybrid` (hand-written DOP853, Hermite screen,
//! dense output, Illinois root finder) from the walking apex to touchdown.

use bslip::model::dynamics::{Leg, State};
use bslip::model::events::{Contacts, EventKind};
use bslip::model::hybrid::{Hybrid, SolverConfig, Stop};
use bslip::model::params::Params;
use wasm_bindgen::prelude::*;

/// `[t, x, y, vx, vy]` at the first event after the apex at height `y_apex`
/// (stance foot at 0, vy = 0, vx from the energy); NaNs when there is none.
#[wasm_bindgen]
pub fn touchdown(alpha_deg: f64, k: f64, energy: f64, y_apex: f64, tol: f64) -> Box<[f64]> {
    let nan = vec![f64::NAN; 5].into_boxed_slice();
    let Ok(p) = Params::paper(alpha_deg, k, energy) else {
        return nan;
    };
    let (m, l0, g) = (p.mass(), p.leg_length(), p.gravity());
    let vx = (2.0 * energy / m - (k / m) * (l0 - y_apex) * (l0 - y_apex) - 2.0 * g * y_apex).sqrt();
    let start = State::from_array([0.0, y_apex, vx, 0.0]);
    let cfg = SolverConfig::default().with_tol(tol);
    let mut h = Hybrid::new(
        p,
        cfg,
        start,
        Contacts::single(Leg::Left, 0.0),
        Some(EventKind::Apex),
    );
    match h.run_until(30.0 * p.time_scale(), &mut |_| {}) {
        Ok(Stop::Event(e)) => {
            let s = e.state.to_array();
            vec![e.time, s[0], s[1], s[2], s[3]].into_boxed_slice()
        }
        _ => nan,
    }
}
