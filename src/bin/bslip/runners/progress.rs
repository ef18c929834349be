//! How a long computation reports its progress on stderr.

use std::time::{Duration, Instant};

/// How a scan reports its progress on stderr.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Progress {
    /// Nothing (`bslip scan` into a file or pipe).
    Quiet,
    /// One line rewritten in place (a terminal).
    Terminal,
    /// A line at most every [`LINE_EVERY`] and one at the end (the figures
    /// into a file or pipe: a log shows that a long scan is alive).
    Lines,
}

/// Most time between two progress lines of [`Progress::Lines`].
pub const LINE_EVERY: Duration = Duration::from_secs(5);

/// When a progress line is due: the first at once, then one per
/// [`LINE_EVERY`].
#[derive(Debug)]
pub struct Ticker {
    last: Option<Instant>,
    every: Duration,
}

impl Ticker {
    /// A ticker of lines `every` apart.
    pub fn new(every: Duration) -> Ticker {
        Ticker { last: None, every }
    }

    /// Whether a line is due at `now` (and if so, it counts as printed).
    pub fn due(&mut self, now: Instant) -> bool {
        let due = self
            .last
            .is_none_or(|t| now.duration_since(t) >= self.every);
        if due {
            self.last = Some(now);
        }
        due
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_progress_line_is_due_at_once_then_every_interval() {
        let t0 = Instant::now();
        let mut t = Ticker::new(LINE_EVERY);
        let at = |s: f64| t0 + Duration::from_secs_f64(s);
        let due: Vec<bool> = [0.0, 0.1, 4.9, 5.0, 5.1, 9.9, 10.0, 30.0]
            .iter()
            .map(|&s| t.due(at(s)))
            .collect();
        assert_eq!(due, [true, false, false, true, false, false, true, true]);
    }
}
