//! Newton from a guess (a neighbouring cell's fixed point, a root of the
//! search phase) at the caller's solver, with stability.

use super::config::SearchConfig;
use super::point::{running_fixed_point_of, walking_fixed_point_of, FixedPoint, FoundBy};
use crate::model::maps::newton::{newton, NewtonOutcome};
use crate::model::maps::return_map::{
    running_map, running_map_derivative, walking_map, walking_map_jacobian,
};
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::Params;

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
