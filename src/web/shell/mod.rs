//! The DOM around the page's core ([`crate::state`]): it reads inputs and
//! writes what the core decided, and holds no state of its own beyond
//! what the browser needs.
//!
//! - [`controls`]: sliders, buttons, selects and keys, each wired to an
//!   action; [`sync`]: the inputs made to show the state.
//! - [`readouts`]: the text readouts.
//! - [`dom`]: web-sys helpers; [`theme`]: palettes and a canvas's look.
//! - [`export`]: CSV and PNG; [`perf`]: frame timing (`window.bslipPerf`);
//!   [`mod@bench`]: the page's own speed (`window.bslipBench`).

pub mod bench;
pub mod controls;
pub mod dom;
pub mod export;
pub mod i18n;
pub mod perf;
pub mod readouts;
pub mod sync;
pub mod theme;
