//! The page's panels behind one interface, [`Panel`] (`panel.rs`, which
//! imports no panel): the stage, the live
//! plots, the stance pattern, the domain map and the return-map panel.
//!
//! Each frame the page ([`crate::page::Page::frame`]) goes through them in
//! one loop ([`step::step`]): every panel is *updated* (work that goes on shown
//! or not: the camera, the workers' posting), and each panel that is shown
//! (`panels=`, the layout) has its canvas fitted to its box and its
//! *redraw key* taken: what it would show now. It is drawn only when the
//! key differs from the one it was last drawn with — at once when the
//! key's `now` part differs (a new sample, a moved crosshair, a new size or
//! theme), and at most every `wait_ms` when only its `soon` part does (new
//! cells of a map that is filling). That is the one rule for redrawing.
//!
//! - [`label`]: canvas labels measured before they are placed; [`canvas`]:
//!   the plotted panels' plotters backend (text sizes remembered).
//! - [`stage`]: the animation; [`plots`]: the live plots; [`pattern`]: the
//!   stance pattern; [`domains`]: the α0 × k domain map; [`return_map`]:
//!   the return-map panel (the apex section or the cobweb, and the basin);
//!   [`branches`]: the branch of the current gait as a parameter moves,
//!   with its changes.
//!
//! The key and the rule are [`crate::state::redraw`]'s.

pub mod branches;
pub mod branches_input;
pub mod canvas;
pub mod domains;
pub mod label;
pub mod panel;
pub mod pattern;
pub mod plots;
pub mod return_map;
pub mod stage;
pub mod step;

pub use crate::state::redraw::{Drawn, Key, Print};
pub use panel::{Busy, Panel, Tick, View};
