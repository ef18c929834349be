//! `window.bslipBench(samples)`: times the model in the page's own wasm
//! (issue #9: one walking step at A here against natively, `cargo bench
//! --bench model`). Only the browser tests call it; nothing runs unless
//! they do.
//!
//! It returns `{ stepUs, searchMs, cellsMs, branchMs }`: the median over
//! `samples` of the mean time of one walking step at A from A's stable
//! fixed point (batches of [`STEPS`] steps, as criterion's
//! `walking_step_A`), the median time of the walking fixed-point search at
//! A (`fixed_point_search_A`), of a line of map cells (below), and of the
//! branch of A in k from 14 to 5 and to 30 kN/m with its changes
//! (`cargo bench --bench continuation -- continue_A`, issue 19's bar).

use super::dom;
use bslip::model::maps::fixed_points::find_walking;
use bslip::model::maps::fixed_points::SearchConfig;
use bslip::model::maps::gait::{Gait, GaitChoice};
use bslip::model::maps::param::Param;
use bslip::model::maps::step::walking_step;
use bslip::model::plant::apex::WalkingApex;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::studies::continuation::{Continuation, ContinuationConfig, Period, Start};
use bslip::model::studies::presets::A;
use bslip::model::studies::report::best;
use bslip::model::studies::scan::{scan_cell, Axis, Guess, ScanGrid, ScanSettings};
use wasm_bindgen::prelude::*;

/// Walking steps per timed batch (performance.now() is coarse: 0.1 ms).
pub const STEPS: usize = 400;

/// Installs `window.bslipBench`.
pub fn install() {
    let f = Closure::<dyn Fn(u32) -> JsValue>::new(|samples: u32| run(samples.clamp(1, 101)));
    let _ = js_sys::Reflect::set(&dom::window(), &JsValue::from_str("bslipBench"), f.as_ref());
    f.forget();
}

/// The cells of `cellsMs` (as `cargo bench --bench scan --
/// scan_cells_11_alpha69_816J_both`): α0 = 69°, k 5–30 kN/m by 2.5 kN/m,
/// Es = 816 J, each [`scan_cell`] for both gaits without hints, as the
/// page's map computes its coarse cells.
fn cells_line() -> ScanGrid {
    let axis = |from, to, step| Axis { from, to, step };
    ScanGrid::new(
        Axis::single(69.0),
        axis(5000.0, 30_000.0, 2500.0),
        Axis::single(816.0),
    )
    .expect("a valid grid")
}

fn median(v: Vec<f64>) -> f64 {
    super::perf::sorted(&v)[v.len() / 2]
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
    let grid = cells_line();
    let settings = ScanSettings::new(GaitChoice::Both);
    let mut cells = Vec::new();
    for _ in 0..samples.min(7) {
        let t0 = perf.now();
        for i in 0..grid.k().len() {
            let c = scan_cell(&grid.params(0, i, 0), &settings, &Guess::default());
            if c.energy != grid.energy().from {
                return JsValue::NULL;
            }
        }
        cells.push(perf.now() - t0);
    }
    let ccfg = ContinuationConfig::default();
    let mut branches = Vec::new();
    for _ in 0..samples.min(7) {
        let t0 = perf.now();
        for to in [5000.0, 30_000.0] {
            let start = Start {
                params: p,
                gait: Gait::Walking,
                period: Period::One,
                state: [apex.dx, apex.y],
                param: Param::Stiffness,
                to,
            };
            let Ok(c) = Continuation::new(&start, &ccfg) else {
                return JsValue::NULL;
            };
            if c.run().changes.is_empty() {
                return JsValue::NULL;
            }
        }
        branches.push(perf.now() - t0);
    }
    set("branchMs", median(branches));
    set("cellsMs", median(cells));
    set("stepUs", median(steps));
    set("searchMs", median(searches));
    o.into()
}
