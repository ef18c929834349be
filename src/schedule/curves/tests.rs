use super::*;
use crate::model::studies::scan::Axis;

/// A small slice: 66–70° × 8–12 kN/m by 0.25° × 250 N/m (17 × 17 cells),
/// coarse every 8 (3 × 3).
const SMALL: DomainAxes = DomainAxes {
    alpha: Axis {
        from: 66.0,
        to: 70.0,
        step: 0.25,
    },
    k: Axis {
        from: 8000.0,
        to: 12_000.0,
        step: 250.0,
    },
    coarse_alpha_step: 2.0,
    coarse_k_step: 2000.0,
};

fn started(workers: usize, energy: f64) -> CurveFill {
    let mut s = CurveFill::new(SMALL, workers);
    s.start(energy).unwrap();
    for w in 0..workers {
        s.ready(w);
    }
    s
}

#[test]
fn the_latest_start_wins_and_an_answer_of_another_kind_goes_out_again() {
    let mut s = started(2, 816.0);
    let old = s.requests();
    assert_eq!(old.len(), 2);
    assert!(old.iter().all(|r| matches!(r.work, MapWork::Coarse(_))));
    s.start(800.0).unwrap();
    assert_eq!(s.phase(), Some(Phase::Coarse));
    assert!(s.requests().is_empty(), "both still compute the old cells");
    for r in &old {
        assert!(!s.on_answer(r.worker, r.id, answer(&r.grid, &r.work)));
    }
    assert_eq!(s.computed(), 0, "nothing of 816 J is kept for 800 J");
    let new = s.requests();
    assert_eq!(new[0].grid.energy().from, 800.0);
    // An answer of another kind than the work is not stored, and the work
    // goes out again.
    assert!(!s.on_answer(new[0].worker, new[0].id, MapAnswer::Cells(Vec::new())));
    let again = s.requests();
    assert_eq!(again[0].work, new[0].work);
}

#[test]
fn a_failed_workers_work_is_done_by_another_and_the_map_completes() {
    let mut s = started(2, 816.0);
    let mut failed = false;
    let mut kinds: Vec<&'static str> = Vec::new();
    while !s.is_complete() {
        let rs = s.requests();
        assert!(!rs.is_empty(), "incomplete with nothing to post");
        for r in &rs {
            let kind = match r.work {
                MapWork::Coarse(_) => "coarse",
                MapWork::Segments(_) => "segments",
                MapWork::Traces(_) => "traces",
                MapWork::Cells { .. } => "cells",
            };
            if kinds.last() != Some(&kind) {
                kinds.push(kind);
            }
            if !failed && kind == "segments" && r.worker == 1 {
                failed = true;
                assert!(s.fail(1));
                continue;
            }
            assert!(s.on_answer(r.worker, r.id, answer(&r.grid, &r.work)));
        }
    }
    assert!(failed, "worker 1 had segments");
    assert_eq!(kinds[..2], ["coarse", "segments"]);
    assert!(kinds.contains(&"traces"), "{kinds:?}");
    assert!(!s.curves().is_empty());
    assert!(s.image().iter().all(Option::is_some), "every cell labelled");
    assert!(
        s.computed() < s.image().len() / 2,
        "{} computed",
        s.computed()
    );
}

/// A coarse cell's one walking search, shared by the boundaries' cell and
/// the scan's, gives what each computes alone (`coarse_cell`, `scan_cell`),
/// on two slices of the small window.
#[test]
fn a_coarse_cells_shared_search_gives_the_boundaries_and_the_scans_own_cells() {
    use crate::model::studies::continuation::coarse_cell;
    use crate::model::studies::scan::{scan_cell, Guess};
    for energy in [816.0, 800.0] {
        let mut s = started(1, energy);
        let r = s.requests().remove(0);
        let MapWork::Coarse(jobs) = &r.work else {
            panic!("{energy} J: the first work is not coarse cells");
        };
        let MapAnswer::Coarse(got) = answer(&r.grid, &r.work) else {
            panic!("{energy} J: not a coarse answer");
        };
        let cfg = map_config(&r.grid);
        let mut stable = 0;
        for (job, got) in jobs.iter().zip(&got) {
            assert_eq!(got.cell, coarse_cell(job, &cfg), "{energy} J: {job:?}");
            let p = r.grid.params(
                ((job.alpha_deg - 66.0) / 0.25).round() as usize,
                ((job.k - 8000.0) / 250.0).round() as usize,
                0,
            );
            assert_eq!(
                got.scan,
                scan_cell(&p, &map_settings(), &Guess::default()),
                "{energy} J: {job:?}"
            );
            stable += usize::from(got.scan.stable);
        }
        assert!(stable > 0, "{energy} J: no stable cell to compare");
    }
}
