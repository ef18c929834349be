//! The jobs of the curve map ([`super::CurveFill`]) and their answers: the
//! boundaries study's jobs (`studies::continuation::boundaries`) and the
//! scan's fine cells, each a pure function of its input ([`answer`]), run
//! by a worker of the page or by a test in-process.

use crate::model::maps::fixed_points::find_walking;
use crate::model::maps::gait::GaitChoice;
use crate::model::plant::params::Params;
use crate::model::studies::continuation::{
    coarse_cell, coarse_params, trace_seed_half, trace_segment, BoundariesConfig, CellJob, Change,
    CoarseCell, CurveHalf, SegmentJob, Way, Window,
};
use crate::model::studies::scan::{
    scan_cell, scan_cell_searched, Cell, Guess, ScanGrid, ScanSettings,
};

/// The boundaries' configuration of the map over the fine grid `grid`:
/// figure 4b's setting ([`BoundariesConfig::figure_4b`], a coarse cell every
/// 8 × 8 fine cells) over `grid`'s window, steps, energy and body — what
/// `bslip boundaries --energy E --alpha A0:A1 --k K0:K1` computes.
pub fn map_config(grid: &ScanGrid) -> BoundariesConfig {
    let (a, k) = (grid.alpha(), grid.k());
    BoundariesConfig {
        window: Window {
            alpha: (a.from, a.to),
            k: (k.from, k.to),
        },
        steps: (a.step, k.step),
        body: grid.body(),
        ..BoundariesConfig::figure_4b(grid.energy().from)
    }
}

/// The scan's settings of every cell the map computes: both gaits, with
/// continuation (the page's map and `bslip scan --gait both`).
pub fn map_settings() -> ScanSettings {
    ScanSettings::new(GaitChoice::Both)
}

/// One half of a seed's curve (`boundaries::trace_seed_half`).
#[derive(Clone, Debug, PartialEq)]
pub struct TraceJob {
    /// The seed: a change located on a branch.
    pub seed: Change,
    /// Which way from it.
    pub way: Way,
}

/// What a worker computes for the map.
#[derive(Clone, Debug, PartialEq)]
pub enum MapWork {
    /// Coarse cells: every walking fixed point, and the scan's cell.
    Coarse(Vec<CellJob>),
    /// Segments of branches between coarse cells.
    Segments(Vec<SegmentJob>),
    /// Halves of seeds' curves to trace (each half alone, so that two
    /// workers trace a curve at once).
    Traces(Vec<TraceJob>),
    /// Fine cells of the grid (index `k index · α0 count + α0 index`),
    /// each with its continuation hints.
    Cells {
        /// The cells.
        cells: Vec<usize>,
        /// One per cell.
        hints: Vec<Guess>,
    },
}

/// A coarse cell of the map: the boundaries' cell (every fixed point) and
/// the scan's (its class, as the full scan finds it).
#[derive(Clone, Debug, PartialEq)]
pub struct MapCoarse {
    /// Every walking fixed point.
    pub cell: CoarseCell,
    /// The scan's cell (both gaits).
    pub scan: Cell,
}

/// A worker's answer, one result per item of the work, in its order.
#[derive(Clone, Debug, PartialEq)]
pub enum MapAnswer {
    /// To [`MapWork::Coarse`].
    Coarse(Vec<MapCoarse>),
    /// To [`MapWork::Segments`]: each segment's seeds.
    Segments(Vec<Vec<Change>>),
    /// To [`MapWork::Traces`]: each half, if it could be traced.
    Traces(Vec<Option<CurveHalf>>),
    /// To [`MapWork::Cells`].
    Cells(Vec<Cell>),
}

impl MapAnswer {
    /// Number of results.
    pub fn len(&self) -> usize {
        match self {
            MapAnswer::Coarse(v) => v.len(),
            MapAnswer::Segments(v) => v.len(),
            MapAnswer::Traces(v) => v.len(),
            MapAnswer::Cells(v) => v.len(),
        }
    }

