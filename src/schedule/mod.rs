//! Scheduling work for a pool of workers, as pure logic: no DOM, no
//! clock, no threads. It compiles for native and for wasm32 and is tested
//! natively (`cargo test`); the page's map (`src/web/map.rs`) only posts
//! what it is told to and hands back what its Web Workers answer.
//!
//! - [`mod@pool`]: [`Scheduler`], generic over the job: which job goes to which
//!   of N workers and in what order, at most one job per worker, what is in
//!   flight (each hand-out a [`Ticket`] whose id the reply echoes), results
//!   of an older generation dropped, a failed worker's job requeued for the
//!   others, progress. Jobs can be added while it runs ([`Scheduler::push`]),
//!   e.g. cells to refine where neighbouring results differ.
//! - [`mod@slice`]: [`SliceScan`], the page's α0 × k map at one Es: a coarse grid
//!   first, then the fine grid in the order of
//!   [`crate::model::studies::scan::line_phases`], each line with its
//!   continuation hints ([`crate::model::studies::scan::line_hints`] and the
//!   nearest coarse cell), the results kept per line.

pub mod pool;
pub mod refine;
pub mod slice;

pub use pool::{Assignment, Outcome, Progress, Scheduler, Ticket, WorkerState};
pub use refine::Refinement;
pub use slice::{CellsRequest, MapCell, SliceAxes, SliceScan};
