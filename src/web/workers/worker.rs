//! The Web Worker: answers [`crate::state::protocol::Request`]s with the model's searches, off the
//! page's main thread.
//!
//! While it computes a batch of cells (a map's or a basin's) it sends a
//! heartbeat, [`Response::Working`], at most every [`HEARTBEAT_MS`]: the
//! page takes a worker that falls silent for dead
//! (`bslip::schedule::deadline`).

use crate::state::compute::handle_with;
use crate::state::protocol::{self, Response};
use js_sys::Float64Array;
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
        let Some(words) = e.data().dyn_ref::<Float64Array>().map(Float64Array::to_vec) else {
            return;
        };
        let now = || reply_scope.performance().map(|p| p.now()).unwrap_or(0.0);
        let mut last = now();
        let mut beat = |id: u32| {
            let t = now();
            if t - last >= HEARTBEAT_MS {
                last = t;
                let msg = protocol::encode(&Response::Working { id });
                let _ = reply_scope.post_message(&Float64Array::from(&msg[..]));
            }
        };
        if let Some(reply) = handle_with(&words, now, &mut beat) {
            let _ = reply_scope.post_message(&Float64Array::from(&reply[..]));
        }
    });
    scope.set_onmessage(Some(handler.as_ref().unchecked_ref()));
    handler.forget();
    let _ = scope.post_message(&Float64Array::from(&protocol::encode(&Response::Ready)[..]));
}
