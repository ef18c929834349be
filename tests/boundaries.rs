//! The boundary curves of `model::studies::continuation::boundaries`
//! against the grid scan of `model::studies::scan` (figure 4b): for the
//! 816 J and 780 J slices (81 × 101 cells), every pair of neighbouring
//! cells whose class or stability differs has a curve between them, and no
//! curve lies between two alike cells, except pairs that the test names and
//! explains, each explanation checked by an independent computation
//! (continuation between the two cells, or the cells' own fixed points).
//! And the cells at 816 J where the default scan finds stable walking that
//! the paper's 50-seed iteration misses lie on the stable side of a curve,
//! next to it. (Native only: the scans run on rayon's pool.)

#![cfg(not(target_arch = "wasm32"))]

mod common;

use bslip::model::maps::fixed_points::find_walking;
use bslip::model::maps::fixed_points::{polish_walking, FixedPoint, SearchConfig};
use bslip::model::maps::gait::{Gait, GaitChoice};
use bslip::model::maps::param::Param;
use bslip::model::maps::return_map::walking_map;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::Params;
use bslip::model::studies::continuation::{
    coarse_cell, coarse_jobs, first_of_each, is_seed, join_seed, merge, segment_jobs, trace_seed,
    trace_seed_half, trace_segment, uncovered, BoundariesConfig, BranchStop, Change, Continuation,
    ContinuationConfig, Curve, Period, Start, Way, Window, MAX_ROUNDS,
};
use bslip::model::studies::scan::{
    line_hints, line_phases, refine_grid, scan_line, Axis, Cell, ScanGrid, ScanSettings,
};
use rayon::prelude::*;
use std::collections::BTreeMap;

/// The grid scan of a slice, each phase's lines in parallel (as the CLI).
fn scan(alpha: Axis, k: Axis, energy: f64) -> (ScanGrid, Vec<Cell>) {
    let grid = ScanGrid::new(alpha, k, Axis::single(energy)).unwrap();
    let settings = ScanSettings::new(GaitChoice::Walking);
    let mut lines: Vec<Option<Vec<Cell>>> = vec![None; grid.lines()];
    for phase in line_phases(&grid) {
        let done: Vec<(usize, Vec<Cell>)> = phase
            .into_par_iter()
            .map(|l| {
                (
                    l,
                    scan_line(&grid.line(l), &line_hints(&grid, l, &lines), &settings),
                )
            })
            .collect();
        for (l, c) in done {
            lines[l] = Some(c);
        }
    }
    let mut cells: Vec<Cell> = lines.into_iter().flatten().flatten().collect();
    refine_grid(&grid, &mut cells, &settings);
    (grid, cells)
}

/// The boundaries, each phase's jobs in parallel (as the CLI). Every seed's
/// curve is also traced as two halves, each alone, and joined, as the
/// page's workers and the CLI trace them (`trace_seed_half`, `join_seed`):
/// the same curve to the bit, or the test fails naming the seed.
fn boundaries(cfg: &BoundariesConfig) -> Vec<Curve> {
    let cells: Vec<_> = coarse_jobs(cfg)
        .unwrap()
        .par_iter()
        .map(|j| coarse_cell(j, cfg))
        .collect();
    let seeds: Vec<Change> = segment_jobs(&cells, cfg)
        .par_iter()
        .flat_map_iter(|j| trace_segment(j, cfg))
        .collect();
    let (mut curves, mut tried) = (Vec::new(), Vec::new());
    for _ in 0..MAX_ROUNDS {
        let todo = first_of_each(uncovered(&seeds, &curves, &tried));
        if todo.is_empty() {
            break;
        }
        curves.extend(
            todo.par_iter()
                .filter_map(|s| {
                    let whole = trace_seed(s, cfg);
                    let [f, b] = Way::BOTH.map(|w| trace_seed_half(s, cfg, w));
                    assert_eq!(
                        join_seed(s, cfg, f, b),
                        whole,
                        "the halves of {} at {:?}",
                        s.kind.code(),
                        (s.params.alpha0_deg, s.params.stiffness)
                    );
                    whole
                })
                .collect::<Vec<_>>(),
        );
        tried.extend(todo);
    }
    merge(curves)
}

/// (α0 in degrees, k in kN/m): the plane in which distances are taken.
fn plane(alpha: f64, k: f64) -> (f64, f64) {
    (alpha, k / 1000.0)
}

