//! [`SliceScan`]: the α0 × k slice at one Es, scanned line by line by a pool
//! of workers, coarse to fine. The coarse grid comes first (a picture in a
//! second), then the fine grid; each grid's lines go out in the order of
//! [`line_phases`], each with its continuation hints: [`line_hints`] from
//! the lines already done, and for the fine grid the fixed points of the
//! nearest coarse cell. A worker answers a [`LineRequest`] with
//! [`crate::model::studies::scan::scan_line`]'s cells for it.

use super::pool::{Outcome, Progress, Scheduler};
use crate::model::studies::scan::{
    line_hints, line_phases, Axis, Cell, Guess, ScanError, ScanGrid,
};

/// Which of the slice's two grids.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Resolution {
    /// The coarse grid, scanned first.
    Coarse,
    /// The fine grid.
    Fine,
}

/// One line (fixed k, α0 varying) of one grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineJob {
    /// The grid.
    pub resolution: Resolution,
    /// The line's index in its grid.
    pub line: usize,
}

/// The extent of a slice: α0 and k with the fine grid's steps, and the
/// coarse grid's steps over the same extent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SliceAxes {
    /// α0 (deg), fine step.
    pub alpha: Axis,
    /// k (N/m), fine step.
    pub k: Axis,
    /// α0 step of the coarse grid (deg).
    pub coarse_alpha_step: f64,
    /// k step of the coarse grid (N/m).
    pub coarse_k_step: f64,
}

impl SliceAxes {
    /// The grid of `resolution` at Es = `energy` (J).
    pub fn grid(&self, resolution: Resolution, energy: f64) -> Result<ScanGrid, ScanError> {
        let (alpha, k) = match resolution {
            Resolution::Fine => (self.alpha, self.k),
            Resolution::Coarse => (
                Axis {
                    step: self.coarse_alpha_step,
                    ..self.alpha
                },
                Axis {
                    step: self.coarse_k_step,
                    ..self.k
                },
            ),
        };
        ScanGrid::new(alpha, k, Axis::single(energy))
    }
}

/// The cells of one grid as its lines arrive.
#[derive(Clone, Debug, PartialEq)]
pub struct Layer {
    grid: ScanGrid,
    lines: Vec<Option<Vec<Cell>>>,
    done: usize,
}

impl Layer {
    /// Nothing computed yet.
    pub fn new(grid: ScanGrid) -> Layer {
        Layer {
            lines: vec![None; grid.lines()],
            grid,
            done: 0,
        }
    }

    /// The grid.
    pub fn grid(&self) -> &ScanGrid {
        &self.grid
    }

    /// Every line's cells, if computed (index: the line).
    pub fn lines(&self) -> &[Option<Vec<Cell>>] {
        &self.lines
    }

    /// The cells of line `line`, if computed.
    pub fn line(&self, line: usize) -> Option<&[Cell]> {
        self.lines.get(line)?.as_deref()
    }

    /// Lines computed.
    pub fn done(&self) -> usize {
        self.done
    }

    /// Every line computed.
    pub fn is_complete(&self) -> bool {
        self.done == self.lines.len()
    }

    /// Every computed cell.
    pub fn cells(&self) -> impl Iterator<Item = &Cell> {
        self.lines.iter().flatten().flatten()
    }

    /// The (α0 index, k index) of the cell nearest (α0, k), if inside the
    /// grid by at most half a cell.
    pub fn index_at(&self, alpha: f64, k: f64) -> Option<(usize, usize)> {
        let nearest = |axis: Axis, v: f64| {
            let i = ((v - axis.from) / axis.step).round();
            (i >= 0.0 && (i as usize) < axis.len()).then_some(i as usize)
        };
        Some((
            nearest(self.grid.alpha(), alpha)?,
            nearest(self.grid.k(), k)?,
        ))
    }

    /// The computed cell nearest (α0, k).
    pub fn cell_at(&self, alpha: f64, k: f64) -> Option<&Cell> {
        let (ia, ik) = self.index_at(alpha, k)?;
        self.line(ik)?.get(ia)
    }

