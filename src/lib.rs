//! bslip: the bipedal spring–mass model of walking and running
//! (Geyer, Seyfarth & Blickhan 2006).

pub mod embed;
pub mod model;
pub mod plot;
pub mod schedule;

#[cfg(target_arch = "wasm32")]
pub mod web;
