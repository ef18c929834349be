//! Fixed points of the apex return maps and their stability (appendix b, c).
//!
//! The search follows the paper — 50 apex heights evenly from l0 sin α0 to
//! l0 with Δx = 0, each iterated up to 99 times — and goes beyond it with
//! Newton's method on `R(s) − s` from each seed and from the iterates, which
//! also finds unstable fixed points and polishes slowly converging ones.
//! Fixed points closer than [`SearchConfig::dedupe_tol`] are one.
//! Stability: the eigenvalues of the central-difference Jacobian, stable
//! when every |λ| < 1 (walking) or |dR/dy| < 1 (running).

use super::hybrid::SolverConfig;
use super::linalg::{eigenvalues2, solve2, Complex, Mat2};
use super::params::Params;
use super::return_map::{derivative1, difference_step, jacobian2, running_map, walking_map};
use super::step::StepFailure;
use serde::{Deserialize, Serialize};

/// Gait of a fixed point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Gait {
    /// Apex in single support, map (Δx, y) → (Δx, y).
    Walking,
    /// Apex in flight, map y → y.
    Running,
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
    /// Return-map evaluations used.
    pub evaluations: u64,
}

/// Step sizes and tolerances of a Newton run.
#[derive(Clone, Copy, Debug)]
pub struct NewtonSettings<'a> {
    /// Forward-difference step (m).
    pub h: f64,
    /// Length scale (l0) of the residual and capture tolerances.
    pub scale: f64,
    /// The search settings.
    pub opts: &'a SearchConfig,
}

impl<'a> NewtonSettings<'a> {
    /// Forward differences with step sqrt(tol) l0, tolerances in units of l0.
    pub fn new(p: &Params, cfg: &SolverConfig, opts: &'a SearchConfig) -> NewtonSettings<'a> {
        NewtonSettings {
            h: cfg.tol.sqrt() * p.leg_length(),
            scale: p.leg_length(),
            opts,
        }
    }
}

/// Newton from a start `S` where the map gave the value, near known roots.
type NewtonFn<'a, S> = dyn Fn(S, Result<S, StepFailure>, &[S]) -> NewtonOutcome<S> + 'a;

/// How a Newton run ended.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum NewtonOutcome<S> {
    /// Converged to `s` with residual `residual`.
    Converged {
        /// The root.
        s: S,
        /// |R(s) − s|.
        residual: f64,
    },
    /// Came within `dedupe_tol` of the known root with this index.
    NearKnown(usize),
    /// The map failed at the start.
    StartFailed(StepFailure),
    /// No decrease of the residual was possible, or the iterations ran out.
    Stalled,
}

fn norm2(v: [f64; 2]) -> f64 {
    v[0].hypot(v[1])
}