    fn store(&mut self, line: usize, cells: Vec<Cell>) {
        if let Some(slot @ None) = self.lines.get_mut(line) {
            *slot = Some(cells);
            self.done += 1;
        }
    }
}

/// What to post to a worker: the cells of `line` of `grid`, with `hints`;
/// the reply carries `id` back.
#[derive(Clone, Debug, PartialEq)]
pub struct LineRequest {
    /// The worker's index.
    pub worker: usize,
    /// The hand-out's id.
    pub id: u32,
    /// The grid.
    pub grid: ScanGrid,
    /// The line.
    pub line: usize,
    /// Continuation hints, one per cell of the line.
    pub hints: Vec<Guess>,
}

/// The scan of a slice by a pool of workers; see the module documentation.
#[derive(Clone, Debug)]
pub struct SliceScan {
    axes: SliceAxes,
    scheduler: Scheduler<LineJob>,
    /// Coarse and fine layer of the current Es.
    layers: Option<[Layer; 2]>,
    energy: Option<f64>,
}

impl SliceScan {
    /// A scan of slices of `axes` by `workers` workers (all loading), not started.
    pub fn new(axes: SliceAxes, workers: usize) -> SliceScan {
        SliceScan {
            axes,
            scheduler: Scheduler::new(workers),
            layers: None,
            energy: None,
        }
    }

    /// The slice's extent.
    pub fn axes(&self) -> &SliceAxes {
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
        let grids = self.axes.grid(Resolution::Coarse, energy).and_then(|c| {
            let f = self.axes.grid(Resolution::Fine, energy)?;
            Ok([c, f])
        });
        let (layers, plan) = match grids {
            Ok([coarse, fine]) => {
                let mut plan = Vec::new();
                for (resolution, grid) in [(Resolution::Coarse, coarse), (Resolution::Fine, fine)] {
                    for phase in line_phases(&grid) {
                        plan.extend(phase.into_iter().map(|line| LineJob { resolution, line }));
                    }
                }
                (Some([Layer::new(coarse), Layer::new(fine)]), plan)
            }
            Err(e) => {
                self.layers = None;
                self.scheduler.restart([]);
                return Err(e);
            }
        };
        self.layers = layers;
        self.scheduler.restart(plan);
        Ok(())
    }

    /// Worker `worker` has loaded.
    pub fn ready(&mut self, worker: usize) {
        self.scheduler.ready(worker);
    }

    /// Worker `worker` failed: its line goes to another worker. False if
    /// it had failed already.
    pub fn fail(&mut self, worker: usize) -> bool {
        self.scheduler.fail(worker)
    }

    /// The lines to post now, one to each idle worker.
    pub fn requests(&mut self) -> Vec<LineRequest> {
        let assignments = self.scheduler.assign();
        let Some(layers) = &self.layers else {
            return Vec::new();
        };
        assignments
            .into_iter()
            .map(|a| {
                let LineJob { resolution, line } = a.ticket.job;
                LineRequest {
                    worker: a.worker,
                    id: a.ticket.id,
                    grid: *layers[resolution as usize].grid(),
                    line,
                    hints: hints(layers, resolution, line),
                }
            })
            .collect()
    }

    /// Worker `worker` answered request `id` with the cells of `line`:
    /// the line it was computing, if the result counts (stored now).
    pub fn on_line(
        &mut self,
        worker: usize,
        id: u32,
        line: usize,
        cells: Vec<Cell>,
    ) -> Option<LineJob> {
        let Outcome::Accepted(job) = self.scheduler.finish(worker, id) else {
            return None;
        };
        if job.line != line {
            // Not the line asked for (never from a real worker): ask again.
            self.scheduler.push(job);
            return None;
        }
        self.layers.as_mut()?[job.resolution as usize].store(line, cells);
        Some(job)
    }

    /// The layer of `resolution` of the current scan.
    pub fn layer(&self, resolution: Resolution) -> Option<&Layer> {
        self.layers.as_ref().map(|l| &l[resolution as usize])
    }

