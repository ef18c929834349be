//! The regions between the curves: whether a curve separates two points
//! of the (α0, k) plane ([`Separators::crosses`]), and the class of every
//! fine cell from the known cells not separated from it ([`label`]).
//!
//! Distances are in continuation units (1°, 1 kN/m:
//! `studies::continuation::scale`), as the curves are traced.

use crate::model::maps::param::Param;
use crate::model::studies::continuation::{scale, Curve};
use crate::model::studies::scan::{CellClass, ScanGrid};

type P = (f64, f64);

/// One curve's polyline in continuation units, with its bounding box.
#[derive(Clone, Debug, PartialEq)]
struct Polyline {
    points: Vec<P>,
    lo: P,
    hi: P,
}

/// The curves as separators of the plane.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Separators {
    lines: Vec<Polyline>,
}

fn unit(alpha: f64, k: f64) -> P {
    (alpha / scale(Param::Alpha0), k / scale(Param::Stiffness))
}

/// The signed area of the triangle (a, b, c), twice.
fn orient(a: P, b: P, c: P) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// Whether the segments a–b and c–d cross (touching counts).
fn segments_cross(a: P, b: P, c: P, d: P) -> bool {
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    o1 * o2 <= 0.0 && o3 * o4 <= 0.0 && (o1 != 0.0 || o2 != 0.0 || o3 != 0.0 || o4 != 0.0)
}

impl Separators {
    /// The separators of `curves`.
    pub fn new(curves: &[Curve]) -> Separators {
        let lines = curves
            .iter()
            .filter(|c| !c.points.is_empty())
            .map(|c| {
                let points: Vec<P> = c.points.iter().map(|p| unit(p.alpha_deg, p.k)).collect();
                let lo = points.iter().fold((f64::INFINITY, f64::INFINITY), |m, p| {
                    (m.0.min(p.0), m.1.min(p.1))
                });
                let hi = points
                    .iter()
                    .fold((f64::NEG_INFINITY, f64::NEG_INFINITY), |m, p| {
                        (m.0.max(p.0), m.1.max(p.1))
                    });
                Polyline { points, lo, hi }
            })
            .collect();
        Separators { lines }
    }

    /// Which curve (index into the curves given) crosses the segment from
    /// (α0, k) `a` to `b`, the first one found.
    pub fn crossing(&self, a: (f64, f64), b: (f64, f64)) -> Option<usize> {
        let (a, b) = (unit(a.0, a.1), unit(b.0, b.1));
        let (lo, hi) = ((a.0.min(b.0), a.1.min(b.1)), (a.0.max(b.0), a.1.max(b.1)));
        self.lines.iter().position(|l| {
            l.lo.0 <= hi.0
                && l.hi.0 >= lo.0
                && l.lo.1 <= hi.1
                && l.hi.1 >= lo.1
                && l.points
                    .windows(2)
                    .any(|w| segments_cross(a, b, w[0], w[1]))
        })
    }

    /// Whether a curve crosses the segment from (α0, k) `a` to `b`.
    pub fn crosses(&self, a: (f64, f64), b: (f64, f64)) -> bool {
        self.crossing(a, b).is_some()
    }
}

/// Known cells are looked for this many fine cells around a cell, each way.
pub const REACH: usize = 12;

/// The picture of a grid: every fine cell's class, and whether it is in
/// doubt.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Labels {
    /// The class (None where no cell within [`REACH`] is known).
    pub classes: Vec<Option<CellClass>>,
    /// Every known cell within reach is separated from this one by a curve
    /// (its class is that of the nearest, in doubt).
    pub doubt: Vec<bool>,
}

/// The class of every fine cell of `grid` (index `k index · α0 count + α0
/// index`): a known cell's own (`known[i]`), else that of the nearest
/// known cell within [`REACH`] that no curve separates from it (in grid
/// steps: the nearest in cells), else, in doubt, that of the nearest known
/// cell within reach.
pub fn label(grid: &ScanGrid, known: &[Option<CellClass>], seps: &Separators) -> Labels {
    let (w, h) = (grid.alpha().len(), grid.k().len());
    let at = |x: usize, y: usize| (grid.alpha().value(x), grid.k().value(y));
    let mut out = vec![None; w * h];
    let mut doubt = vec![false; w * h];
    let mut near: Vec<(usize, usize, usize)> = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let i = y * w + x;
            if known[i].is_some() {
                out[i] = known[i];
                continue;
            }
            near.clear();
            for b in y.saturating_sub(REACH)..(y + REACH + 1).min(h) {
                for a in x.saturating_sub(REACH)..(x + REACH + 1).min(w) {
                    if known[b * w + a].is_some() {
                        let d = (a.abs_diff(x)).pow(2) + (b.abs_diff(y)).pow(2);
                        near.push((d, a, b));
                    }
                }
            }
            near.sort_unstable();
            let free = near
                .iter()
                .find(|&&(_, a, b)| !seps.crosses(at(x, y), at(a, b)));
            doubt[i] = free.is_none();
            out[i] = free
                .or(near.first())
                .and_then(|&(_, a, b)| known[b * w + a]);
        }
    }
    Labels {
        classes: out,
        doubt,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_cross_when_their_ends_lie_on_both_sides() {
        let cases = [
            ((0.0, 0.0), (1.0, 1.0), (0.0, 1.0), (1.0, 0.0), true),
            ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0), false),
            ((0.0, 0.0), (1.0, 0.0), (2.0, -1.0), (2.0, 1.0), false),
            ((0.0, 0.0), (2.0, 0.0), (1.0, 0.0), (1.0, 3.0), true),
        ];
        for (a, b, c, d, want) in cases {
            assert_eq!(
                segments_cross(a, b, c, d),
                want,
                "{a:?}-{b:?} / {c:?}-{d:?}"
            );
            assert_eq!(segments_cross(c, d, a, b), want, "symmetric");
        }
    }
}