fn sub2(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

/// Forward-difference Jacobian of `R(s) − s` at `s`, given `rs = R(s)`.
fn residual_jacobian<M>(map: &M, s: [f64; 2], rs: [f64; 2], h: f64) -> Option<Mat2>
where
    M: Fn([f64; 2]) -> Result<[f64; 2], StepFailure>,
{
    let mut jac = [[0.0; 2]; 2];
    for col in 0..2 {
        let mut sp = s;
        sp[col] += h;
        let v = map(sp).ok()?;
        for row in 0..2 {
            jac[row][col] = (v[row] - rs[row]) / h - if row == col { 1.0 } else { 0.0 };
        }
    }
    Some(jac)
}

/// Damped quasi-Newton (Broyden) on `R(s) − s` for a 2-D map, from `s0`
/// where the map gave `rs0`.
///
/// `jac` carries the Jacobian of `R − I` between calls: a neighbouring
/// start's estimate saves the finite differences. When it is missing or
/// fails to give a decrease, it is rebuilt by forward differences with step
/// `h`. Stops early when an iterate comes within `capture` of one of `known`
/// (Newton converges there from so close).
pub fn newton2<M>(
    map: &M,
    s0: [f64; 2],
    rs0: Result<[f64; 2], StepFailure>,
    settings: &NewtonSettings,
    known: &[[f64; 2]],
    jac: &mut Option<Mat2>,
) -> NewtonOutcome<[f64; 2]>
where
    M: Fn([f64; 2]) -> Result<[f64; 2], StepFailure>,
{
    let NewtonSettings { h, scale, opts } = *settings;
    let mut s = s0;
    let mut rs = match rs0 {
        Ok(v) => v,
        Err(e) => return NewtonOutcome::StartFailed(e),
    };
    let mut r = sub2(rs, s);
    let tol = opts.residual_tol * scale;
    let max_move = 0.1 * scale;
    let mut fresh = false;
    for _ in 0..opts.newton_iterations {
        if let Some(i) = known
            .iter()
            .position(|k| norm2(sub2(*k, s)) < opts.capture * scale)
        {
            return NewtonOutcome::NearKnown(i);
        }
        let rn = norm2(r);
        if rn < tol {
            return NewtonOutcome::Converged { s, residual: rn };
        }
        let mut accepted = None;
        // At most two tries: the carried Jacobian, then a fresh one.
        for _ in 0..2 {
            if jac.is_none() {
                *jac = residual_jacobian(map, s, rs, h);
                fresh = true;
            }
            let Some(j) = *jac else {
                return NewtonOutcome::Stalled;
            };
            let Some(mut delta) = solve2(&j, [-r[0], -r[1]]) else {
                *jac = None;
                if fresh {
                    return NewtonOutcome::Stalled;
                }
                continue;
            };
            let dn = norm2(delta);
            if dn > max_move {
                delta = [delta[0] * max_move / dn, delta[1] * max_move / dn];
            }
            // A carried Jacobian gets two tries before it is rebuilt; a
            // fresh one a full backtracking line search.
            let mut lambda = 1.0;
            for _ in 0..if fresh { 8 } else { 2 } {
                let sn = [s[0] + lambda * delta[0], s[1] + lambda * delta[1]];
                if let Ok(v) = map(sn) {
                    let rn_new = sub2(v, sn);
                    if norm2(rn_new) < (1.0 - 1e-4 * lambda) * rn {
                        accepted = Some((sn, v, rn_new));
                        break;
                    }
                }
                lambda *= 0.5;
            }
            if accepted.is_some() || fresh {
                break;
            }
            *jac = None;
        }
        let Some((sn, v, rn_new)) = accepted else {
            // No decrease even with a fresh Jacobian: at the noise level, or stuck.
            return if rn < 1e3 * tol {
                NewtonOutcome::Converged { s, residual: rn }
            } else {
                NewtonOutcome::Stalled
            };
        };
        // Broyden's rank-one update with the secant (Δs, Δr).
        if let Some(j) = jac.as_mut() {
            let ds = sub2(sn, s);
            let dr = sub2(rn_new, r);
            let dd = ds[0] * ds[0] + ds[1] * ds[1];
            if dd > 0.0 {
                for row in 0..2 {
                    let u = dr[row] - (j[row][0] * ds[0] + j[row][1] * ds[1]);
                    j[row][0] += u * ds[0] / dd;
                    j[row][1] += u * ds[1] / dd;
                }
            }
        }
        fresh = false;
        s = sn;
        rs = v;
        r = rn_new;
    }
    let rn = norm2(r);
    if rn < tol {
        NewtonOutcome::Converged { s, residual: rn }
    } else {
        NewtonOutcome::Stalled
    }
}

/// Stability of a walking fixed point `s` (central-difference Jacobian).
pub fn walking_fixed_point(
    p: &Params,
    cfg: &SolverConfig,
    s: [f64; 2],
    residual: f64,
    found_by: FoundBy,
) -> Result<FixedPoint, StepFailure> {
    let map = |v: [f64; 2]| walking_map(p, cfg, v);
    let jac = jacobian2(&map, s, difference_step(p, cfg))?;
    let eig = eigenvalues2(&jac);
    let max_abs = eig[0].abs().max(eig[1].abs());
    Ok(FixedPoint {
        gait: Gait::Walking,
        dx: Some(s[0]),
        y: s[1],
        eigenvalues: eig.to_vec(),
        max_abs_eigenvalue: max_abs,
        stable: max_abs < 1.0,
        residual,
        found_by,
        seeds: Vec::new(),
    })
}

/// Newton from a guess (e.g. a neighbouring cell's fixed point), with stability.
pub fn polish_walking(
    p: &Params,
    cfg: &SolverConfig,
    opts: &SearchConfig,
    guess: [f64; 2],
) -> Option<FixedPoint> {
    let map = |v: [f64; 2]| walking_map(p, cfg, v);
    let settings = NewtonSettings::new(p, cfg, opts);
    match newton2(&map, guess, map(guess), &settings, &[], &mut None) {
        NewtonOutcome::Converged { s, residual } => {
            walking_fixed_point(p, cfg, s, residual, FoundBy::NewtonFromGuess).ok()
        }
        _ => None,
    }
}

/// The seed heights: `n` evenly from l0 sin α0 to l0 (appendix c).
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

/// A point of a return map's domain: `[Δx, y]` (walking) or `y` (running).
trait Point: Copy {
    fn distance(self, other: Self) -> f64;
    fn of(fp: &FixedPoint) -> Self;
}

impl Point for [f64; 2] {
    fn distance(self, other: Self) -> f64 {
        norm2(sub2(self, other))
    }
    fn of(fp: &FixedPoint) -> Self {
        [fp.dx.unwrap_or(0.0), fp.y]
    }
}

impl Point for f64 {
    fn distance(self, other: Self) -> f64 {
        (self - other).abs()
    }
    fn of(fp: &FixedPoint) -> Self {
        fp.y
    }
}

/// Iterations between Newton attempts from an iterate.
const NEWTON_EVERY: usize = 8;

/// What the search driver needs of a gait.
struct Problem<'a, S> {
    map: &'a dyn Fn(S) -> Result<S, StepFailure>,
    newton: &'a NewtonFn<'a, S>,
    classify: &'a dyn Fn(S, f64, FoundBy) -> Result<FixedPoint, StepFailure>,
}

