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

mod fine;
pub mod regions;
pub mod work;

#[cfg(test)]
mod tests;

use super::domains::{DomainAxes, DomainCell};
use super::pool::{Progress, Reply, Scheduler, WorkerState};
use crate::model::studies::continuation::{
    coarse_jobs, distance_to, first_of_each, merge, segment_jobs, uncovered, BoundariesConfig,
    CellJob, Change, CoarseCell, Curve, SegmentJob, MAX_ROUNDS,
};
use crate::model::studies::scan::{Axis, Cell, CellClass, Guess, ScanError, ScanGrid};
use regions::{label, Separators};
use std::collections::VecDeque;
pub use work::{answer, answer_each, map_config, map_settings, MapAnswer, MapCoarse, MapWork};

/// Where the map is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Coarse cells.
    Coarse,
    /// Segments of branches between coarse cells.
    Segments,
    /// The `round`-th round of traces.
    Traces {
        /// From 0.
        round: usize,
    },
    /// The `round`-th round of fine cells where the curves do not explain
    /// the cells known, or a region's class is in doubt.
    Fine {
        /// From 0.
        round: usize,
    },
    /// Complete: regions and curves.
    Done,
}

/// Most rounds of fine cells.
pub const MAX_FINE_ROUNDS: usize = 6;

/// Most items of each phase in one message.
const BATCH: [usize; 4] = [4, 12, 1, 8];

fn batch_limit(p: Phase) -> usize {
    match p {
        Phase::Coarse => BATCH[0],
        Phase::Segments => BATCH[1],
        Phase::Traces { .. } => BATCH[2],
        Phase::Fine { .. } | Phase::Done => BATCH[3],
    }
}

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

/// The map at one Es.
#[derive(Clone, Debug)]
struct Current {
    grid: ScanGrid,
    cfg: BoundariesConfig,
    phase: Phase,
    /// Items of the phase not handed out yet.
    todo: VecDeque<usize>,
    /// Items of the phase handed out and not answered.
    outstanding: usize,
    /// Each batch: its phase and items.
    batches: Vec<(Phase, Vec<usize>)>,
    coarse_jobs: Vec<CellJob>,
    coarse: Vec<Option<MapCoarse>>,
    segment_jobs: Vec<SegmentJob>,
    segments: Vec<Option<Vec<Change>>>,
    seeds: Vec<Change>,
    /// Seeds traced so far, in order, and their curves.
    tried: Vec<Change>,
    traced: Vec<Option<Option<Curve>>>,
    /// Merged, once the traces are done.
    curves: Vec<Curve>,
    cells: Vec<Option<Cell>>,
    /// Fine cells asked for.
    asked: Vec<bool>,
    image: Vec<Option<CellClass>>,
    /// The labelled cells in doubt.
    doubt: Vec<bool>,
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
                let p = &cur.tried[i].params;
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

impl Current {
    fn fine_index(&self, alpha: f64, k: f64) -> Option<usize> {
        self.index_at(alpha, k)
    }

    fn index_at(&self, alpha: f64, k: f64) -> Option<usize> {
        let nearest = |axis: Axis, v: f64| {
            let i = ((v - axis.from) / axis.step).round();
            (i >= 0.0 && (i as usize) < axis.len()).then_some(i as usize)
        };
        Some(
            nearest(self.grid.k(), k)? * self.grid.alpha().len()
                + nearest(self.grid.alpha(), alpha)?,
        )
    }

    /// The message of a batch.
    fn work(&self, (phase, items): &(Phase, Vec<usize>)) -> MapWork {
        match phase {
            Phase::Coarse => MapWork::Coarse(items.iter().map(|&i| self.coarse_jobs[i]).collect()),
            Phase::Segments => {
                MapWork::Segments(items.iter().map(|&i| self.segment_jobs[i]).collect())
            }
            Phase::Traces { .. } => {
                MapWork::Traces(items.iter().map(|&i| self.tried[i].clone()).collect())
            }
            Phase::Fine { .. } | Phase::Done => MapWork::Cells {
                cells: items.clone(),
                hints: items.iter().map(|&i| self.hints(i)).collect(),
            },
        }
    }

