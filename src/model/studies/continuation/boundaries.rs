//! Every stability and existence boundary of walking in an (α0, k) window
//! at one Es, as typed curves (the paper's figure 4b, exactly).
//!
//! Found in independent jobs, each a pure function of its input, so that a
//! caller can run them in parallel (the CLI with rayon, the page one job
//! per Web Worker):
//!
//! 1. **coarse cells** ([`coarse_jobs`], [`coarse_cell`]): the full search
//!    of `maps::fixed_points::search` at every `stride`-th cell of the fine grid (the
//!    grid of `studies::scan`), every fixed point kept;
//! 2. **segments** ([`segment_jobs`], [`trace_segment`]): each fixed point
//!    of a coarse cell followed by one-parameter continuation to the next
//!    coarse cell in α0 and in k, both ways; the changes it meets where
//!    stability is gained or lost, or a stable gait ends, are the seeds;
//! 3. **traces** ([`uncovered`], [`trace_seed`]): each seed not on a curve
//!    traced so far is followed in two parameters ([`super::trace_curve`]),
//!    in rounds until every seed lies on a curve;
//! 4. **merging** ([`merge`]): curves traced twice become one.
//!
//! [`boundaries`] runs them one after another.

use super::branch::{Continuation, Start};
use super::change::{Change, ChangeKind};
use super::config::ContinuationConfig;
use super::curve::{
    join_halves, trace_curve, trace_half, Curve, CurveError, CurveHalf, Way, Window,
};
use super::problem::Period;
use crate::model::maps::fixed_points::find_walking;
use crate::model::maps::fixed_points::{FixedPoint, SearchConfig};
use crate::model::maps::gait::Gait;
use crate::model::maps::param::Param;
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::{Body, Params};
use crate::model::studies::report::{analyse_fixed_point, best, SUMMARY_SAMPLES};
use crate::model::studies::scan::{Axis, CellClass, ScanError, ScanGrid};
use serde::{Deserialize, Serialize};

/// What to find, and how finely.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoundariesConfig {
    /// Es (J).
    pub energy: f64,
    /// The window.
    pub window: Window,
    /// The fine grid's steps (deg, N/m): figure 4b's 0.25° × 250 N/m.
    pub steps: (f64, f64),
    /// A coarse cell every this many fine cells in α0 and in k.
    pub stride: (usize, usize),
    /// Fixed points of the coarse cells followed: max |λ| below this.
    pub follow_below: f64,
    /// The body (m, l0, g).
    pub body: Body,
    /// The continuation.
    pub continuation: ContinuationConfig,
    /// The coarse cells' search.
    pub search: SearchConfig,
    /// The coarse cells' integrator (of the search and its fixed points).
    pub coarse_solver: SolverConfig,
}

impl BoundariesConfig {
    /// Figure 4b's window (60–80° × 5–30 kN/m) at `energy`, a coarse cell
    /// every 8 × 8 fine cells, tuned for speed (the 816 J bar of issue 19):
    /// fixed points up to |λ| 1.1 followed, and the continuation's
    /// integrator at tolerance 1e-10 (the curves move by less than 1e-7
    /// against 1e-12). The coarse cells' search is the scan's own (the
    /// paper's 50 seeds, the integrator at its default 1e-12: a scan's
    /// walking search, [`CoarseCell::of`]), so that the page's map, which
    /// needs both at a coarse cell, searches once.
    /// [`BoundariesConfig::thorough`] is the careful setting.
    pub fn figure_4b(energy: f64) -> BoundariesConfig {
        BoundariesConfig {
            energy,
            window: Window {
                alpha: (60.0, 80.0),
                k: (5000.0, 30_000.0),
            },
            steps: (0.25, 250.0),
            stride: (8, 8),
            follow_below: 1.1,
            body: Body::PAPER,
            continuation: ContinuationConfig {
                solver: SolverConfig::default().with_tol(1e-10),
                ..ContinuationConfig::default()
            },
            search: SearchConfig::default(),
            coarse_solver: SolverConfig::default(),
        }
    }

    /// [`BoundariesConfig::figure_4b`] with the continuation's integrator
    /// at 1e-12, fixed points up to |λ| 1.5 followed and a
    /// coarse cell every `stride` fine cells: for narrow domains (the
    /// multi-peak walking of 780 J needs 4).
    pub fn thorough(energy: f64, stride: usize) -> BoundariesConfig {
        BoundariesConfig {
            stride: (stride, stride),
            follow_below: 1.5,
            continuation: ContinuationConfig::default(),
            ..BoundariesConfig::figure_4b(energy)
        }
    }

