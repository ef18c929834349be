//! The settings of the search: seeds, iterations, tolerances, and the
//! search phase's looser solver and Newton.

use super::point::FixedPoint;
use crate::model::maps::newton::NewtonConfig;
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::Params;
use serde::{Deserialize, Serialize};

/// Settings of the search.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SearchConfig {
    /// Number of seed heights (paper: 50).
    pub seeds: usize,
    /// Iterations per seed (paper: 99).
    pub max_iterations: usize,
    /// Newton iterations per start.
    pub newton_iterations: usize,
    /// Residual |R(s) − s| (in units of l0) at which Newton has converged.
    pub residual_tol: f64,
    /// Fixed points closer than this (units of l0) are the same.
    pub dedupe_tol: f64,
    /// An iterate this close (units of l0) to a known stable fixed point is
    /// taken to converge to it.
    pub capture: f64,
    /// A Broyden iterate this close (units of l0) to a known unstable fixed
    /// point is taken for it; and a root of the search phase this close to
    /// a known fixed point is that one (the search phase's roots are good to
    /// about that: residuals of 1e-6 l0). Small: two fixed points can lie a
    /// fraction of a millimetre apart (at 72°, 15.75 kN/m, 780 J a stable
    /// and an unstable one 0.37 mm), and a capture wider than that would hide
    /// the second behind the first.
    pub same_root: f64,
    /// Broyden runs from every `seed_newton_stride`-th seed before its
    /// iteration (1: from every seed). Every seed is still iterated as in
    /// the paper; the Broyden runs only find fixed points sooner.
    pub seed_newton_stride: usize,
    /// Grid intervals of the running bracket search over [y_TD, Es/(m g)].
    pub bracket_intervals: usize,
    /// Integrator tolerance of the search phase (seeds, iteration, Broyden;
    /// never tighter than the caller's). Every fixed point found is then
    /// polished by Newton with the caller's solver, and its stability
    /// comes from there.
    pub search_tol: f64,
    /// Largest integrator step of the search phase, in units of sqrt(l0/g)
    /// (never smaller than the caller's).
    pub search_max_step: f64,
}

impl Default for SearchConfig {
    fn default() -> Self {
        SearchConfig {
            seeds: 50,
            max_iterations: 99,
            newton_iterations: 25,
            residual_tol: 1e-10,
            dedupe_tol: 1e-7,
            capture: 1e-3,
            same_root: 1e-4,
            seed_newton_stride: 2,
            bracket_intervals: 100,
            search_tol: 1e-8,
            search_max_step: 0.2,
        }
    }
}

impl SearchConfig {
    /// The Newton settings for the body of `p` (lengths scaled by l0).
    pub fn newton(&self, p: &Params) -> NewtonConfig {
        let l0 = p.leg_length();
        NewtonConfig {
            iterations: self.newton_iterations,
            residual_tol: self.residual_tol * l0,
            max_move: 0.1 * l0,
        }
    }

    /// The search phase's solver: `cfg` with [`SearchConfig::search_tol`]
    /// and [`SearchConfig::search_max_step`] where those are looser.
    pub fn search_solver(&self, cfg: &SolverConfig) -> SolverConfig {
        SolverConfig {
            tol: cfg.tol.max(self.search_tol),
            max_step: cfg.max_step.max(self.search_max_step),
            event_tol: cfg.event_tol.max(1e-10),
            ..*cfg
        }
    }

    /// Whether `a` and `b` are one fixed point for the body of `p`: the same
    /// gait, apex states (Δx, y) closer than [`SearchConfig::dedupe_tol`]
    /// (the search's own rule, and that of every caller that adds fixed
    /// points to a search's).
    pub fn same_fixed_point(&self, p: &Params, a: &FixedPoint, b: &FixedPoint) -> bool {
        a.gait == b.gait && a.distance(b) < self.dedupe_tol * p.leg_length()
    }

    /// The search phase's Newton settings: residuals to 100 times its
    /// tolerance (its maps are that noisy), the rest as [`SearchConfig::newton`].
    pub fn search_newton(&self, p: &Params, cfg: &SolverConfig) -> NewtonConfig {
        let fine = self.newton(p);
        NewtonConfig {
            residual_tol: fine
                .residual_tol
                .max(100.0 * self.search_solver(cfg).tol * p.leg_length()),
            ..fine
        }
    }
}
