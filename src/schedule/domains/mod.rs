//! [`DomainFill`]: the domain map — the α0 × k slice at one Es — filled by a pool of workers,
//! coarse to fine where it matters. The coarse cells come first (a picture
//! in a second); then only the fine cells along the boundaries between
//! classes, chosen by [`Refinement`]; every other fine cell shows the class
//! its coarse cell's block is filled with (see [`crate::schedule::refine`]).
//!
//! Work goes out in batches of cells ([`CellsRequest`]), one batch per idle
//! worker, sized to the work waiting (smaller when little is left, so the
//! boundary tracing, which needs results to ask for more, is not held up).
//! Each cell carries its continuation hints: the stable fixed points of its
//! computed neighbours and of its coarse cell. A worker answers with
//! [`crate::model::studies::scan::scan_cell`] for each.

use super::pool::{Progress, Reply, Scheduler, WorkerState};
use super::refine::Refinement;
use crate::model::studies::scan::{Axis, Cell, CellClass, Guess, ScanError, ScanGrid};

/// The extent of a slice: α0 and k with the fine grid's steps, and the
/// coarse grid's steps (multiples of the fine ones: the coarse cells are
/// fine cells, see [`DomainAxes::strides`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DomainAxes {
    /// α0 (deg), fine step.
    pub alpha: Axis,
    /// k (N/m), fine step.
    pub k: Axis,
    /// α0 step of the coarse grid (deg).
    pub coarse_alpha_step: f64,
    /// k step of the coarse grid (N/m).
    pub coarse_k_step: f64,
}

impl DomainAxes {
    /// The fine grid at Es = `energy` (J).
    pub fn grid(&self, energy: f64) -> Result<ScanGrid, ScanError> {
        ScanGrid::new(self.alpha, self.k, Axis::single(energy))
    }

    /// The coarse grid's steps in fine cells (α0, k): each coarse step
    /// over the fine one, rounded, at least 1.
    pub fn strides(&self) -> [usize; 2] {
        let ratio = |coarse: f64, fine: f64| (coarse / fine).round().max(1.0) as usize;
        [
            ratio(self.coarse_alpha_step, self.alpha.step),
            ratio(self.coarse_k_step, self.k.step),
        ]
    }
}

/// What to post to a worker: the cells `cells` of `grid` (index
/// `k index · α0 count + α0 index`), each with its `hints`; the reply
/// carries `id` back.
#[derive(Clone, Debug, PartialEq)]
pub struct CellsRequest {
    /// The worker's index.
    pub worker: usize,
    /// The hand-out's id.
    pub id: u32,
    /// The fine grid.
    pub grid: ScanGrid,
    /// The cells.
    pub cells: Vec<usize>,
    /// Continuation hints, one per cell.
    pub hints: Vec<Guess>,
}

/// A cell of the map as shown.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DomainCell<'a> {
    /// Computed.
    Computed(&'a Cell),
    /// Not computed: the class its block is filled with.
    Filled(CellClass),
}

/// Most cells in one batch.
pub const MAX_BATCH: usize = 8;

/// A batch handed to a worker: its index in the scan's list of batches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Batch(usize);

/// The scan at one Es.
#[derive(Clone, Debug)]
struct Current {
    grid: ScanGrid,
    refinement: Refinement<CellClass>,
    cells: Vec<Option<Cell>>,
    image: Vec<Option<CellClass>>,
    batches: Vec<Vec<usize>>,
}

/// The scan of a slice by a pool of workers; see the module documentation.
#[derive(Clone, Debug)]
pub struct DomainFill {
    axes: DomainAxes,
    scheduler: Scheduler<Batch>,
    current: Option<Current>,
    energy: Option<f64>,
}

impl DomainFill {
    /// A scan of slices of `axes` by `workers` workers (all loading), not started.
    pub fn new(axes: DomainAxes, workers: usize) -> DomainFill {
        DomainFill {
            axes,
            scheduler: Scheduler::new(workers),
            current: None,
            energy: None,
        }
    }