    /// The coarse grid (a `studies::scan` grid), validated.
    pub fn coarse_grid(&self) -> Result<ScanGrid, ScanError> {
        let axis = |(lo, hi): (f64, f64), step: f64, stride: usize| Axis {
            from: lo,
            to: hi,
            step: step * stride.max(1) as f64,
        };
        ScanGrid::with_body(
            axis(self.window.alpha, self.steps.0, self.stride.0),
            axis(self.window.k, self.steps.1, self.stride.1),
            Axis::single(self.energy),
            self.body,
        )
    }
}

/// A coarse cell to compute.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CellJob {
    /// α0 (deg).
    pub alpha_deg: f64,
    /// k (N/m).
    pub k: f64,
    /// Its index (α0 index, k index) in the coarse grid.
    pub index: (usize, usize),
}

/// A computed coarse cell: every walking fixed point and the cell's class.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CoarseCell {
    /// The job.
    pub job: CellJob,
    /// Every fixed point the search finds.
    pub fixed_points: Vec<FixedPoint>,
    /// The class (as `studies::scan` classes a cell).
    pub class: CellClass,
}

/// The coarse cells of `cfg`.
pub fn coarse_jobs(cfg: &BoundariesConfig) -> Result<Vec<CellJob>, ScanError> {
    let g = cfg.coarse_grid()?;
    let (na, nk) = (g.alpha().len(), g.k().len());
    Ok((0..nk)
        .flat_map(|j| (0..na).map(move |i| (i, j)))
        .map(|(i, j)| CellJob {
            alpha_deg: g.alpha().value(i),
            k: g.k().value(j),
            index: (i, j),
        })
        .collect())
}

/// The parameters of a coarse cell at (α0, k), if valid.
pub fn coarse_params(cfg: &BoundariesConfig, alpha: f64, k: f64) -> Option<Params> {
    Params::new(cfg.body.spec(alpha, k, cfg.energy)).ok()
}

/// One coarse cell: the full search ([`BoundariesConfig::search`] at
/// [`BoundariesConfig::coarse_solver`]), and the class of its most stable
/// stable fixed point.
pub fn coarse_cell(job: &CellJob, cfg: &BoundariesConfig) -> CoarseCell {
    let Some(p) = coarse_params(cfg, job.alpha_deg, job.k) else {
        return CoarseCell {
            job: *job,
            fixed_points: Vec::new(),
            class: CellClass::None,
        };
    };
    let fixed_points = find_walking(&p, &cfg.coarse_solver, &cfg.search).fixed_points;
    CoarseCell::of(job, cfg, &p, fixed_points)
}

impl CoarseCell {
    /// The coarse cell of `job` at `p` (its [`coarse_params`]) whose full
    /// search found `fixed_points` (`find_walking` with the config's search
    /// and coarse solver: [`coarse_cell`], or a caller that ran that search
    /// already).
    pub fn of(
        job: &CellJob,
        cfg: &BoundariesConfig,
        p: &Params,
        fixed_points: Vec<FixedPoint>,
    ) -> CoarseCell {
        let class = match best(&fixed_points) {
            None => CellClass::None,
            Some(fp) => {
                let s = analyse_fixed_point(p, &cfg.coarse_solver, fp, SUMMARY_SAMPLES)
                    .map(|a| a.summary);
                CellClass::Walking {
                    peaks: s.map_or(0, |s| s.peaks),
                    symmetric: s.is_some_and(|s| s.symmetric),
                }
            }
        };
        CoarseCell {
            job: *job,
            fixed_points,
            class,
        }
    }
}

/// A branch to follow from a coarse cell's fixed point to a neighbour.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SegmentJob {
    /// α0 (deg) of the cell.
    pub alpha_deg: f64,
    /// k (N/m) of the cell.
    pub k: f64,
    /// The fixed point (Δx, y).
    pub state: [f64; 2],
    /// The parameter varied.
    pub param: Param,
    /// Its target: the neighbour's value.
    pub to: f64,
}

