//! A fixed point with its stability (the eigenvalues and eigenvectors of
//! the exact Jacobian; stable when every |λ| < 1), how it was found, and
//! what a search returns.

use crate::model::maps::failure::StepFailure;
use crate::model::maps::gait::Gait;
use crate::model::maps::linalg::{eigenvalues2, eigenvectors2, Complex, Mat2};
use crate::model::maps::return_map::{running_map_derivative, walking_map_jacobian};
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::Params;
use serde::{Deserialize, Serialize};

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

impl FixedPoint {
    /// The distance between the apex states (Δx, y) of `self` and `other`
    /// (m); a running fixed point's Δx is 0.
    pub fn distance(&self, other: &FixedPoint) -> f64 {
        let dx = self.dx.unwrap_or(0.0) - other.dx.unwrap_or(0.0);
        dx.hypot(self.y - other.y)
    }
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
