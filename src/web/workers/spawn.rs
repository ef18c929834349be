//! Starting a Web Worker: [`spawn_worker`] starts one: a worker that runs this page's own wasm
//! module, handed over as the compiled `WebAssembly.Module` (one download
//! and one compilation for the page and all its workers), with an error
//! path: a worker that fails to load, throws, or does not start in time
//! reports [`Response::WorkerFailed`]. Opened from disk, the page starts
//! its workers the same way, from the offline bundle's classic script.
//!

use crate::shell::dom;
use crate::state::protocol::{self, Request, Response};
use crate::state::words;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{MessageEvent, Worker};

/// Where a worker's replies go (its failure too, as
/// [`Response::WorkerFailed`]).
pub type Reply = Rc<dyn Fn(Response)>;

/// How this page's module reaches a worker: the URLs of its wasm-bindgen
/// glue and wasm module, and, from the offline bundle
/// (scripts/offline-bundle.mjs), the source of a classic worker script that
/// carries the glue inline. Pages opened from disk need the latter: there
/// Chromium refuses module workers and imports of the page's `blob:` URLs
/// inside a worker, but runs a classic worker from a `blob:` URL.
struct ModuleUrls {
    glue: String,
    wasm: String,
    classic: Option<String>,
}

/// The module's URLs: from `window.bslipModuleUrls` (set by the loader of
/// the release build and by the offline bundle), else from the preload links
/// Trunk writes into index.html (`trunk serve`).
fn module_urls() -> Option<ModuleUrls> {
    let global = js_sys::Reflect::get(&dom::window(), &JsValue::from_str("bslipModuleUrls")).ok();
    if let Some(o) = global.filter(|o| o.is_object()) {
        let get = |k: &str| {
            js_sys::Reflect::get(&o, &JsValue::from_str(k))
                .ok()?
                .as_string()
        };
        if let (Some(glue), Some(wasm)) = (get("glue"), get("wasm")) {
            let classic = get("worker");
            return Some(ModuleUrls {
                glue,
                wasm,
                classic,
            });
        }
    }
    let doc = dom::document();
    let base = doc.base_uri().ok()??;
    let abs = |sel: &str| -> Option<String> {
        let href = doc.query_selector(sel).ok()??.get_attribute("href")?;
        Some(web_sys::Url::new_with_base(&href, &base).ok()?.href())
    };
    Some(ModuleUrls {
        glue: abs("link[rel=modulepreload][href$='.js']")?,
        wasm: abs("link[rel=preload][href$='.wasm']")?,
        classic: None,
    })
}

/// A test hook: `window.bslipTestWorkerScript[role]` replaces the
/// worker's script: a string, every worker of that role; an array, one
/// script per start of that role, in order (taken from the array; once it
/// is empty, the real worker), so that a test can make a worker fail and
/// its replacement work. In a script, `__BSLIP_GLUE__` stands for the glue's
/// URL as a JSON string (a faulty worker can still load the real module).
fn test_script(role: &str) -> Option<String> {
    let hooks = js_sys::Reflect::get(&dom::window(), &JsValue::from_str("bslipTestWorkerScript"))
        .ok()
        .filter(|o| o.is_object())?;
    let v = js_sys::Reflect::get(&hooks, &JsValue::from_str(role)).ok()?;
    if let Some(list) = v.dyn_ref::<js_sys::Array>() {
        return list.shift().as_string();
    }
    v.as_string()
}

/// A test hook: `window.bslipTestDeadlineScale`, a positive number, scales
/// every deadline (tests wait less for a worker that never answers).
pub fn deadline_scale() -> f64 {
    js_sys::Reflect::get(&dom::window(), &JsValue::from_str("bslipTestDeadlineScale"))
        .ok()
        .and_then(|v| v.as_f64())
        .filter(|f| f.is_finite() && *f > 0.0)
        .unwrap_or(1.0)
}