/// The curves' segments that bound a stable gait (at either end) and cross
/// the segment from cell `a` to cell `b`.
fn crossings(curves: &[Curve], a: &Cell, b: &Cell) -> Vec<usize> {
    let (p, q) = (plane(a.alpha_deg, a.k), plane(b.alpha_deg, b.k));
    let side = |u: (f64, f64), v: (f64, f64), r: (f64, f64)| {
        (v.0 - u.0) * (r.1 - u.1) - (v.1 - u.1) * (r.0 - u.0) > 0.0
    };
    let mut out = Vec::new();
    for (i, c) in curves.iter().enumerate() {
        for w in c.points.windows(2) {
            if !(w[0].bounds_stability || w[1].bounds_stability) {
                continue;
            }
            let (r, s) = (plane(w[0].alpha_deg, w[0].k), plane(w[1].alpha_deg, w[1].k));
            if side(p, q, r) != side(p, q, s) && side(r, s, p) != side(r, s, q) {
                out.push(i);
            }
        }
    }
    out
}

/// The distance (1°, 1 kN/m units) of a cell's centre from the nearest curve.
fn distance_to_curves(curves: &[Curve], c: &Cell) -> f64 {
    curves
        .iter()
        .map(|cv| bslip::model::studies::continuation::distance_to(cv, c.alpha_deg, c.k))
        .fold(f64::INFINITY, f64::min)
}

/// A cell's class and stability as the scan reports them.
fn label(c: &Cell) -> String {
    match (c.stable, c.peaks, c.symmetric) {
        (false, _, _) => "none".into(),
        (true, Some(p), Some(s)) => format!("{p}{}", if s { "s" } else { "a" }),
        _ => "?".into(),
    }
}

/// Why a pair of differing cells has no curve between them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Why {
    /// A cell's centre lies on a curve (closer than a fifth of a cell):
    /// its gait is at the change itself, and which side it is counted on
    /// is rounding (e.g. |Δx*| < 1e-6 at a branch point).
    OnCurve,
    /// Both stable, the same branch (continuation from one reaches the
    /// other's fixed point, with no change on the way), the peak count of
    /// its vertical force differs: a change of shape, not of stability.
    Shape,
    /// Both stable, two different stable gaits coexist at both cells
    /// (continuation of each reaches the other cell, still stable): the
    /// scan shows the more stable, and that switches between them.
    Coexist,
    /// The stable cell's gait, continued to the other cell, meets a change
    /// (it loses stability or ends) that no traced curve holds: a
    /// boundary of a gait that no coarse cell's branch leads to.
    Unseeded,
    /// The stable cell's gait, continued to the other cell, is still
    /// stable there: a fixed point that the grid's search did not reach.
    Missed,
    /// The stable cell's gait, continued to the other cell, meets a change
    /// beside which a traced curve ends (within 0.05 of it): the curve
    /// stops there (it meets another curve, or could not be followed on).
    CurveEnds,
}

/// The walking fixed point of a scanned cell.
fn state(c: &Cell) -> [f64; 2] {
    [c.dx.unwrap_or(0.0), c.y.unwrap()]
}

/// The branch of the fixed point `s` at cell `a` followed to cell `b`
/// (the two differ in one parameter).
fn follow(a: &Cell, b: &Cell, s: [f64; 2]) -> Option<bslip::model::studies::continuation::Branch> {
    let p = Params::paper(a.alpha_deg, a.k, a.energy).unwrap();
    let (param, to) = if a.alpha_deg != b.alpha_deg {
        (Param::Alpha0, b.alpha_deg)
    } else {
        (Param::Stiffness, b.k)
    };
    let start = Start {
        params: p,
        gait: Gait::Walking,
        period: Period::One,
        state: s,
        param,
        to,
    };
    Continuation::new(&start, &ContinuationConfig::default())
        .ok()
        .map(|c| c.run())
}

/// Whether `branch` reached its target, stable there, with no seed on the way.
fn reaches_stable(branch: &bslip::model::studies::continuation::Branch) -> bool {
    branch.stop == Some(BranchStop::Reached)
        && !branch.changes.iter().any(is_seed)
        && branch.points.last().is_some_and(|p| p.stable)
}

