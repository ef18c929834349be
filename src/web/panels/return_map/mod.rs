//! The return map panel: the apex section (walking: the plane (Δx, y);
//! running: the cobweb of y_{i+1} = R(y_i)) at the current α0, k and Es,
//! with the live run's apexes, the fixed points and their
//! eigen-directions, and the basin of attraction behind them
//! (`model::studies::basin`), computed by the map's two Web Workers,
//! coarse to fine, as [`bslip::schedule::BasinFill`] hands it out.
//!
//! - [`state`]: [`ReturnMap`], the panel's state and the basin's fill.
//! - [`draw`]: the section and the cobweb on the canvas.
//! - [`info`]: the lines below the plot (progress, legend, fixed points)
//!   and the panel's inputs showing the choices.
//! - [`panel`]: the panel's side of [`crate::panels::panel::Panel`], and
//!   its test hooks.
//! - [`input`]: click, tap and keyboard (restart from an apex state),
//!   zoom, N, ghost, export.
//! - [`csv`]: the basin grid as CSV. (The basin's messages as numbers are
//!   [`crate::state::protocol::basin`], the worker's side [`crate::state::compute`].)
//!
//! The basin is painted cell by cell into an offscreen image (one pixel
//! per cell, each computed cell covering the cells of its level's spacing
//! until finer ones arrive) that is put to its canvas only when it changed;
//! the visible canvas is redrawn only when something it shows changed.

pub mod csv;
pub mod draw;
pub mod info;
pub mod input;
pub mod panel;
pub mod state;

pub use state::{grid_of, view, whole_section, BasinTimes, Present, ReturnMap};
