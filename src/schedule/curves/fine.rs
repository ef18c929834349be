//! Which fine cells the map computes ([`Current::fine_cells`]): where the
//! curves do not explain the cells known, or a region's class is in doubt.

use super::regions::Separators;
use super::Current;
use crate::model::studies::scan::CellClass;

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
    fn lattice(len: usize, stride: usize) -> Vec<usize> {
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
        let point = |i: usize| (self.grid.alpha().value(i % w), self.grid.k().value(i / w));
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