/// The explanation of a differing pair without a curve, checked.
fn explain(curves: &[Curve], a: &Cell, b: &Cell) -> Option<Why> {
    let near = 0.2 * 0.25;
    if distance_to_curves(curves, a) < near || distance_to_curves(curves, b) < near {
        return Some(Why::OnCurve);
    }
    match (a.stable, b.stable) {
        (true, true) => {
            let ab = follow(a, b, state(a))?;
            let ba = follow(b, a, state(b))?;
            let end = ab.points.last()?;
            let same = (end.dx.unwrap_or(0.0) - state(b)[0]).hypot(end.y - state(b)[1]) < 1e-6;
            if reaches_stable(&ab) && same && a.symmetric == b.symmetric && a.peaks != b.peaks {
                return Some(Why::Shape);
            }
            if reaches_stable(&ab) && reaches_stable(&ba) && !same {
                return Some(Why::Coexist);
            }
            None
        }
        (true, false) | (false, true) => {
            let (s, o) = if a.stable { (a, b) } else { (b, a) };
            let branch = follow(s, o, state(s))?;
            if reaches_stable(&branch) {
                return Some(Why::Missed);
            }
            let change = branch.changes.iter().find(|c| is_seed(c))?;
            // A change is there: no curve passes near it, or one ends beside it.
            let at = Cell {
                alpha_deg: change.params.alpha0_deg,
                k: change.params.stiffness,
                ..*s
            };
            if distance_to_curves(curves, &at) > 0.05 {
                return Some(Why::Unseeded);
            }
            let (ca, ck) = plane(at.alpha_deg, at.k);
            curves
                .iter()
                .any(|c| {
                    [c.points.first(), c.points.last()]
                        .into_iter()
                        .flatten()
                        .any(|e| {
                            let (ea, ek) = plane(e.alpha_deg, e.k);
                            (ea - ca).hypot(ek - ck) < 0.05
                        })
                })
                .then_some(Why::CurveEnds)
        }
        (false, false) => None,
    }
}

/// Why two alike cells have a curve between them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum AlikeWhy {
    /// Curves are crossed an even number of times between them (in and
    /// out again).
    Twice,
    /// The curve bounds a second gait: the cells' gait is not the curve's
    /// branch (its fixed point is more than 1e-3 from the curve's).
    SecondGait,
    /// A cell's centre lies on the curve (closer than a fifth of a cell).
    OnCurve,
    /// The curve's gait is stable only in a sliver thinner than a cell
    /// between the two: continued from one cell towards the other, a gait
    /// there gains stability and loses it (or ends) on the way.
    Sliver,
    /// The curve's gait is stable at neither cell: Newton from the curve's
    /// nearest state finds no stable fixed point near it at either (it
    /// lives between them, or the grid's search missed it at one).
    Between,
}

fn explain_alike(curves: &[Curve], a: &Cell, b: &Cell, crossed: &[usize]) -> Option<AlikeWhy> {
    let mut counts: BTreeMap<usize, usize> = BTreeMap::new();
    for i in crossed {
        *counts.entry(*i).or_insert(0) += 1;
    }
    // In and out again: one curve twice, or two curves around a region
    // thinner than a cell.
    if crossed.len().is_multiple_of(2) {
        return Some(AlikeWhy::Twice);
    }
    let near = 0.2 * 0.25;
    if distance_to_curves(curves, a) < near || distance_to_curves(curves, b) < near {
        return Some(AlikeWhy::OnCurve);
    }
    let mid = plane(0.5 * (a.alpha_deg + b.alpha_deg), 0.5 * (a.k + b.k));
    let nearest_state = |i: usize| {
        let q = curves[i]
            .points
            .iter()
            .min_by(|p, q| {
                let d = |x: &bslip::model::studies::continuation::CurvePoint| {
                    let u = plane(x.alpha_deg, x.k);
                    (u.0 - mid.0).hypot(u.1 - mid.1)
                };
                d(p).total_cmp(&d(q))
            })
            .unwrap();
        [q.dx.unwrap_or(0.0), q.y]
    };
    let stable_near = |x: &Cell, s: [f64; 2]| {
        let p = Params::paper(x.alpha_deg, x.k, x.energy).unwrap();
        polish_walking(&p, &SolverConfig::default(), &SearchConfig::default(), s)
            .is_some_and(|f| f.stable && (f.dx.unwrap() - s[0]).hypot(f.y - s[1]) < 1e-2)
    };
    if !a.stable
        && counts
            .keys()
            .all(|i| !stable_near(a, nearest_state(*i)) && !stable_near(b, nearest_state(*i)))
    {
        return Some(AlikeWhy::Between);
    }
    for (x, y) in [(a, b), (b, a)] {
        let p = Params::paper(x.alpha_deg, x.k, x.energy).unwrap();
        for fp in find_walking(&p, &SolverConfig::default(), &SearchConfig::default()).fixed_points
        {
            if let Some(br) = follow(x, y, [fp.dx.unwrap(), fp.y]) {
                if br.changes.iter().filter(|c| is_seed(c)).count() >= 2 {
                    return Some(AlikeWhy::Sliver);
                }
            }
        }
    }
    if !a.stable {
        return None;
    }
    // The curve's state nearest the pair against the cells' fixed point.
    let s = state(a);
    let all_other = counts.keys().all(|i| {
        let q = nearest_state(*i);
        (q[0] - s[0]).hypot(q[1] - s[1]) > 1e-3
    });
    all_other.then_some(AlikeWhy::SecondGait)
}

