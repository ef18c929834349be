//! Fixed points of the apex return maps and their stability (appendix b–d).
//!
//! **Walking** follows the paper — 50 apex heights evenly from l0 sin α0 to
//! l0 with Δx = 0, each iterated up to 99 times — and goes beyond it with
//! Newton's method on `R(s) − s` from each seed and from the iterates, which
//! also finds unstable fixed points and polishes slowly converging ones.
//!
//! **Running** does the same with its seeds and adds a bracket search
//! ([`bracket::bracket_running`]): `R(y) − y` on a grid of heights from just above
//! y_TD, refined towards the ends of the map's domain and wherever the
//! residual turns back towards zero, each sign change polished by Newton.
//! A 1-D map has no other place for a fixed point to hide.
//!
//! Fixed points closer than [`SearchConfig::dedupe_tol`] are one.
//! Stability: the eigenvalues of the exact Jacobian ([`crate::model::maps::variational`]);
//! stable when every |λ| < 1.
//!
//! The search in one folder, each file one part of it:
//!
//! - [`config`]: [`SearchConfig`], the settings, and the search phase's
//!   looser solver;
//! - [`seeds`]: the paper's seed heights;
//! - [`search`]: the two phases — the paper's seed loop (Broyden from each
//!   seed, then its iteration with Broyden from the iterates) on the search
//!   phase's solver, and for running the [`bracket`] search — every root
//!   then handed to
//! - [`polish`]: Newton at the caller's solver, with stability;
//! - [`point`]: [`FixedPoint`] and its stability, and [`Search`], what a
//!   search returns.

pub mod bracket;
pub mod config;
pub mod point;
pub mod polish;
pub mod search;
pub mod seeds;

pub use config::SearchConfig;
pub use point::{
    running_fixed_point, running_fixed_point_of, walking_fixed_point, walking_fixed_point_of,
    FixedPoint, FoundBy, Search, SeedOutcome,
};
pub use polish::{polish_running, polish_walking};
pub use search::{find_running, find_walking};
pub use seeds::{running_seeds, walking_seeds};
