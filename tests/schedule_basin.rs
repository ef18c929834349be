//! The basin's fill on a pool of workers (`src/schedule/basin.rs`), driven
//! by made-up workers answering from a known picture: coarse to fine,
//! refined only where neighbours differ, the check finding an island the
//! refinement missed, restarts, replaced and lost workers.

use bslip::model::maps::failure::FailureKind;
use bslip::model::maps::gait::Gait;
use bslip::model::studies::basin::{BasinGrid, Outcome};
use bslip::model::studies::scan::Axis;
use bslip::schedule::basin::{alike, BasinFill, BatchRequest, CHECK_LATTICES};

fn grid(cols: usize, rows: usize) -> BasinGrid {
    let axis = |n: usize| Axis {
        from: 0.0,
        to: (n - 1) as f64,
        step: 1.0,
    };
    BasinGrid::new(Gait::Walking, axis(cols), axis(rows)).unwrap()
}

/// A made-up basin: converged inside a disc, failed outside.
fn truth(i: u16, j: u16) -> Outcome {
    let (x, y) = (i as f64 - 20.0, j as f64 - 12.0);
    if x.hypot(y) < 7.0 {
        Outcome::Converged {
            target: 0,
            steps: 2,
        }
    } else {
        Outcome::Failed {
            failure: FailureKind::TookOff,
            step: 0,
        }
    }
}

/// Runs a fill with `workers` workers answering from `truth`, worker
/// `round % workers` replying each round; the batches' spacings.
fn run(fill: &mut BasinFill, workers: usize) -> Vec<usize> {
    for w in 0..workers {
        fill.ready(w);
    }
    let mut held: Vec<Option<BatchRequest>> = vec![None; workers];
    let mut spacings = Vec::new();
    for round in 0..100_000 {
        for r in fill.requests() {
            assert!(held[r.worker].is_none(), "two batches for one worker");
            let w = r.worker;
            held[w] = Some(r);
        }
        let w = round % workers;
        if let Some(r) = held[w].take() {
            let out: Vec<Outcome> = r.cells.iter().map(|c| truth(c.0, c.1)).collect();
            let f = fill.on_batch(w, r.id, &out).expect("accepted");
            spacings.push(f.spacing);
        }
        if fill.is_complete() && held.iter().all(Option::is_none) {
            return spacings;
        }
    }
    panic!("the fill never completed");
}

#[test]
fn it_fills_coarse_to_fine_and_refines_only_where_neighbours_differ() {
    let (cols, rows) = (41, 25);
    let mut fill = BasinFill::new(2);
    fill.start(grid(cols, rows), 8);
    // The first picture: every 8th cell, 6 × 4 of them, in 3 batches
    // of 8 (at least 8 a batch, at least one per worker).
    assert_eq!(fill.progress().total, 3);
    let spacings = run(&mut fill, 2);
    assert_eq!(spacings[0], 8);
    assert!(spacings.windows(2).all(|w| w[1] <= w[0]), "{spacings:?}");
    assert_eq!(*spacings.last().unwrap(), 1);
    // Far fewer cells than the grid, yet every cell drawn is right
    // (the disc is larger than a coarse block).
    let computed = fill.computed();
    assert!(computed < cols * rows / 2, "{computed} of {}", cols * rows);
    let painted = fill.painted();
    for j in 0..rows {
        for i in 0..cols {
            let (o, own) = painted[j * cols + i].expect("every cell is drawn");
            assert!(alike(&o, &truth(i as u16, j as u16)), "cell ({i}, {j})");
            assert_eq!(own, fill.outcome(i, j).is_some());
        }
    }
    // Every cell next to a different one was computed (the boundary).
    for j in 0..rows {
        for i in 0..cols - 1 {
            if !alike(&truth(i as u16, j as u16), &truth(i as u16 + 1, j as u16)) {
                assert!(fill.outcome(i, j).is_some() && fill.outcome(i + 1, j).is_some());
            }
        }
    }
}

/// The disc of [`truth`] with an island of another outcome, 2 × 2 cells
/// inside the failed region, away from the coarse lattice.
fn truth_with_island(i: u16, j: u16) -> Outcome {
    if (33..35).contains(&i) && (3..5).contains(&j) {
        Outcome::Wandering
    } else {
        truth(i, j)
    }
}

/// Answers every batch of `fill` from `truth_with_island` with one
/// worker until `done`; the batches' spacings.
fn answer_until(fill: &mut BasinFill, mut done: impl FnMut(&BasinFill) -> bool) -> Vec<usize> {
    let mut spacings = Vec::new();
    for _ in 0..10_000 {
        if done(fill) {
            return spacings;
        }
        let Some(r) = fill.requests().pop() else {
            panic!("nothing to do before done");
        };
        let out: Vec<Outcome> = r
            .cells
            .iter()
            .map(|c| truth_with_island(c.0, c.1))
            .collect();
        spacings.push(
            fill.on_batch(r.worker, r.id, &out)
                .expect("accepted")
                .spacing,
        );
    }
    panic!("never done");
}

