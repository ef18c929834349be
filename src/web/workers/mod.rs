//! The page's side of its Web Workers.
//!
//! - [`spawn`]: starting one (this page's wasm module, one download for
//!   all), its replies and its failure.
//! - [`single`]: [`SingleWorker`], one worker for one kind of request (the
//!   fixed-point searches, the branches): at most one request in flight,
//!   only the latest waits.
//! - [`pool`]: [`Pool`], the workers the map and the basin share.
//! - [`worker`]: the worker's side, its message loop.
//!
//! No request waits forever. Each has a deadline ([`budget`],
//! `bslip::schedule::deadline`): the fixed-point search a fixed one, a batch
//! of cells one scaled to its cells and a limit on silence, since a worker
//! computing a batch sends heartbeats ([`worker::HEARTBEAT_MS`]).
//! A worker that misses its deadline, closes itself or crashes is
//! terminated and replaced; its request is retried once by the new worker,
//! and then the fixed-point search runs on the main thread, and a batch is
//! given up and reported (`bslip::schedule::pool::MAX_ATTEMPTS`).

pub mod budget;
pub mod pool;
pub mod single;
pub mod spawn;
pub mod worker;

pub use pool::Pool;
pub use single::{Role, SingleWorker};
pub use spawn::{spawn_worker, Reply};

/// Workers for the map and the basin on a machine with `cores` logical
/// cores (`navigator.hardwareConcurrency`): one core is left to the page
/// and the fixed-point worker, at least 2 and at most 8.
pub fn pool_size(cores: Option<f64>) -> usize {
    let n = cores.filter(|c| c.is_finite() && *c >= 1.0).unwrap_or(2.0) as usize;
    n.saturating_sub(1).clamp(2, 8)
}

/// The pool's size on this machine: `window.bslipTestPoolSize` (a test
/// hook, 1–8) if set, else [`pool_size`] of `navigator.hardwareConcurrency`.
pub fn pool_size_here() -> usize {
    let w = crate::shell::dom::window();
    let hook = js_sys::Reflect::get(&w, &wasm_bindgen::JsValue::from_str("bslipTestPoolSize"))
        .ok()
        .and_then(|v| v.as_f64())
        .filter(|n| (1.0..=8.0).contains(n));
    match hook {
        Some(n) => n as usize,
        None => pool_size(Some(w.navigator().hardware_concurrency())),
    }
}
