//! The regions between the curves: whether a curve separates two points
//! of the (α0, k) plane ([`Separators::crosses`]), and the class of every
//! fine cell from the known cells not separated from it ([`label`]).
//!
//! Distances are in continuation units (1°, 1 kN/m:
//! `studies::continuation::scale`), as the curves are traced.

use crate::model::studies::continuation::{Curve, PLANE_K_UNIT};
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
    (alpha, k / PLANE_K_UNIT)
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

impl Polyline {
    /// The polyline through `points` (continuation units), with its box.
    fn of(points: Vec<P>) -> Polyline {
        let lo = points.iter().fold((f64::INFINITY, f64::INFINITY), |m, p| {
            (m.0.min(p.0), m.1.min(p.1))
        });
        let hi = points
            .iter()
            .fold((f64::NEG_INFINITY, f64::NEG_INFINITY), |m, p| {
                (m.0.max(p.0), m.1.max(p.1))
            });
        Polyline { points, lo, hi }
    }
}

impl Separators {
    /// The separators of `curves`.
    pub fn new(curves: &[Curve]) -> Separators {
        let lines = curves
            .iter()
            .filter(|c| !c.points.is_empty())
            .map(|c| Polyline::of(c.points.iter().map(|p| unit(p.alpha_deg, p.k)).collect()))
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

/// The offsets (dx, dy) of the cells within [`REACH`] each way, nearest
/// first: by squared distance, then dx, then dy, which among cells at one
/// distance is the order of their indices (α0's, then k's) whatever the
/// cell they are taken from.
fn offsets() -> Vec<(usize, isize, isize)> {
    let r = REACH as isize;
    let mut out: Vec<(usize, isize, isize)> = (-r..=r)
        .flat_map(|dx| (-r..=r).map(move |dy| ((dx * dx + dy * dy) as usize, dx, dy)))
        .collect();
    out.sort_unstable();
    out
}

/// The class of every fine cell of `grid` (index `k index · α0 count + α0
/// index`): a known cell's own (`known[i]`), else that of the nearest
/// known cell within [`REACH`] that no curve separates from it (in grid
/// steps: the nearest in cells; of several as near, the one of lowest α0
/// index, then k index), else, in doubt, that of the nearest known cell
/// within reach. The known cells are visited nearest first and the search
/// stops at the first one not separated.
pub fn label(grid: &ScanGrid, known: &[Option<CellClass>], seps: &Separators) -> Labels {
    let (w, h) = (grid.alpha().len(), grid.k().len());
    // The axes' values once (each is rounded through its decimal text).
    let (alphas, ks) = (grid.alpha().values(), grid.k().values());
    let at = |x: usize, y: usize| (alphas[x], ks[y]);
    let offsets = offsets();
    let mut out = vec![None; w * h];
    let mut doubt = vec![false; w * h];
    for y in 0..h {
        for x in 0..w {
            let i = y * w + x;
            if known[i].is_some() {
                out[i] = known[i];
                continue;
            }
            let (mut nearest, mut free) = (None, None);
            for &(_, dx, dy) in &offsets {
                let (Some(a), Some(b)) = (x.checked_add_signed(dx), y.checked_add_signed(dy))
                else {
                    continue;
                };
                if a >= w || b >= h {
                    continue;
                }
                let Some(c) = known[b * w + a] else {
                    continue;
                };
                nearest.get_or_insert(c);
                if !seps.crosses(at(x, y), at(a, b)) {
                    free = Some(c);
                    break;
                }
            }
            doubt[i] = free.is_none();
            out[i] = free.or(nearest);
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

    /// The rule of [`label`] written out directly (its test's oracle): every
    /// known cell within reach gathered and sorted, then the first free one.
    /// The class of every fine cell of `grid` (index `k index · α0 count + α0
    /// index`): a known cell's own (`known[i]`), else that of the nearest
    /// known cell within [`REACH`] that no curve separates from it (in grid
    /// steps: the nearest in cells), else, in doubt, that of the nearest known
    /// cell within reach.
    fn label_by_sorting(grid: &ScanGrid, known: &[Option<CellClass>], seps: &Separators) -> Labels {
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

    /// A generator of pseudo-random numbers in [0, 1) (a linear
    /// congruential one: the test needs no crate).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn the_nearest_first_labels_equal_the_sorted_rule_on_random_pictures() {
        use crate::model::plant::params::ParamName;
        use crate::model::studies::scan::Axis;
        let grid = ScanGrid::new(
            Axis::parse(ParamName::Alpha0, "60:80:0.25").unwrap(),
            Axis::parse(ParamName::Stiffness, "5000:30000:250").unwrap(),
            Axis::single(816.0),
        )
        .unwrap();
        let (w, h) = (grid.alpha().len(), grid.k().len());
        let classes = [
            CellClass::None,
            CellClass::Running,
            CellClass::Walking {
                peaks: 1,
                symmetric: true,
            },
            CellClass::Walking {
                peaks: 2,
                symmetric: false,
            },
        ];
        let mut rng = Lcg(7);
        let mut doubts = 0;
        // (share of cells known, curves): a coarse lattice and sparse
        // random cells, without curves and with many.
        for (share, curves) in [(0.0, 0), (0.02, 0), (0.02, 3), (0.1, 6), (0.3, 12)] {
            let mut known: Vec<Option<CellClass>> = (0..w * h)
                .map(|_| (rng.next() < share).then(|| classes[(rng.next() * 4.0) as usize]))
                .collect();
            if share == 0.0 {
                // The map's own start: every 8th α0 and every 10th k.
                for y in (0..h).step_by(10) {
                    for x in (0..w).step_by(8) {
                        known[y * w + x] = Some(classes[(x / 8 + y / 10) % 4]);
                    }
                }
            }
            let lines = (0..curves)
                .map(|_| {
                    let mut p = (60.0 + 20.0 * rng.next(), 5000.0 + 25000.0 * rng.next());
                    let points = (0..40)
                        .map(|_| {
                            p = (
                                p.0 + 1.0 * (rng.next() - 0.5),
                                p.1 + 1500.0 * (rng.next() - 0.5),
                            );
                            unit(p.0, p.1)
                        })
                        .collect::<Vec<P>>();
                    Polyline::of(points)
                })
                .collect();
            let seps = Separators { lines };
            let fast = label(&grid, &known, &seps);
            let slow = label_by_sorting(&grid, &known, &seps);
            assert_eq!(fast, slow, "{share} of the cells known, {curves} curves");
            doubts += fast.doubt.iter().filter(|&&d| d).count();
            assert!(fast.classes.iter().any(|c| c.is_some()));
        }
        // The curves left some cells in doubt: the fallback was compared too.
        assert!(doubts > 0, "no cell in doubt");
    }
}