/// A `cols` × `rows` fill (coarse spacing 8, one worker) answered from
/// `truth_with_island` to full resolution: its check queued.
fn refined(cols: usize, rows: usize) -> BasinFill {
    let mut fill = BasinFill::new(1);
    fill.ready(0);
    fill.start(grid(cols, rows), 8);
    answer_until(&mut fill, BasinFill::is_complete);
    fill
}

#[test]
fn the_check_computes_every_cell_the_refinement_left_and_finds_the_island() {
    let (cols, rows) = (41, 25);
    let mut fill = refined(cols, rows);
    assert!(!fill.is_checked() && fill.is_checking());
    // The refinement missed the island: its block's corners agree.
    let wrong = |f: &BasinFill| {
        let painted = f.painted();
        (0..rows * cols)
            .filter(|&n| {
                let (i, j) = ((n % cols) as u16, (n / cols) as u16);
                !alike(&painted[n].expect("drawn").0, &truth_with_island(i, j))
            })
            .count()
    };
    assert_eq!(wrong(&fill), 4, "the island before the check");
    let before = fill.computed();
    // Part way: a cell the check computed changes only itself (as the
    // page paints it); every other cell is drawn as before the check.
    let picture = fill.painted();
    let mut now = 0;
    answer_until(&mut fill, |_| {
        now += 1;
        now > 3
    });
    let part = fill.painted();
    let mut changed = 0;
    for n in 0..cols * rows {
        let (i, j) = (n % cols, n / cols);
        if fill.outcome(i, j).is_some() && picture[n].is_some_and(|(_, own)| !own) {
            changed += 1;
            assert!(
                part[n].is_some_and(|(_, own)| own),
                "checked cell ({i}, {j}) is its own"
            );
        } else {
            assert_eq!(part[n], picture[n], "cell ({i}, {j}) untouched");
        }
    }
    assert!(changed > 0, "the check computed cells");
    let spacings = answer_until(&mut fill, BasinFill::is_checked);
    assert!(fill.is_complete(), "still at full resolution");
    assert!(
        spacings.iter().all(|&s| s == 1),
        "check cells stand for themselves"
    );
    assert_eq!(fill.computed(), cols * rows, "every cell");
    assert!(fill.computed() > before);
    assert_eq!(wrong(&fill), 0, "exact after the check");
    assert!(fill.painted().iter().all(|p| p.is_some_and(|(_, own)| own)));
}

#[test]
fn the_check_goes_coarse_to_fine_and_waits_while_held() {
    let (cols, rows) = (41, 25);
    let mut fill = refined(cols, rows);
    fill.set_check_held(true);
    assert!(fill.requests().is_empty(), "held");
    assert!(fill.is_checking() && !fill.is_checked());
    fill.set_check_held(false);
    // The check's cells in the order handed out: each lattice (8, 4,
    // 2, 1) before the next.
    let mut order = Vec::new();
    while let Some(r) = fill.requests().pop() {
        let out: Vec<Outcome> = r.cells.iter().map(|c| truth(c.0, c.1)).collect();
        order.extend(r.cells.iter().copied());
        fill.on_batch(0, r.id, &out).unwrap();
    }
    assert!(fill.is_checked());
    let lattice = |c: &(u16, u16)| {
        CHECK_LATTICES
            .iter()
            .position(|&s| (c.0 as usize).is_multiple_of(s) && (c.1 as usize).is_multiple_of(s))
            .unwrap()
    };
    assert!(order.windows(2).all(|w| lattice(&w[0]) <= lattice(&w[1])));
    assert!(lattice(&order[0]) < lattice(order.last().unwrap()));
    // A new fill forgets the check.
    fill.start(grid(9, 9), 4);
    assert!(!fill.is_checking() && !fill.is_complete());
}

#[test]
fn a_restart_drops_the_old_fill_and_its_late_replies() {
    let mut fill = BasinFill::new(1);
    fill.ready(0);
    fill.start(grid(17, 17), 4);
    let old = fill.requests();
    assert_eq!(old.len(), 1);
    fill.start(grid(9, 9), 4);
    assert!(fill.requests().is_empty(), "the worker is still busy");
    let out: Vec<Outcome> = old[0].cells.iter().map(|_| Outcome::Wandering).collect();
    assert!(fill.on_batch(0, old[0].id, &out).is_none(), "stale");
    assert_eq!(fill.computed(), 0);
    let new = fill.requests();
    // 3 × 3 coarse cells of the new grid, in batches of at least 8.
    assert_eq!(new[0].cells.len(), 8);
    assert_eq!(fill.progress().total, 2);
    // A reply of the wrong length is asked again, not stored.
    assert!(fill.on_batch(0, new[0].id, &[]).is_none());
    let last = fill.requests().pop().unwrap();
    assert_eq!(last.cells, [(8, 8)]);
    assert!(fill.on_batch(0, last.id, &[Outcome::Wandering]).is_some());
    assert_eq!(fill.requests()[0].cells, new[0].cells, "asked again");
}

