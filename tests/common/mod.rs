//! Shared fixtures: the literature parameter sets — the examples A–C of the
//! paper's figure 3 (Geyer, Seyfarth & Blickhan 2006) as listed in
//! `docs/reproduction.md`, and spring–mass running.
#![allow(dead_code)]

use bslip::model::maps::fixed_points::{FixedPoint, SearchConfig};
use bslip::model::maps::search::{find_running, find_walking};
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::Params;

/// Example A: α0 = 69°, k = 14 kN/m, Es = 816 J.
pub fn a() -> Params {
    Params::paper(69.0, 14_000.0, 816.0).unwrap()
}
/// Example B: α0 = 73°, k = 14 kN/m, Es = 816 J.
pub fn b() -> Params {
    Params::paper(73.0, 14_000.0, 816.0).unwrap()
}
/// Example C: α0 = 76.5°, k = 20 kN/m, Es = 816 J.
pub fn c() -> Params {
    Params::paper(76.5, 20_000.0, 816.0).unwrap()
}
/// Spring–mass running (Seyfarth et al. 2002): α0 = 68°, k = 20 kN/m, Es = 1785 J.
pub fn running() -> Params {
    Params::paper(68.0, 20_000.0, 1785.0).unwrap()
}

/// The stable walking fixed point with the smallest max |λ|.
pub fn stable_walking(p: &Params, cfg: &SolverConfig) -> FixedPoint {
    find_walking(p, cfg, &SearchConfig::default())
        .fixed_points
        .into_iter()
        .filter(|f| f.stable)
        .min_by(|a, b| a.max_abs_eigenvalue.total_cmp(&b.max_abs_eigenvalue))
        .expect("a stable walking fixed point")
}

/// The stable running fixed point.
pub fn stable_running(p: &Params, cfg: &SolverConfig) -> FixedPoint {
    find_running(p, cfg, &SearchConfig::default())
        .fixed_points
        .into_iter()
        .find(|f| f.stable)
        .expect("a stable running fixed point")
}
