//! Shared fixtures: the literature parameter sets of `model::studies::presets`
//! — the examples A–C of the paper's figure 3 (Geyer, Seyfarth & Blickhan
//! 2006) and spring–mass running — and their most stable fixed points
//! (`model::studies::report::best`, as the CLI and the page choose them).
#![allow(dead_code)]

pub mod files;
pub mod ridders;

use bslip::model::maps::fixed_points::{find_running, find_walking};
use bslip::model::maps::fixed_points::{FixedPoint, Search, SearchConfig};
use bslip::model::maps::gait::Gait;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::Params;
use bslip::model::studies::presets::{A, B, C, RUNNING};
use bslip::model::studies::report::best;

/// Example A: α0 = 69°, k = 14 kN/m, Es = 816 J.
pub fn a() -> Params {
    A.params()
}
/// Example B: α0 = 73°, k = 14 kN/m, Es = 816 J.
pub fn b() -> Params {
    B.params()
}
/// Example C: α0 = 76.5°, k = 20 kN/m, Es = 816 J.
pub fn c() -> Params {
    C.params()
}
/// Spring–mass running (Seyfarth et al. 2002): α0 = 68°, k = 20 kN/m, Es = 1785 J.
pub fn running() -> Params {
    RUNNING.params()
}

/// The most stable fixed point of a search of `gait`; panics if none is stable.
fn most_stable(search: Search, gait: Gait) -> FixedPoint {
    best(&search.fixed_points)
        .cloned()
        .unwrap_or_else(|| panic!("a stable {gait} fixed point"))
}

/// The stable walking fixed point with the smallest max |λ|.
pub fn stable_walking(p: &Params, cfg: &SolverConfig) -> FixedPoint {
    most_stable(
        find_walking(p, cfg, &SearchConfig::default()),
        Gait::Walking,
    )
}

/// The stable running fixed point with the smallest max |λ|.
pub fn stable_running(p: &Params, cfg: &SolverConfig) -> FixedPoint {
    most_stable(
        find_running(p, cfg, &SearchConfig::default()),
        Gait::Running,
    )
}
