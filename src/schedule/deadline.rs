//! [`Watch`]: deadlines for requests to workers, as pure logic over times
//! the caller passes in (ms). A worker that misses one is taken for dead:
//! the caller terminates and replaces it (`src/web/workers/`).
//!
//! Each request waits under a [`Budget`]: a limit on its whole time, scaled
//! by the caller to its work, and, for requests whose worker sends
//! heartbeats while it computes (long fills), a limit on silence: the time
//! without a word from the worker (a heartbeat or the reply). A worker that
//! closed itself, was killed, or hangs says nothing, so a fill notices it
//! within the silence limit, not the whole budget.
//!
//! Time the caller itself did not run (a background tab, a main thread
//! busy elsewhere: its frames and message handlers paused alike) is not
//! the worker's fault: [`Watch::tick`] sees such a gap between two calls
//! and moves every clock on by it, so no deadline passes in it.

/// How long a request may take (ms).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Budget {
    /// The most time from posting to the reply.
    pub total_ms: f64,
    /// The most time without a heartbeat or the reply; None when the
    /// worker sends no heartbeats for this kind of request.
    pub silence_ms: Option<f64>,
}

impl Budget {
    /// A budget of `total_ms` in all, no heartbeats expected.
    pub fn total(total_ms: f64) -> Budget {
        Budget {
            total_ms,
            silence_ms: None,
        }
    }

    /// A budget of `total_ms` in all and at most `silence_ms` between
    /// heartbeats.
    pub fn with_heartbeat(total_ms: f64, silence_ms: f64) -> Budget {
        Budget {
            total_ms,
            silence_ms: Some(silence_ms),
        }
    }

    /// Both limits times `factor` (a test's shorter deadlines).
    pub fn scaled(self, factor: f64) -> Budget {
        Budget {
            total_ms: self.total_ms * factor,
            silence_ms: self.silence_ms.map(|s| s * factor),
        }
    }
}

/// Which limit a request missed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Missed {
    /// Its whole budget passed without the reply.
    Total,
    /// Its worker said nothing for longer than the silence limit.
    Silence,
}

/// A request past its deadline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overdue {
    /// The worker.
    pub slot: usize,
    /// The request's id.
    pub id: u64,
    /// The limit it missed.
    pub missed: Missed,
    /// How long it waited (ms), not counting the caller's own gaps.
    pub waited_ms: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Wait {
    slot: usize,
    id: u64,
    posted: f64,
    heard: f64,
    budget: Budget,
}

/// The deadlines of the requests in flight, each by its worker's slot and
/// an id unique among that worker's requests; see the module
/// documentation.
#[derive(Clone, Debug, Default)]
pub struct Watch {
    waits: Vec<Wait>,
    /// When the caller last called [`Watch::tick`].
    last_tick: Option<f64>,
}

/// A gap between two ticks longer than this (ms) was the caller's own.
pub const GAP_MS: f64 = 1000.0;

impl Watch {
    /// Nothing waited for.
    pub fn new() -> Watch {
        Watch::default()
    }

    /// Request `id` was posted to worker `slot` at `now` under `budget`
    /// (a request with the same slot and id waits again from now).
    pub fn wait(&mut self, slot: usize, id: u64, now: f64, budget: Budget) {
        self.done(slot, id);
        self.waits.push(Wait {
            slot,
            id,
            posted: now,
            heard: now,
            budget,
        });
    }

    /// Worker `slot` sent a heartbeat at `now`: it is alive, for every
    /// request it holds. False if nothing of it is waited for.
    pub fn heard(&mut self, slot: usize, now: f64) -> bool {
        let mut any = false;
        for w in self.waits.iter_mut().filter(|w| w.slot == slot) {
            w.heard = w.heard.max(now);
            any = true;
        }
        any
    }

    /// Worker `slot` answered request `id`: it is no longer waited for.
    /// False if it was not.
    pub fn done(&mut self, slot: usize, id: u64) -> bool {
        let before = self.waits.len();
        self.waits.retain(|w| !(w.slot == slot && w.id == id));
        self.waits.len() != before
    }

    /// Forgets every request of worker `slot` (it was terminated).
    pub fn clear(&mut self, slot: usize) {
        self.waits.retain(|w| w.slot != slot);
    }

    /// Whether anything of worker `slot` is waited for.
    pub fn is_waiting(&self, slot: usize) -> bool {
        self.waits.iter().any(|w| w.slot == slot)
    }

    /// The caller runs at `now`: a gap since its last tick longer than
    /// [`GAP_MS`] is excused (every clock moves on by it).
    pub fn tick(&mut self, now: f64) {
        if let Some(last) = self.last_tick {
            let gap = now - last;
            if gap > GAP_MS {
                for w in &mut self.waits {
                    w.posted += gap;
                    w.heard += gap;
                }
            }
        }
        self.last_tick = Some(now);
    }

