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
mod tests {
    use super::*;
    use crate::model::maps::gait::GaitChoice;
    use crate::model::studies::scan::{scan_cell, scan_grid, CellSource, ScanMethod, ScanSettings};

    /// α0 60–70° by 0.5 (21 cells a line), k 5000–15000 N/m by 250 (41
    /// lines); coarse every 2° and 2500 N/m (strides 4 and 10).
    const AXES: DomainAxes = DomainAxes {
        alpha: Axis {
            from: 60.0,
            to: 70.0,
            step: 0.5,
        },
        k: Axis {
            from: 5000.0,
            to: 15000.0,
            step: 250.0,
        },
        coarse_alpha_step: 2.0,
        coarse_k_step: 2500.0,
    };

    /// A synthetic class field over (α0, k): two symmetric peaks inside a
    /// disc, asymmetric ones right of a slanted line, none elsewhere.
    fn class_at(alpha: f64, k: f64) -> CellClass {
        let (u, v) = ((alpha - 64.0) / 2.6, (k - 9000.0) / 3300.0);
        if u * u + v * v < 1.0 {
            CellClass::Walking {
                peaks: 2,
                symmetric: true,
            }
        } else if alpha - 0.0004 * k > 64.5 {
            CellClass::Walking {
                peaks: 3,
                symmetric: false,
            }
        } else {
            CellClass::None
        }
    }

    /// A cell of the synthetic field at (α0, k), its fixed point at
    /// y = 0.9 + α0/1000 where it has one.
    fn synthetic(alpha: f64, k: f64) -> Cell {
        let class = class_at(alpha, k);
        let stable = class != CellClass::None;
        Cell {
            alpha_deg: alpha,
            k,
            energy: 816.0,
            class,
            peaks: None,
            symmetric: None,
            stable,
            dx: stable.then_some(0.0),
            y: stable.then_some(0.9 + alpha / 1000.0),
            max_abs_eigenvalue: None,
            speed: None,
            vertical_excursion: None,
            found_by: CellSource::Search,
            running_y: None,
        }
    }

    /// The cells a worker would return for `r`, by `cell(params index)`.
    fn answer(r: &CellsRequest, cell: impl Fn(&ScanGrid, usize, &Guess) -> Cell) -> Vec<Cell> {
        r.cells
            .iter()
            .zip(&r.hints)
            .map(|(&i, h)| cell(&r.grid, i, h))
            .collect()
    }

    fn synthetic_at(grid: &ScanGrid, i: usize, _: &Guess) -> Cell {
        let w = grid.alpha().len();
        synthetic(grid.alpha().value(i % w), grid.k().value(i / w))
    }

    fn started(axes: DomainAxes, workers: usize) -> DomainFill {
        let mut s = DomainFill::new(axes, workers);
        s.start(816.0).unwrap();
        for w in 0..workers {
            s.ready(w);
        }
        s
    }

    /// Runs `s` to the end, answering every request by `cell`; returns
    /// every request in the order posted.
    fn finish(
        s: &mut DomainFill,
        cell: impl Fn(&ScanGrid, usize, &Guess) -> Cell,
    ) -> Vec<CellsRequest> {
        let mut posted = Vec::new();
        while !s.is_complete() {
            let rs = s.requests();
            assert!(!rs.is_empty(), "incomplete with nothing to post");
            for r in &rs {
                assert!(s.on_cells(r.worker, r.id, &r.cells, &answer(r, &cell)));
            }
            posted.extend(rs);
        }
        posted
    }

    #[test]
    fn the_coarse_picture_first_then_the_boundaries_and_the_picture_is_the_full_grid() {
        assert_eq!(AXES.strides(), [4, 10]);
        let mut s = DomainFill::new(AXES, 2);
        s.start(816.0).unwrap();
        assert!(s.requests().is_empty(), "no worker ready yet");
        s.ready(0);
        s.ready(1);
        let posted = finish(&mut s, synthetic_at);
        let grid = *s.grid().unwrap();
        let (w, h) = (grid.alpha().len(), grid.k().len());
        let coarse = |i: usize| (i % w).is_multiple_of(4) && (i / w).is_multiple_of(10);
        let order: Vec<usize> = posted.iter().flat_map(|r| r.cells.clone()).collect();
        let n_coarse = 6 * 5;
        assert!(
            order[..n_coarse].iter().all(|&i| coarse(i)),
            "coarse cells first"
        );
        assert!(order[n_coarse..].iter().all(|&i| !coarse(i)));
        assert!(posted
            .iter()
            .all(|r| !r.cells.is_empty() && r.cells.len() <= MAX_BATCH));
        // Only part of the fine grid was computed, and the picture is the full one.
        let (computed, asked) = s.counts();
        assert_eq!(computed, asked);
        assert_eq!(computed, order.len());
        assert!(computed < w * h / 2, "{computed} of {}", w * h);
        for (i, shown) in s.image().iter().enumerate() {
            let (a, k) = (grid.alpha().value(i % w), grid.k().value(i / w));
            assert_eq!(*shown, Some(class_at(a, k)), "α0 {a}, k {k}");
            match s.cell_at(a, k).unwrap() {
                DomainCell::Computed(c) => assert_eq!((c.alpha_deg, c.k), (a, k)),
                DomainCell::Filled(class) => assert_eq!(class, class_at(a, k)),
            }
        }
        assert!(matches!(
            s.cell_at(60.0, 5000.0),
            Some(DomainCell::Computed(_))
        ));
        assert!(s.cell_at(71.0, 5000.0).is_none() && s.cell_at(60.0, 4000.0).is_none());
        let p = s.progress();
        assert_eq!(
            (p.done, p.total, p.queued, p.in_flight),
            (posted.len(), posted.len(), 0, 0)
        );
    }