/// `s` as a JS string literal (JSON's quoting, by the browser's `JSON.stringify`).
fn js_string(s: &str) -> Option<String> {
    js_sys::JSON::stringify(&JsValue::from_str(s))
        .ok()?
        .as_string()
}

/// The module worker's script: imports the glue, waits for the module (or
/// its URL) in the first message and starts it. A failed start, a module
/// that cannot be received, or no start within 15 s is thrown as an
/// uncaught error, which reaches the page's `onerror`. (The offline bundle's
/// classic script does the same: scripts/offline-bundle.mjs.)
fn bootstrap(glue: &str) -> Option<String> {
    let glue = js_string(glue)?;
    Some(format!(
        "import init from {glue};\n\
         const fail = (err) => setTimeout(() => {{ throw err; }});\n\
         const late = setTimeout(() => fail(new Error('it did not start within 15 s')), 15000);\n\
         self.onmessageerror = () => fail(new Error('the wasm module could not be received'));\n\
         self.onmessage = (e) => {{\n\
         \x20 self.onmessage = null;\n\
         \x20 init({{ module_or_path: e.data }}).then(() => clearTimeout(late), fail);\n\
         }};\n"
    ))
}

/// Starts a worker running this page's wasm module (in a worker its `main`
/// runs [`crate::workers::worker::start`] instead of the page): a module worker that imports
/// the glue, or, where the offline bundle provides one, a classic worker
/// with the glue inline. Its replies go to `on_reply`, its failure (it
/// cannot load, it throws, or it does not start in time) to `on_reply` as
/// [`Response::WorkerFailed`]. `role` names it for the test hook.
pub fn spawn_worker(role: &str, on_reply: Reply) -> Option<Worker> {
    let urls = module_urls()?;
    let glue = js_string(&urls.glue)?;
    let (source, kind) = match (test_script(role), urls.classic) {
        (Some(s), _) => (
            s.replace("__BSLIP_GLUE__", &glue),
            web_sys::WorkerType::Module,
        ),
        (None, Some(s)) => (s, web_sys::WorkerType::Classic),
        (None, None) => (bootstrap(&urls.glue)?, web_sys::WorkerType::Module),
    };
    let parts = js_sys::Array::of1(&JsValue::from_str(&source));
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type("text/javascript");
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &opts).ok()?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).ok()?;
    let wopts = web_sys::WorkerOptions::new();
    wopts.set_type(kind);
    let worker = Worker::new_with_options(&url, &wopts).ok()?;

    let f = on_reply.clone();
    let handler = Closure::<dyn FnMut(MessageEvent)>::new(move |e: MessageEvent| {
        if let Some(r) = e
            .data()
            .dyn_ref::<js_sys::Float64Array>()
            .and_then(|a| protocol::decode_response(&a.to_vec()))
        {
            on_reply(r);
        }
    });
    worker.set_onmessage(Some(handler.as_ref().unchecked_ref()));
    handler.forget();
    let failed = Closure::<dyn FnMut(web_sys::Event)>::new(move |e: web_sys::Event| {
        e.prevent_default(); // reported as a notice, not as an uncaught error
        let reason = e
            .dyn_ref::<web_sys::ErrorEvent>()
            .map(|e| e.message())
            .filter(|m| !m.is_empty())
            .unwrap_or_else(|| words::t("worker-reason-could-not-load"));
        let reason: String = reason.chars().take(160).collect();
        f(Response::WorkerFailed { reason });
    });
    worker.set_onerror(Some(failed.as_ref().unchecked_ref()));
    failed.forget();

    // Hand over the compiled module (the URL if there is none).
    let module = wasm_bindgen::module();
    if module.is_instance_of::<js_sys::WebAssembly::Module>() {
        let _ = worker.post_message(&module);
    } else {
        let _ = worker.post_message(&JsValue::from_str(&urls.wasm));
    }
    Some(worker)
}

/// Posts `req` to `worker`.
pub fn post(worker: &Worker, req: &Request) {
    let _ = worker.post_message(&js_sys::Float64Array::from(&protocol::encode(req)[..]));
}