#[test]
fn a_replaced_worker_goes_on_and_a_batch_that_kills_two_stops_the_fill() {
    let answer =
        |r: &BatchRequest| -> Vec<Outcome> { r.cells.iter().map(|c| truth(c.0, c.1)).collect() };
    let mut fill = BasinFill::new(2);
    fill.start(grid(41, 25), 8);
    fill.ready(0);
    fill.ready(1);
    let rs = fill.requests();
    assert_eq!(rs.len(), 2);
    // Worker 0 dies; its replacement takes its batch again.
    assert!(fill.fail(0));
    assert!(fill.replace(0));
    fill.ready(0);
    let retry = fill.requests();
    assert_eq!((retry[0].worker, &retry[0].cells), (0, &rs[0].cells));
    assert!(fill.abandoned().is_none());
    assert!(fill.on_batch(1, rs[1].id, &answer(&rs[1])).is_some());
    // It dies too, and so does worker 1 when the batch comes to it:
    // two slots failed on it, and the fill stops at that batch.
    assert!(fill.fail(0));
    let third = fill.requests();
    assert_eq!((third[0].worker, &third[0].cells), (1, &rs[0].cells));
    assert!(fill.abandoned().is_none(), "one slot's failures alone");
    assert!(fill.fail(1));
    assert_eq!(fill.abandoned(), Some(rs[0].cells.as_slice()));
    assert!(fill.replace(0) && fill.replace(1));
    fill.ready(0);
    fill.ready(1);
    for _ in 0..50 {
        for r in fill.requests() {
            assert_ne!(r.cells, rs[0].cells, "abandoned: not handed out again");
            fill.on_batch(r.worker, r.id, &answer(&r));
        }
    }
    assert!(!fill.is_complete());
    fill.start(grid(41, 25), 8);
    assert!(fill.abandoned().is_none(), "a new fill starts afresh");
}

#[test]
fn a_running_basin_refines_along_y() {
    let axis = Axis {
        from: 0.0,
        to: 64.0,
        step: 1.0,
    };
    let g = BasinGrid::new(Gait::Running, Axis::single(0.0), axis).unwrap();
    let mut fill = BasinFill::new(1);
    fill.start(g, 16);
    fill.ready(0);
    let mut n = 0;
    while !fill.is_complete() {
        let r = fill.requests().pop().expect("work");
        assert!(r.cells.iter().all(|c| c.0 == 0));
        let out: Vec<Outcome> = r
            .cells
            .iter()
            .map(|c| {
                if c.1 < 37 {
                    Outcome::Wandering
                } else {
                    truth(0, 0)
                }
            })
            .collect();
        fill.on_batch(0, r.id, &out).unwrap();
        n += 1;
        assert!(n < 100);
    }
    // 5 coarse cells, then one cell per level between 32 and 48.
    assert!(fill.computed() <= 5 + 4, "{}", fill.computed());
    assert!(fill.outcome(0, 36).is_some() && fill.outcome(0, 37).is_some());
    let painted = fill.painted();
    assert!(painted.iter().all(Option::is_some));
}

#[test]
fn a_held_fill_hands_out_nothing_lets_batches_out_finish_and_goes_on_when_released() {
    let (cols, rows) = (41, 25);
    let mut fill = BasinFill::new(2);
    fill.ready(0);
    fill.ready(1);
    fill.start(grid(cols, rows), 8);
    // Held from the start (the map goes first): nothing to post.
    fill.set_held(true);
    assert!(
        fill.held() && fill.requests().is_empty(),
        "held at the start"
    );
    fill.set_held(false);
    let out = fill.requests();
    assert_eq!(out.len(), 2, "one batch per idle worker once released");
    // Held with batches out: they still count, and no new batch goes out
    // (not even to the worker just freed), in the refinement and in the check.
    fill.set_held(true);
    for r in &out {
        let o: Vec<Outcome> = r.cells.iter().map(|c| truth(c.0, c.1)).collect();
        assert!(
            fill.on_batch(r.worker, r.id, &o).is_some(),
            "a batch out finishes"
        );
    }
    assert!(fill.requests().is_empty(), "held during the refinement");
    fill.set_held(false);
    run(&mut fill, 2);
    assert!(fill.is_complete() && fill.is_checking());
    fill.set_held(true);
    assert!(fill.requests().is_empty(), "held during the check");
    fill.set_held(false);
    assert!(
        !fill.requests().is_empty(),
        "the check goes on when released"
    );
}
