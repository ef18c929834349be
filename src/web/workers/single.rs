//! [`SingleWorker`]: one worker for one kind of request: the fixed-point
//! searches ([`Role::FixedPoints`]) or the branches ([`Role::Branches`]).
//!
//! At most one request is in flight, and of the requests made meanwhile
//! only the latest is sent next, so a dragged slider never builds a queue.
//! Every request has a deadline (the role's, [`Role::budget_ms`]; the
//! start [`super::budget::START_MS`]). A worker that started and then misses a
//! deadline, or fails, is terminated and replaced, and the latest request
//! goes to the new one; if that one fails too, before it answered
//! anything, requests are answered on the main thread from then on. A
//! worker that never started is not replaced (the next would not start
//! either): the main thread takes over at once. Each such change is a
//! [`Fault`] for the page to tell.

use super::budget;
use super::spawn::{self, post, spawn_worker, Reply};
use crate::state::compute;
use crate::state::protocol::{Asked, Request, Response};
use crate::state::words;
use bslip::i18n::Args;
use bslip::schedule::{Budget, Latest, Watch};
use web_sys::Worker;

/// What a single worker computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// The fixed points of both gaits and their stance analyses.
    FixedPoints,
    /// A branch of fixed points as a parameter moves (the branches panel).
    Branches,
}

impl Role {
    /// Its name (the test hook's key, `bslipTestWorkerScript[role]`).
    pub fn name(self) -> &'static str {
        match self {
            Role::FixedPoints => "fixed-points",
            Role::Branches => "branches",
        }
    }

    /// The deadline of one request (ms).
    pub fn budget_ms(self) -> f64 {
        match self {
            Role::FixedPoints => budget::ANALYSIS_MS,
            Role::Branches => budget::BRANCH_MS,
        }
    }
}

/// The id under which a worker's start is waited for (requests have ids ≥ 1).
const START: u64 = u64::MAX;

/// What went wrong with the worker, and what became of it.
#[derive(Clone, Debug, PartialEq)]
pub enum Fault {
    /// It failed or missed a deadline (the reason): a new worker takes its
    /// place and is asked again.
    Replaced(String),
    /// It failed (the reason), before it started or after its
    /// replacement (`again`) failed too: the searches run on the main
    /// thread now. The page asks again.
    MainThread {
        /// What went wrong.
        reason: String,
        /// It was a replacement that failed.
        again: bool,
    },
}

enum Link {
    /// A Web Worker.
    Worker {
        worker: Worker,
        /// It has announced readiness.
        ready: bool,
        /// The request being computed.
        in_flight: Option<Box<Request>>,
        /// The latest request made meanwhile.
        queued: Latest<Box<Request>>,
    },
    /// No worker yet: it starts with the first request.
    Later,
    /// No worker: answered on the main thread.
    Local,
}

/// One worker of one role; see the module documentation.
pub struct SingleWorker {
    role: Role,
    link: Link,
    on_reply: Reply,
    watch: Watch,
    /// The current worker is a replacement that has answered nothing yet.
    on_trial: bool,
    scale: f64,
}

impl SingleWorker {
    /// Spawns the worker of `role`; `on_reply` receives its replies (and
    /// failures) later, from its message events. Without a worker,
    /// requests are answered on the main thread.
    pub fn spawn(role: Role, on_reply: Reply, now: f64) -> SingleWorker {
        let mut w = SingleWorker::later(role, on_reply);
        w.start(None, now);
        w
    }

    /// The worker of `role`, started by its first request (a panel that
    /// is never shown costs no worker).
    pub fn later(role: Role, on_reply: Reply) -> SingleWorker {
        SingleWorker {
            role,
            link: Link::Later,
            on_reply,
            watch: Watch::new(),
            on_trial: false,
            scale: spawn::deadline_scale(),
        }
    }

