//! [`CurveFill`]: the domain map drawn from curves, not from cells. The
//! boundaries study's jobs (`studies::continuation::boundaries`) go to a
//! pool of workers in [`Phase`]s: the coarse cells (the boundaries' stride),
//! the segments between them, rounds of traces until every seed lies on a
//! curve, the merging of the curves; then fine cells only where a pair of
//! neighbouring coarse cells differs in class and no curve crosses the
//! segment between their centres, or where a coarse cell's class is in
//! doubt (the boundaries' search and the scan's disagree). Every other
//! fine cell shows the class of the nearest known cell that no curve
//! separates from it ([`regions::label`]).
//!
//! Only the latest start counts: results of an earlier one are dropped
//! (the [`Scheduler`]'s generations).

mod current;
mod phase;
pub mod regions;
pub mod work;

#[cfg(test)]
mod tests;

use super::domains::{DomainAxes, DomainCell};
use super::pool::{Progress, Reply, Scheduler, WorkerState};
use crate::model::studies::continuation::{coarse_jobs, distance_to, Change, Curve};
use crate::model::studies::scan::{Cell, CellClass, ScanError, ScanGrid};
use current::Current;
use phase::batch_limit;
pub use phase::{Phase, MAX_FINE_ROUNDS};
pub use work::{
    answer, answer_each, map_config, map_settings, MapAnswer, MapCoarse, MapWork, TraceJob,
};

/// A hand-out: its index in the list of batches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Batch(usize);

/// What to post to a worker.
#[derive(Clone, Debug, PartialEq)]
pub struct MapRequest {
    /// The worker's index.
    pub worker: usize,
    /// The hand-out's id (the reply carries it back).
    pub id: u32,
    /// The fine grid (its slice fixes the boundaries' setting: [`map_config`]).
    pub grid: ScanGrid,
    /// What to compute.
    pub work: MapWork,
}

/// The map of a slice from curves, by a pool of workers; see the module
/// documentation.
#[derive(Clone, Debug)]
pub struct CurveFill {
    axes: DomainAxes,
    scheduler: Scheduler<Batch>,
    current: Option<Current>,
    energy: Option<f64>,
}

impl CurveFill {
    /// A map of slices of `axes` (the fine grid; its coarse steps are the
    /// boundaries' stride, [`map_config`]) by `workers` workers (all
    /// loading), not started.
    pub fn new(axes: DomainAxes, workers: usize) -> CurveFill {
        CurveFill {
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

    /// Es of the current map.
    pub fn energy(&self) -> Option<f64> {
        self.energy
    }

    /// Starts the map at Es = `energy`, dropping the one in progress. An
    /// error (the slice is invalid at this Es) leaves nothing to compute.
    pub fn start(&mut self, energy: f64) -> Result<(), ScanError> {
        self.energy = Some(energy);
        self.scheduler.restart([]);
        self.current = None;
        let grid = self.axes.grid(energy)?;
        let cfg = map_config(&grid);
        let coarse_jobs = coarse_jobs(&cfg)?;
        let n = grid.alpha().len() * grid.k().len();
        self.current = Some(Current {
            grid,
            cfg,
            phase: Phase::Coarse,
            todo: (0..coarse_jobs.len()).collect(),
            outstanding: 0,
            batches: Vec::new(),
            coarse: vec![None; coarse_jobs.len()],
            coarse_jobs,
            segment_jobs: Vec::new(),
            segments: Vec::new(),
            seeds: Vec::new(),
            tried: Vec::new(),
            traced: Vec::new(),
            halves: Vec::new(),
            curves: Vec::new(),
            cells: vec![None; n],
            asked: vec![false; n],
            image: vec![None; n],
            doubt: vec![false; n],
        });
        Ok(())
    }

    /// Worker `worker` has loaded.
    pub fn ready(&mut self, worker: usize) {
        self.scheduler.ready(worker);
    }

    /// Worker `worker` failed: its work goes to another. False if it had
    /// failed already.
    pub fn fail(&mut self, worker: usize) -> bool {
        self.scheduler.fail(worker)
    }

    /// A new worker takes failed worker `worker`'s place.
    pub fn replace(&mut self, worker: usize) -> bool {
        self.scheduler.replace(worker)
    }

    /// The work that stopped the map (every worker it went to failed):
    /// its phase, its number of items and the (α0, k) of its first; None
    /// while the map goes on.
    pub fn abandoned(&self) -> Option<(Phase, usize, (f64, f64))> {
        let cur = self.current.as_ref()?;
        let b = self.scheduler.abandoned().first()?;
        let (phase, items) = &cur.batches[b.0];
        let w = cur.grid.alpha().len();
        let at = match (phase, items.first()) {
            (_, None) => (f64::NAN, f64::NAN),
            (Phase::Coarse, Some(&i)) => (cur.coarse_jobs[i].alpha_deg, cur.coarse_jobs[i].k),
            (Phase::Segments, Some(&i)) => (cur.segment_jobs[i].alpha_deg, cur.segment_jobs[i].k),
            (Phase::Traces { .. }, Some(&i)) => {
                let p = &cur.tried[i / 2].params;
                (p.alpha0_deg, p.stiffness)
            }
            (_, Some(&i)) => (cur.grid.alpha().value(i % w), cur.grid.k().value(i / w)),
        };
        Some((*phase, items.len(), at))
    }

    /// The curve nearest (α0, k) within `within` (1°, 1 kN/m units), if any.
    pub fn curve_near(&self, alpha: f64, k: f64, within: f64) -> Option<&Curve> {
        self.curves()
            .iter()
            .map(|c| (distance_to(c, alpha, k), c))
            .filter(|(d, _)| *d <= within)
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, c)| c)
    }

