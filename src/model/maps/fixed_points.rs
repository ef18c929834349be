//! Fixed points of the apex return maps and their stability (appendix b–d).
//!
//! **Walking** follows the paper — 50 apex heights evenly from l0 sin α0 to
//! l0 with Δx = 0, each iterated up to 99 times — and goes beyond it with
//! Newton's method on `R(s) − s` from each seed and from the iterates, which
//! also finds unstable fixed points and polishes slowly converging ones.
//!
//! **Running** does the same with its seeds and adds a bracket search
//! ([`super::bracket::bracket_running`]): `R(y) − y` on a grid of heights from just above
//! y_TD, refined towards the ends of the map's domain and wherever the
//! residual turns back towards zero, each sign change polished by Newton.
//! A 1-D map has no other place for a fixed point to hide.
//!
//! Fixed points closer than [`SearchConfig::dedupe_tol`] are one.
//! Stability: the eigenvalues of the exact Jacobian ([`super::variational`]);
//! stable when every |λ| < 1.

use super::failure::StepFailure;
use super::gait::Gait;
use super::linalg::{eigenvalues2, eigenvectors2, Complex, Mat2};
use super::newton::{newton, NewtonConfig, NewtonOutcome};
use super::return_map::{running_map, running_map_derivative, walking_map, walking_map_jacobian};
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

/// How a fixed point was first found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FoundBy {
    /// Newton started at a seed.
    NewtonFromSeed,
    /// Newton started at an iterate of the paper's iteration.
    NewtonFromIterate,
    /// Newton from a caller's start (continuation).
    NewtonFromGuess,
    /// Newton inside a sign change of R(y) − y (running bracket search).
    Bracket,
}

/// A fixed point of a return map with its stability.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FixedPoint {
    /// Walking or running.
    pub gait: Gait,
    /// Δx* (walking only).
    pub dx: Option<f64>,
    /// Apex height y* (m).
    pub y: f64,
    /// Eigenvalues of the Jacobian (two for walking, one for running), largest first.
    pub eigenvalues: Vec<Complex>,
    /// A unit eigenvector for each eigenvalue, in the map's coordinates
    /// (`[Δx, y]` for walking, `[y]` for running); complex components for a
    /// complex pair.
    pub eigenvectors: Vec<Vec<Complex>>,
    /// max |λ|.
    pub max_abs_eigenvalue: f64,
    /// Every |λ| < 1.
    pub stable: bool,
    /// |R(s*) − s*| (m).
    pub residual: f64,
    /// How it was first found.
    pub found_by: FoundBy,
    /// Indices of the seeds that led to it (by Newton or by iteration).
    pub seeds: Vec<usize>,
}

/// What became of one seed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "outcome")]
pub enum SeedOutcome {
    /// It led to the fixed point with this index.
    Found {
        /// Index into [`Search::fixed_points`].
        index: usize,
    },
    /// Its iteration failed after `steps` good steps.
    Failed {
        /// Good steps before the failure.
        steps: usize,
        /// The failure.
        failure: StepFailure,
    },
    /// It neither failed nor converged within the iteration limit.
    Undecided,
}

/// Result of a search.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Search {
    /// Distinct fixed points, in order of discovery.
    pub fixed_points: Vec<FixedPoint>,
    /// Seed heights (m).
    pub seed_heights: Vec<f64>,
    /// Outcome of each seed.
    pub seed_outcomes: Vec<SeedOutcome>,
    /// Return-map evaluations used (with or without the derivative).
    pub evaluations: u64,
}

/// A walking fixed point at `s` with Jacobian `jac`.
pub fn walking_fixed_point_of(
    s: [f64; 2],
    jac: &Mat2,
    residual: f64,
    found_by: FoundBy,
) -> FixedPoint {
    let eig = eigenvalues2(jac);
    let vecs = eigenvectors2(jac, &eig);
    let max_abs = eig[0].abs().max(eig[1].abs());
    FixedPoint {
        gait: Gait::Walking,
        dx: Some(s[0]),
        y: s[1],
        eigenvalues: eig.to_vec(),
        eigenvectors: vecs.iter().map(|v| v.to_vec()).collect(),
        max_abs_eigenvalue: max_abs,
        stable: max_abs < 1.0,
        residual,
        found_by,
        seeds: Vec::new(),
    }
}

