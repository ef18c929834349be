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
//! - [`mod@refine`]: [`Refinement`], which cells of a fine grid to compute
//!   so that its class picture equals the full grid's: coarse cells first,
//!   then bisection along the coarse grid lines and tracing of the
//!   boundaries between classes; every other cell filled from its coarse
//!   block.
//! - [`mod@domains`]: [`DomainFill`], the page's α0 × k map at one Es: the
//!   cells a [`Refinement`] asks for, in batches to the workers, each cell
//!   with its continuation hints (the stable fixed points of its computed
//!   neighbours and of its coarse cell), the results and the picture.
//! - [`mod@curves`]: [`CurveFill`], the same map drawn from curves: the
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

pub mod basin;
pub mod curves;
pub mod deadline;
pub mod domains;
pub mod latest;
pub mod pool;
pub mod refine;

pub use basin::{BasinFill, BatchRequest, Filled};
pub use curves::{CurveFill, MapAnswer, MapRequest, MapWork, Phase};
pub use deadline::{Budget, Missed, Overdue, Watch};
pub use domains::{CellsRequest, DomainAxes, DomainCell, DomainFill};
pub use latest::Latest;
pub use pool::{Assignment, Progress, Reply, Scheduler, Ticket, WorkerState};
pub use refine::Refinement;