/// Checks the separation for one slice; returns the explanations counted.
fn check_separation(energy: f64, cfg: &BoundariesConfig, max_unseeded: usize) {
    let (grid, cells) = scan(
        Axis {
            from: 60.0,
            to: 80.0,
            step: 0.25,
        },
        Axis {
            from: 5000.0,
            to: 30_000.0,
            step: 250.0,
        },
        energy,
    );
    let curves = boundaries(cfg);
    assert!(curves.len() >= 4, "{energy} J: {} curves", curves.len());
    let na = grid.alpha().len();
    let at = |i: usize, j: usize| &cells[j * na + i];
    let mut pairs = Vec::new();
    for j in 0..grid.k().len() {
        for i in 0..na {
            if i + 1 < na {
                pairs.push((at(i, j), at(i + 1, j)));
            }
            if j + 1 < grid.k().len() {
                pairs.push((at(i, j), at(i, j + 1)));
            }
        }
    }
    let (mut differing, mut crossed_ok) = (0, 0);
    let mut whys: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let mut failures = Vec::new();
    let name = |a: &Cell, b: &Cell| {
        format!(
            "{}°/{} N/m {} | {}°/{} N/m {}",
            a.alpha_deg,
            a.k,
            label(a),
            b.alpha_deg,
            b.k,
            label(b)
        )
    };
    // The explanations are independent computations: in parallel.
    let verdicts: Vec<(String, Result<Option<String>, String>)> = pairs
        .par_iter()
        .map(|(a, b)| {
            let x = crossings(&curves, a, b);
            let differ = label(a) != label(b);
            let verdict = match (differ, x.is_empty()) {
                (true, false) => Ok(None),
                (false, true) => Ok(Some(String::new())),
                (true, true) => explain(&curves, a, b)
                    .map(|w| Some(format!("{w:?}")))
                    .ok_or_else(|| "no curve between them, and no explanation".to_string()),
                (false, false) => explain_alike(&curves, a, b, &x)
                    .map(|w| Some(format!("{w:?}")))
                    .ok_or_else(|| {
                        format!(
                            "alike, crossed by {:?}",
                            x.iter().map(|i| curves[*i].kind.code()).collect::<Vec<_>>()
                        )
                    }),
            };
            let tag = |w: String| {
                if differ || w.is_empty() {
                    w
                } else {
                    format!("alike: {w}")
                }
            };
            (name(a, b), verdict.map(|v| v.map(tag)))
        })
        .collect();
    for ((a, b), (n, v)) in pairs.iter().zip(verdicts) {
        if label(a) != label(b) {
            differing += 1;
        }
        match v {
            Ok(None) => crossed_ok += 1,
            Ok(Some(w)) if w.is_empty() => {}
            Ok(Some(w)) => whys.entry(w).or_default().push(n),
            Err(e) => failures.push(format!("{n}: {e}")),
        }
    }
    let count = |w: &str| whys.get(w).map_or(0, Vec::len);
    eprintln!(
        "{energy} J: {differing} differing pairs, {crossed_ok} with a curve between them; explained: {:?}",
        whys.iter().map(|(k, v)| (k.clone(), v.len())).collect::<Vec<_>>()
    );
    for (w, list) in &whys {
        for n in list.iter().take(8) {
            eprintln!("  {w}: {n}");
        }
    }
    assert!(
        failures.is_empty(),
        "{energy} J: {} unexplained pairs: {:#?}",
        failures.len(),
        failures
    );
    assert!(
        count("Unseeded") <= max_unseeded,
        "{energy} J: {} pairs at unseeded boundaries",
        count("Unseeded")
    );
    assert!(
        crossed_ok * 10 >= differing * 9,
        "{energy} J: only {crossed_ok} of {differing}"
    );
}