    /// Starts a worker (None: requests are answered on the main thread),
    /// with `queued` to send once it is ready.
    fn start(&mut self, retry: Option<Box<Request>>, now: f64) -> bool {
        match spawn_worker(self.role.name(), self.on_reply.clone()) {
            Some(worker) => {
                self.watch.wait(
                    0,
                    START,
                    now,
                    Budget::total(budget::START_MS).scaled(self.scale),
                );
                let mut queued = Latest::new();
                if let Some(r) = retry {
                    queued.hold(r);
                }
                self.link = Link::Worker {
                    worker,
                    ready: false,
                    in_flight: None,
                    queued,
                };
                true
            }
            None => {
                self.link = Link::Local;
                false
            }
        }
    }

    /// Sends `req`; when answered on the spot (no worker), returns the answer.
    pub fn send(&mut self, req: Request, now: f64) -> Option<Response> {
        if matches!(self.link, Link::Later) && self.start(Some(Box::new(req.clone())), now) {
            return None;
        }
        match &mut self.link {
            Link::Local | Link::Later => Some(compute::answer(req, dom_now, &mut |_| {})),
            Link::Worker {
                worker,
                ready,
                in_flight,
                queued,
            } => {
                if *ready && in_flight.is_none() {
                    post(worker, &req);
                    let b = Budget::total(self.role.budget_ms()).scaled(self.scale);
                    self.watch.wait(0, Asked::of(&req).token(), now, b);
                    *in_flight = Some(Box::new(req));
                } else {
                    queued.hold(Box::new(req));
                }
                None
            }
        }
    }

    /// Notes a reply (not a failure: [`SingleWorker::fail`]): frees the
    /// slot and sends the queued request, if any.
    pub fn on_response(&mut self, r: &Response, now: f64) {
        let Link::Worker {
            ready,
            in_flight,
            queued,
            ..
        } = &mut self.link
        else {
            return;
        };
        match r {
            Response::Ready => {
                *ready = true;
                self.watch.done(0, START);
            }
            Response::Analysis { .. } | Response::Branch { .. } => {
                let asked = Asked::answered_by(r);
                if in_flight.as_deref().map(Asked::of) == asked {
                    *in_flight = None;
                    self.watch.done(0, asked.map_or(0, Asked::token));
                    self.on_trial = false;
                }
            }
            Response::Working { .. } => {
                self.watch.heard(0, now);
            }
            Response::Map { .. } | Response::Basin { .. } | Response::WorkerFailed { .. } => {}
        }
        if let Some(req) = queued.take_waiting() {
            self.send(*req, now);
        }
    }

    /// The worker failed for `reason` (its error event, or a missed
    /// deadline): it is terminated, and replaced unless its replacement is
    /// what failed. What became of it; None when no worker ran.
    pub fn fail(&mut self, reason: &str, now: f64) -> Option<Fault> {
        let Link::Worker {
            worker,
            ready,
            in_flight,
            mut queued,
        } = std::mem::replace(&mut self.link, Link::Local)
        else {
            return None;
        };
        worker.terminate();
        self.watch.clear(0);
        // The latest request is asked again.
        let retry = queued.take_waiting().or(in_flight);
        if ready && !self.on_trial && self.start(retry, now) {
            self.on_trial = true;
            return Some(Fault::Replaced(reason.to_string()));
        }
        self.link = Link::Local;
        Some(Fault::MainThread {
            reason: reason.to_string(),
            again: self.on_trial,
        })
    }

    /// Checks the deadlines at `now` (each frame): a worker past one fails.
    pub fn check(&mut self, now: f64) -> Option<Fault> {
        self.watch.tick(now);
        let late = self.watch.overdue(now).into_iter().next()?;
        let seconds = Args::new().str("seconds", budget::secs(late.waited_ms));
        let why = if late.id == START {
            words::ta("worker-reason-not-started", seconds)
        } else {
            words::ta("worker-reason-no-answer", seconds)
        };
        self.fail(&why, now)
    }

    /// True when a worker computes off the main thread.
    pub fn is_worker(&self) -> bool {
        matches!(self.link, Link::Worker { .. })
    }
}

fn dom_now() -> f64 {
    crate::shell::dom::window()
        .performance()
        .map(|p| p.now())
        .unwrap_or(0.0)
}
