//! The browser app. No physics here: it calls [`bslip::model`] and draws.
//!
//! - [`state`]: the page's core, pure and natively tested: choices,
//!   quantities, the app's run and playback, notices, the URL, the worker
//!   protocol.
//! - `page`: the page itself (`page::Page`) and its frame loop.
//! - `start`: the page's start: the page made, every input wired to it,
//!   the animation loop.
//! - `shell`: the DOM around the core: controls, readouts, export,
//!   frame timing, themes.
//! - `panels`: the stage, the live plots, the domain map and the
//!   return-map panel.
//! - `workers`: the Web Workers (fixed points; the pool of the domain map
//!   and the basin, whose scheduling and deadlines are [`bslip::schedule`]),
//!   each request with a deadline, a failed worker replaced.
//! - `embed`: the message API for host pages and the focus rules of an embed.
//! - Guided scenes (`lesson=paper`) are not here: the page's loader starts
//!   `www/bslip-lesson.js` on lesson pages (`scripts/offline-bundle.mjs`),
//!   which drives the page through `embed`'s message API.

pub mod state;

#[cfg(target_arch = "wasm32")]
pub mod embed;
#[cfg(target_arch = "wasm32")]
pub mod page;
#[cfg(target_arch = "wasm32")]
pub mod panels;
#[cfg(target_arch = "wasm32")]
pub mod shell;
#[cfg(target_arch = "wasm32")]
pub mod start;
#[cfg(target_arch = "wasm32")]
pub mod workers;
