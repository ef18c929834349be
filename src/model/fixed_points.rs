//! Fixed points of the apex return maps and their stability (appendix b–d).
//!
//! **Walking** follows the paper — 50 apex heights evenly from l0 sin α0 to
//! l0 with Δx = 0, each iterated up to 99 times — and goes beyond it with
//! Newton's method on `R(s) − s` from each seed and from the iterates, which
//! also finds unstable fixed points and polishes slowly converging ones.
//!
//! **Running** does the same with its seeds and adds a bracket search
//! ([`bracket_running`]): `R(y) − y` on a grid of heights from just above
//! y_TD, refined towards the ends of the map's domain and wherever the
//! residual turns back towards zero, each sign change polished by Newton.
//! A 1-D map has no other place for a fixed point to hide.
//!
//! Fixed points closer than [`SearchConfig::dedupe_tol`] are one.
//! Stability: the eigenvalues of the exact Jacobian ([`super::variational`]);
//! stable when every |λ| < 1.

use super::hybrid::SolverConfig;
use super::linalg::{eigenvalues2, Complex, Mat2};
use super::newton::{broyden, newton, MapPoint, NewtonConfig, NewtonOutcome};
use super::params::Params;
use super::return_map::{running_map, running_map_derivative, walking_map, walking_map_jacobian};
use super::step::StepFailure;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// A gait: the kind of apex a return map runs between.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Gait {
    /// Apex in single support, map (Δx, y) → (Δx, y).
    Walking,
    /// Apex in flight, map y → y.
    Running,
}

impl Gait {
    /// Both gaits, walking first.
    pub const BOTH: [Gait; 2] = [Gait::Walking, Gait::Running];

    /// `walking` or `running`.
    pub fn as_str(self) -> &'static str {
        match self {
            Gait::Walking => "walking",
            Gait::Running => "running",
        }
    }
}

impl fmt::Display for Gait {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A gait name that is neither `walking` nor `running`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownGait(pub String);

impl fmt::Display for UnknownGait {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown gait {:?}: expected walking or running", self.0)
    }
}

impl std::error::Error for UnknownGait {}