/// The segments of the coarse cells: each followed fixed point towards
/// each neighbour in α0 and k.
pub fn segment_jobs(cells: &[CoarseCell], cfg: &BoundariesConfig) -> Vec<SegmentJob> {
    let step_a = cfg.steps.0 * cfg.stride.0.max(1) as f64;
    let step_k = cfg.steps.1 * cfg.stride.1.max(1) as f64;
    let w = &cfg.window;
    let mut jobs = Vec::new();
    for c in cells {
        for fp in c
            .fixed_points
            .iter()
            .filter(|f| f.max_abs_eigenvalue < cfg.follow_below)
        {
            let state = [fp.dx.unwrap_or(0.0), fp.y];
            let (a, k) = (c.job.alpha_deg, c.job.k);
            let targets = [
                (Param::Alpha0, a + step_a),
                (Param::Alpha0, a - step_a),
                (Param::Stiffness, k + step_k),
                (Param::Stiffness, k - step_k),
            ];
            for (param, to) in targets {
                let inside = match param {
                    Param::Alpha0 => to >= w.alpha.0 - 1e-9 && to <= w.alpha.1 + 1e-9,
                    _ => to >= w.k.0 - 1e-6 && to <= w.k.1 + 1e-6,
                };
                if inside {
                    jobs.push(SegmentJob {
                        alpha_deg: a,
                        k,
                        state,
                        param,
                        to,
                    });
                }
            }
        }
    }
    jobs
}

/// Whether a change bounds stability or existence of a stable gait: a
/// seed of a boundary.
pub fn is_seed(c: &Change) -> bool {
    match c.kind {
        ChangeKind::BranchEnd { .. } => c.stable_before,
        _ => c.stable_before != c.stable_after,
    }
}

/// One segment: the branch from the cell's fixed point to the neighbour,
/// and the seeds among its changes.
pub fn trace_segment(job: &SegmentJob, cfg: &BoundariesConfig) -> Vec<Change> {
    let Some(p) = coarse_params(cfg, job.alpha_deg, job.k) else {
        return Vec::new();
    };
    let start = Start {
        params: p,
        gait: Gait::Walking,
        period: Period::One,
        state: job.state,
        param: job.param,
        to: job.to,
    };
    match Continuation::new(&start, &cfg.continuation) {
        Ok(c) => c.run().changes.into_iter().filter(is_seed).collect(),
        Err(_) => Vec::new(),
    }
}

