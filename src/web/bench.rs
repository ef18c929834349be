//! `window.bslipBench(samples)`: times the model in the page's own wasm
//! (issue #9: one walking step at A here against natively, `cargo bench
//! --bench model`). Only the browser tests call it; nothing runs unless
//! they do.
//!
//! It returns `{ stepUs, searchMs }`: the median over `samples` of the mean
//! time of one walking step at A from A's stable fixed point (batches of
//! [`STEPS`] steps, as criterion's `walking_step_A`), and the median time
//! of the walking fixed-point search at A (`fixed_point_search_A`).

use super::dom;
use bslip::model::maps::fixed_points::SearchConfig;
use bslip::model::maps::search::find_walking;
use bslip::model::maps::step::walking_step;
use bslip::model::plant::apex::WalkingApex;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::studies::presets::A;
use bslip::model::studies::report::best;
use wasm_bindgen::prelude::*;

/// Walking steps per timed batch (performance.now() is coarse: 0.1 ms).
pub const STEPS: usize = 400;

/// Installs `window.bslipBench`.
pub fn install() {
    let f = Closure::<dyn Fn(u32) -> JsValue>::new(|samples: u32| run(samples.clamp(1, 101)));
    let _ = js_sys::Reflect::set(&dom::window(), &JsValue::from_str("bslipBench"), f.as_ref());
    f.forget();
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn run(samples: u32) -> JsValue {
    let Some(perf) = dom::window().performance() else {
        return JsValue::NULL;
    };
    let (p, cfg, opts) = (A.params(), SolverConfig::default(), SearchConfig::default());
    let mut searches = Vec::new();
    let mut apex = None;
    for _ in 0..samples {
        let t0 = perf.now();
        let found = find_walking(&p, &cfg, &opts);
        searches.push(perf.now() - t0);
        apex = best(&found.fixed_points).map(|fp| WalkingApex {
            dx: fp.dx.unwrap_or(0.0),
            y: fp.y,
        });
    }
    let Some(apex) = apex else {
        return JsValue::NULL;
    };
    let mut steps = Vec::new();
    for _ in 0..samples {
        let t0 = perf.now();
        for _ in 0..STEPS {
            // The result is used, so the step is not optimised away.
            if walking_step(&p, &cfg, apex).is_err() {
                return JsValue::NULL;
            }
        }
        steps.push((perf.now() - t0) * 1000.0 / STEPS as f64);
    }
    let o = js_sys::Object::new();
    let set = |k: &str, v: f64| {
        let _ = js_sys::Reflect::set(&o, &JsValue::from_str(k), &JsValue::from_f64(v));
    };
    set("stepUs", median(steps));
    set("searchMs", median(searches));
    o.into()
}
