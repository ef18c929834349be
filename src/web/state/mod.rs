//! The page's core: everything the page knows and decides that needs no
//! browser. It compiles natively and is tested by `cargo test` (the
//! package's test target `state`); the DOM shell (`crate::shell`), the
//! panels and the workers are thin layers around it.
//!
//! - [`choices`]: what the user chose, held once in SI units, and the one
//!   way it changes; [`quantity`]: the numbers with a slider, their ranges
//!   and units; [`config`]: the page's constants.
//! - [`app`]: the page's state and its transitions; [`run`]: the live run.
//! - [`action`]: everything asked of the page, and the one dispatch;
//!   [`commands`]: a host's commands as actions.
//! - [`url`]: the choices in the URL and in share links.
//! - [`protocol`]: the messages between the page and its workers (the
//!   basin's as numbers); [`compute`]: what a worker computes.
//! - [`text`]: numbers and messages in the page's words.
//! - [`redraw`]: when a panel is drawn (its redraw key).

pub mod action;
pub mod app;
pub mod choices;
pub mod commands;
pub mod compute;
pub mod config;
pub mod playback;
pub mod protocol;
pub mod quantity;
pub mod redraw;
pub mod run;
pub mod text;
pub mod url;
pub mod words;
