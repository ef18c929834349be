//! The page's side of the worker: at most one request in flight, and of the
//! requests made meanwhile only the latest is sent next ("latest wins"), so a
//! dragged slider never builds a queue. Without Worker support (e.g. a page
//! opened from disk) requests are answered on the main thread.

use super::protocol::{Request, Response};
use super::worker;
use crate::model::params::ParamSpec;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{MessageEvent, Worker};

/// Where requests go.
pub enum Client {
    /// A Web Worker.
    Worker {
        /// The worker.
        worker: Worker,
        /// It has announced readiness.
        ready: bool,
        /// Id of the request being computed.
        in_flight: Option<u32>,
        /// The latest request made meanwhile.
        queued: Option<Request>,
        /// Next request id.
        next_id: u32,
    },
    /// No worker: answered synchronously.
    Local {
        /// Next request id.
        next_id: u32,
    },
}

/// The worker's script (Trunk's loader shim, next to index.html).
pub const WORKER_URL: &str = "./bslip-worker_loader.js";

impl Client {
    /// Spawns the worker; `on_response` receives its replies (as JSON text).
    pub fn spawn<F: FnMut(String) + 'static>(on_response: F) -> Client {
        let worker = match Worker::new(WORKER_URL) {
            Ok(w) => w,
            Err(_) => return Client::Local { next_id: 1 },
        };
        let mut f = on_response;
        let handler = Closure::<dyn FnMut(MessageEvent)>::new(move |e: MessageEvent| {
            if let Some(text) = e.data().as_string() {
                f(text);
            }
        });
        worker.set_onmessage(Some(handler.as_ref().unchecked_ref()));
        handler.forget();
        Client::Worker {
            worker,
            ready: false,
            in_flight: None,
            queued: None,
            next_id: 1,
        }
    }

    /// Asks for the analysis of `spec`; returns the request id and, when
    /// answered on the spot (no worker), the answer.
    pub fn analyse(&mut self, spec: ParamSpec, now: impl Fn() -> f64) -> (u32, Option<Response>) {
        match self {
            Client::Local { next_id } => {
                let id = *next_id;
                *next_id += 1;
                let result = worker::analyse(spec, now).map(Box::new);
                (id, Some(Response::Analysis { id, result }))
            }
            Client::Worker {
                next_id,
                in_flight,
                queued,
                ready,
                worker,
            } => {
                let id = *next_id;
                *next_id += 1;
                let req = Request::Analyse { id, spec };
                if *ready && in_flight.is_none() {
                    post(worker, &req);
                    *in_flight = Some(id);
                } else {
                    *queued = Some(req);
                }
                (id, None)
            }
        }
    }

    /// Notes a reply: frees the slot and sends the queued request, if any.
    pub fn on_response(&mut self, r: &Response) {
        if let Client::Worker {
            worker,
            ready,
            in_flight,
            queued,
            ..
        } = self
        {
            match r {
                Response::Ready => *ready = true,
                Response::Analysis { .. } => *in_flight = None,
            }
            if *ready && in_flight.is_none() {
                if let Some(req) = queued.take() {
                    let Request::Analyse { id, .. } = req;
                    post(worker, &req);
                    *in_flight = Some(id);
                }
            }
        }
    }

    /// True when a worker computes off the main thread.
    pub fn is_worker(&self) -> bool {
        matches!(self, Client::Worker { .. })
    }
}

fn post(worker: &Worker, req: &Request) {
    if let Ok(text) = serde_json::to_string(req) {
        let _ = worker.post_message(&JsValue::from_str(&text));
    }
}