/// A running fixed point at `y` with derivative `d`.
pub fn running_fixed_point_of(y: f64, d: f64, residual: f64, found_by: FoundBy) -> FixedPoint {
    FixedPoint {
        gait: Gait::Running,
        dx: None,
        y,
        eigenvalues: vec![Complex { re: d, im: 0.0 }],
        eigenvectors: vec![vec![Complex { re: 1.0, im: 0.0 }]],
        max_abs_eigenvalue: d.abs(),
        stable: d.abs() < 1.0,
        residual,
        found_by,
        seeds: Vec::new(),
    }
}

/// Stability of a walking fixed point `s` (the exact Jacobian there).
pub fn walking_fixed_point(
    p: &Params,
    cfg: &SolverConfig,
    s: [f64; 2],
    residual: f64,
    found_by: FoundBy,
) -> Result<FixedPoint, StepFailure> {
    let (_, jac) = walking_map_jacobian(p, cfg, s)?;
    Ok(walking_fixed_point_of(s, &jac, residual, found_by))
}

/// Stability of a running fixed point `y` (the exact derivative there).
pub fn running_fixed_point(
    p: &Params,
    cfg: &SolverConfig,
    y: f64,
    residual: f64,
    found_by: FoundBy,
) -> Result<FixedPoint, StepFailure> {
    let (_, d) = running_map_derivative(p, cfg, y)?;
    Ok(running_fixed_point_of(y, d, residual, found_by))
}

/// Newton from a walking apex `guess` (e.g. a neighbouring cell's fixed
/// point), with stability.
pub fn polish_walking(
    p: &Params,
    cfg: &SolverConfig,
    opts: &SearchConfig,
    guess: [f64; 2],
) -> Option<FixedPoint> {
    let map = |s: [f64; 2]| walking_map(p, cfg, s);
    let map_d = |s: [f64; 2]| walking_map_jacobian(p, cfg, s);
    match newton(&map, &map_d, guess, map_d(guess), &opts.newton(p), &[]) {
        NewtonOutcome::Converged {
            s,
            residual,
            jacobian,
        } => Some(walking_fixed_point_of(
            s,
            &jacobian,
            residual,
            FoundBy::NewtonFromGuess,
        )),
        _ => None,
    }
}

/// Newton from a running apex height `guess`, with stability.
pub fn polish_running(
    p: &Params,
    cfg: &SolverConfig,
    opts: &SearchConfig,
    guess: f64,
) -> Option<FixedPoint> {
    let map = |y: f64| running_map(p, cfg, y);
    let map_d = |y: f64| running_map_derivative(p, cfg, y);
    match newton(&map, &map_d, guess, map_d(guess), &opts.newton(p), &[]) {
        NewtonOutcome::Converged {
            s,
            residual,
            jacobian,
        } => Some(running_fixed_point_of(
            s,
            jacobian,
            residual,
            FoundBy::NewtonFromGuess,
        )),
        _ => None,
    }
}

/// The walking seed heights: `n` evenly from l0 sin α0 to l0 (appendix c).
pub fn walking_seeds(p: &Params, n: usize) -> Vec<f64> {
    let lo = p.touchdown_height();
    let hi = p.leg_length();
    (0..n)
        .map(|j| {
            if n == 1 {
                lo
            } else {
                lo + (hi - lo) * j as f64 / (n - 1) as f64
            }
        })
        .collect()
}

/// The running seeds: `n` heights evenly from y_TD up to (not including)
/// Es/(m g), where the forward speed would vanish.
pub fn running_seeds(p: &Params, n: usize) -> Vec<f64> {
    let lo = p.touchdown_height();
    let hi = p.energy() / p.body_weight();
    if hi <= lo {
        return Vec::new();
    }
    (0..n)
        .map(|j| lo + (hi - lo) * j as f64 / n as f64)
        .collect()
}