    /// The work to post now, one message to each idle worker.
    pub fn requests(&mut self) -> Vec<MapRequest> {
        let Some(cur) = &mut self.current else {
            return Vec::new();
        };
        let idle = (0..self.scheduler.workers())
            .filter(|&w| self.scheduler.state(w) == Some(WorkerState::Idle))
            .count();
        let alive = self.scheduler.alive().max(1);
        for _ in self.scheduler.progress().queued..idle {
            let size = (cur.todo.len() / (2 * alive)).clamp(1, batch_limit(cur.phase));
            let items: Vec<usize> = (0..size).map_while(|_| cur.todo.pop_front()).collect();
            if items.is_empty() {
                break;
            }
            cur.outstanding += items.len();
            cur.batches.push((cur.phase, items));
            self.scheduler.push(Batch(cur.batches.len() - 1));
        }
        let cur = &*cur;
        self.scheduler
            .assign()
            .into_iter()
            .map(|a| MapRequest {
                worker: a.worker,
                id: a.ticket.id,
                grid: cur.grid,
                work: cur.work(&cur.batches[a.ticket.job.0]),
            })
            .collect()
    }

    /// Worker `worker` answered request `id`: true if it counts (stored
    /// now). An answer of another kind or length than the work asked for
    /// (never from a real worker) is not stored, and the work goes out again.
    pub fn on_answer(&mut self, worker: usize, id: u32, answer: MapAnswer) -> bool {
        let Reply::Accepted(batch) = self.scheduler.finish(worker, id) else {
            return false;
        };
        let Some(cur) = &mut self.current else {
            return false;
        };
        if !cur.store(batch.0, answer) {
            self.scheduler.push(batch);
            return false;
        }
        cur.advance();
        true
    }

    /// The current phase.
    pub fn phase(&self) -> Option<Phase> {
        self.current.as_ref().map(|c| c.phase)
    }

    /// The fine grid of the current map.
    pub fn grid(&self) -> Option<&ScanGrid> {
        self.current.as_ref().map(|c| &c.grid)
    }

    /// The curves, once traced and merged (empty before).
    pub fn curves(&self) -> &[Curve] {
        self.current.as_ref().map_or(&[], |c| &c.curves)
    }

    /// The coarse cells computed so far.
    pub fn coarse(&self) -> impl Iterator<Item = &MapCoarse> {
        self.current.iter().flat_map(|c| c.coarse.iter().flatten())
    }

    /// The seeds found on the segments (once the segments are done).
    pub fn seeds(&self) -> &[Change] {
        self.current.as_ref().map_or(&[], |c| &c.seeds)
    }

    /// The picture: every fine cell's class (index as in
    /// [`MapWork::Cells`]); None where nothing is known yet.
    pub fn image(&self) -> &[Option<CellClass>] {
        self.current.as_ref().map_or(&[], |c| &c.image)
    }

    /// Every computed cell (coarse cells' scans and fine cells).
    pub fn cells(&self) -> impl Iterator<Item = &Cell> {
        self.current.iter().flat_map(|c| c.cells.iter().flatten())
    }

    /// The fine cell nearest (α0, k), if inside the grid by at most half a
    /// cell: computed, or labelled.
    pub fn cell_at(&self, alpha: f64, k: f64) -> Option<DomainCell<'_>> {
        let cur = self.current.as_ref()?;
        let i = cur.index_at(alpha, k)?;
        match &cur.cells[i] {
            Some(c) => Some(DomainCell::Computed(c)),
            None => cur.image[i].map(DomainCell::Filled),
        }
    }

    /// Every coarse cell is computed.
    pub fn coarse_done(&self) -> bool {
        self.phase().is_some_and(|p| p != Phase::Coarse)
    }

    /// Complete: the regions and the curves are done.
    pub fn is_complete(&self) -> bool {
        self.phase() == Some(Phase::Done)
    }

    /// Cells computed (coarse and fine).
    pub fn computed(&self) -> usize {
        self.cells().count()
    }

    /// The current map's progress, in messages.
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