/// The seed loop shared by both gaits: Newton from each seed; unless that
/// found a stable fixed point, the paper's iteration, stopped early when it
/// fails, stalls or comes within `capture` of a known stable fixed point;
/// an undecided iteration is polished by Newton from its last iterate.
fn search<S: Point>(
    problem: &Problem<S>,
    seeds: &[S],
    opts: &SearchConfig,
    scale: f64,
) -> (Vec<FixedPoint>, Vec<SeedOutcome>) {
    let mut fps: Vec<FixedPoint> = Vec::new();
    let mut outcomes = Vec::with_capacity(seeds.len());
    let known = |fps: &[FixedPoint]| fps.iter().map(S::of).collect::<Vec<S>>();
    // Records a Newton result; returns the fixed point's index.
    let record = |fps: &mut Vec<FixedPoint>, out: NewtonOutcome<S>, by: FoundBy, seed: usize| {
        let idx = match out {
            NewtonOutcome::NearKnown(i) => i,
            NewtonOutcome::Converged { s, residual } => {
                match fps
                    .iter()
                    .position(|f| S::of(f).distance(s) < opts.dedupe_tol * scale)
                {
                    Some(i) => i,
                    None => {
                        fps.push((problem.classify)(s, residual, by).ok()?);
                        fps.len() - 1
                    }
                }
            }
            _ => return None,
        };
        if !fps[idx].seeds.contains(&seed) {
            fps[idx].seeds.push(seed);
        }
        Some(idx)
    };
    for (j, &s0) in seeds.iter().enumerate() {
        let first = match (problem.map)(s0) {
            Ok(v) => v,
            Err(failure) => {
                outcomes.push(SeedOutcome::Failed { steps: 0, failure });
                continue;
            }
        };
        let out = (problem.newton)(s0, Ok(first), &known(&fps));
        if let Some(i) = record(&mut fps, out, FoundBy::NewtonFromSeed, j) {
            if fps[i].stable {
                outcomes.push(SeedOutcome::Found { index: i });
                continue;
            }
        }
        let mut s = first;
        let mut outcome = SeedOutcome::Undecided;
        let mut steps = 1;
        loop {
            let near_stable = fps
                .iter()
                .position(|f| f.stable && S::of(f).distance(s) < opts.capture * scale);
            if let Some(i) = near_stable {
                if !fps[i].seeds.contains(&j) {
                    fps[i].seeds.push(j);
                }
                outcome = SeedOutcome::Found { index: i };
                break;
            }
            if steps >= opts.max_iterations {
                break;
            }
            // Now and then, Newton from the iterate: a slowly converging
            // iteration (|λ| near 1) ends as soon as that lands on a stable point.
            let image = (problem.map)(s);
            if steps % NEWTON_EVERY == 0 {
                let out = (problem.newton)(s, image, &known(&fps));
                if let Some(i) = record(&mut fps, out, FoundBy::NewtonFromIterate, j) {
                    if fps[i].stable {
                        outcome = SeedOutcome::Found { index: i };
                        break;
                    }
                }
            }
            match image {
                Ok(next) => {
                    let moved = next.distance(s);
                    s = next;
                    steps += 1;
                    if moved < opts.capture * scale * 1e-3 {
                        break; // stalled: Newton polishes below
                    }
                }
                Err(failure) => {
                    outcome = SeedOutcome::Failed { steps, failure };
                    break;
                }
            }
        }
        if outcome == SeedOutcome::Undecided {
            let out = (problem.newton)(s, (problem.map)(s), &known(&fps));
            if let Some(i) = record(&mut fps, out, FoundBy::NewtonFromIterate, j) {
                outcome = SeedOutcome::Found { index: i };
            }
        }
        outcomes.push(outcome);
    }
    (fps, outcomes)
}

