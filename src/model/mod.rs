//! The physics of the bipedal spring–mass model. Pure: no I/O, no clock, no web.
//!
//! Three layers, each importing only the ones below it:
//!
//! - [`plant`]: the model itself — parameters, legs and forces, the hybrid
//!   system's phases and events, the integrator, apex states, the
//!   simulation the page steps, the literature's parameter sets.
//! - [`maps`]: the apex return maps built on it — one step and its typed
//!   failures, the step rules, the exact Jacobians, Newton and Broyden, the
//!   fixed-point search and its stability.
//! - [`studies`]: what is computed from the maps — the stance analysis of
//!   figure 3, the reports the CLI prints and the page shows, the
//!   parameter-domain scans of figure 4.

pub mod maps;
pub mod plant;
pub mod studies;
