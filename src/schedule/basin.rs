//! [`BasinFill`]: a basin of attraction ([`crate::model::studies::basin`])
//! filled by a pool of workers, coarse to fine, on a [`Scheduler`].
//!
//! The grid's cells are visited in levels of halving spacing. Level 0 is
//! every cell whose indices are multiples of the coarse spacing s0 (a power
//! of two): the first picture. A level of spacing s ends when all its
//! batches are back; then every block of s × s cells whose four corners are
//! known is looked at: where its corners' outcomes differ
//! ([`alike`]), the cells of spacing s/2 inside it (edge midpoints and
//! centre) are pushed as the next level's batches; where they agree, the
//! block is taken to be uniform and is not refined further (its cells
//! keep the outcome of their nearest computed cell, [`BasinFill::painted`]).
//! The last level has spacing 1. A running basin (one column) does the
//! same on intervals of y.
//!
//! A small island inside a block whose corners agree is missed by the
//! refinement: the price of refining only where neighbours differ. So once
//! the refinement is done ([`BasinFill::is_complete`], the picture at full
//! resolution), the **check** computes every cell it left out, coarse to
//! fine again (the cells on a lattice of spacing 8, then 4, 2, 1), each
//! standing for itself alone; when it is done ([`BasinFill::is_checked`])
//! every cell is computed and the picture is exact. The caller may hold the
//! check back ([`BasinFill::set_check_held`]), e.g. while a map uses the
//! same workers, or the whole fill ([`BasinFill::set_held`]), while a map
//! goes first ([`mod@super::first`]).

use super::pool::{Progress, Reply, Scheduler};
use crate::model::studies::basin::{BasinGrid, Outcome};

/// A batch of cells (Δx index, y index), all of one level.
pub type Cells = Vec<(u16, u16)>;

/// What to post to a worker: the outcomes of `cells` of the current grid;
/// the reply carries `id` back.
#[derive(Clone, Debug, PartialEq)]
pub struct BatchRequest {
    /// The worker's index.
    pub worker: usize,
    /// The hand-out's id.
    pub id: u32,
    /// The cells.
    pub cells: Cells,
}

/// A batch that came back and counts: its cells (now stored) and the
/// spacing of its level (each cell stands for the s × s cells around it
/// until finer ones arrive).
#[derive(Clone, Debug, PartialEq)]
pub struct Filled {
    /// The cells, in the order of the request.
    pub cells: Cells,
    /// The level's spacing, in cells.
    pub spacing: usize,
}

/// Two outcomes that need no cell between them: the same attractor in the
/// same number of steps, the same kind of failure, or both wandering.
pub fn alike(a: &Outcome, b: &Outcome) -> bool {
    match (a, b) {
        (
            Outcome::Converged { target, steps },
            Outcome::Converged {
                target: t,
                steps: s,
            },
        ) => target == t && steps == s,
        (Outcome::Failed { failure, .. }, Outcome::Failed { failure: f, .. }) => failure == f,
        (Outcome::Wandering, Outcome::Wandering) => true,
        _ => false,
    }
}

/// Most cells per batch (a wandering cell costs N steps).
pub const MAX_BATCH: usize = 96;

/// A basin filled coarse to fine; see the module documentation.
#[derive(Clone, Debug)]
pub struct BasinFill {
    grid: Option<BasinGrid>,
    /// The first level's spacing.
    coarse: usize,
    /// The current level's spacing.
    spacing: usize,
    /// Computed outcomes, at `j * cols + i`.
    outcomes: Vec<Option<Outcome>>,
    /// Asked for in this fill (computed or in a batch).
    requested: Vec<bool>,
    /// Computed by the check (each stands for itself alone).
    checked: Vec<bool>,
    batches: Vec<Cells>,
    /// Batches from this index on are the check's.
    check_from: Option<usize>,
    /// The check may not hand out batches now.
    check_held: bool,
    /// No batch may be handed out now.
    held: bool,
    scheduler: Scheduler<u32>,
}

/// The check's lattices, coarse to fine: cells whose indices are both
/// multiples of one of these, in this order.
pub const CHECK_LATTICES: [usize; 4] = [8, 4, 2, 1];