    #[test]
    fn a_fine_cell_continues_from_its_computed_neighbours_and_its_coarse_cell() {
        let mut s = started(AXES, 1);
        let w = AXES.alpha.len();
        let mut seen = false;
        while !s.is_complete() {
            for r in s.requests() {
                for (&i, h) in r.cells.iter().zip(&r.hints) {
                    let (x, y) = (i % w, i / w);
                    let mut expected: Vec<[f64; 2]> = Vec::new();
                    let coarse = x % 4 == 0 && y % 10 == 0;
                    let neighbours: &[(isize, isize)] = if coarse {
                        &[(-4, 0), (4, 0), (0, -10), (0, 10)]
                    } else {
                        &[(-1, 0), (1, 0), (0, -1), (0, 1)]
                    };
                    let mut at: Vec<(usize, usize)> = neighbours
                        .iter()
                        .filter_map(|&(dx, dy)| {
                            Some((x.checked_add_signed(dx)?, y.checked_add_signed(dy)?))
                        })
                        .collect();
                    at.push(((x + 2) / 4 * 4, ((y + 5) / 10 * 10).min(40)));
                    for (a, b) in at {
                        if a >= w || b > 40 || (a, b) == (x, y) {
                            continue;
                        }
                        let Some(DomainCell::Computed(c)) =
                            s.cell_at(AXES.alpha.value(a), AXES.k.value(b))
                        else {
                            continue;
                        };
                        if let (true, Some(y)) = (c.stable, c.y) {
                            if !expected.contains(&[0.0, y]) {
                                expected.push([0.0, y]);
                            }
                        }
                    }
                    seen |= !coarse && !expected.is_empty();
                    assert_eq!(h.walking, expected, "cell ({x}, {y})");
                }
                s.on_cells(r.worker, r.id, &r.cells, &answer(&r, synthetic_at));
            }
        }
        assert!(seen, "some fine cell had hints");
    }

    #[test]
    fn a_new_energy_drops_the_old_scans_results() {
        let mut s = started(AXES, 2);
        let old = s.requests();
        assert_eq!(old.len(), 2);
        s.start(800.0).unwrap();
        assert_eq!(s.energy(), Some(800.0));
        assert!(s.requests().is_empty(), "both still compute the old cells");
        for r in &old {
            assert!(!s.on_cells(r.worker, r.id, &r.cells, &answer(r, synthetic_at)));
        }
        assert_eq!(s.counts().0, 0, "nothing of 816 J is stored for 800 J");
        assert!(s.image().iter().all(Option::is_none));
        // The workers go on with the new scan from its first cells.
        let new = s.requests();
        assert_eq!(new.len(), 2);
        assert_eq!(new[0].grid.energy().from, 800.0);
        assert_eq!(new[0].cells, old[0].cells);
    }

    #[test]
    fn a_failed_workers_cells_are_computed_by_another_and_strays_are_asked_again() {
        let mut s = started(AXES, 2);
        let rs = s.requests();
        assert!(s.fail(1));
        assert!(!s.fail(1));
        assert_eq!(s.alive(), 1);
        assert!(s.on_cells(0, rs[0].id, &rs[0].cells, &answer(&rs[0], synthetic_at)));
        let next = s.requests();
        assert_eq!(next.len(), 1);
        assert_eq!((next[0].worker, &next[0].cells), (0, &rs[1].cells));
        // A reply for other cells than those asked for is not stored, and
        // the batch goes out again.
        let mut wrong = next[0].cells.clone();
        wrong.reverse();
        let results = answer(&next[0], synthetic_at);
        assert!(!s.on_cells(0, next[0].id, &wrong, &results));
        let again = s.requests();
        assert_eq!(again[0].cells, next[0].cells);
        assert!(s.on_cells(
            0,
            again[0].id,
            &again[0].cells,
            &answer(&again[0], synthetic_at)
        ));
    }