    /// Stores the answer to batch `b`; false if it does not fit the batch.
    fn store(&mut self, b: usize, answer: MapAnswer) -> bool {
        let (phase, items) = &self.batches[b];
        if answer.len() != items.len() || *phase != self.phase {
            return false;
        }
        let items = items.clone();
        match (self.phase, answer) {
            (Phase::Coarse, MapAnswer::Coarse(v)) => {
                for (i, c) in items.into_iter().zip(v) {
                    if let Some(f) = self.fine_index(c.cell.job.alpha_deg, c.cell.job.k) {
                        self.cells[f] = Some(c.scan);
                    }
                    if let Some(f) = self.fine_index(c.cell.job.alpha_deg, c.cell.job.k) {
                        self.image[f] = Some(c.scan.class);
                    }
                    self.coarse[i] = Some(c);
                }
            }
            (Phase::Segments, MapAnswer::Segments(v)) => {
                for (i, s) in items.into_iter().zip(v) {
                    self.segments[i] = Some(s);
                }
            }
            (Phase::Traces { .. }, MapAnswer::Traces(v)) => {
                for (i, c) in items.into_iter().zip(v) {
                    self.traced[i] = Some(c);
                }
            }
            (Phase::Fine { .. }, MapAnswer::Cells(v)) => {
                for (i, c) in items.into_iter().zip(v) {
                    self.image[i] = Some(c.class);
                    self.cells[i] = Some(c);
                }
            }
            _ => return false,
        }
        self.outstanding -= self.batches[b].1.len();
        true
    }

    /// Moves on while the phase is done: the transitions, in one match.
    fn advance(&mut self) {
        while self.todo.is_empty() && self.outstanding == 0 {
            let next = match self.phase {
                Phase::Coarse => {
                    let cells: Vec<CoarseCell> = self
                        .coarse
                        .iter()
                        .flatten()
                        .map(|c| c.cell.clone())
                        .collect();
                    self.relabel(&Separators::default());
                    self.segment_jobs = segment_jobs(&cells, &self.cfg);
                    self.segments = vec![None; self.segment_jobs.len()];
                    self.todo = (0..self.segment_jobs.len()).collect();
                    Phase::Segments
                }
                Phase::Segments => {
                    self.seeds = self.segments.iter().flatten().flatten().cloned().collect();
                    self.round(0)
                }
                Phase::Traces { round } => self.round(round + 1),
                Phase::Fine { round } => self.fine_round(round + 1),
                Phase::Done => return,
            };
            self.phase = next;
        }
    }

    /// The traces of round `round` (the boundaries' rule: the first seed
    /// of each kind not on a curve yet), or, when none is left, the merged
    /// curves and the fine cells.
    fn round(&mut self, round: usize) -> Phase {
        let traced: Vec<Curve> = self.traced.iter().flatten().flatten().cloned().collect();
        let todo = if round < MAX_ROUNDS {
            first_of_each(uncovered(&self.seeds, &traced, &self.tried))
        } else {
            Vec::new()
        };
        if todo.is_empty() {
            self.curves = merge(traced);
            return self.fine_round(0);
        }
        let from = self.tried.len();
        self.tried.extend(todo);
        self.traced.resize(self.tried.len(), None);
        self.todo = (from..self.tried.len()).collect();
        Phase::Traces { round }
    }

    /// Relabels the picture with the curves, and the fine cells of round
    /// `round`; complete when none is left (or after [`MAX_FINE_ROUNDS`]).
    fn fine_round(&mut self, round: usize) -> Phase {
        let seps = Separators::new(&self.curves);
        self.relabel(&seps);
        let fine = if round < MAX_FINE_ROUNDS {
            self.fine_cells(&seps)
        } else {
            Vec::new()
        };
        if fine.is_empty() {
            return Phase::Done;
        }
        for &i in &fine {
            self.asked[i] = true;
        }
        self.todo = fine.into();
        Phase::Fine { round }
    }

    /// The picture from the cells known and the curves.
    fn relabel(&mut self, seps: &Separators) {
        let known: Vec<Option<CellClass>> = self.cells.iter().map(|c| c.map(|c| c.class)).collect();
        let labels = label(&self.grid, &known, seps);
        self.image = labels.classes;
        self.doubt = labels.doubt;
    }

    /// Hints for fine cell `i`: the stable fixed points of the coarse
    /// cells of its block's corners.
    fn hints(&self, i: usize) -> Guess {
        let w = self.grid.alpha().len();
        let (x, y) = (i % w, i / w);
        let (sx, sy) = self.cfg.stride;
        let mut g = Guess::default();
        for (a, b) in [
            (x / sx * sx, y / sy * sy),
            ((x / sx + 1) * sx, y / sy * sy),
            (x / sx * sx, (y / sy + 1) * sy),
            ((x / sx + 1) * sx, (y / sy + 1) * sy),
        ] {
            if let Some(Some(c)) = (a < w).then(|| self.cells.get(b * w + a)).flatten() {
                let one = Guess::of(c);
                for s in one.walking {
                    if !g.walking.contains(&s) {
                        g.walking.push(s);
                    }
                }
                for r in one.running {
                    if !g.running.contains(&r) {
                        g.running.push(r);
                    }
                }
            }
        }
        g
    }
}