impl BasinFill {
    /// A fill for `workers` workers (all loading), not started.
    pub fn new(workers: usize) -> BasinFill {
        BasinFill {
            grid: None,
            coarse: 1,
            spacing: 1,
            outcomes: Vec::new(),
            requested: Vec::new(),
            checked: Vec::new(),
            batches: Vec::new(),
            check_from: None,
            check_held: false,
            held: false,
            scheduler: Scheduler::new(workers),
        }
    }

    /// The grid of the current fill.
    pub fn grid(&self) -> Option<&BasinGrid> {
        self.grid.as_ref()
    }

    /// Starts filling `grid` with coarse spacing `coarse` (rounded down to
    /// a power of two, at least 1), dropping the fill in progress (its
    /// results will be stale). A grid with more than 65 536 values on an
    /// axis (cells are indexed by u16) leaves nothing to compute.
    pub fn start(&mut self, grid: BasinGrid, coarse: usize) {
        if grid.dx.len() > 1 << 16 || grid.y.len() > 1 << 16 {
            self.stop();
            return;
        }
        let mut s = 1;
        while s * 2 <= coarse.max(1) {
            s *= 2;
        }
        let (cols, rows) = (grid.dx.len(), grid.y.len());
        self.grid = Some(grid);
        self.coarse = s;
        self.spacing = s;
        self.outcomes = vec![None; cols * rows];
        self.requested = vec![false; cols * rows];
        self.checked = vec![false; cols * rows];
        self.batches.clear();
        self.check_from = None;
        let mut first = Vec::new();
        for j in (0..rows).step_by(s) {
            for i in (0..cols).step_by(s) {
                first.push((i as u16, j as u16));
            }
        }
        self.scheduler.restart([]);
        self.queue(first);
    }

    /// Forgets the grid and the work (nothing to compute).
    pub fn stop(&mut self) {
        self.grid = None;
        self.outcomes.clear();
        self.requested.clear();
        self.checked.clear();
        self.batches.clear();
        self.check_from = None;
        self.scheduler.restart([]);
    }

    /// Holds the check back (`true`: it hands out no batch; those out
    /// finish) or lets it go on.
    pub fn set_check_held(&mut self, held: bool) {
        self.check_held = held;
    }

    /// Holds the whole fill back, refinement and check (`true`: it hands
    /// out no batch; those out finish), or lets it go on.
    pub fn set_held(&mut self, held: bool) {
        self.held = held;
    }

    /// Whether the whole fill is held back ([`BasinFill::set_held`]).
    pub fn held(&self) -> bool {
        self.held
    }

    /// Queues `cells` as batches: at least one per worker where there are
    /// enough, at most [`MAX_BATCH`] cells each.
    fn queue(&mut self, cells: Cells) {
        let cols = self.cols();
        let mut fresh = Vec::with_capacity(cells.len());
        for c in cells {
            let n = c.1 as usize * cols + c.0 as usize;
            if !self.requested[n] {
                self.requested[n] = true;
                fresh.push(c);
            }
        }
        if fresh.is_empty() {
            return;
        }
        let workers = self.scheduler.alive().max(1);
        let size = fresh.len().div_ceil(2 * workers).clamp(8, MAX_BATCH);
        for chunk in fresh.chunks(size) {
            let id = self.batches.len() as u32;
            self.batches.push(chunk.to_vec());
            self.scheduler.push(id);
        }
    }

    fn cols(&self) -> usize {
        self.grid.map_or(0, |g| g.dx.len())
    }

    fn rows(&self) -> usize {
        self.grid.map_or(0, |g| g.y.len())
    }

    /// Worker `worker` has loaded.
    pub fn ready(&mut self, worker: usize) {
        self.scheduler.ready(worker);
    }

    /// Worker `worker` failed: its batch goes to another worker. False if
    /// it had failed already.
    pub fn fail(&mut self, worker: usize) -> bool {
        self.scheduler.fail(worker)
    }

    /// A new worker takes failed worker `worker`'s place (loading until
    /// [`BasinFill::ready`]). False unless it had failed.
    pub fn replace(&mut self, worker: usize) -> bool {
        self.scheduler.replace(worker)
    }

    /// The cells of the batch that stopped the current fill: every worker
    /// it was handed to failed ([`super::pool::MAX_ATTEMPTS`] of them), so
    /// the fill cannot complete. None while it goes on.
    pub fn abandoned(&self) -> Option<&[(u16, u16)]> {
        let b = *self.scheduler.abandoned().first()?;
        self.batches.get(b as usize).map(|c| c.as_slice())
    }

