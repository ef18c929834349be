//! Scheduling work for a pool of workers, as pure logic: no DOM, no
//! clock, no threads. It compiles for native and for wasm32 and is tested
//! natively (`cargo test`); the page's map (`src/web/panels/domains/`) only posts
//! what it is told to and hands back what its Web Workers answer.
//!
//! - [`mod@pool`]: [`Scheduler`], generic over the job: which job goes to which
//!   of N workers and in what order, at most one job per worker, what is in
//!   flight (each hand-out a [`Ticket`] whose id the reply echoes), results
//!   of an older generation dropped, a failed worker's job requeued for the
//!   others, progress. Jobs can be added while it runs ([`Scheduler::push`]),
//!   e.g. cells to refine where neighbouring results differ.
//! - [`mod@domains`]: [`DomainAxes`], the α0 × k slice at one Es, fine and
//!   coarse, and [`DomainCell`], a cell of the map as shown.
//! - [`mod@curves`]: [`CurveFill`], the page's α0 × k map, drawn from curves: the
//!   boundaries study's jobs (coarse cells, segments, traces) through the
//!   pool, then fine cells only where the curves do not explain the coarse
//!   cells, and every other cell labelled by its region.
//! - [`mod@deadline`]: [`Watch`], deadlines for requests to workers (a
//!   budget in all and a limit on silence between heartbeats), so that a
//!   worker that hangs or vanished is noticed and replaced.
//! - [`mod@latest`]: [`Latest`], requests of which only the latest counts
//!   (the page's analyses, the fixed-point worker's queue, the schedulers'
//!   generations).
//! - [`mod@basin`]: [`BasinFill`], a basin of attraction at one parameter set,
//!   in batches of cells, coarse first, then refined where neighbouring
//!   cells differ.
//! - [`mod@first`]: [`first()`], which of the map and the basin, sharing the
//!   workers, goes first: the map when its panel is in view and the return
//!   map's is not, else the basin.

pub mod basin;
pub mod curves;
pub mod deadline;
pub mod domains;
pub mod first;
pub mod latest;
pub mod pool;

pub use basin::{BasinFill, BatchRequest, Filled};
pub use curves::{CurveFill, MapAnswer, MapRequest, MapWork, Phase};
pub use deadline::{Budget, Missed, Overdue, Watch};
pub use domains::{DomainAxes, DomainCell, MAP_SLICE};
pub use first::{first, in_view, First};
pub use latest::Latest;
pub use pool::{Assignment, Progress, Reply, Scheduler, Ticket, WorkerState};
