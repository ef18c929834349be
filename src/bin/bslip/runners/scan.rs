//! The parameter-domain scan over α0 × k (× Es), lines in parallel.

use crate::runners::progress::{Progress, Ticker, LINE_EVERY};
use bslip::model::studies::scan::{
    line_hints, line_phases, refine_grid, scan_line, Cell, ScanGrid, ScanSettings,
};
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// Scans `grid`: the lines of each phase in parallel, then continuation
/// across lines (as [`bslip::model::studies::scan::scan_grid`] does sequentially).
pub fn scan(grid: &ScanGrid, settings: &ScanSettings, progress: Progress) -> Vec<Cell> {
    let total = grid.lines();
    let done = AtomicUsize::new(0);
    let ticker = Mutex::new(Ticker::new(LINE_EVERY));
    let mut lines: Vec<Option<Vec<Cell>>> = vec![None; total];
    for phase in line_phases(grid) {
        let scanned: Vec<(usize, Vec<Cell>)> = phase
            .into_par_iter()
            .map(|line| {
                let hints = line_hints(grid, line, &lines);
                let cells = scan_line(&grid.line(line), &hints, settings);
                let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                let pct = 100.0 * n as f64 / total as f64;
                match progress {
                    Progress::Quiet => {}
                    Progress::Terminal => eprint!("\rscan: {n}/{total} lines ({pct:.0} %)"),
                    Progress::Lines => {
                        let due = ticker.lock().is_ok_and(|mut t| t.due(Instant::now()));
                        if due {
                            eprintln!("scan: {n}/{total} lines ({pct:.0} %)");
                        }
                    }
                }
                (line, cells)
            })
            .collect();
        for (line, cells) in scanned {
            lines[line] = Some(cells);
        }
    }
    let mut cells: Vec<Cell> = lines.into_iter().flatten().flatten().collect();
    match progress {
        Progress::Quiet => {}
        Progress::Terminal => eprint!("\rscan: continuing across lines…          "),
        Progress::Lines => eprintln!("scan: {total}/{total} lines; continuing across lines"),
    }
    refine_grid(grid, &mut cells, settings);
    let stable = cells.iter().filter(|c| c.stable).count();
    let line = format!(
        "scan: {} cells, {stable} with a stable fixed point",
        cells.len()
    );
    match progress {
        Progress::Quiet => {}
        Progress::Terminal => eprintln!("\r{line}"),
        Progress::Lines => eprintln!("{line}"),
    }
    cells
}
