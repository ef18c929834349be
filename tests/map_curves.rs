//! The page's map from curves (`schedule::curves::CurveFill`), driven by an
//! in-process runner of the real jobs (`schedule::curves::answer`, what a
//! worker computes), against two independent computations on two slices
//! (816 J and 800 J, figure 4b's window 60–80° × 5–30 kN/m, 81 × 101 cells):
//!
//! - its curves are those of `studies::continuation::boundaries` (the
//!   jobs in sequence): the same kinds, every point within 1e-9;
//! - its picture is the native full scan's (`studies::scan::scan_grid`,
//!   both gaits) cell for cell, away from the curves by one cell.

use bslip::model::studies::continuation::{boundaries, distance_to, Curve};
use bslip::model::studies::scan::{scan_grid, CellClass};
use bslip::schedule::curves::{answer, map_config, map_settings, CurveFill, Phase};
use bslip::schedule::{DomainCell, MAP_SLICE};

/// The map at `energy` by two workers, each round's answers handed back in
/// reverse order (as replies may arrive); the phases in the order seen.
fn run(energy: f64) -> (CurveFill, Vec<Phase>) {
    let mut s = CurveFill::new(MAP_SLICE, 2);
    s.start(energy).unwrap();
    s.ready(0);
    s.ready(1);
    let mut phases = vec![s.phase().unwrap()];
    // The time each phase's work took (one thread), printed.
    let mut spent: Vec<(Phase, f64)> = vec![(Phase::Coarse, 0.0)];
    while !s.is_complete() {
        let rs = s.requests();
        assert!(
            !rs.is_empty(),
            "{energy} J: incomplete with nothing to post"
        );
        for r in rs.iter().rev() {
            let t0 = std::time::Instant::now();
            let a = answer(&r.grid, &r.work);
            spent.last_mut().unwrap().1 += t0.elapsed().as_secs_f64();
            assert!(s.on_answer(r.worker, r.id, a));
            let p = s.phase().unwrap();
            if spent.last().unwrap().0 != p {
                spent.push((p, 0.0));
            }
            if phases.last() != Some(&p) {
                phases.push(p);
            }
        }
    }
    eprintln!("{energy} J: seconds per phase {spent:?}");
    (s, phases)
}

fn same_curves(energy: f64) {
    let (s, phases) = run(energy);
    assert_eq!(phases[0], Phase::Coarse);
    assert_eq!(phases[1], Phase::Segments);
    assert!(
        matches!(phases[2], Phase::Traces { round: 0 }),
        "{phases:?}"
    );
    assert!(
        matches!(phases[phases.len() - 2], Phase::Fine { .. }),
        "{phases:?}"
    );
    assert_eq!(phases.last(), Some(&Phase::Done));
    let cfg = map_config(s.grid().unwrap());
    let want = boundaries(&cfg).unwrap().curves;
    let got = s.curves();
    assert!(!want.is_empty(), "{energy} J has boundaries");
    assert_eq!(got.len(), want.len(), "{energy} J: number of curves");
    let key = |c: &Curve| (c.kind.code(), c.symmetric, c.period);
    for w in &want {
        let matching = got.iter().find(|g| {
            key(g) == key(w)
                && g.points.len() == w.points.len()
                && w.points.iter().zip(&g.points).all(|(a, b)| {
                    (a.alpha_deg - b.alpha_deg).abs() < 1e-9 && ((a.k - b.k) / 1000.0).abs() < 1e-9
                })
        });
        assert!(
            matching.is_some(),
            "{energy} J: the study's {} curve from {:?} is not among the map's",
            w.kind.code(),
            w.seed
        );
        // And the map's curve passes through every point of the study's.
        let g = matching.unwrap();
        assert!(w
            .points
            .iter()
            .all(|p| distance_to(g, p.alpha_deg, p.k) < 1e-9));
    }
    eprintln!(
        "{energy} J: {} curves ({:?}), {} cells computed of {}",
        got.len(),
        got.iter().map(|c| c.kind.code()).collect::<Vec<_>>(),
        s.computed(),
        s.image().len()
    );
}

#[test]
fn the_maps_curves_are_the_boundaries_studys_at_816_j() {
    same_curves(816.0);
}

#[test]
fn the_maps_curves_are_the_boundaries_studys_at_800_j() {
    same_curves(800.0);
}

/// One cell's diagonal in continuation units (1°, 1 kN/m).
const ONE_CELL: f64 = 0.36;

/// The map's picture against the full scan at `energy`: every cell that
/// differs lies within one cell of a curve, but for at most `unseeded`
/// cells of islands smaller than a coarse cell that no curve encloses (the
/// coarse grid did not see them; none of their cells computed by the map).
/// Any other cell that differs fails the test.
fn same_picture(energy: f64, unseeded: usize) {
    let (s, _) = run(energy);
    let grid = *s.grid().unwrap();
    let full = scan_grid(&grid, &map_settings());
    let curves = s.curves();
    let near_curve = |a: f64, k: f64| {
        curves
            .iter()
            .map(|c| distance_to(c, a, k))
            .fold(f64::INFINITY, f64::min)
            <= ONE_CELL
    };
    let (mut labelled, mut near, mut away, mut unseen) = (0, 0, Vec::new(), Vec::new());
    let mut classes: Vec<CellClass> = Vec::new();
    for want in &full {
        if !classes.contains(&want.class) {
            classes.push(want.class);
        }
        let shown = match s.cell_at(want.alpha_deg, want.k).unwrap() {
            DomainCell::Computed(c) => c.class,
            DomainCell::Filled(c) => {
                labelled += 1;
                c
            }
        };
        if shown != want.class {
            let computed = matches!(
                s.cell_at(want.alpha_deg, want.k),
                Some(DomainCell::Computed(_))
            );
            if near_curve(want.alpha_deg, want.k) {
                near += 1;
            } else if !computed {
                unseen.push(format!(
                    "{}°/{} N/m: map {:?}, scan {:?}",
                    want.alpha_deg, want.k, shown, want.class
                ));
            } else {
                away.push(format!(
                    "{}°/{} N/m: map {:?}, scan {:?}",
                    want.alpha_deg, want.k, shown, want.class
                ));
            }
        }
    }
    eprintln!(
        "{energy} J: {labelled} labelled of {}, {near} differ within one cell of a curve, {} away, unseen islands: {unseen:?}",
        full.len(),
        away.len()
    );
    assert!(
        unseen.len() <= unseeded,
        "{energy} J: unseen islands: {unseen:#?}"
    );
    assert!(classes.len() >= 3, "{energy} J: {classes:?}");
    assert!(
        labelled * 10 > full.len() * 9,
        "{energy} J: most cells are labelled, not computed"
    );
    assert!(
        away.is_empty(),
        "{energy} J: cells differ away from the curves: {away:#?}"
    );
}

#[test]
fn the_maps_picture_is_the_full_scans_away_from_the_curves_at_816_j() {
    same_picture(816.0, 0);
}

#[test]
fn the_maps_picture_is_the_full_scans_away_from_the_curves_at_800_j() {
    // Two islands of 800 J are smaller than a coarse cell (2° × 2 kN/m) and
    // no curve encloses them (seen in this test's output): 71.25–71.75° × 9.75–10 kN/m (3 cells) and
    // 65–65.5° × 17.5–18 kN/m (7 cells), both stable symmetric walking.
    same_picture(800.0, 10);
}