    /// The requests past a deadline at `now`, each once: they are no
    /// longer waited for.
    pub fn overdue(&mut self, now: f64) -> Vec<Overdue> {
        let mut out = Vec::new();
        self.waits.retain(|w| {
            let missed = if now - w.posted > w.budget.total_ms {
                Some(Missed::Total)
            } else if w.budget.silence_ms.is_some_and(|s| now - w.heard > s) {
                Some(Missed::Silence)
            } else {
                None
            };
            match missed {
                Some(missed) => {
                    out.push(Overdue {
                        slot: w.slot,
                        id: w.id,
                        missed,
                        waited_ms: now - w.posted,
                    });
                    false
                }
                None => true,
            }
        });
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_reply_in_time_is_never_overdue() {
        let mut w = Watch::new();
        w.wait(0, 1, 0.0, Budget::total(100.0));
        assert!(w.overdue(99.0).is_empty());
        assert!(w.done(0, 1));
        assert!(!w.done(0, 1), "answered once");
        assert!(w.overdue(1e9).is_empty());
    }

    #[test]
    fn the_whole_budget_is_a_limit_even_with_heartbeats() {
        let mut w = Watch::new();
        w.wait(1, 7, 0.0, Budget::with_heartbeat(1000.0, 300.0));
        for t in (100..1000).step_by(100) {
            assert!(w.heard(1, t as f64));
            assert!(w.overdue(t as f64).is_empty(), "alive at {t}");
        }
        let o = w.overdue(1000.5);
        assert_eq!(o.len(), 1);
        assert_eq!((o[0].slot, o[0].id, o[0].missed), (1, 7, Missed::Total));
        assert!(w.overdue(2000.0).is_empty(), "reported once");
    }

    #[test]
    fn silence_is_noticed_before_the_whole_budget() {
        let mut w = Watch::new();
        w.wait(0, 1, 0.0, Budget::with_heartbeat(60_000.0, 500.0));
        w.wait(1, 2, 0.0, Budget::with_heartbeat(60_000.0, 500.0));
        w.heard(1, 400.0);
        let o = w.overdue(600.0);
        assert_eq!(o.len(), 1, "{o:?}");
        assert_eq!((o[0].slot, o[0].missed), (0, Missed::Silence));
        assert!(w.is_waiting(1));
        // No heartbeats expected: silence does not count.
        w.wait(2, 3, 0.0, Budget::total(5000.0));
        assert!(w.overdue(4000.0).iter().all(|o| o.slot != 2));
    }

    #[test]
    fn a_heartbeat_speaks_for_every_request_of_its_worker_only() {
        let mut w = Watch::new();
        w.wait(0, 1, 0.0, Budget::with_heartbeat(1e6, 100.0));
        w.wait(0, 2, 0.0, Budget::with_heartbeat(1e6, 100.0));
        w.wait(1, 3, 0.0, Budget::with_heartbeat(1e6, 100.0));
        assert!(!w.heard(5, 50.0), "unknown worker");
        w.heard(0, 90.0);
        let o = w.overdue(150.0);
        assert_eq!(o.iter().map(|o| o.id).collect::<Vec<_>>(), [3]);
        w.clear(0);
        assert!(!w.is_waiting(0));
        assert!(w.overdue(1e5).is_empty());
    }

    #[test]
    fn the_callers_own_gaps_are_excused() {
        let mut w = Watch::new();
        w.tick(0.0);
        w.wait(0, 1, 0.0, Budget::with_heartbeat(2000.0, 500.0));
        w.tick(100.0);
        w.heard(0, 100.0);
        // The tab was in the background for 10 s: no frame, no message.
        w.tick(10_100.0);
        assert!(
            w.overdue(10_100.0).is_empty(),
            "the gap is not the worker's"
        );
        // But silence after the gap counts.
        w.tick(10_400.0);
        w.tick(10_700.0);
        let o = w.overdue(10_700.0);
        assert_eq!(o.len(), 1);
        assert_eq!(o[0].missed, Missed::Silence);
        assert_eq!(o[0].waited_ms, 700.0, "the gap is not counted as waiting");
    }

    #[test]
    fn budgets_scale_for_tests() {
        let b = Budget::with_heartbeat(1000.0, 100.0).scaled(0.5);
        assert_eq!(b, Budget::with_heartbeat(500.0, 50.0));
        assert_eq!(Budget::total(10.0).scaled(3.0), Budget::total(30.0));
    }
}
