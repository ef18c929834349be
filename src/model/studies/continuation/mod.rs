//! Numerical continuation of gaits: how a fixed point of an apex return map
//! moves as a parameter moves, where it changes — a fold, a period
//! doubling, a Neimark–Sacker point, a branch point where the symmetric
//! and asymmetric gaits exchange stability, or the end of the branch
//! where a step stops existing — and the curves in (α0, k) along which
//! each change persists: the exact boundaries of the paper's figure 4.
//! `docs/continuation.md` explains the method.
//!
//! Pure: no I/O, no clock, no threads. The boundaries are independent
//! jobs (coarse cells, one trace per seed, merging) that callers run in
//! parallel (the CLI with rayon, the page with its Web Workers).

mod boundaries;
mod branch;
mod change;
mod config;
mod curve;
mod detect;
mod edge_curve;
mod end;
mod linear;
mod locate;
mod margin;
mod mirror;
mod on_full;
mod period_two;
mod plane_curve;
mod problem;
mod record;
mod report;
mod system;
mod test_curve;
mod test_functions;
mod tracer;
mod words;

pub use boundaries::{
    boundaries, coarse_cell, coarse_jobs, coarse_params, distance_to, first_of_each, is_seed,
    join_seed, merge, segment_jobs, trace_seed, trace_seed_half, trace_segment, uncovered,
    Boundaries, BoundariesConfig, CellJob, CoarseCell, SegmentJob, MAX_ROUNDS, ON_CURVE,
    PLANE_K_UNIT,
};
pub use branch::{Continuation, Start, SYMMETRIC_START};
pub use change::{Change, ChangeKind, EndCause};
pub use config::ContinuationConfig;
pub use curve::{
    join_halves, trace_curve, trace_half, Curve, CurveEnd, CurveError, CurveHalf, CurvePoint, Way,
    Window,
};
pub use end::{locate_margin_end, MarginEnd, NoMarginEnd};
pub use margin::Margin;
pub use mirror::mirror_offset;
pub use period_two::period_two_branch;
pub use problem::{scale, Eval, EvalError, Orbit, Period, Problem};
pub use record::{ends_with, Branch, BranchPoint, BranchStop, ContinuationError};
pub use report::{params_at, point_summary};
pub use system::{CurveTest, EDGE_INSIDE};
pub use test_functions::{TestKind, TestValues};
pub use words::{end_words, sentence, value_text};