    /// The slice's extent.
    pub fn axes(&self) -> &DomainAxes {
        &self.axes
    }

    /// Es of the current scan.
    pub fn energy(&self) -> Option<f64> {
        self.energy
    }

    /// Starts the scan of the slice at Es = `energy`, dropping the one in
    /// progress (results still computed for it will be stale). An error
    /// (the slice is invalid at this Es) leaves nothing to compute.
    pub fn start(&mut self, energy: f64) -> Result<(), ScanError> {
        self.energy = Some(energy);
        self.scheduler.restart([]);
        let grid = match self.axes.grid(energy) {
            Ok(g) => g,
            Err(e) => {
                self.current = None;
                return Err(e);
            }
        };
        let (w, h) = (grid.alpha().len(), grid.k().len());
        let [sx, sy] = self.axes.strides();
        self.current = Some(Current {
            grid,
            refinement: Refinement::new(w, h, sx, sy),
            cells: vec![None; w * h],
            image: vec![None; w * h],
            batches: Vec::new(),
        });
        Ok(())
    }

    /// Worker `worker` has loaded.
    pub fn ready(&mut self, worker: usize) {
        self.scheduler.ready(worker);
    }

    /// Worker `worker` failed: its cells go to another worker (or, after
    /// [`super::pool::MAX_ATTEMPTS`] failed workers, the scan stops:
    /// [`DomainFill::abandoned`]). False if it had failed already.
    pub fn fail(&mut self, worker: usize) -> bool {
        self.scheduler.fail(worker)
    }

    /// A new worker takes failed worker `worker`'s place (loading until
    /// [`DomainFill::ready`]). False unless it had failed.
    pub fn replace(&mut self, worker: usize) -> bool {
        self.scheduler.replace(worker)
    }

    /// The cells of the batch that stopped the current scan: every worker
    /// it was handed to failed ([`super::pool::MAX_ATTEMPTS`] of them), so
    /// it is not handed out again and the scan cannot complete. None while
    /// the scan goes on.
    pub fn abandoned(&self) -> Option<&[usize]> {
        let cur = self.current.as_ref()?;
        let b = self.scheduler.abandoned().first()?;
        Some(&cur.batches[b.0])
    }

    /// The cells to post now, a batch to each idle worker.
    pub fn requests(&mut self) -> Vec<CellsRequest> {
        let Some(cur) = &mut self.current else {
            return Vec::new();
        };
        let idle = (0..self.scheduler.workers())
            .filter(|&w| self.scheduler.state(w) == Some(WorkerState::Idle))
            .count();
        let alive = self.scheduler.alive().max(1);
        for _ in self.scheduler.progress().queued..idle {
            let size = (cur.refinement.pending() / (2 * alive)).clamp(1, MAX_BATCH);
            let cells = cur.refinement.take(size);
            if cells.is_empty() {
                break;
            }
            cur.batches.push(cells);
            self.scheduler.push(Batch(cur.batches.len() - 1));
        }
        let cur = &*cur;
        self.scheduler
            .assign()
            .into_iter()
            .map(|a| {
                let cells = cur.batches[a.ticket.job.0].clone();
                CellsRequest {
                    worker: a.worker,
                    id: a.ticket.id,
                    grid: cur.grid,
                    hints: cells.iter().map(|&i| cur.hints(&self.axes, i)).collect(),
                    cells,
                }
            })
            .collect()
    }

    /// Worker `worker` answered request `id` with `results` for `cells`:
    /// true if they count (stored now). A reply for other cells than those
    /// asked for (never from a real worker) is not stored, and its batch
    /// goes out again.
    pub fn on_cells(&mut self, worker: usize, id: u32, cells: &[usize], results: &[Cell]) -> bool {
        let Reply::Accepted(batch) = self.scheduler.finish(worker, id) else {
            return false;
        };
        let Some(cur) = &mut self.current else {
            return false;
        };
        if cur.batches[batch.0] != cells || results.len() != cells.len() {
            self.scheduler.push(batch);
            return false;
        }
        for (&i, cell) in cells.iter().zip(results) {
            cur.refinement.record(i, cell.class);
            cur.cells[i] = Some(*cell);
        }
        cur.image = cur.refinement.image();
        true
    }