    /// The cell at (α0, k): fine if computed, else coarse.
    pub fn cell_at(&self, alpha: f64, k: f64) -> Option<&Cell> {
        let [coarse, fine] = self.layers.as_ref()?;
        fine.cell_at(alpha, k).or_else(|| coarse.cell_at(alpha, k))
    }

    /// The current scan's progress, in lines of both grids.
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

/// Hints for `line` of the layer of `resolution`: from the lines next to it
/// in k, and for a fine line also from the nearest coarse cell of each α0.
fn hints(layers: &[Layer; 2], resolution: Resolution, line: usize) -> Vec<Guess> {
    let [coarse, fine] = layers;
    let layer = &layers[resolution as usize];
    let mut hints = line_hints(layer.grid(), line, layer.lines());
    if resolution == Resolution::Fine {
        let k = fine.grid().k().value(line % fine.grid().k().len());
        for (i, h) in hints.iter_mut().enumerate() {
            if let Some(cell) = coarse.cell_at(fine.grid().alpha().value(i), k) {
                h.add(cell);
            }
        }
    }
    hints
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::studies::scan::{CellClass, CellSource};

    /// α0 60–62° by 0.5 (5 cells a line), k 5000–6000 N/m by 250 (5 lines);
    /// coarse: 3 × 3.
    const AXES: SliceAxes = SliceAxes {
        alpha: Axis {
            from: 60.0,
            to: 62.0,
            step: 0.5,
        },
        k: Axis {
            from: 5000.0,
            to: 6000.0,
            step: 250.0,
        },
        coarse_alpha_step: 1.0,
        coarse_k_step: 500.0,
    };

    /// A walking cell at (α0, k) with fixed point (0, y).
    fn walking(alpha: f64, k: f64, y: f64) -> Cell {
        Cell {
            alpha_deg: alpha,
            k,
            energy: 816.0,
            class: CellClass::Walking {
                peaks: 2,
                symmetric: true,
            },
            peaks: Some(2),
            symmetric: Some(true),
            stable: true,
            dx: Some(0.0),
            y: Some(y),
            max_abs_eigenvalue: Some(0.9),
            speed: Some(1.0),
            vertical_excursion: None,
            found_by: CellSource::Search,
            running_y: None,
        }
    }

    /// The cells a worker would return for `r`: walking, y* = 0.5 + line/64.
    fn answer(r: &LineRequest) -> Vec<Cell> {
        let k = r.grid.k().value(r.line);
        r.grid
            .alpha()
            .values()
            .into_iter()
            .map(|a| walking(a, k, y_of(r.line)))
            .collect()
    }

    fn y_of(line: usize) -> f64 {
        0.5 + line as f64 / 64.0
    }

    /// A scan of the slice at 816 J with `workers` workers, all ready.
    fn started(workers: usize) -> SliceScan {
        let mut s = SliceScan::new(AXES, workers);
        s.start(816.0).unwrap();
        for w in 0..workers {
            s.ready(w);
        }
        s
    }

    /// The requests' labels.
    fn labels(rs: &[LineRequest]) -> Vec<String> {
        rs.iter().map(label).collect()
    }

    fn label(r: &LineRequest) -> String {
        let res = if r.grid.alpha().step == 1.0 { "C" } else { "F" };
        format!("{res}{}", r.line)
    }

    #[test]
    fn coarse_lines_first_then_fine_in_phase_order() {
        let mut s = SliceScan::new(AXES, 1);
        s.start(816.0).unwrap();
        assert!(s.requests().is_empty(), "no worker ready yet");
        s.ready(0);
        let mut order = Vec::new();
        loop {
            let rs = s.requests();
            let [r] = rs.as_slice() else {
                assert!(rs.is_empty(), "one worker, one request");
                break;
            };
            order.push(label(r));
            assert_eq!(r.hints.len(), r.grid.alpha().len());
            assert!(s.on_line(0, r.id, r.line, answer(r)).is_some());
        }
        assert_eq!(order, ["C0", "C2", "C1", "F0", "F2", "F4", "F1", "F3"]);
        let (c, f) = (
            s.layer(Resolution::Coarse).unwrap(),
            s.layer(Resolution::Fine).unwrap(),
        );
        assert!(c.is_complete() && f.is_complete());
        assert_eq!((c.done(), f.done()), (3, 5));
        let p = s.progress();
        assert_eq!((p.done, p.total, p.queued, p.in_flight), (8, 8, 0, 0));
        // The fine cell wins where both exist; every cell of the slice is found.
        assert_eq!(s.cell_at(60.5, 5250.0).unwrap().y, Some(y_of(1)));
        assert_eq!(s.cell_at(61.0, 6000.0).unwrap().y, Some(y_of(4)));
        assert!(s.cell_at(63.0, 5000.0).is_none());
        assert!(s.cell_at(60.0, 4000.0).is_none());
    }

    #[test]
    fn fine_lines_continue_from_their_neighbours_and_the_nearest_coarse_cell() {
        let mut s = started(2);
        // Run until the request for fine line 1 (k = 5250) goes out.
        let mut f1 = None;
        while f1.is_none() {
            for r in s.requests() {
                if label(&r) == "F1" {
                    f1 = Some(r);
                } else {
                    s.on_line(r.worker, r.id, r.line, answer(&r));
                }
            }
        }
        let r = f1.unwrap();
        // Fine lines 0 and 2 were done before (phase order), and the coarse
        // line nearest k = 5250 is line 1 (5500 N/m; halves round up).
        let h = &r.hints[1];
        let mut ys: Vec<f64> = h.walking.iter().map(|w| w[1]).collect();
        ys.sort_by(f64::total_cmp);
        assert_eq!(ys, [y_of(0), y_of(1), y_of(2)], "{h:?}");
        // Coarse lines have no coarser layer: only their own neighbours.
        let mut s = started(1);
        let r = s.requests().remove(0);
        assert!(r.hints.iter().all(Guess::is_empty));
    }

    #[test]
    fn a_new_energy_drops_the_old_scans_results() {
        let mut s = started(2);
        let old = s.requests();
        assert_eq!(old.len(), 2);
        s.start(800.0).unwrap();
        assert_eq!(s.energy(), Some(800.0));
        assert!(s.requests().is_empty(), "both still compute the old lines");
        for r in &old {
            assert_eq!(s.on_line(r.worker, r.id, r.line, answer(r)), None);
        }
        let c = s.layer(Resolution::Coarse).unwrap();
        assert_eq!(c.done(), 0, "nothing of 816 J is stored for 800 J");
        // The workers go on with the new scan from its first line.
        let new = s.requests();
        assert_eq!(labels(&new), ["C0", "C2"]);
        assert_eq!(new[0].grid.energy().from, 800.0);
    }

    #[test]
    fn a_failed_workers_line_is_computed_by_another() {
        let mut s = started(2);
        let rs = s.requests();
        assert_eq!(labels(&rs), ["C0", "C2"]);
        assert!(s.fail(1));
        assert!(!s.fail(1));
        assert_eq!(s.alive(), 1);
        assert!(s.on_line(0, rs[0].id, 0, answer(&rs[0])).is_some());
        let next = s.requests();
        assert_eq!(next.len(), 1);
        assert_eq!((next[0].worker, label(&next[0])), (0, "C2".to_string()));
        // A reply for another line than the one asked for is not stored,
        // and the line is asked for again.
        assert_eq!(s.on_line(0, next[0].id, 1, answer(&next[0])), None);
        let again = s.requests();
        assert_eq!(label(&again[0]), "C1");
        s.on_line(0, again[0].id, again[0].line, answer(&again[0]));
        let last = s.requests();
        assert_eq!(label(&last[0]), "F0", "C2 is requeued after the queue");
    }

    #[test]
    fn an_invalid_slice_has_nothing_to_compute() {
        let mut s = SliceScan::new(AXES, 1);
        s.ready(0);
        assert!(s.start(1e9).is_err());
        assert!(s.requests().is_empty() && s.layer(Resolution::Fine).is_none());
        assert!(s.cell_at(60.0, 5000.0).is_none());
    }
}