/// All walking fixed points reachable from the paper's seeds.
pub fn find_walking(p: &Params, cfg: &SolverConfig, opts: &SearchConfig) -> Search {
    let count = std::cell::Cell::new(0u64);
    let map = |v: [f64; 2]| {
        count.set(count.get() + 1);
        walking_map(p, cfg, v)
    };
    let scale = p.leg_length();
    let settings = NewtonSettings::new(p, cfg, opts);
    let seed_heights = walking_seeds(p, opts.seeds);
    let seeds: Vec<[f64; 2]> = seed_heights.iter().map(|&y| [0.0, y]).collect();
    // The Jacobian estimate passes from seed to seed: neighbours are close.
    let jac = std::cell::RefCell::new(None);
    let problem = Problem {
        map: &map,
        newton: &|s0, rs0, known| newton2(&map, s0, rs0, &settings, known, &mut jac.borrow_mut()),
        classify: &|s, residual, by| walking_fixed_point(p, cfg, s, residual, by),
    };
    let (fixed_points, seed_outcomes) = search(&problem, &seeds, opts, scale);
    Search {
        fixed_points,
        seed_heights,
        seed_outcomes,
        evaluations: count.get(),
    }
}

/// Damped Newton on `R(y) − y` for the 1-D running map.
pub fn newton1<M>(
    map: &M,
    y0: f64,
    ry0: Result<f64, StepFailure>,
    settings: &NewtonSettings,
    known: &[f64],
) -> NewtonOutcome<f64>
where
    M: Fn(f64) -> Result<f64, StepFailure>,
{
    let NewtonSettings { h, scale, opts } = *settings;
    let mut y = y0;
    let mut ry = match ry0 {
        Ok(v) => v,
        Err(e) => return NewtonOutcome::StartFailed(e),
    };
    let tol = opts.residual_tol * scale;
    let max_move = 0.1 * scale;
    for _ in 0..opts.newton_iterations {
        if let Some(i) = known
            .iter()
            .position(|k| (k - y).abs() < opts.capture * scale)
        {
            return NewtonOutcome::NearKnown(i);
        }
        let r = ry - y;
        if r.abs() < tol {
            return NewtonOutcome::Converged {
                s: y,
                residual: r.abs(),
            };
        }
        let Ok(v) = map(y + h) else {
            return NewtonOutcome::Stalled;
        };
        let slope = (v - ry) / h - 1.0;
        if slope == 0.0 || !slope.is_finite() {
            return NewtonOutcome::Stalled;
        }
        let delta = (-r / slope).clamp(-max_move, max_move);
        let mut lambda = 1.0;
        let mut accepted = None;
        for _ in 0..8 {
            let yn = y + lambda * delta;
            if let Ok(v) = map(yn) {
                if (v - yn).abs() < (1.0 - 1e-4 * lambda) * r.abs() {
                    accepted = Some((yn, v));
                    break;
                }
            }
            lambda *= 0.5;
        }
        let Some((yn, v)) = accepted else {
            return if r.abs() < 1e3 * tol {
                NewtonOutcome::Converged {
                    s: y,
                    residual: r.abs(),
                }
            } else {
                NewtonOutcome::Stalled
            };
        };
        y = yn;
        ry = v;
    }
    if (ry - y).abs() < tol {
        NewtonOutcome::Converged {
            s: y,
            residual: (ry - y).abs(),
        }
    } else {
        NewtonOutcome::Stalled
    }
}

/// Stability of a running fixed point `y`.
pub fn running_fixed_point(
    p: &Params,
    cfg: &SolverConfig,
    y: f64,
    residual: f64,
    found_by: FoundBy,
) -> Result<FixedPoint, StepFailure> {
    let map = |v: f64| running_map(p, cfg, v);
    let d = derivative1(&map, y, difference_step(p, cfg))?;
    Ok(FixedPoint {
        gait: Gait::Running,
        dx: None,
        y,
        eigenvalues: vec![Complex { re: d, im: 0.0 }],
        max_abs_eigenvalue: d.abs(),
        stable: d.abs() < 1.0,
        residual,
        found_by,
        seeds: Vec::new(),
    })
}

/// The running seeds: `n` heights evenly from y_TD up to (not including) Es/(m g),
/// where the forward speed would vanish.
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

/// All running fixed points reachable from the running seeds.
pub fn find_running(p: &Params, cfg: &SolverConfig, opts: &SearchConfig) -> Search {
    let count = std::cell::Cell::new(0u64);
    let map = |y: f64| {
        count.set(count.get() + 1);
        running_map(p, cfg, y)
    };
    let scale = p.leg_length();
    let settings = NewtonSettings::new(p, cfg, opts);
    let seed_heights = running_seeds(p, opts.seeds);
    let problem = Problem {
        map: &map,
        newton: &|y0, ry0, known| newton1(&map, y0, ry0, &settings, known),
        classify: &|y, residual, by| running_fixed_point(p, cfg, y, residual, by),
    };
    let (fixed_points, seed_outcomes) = search(&problem, &seed_heights, opts, scale);
    Search {
        fixed_points,
        seed_heights,
        seed_outcomes,
        evaluations: count.get(),
    }
}