    /// The fine grid of the current scan.
    pub fn grid(&self) -> Option<&ScanGrid> {
        self.current.as_ref().map(|c| &c.grid)
    }

    /// The picture: every fine cell's class, computed or filled (index as
    /// in [`CellsRequest::cells`]); None where nothing is known yet.
    pub fn image(&self) -> &[Option<CellClass>] {
        self.current.as_ref().map_or(&[], |c| &c.image)
    }

    /// Every computed cell.
    pub fn cells(&self) -> impl Iterator<Item = &Cell> {
        self.current.iter().flat_map(|c| c.cells.iter().flatten())
    }

    /// The fine cell nearest (α0, k), if inside the grid by at most half a
    /// cell: computed, or filled.
    pub fn cell_at(&self, alpha: f64, k: f64) -> Option<DomainCell<'_>> {
        let cur = self.current.as_ref()?;
        let nearest = |axis: Axis, v: f64| {
            let i = ((v - axis.from) / axis.step).round();
            (i >= 0.0 && (i as usize) < axis.len()).then_some(i as usize)
        };
        let i =
            nearest(cur.grid.k(), k)? * cur.grid.alpha().len() + nearest(cur.grid.alpha(), alpha)?;
        match &cur.cells[i] {
            Some(c) => Some(DomainCell::Computed(c)),
            None => cur.image[i].map(DomainCell::Filled),
        }
    }

    /// Every coarse cell is computed.
    pub fn coarse_done(&self) -> bool {
        self.current
            .as_ref()
            .is_some_and(|c| c.refinement.coarse_done())
    }

    /// The picture is final: nothing more to compute.
    pub fn is_complete(&self) -> bool {
        self.current
            .as_ref()
            .is_some_and(|c| c.refinement.is_complete())
    }

    /// Fine cells computed, and asked for so far (computed or not).
    pub fn counts(&self) -> (usize, usize) {
        self.current
            .as_ref()
            .map_or((0, 0), |c| (c.refinement.computed(), c.refinement.asked()))
    }

    /// The current scan's progress, in batches.
    pub fn progress(&self) -> Progress {
        self.scheduler.progress()
    }

    /// Number of workers.
    pub fn workers(&self) -> usize {
        self.scheduler.workers()
    }

    /// Number of workers that have not failed.
    pub fn alive(&self) -> usize {
        self.scheduler.alive()
    }
}

impl Current {
    /// Hints for cell `i`: the stable fixed points of its computed
    /// neighbours (on the coarse grid, for a coarse cell) and of its
    /// coarse cell, each once.
    fn hints(&self, axes: &DomainAxes, i: usize) -> Guess {
        let (w, h) = self.refinement.size();
        let (x, y) = (i % w, i / w);
        let [sx, sy] = if self.refinement.is_coarse(x, y) {
            axes.strides()
        } else {
            [1, 1]
        };
        let mut near = vec![
            (x.wrapping_sub(sx), y),
            (x + sx, y),
            (x, y.wrapping_sub(sy)),
            (x, y + sy),
        ];
        near.push(self.refinement.coarse_of(x, y));
        let mut g = Guess::default();
        for (a, b) in near {
            if a >= w || b >= h || (a, b) == (x, y) {
                continue;
            }
            if let Some(c) = &self.cells[b * w + a] {
                let one = Guess::of(c);
                for s in one.walking {
                    if !g.walking.contains(&s) {
                        g.walking.push(s);
                    }
                }
                for y in one.running {
                    if !g.running.contains(&y) {
                        g.running.push(y);
                    }
                }
            }
        }
        g
    }
}

#[cfg(test)]
mod tests;