    #[test]
    fn a_replaced_worker_finishes_the_scan_and_a_batch_that_kills_two_stops_it() {
        // Worker 1 dies; its replacement loads and takes the lost cells.
        let mut s = started(AXES, 2);
        let rs = s.requests();
        assert!(s.fail(1));
        assert!(s.replace(1));
        assert!(s.on_cells(0, rs[0].id, &rs[0].cells, &answer(&rs[0], synthetic_at)));
        s.ready(1);
        let next = s.requests();
        assert_eq!(next.len(), 2, "both work again");
        assert_eq!(next[0].cells, rs[1].cells, "the lost cells go first");
        for r in &next {
            assert!(s.on_cells(r.worker, r.id, &r.cells, &answer(r, synthetic_at)));
        }
        finish(&mut s, synthetic_at);
        assert!(s.abandoned().is_none());
        // A batch whose workers fail twice stops the scan: it is named,
        // not handed out a third time, and the scan never completes.
        let mut s = started(AXES, 2);
        let rs = s.requests();
        assert!(s.fail(0));
        assert!(s.on_cells(1, rs[1].id, &rs[1].cells, &answer(&rs[1], synthetic_at)));
        let retry = s.requests();
        assert_eq!((retry[0].worker, &retry[0].cells), (1, &rs[0].cells));
        assert!(s.fail(1));
        assert_eq!(s.abandoned(), Some(rs[0].cells.as_slice()));
        assert!(s.replace(0) && s.replace(1));
        s.ready(0);
        s.ready(1);
        for r in s.requests() {
            assert_ne!(r.cells, rs[0].cells, "an abandoned batch goes out again");
        }
        assert!(!s.is_complete());
        // A new scan starts afresh.
        s.start(800.0).unwrap();
        assert!(s.abandoned().is_none());
    }

    #[test]
    fn an_invalid_slice_has_nothing_to_compute() {
        let mut s = DomainFill::new(AXES, 1);
        s.ready(0);
        assert!(s.start(1e9).is_err());
        assert!(s.requests().is_empty() && s.grid().is_none() && !s.is_complete());
        assert!(s.cell_at(60.0, 5000.0).is_none());
    }

    /// The refined picture of a real slice against the model's scan of
    /// every cell (`model::studies::scan`), with the page's settings (both
    /// gaits, continuation), at two energies. Allowed: no mismatch at a
    /// cell computed in the refinement, except where one of the two found
    /// its answer by continuation (from other neighbours); at filled cells,
    /// only what the refinement cannot see (a patch of a class that no
    /// coarse segment crosses), which the test counts and bounds.
    #[test]
    fn the_refined_picture_of_a_real_slice_is_the_full_scans() {
        let axes = DomainAxes {
            alpha: Axis {
                from: 62.0,
                to: 78.0,
                step: 0.5,
            },
            k: Axis {
                from: 8000.0,
                to: 24_000.0,
                step: 500.0,
            },
            coarse_alpha_step: 2.0,
            coarse_k_step: 2500.0,
        };
        let settings = ScanSettings::new(GaitChoice::Both);
        let real = |grid: &ScanGrid, i: usize, hint: &Guess| {
            let w = grid.alpha().len();
            scan_cell(&grid.params(i % w, i / w, 0), &settings, hint)
        };
        for energy in [816.0, 840.0] {
            let mut s = DomainFill::new(axes, 2);
            s.start(energy).unwrap();
            s.ready(0);
            s.ready(1);
            finish(&mut s, real);
            let grid = *s.grid().unwrap();
            let full = scan_grid(&grid, &settings);
            let reference = scan_grid(
                &grid,
                &ScanSettings {
                    method: ScanMethod::FullSearch,
                    ..settings
                },
            );
            let (mut filled, mut filled_wrong, mut classes) = (0, 0, Vec::new());
            for (i, (want, search)) in full.iter().zip(&reference).enumerate() {
                if !classes.contains(&want.class) {
                    classes.push(want.class);
                }
                match s.cell_at(want.alpha_deg, want.k).unwrap() {
                    DomainCell::Computed(got) => {
                        let by_continuation = [got, want]
                            .iter()
                            .any(|c| c.found_by == CellSource::Continuation);
                        if !by_continuation {
                            assert_eq!(
                                got.class, want.class,
                                "{energy} J, cell {i}: {got:?} vs {want:?}"
                            );
                            assert_eq!(got.class, search.class, "{energy} J, cell {i}");
                        }
                    }
                    DomainCell::Filled(class) => {
                        filled += 1;
                        filled_wrong += usize::from(class != want.class);
                    }
                }
            }
            assert!(
                classes.len() >= 2,
                "{energy} J: the slice has boundaries: {classes:?}"
            );
            assert!(
                filled > full.len() / 2,
                "{energy} J: {filled} of {} filled",
                full.len()
            );
            assert!(
                filled_wrong * 100 <= filled,
                "{energy} J: {filled_wrong} of {filled} filled cells wrong"
            );
            eprintln!(
                "{energy} J: {} computed, {filled} filled, {filled_wrong} filled wrong",
                full.len() - filled
            );
        }
    }
}
