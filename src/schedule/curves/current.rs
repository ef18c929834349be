//! [`Current`]: the map at one Es as it fills — each phase's items handed
//! out and answered, the coarse cells, the segments' seeds, the curves, the
//! fine cells and the picture — and which fine cells it asks for where the
//! curves do not explain the cells known, or a region's class is in doubt.

use super::phase::{Phase, MAX_FINE_ROUNDS};
use super::regions::{label, Separators};
use super::work::{MapAnswer, MapCoarse, MapWork, TraceJob};
use crate::model::studies::continuation::{
    first_of_each, join_seed, merge, segment_jobs, uncovered, BoundariesConfig, CellJob, Change,
    CoarseCell, Curve, CurveHalf, SegmentJob, Way, MAX_ROUNDS,
};
use crate::model::studies::scan::{Axis, Cell, CellClass, Guess, ScanGrid};
use std::collections::VecDeque;

/// The map at one Es.
#[derive(Clone, Debug)]
pub(super) struct Current {
    pub(super) grid: ScanGrid,
    pub(super) cfg: BoundariesConfig,
    pub(super) phase: Phase,
    /// Items of the phase not handed out yet.
    pub(super) todo: VecDeque<usize>,
    /// Items of the phase handed out and not answered.
    pub(super) outstanding: usize,
    /// Each batch: its phase and items.
    pub(super) batches: Vec<(Phase, Vec<usize>)>,
    pub(super) coarse_jobs: Vec<CellJob>,
    pub(super) coarse: Vec<Option<MapCoarse>>,
    pub(super) segment_jobs: Vec<SegmentJob>,
    pub(super) segments: Vec<Option<Vec<Change>>>,
    pub(super) seeds: Vec<Change>,
    /// Seeds traced so far, in order, and their curves.
    pub(super) tried: Vec<Change>,
    pub(super) traced: Vec<Option<Option<Curve>>>,
    /// The halves of their curves, two per seed (item `2 i` the forward
    /// half of seed `i`, `2 i + 1` its backward half: a trace's items).
    pub(super) halves: Vec<Option<Option<CurveHalf>>>,
    /// Merged, once the traces are done.
    pub(super) curves: Vec<Curve>,
    pub(super) cells: Vec<Option<Cell>>,
    /// Fine cells asked for.
    pub(super) asked: Vec<bool>,
    pub(super) image: Vec<Option<CellClass>>,
    /// The labelled cells in doubt.
    pub(super) doubt: Vec<bool>,
}

impl Current {
    pub(super) fn fine_index(&self, alpha: f64, k: f64) -> Option<usize> {
        self.index_at(alpha, k)
    }

