//! Parameter-domain scans: the paper's figure 4.
//!
//! Over a grid of α0 × k (× Es), each cell gets the class of its most stable
//! stable fixed point — none, walking with n vertical-force peaks (symmetric
//! or not), running — with the same semantics as the single-point analysis
//! ([`crate::model::studies::report::fixed_point_reports`] + [`crate::model::studies::report::best`], peaks and
//! symmetry from [`crate::model::studies::analysis::GaitSummary`]).
//!
//! Every cell gets the full search of the single-point analysis
//! ([`crate::model::maps::fixed_points::find_walking`], [`crate::model::maps::fixed_points::find_running`]; about 2 ms a cell), so wherever that
//! finds a stable fixed point the scan's answer is exactly
//! `bslip fixed-points`'. Where it finds none, **continuation** may add one:
//! Newton ([`crate::model::maps::fixed_points::polish_walking`], [`crate::model::maps::fixed_points::polish_running`]) from the stable fixed
//! points of neighbouring cells, each verified by Newton and the exact
//! Jacobian — the few cells on the domains' edges that no seed reaches.
//! One function states that rule for one parameter set,
//! [`cell_fixed_points`]: a cell ([`scan_cell`]), a point with its caller's
//! starts ([`fixed_points_at`], the page's readouts and `bslip
//! fixed-points --dx --y`) and a basin's attractors all go through it.
//! (Earlier versions skipped the search where every seed's iteration failed;
//! that was unsound, since Newton from a seed can reach a stable fixed point
//! whose basin holds no seed.)
//!
//! Along a line of cells ([`scan_line`]: constant Es and k, α0 ascending)
//! continuation runs forward, then backward into the cells the forward pass
//! left empty. A grid's lines run in two [`line_phases`]: lines at even k
//! indices, then the odd ones with guesses from the lines on either side
//! ([`line_hints`]); [`refine`] finally continues across lines (a flood fill
//! over each 2-D slice). [`scan_grid`] does all of it sequentially.
//! [`ScanMethod::FullSearch`] skips continuation (the reference). The tests
//! and `docs/reproduction.md` compare both methods cell by cell.
//!
//! Pure: no I/O, no clock, no threads. Callers parallelise over the lines of
//! a phase (the CLI with rayon, the page with Web Workers: a worker can take
//! `grid.line(i)` and its `line_hints` and return `scan_line`'s cells).

mod cell;
mod decide;
mod grid;
mod lines;
mod summary;

pub use cell::{Cell, CellClass, CellSource, Guess};
pub use decide::{
    cell_fixed_points, fixed_points_at, scan_cell, scan_cell_searched, ScanMethod, ScanSettings,
};
pub use grid::{Axis, AxisProblem, ScanError, ScanGrid, MAX_AXIS_VALUES, MAX_CELLS};
pub use lines::{line_hints, line_phases, refine, refine_grid, scan_grid, scan_line};
pub use summary::{speed_summary, SpeedSummary};
