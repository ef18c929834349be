//! The search for fixed points (appendix c and beyond): the seed loop of
//! the paper — Broyden from each seed, then its iteration with Broyden from
//! the iterates — on the search phase's solver, every root then polished by
//! Newton at the caller's solver ([`polish_walking`], [`polish_running`]).

use super::bracket::bracket_running;
use super::config::SearchConfig;
use super::point::{FixedPoint, FoundBy, Search, SeedOutcome};
use super::polish::{polish_running, polish_walking};
use super::seeds::{running_seeds, walking_seeds};
use crate::model::maps::failure::StepFailure;
use crate::model::maps::newton::{broyden, Known, MapPoint, NewtonConfig, NewtonOutcome};
use crate::model::maps::return_map::{
    running_map, running_map_derivative, walking_map, walking_map_jacobian,
};
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::Params;

/// A point of a return map's domain that names a fixed point.
trait Located: MapPoint {
    fn of(fp: &FixedPoint) -> Self;
}

impl Located for [f64; 2] {
    fn of(fp: &FixedPoint) -> Self {
        [fp.dx.unwrap_or(0.0), fp.y]
    }
}

impl Located for f64 {
    fn of(fp: &FixedPoint) -> Self {
        fp.y
    }
}

/// Iterations between Newton attempts from an iterate.
const NEWTON_EVERY: usize = 8;

/// A map with and without its derivative.
type Plain<'a, S> = &'a dyn Fn(S) -> Result<S, StepFailure>;
type WithDerivative<'a, S> = &'a dyn Fn(S) -> Result<(S, <S as MapPoint>::Jacobian), StepFailure>;
/// Newton with the caller's solver from a point the search found: the
/// fixed point there with its stability, or `None`.
type Polish<'a, S> = &'a dyn Fn(S) -> Option<FixedPoint>;

/// What the search driver needs of a gait. `map` and `map_d` use the
/// search phase's solver, `polish` the caller's.
struct Problem<'a, S: Located> {
    map: Plain<'a, S>,
    map_d: WithDerivative<'a, S>,
    polish: Polish<'a, S>,
    newton: NewtonConfig,
    /// The body (lengths in units of its l0) and the search's settings:
    /// which roots are one fixed point ([`SearchConfig::same_fixed_point`]).
    params: &'a Params,
    opts: SearchConfig,
    capture: f64,
    same_root: f64,
    seed_newton_stride: usize,
    max_iterations: usize,
    /// The derivative estimate Broyden carries from run to run.
    jac: std::cell::RefCell<Option<S::Jacobian>>,
}

impl<S: Located> Problem<'_, S> {
    /// Records a search result in `fps`: a converged root is polished and
    /// added unless it equals one there. Returns the fixed point's index.
    fn record(
        &self,
        fps: &mut Vec<FixedPoint>,
        out: NewtonOutcome<S>,
        by: FoundBy,
        seed: Option<usize>,
    ) -> Option<usize> {
        let idx = match out {
            NewtonOutcome::NearKnown(i) => i,
            NewtonOutcome::Converged { s, .. } => {
                // A root of the search phase on a known fixed point is it.
                if let Some(i) = fps
                    .iter()
                    .position(|f| S::of(f).minus(s).norm() < self.same_root)
                {
                    return self.attribute(fps, i, seed);
                }
                let mut fp = (self.polish)(s)?;
                match fps
                    .iter()
                    .position(|f| self.opts.same_fixed_point(self.params, f, &fp))
                {
                    Some(i) => i,
                    None => {
                        fp.found_by = by;
                        fps.push(fp);
                        fps.len() - 1
                    }
                }
            }
            _ => return None,
        };
        self.attribute(fps, idx, seed)
    }

    /// Notes that `seed` led to fixed point `idx`; returns `idx`.
    fn attribute(&self, fps: &mut [FixedPoint], idx: usize, seed: Option<usize>) -> Option<usize> {
        if let Some(seed) = seed {
            if !fps[idx].seeds.contains(&seed) {
                fps[idx].seeds.push(seed);
            }
        }
        Some(idx)
    }

    fn broyden_from(
        &self,
        s: S,
        start: Result<S, StepFailure>,
        fps: &[FixedPoint],
    ) -> NewtonOutcome<S> {
        // A run ends near a known stable point (Broyden converges there from
        // so close); near an unstable one only within `same_root`, since a
        // stable point may lie just beside it.
        let known: Vec<Known<S>> = fps
            .iter()
            .map(|f| Known {
                at: S::of(f),
                radius: if f.stable {
                    self.capture
                } else {
                    self.same_root
                },
            })
            .collect();
        let mut jac = self.jac.borrow_mut();
        broyden(
            &self.map,
            &self.map_d,
            s,
            start,
            &mut jac,
            &self.newton,
            &known,
        )
    }

    /// The seed loop: Broyden from every `seed_newton_stride`-th seed; unless that found a stable
    /// fixed point, the paper's iteration, stopped early when it fails,
    /// stalls or comes within `capture` of a known stable fixed point, with
    /// Broyden from the iterate every [`NEWTON_EVERY`] steps; an undecided
    /// iteration is polished from its last iterate.
    fn search(&self, seeds: &[S], fps: &mut Vec<FixedPoint>) -> Vec<SeedOutcome> {
        let mut outcomes = Vec::with_capacity(seeds.len());
        for (j, &s0) in seeds.iter().enumerate() {
            let first = match (self.map)(s0) {
                Ok(v) => v,
                Err(failure) => {
                    outcomes.push(SeedOutcome::Failed { steps: 0, failure });
                    continue;
                }
            };
            if j % self.seed_newton_stride == 0 {
                let out = self.broyden_from(s0, Ok(first), fps);
                if let Some(i) = self.record(fps, out, FoundBy::NewtonFromSeed, Some(j)) {
                    if fps[i].stable {
                        outcomes.push(SeedOutcome::Found { index: i });
                        continue;
                    }
                }
            }
            outcomes.push(self.iterate(j, first, fps));
        }
        outcomes
    }

    /// The paper's iteration of seed `j` from its first image `s`.
    fn iterate(&self, j: usize, mut s: S, fps: &mut Vec<FixedPoint>) -> SeedOutcome {
        let mut steps = 1;
        loop {
            let near_stable = fps
                .iter()
                .position(|f| f.stable && S::of(f).minus(s).norm() < self.capture);
            if let Some(i) = near_stable {
                if !fps[i].seeds.contains(&j) {
                    fps[i].seeds.push(j);
                }
                return SeedOutcome::Found { index: i };
            }
            if steps >= self.max_iterations {
                break;
            }
            let image = (self.map)(s);
            // Now and then, Broyden from the iterate: a slowly converging
            // iteration (|λ| near 1) ends as soon as that lands on a stable point.
            if steps % NEWTON_EVERY == 0 {
                let out = self.broyden_from(s, image, fps);
                if let Some(i) = self.record(fps, out, FoundBy::NewtonFromIterate, Some(j)) {
                    if fps[i].stable {
                        return SeedOutcome::Found { index: i };
                    }
                }
            }
            match image {
                Ok(next) => {
                    let moved = next.minus(s).norm();
                    s = next;
                    steps += 1;
                    if moved < self.capture * 1e-3 {
                        break; // stalled: Broyden polishes below
                    }
                }
                Err(failure) => return SeedOutcome::Failed { steps, failure },
            }
        }
        let out = self.broyden_from(s, (self.map)(s), fps);
        match self.record(fps, out, FoundBy::NewtonFromIterate, Some(j)) {
            Some(index) => SeedOutcome::Found { index },
            None => SeedOutcome::Undecided,
        }
    }
}

