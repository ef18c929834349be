//! The workers' deadlines, before a test's scale ([`super::spawn::deadline_scale`]).

use bslip::schedule::Budget;

/// From a worker's start to its `Ready` (ms): the module is handed over
/// compiled, so this is its instantiation, on a slow machine.
pub const START_MS: f64 = 20_000.0;
/// A fixed-point search of both gaits with the stance analyses (ms):
/// they take 3–100 ms in Chromium on a 2-core machine.
pub const ANALYSIS_MS: f64 = 6_000.0;
/// A branch over a slider's whole range, both ways from the fixed
/// point, with its changes located (ms): 0.1–2 s in Chromium on a
/// 2-core machine.
pub const BRANCH_MS: f64 = 30_000.0;
/// The most silence while a batch of cells is computed (ms): the worker
/// sends a heartbeat at least every 250 ms between cells.
pub const SILENCE_MS: f64 = 4_000.0;

/// A batch of `cells` map cells: a fixed part and 3 s a cell (a cell
/// takes 1–100 ms), heartbeats expected.
pub fn map_cells(cells: usize) -> Budget {
    Budget::with_heartbeat(30_000.0 + 3_000.0 * cells as f64, SILENCE_MS)
}

/// A batch of `cells` basin cells of at most `steps` steps each (a step
/// takes about 10–50 µs), heartbeats expected.
pub fn basin_cells(cells: usize, steps: u32) -> Budget {
    Budget::with_heartbeat(
        30_000.0 + 2.0 * cells as f64 * steps.max(1) as f64,
        SILENCE_MS,
    )
}

/// Seconds, as a notice says them.
pub fn secs(ms: f64) -> String {
    crate::state::text::fixed(ms / 1000.0, 0)
}
