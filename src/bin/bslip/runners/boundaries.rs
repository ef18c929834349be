//! The stability and existence boundaries of a window, each phase's jobs
//! in parallel.

use crate::failure::Failure;
use bslip::model::studies::continuation::{
    coarse_cell, coarse_jobs, first_of_each, join_seed, merge, segment_jobs, trace_seed_half,
    trace_segment, uncovered, Boundaries, BoundariesConfig, Change, CoarseCell, Curve, CurveHalf,
    Way, MAX_ROUNDS,
};
use rayon::prelude::*;

/// Every boundary of `cfg`: each phase's jobs in parallel.
pub fn compute(cfg: &BoundariesConfig, progress: bool) -> Result<Boundaries, Failure> {
    let jobs = coarse_jobs(cfg).map_err(|e| Failure::Usage(format!("invalid window: {e}")))?;
    let note = |text: String| {
        if progress {
            eprint!("\rboundaries: {text}          ");
        }
    };
    note(format!("{} coarse cells…", jobs.len()));
    let cells: Vec<CoarseCell> = jobs.par_iter().map(|j| coarse_cell(j, cfg)).collect();
    let segments = segment_jobs(&cells, cfg);
    note(format!("{} segments…", segments.len()));
    let seeds: Vec<Change> = segments
        .par_iter()
        .flat_map_iter(|j| trace_segment(j, cfg))
        .collect();
    let mut curves: Vec<Curve> = Vec::new();
    let mut tried: Vec<Change> = Vec::new();
    for round in 0..MAX_ROUNDS {
        let todo = first_of_each(uncovered(&seeds, &curves, &tried));
        if todo.is_empty() {
            break;
        }
        note(format!("round {}: {} curves…", round + 1, todo.len()));
        // Each curve's two halves at once (`trace_seed`'s curve, joined).
        let halves: Vec<(&Change, Way)> = todo
            .iter()
            .flat_map(|s| Way::BOTH.map(|w| (s, w)))
            .collect();
        let halves: Vec<Option<CurveHalf>> = halves
            .par_iter()
            .map(|&(s, w)| trace_seed_half(s, cfg, w))
            .collect();
        let traced: Vec<Curve> = todo
            .iter()
            .zip(halves.chunks(2))
            .filter_map(|(s, h)| join_seed(s, cfg, h[0].clone(), h[1].clone()))
            .collect();
        curves.extend(traced);
        tried.extend(todo);
    }
    let curves = merge(curves);
    if progress {
        eprintln!(
            "\rboundaries: {} curves from {} seeds          ",
            curves.len(),
            seeds.len()
        );
    }
    Ok(Boundaries {
        config: *cfg,
        cells,
        seeds,
        curves,
    })
}