impl FromStr for Gait {
    type Err = UnknownGait;
    fn from_str(s: &str) -> Result<Gait, UnknownGait> {
        Gait::BOTH
            .into_iter()
            .find(|g| g.as_str() == s)
            .ok_or_else(|| UnknownGait(s.to_string()))
    }
}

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
            capture: self.capture * l0,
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
    fn search_newton(&self, p: &Params, cfg: &SolverConfig) -> NewtonConfig {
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
    let max_abs = eig[0].abs().max(eig[1].abs());
    FixedPoint {
        gait: Gait::Walking,
        dx: Some(s[0]),
        y: s[1],
        eigenvalues: eig.to_vec(),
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
    dedupe: f64,
    capture: f64,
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
                let mut fp = (self.polish)(s)?;
                let at = S::of(&fp);
                match fps
                    .iter()
                    .position(|f| S::of(f).minus(at).norm() < self.dedupe)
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
        let known: Vec<S> = fps.iter().map(S::of).collect();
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

    /// The seed loop: Broyden from each seed; unless that found a stable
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
            let out = self.broyden_from(s0, Ok(first), fps);
            if let Some(i) = self.record(fps, out, FoundBy::NewtonFromSeed, Some(j)) {
                if fps[i].stable {
                    outcomes.push(SeedOutcome::Found { index: i });
                    continue;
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

/// Counts the evaluations of a map.
struct Counter(std::cell::Cell<u64>);

impl Counter {
    fn tick(&self) {
        self.0.set(self.0.get() + 1);
    }
}

/// All walking fixed points reachable from the paper's seeds.
pub fn find_walking(p: &Params, cfg: &SolverConfig, opts: &SearchConfig) -> Search {
    let count = Counter(std::cell::Cell::new(0));
    let coarse = opts.search_solver(cfg);
    let map = |s: [f64; 2]| {
        count.tick();
        walking_map(p, &coarse, s)
    };
    let map_d = |s: [f64; 2]| {
        count.tick();
        walking_map_jacobian(p, &coarse, s)
    };
    let polish = |s: [f64; 2]| {
        count.tick();
        polish_walking(p, cfg, opts, s)
    };
    let problem = Problem {
        map: &map,
        map_d: &map_d,
        polish: &polish,
        newton: opts.search_newton(p, cfg),
        dedupe: opts.dedupe_tol * p.leg_length(),
        capture: opts.capture * p.leg_length(),
        max_iterations: opts.max_iterations,
        jac: std::cell::RefCell::new(None),
    };
    let seed_heights = walking_seeds(p, opts.seeds);
    let seeds: Vec<[f64; 2]> = seed_heights.iter().map(|&y| [0.0, y]).collect();
    let mut fixed_points = Vec::new();
    let seed_outcomes = problem.search(&seeds, &mut fixed_points);
    Search {
        fixed_points,
        seed_heights,
        seed_outcomes,
        evaluations: count.0.get(),
    }
}

/// All running fixed points: those the seeds reach and every sign change of
/// `R(y) − y` that [`bracket_running`] finds.
pub fn find_running(p: &Params, cfg: &SolverConfig, opts: &SearchConfig) -> Search {
    let count = Counter(std::cell::Cell::new(0));
    let coarse = opts.search_solver(cfg);
    let map = |y: f64| {
        count.tick();
        running_map(p, &coarse, y)
    };
    let map_d = |y: f64| {
        count.tick();
        running_map_derivative(p, &coarse, y)
    };
    let polish = |y: f64| {
        count.tick();
        polish_running(p, cfg, opts, y)
    };
    let problem = Problem {
        map: &map,
        map_d: &map_d,
        polish: &polish,
        newton: opts.search_newton(p, cfg),
        dedupe: opts.dedupe_tol * p.leg_length(),
        capture: opts.capture * p.leg_length(),
        max_iterations: opts.max_iterations,
        jac: std::cell::RefCell::new(None),
    };
    let seed_heights = running_seeds(p, opts.seeds);
    let mut fixed_points = Vec::new();
    let seed_outcomes = problem.search(&seed_heights, &mut fixed_points);
    // A root the seeds already found keeps its seeds and origin.
    for (_, out) in bracket_running(p, opts, &map_d, &problem.newton) {
        problem.record(&mut fixed_points, out, FoundBy::Bracket, None);
    }
    Search {
        fixed_points,
        seed_heights,
        seed_outcomes,
        evaluations: count.0.get(),
    }
}

/// Deepest subdivision of one grid interval of the bracket search.
const BRACKET_DEPTH: usize = 40;

/// The residual `R(y) − y` and its derivative at one height, or the failure.
type Sample = Option<(f64, f64)>;

/// Every sign change of `g(y) = R(y) − y` over the running map's domain
/// (y_TD, Es/(m g)), each with Newton's result from inside it.
///
/// `g` and `g'` are sampled on `opts.bracket_intervals` equal intervals from
/// y_TD + 1e-9 l0; an interval is halved again (to depth `BRACKET_DEPTH`, 40)
/// while one end's step fails and the other's does not (the domain ends
/// inside: a root can sit next to it, as just above y_TD), and while the
/// cubic through both ends' values and slopes comes closer to zero than a
/// quarter of the ends' smaller |g| with the slopes turning (two roots may
/// hide between the ends).
pub fn bracket_running<M>(
    p: &Params,
    opts: &SearchConfig,
    map_d: &M,
    newton_cfg: &NewtonConfig,
) -> Vec<(f64, NewtonOutcome<f64>)>
where
    M: Fn(f64) -> Result<(f64, f64), StepFailure>,
{
    let lo = p.touchdown_height() + 1e-9 * p.leg_length();
    let hi = p.energy() / p.body_weight();
    if hi.is_nan() || hi <= lo || opts.bracket_intervals == 0 {
        return Vec::new();
    }
    let sample = |y: f64| -> Sample { map_d(y).ok().map(|(r, d)| (r - y, d - 1.0)) };
    let n = opts.bracket_intervals;
    // The last point stays below Es/(m g), where vx = 0.
    let ys: Vec<f64> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .map(|y| y.min(hi - 1e-9 * p.leg_length()))
        .collect();
    let gs: Vec<Sample> = ys.iter().map(|&y| sample(y)).collect();
    let mut brackets = Vec::new();
    let mut stack: Vec<(f64, Sample, f64, Sample, usize)> = ys
        .windows(2)
        .zip(gs.windows(2))
        .map(|(y, g)| (y[0], g[0], y[1], g[1], 0))
        .collect();
    while let Some((a, ga, b, gb, depth)) = stack.pop() {
        let split = match (ga, gb) {
            (Some((va, _)), Some((vb, _))) if (va <= 0.0) != (vb <= 0.0) => {
                brackets.push((a, va, b, vb));
                false
            }
            (Some((va, da)), Some((vb, db))) => may_hide_two_roots(a, va, da, b, vb, db),
            (Some(_), None) | (None, Some(_)) => true,
            (None, None) => false,
        };
        if split && depth < BRACKET_DEPTH {
            let m = 0.5 * (a + b);
            let gm = sample(m);
            stack.push((a, ga, m, gm, depth + 1));
            stack.push((m, gm, b, gb, depth + 1));
        }
    }
    brackets.sort_by(|x, y| x.0.total_cmp(&y.0));
    brackets
        .into_iter()
        .map(|(a, va, b, vb)| root_in_bracket(map_d, (a, va), (b, vb), newton_cfg))
        .collect()
}

/// The root of `g(y) = R(y) − y` inside `[a, b]`, where `g(a)` and `g(b)`
/// have opposite signs: Newton steps that stay inside the bracket, else
/// bisection, the bracket shrinking with every evaluation. Returns the last
/// point and how it ended.
fn root_in_bracket<M>(
    map_d: &M,
    (mut a, mut va): (f64, f64),
    (mut b, _): (f64, f64),
    cfg: &NewtonConfig,
) -> (f64, NewtonOutcome<f64>)
where
    M: Fn(f64) -> Result<(f64, f64), StepFailure>,
{
    let mut y = 0.5 * (a + b);
    for _ in 0..4 * cfg.iterations {
        let (r, d) = match map_d(y) {
            Ok(v) => v,
            Err(e) => return (y, NewtonOutcome::StartFailed(e)),
        };
        let g = r - y;
        if g.abs() < cfg.residual_tol || b - a < 1e-3 * cfg.residual_tol {
            let out = NewtonOutcome::Converged {
                s: y,
                residual: g.abs(),
                jacobian: d,
            };
            return (y, out);
        }
        if (g <= 0.0) == (va <= 0.0) {
            a = y;
            va = g;
        } else {
            b = y;
        }
        let newton = f64::newton_step(&d, g).map(|step| y + step);
        y = match newton {
            Some(next) if next > a && next < b => next,
            _ => 0.5 * (a + b),
        };
    }
    (y, NewtonOutcome::Stalled)
}

/// Whether the cubic Hermite interpolant of `g` on `[a, b]` (values and
/// slopes at both ends, same sign of `g`) turns and comes within a quarter
/// of the ends' smaller |g| of zero, or crosses it.
fn may_hide_two_roots(a: f64, va: f64, da: f64, b: f64, vb: f64, db: f64) -> bool {
    let h = b - a;
    // The slope towards zero at one end and away from it at the other.
    let turning = if va > 0.0 {
        da < 0.0 && db > 0.0
    } else {
        da > 0.0 && db < 0.0
    };
    if !turning {
        return false;
    }
    let floor = 0.25 * va.abs().min(vb.abs());
    (1..8).any(|i| {
        let s = i as f64 / 8.0;
        let h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
        let h10 = s * (1.0 - s) * (1.0 - s);
        let h01 = s * s * (3.0 - 2.0 * s);
        let h11 = s * s * (s - 1.0);
        let v = h00 * va + h * h10 * da + h01 * vb + h * h11 * db;
        v.abs() < floor || (v > 0.0) != (va > 0.0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gait_names_round_trip() {
        for g in Gait::BOTH {
            assert_eq!(g.as_str().parse::<Gait>(), Ok(g));
            assert_eq!(
                serde_json::to_string(&g).unwrap(),
                format!("\"{}\"", g.as_str())
            );
        }
        assert!("hopping".parse::<Gait>().is_err());
    }

    #[test]
    fn bracket_search_finds_close_root_pairs_and_roots_at_the_domain_edge() {
        // A synthetic map on the running domain of p: R(y) − y is a cubic
        // with two roots 1e-3 apart inside one grid interval and a third
        // 1e-4 below the end of the domain, past which every step fails.
        let p = Params::paper(67.0, 20_000.0, 2000.0).unwrap();
        let lo = p.touchdown_height();
        let hi = p.energy() / p.body_weight();
        let grid = (hi - lo) / 100.0;
        let r1 = lo + 10.37 * grid;
        let r2 = r1 + 1e-3;
        let edge = lo + 30.5 * grid;
        let r3 = edge - 1e-4;
        let map_d = |y: f64| {
            if y > edge {
                return Err(StepFailure::NoApex { limit: 1.0 });
            }
            let g = (y - r1) * (y - r2) * (y - r3);
            let dg = (y - r2) * (y - r3) + (y - r1) * (y - r3) + (y - r1) * (y - r2);
            Ok((y + g, 1.0 + dg))
        };
        let cfg = NewtonConfig {
            iterations: 50,
            residual_tol: 1e-14,
            capture: 1e-9,
            max_move: 0.1,
        };
        let found = bracket_running(&p, &SearchConfig::default(), &map_d, &cfg);
        let roots: Vec<f64> = found
            .iter()
            .map(|(y, out)| {
                assert!(matches!(out, NewtonOutcome::Converged { .. }), "{out:?}");
                *y
            })
            .collect();
        assert_eq!(roots.len(), 3, "{roots:?}");
        for (got, want) in roots.iter().zip([r1, r2, r3]) {
            assert!((got - want).abs() < 1e-9, "{got} vs {want}");
        }
    }
}
