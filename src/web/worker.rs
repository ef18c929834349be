//! The Web Worker: answers [`Request`]s with the model's searches, off the
//! page's main thread.
//!
//! While it computes a batch of cells (a map's or a basin's) it sends a
//! heartbeat, [`Response::Working`], at most every [`HEARTBEAT_MS`]: the
//! page takes a worker that falls silent for dead
//! (`bslip::schedule::deadline`).

use super::protocol::{self, AnalyseResult, CellData, FixedPointData, Request, Response};
use bslip::model::maps::fixed_points::SearchConfig;
use bslip::model::maps::gait::{Gait, GaitChoice};
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::{ParamSpec, Params};
use bslip::model::studies::report::{
    analyse_fixed_point, best_of_gait, fixed_point_reports, ParamsReport, SUMMARY_SAMPLES,
};
use bslip::model::studies::scan::{scan_cell, ScanSettings};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{DedicatedWorkerGlobalScope, MessageEvent};

/// The most time between two heartbeats while a batch is computed (ms).
pub const HEARTBEAT_MS: f64 = 250.0;

/// Installs the message handler and announces readiness.
pub fn start() {
    console_error_panic_hook::set_once();
    let scope: DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
    let reply_scope = scope.clone();
    let handler = Closure::<dyn FnMut(MessageEvent)>::new(move |e: MessageEvent| {
        let Some(text) = e.data().as_string() else {
            return;
        };
        let now = || reply_scope.performance().map(|p| p.now()).unwrap_or(0.0);
        let mut last = now();
        let mut beat = |id: u32| {
            let t = now();
            if t - last >= HEARTBEAT_MS {
                last = t;
                let msg = protocol::encode(&Response::Working { id });
                let _ = reply_scope.post_message(&JsValue::from_str(&msg));
            }
        };
        if let Some(reply) = handle_with(&text, now, &mut beat) {
            let _ = reply_scope.post_message(&JsValue::from_str(&reply));
        }
    });
    scope.set_onmessage(Some(handler.as_ref().unchecked_ref()));
    handler.forget();
    let _ = scope.post_message(&JsValue::from_str(&protocol::encode(&Response::Ready)));
}

/// What the worker does with a message: the JSON reply to a JSON request,
/// None for anything that is not a request.
pub fn handle(text: &str, now: impl Fn() -> f64) -> Option<String> {
    handle_with(text, now, &mut |_| {})
}

/// [`handle`], calling `beat` with the request's id after each cell of a
/// batch.
pub fn handle_with(text: &str, now: impl Fn() -> f64, beat: &mut dyn FnMut(u32)) -> Option<String> {
    let req = protocol::decode_request(text)?;
    Some(protocol::encode(&answer(req, now, beat)))
}

/// The answer to a request; `beat` is called with its id after each cell
/// of a batch (the heartbeat).
pub fn answer(req: Request, now: impl Fn() -> f64, beat: &mut dyn FnMut(u32)) -> Response {
    match req {
        Request::Analyse { id, spec } => Response::Analysis {
            id,
            result: analyse(spec, now).map(Box::new),
        },
        Request::Basin { id, spec, job } => Response::Basin {
            id,
            result: super::returnmap::compute::basin_cells(spec, &job, now, &mut || beat(id)),
        },
        Request::ScanCells {
            id,
            grid,
            cells,
            hints,
            gait,
        } => {
            let t0 = now();
            let settings = ScanSettings::new(gait);
            let w = grid.alpha().len();
            let (mut done, mut results) = (Vec::new(), Vec::new());
            for (n, i) in cells.into_iter().enumerate() {
                if i < w * grid.k().len() {
                    let hint = hints.get(n).cloned().unwrap_or_default();
                    let cell = scan_cell(&grid.params(i % w, i / w, 0), &settings, &hint);
                    results.push(CellData::from(&cell));
                    done.push(i);
                    beat(id);
                }
            }
            Response::ScanCells {
                id,
                cells: done,
                results,
                elapsed_ms: now() - t0,
            }
        }
    }
}

/// Both gaits' fixed points and the analysis of the most stable of each.
pub fn analyse(spec: ParamSpec, now: impl Fn() -> f64) -> Result<AnalyseResult, String> {
    let t0 = now();
    let p = Params::new(spec).map_err(|e| e.to_string())?;
    let cfg = SolverConfig::default();
    let fixed_points = fixed_point_reports(&p, &cfg, &SearchConfig::default(), GaitChoice::Both);
    // The index of the most stable stable point of `gait` (the model's choice).
    let best = |gait: Gait| {
        let b = best_of_gait(&fixed_points, gait)?;
        fixed_points.iter().position(|r| std::ptr::eq(r, b))
    };
    let walking = best(Gait::Walking);
    let running = best(Gait::Running);
    let analysis = |i: Option<usize>| {
        i.and_then(|i| analyse_fixed_point(&p, &cfg, &fixed_points[i].fixed_point, SUMMARY_SAMPLES))
    };
    let walking_analysis = analysis(walking);
    let running_analysis = analysis(running);
    Ok(AnalyseResult {
        params: ParamsReport::of(&p),
        fixed_points: fixed_points.into_iter().map(FixedPointData::from).collect(),
        walking,
        running,
        walking_analysis,
        running_analysis,
        elapsed_ms: now() - t0,
    })
}
