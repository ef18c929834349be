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