#[test]
fn the_curves_separate_the_816_j_scan() {
    // At 816 J every differing pair has a curve between it but for the
    // two pairs of the cell (61°, 6 kN/m), which lies on the branch point's
    // curve (|Δx*| = 5e-8 there).
    check_separation(816.0, &BoundariesConfig::figure_4b(816.0), 0);
}

#[test]
fn the_curves_separate_the_780_j_scan() {
    // The multi-peak domains of 780 J are narrower than the coarse grid of
    // figure 4b's default (2° × 2 kN/m): the thorough setting, a coarse
    // cell every 4 × 4 fine cells, every fixed point up to |λ| 1.5 followed.
    check_separation(780.0, &BoundariesConfig::thorough(780.0, 4), 12);
}

/// The paper's search (appendix c): each of the 50 seeds (Δx = 0) iterated
/// up to 99 steps; it finds the stable fixed point `star` when an iterate
/// comes within 1e-3 l0 of it (the search's capture radius,
/// `SearchConfig::capture`), where the eigenvalues confirm it.
fn paper_reaches(p: &Params, star: [f64; 2]) -> bool {
    let cfg = SolverConfig::default();
    let capture = SearchConfig::default().capture;
    let seeds = bslip::model::maps::fixed_points::walking_seeds(p, 50);
    seeds.iter().any(|y0| {
        let mut s = [0.0, *y0];
        for _ in 0..=99 {
            if (s[0] - star[0]).hypot(s[1] - star[1]) < capture {
                return true;
            }
            match walking_map(p, &cfg, s) {
                Ok(n) => s = n,
                Err(_) => return false,
            }
        }
        false
    })
}

#[test]
fn the_stable_cells_the_papers_search_misses_lie_beside_a_curve() {
    // 41 × 41 cells over 60–80° × 5–45 kN/m at 816 J.
    let (grid, cells) = scan(
        Axis {
            from: 60.0,
            to: 80.0,
            step: 0.5,
        },
        Axis {
            from: 5000.0,
            to: 45_000.0,
            step: 1000.0,
        },
        816.0,
    );
    let missed: Vec<&Cell> = cells
        .par_iter()
        .filter(|c| {
            c.stable
                && !paper_reaches(
                    &Params::paper(c.alpha_deg, c.k, c.energy).unwrap(),
                    state(c),
                )
        })
        .collect();
    eprintln!(
        "missed by the paper's search: {:?}",
        missed
            .iter()
            .map(|c| (c.alpha_deg, c.k, c.max_abs_eigenvalue))
            .collect::<Vec<_>>()
    );
    assert!(
        missed.iter().any(|c| c.alpha_deg == 68.5 && c.k == 7000.0),
        "68.5°/7 kN/m"
    );
    let mut cfg = BoundariesConfig::figure_4b(816.0);
    cfg.window = Window {
        alpha: (60.0, 80.0),
        k: (5000.0, 45_000.0),
    };
    let curves = boundaries(&cfg);
    let na = grid.alpha().len();
    let index = |c: &Cell| cells.iter().position(|x| x == c).unwrap();
    let mut beside = 0;
    for c in &missed {
        // Its own fixed point, by Newton and the exact Jacobian, is stable
        // (the independent model of the issue confirms these gaits).
        let p = Params::paper(c.alpha_deg, c.k, c.energy).unwrap();
        let fp: FixedPoint = polish_walking(
            &p,
            &SolverConfig::default(),
            &SearchConfig::default(),
            state(c),
        )
        .unwrap();
        let d = (fp.dx.unwrap() - state(c)[0]).hypot(fp.y - state(c)[1]);
        assert!(fp.stable && d < 1e-9, "{c:?}");
        // Towards each neighbour without a stable gait, its gait meets a
        // change that lies on a traced curve: the cell is on the stable
        // side of that curve, next to it, where a disturbance shrinks by
        // |λ|^99 only over the paper's 99 steps (|λ| > 0.97), or where no
        // seed lies in its basin.
        let i = index(c);
        let (ia, ik) = (i % na, i / na);
        let mut neighbours = Vec::new();
        if ia > 0 {
            neighbours.push(i - 1);
        }
        if ia + 1 < na {
            neighbours.push(i + 1);
        }
        if ik > 0 {
            neighbours.push(i - na);
        }
        if i + na < cells.len() {
            neighbours.push(i + na);
        }
        for j in neighbours.into_iter().filter(|j| !cells[*j].stable) {
            let br = follow(c, &cells[j], state(c)).unwrap();
            let change = br
                .changes
                .iter()
                .find(|x| is_seed(x))
                .unwrap_or_else(|| panic!("{c:?} to {:?}: no change", cells[j]));
            let at = Cell {
                alpha_deg: change.params.alpha0_deg,
                k: change.params.stiffness,
                ..**c
            };
            let d = distance_to_curves(&curves, &at);
            assert!(
                d < 0.05,
                "{}°/{} N/m: the {} towards {}°/{} N/m is {d} from a curve",
                c.alpha_deg,
                c.k,
                change.kind.code(),
                cells[j].alpha_deg,
                cells[j].k
            );
            beside += 1;
        }
    }
    assert!(beside >= missed.len() / 2, "{beside} of {}", missed.len());
}