    pub(super) fn index_at(&self, alpha: f64, k: f64) -> Option<usize> {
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
    pub(super) fn work(&self, (phase, items): &(Phase, Vec<usize>)) -> MapWork {
        match phase {
            Phase::Coarse => MapWork::Coarse(items.iter().map(|&i| self.coarse_jobs[i]).collect()),
            Phase::Segments => {
                MapWork::Segments(items.iter().map(|&i| self.segment_jobs[i]).collect())
            }
            Phase::Traces { .. } => MapWork::Traces(
                items
                    .iter()
                    .map(|&h| TraceJob {
                        seed: self.tried[h / 2].clone(),
                        way: Way::BOTH[h % 2],
                    })
                    .collect(),
            ),
            Phase::Fine { .. } | Phase::Done => MapWork::Cells {
                cells: items.clone(),
                hints: items.iter().map(|&i| self.hints(i)).collect(),
            },
        }
    }

    /// Stores the answer to batch `b`; false if it does not fit the batch.
    pub(super) fn store(&mut self, b: usize, answer: MapAnswer) -> bool {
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
                for (h, half) in items.into_iter().zip(v) {
                    self.halves[h] = Some(half);
                    // Both halves back: the seed's curve, as `trace_seed`
                    // makes it.
                    let i = h / 2;
                    if let (Some(f), Some(b)) = (&self.halves[2 * i], &self.halves[2 * i + 1]) {
                        let c = join_seed(&self.tried[i], &self.cfg, f.clone(), b.clone());
                        self.traced[i] = Some(c);
                    }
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
    pub(super) fn advance(&mut self) {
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
    pub(super) fn round(&mut self, round: usize) -> Phase {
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
        self.halves.resize(2 * self.tried.len(), None);
        self.todo = (2 * from..2 * self.tried.len()).collect();
        Phase::Traces { round }
    }

    /// Relabels the picture with the curves, and the fine cells of round
    /// `round`; complete when none is left (or after [`MAX_FINE_ROUNDS`]).
    pub(super) fn fine_round(&mut self, round: usize) -> Phase {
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
    pub(super) fn relabel(&mut self, seps: &Separators) {
        let known: Vec<Option<CellClass>> = self.cells.iter().map(|c| c.map(|c| c.class)).collect();
        let labels = label(&self.grid, &known, seps);
        self.image = labels.classes;
        self.doubt = labels.doubt;
    }

    /// Hints for fine cell `i`: the stable fixed points of the coarse
    /// cells of its block's corners.
    pub(super) fn hints(&self, i: usize) -> Guess {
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

/// The walking part of a class (as the boundaries' search sees a cell).
fn walking_part(c: CellClass) -> CellClass {
    match c {
        CellClass::WalkingAndRunning { peaks, symmetric } => {
            CellClass::Walking { peaks, symmetric }
        }
        CellClass::Running => CellClass::None,
        other => other,
    }
}

impl Current {
    /// The lattice of the coarse cells in fine indices, along one axis of
    /// `len` fine cells: every `stride`-th, and the last (the window's far
    /// edge, which the coarse grid may not reach).
    pub(super) fn lattice(len: usize, stride: usize) -> Vec<usize> {
        let mut v: Vec<usize> = (0..len).step_by(stride.max(1)).collect();
        if v.last() != Some(&(len - 1)) {
            v.push(len - 1);
        }
        v
    }

    /// The fine cells of the next fine round, not asked before: the
    /// lattice's cells at the window's far edges; the cells on the segment
    /// between two neighbouring lattice cells of different classes that no
    /// curve crosses, or next to a coarse cell whose class is in doubt (the
    /// boundaries' search and the scan's disagree); and cells whose region
    /// is in doubt ([`regions::Labels::doubt`]), at most one in 5 × 5.
    pub(super) fn fine_cells(&self, seps: &Separators) -> Vec<usize> {
        let (w, h) = (self.grid.alpha().len(), self.grid.k().len());
        let (sx, sy) = self.cfg.stride;
        let (xs, ys) = (Self::lattice(w, sx), Self::lattice(h, sy));
        let mut out: Vec<usize> = Vec::new();
        let want = |i: usize, out: &mut Vec<usize>| {
            if self.cells[i].is_none() && !self.asked[i] && !out.contains(&i) {
                out.push(i);
            }
        };
        let (alphas, ks) = (self.grid.alpha().values(), self.grid.k().values());
        let point = |i: usize| (alphas[i % w], ks[i / w]);
        let doubtful = |i: usize| {
            self.coarse.iter().flatten().any(|c| {
                self.index_at(c.cell.job.alpha_deg, c.cell.job.k) == Some(i)
                    && walking_part(c.scan.class) != c.cell.class
            })
        };
        for (yi, &y) in ys.iter().enumerate() {
            for (xi, &x) in xs.iter().enumerate() {
                let a = y * w + x;
                want(a, &mut out);
                let next = [
                    xs.get(xi + 1).map(|&x2| y * w + x2),
                    ys.get(yi + 1).map(|&y2| y2 * w + x),
                ];
                for b in next.into_iter().flatten() {
                    let (Some(ca), Some(cb)) = (&self.cells[a], &self.cells[b]) else {
                        continue;
                    };
                    let differ = ca.class != cb.class && !seps.crosses(point(a), point(b));
                    if differ || doubtful(a) || doubtful(b) {
                        let (xa, ya, xb, yb) = (a % w, a / w, b % w, b / w);
                        let steps = xa.abs_diff(xb).max(ya.abs_diff(yb));
                        for s in 1..steps {
                            let xm = xa + (xb - xa) * s / steps;
                            let ym = ya + (yb - ya) * s / steps;
                            want(ym * w + xm, &mut out);
                        }
                    }
                }
            }
        }
        let mut picked: Vec<usize> = Vec::new();
        for i in (0..w * h).filter(|&i| self.doubt[i]) {
            let far = picked
                .iter()
                .all(|&j| (i % w).abs_diff(j % w) > 2 || (i / w).abs_diff(j / w) > 2);
            if far {
                picked.push(i);
                want(i, &mut out);
            }
        }
        out
    }
}
