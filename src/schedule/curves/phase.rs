//! The phases of [`super::CurveFill`], and how much of each goes out in one message.

/// Where the map is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Coarse cells.
    Coarse,
    /// Segments of branches between coarse cells.
    Segments,
    /// The `round`-th round of traces.
    Traces {
        /// From 0.
        round: usize,
    },
    /// The `round`-th round of fine cells where the curves do not explain
    /// the cells known, or a region's class is in doubt.
    Fine {
        /// From 0.
        round: usize,
    },
    /// Complete: regions and curves.
    Done,
}

/// Most rounds of fine cells.
pub const MAX_FINE_ROUNDS: usize = 6;

/// Most items of each phase in one message.
const BATCH: [usize; 4] = [4, 12, 1, 8];

pub(super) fn batch_limit(p: Phase) -> usize {
    match p {
        Phase::Coarse => BATCH[0],
        Phase::Segments => BATCH[1],
        Phase::Traces { .. } => BATCH[2],
        Phase::Fine { .. } | Phase::Done => BATCH[3],
    }
}