    /// No result.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl MapWork {
    /// Number of items.
    pub fn len(&self) -> usize {
        match self {
            MapWork::Coarse(v) => v.len(),
            MapWork::Segments(v) => v.len(),
            MapWork::Traces(v) => v.len(),
            MapWork::Cells { cells, .. } => cells.len(),
        }
    }

    /// No item.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The parameters of the cell at (α0, k) of `grid`'s slice; a cell outside
/// the grid's range is the nearest inside.
fn scan_params(grid: &ScanGrid, alpha: f64, k: f64) -> Params {
    let index = |axis: crate::model::studies::scan::Axis, v: f64| {
        (((v - axis.from) / axis.step).round().max(0.0) as usize).min(axis.len() - 1)
    };
    grid.params(index(grid.alpha(), alpha), index(grid.k(), k), 0)
}

/// The scan's cell at (α0, k) of `grid`'s slice ([`scan_params`]).
fn scan_at(grid: &ScanGrid, alpha: f64, k: f64, hint: &Guess) -> Cell {
    scan_cell(&scan_params(grid, alpha, k), &map_settings(), hint)
}

/// A coarse cell of the map: the boundaries' cell and the scan's, from one
/// walking search where both ask for the same one (the same parameters,
/// search and solver: [`map_config`] and [`map_settings`] make them so),
/// else each its own.
fn coarse_at(grid: &ScanGrid, cfg: &BoundariesConfig, job: &CellJob) -> MapCoarse {
    let (p, settings) = (scan_params(grid, job.alpha_deg, job.k), map_settings());
    let shared = coarse_params(cfg, job.alpha_deg, job.k) == Some(p)
        && cfg.search == settings.search
        && cfg.coarse_solver == settings.solver;
    if !shared {
        return MapCoarse {
            cell: coarse_cell(job, cfg),
            scan: scan_cell(&p, &settings, &Guess::default()),
        };
    }
    let walking = find_walking(&p, &settings.solver, &settings.search).fixed_points;
    MapCoarse {
        cell: CoarseCell::of(job, cfg, &p, walking.clone()),
        scan: scan_cell_searched(&p, &settings, &Guess::default(), walking),
    }
}

/// Computes `work` on the fine grid `grid` (its slice's boundaries as
/// [`map_config`] sets them).
pub fn answer(grid: &ScanGrid, work: &MapWork) -> MapAnswer {
    answer_each(grid, work, &mut || {})
}

/// [`answer`], calling `beat` after each item (a worker's heartbeat).
pub fn answer_each(grid: &ScanGrid, work: &MapWork, beat: &mut dyn FnMut()) -> MapAnswer {
    let cfg = map_config(grid);
    let mut each = |n: usize, f: &mut dyn FnMut(usize)| {
        for i in 0..n {
            f(i);
            beat();
        }
    };
    match work {
        MapWork::Coarse(jobs) => {
            let mut out = Vec::with_capacity(jobs.len());
            each(jobs.len(), &mut |i| {
                out.push(coarse_at(grid, &cfg, &jobs[i]))
            });
            MapAnswer::Coarse(out)
        }
        MapWork::Segments(jobs) => {
            let mut out = Vec::with_capacity(jobs.len());
            each(jobs.len(), &mut |i| out.push(trace_segment(&jobs[i], &cfg)));
            MapAnswer::Segments(out)
        }
        MapWork::Traces(jobs) => {
            let mut out = Vec::with_capacity(jobs.len());
            each(jobs.len(), &mut |i| {
                out.push(trace_seed_half(&jobs[i].seed, &cfg, jobs[i].way))
            });
            MapAnswer::Traces(out)
        }
        MapWork::Cells { cells, hints } => {
            let w = grid.alpha().len();
            let none = Guess::default();
            let mut out = Vec::with_capacity(cells.len());
            each(cells.len(), &mut |n| {
                let i = cells[n];
                let h = hints.get(n).unwrap_or(&none);
                out.push(scan_at(
                    grid,
                    grid.alpha().value(i % w),
                    grid.k().value(i / w),
                    h,
                ));
            });
            MapAnswer::Cells(out)
        }
    }
}