/// Every point of every fold, period-doubling and Neimark–Sacker curve of
/// `bslip boundaries` at 816 and 780 J (its default setting) is a fixed
/// point of the map (its residual by the map itself) whose own
/// eigenvalues (the exact Jacobian at that state, `walking_fixed_point`)
/// meet the curve's condition: an eigenvalue at +1, at −1, or a complex
/// pair on the unit circle (at the curve's end where the pair meets the
/// real axis, a double eigenvalue at ±1). A Neimark–Sacker curve at 780 J
/// used to end past that meeting, at real eigenvalues 1.0697 and 0.9348.
#[test]
fn every_point_of_every_curve_meets_its_condition() {
    let cfg = SolverConfig::default();
    let mut checked: BTreeMap<&str, usize> = BTreeMap::new();
    for energy in [816.0, 780.0] {
        for c in boundaries(&BoundariesConfig::figure_4b(energy)) {
            let kind = c.kind.code();
            if c.period != Period::One
                || !matches!(kind, "fold" | "period_doubling" | "neimark_sacker")
            {
                continue;
            }
            for (i, q) in c.points.iter().enumerate() {
                let what = format!(
                    "{energy} J, {kind} point {i} at {:.6}°, {:.3} N/m",
                    q.alpha_deg, q.k
                );
                let p = Params::paper(q.alpha_deg, q.k, energy).unwrap();
                let s = [q.dx.unwrap_or(0.0), q.y];
                let r = walking_map(&p, &cfg, s).unwrap_or_else(|e| panic!("{what}: {e}"));
                let res = (r[0] - s[0]).hypot(r[1] - s[1]);
                assert!(res < 1e-8, "{what}: residual {res:e}");
                let fp = bslip::model::maps::fixed_points::walking_fixed_point(
                    &p,
                    &cfg,
                    s,
                    res,
                    bslip::model::maps::fixed_points::FoundBy::NewtonFromGuess,
                )
                .unwrap_or_else(|e| panic!("{what}: {e}"));
                let l = &fp.eigenvalues;
                let off = match kind {
                    "fold" => l
                        .iter()
                        .filter(|l| l.im == 0.0)
                        .map(|l| (l.re - 1.0).abs())
                        .fold(f64::INFINITY, f64::min),
                    "period_doubling" => l
                        .iter()
                        .filter(|l| l.im == 0.0)
                        .map(|l| (l.re + 1.0).abs())
                        .fold(f64::INFINITY, f64::min),
                    // On the unit circle; at the end where the pair meets the
                    // real axis a double eigenvalue at ±1, split by the
                    // Jacobian's noise ε (up to about 1e-9) into ±(1 ± √ε):
                    // there the pair within 1e-4, its mean at ±1 and its
                    // product 1.
                    _ if l.iter().all(|l| l.im != 0.0) => {
                        l.iter().map(|l| (l.abs() - 1.0).abs()).fold(0.0, f64::max)
                    }
                    _ => {
                        let mean = 0.5 * (l[0].re + l[1].re);
                        let apart = (l[0].re - l[1].re).abs();
                        let det = l[0].re * l[1].re;
                        let off = (mean.abs() - 1.0).abs().max((det - 1.0).abs());
                        if apart < 1e-4 {
                            off
                        } else {
                            f64::INFINITY
                        }
                    }
                };
                assert!(off < 2e-6, "{what}: eigenvalues {l:?} ({off:e} off)");
                *checked.entry(kind).or_insert(0) += 1;
            }
        }
    }
    eprintln!("curve points checked: {checked:?}");
    for kind in ["fold", "period_doubling", "neimark_sacker"] {
        assert!(
            checked.get(kind).copied().unwrap_or(0) >= 10,
            "{kind}: {checked:?}"
        );
    }
}
