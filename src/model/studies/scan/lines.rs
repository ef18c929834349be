//! Scanning lines and grids: continuation along a line of α0, the two
//! phases of lines, and continuation across lines (a flood fill).

use super::cell::{Cell, Guess};
use super::decide::{
    cell_of, continue_missing, gaits, guess_of, merge, parts_at, parts_from_cell, Parts,
    ScanMethod, ScanSettings,
};
use super::grid::ScanGrid;
use crate::model::plant::params::Params;

/// A line of cells (normally one of [`ScanGrid::line`]: constant Es and k,
/// α0 ascending), computed in order with continuation from each cell to the
/// next, then backward into the cells left empty. `hints[i]`, if given,
/// adds guesses for cell `i` (e.g. from a coarser scan or the previous line).
pub fn scan_line(points: &[Params], hints: &[Guess], settings: &ScanSettings) -> Vec<Cell> {
    let mut parts: Vec<Parts> = Vec::with_capacity(points.len());
    let fullsearch = settings.method == ScanMethod::FullSearch;
    for (i, p) in points.iter().enumerate() {
        let mut guess = if fullsearch {
            Guess::default()
        } else {
            parts.last().map(guess_of).unwrap_or_default()
        };
        if let Some(h) = hints.get(i) {
            guess.walking.extend(&h.walking);
            guess.running.extend(&h.running);
        }
        parts.push(parts_at(p, settings, &guess));
    }
    if !fullsearch {
        for i in (0..points.len().saturating_sub(1)).rev() {
            let guess = guess_of(&parts[i + 1]);
            if !guess.is_empty() {
                continue_missing(&points[i], settings, &mut parts[i], &guess);
            }
        }
    }
    points
        .iter()
        .zip(&parts)
        .map(|(p, q)| cell_of(p, q))
        .collect()
}

/// Continuation across lines: in a slice of `cells` (row-major, `width`
/// cells per line, `points` the matching parameters), tries every cell that
/// lacks a gait from each 4-neighbour that has it, spreading from every
/// newly found cell, until nothing changes. Cells found by [`scan_line`]
/// are tried only from their neighbours in the other lines (their own line
/// has been tried). Returns the number of cells that changed.
pub fn refine(
    points: &[Params],
    cells: &mut [Cell],
    width: usize,
    settings: &ScanSettings,
) -> usize {
    if settings.method == ScanMethod::FullSearch || width == 0 || cells.len() != points.len() {
        return 0;
    }
    let (walk, run) = gaits(settings.gait);
    let n = cells.len();
    let lacks = |c: &Cell, g: &Guess| {
        (walk && !c.has_walking() && !g.walking.is_empty())
            || (run && !c.has_running() && !g.running.is_empty())
    };
    // (cell, whether its own line's neighbours are still to be tried).
    let mut queue: std::collections::VecDeque<(usize, bool)> = (0..n)
        .filter(|&i| cells[i].stable)
        .map(|i| (i, false))
        .collect();
    let mut changed = vec![false; n];
    while let Some((i, horizontal)) = queue.pop_front() {
        let guess = Guess::of(&cells[i]);
        let (row, col) = (i / width, i % width);
        let mut neighbours = Vec::with_capacity(4);
        if row > 0 {
            neighbours.push(i - width);
        }
        if i + width < n {
            neighbours.push(i + width);
        }
        if horizontal {
            if col > 0 {
                neighbours.push(i - 1);
            }
            if col + 1 < width && i + 1 < n {
                neighbours.push(i + 1);
            }
        }
        for j in neighbours {
            if !lacks(&cells[j], &guess) {
                continue;
            }
            let mut parts = parts_from_cell(&cells[j], settings.gait);
            if continue_missing(&points[j], settings, &mut parts, &guess) {
                // Keep what the cell had; add what continuation found.
                cells[j] = merge(&points[j], &cells[j], &parts);
                changed[j] = true;
                queue.push_back((j, true));
            }
        }
    }
    changed.iter().filter(|c| **c).count()
}

/// The lines of `grid` in two phases: first those at even k indices, then
/// the odd ones, which continue from the lines on either side
/// ([`line_hints`]). The lines of one phase are independent (parallel).
pub fn line_phases(grid: &ScanGrid) -> [Vec<usize>; 2] {
    let nk = grid.k().len();
    let (even, odd) = (0..grid.lines()).partition(|l| (l % nk).is_multiple_of(2));
    [even, odd]
}

/// Guesses for each cell of line `line` from the stable fixed points of the
/// cells next to it in k (same Es and α0) on the lines already scanned
/// (`scanned[l]`: line `l`'s cells, if scanned).
pub fn line_hints(grid: &ScanGrid, line: usize, scanned: &[Option<Vec<Cell>>]) -> Vec<Guess> {
    let nk = grid.k().len();
    let k = line % nk;
    let mut hints = vec![Guess::default(); grid.alpha().len()];
    let neighbours = [k.checked_sub(1), (k + 1 < nk).then_some(k + 1)];
    for other in neighbours.into_iter().flatten() {
        if let Some(Some(cells)) = scanned.get(line - k + other) {
            for (h, c) in hints.iter_mut().zip(cells) {
                h.add(c);
            }
        }
    }
    hints
}

/// Scans a whole grid sequentially: the lines by [`scan_line`] in the two
/// [`line_phases`], then each Es slice by [`refine`]. Cells are in line
/// order (Es, then k, then α0). The CLI does the same with each phase's
/// lines in parallel.
pub fn scan_grid(grid: &ScanGrid, settings: &ScanSettings) -> Vec<Cell> {
    let mut lines: Vec<Option<Vec<Cell>>> = vec![None; grid.lines()];
    for phase in line_phases(grid) {
        for line in phase {
            let hints = line_hints(grid, line, &lines);
            lines[line] = Some(scan_line(&grid.line(line), &hints, settings));
        }
    }
    let mut cells: Vec<Cell> = lines.into_iter().flatten().flatten().collect();
    refine_grid(grid, &mut cells, settings);
    cells
}

/// [`refine`] on each Es slice of a grid's `cells` (in line order).
pub fn refine_grid(grid: &ScanGrid, cells: &mut [Cell], settings: &ScanSettings) -> usize {
    let width = grid.alpha().len();
    let per_slice = width * grid.k().len();
    let mut changed = 0;
    for (e, slice) in cells.chunks_mut(per_slice).enumerate() {
        let points: Vec<Params> = (0..grid.k().len())
            .flat_map(|k| (0..width).map(move |a| grid.params(a, k, e)))
            .collect();
        changed += refine(&points, slice, width, settings);
    }
    changed
}
