//! The settings of a continuation.

use crate::model::plant::hybrid::SolverConfig;
use serde::{Deserialize, Serialize};

/// Settings of one- and two-parameter continuation. Lengths of arclength
/// are in the continuation's units: l0 for the apex coordinates, and for
/// the parameters 1°, and for the paper's body 1 kN/m or 10 J (for
/// another body the same k̂ or Ês: [`super::problem::scale`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContinuationConfig {
    /// The integrator of every map evaluation.
    pub solver: SolverConfig,
    /// The first step's arclength.
    pub initial_step: f64,
    /// The shortest step before the branch counts as ended.
    pub min_step: f64,
    /// The longest step.
    pub max_step: f64,
    /// Below this step a map failure at the predicted point is taken for
    /// the end of the branch (and located), not for a step too long.
    pub end_step: f64,
    /// Most points of one branch or curve.
    pub max_points: usize,
    /// Most Newton iterations of one correction.
    pub max_iterations: usize,
    /// |R(s) − s| at which a correction has converged (units of l0).
    pub residual_tol: f64,
    /// A correction has converged when, besides, its last Newton step was
    /// shorter than this (quadratic convergence: the point is then good to
    /// about its square).
    pub step_tol: f64,
    /// Test functions of two-parameter continuation converge to this (the
    /// exact Jacobian's own noise is about 1e-9 at strongly unstable points).
    pub test_tol: f64,
    /// Width (in the scaled parameter: 1e-9° of α0, 1e-9 kN/m of k,
    /// 1e-8 J of Es) to which a change is located.
    pub locate_tol: f64,
    /// Largest turn of the tangent in one step (cosine of the angle).
    pub min_cos: f64,
    /// A correction longer than this fraction of the step is checked by
    /// two half steps, which must arrive within half the correction of the
    /// same point. On a curve that turns by θ over the step the correction
    /// is about θ/2 of it and the two half steps arrive within θ²/8 of it
    /// (a circle's arcs); Newton that converged onto another branch lying
    /// beside this one (past the branch's end) is not confirmed.
    pub verify_correction: f64,
    /// Relative difference step of the test functions' gradients
    /// (two-parameter continuation).
    pub gradient_step: f64,
    /// |R_y(0, y) − y| (units of l0) beyond which a symmetric branch is
    /// not symmetric any more.
    pub symmetry_tol: f64,
    /// Width (in σ) to which a branch's end is bisected before the zero of
    /// its margin is sought from there; where none is found it is bisected
    /// again to [`ContinuationConfig::locate_tol`].
    pub end_bisect_tol: f64,
    /// How far behind the end the bisection reached (arclength) the second
    /// point is taken from which a margin's slope is estimated
    /// (`super::end`).
    pub margin_probe: f64,
    /// How far past the end (relative to the scaled parameter there, at
    /// least 1 unit) the branch's extension is evaluated for the end's
    /// cause.
    pub past_end: f64,
}

impl Default for ContinuationConfig {
    fn default() -> Self {
        ContinuationConfig {
            solver: SolverConfig::default(),
            initial_step: 0.05,
            min_step: 1e-7,
            max_step: 0.25,
            end_step: 2e-3,
            max_points: 4000,
            max_iterations: 7,
            residual_tol: 1e-11,
            step_tol: 1e-6,
            test_tol: 1e-8,
            locate_tol: 1e-9,
            min_cos: 0.9,
            verify_correction: 0.1,
            gradient_step: 1e-6,
            symmetry_tol: 1e-8,
            end_bisect_tol: 1e-6,
            margin_probe: 1e-5,
            past_end: 1e-7,
        }
    }
}