    /// Workers that have not failed.
    pub fn alive(&self) -> usize {
        self.scheduler.alive()
    }

    /// The batches to post now, one to each idle worker (none while the
    /// fill is held, none of the check's while it is held).
    pub fn requests(&mut self) -> Vec<BatchRequest> {
        if self.held || (self.check_held && self.check_from.is_some()) {
            return Vec::new();
        }
        self.scheduler
            .assign()
            .into_iter()
            .map(|a| BatchRequest {
                worker: a.worker,
                id: a.ticket.id,
                cells: self.batches[a.ticket.job as usize].clone(),
            })
            .collect()
    }

    /// Worker `worker` answered hand-out `id` with `outcomes`, one per
    /// cell of its batch: the batch, if it counts (stored now; when it
    /// was the last of its level, the next level is queued).
    pub fn on_batch(&mut self, worker: usize, id: u32, outcomes: &[Outcome]) -> Option<Filled> {
        let Reply::Accepted(job) = self.scheduler.finish(worker, id) else {
            return None;
        };
        let cells = self.batches.get(job as usize)?.clone();
        if cells.len() != outcomes.len() {
            // Not the batch asked for (never from a real worker): ask again.
            self.scheduler.push(job);
            return None;
        }
        let cols = self.cols();
        let check = self.check_from.is_some_and(|from| job as usize >= from);
        for (c, o) in cells.iter().zip(outcomes) {
            let n = c.1 as usize * cols + c.0 as usize;
            self.outcomes[n] = Some(*o);
            self.checked[n] = check;
        }
        let spacing = if check { 1 } else { self.spacing };
        if self.scheduler.is_complete() {
            self.refine();
        }
        Some(Filled { cells, spacing })
    }

    /// The refinement is done: queues the check, every cell not yet asked
    /// for, lattice by lattice ([`CHECK_LATTICES`]).
    fn queue_check(&mut self) {
        let (cols, rows) = (self.cols(), self.rows());
        // A cell on several lattices is listed at the first; `queue` keeps
        // only the first mention of a cell, and none already asked for.
        let mut cells = Vec::new();
        for s in CHECK_LATTICES {
            for j in (0..rows).step_by(s) {
                for i in (0..cols).step_by(s) {
                    cells.push((i as u16, j as u16));
                }
            }
        }
        self.check_from = Some(self.batches.len());
        self.queue(cells);
    }

    /// Worker `worker` could not compute hand-out `id` (it refused the
    /// parameters): the worker is free again. True if the hand-out was of
    /// the current fill, which then stops (nothing is asked again).
    pub fn on_refused(&mut self, worker: usize, id: u32) -> bool {
        match self.scheduler.finish(worker, id) {
            Reply::Accepted(_) => {
                self.stop();
                true
            }
            _ => false,
        }
    }

    /// The level of spacing `self.spacing` is done: queues the next one
    /// (blocks whose corners differ), if any.
    fn refine(&mut self) {
        while self.spacing > 1 && self.scheduler.is_complete() {
            let s = self.spacing;
            let h = s / 2;
            let (cols, rows) = (self.cols(), self.rows());
            let at = |i: usize, j: usize| self.outcomes[j * cols + i];
            let mut next = Vec::new();
            let one_column = cols == 1;
            let mut j = 0;
            while j + s < rows {
                let mut i = 0;
                loop {
                    let corners: Vec<Option<Outcome>> = if one_column {
                        vec![at(0, j), at(0, j + s)]
                    } else {
                        if i + s >= cols {
                            break;
                        }
                        vec![at(i, j), at(i + s, j), at(i, j + s), at(i + s, j + s)]
                    };
                    let known: Option<Vec<Outcome>> = corners.into_iter().collect();
                    if let Some(k) = known {
                        if !k.iter().all(|o| alike(o, &k[0])) {
                            if one_column {
                                next.push((0, (j + h) as u16));
                            } else {
                                for (di, dj) in [(h, 0), (0, h), (h, h), (s, h), (h, s)] {
                                    next.push(((i + di) as u16, (j + dj) as u16));
                                }
                            }
                        }
                    }
                    if one_column {
                        break;
                    }
                    i += s;
                }
                j += s;
            }
            self.spacing = h;
            self.queue(next);
        }
        if self.spacing == 1 && self.scheduler.is_complete() && self.check_from.is_none() {
            self.queue_check();
        }
    }