/// The distance of (α0, k) from a curve's polyline, in the plane's units
/// 1° and 1 kN/m (the paper's body's continuation units, whatever the
/// body: a threshold for telling curves and seeds apart, not a step).
pub fn distance_to(curve: &Curve, alpha: f64, k: f64) -> f64 {
    let (sa, sk) = (1.0, PLANE_K_UNIT);
    let p = (alpha / sa, k / sk);
    let pts: Vec<(f64, f64)> = curve
        .points
        .iter()
        .map(|q| (q.alpha_deg / sa, q.k / sk))
        .collect();
    let seg = |a: (f64, f64), b: (f64, f64)| {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len2 = dx * dx + dy * dy;
        let t = if len2 > 0.0 {
            (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p.0 - a.0 - t * dx).hypot(p.1 - a.1 - t * dy)
    };
    match pts.as_slice() {
        [] => f64::INFINITY,
        [one] => (p.0 - one.0).hypot(p.1 - one.1),
        _ => pts
            .windows(2)
            .map(|w| seg(w[0], w[1]))
            .fold(f64::INFINITY, f64::min),
    }
}

/// The (α0, k) plane's unit of k for distances ([`distance_to`]), N/m.
pub const PLANE_K_UNIT: f64 = 1000.0;

/// Within this distance (1°, 1 kN/m units) a seed lies on a curve of its kind.
pub const ON_CURVE: f64 = 0.02;

fn same_family(c: &Change, curve: &Curve) -> bool {
    c.kind.code() == curve.kind.code()
        && c.gait == curve.gait
        && c.period == curve.period
        && (c.gait == Gait::Running || c.on_symmetric_branch() == curve.symmetric)
}

/// The seeds that lie on none of `curves`, nor near a seed of the same
/// kind already `tried` or earlier in the list: the next round's traces.
pub fn uncovered(seeds: &[Change], curves: &[Curve], tried: &[Change]) -> Vec<Change> {
    let mut out: Vec<Change> = tried.to_vec();
    let skip = out.len();
    for s in seeds {
        let (a, k) = (s.params.alpha0_deg, s.params.stiffness);
        let on_curve = curves
            .iter()
            .any(|c| same_family(s, c) && distance_to(c, a, k) < ON_CURVE);
        let near_seed = out.iter().any(|o| {
            o.kind.code() == s.kind.code()
                && o.on_symmetric_branch() == s.on_symmetric_branch()
                && (o.params.alpha0_deg - a).hypot((o.params.stiffness - k) / PLANE_K_UNIT)
                    < ON_CURVE
        });
        if !on_curve && !near_seed {
            out.push(s.clone());
        }
    }
    out.split_off(skip)
}

/// Of each kind of change, the first seed only: a round's traces (the
/// others of the kind may lie on its curve). Every kind gets one trace
/// per round, so a round's traces are independent jobs.
pub fn first_of_each(seeds: Vec<Change>) -> Vec<Change> {
    let mut out: Vec<Change> = Vec::new();
    for s in seeds {
        if !out.iter().any(|o| {
            o.kind.code() == s.kind.code()
                && o.on_symmetric_branch() == s.on_symmetric_branch()
                && o.period == s.period
        }) {
            out.push(s);
        }
    }
    out
}

/// One seed's curve, traced to one fine step beyond the window (so that a
/// curve at the window's edge lies between the edge's cells).
pub fn trace_seed(seed: &Change, cfg: &BoundariesConfig) -> Option<Curve> {
    trace_curve(seed, &traced_window(cfg), &cfg.continuation).ok()
}

/// The window a seed's curve is traced in: the boundaries' window and one
/// coarse step more each way.
fn traced_window(cfg: &BoundariesConfig) -> Window {
    let w = &cfg.window;
    Window {
        alpha: (w.alpha.0 - cfg.steps.0, w.alpha.1 + cfg.steps.0),
        k: (w.k.0 - cfg.steps.1, w.k.1 + cfg.steps.1),
    }
}

/// One half of [`trace_seed`]'s curve (`trace_half` in its window), so that
/// the two can be traced at once; [`join_seed`] joins them.
pub fn trace_seed_half(seed: &Change, cfg: &BoundariesConfig, way: Way) -> Option<CurveHalf> {
    trace_half(seed, &traced_window(cfg), &cfg.continuation, way).ok()
}

/// [`trace_seed`]'s curve from its halves ([`trace_seed_half`]), the same
/// curve ([`join_halves`]: a forward half that closed is the whole curve,
/// and then the backward half is not looked at).
pub fn join_seed(
    seed: &Change,
    cfg: &BoundariesConfig,
    forward: Option<CurveHalf>,
    backward: Option<CurveHalf>,
) -> Option<Curve> {
    let no = || CurveError::NoSeed;
    join_halves(seed, &cfg.continuation, forward.ok_or_else(no), || {
        backward.ok_or_else(no)
    })
    .ok()
}

/// `curves` without those that lie along another of the same kind (of
/// two, the one with more points is kept).
pub fn merge(curves: Vec<Curve>) -> Vec<Curve> {
    let mut sorted = curves;
    sorted.sort_by_key(|c| std::cmp::Reverse(c.points.len()));
    let mut out: Vec<Curve> = Vec::new();
    for c in sorted {
        let dup = out.iter().any(|o| {
            o.kind.code() == c.kind.code()
                && o.symmetric == c.symmetric
                && o.period == c.period
                && c.points
                    .iter()
                    .all(|p| distance_to(o, p.alpha_deg, p.k) < ON_CURVE * 5.0)
        });
        if !dup {
            out.push(c);
        }
    }
    out
}

/// The boundaries found.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Boundaries {
    /// What was asked.
    pub config: BoundariesConfig,
    /// The coarse cells.
    pub cells: Vec<CoarseCell>,
    /// The seeds found on the segments.
    pub seeds: Vec<Change>,
    /// The curves.
    pub curves: Vec<Curve>,
}

/// Most rounds of traces.
pub const MAX_ROUNDS: usize = 8;

/// Every boundary of `cfg`, the jobs run one after another.
pub fn boundaries(cfg: &BoundariesConfig) -> Result<Boundaries, ScanError> {
    let cells: Vec<CoarseCell> = coarse_jobs(cfg)?
        .iter()
        .map(|j| coarse_cell(j, cfg))
        .collect();
    let seeds: Vec<Change> = segment_jobs(&cells, cfg)
        .iter()
        .flat_map(|j| trace_segment(j, cfg))
        .collect();
    let mut curves: Vec<Curve> = Vec::new();
    let mut tried: Vec<Change> = Vec::new();
    for _ in 0..MAX_ROUNDS {
        let todo = first_of_each(uncovered(&seeds, &curves, &tried));
        if todo.is_empty() {
            break;
        }
        curves.extend(todo.iter().filter_map(|s| trace_seed(s, cfg)));
        tried.extend(todo);
    }
    Ok(Boundaries {
        config: *cfg,
        cells,
        seeds,
        curves: merge(curves),
    })
}
