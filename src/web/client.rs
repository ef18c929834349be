//! The page's side of the worker: at most one request in flight, and of the
//! requests made meanwhile only the latest is sent next ("latest wins"), so a
//! dragged slider never builds a queue. The worker runs this page's own wasm
//! module (one download for both). Without module-worker support (e.g. a
//! page opened from disk) requests are answered on the main thread.

use super::dom;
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

/// The URLs of this page's wasm-bindgen glue and wasm module: from
/// `window.bslipModuleUrls` (set by the loader of the release build), else
/// from the preload links Trunk writes into index.html (`trunk serve`).
fn module_urls() -> Option<(String, String)> {
    let global = js_sys::Reflect::get(&dom::window(), &JsValue::from_str("bslipModuleUrls")).ok();
    if let Some(o) = global.filter(|o| o.is_object()) {
        let get = |k: &str| {
            js_sys::Reflect::get(&o, &JsValue::from_str(k))
                .ok()?
                .as_string()
        };
        if let (Some(g), Some(w)) = (get("glue"), get("wasm")) {
            return Some((g, w));
        }
    }
    let doc = dom::document();
    let base = doc.base_uri().ok()??;
    let abs = |sel: &str| -> Option<String> {
        let href = doc.query_selector(sel).ok()??.get_attribute("href")?;
        Some(web_sys::Url::new_with_base(&href, &base).ok()?.href())
    };
    Some((
        abs("link[rel=modulepreload][href$='.js']")?,
        abs("link[rel=preload][href$='.wasm']")?,
    ))
}

/// A module worker that loads this page's own wasm module: in a worker its
/// `main` runs [`worker::start`] instead of the page.
pub fn spawn_worker() -> Option<Worker> {
    let (glue, wasm) = module_urls()?;
    let quote = |s: &str| serde_json::to_string(s).ok();
    let source = format!(
        "import init from {};\ninit({{ module_or_path: {} }});\n",
        quote(&glue)?,
        quote(&wasm)?
    );
    let parts = js_sys::Array::of1(&JsValue::from_str(&source));
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type("text/javascript");
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &opts).ok()?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).ok()?;
    let wopts = web_sys::WorkerOptions::new();
    wopts.set_type(web_sys::WorkerType::Module);
    Worker::new_with_options(&url, &wopts).ok()
}

impl Client {
    /// Spawns the worker; `on_response` receives its replies (as JSON text).
    pub fn spawn<F: FnMut(String) + 'static>(on_response: F) -> Client {
        let Some(worker) = spawn_worker() else {
            return Client::Local { next_id: 1 };
        };
        let f = std::rc::Rc::new(std::cell::RefCell::new(on_response));
        let g = f.clone();
        let handler = Closure::<dyn FnMut(MessageEvent)>::new(move |e: MessageEvent| {
            if let Some(text) = e.data().as_string() {
                (g.borrow_mut())(text);
            }
        });
        worker.set_onmessage(Some(handler.as_ref().unchecked_ref()));
        handler.forget();
        let failed = Closure::<dyn FnMut(web_sys::Event)>::new(move |_: web_sys::Event| {
            if let Ok(text) = serde_json::to_string(&Response::WorkerFailed) {
                (f.borrow_mut())(text);
            }
        });
        worker.set_onerror(Some(failed.as_ref().unchecked_ref()));
        failed.forget();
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
                Response::ScanLine { .. } => {}
                Response::WorkerFailed => {
                    worker.terminate();
                    *self = Client::Local { next_id: 1 << 20 };
                    return;
                }
            }
            if *ready && in_flight.is_none() {
                if let Some(req) = queued.take() {
                    if let Request::Analyse { id, .. } = req {
                        post(worker, &req);
                        *in_flight = Some(id);
                    }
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
