//! A recorded stretch of the hybrid motion that can be evaluated at any time.

use super::dynamics::State;
use super::events::Contacts;
use super::hybrid::{EventRecord, Hybrid, SimError, SolverConfig, Stop};
use super::integrator::Dense;
use super::params::Params;

/// One piece: the continuous extension on `[t0, t1]` under fixed contacts.
#[derive(Clone, Copy, Debug)]
pub struct Segment {
    /// Start (s).
    pub t0: f64,
    /// End (s).
    pub t1: f64,
    /// Contacts on the piece.
    pub contacts: Contacts,
    dense: Dense,
}

/// Pieces of trajectory in time order, and the events between them.
#[derive(Clone, Debug, Default)]
pub struct Trajectory {
    /// The pieces.
    pub segments: Vec<Segment>,
    /// The events, in order.
    pub events: Vec<EventRecord>,
}

impl Trajectory {
    /// Records `events` events from `state` (time 0) under `contacts`, with
    /// `handled` counting as just happened; stops early at a terminal event
    /// or at `t_limit`.
    pub fn record(
        p: &Params,
        cfg: &SolverConfig,
        state: State,
        contacts: Contacts,
        handled: Option<super::events::EventKind>,
        events: usize,
        t_limit: f64,
    ) -> Result<Trajectory, SimError> {
        let mut h = Hybrid::new(*p, *cfg, state, contacts, handled);
        let mut tr = Trajectory::default();
        while tr.events.len() < events && !h.ended() {
            let segs = &mut tr.segments;
            let stop = h.run_until(
                t_limit,
                Some(&mut |piece| {
                    if piece.t_end > piece.t_start {
                        segs.push(Segment {
                            t0: piece.t_start,
                            t1: piece.t_end,
                            contacts: piece.contacts,
                            dense: piece.dense(),
                        });
                    }
                }),
            )?;
            match stop {
                Stop::Event(e) => tr.events.push(e),
                Stop::Reached => break,
            }
        }
        Ok(tr)
    }

    /// The state and contacts at time `t` (clamped to the recorded range).
    /// At an event's instant the piece before it is used.
    pub fn at(&self, t: f64) -> Option<(State, Contacts)> {
        let first = self.segments.first()?;
        let last = self.segments.last()?;
        let t = t.clamp(first.t0, last.t1);
        let i = self.segments.partition_point(|s| s.t1 < t);
        let seg = self.segments.get(i).unwrap_or(last);
        Some((State::from_array(seg.dense.eval(t)), seg.contacts))
    }

    /// The first event of `kind` at or after time `after`.
    pub fn find(&self, kind: super::events::EventKind, after: f64) -> Option<&EventRecord> {
        self.events
            .iter()
            .find(|e| e.kind == kind && e.time >= after)
    }
}
