//! The basin of attraction, rows in parallel.

use bslip::model::plant::params::Params;
use bslip::model::studies::basin::{
    attractors_from, basin_row, Basin, BasinGrid, BasinSettings, Outcome,
};
use bslip::model::studies::scan::Guess;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The basin of `grid` at `p`: the model's attractors (with those Newton
/// verifies from `starts` where the search finds none), then the rows in
/// parallel (each row as `model::studies::basin::basin_row` computes it), a
/// progress line on stderr if `progress`.
pub fn compute(
    p: &Params,
    grid: &BasinGrid,
    settings: &BasinSettings,
    starts: &Guess,
    progress: bool,
) -> Basin {
    let attractors = attractors_from(p, &settings.solver, grid.gait, starts);
    let rows = grid.y.len();
    let done = AtomicUsize::new(0);
    let outcomes: Vec<Vec<Outcome>> = (0..rows)
        .into_par_iter()
        .map(|j| {
            let row = basin_row(p, grid, &attractors, settings, j);
            let n = done.fetch_add(1, Ordering::Relaxed) + 1;
            if progress {
                eprint!(
                    "\rbasin: {n}/{rows} rows ({:.0} %)",
                    100.0 * n as f64 / rows as f64
                );
            }
            row
        })
        .collect();
    if progress {
        eprintln!("\rbasin: {} cells                    ", grid.cells());
    }
    Basin {
        grid: *grid,
        attractors,
        outcomes: outcomes.concat(),
    }
}