    /// The spacing of the level being computed (1: the finest).
    pub fn spacing(&self) -> usize {
        self.spacing
    }

    /// Every level of the refinement is done: the picture at full
    /// resolution (the check may go on).
    pub fn is_complete(&self) -> bool {
        // The check is queued only once the refinement is done.
        self.grid.is_some()
            && self.spacing == 1
            && (self.check_from.is_some() || self.scheduler.is_complete())
    }

    /// The check is done too: every cell of the grid is computed.
    pub fn is_checked(&self) -> bool {
        self.grid.is_some() && self.check_from.is_some() && self.scheduler.is_complete()
    }

    /// Whether the check is held back ([`BasinFill::set_check_held`]).
    pub fn check_held(&self) -> bool {
        self.check_held
    }

    /// The check has begun: its batches are queued (perhaps held).
    pub fn is_checking(&self) -> bool {
        self.check_from.is_some() && !self.is_checked()
    }

    /// The first level (the coarse picture) is done.
    pub fn has_first_picture(&self) -> bool {
        self.grid.is_some() && (self.spacing < self.coarse || self.is_complete())
    }

    /// The computed outcome of cell (i, j).
    pub fn outcome(&self, i: usize, j: usize) -> Option<Outcome> {
        let cols = self.cols();
        (i < cols && j < self.rows())
            .then(|| self.outcomes[j * cols + i])
            .flatten()
    }

    /// Cells computed so far.
    pub fn computed(&self) -> usize {
        self.outcomes.iter().filter(|o| o.is_some()).count()
    }

    /// The current fill's progress, in batches.
    pub fn progress(&self) -> Progress {
        self.scheduler.progress()
    }

    /// Every cell's outcome as drawn: its own if computed (`true`), else
    /// that of the nearest computed cell of the coarsest level around it
    /// (`false`; a cell computed by the check stands for itself alone);
    /// None where nothing near is known yet. Row-major, rows of constant y.
    pub fn painted(&self) -> Vec<Option<(Outcome, bool)>> {
        let (cols, rows) = (self.cols(), self.rows());
        let mut out = vec![None; cols * rows];
        // Coarse to fine, each computed cell covering the cells nearer to
        // it than half its level's spacing.
        let s = self.coarse;
        let spacing_of = |i: usize, j: usize| {
            let mut t = s;
            while t > 1 && !(i.is_multiple_of(t) && j.is_multiple_of(t)) {
                t /= 2;
            }
            t
        };
        let mut order: Vec<(usize, usize, usize)> = Vec::new();
        for j in 0..rows {
            for i in 0..cols {
                let n = j * cols + i;
                if self.outcomes[n].is_some() {
                    let t = if self.checked[n] {
                        1
                    } else {
                        spacing_of(if cols == 1 { 0 } else { i }, j)
                    };
                    order.push((t, i, j));
                }
            }
        }
        // Level by level, coarsest first (every spacing is `s` halved
        // some times; a checked cell's is 1): the order of a stable sort
        // by spacing, without a sort's code in the page's wasm.
        let mut t = s;
        loop {
            for &(_, i, j) in order.iter().filter(|o| o.0 == t) {
                let o = self.outcomes[j * cols + i].unwrap_or(Outcome::Wandering);
                for (jj, ii) in square(i, j, t, cols, rows) {
                    out[jj * cols + ii] = Some((o, ii == i && jj == j));
                }
            }
            if t <= 1 {
                break;
            }
            t /= 2;
        }
        out
    }
}

/// The cells (y index, Δx index) that cell (i, j) of a level of spacing
/// `s` stands for: those within half a spacing (the upper half open), in
/// a grid of `cols` × `rows`; one column stays one column.
pub fn square(
    i: usize,
    j: usize,
    s: usize,
    cols: usize,
    rows: usize,
) -> impl Iterator<Item = (usize, usize)> {
    let h = s / 2;
    let span = |c: usize, n: usize| c.saturating_sub(h)..(c + s - h).min(n);
    let is = if cols == 1 { 0..1 } else { span(i, cols) };
    let js = span(j, rows);
    js.flat_map(move |jj| is.clone().map(move |ii| (jj, ii)))
}
