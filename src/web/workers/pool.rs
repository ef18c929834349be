//! [`Pool`]: the Web Workers the α0 × k map and the basin share, with the
//! deadlines of what they compute.
//!
//! Which job goes to which worker is for the map's and the basin's
//! schedulers (`bslip::schedule`); the pool only posts, watches the
//! deadlines, and replaces a worker that started and then failed or missed
//! one (at most [`MAX_REPLACEMENTS`] times a slot, so that a fault that
//! kills every worker does not start new ones forever; a worker that never
//! started is not replaced, the next would not start either). The page
//! tells both schedulers of each [`Lost`] worker.

use super::budget;
use super::spawn::{self, post, spawn_worker, Reply};
use crate::state::protocol::{Asked, Request, Response};
use crate::state::words;
use bslip::i18n::Args;
use bslip::schedule::{Budget, Missed, Watch};
use web_sys::Worker;

/// The most replacements of one slot.
pub const MAX_REPLACEMENTS: u32 = 2;

/// The id under which a worker's start is waited for (hand-outs have ids ≥ 1).
const START: u64 = u64::MAX;

/// A worker that failed or missed a deadline.
#[derive(Clone, Debug, PartialEq)]
pub struct Lost {
    /// Its slot.
    pub slot: usize,
    /// Why, in words ("it did not answer for 4 s").
    pub reason: String,
    /// A new worker took its place (it is loading).
    pub replaced: bool,
}

/// Makes the worker of a slot, its replies going to the page with the slot.
pub type Spawner = Rc<dyn Fn(usize) -> Reply>;
use std::rc::Rc;

/// The pool; see the module documentation.
pub struct Pool {
    slots: Vec<Option<Worker>>,
    /// The slot's worker has announced readiness.
    started: Vec<bool>,
    replies: Spawner,
    replaced: Vec<u32>,
    watch: Watch,
    scale: f64,
}

/// The test hook's name of slot `i`'s worker.
fn role(i: usize) -> String {
    format!("map-{}", i + 1)
}

impl Pool {
    /// Starts `n` workers, the replies of slot i going to `replies(i)`;
    /// fewer if the browser refuses one (the slots are those that started).
    pub fn start(n: usize, replies: Spawner, now: f64) -> Pool {
        let mut p = Pool {
            slots: Vec::with_capacity(n),
            started: vec![false; n],
            replies,
            replaced: vec![0; n],
            watch: Watch::new(),
            scale: spawn::deadline_scale(),
        };
        for i in 0..n {
            let Some(w) = spawn_worker(&role(i), (p.replies)(i)) else {
                break;
            };
            p.wait_start(i, now);
            p.slots.push(Some(w));
        }
        p.replaced.truncate(p.slots.len());
        p.started.truncate(p.slots.len());
        p
    }

    fn wait_start(&mut self, i: usize, now: f64) {
        let b = Budget::total(budget::START_MS).scaled(self.scale);
        self.watch.wait(i, START, now, b);
    }

    /// Slots (workers started, or tried).
    pub fn len(&self) -> usize {
        self.slots.len()
    }

    /// True when no slot has a worker.
    pub fn is_empty(&self) -> bool {
        self.slots.iter().all(Option::is_none)
    }

    /// Slots with a worker now.
    pub fn running(&self) -> usize {
        self.slots.iter().filter(|w| w.is_some()).count()
    }

    /// Posts `req` to slot `i` under `budget` (nothing if it has no worker).
    pub fn post(&mut self, i: usize, req: &Request, now: f64, budget: Budget) {
        if let Some(Some(w)) = self.slots.get(i) {
            post(w, req);
            self.watch
                .wait(i, Asked::of(req).token(), now, budget.scaled(self.scale));
        }
    }

    /// Slot `i`'s worker announced readiness.
    pub fn ready(&mut self, i: usize) {
        self.watch.done(i, START);
        if let Some(s) = self.started.get_mut(i) {
            *s = true;
        }
    }

    /// Slot `i`'s worker sent a heartbeat.
    pub fn heard(&mut self, i: usize, now: f64) {
        self.watch.heard(i, now);
    }

    /// Slot `i`'s worker answered with `r`: the request it answers is no
    /// longer waited for.
    pub fn answered(&mut self, i: usize, r: &Response) {
        if let Some(a) = Asked::answered_by(r) {
            self.watch.done(i, a.token());
        }
    }

    /// Slot `i`'s worker failed for `reason`: it is terminated and, if it
    /// had started and the slot was not replaced too often, replaced. None
    /// if the slot had no worker (it failed already).
    pub fn fail(&mut self, i: usize, reason: &str, now: f64) -> Option<Lost> {
        let w = self.slots.get_mut(i)?.take()?;
        w.terminate();
        self.watch.clear(i);
        let mut replaced = false;
        if std::mem::take(&mut self.started[i]) && self.replaced[i] < MAX_REPLACEMENTS {
            self.replaced[i] += 1;
            if let Some(w) = spawn_worker(&role(i), (self.replies)(i)) {
                self.slots[i] = Some(w);
                self.wait_start(i, now);
                replaced = true;
            }
        }
        Some(Lost {
            slot: i,
            reason: reason.to_string(),
            replaced,
        })
    }

    /// Checks the deadlines at `now` (each frame): every worker past one
    /// fails ([`Pool::fail`]).
    pub fn check(&mut self, now: f64) -> Vec<Lost> {
        self.watch.tick(now);
        let mut lost = Vec::new();
        for late in self.watch.overdue(now) {
            let s = budget::secs(late.waited_ms);
            let why = match (late.id == START, late.missed) {
                (true, _) => words::ta("worker-reason-not-started", Args::new().str("seconds", s)),
                (false, Missed::Silence) => words::t("worker-reason-silent"),
                (false, Missed::Total) => {
                    words::ta("worker-reason-no-answer", Args::new().str("seconds", s))
                }
            };
            if let Some(l) = self.fail(late.slot, &why, now) {
                lost.push(l);
            }
        }
        lost
    }
}
