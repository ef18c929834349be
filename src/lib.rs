//! bslip: the bipedal spring–mass model of walking and running
//! (Geyer, Seyfarth & Blickhan 2006).
//!
//! This package holds everything that is not the browser:
//!
//! - [`model`]: the physics, in three layers — [`model::plant`] (parameters,
//!   dynamics, events, integrator, hybrid system, simulation),
//!   [`model::maps`] (the apex return maps with their exact Jacobians,
//!   fixed points and their stability) and [`model::studies`] (stance
//!   analysis, reports, presets, scans, basins, cobwebs). No I/O, no clock.
//! - [`plot`]: the paper's figures with plotters, for SVG (the CLI) and the
//!   page's canvas.
//! - [`schedule`]: work for a pool of workers as pure logic (the page's map
//!   and basin).
//! - [`format`](mod@format): how numbers are written, one formatter for the CLI and
//!   the page.
//! - [`embed`]: the embedding protocol's inbound messages, parsed without a
//!   DOM.
//! - [`i18n`]: the page's words in six languages (the package
//!   `bslip-i18n`, `src/i18n/`): Fluent message files, typed arguments,
//!   plural and number formatting through traits, the language negotiated
//!   (no DOM); [`words`]: the model's typed values as its messages.
//!
//! The CLI is `src/bin/bslip/`; the page is the package `bslip-web` in
//! `src/web/` (ARCHITECTURE.md).

pub mod embed;
pub mod format;
pub use bslip_i18n as i18n;
pub mod model;
pub mod plot;
pub mod schedule;
pub mod words;