/// All walking fixed points reachable from the paper's seeds.
pub fn find_walking(p: &Params, cfg: &SolverConfig, opts: &SearchConfig) -> Search {
    let coarse = opts.search_solver(cfg);
    let seed_heights = walking_seeds(p, opts.seeds);
    let seeds: Vec<[f64; 2]> = seed_heights.iter().map(|&y| [0.0, y]).collect();
    let maps = Maps {
        map: &|s| walking_map(p, &coarse, s),
        map_d: &|s| walking_map_jacobian(p, &coarse, s),
        polish: &|s| polish_walking(p, cfg, opts, s),
    };
    run(p, cfg, opts, &seeds, seed_heights, &maps, |_, _| {})
}

/// All running fixed points: those the seeds reach and every sign change of
/// `R(y) − y` that [`bracket_running`] finds.
pub fn find_running(p: &Params, cfg: &SolverConfig, opts: &SearchConfig) -> Search {
    let coarse = opts.search_solver(cfg);
    let seed_heights = running_seeds(p, opts.seeds);
    let maps = Maps {
        map: &|y| running_map(p, &coarse, y),
        map_d: &|y| running_map_derivative(p, &coarse, y),
        polish: &|y| polish_running(p, cfg, opts, y),
    };
    run(
        p,
        cfg,
        opts,
        &seed_heights.clone(),
        seed_heights,
        &maps,
        |problem, fps| {
            // A root the seeds already found keeps its seeds and origin.
            for (_, out) in bracket_running(p, opts, &problem.map_d, &problem.newton) {
                problem.record(fps, out, FoundBy::Bracket, None);
            }
        },
    )
}

/// A gait's maps for the search: the map and the map with its derivative
/// at the search phase's solver, and the polish at the caller's.
struct Maps<'a, S: Located> {
    map: Plain<'a, S>,
    map_d: WithDerivative<'a, S>,
    polish: Polish<'a, S>,
}

/// The search with `maps` from `seeds` (at `seed_heights`); `after` may add
/// fixed points found otherwise. Counts the map evaluations.
fn run<S: Located>(
    p: &Params,
    cfg: &SolverConfig,
    opts: &SearchConfig,
    seeds: &[S],
    seed_heights: Vec<f64>,
    maps: &Maps<S>,
    after: impl FnOnce(&Problem<S>, &mut Vec<FixedPoint>),
) -> Search {
    let count = std::cell::Cell::new(0u64);
    let tick = || count.set(count.get() + 1);
    let map = |s| {
        tick();
        (maps.map)(s)
    };
    let map_d = |s| {
        tick();
        (maps.map_d)(s)
    };
    let polish = |s| {
        tick();
        (maps.polish)(s)
    };
    let problem = Problem {
        map: &map,
        map_d: &map_d,
        polish: &polish,
        newton: opts.search_newton(p, cfg),
        params: p,
        opts: *opts,
        capture: opts.capture * p.leg_length(),
        same_root: opts.same_root * p.leg_length(),
        seed_newton_stride: opts.seed_newton_stride.max(1),
        max_iterations: opts.max_iterations,
        jac: std::cell::RefCell::new(None),
    };
    let mut fixed_points = Vec::new();
    let seed_outcomes = problem.search(seeds, &mut fixed_points);
    after(&problem, &mut fixed_points);
    Search {
        fixed_points,
        seed_heights,
        seed_outcomes,
        evaluations: count.get(),
    }
}
