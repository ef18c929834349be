//! wasm size probe: `differential-equations` DOP853 with its own event
//! location (`EventSolout`, Brent–Dekker on the interpolant) from the walking
//! apex to touchdown. bslip supplies only `Params` and the right-hand side.

use bslip::model::dynamics::{derivative, Feet};
use bslip::model::params::Params;
use differential_equations::ode::{solve_ode, ODE};
use differential_equations::prelude::ExplicitRungeKutta;
use differential_equations::solout::{CrossingDirection, Event, EventConfig, EventSolout};
use differential_equations::status::Status;
use wasm_bindgen::prelude::*;

const FEET: Feet = [Some(0.0), None];

struct SingleSupport {
    p: Params,
    y_td: f64,
}

impl ODE<f64, [f64; 4]> for SingleSupport {
    fn diff(&self, _t: f64, y: &[f64; 4], dydt: &mut [f64; 4]) {
        *dydt = derivative(&self.p, &FEET, y);
    }
}

impl Event<f64, [f64; 4]> for SingleSupport {
    fn config(&self) -> EventConfig {
        EventConfig::new(CrossingDirection::Negative, Some(1))
    }
    fn event(&self, _t: f64, y: &[f64; 4]) -> f64 {
        y[1] - self.y_td
    }
}

/// `[t, x, y, vx, vy]` at touchdown after the apex at height `y_apex`
/// (stance foot at 0, vy = 0, vx from the energy); NaNs when there is none.
#[wasm_bindgen]
pub fn touchdown(alpha_deg: f64, k: f64, energy: f64, y_apex: f64, tol: f64) -> Box<[f64]> {
    let nan = vec![f64::NAN; 5].into_boxed_slice();
    let Ok(p) = Params::paper(alpha_deg, k, energy) else {
        return nan;
    };
    let (m, l0, g) = (p.mass(), p.leg_length(), p.gravity());
    let vx = (2.0 * energy / m - (k / m) * (l0 - y_apex) * (l0 - y_apex) - 2.0 * g * y_apex).sqrt();
    let sys = SingleSupport {
        p,
        y_td: p.touchdown_height(),
    };
    let tf = 30.0 * p.time_scale();
    let mut method = ExplicitRungeKutta::dop853()
        .rtol(tol)
        .atol(tol)
        .h_max(0.05 * p.time_scale());
    let mut solout = EventSolout::new(&sys, 0.0, tf);
    match solve_ode(
        &mut method,
        &sys,
        0.0,
        tf,
        &[0.0, y_apex, vx, 0.0],
        &mut solout,
    ) {
        Ok(sol) if matches!(sol.status, Status::Interrupted) => {
            let (t, s) = (sol.t[sol.t.len() - 1], sol.y[sol.y.len() - 1]);
            vec![t, s[0], s[1], s[2], s[3]].into_boxed_slice()
        }
        _ => nan,
    }
}
