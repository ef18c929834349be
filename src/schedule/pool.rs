//! [`Scheduler`]: jobs for a pool of N workers, one job per worker at a
//! time, in queue order, by generation.
//!
//! A *generation* is one batch of work (one scan): [`Scheduler::restart`]
//! starts the next and forgets the queue of the last. Workers still busy
//! with an older generation's job finish it; its result is then
//! [`Reply::Stale`] and the worker takes the next job. Every hand-out is
//! a [`Ticket`] with its own id, which the worker's reply must echo: a reply
//! is matched to exactly one hand-out.
//!
//! A worker that fails (it crashed, or missed a deadline:
//! [`crate::schedule::deadline`]) gets no more work; its job goes first in
//! the queue for the others. A job on which the workers of
//! [`MAX_ATTEMPTS`] different slots failed is *abandoned*
//! ([`Scheduler::abandoned`]): the caller reports it rather than losing
//! worker after worker on it. (Failures in one slot alone say more about
//! that slot than about the job; its replacements are the caller's to
//! limit.) A failed worker can be replaced ([`Scheduler::replace`]): the
//! new one starts loading in its place.

use super::latest::Latest;
use std::collections::VecDeque;

/// One hand-out of a job.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Ticket<J> {
    /// Unique among the hand-outs of this scheduler (the reply echoes it).
    pub id: u32,
    /// The generation the job belongs to.
    pub generation: u32,
    /// The job.
    pub job: J,
    /// Earlier hand-outs of the job whose workers failed (0 the first time).
    pub attempt: u8,
    /// The slots whose workers failed on it before (bit i: slot i; slots
    /// from 16 on share bit 15).
    pub failed_on: u16,
}

/// A job on which the workers of this many different slots failed is
/// abandoned.
pub const MAX_ATTEMPTS: u32 = 2;

/// A job waiting, with its failures so far.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Waiting<J> {
    job: J,
    attempt: u8,
    failed_on: u16,
}

impl<J> Waiting<J> {
    fn new(job: J) -> Waiting<J> {
        Waiting {
            job,
            attempt: 0,
            failed_on: 0,
        }
    }
}

/// What a worker is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WorkerState<J> {
    /// Loading: not ready for work yet.
    Starting,
    /// Ready, without work.
    Idle,
    /// Computing a job.
    Busy(Ticket<J>),
    /// Gone (it could not load, crashed or missed a deadline): never given
    /// work again, unless replaced ([`Scheduler::replace`]).
    Failed,
}

/// A job handed to a worker: post `ticket.job` to worker `worker` with the
/// id `ticket.id`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Assignment<J> {
    /// The worker's index.
    pub worker: usize,
    /// The hand-out.
    pub ticket: Ticket<J>,
}

/// What became of a worker's reply.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reply<J> {
    /// The result of a job of the current generation: counts.
    Accepted(J),
    /// The result of an older generation's job: dropped.
    Stale(J),
    /// Not the reply to the worker's current ticket (or the worker is
    /// unknown, idle or failed): ignored, nothing changes.
    Unexpected,
}

/// How far the current generation is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Progress {
    /// Jobs accepted.
    pub done: usize,
    /// Jobs of the generation (queued at the restart, or pushed since).
    pub total: usize,
    /// Jobs of the generation being computed.
    pub in_flight: usize,
    /// Jobs waiting.
    pub queued: usize,
}

/// Hands out jobs of type `J` to N workers; see the module documentation.
#[derive(Clone, Debug)]
pub struct Scheduler<J> {
    workers: Vec<WorkerState<J>>,
    /// Jobs waiting, each with its failures so far.
    queue: VecDeque<Waiting<J>>,
    /// Jobs of the current generation abandoned after [`MAX_ATTEMPTS`].
    abandoned: Vec<J>,
    /// The generations: only the latest one's results count.
    generations: Latest<()>,
    generation: u32,
    next_ticket: u32,
    done: usize,
    total: usize,
}

impl<J: Copy> Scheduler<J> {
    /// A scheduler for `workers` workers, all [`WorkerState::Starting`],
    /// with nothing to do.
    pub fn new(workers: usize) -> Scheduler<J> {
        Scheduler {
            workers: vec![WorkerState::Starting; workers],
            queue: VecDeque::new(),
            abandoned: Vec::new(),
            generations: Latest::new(),
            generation: 0,
            next_ticket: 1,
            done: 0,
            total: 0,
        }
    }

    /// Starts the next generation with `jobs`, in this order; the queue of
    /// the last one is dropped. Returns the new generation.
    pub fn restart(&mut self, jobs: impl IntoIterator<Item = J>) -> u32 {
        self.generation = self.generations.issue();
        self.queue = jobs.into_iter().map(Waiting::new).collect();
        self.abandoned.clear();
        self.done = 0;
        self.total = self.queue.len();
        self.generation
    }

    /// Adds `job` to the end of the current generation's queue (e.g. a
    /// refinement that earlier results asked for).
    pub fn push(&mut self, job: J) {
        self.queue.push_back(Waiting::new(job));
        self.total += 1;
    }

    /// The current generation.
    pub fn generation(&self) -> u32 {
        self.generation
    }

    /// Worker `worker` has loaded and can take work (no effect on a
    /// worker that is busy or failed).
    pub fn ready(&mut self, worker: usize) {
        if let Some(w @ WorkerState::Starting) = self.workers.get_mut(worker) {
            *w = WorkerState::Idle;
        }
    }

    /// Gives every idle worker the next job, workers in index order; at
    /// most one job per worker is ever in flight.
    pub fn assign(&mut self) -> Vec<Assignment<J>> {
        let mut out = Vec::new();
        for (worker, state) in self.workers.iter_mut().enumerate() {
            if !matches!(state, WorkerState::Idle) {
                continue;
            }
            let Some(w) = self.queue.pop_front() else {
                break;
            };
            let ticket = Ticket {
                id: self.next_ticket,
                generation: self.generation,
                job: w.job,
                attempt: w.attempt,
                failed_on: w.failed_on,
            };
            self.next_ticket = self.next_ticket.wrapping_add(1).max(1);
            *state = WorkerState::Busy(ticket);
            out.push(Assignment { worker, ticket });
        }
        out
    }

    /// Worker `worker` replied to the hand-out `ticket_id`: it is idle
    /// again, and the result counts if its job is of the current generation.
    pub fn finish(&mut self, worker: usize, ticket_id: u32) -> Reply<J> {
        let Some(state) = self.workers.get_mut(worker) else {
            return Reply::Unexpected;
        };
        let WorkerState::Busy(t) = *state else {
            return Reply::Unexpected;
        };
        if t.id != ticket_id {
            return Reply::Unexpected;
        }
        *state = WorkerState::Idle;
        if t.generation == self.generation {
            self.done += 1;
            Reply::Accepted(t.job)
        } else {
            Reply::Stale(t.job)
        }
    }

    /// Worker `worker` failed: it gets no more work, and its job, if of the
    /// current generation, goes first in the queue for another worker, or,
    /// once workers of [`MAX_ATTEMPTS`] different slots failed on it, is
    /// abandoned. Returns false if it had failed already (or is unknown).
    pub fn fail(&mut self, worker: usize) -> bool {
        let Some(state) = self.workers.get_mut(worker) else {
            return false;
        };
        let was = std::mem::replace(state, WorkerState::Failed);
        match was {
            WorkerState::Failed => false,
            WorkerState::Busy(t) => {
                if t.generation == self.generation {
                    let failed_on = t.failed_on | 1 << worker.min(15);
                    if failed_on.count_ones() < MAX_ATTEMPTS {
                        self.queue.push_front(Waiting {
                            job: t.job,
                            attempt: t.attempt.saturating_add(1),
                            failed_on,
                        });
                    } else {
                        self.abandoned.push(t.job);
                    }
                }
                true
            }
            WorkerState::Starting | WorkerState::Idle => true,
        }
    }

    /// A new worker takes failed worker `worker`'s place: it is loading
    /// ([`WorkerState::Starting`]) until [`Scheduler::ready`]. False (and
    /// nothing changes) unless the worker had failed.
    pub fn replace(&mut self, worker: usize) -> bool {
        match self.workers.get_mut(worker) {
            Some(w @ WorkerState::Failed) => {
                *w = WorkerState::Starting;
                true
            }
            _ => false,
        }
    }

    /// The current generation's jobs abandoned, the workers of
    /// [`MAX_ATTEMPTS`] slots having failed on each, in order (they never
    /// complete).
    pub fn abandoned(&self) -> &[J] {
        &self.abandoned
    }

    /// What worker `worker` is doing (None for an unknown index).
    pub fn state(&self, worker: usize) -> Option<WorkerState<J>> {
        self.workers.get(worker).copied()
    }

    /// Number of workers.
    pub fn workers(&self) -> usize {
        self.workers.len()
    }

    /// Number of workers that have not failed.
    pub fn alive(&self) -> usize {
        self.workers
            .iter()
            .filter(|w| !matches!(w, WorkerState::Failed))
            .count()
    }

    /// The current generation's progress.
    pub fn progress(&self) -> Progress {
        let in_flight = self
            .workers
            .iter()
            .filter(|w| matches!(w, WorkerState::Busy(t) if t.generation == self.generation))
            .count();
        Progress {
            done: self.done,
            total: self.total,
            in_flight,
            queued: self.queue.len(),
        }
    }

    /// Every job of the current generation is done.
    pub fn is_complete(&self) -> bool {
        self.done == self.total
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ready(n: usize) -> Scheduler<u32> {
        let mut s = Scheduler::new(n);
        for i in 0..n {
            s.ready(i);
        }
        s
    }

    fn jobs(a: &[Assignment<u32>]) -> Vec<(usize, u32)> {
        a.iter().map(|a| (a.worker, a.ticket.job)).collect()
    }

    #[test]
    fn jobs_go_out_in_queue_order_one_per_idle_worker() {
        let mut s: Scheduler<u32> = Scheduler::new(3);
        s.restart([10, 11, 12, 13, 14]);
        // Nobody is ready: nothing goes out.
        assert!(s.assign().is_empty());
        s.ready(1);
        assert_eq!(jobs(&s.assign()), [(1, 10)]);
        s.ready(0);
        s.ready(2);
        assert_eq!(jobs(&s.assign()), [(0, 11), (2, 12)]);
        // Everyone is busy: asking again hands out nothing.
        assert!(s.assign().is_empty());
        assert_eq!(
            s.progress(),
            Progress {
                done: 0,
                total: 5,
                in_flight: 3,
                queued: 2
            }
        );
    }

    #[test]
    fn a_worker_never_holds_two_jobs() {
        let mut s = ready(2);
        s.restart(0..100);
        let mut held = [None::<u32>; 2];
        let mut order = Vec::new();
        for round in 0..200 {
            for a in s.assign() {
                assert!(held[a.worker].is_none(), "worker {} got two jobs", a.worker);
                held[a.worker] = Some(a.ticket.id);
                order.push(a.ticket.job);
            }
            // Worker round % 2 answers (if it holds a job).
            let w = round % 2;
            if let Some(id) = held[w].take() {
                assert!(matches!(s.finish(w, id), Reply::Accepted(_)));
            }
        }
        assert_eq!(order, (0..100).collect::<Vec<_>>());
        assert!(s.is_complete());
    }

    #[test]
    fn results_of_an_older_generation_are_dropped() {
        let mut s = ready(2);
        s.restart([1, 2, 3]);
        let first = s.assign();
        assert_eq!(jobs(&first), [(0, 1), (1, 2)]);
        // A new scan starts while both compute.
        let g = s.restart([7, 8]);
        assert_eq!(g, 2);
        assert!(s.assign().is_empty(), "busy workers finish first");
        assert_eq!(s.progress().in_flight, 0, "old jobs are not in flight");
        assert_eq!(s.finish(0, first[0].ticket.id), Reply::Stale(1));
        // The worker is free again and takes the new generation's work.
        assert_eq!(jobs(&s.assign()), [(0, 7)]);
        assert_eq!(s.finish(1, first[1].ticket.id), Reply::Stale(2));
        let next = s.assign();
        assert_eq!(jobs(&next), [(1, 8)]);
        assert_eq!(s.progress().done, 0);
        // The same reply twice, or a reply with another id, is ignored.
        let id = next[0].ticket.id;
        assert_eq!(s.finish(1, id + 100), Reply::Unexpected);
        assert_eq!(s.finish(1, id), Reply::Accepted(8));
        assert_eq!(s.finish(1, id), Reply::Unexpected);
        assert_eq!(s.finish(5, id), Reply::Unexpected);
        assert_eq!(s.progress().done, 1);
    }

    #[test]
    fn a_failed_workers_job_goes_to_another_worker_first() {
        let mut s = ready(2);
        s.restart([1, 2, 3, 4]);
        let a = s.assign();
        assert_eq!(jobs(&a), [(0, 1), (1, 2)]);
        assert!(s.fail(1));
        assert!(!s.fail(1), "a worker fails once");
        assert_eq!(s.alive(), 1);
        assert_eq!(s.state(1), Some(WorkerState::Failed));
        // Its reply, should one still come, is ignored.
        assert_eq!(s.finish(1, a[1].ticket.id), Reply::Unexpected);
        assert_eq!(s.finish(0, a[0].ticket.id), Reply::Accepted(1));
        // Job 2 comes before 3 and 4, and only worker 0 gets work.
        let mut order = Vec::new();
        loop {
            let a = s.assign();
            if a.is_empty() {
                break;
            }
            assert_eq!(a.len(), 1);
            assert_eq!(a[0].worker, 0);
            order.push(a[0].ticket.job);
            assert!(matches!(s.finish(0, a[0].ticket.id), Reply::Accepted(_)));
        }
        assert_eq!(order, [2, 3, 4]);
        assert!(s.is_complete());
        // A failed worker's job of an older generation is not requeued.
        let mut s = ready(1);
        s.restart([1]);
        s.assign();
        s.restart([5]);
        assert!(s.fail(0));
        assert_eq!(s.progress().queued, 1);
        assert_eq!(s.alive(), 0);
        assert!(s.assign().is_empty(), "nobody left to compute");
    }

    #[test]
    fn a_job_whose_workers_fail_twice_is_abandoned_not_retried_forever() {
        let mut s = ready(3);
        s.restart([1, 2]);
        let a = s.assign();
        assert_eq!(jobs(&a), [(0, 1), (1, 2)]);
        assert_eq!(a[0].ticket.attempt, 0);
        // Worker 0 dies on job 1: it goes to worker 2, a second attempt.
        assert!(s.fail(0));
        let b = s.assign();
        assert_eq!(jobs(&b), [(2, 1)]);
        assert_eq!(b[0].ticket.attempt, 1);
        assert!(s.abandoned().is_empty());
        // Worker 2 dies on it too: abandoned, nobody gets it again.
        assert!(s.fail(2));
        assert_eq!(s.abandoned(), [1]);
        assert!(s.assign().is_empty());
        assert_eq!(s.progress().queued, 0);
        assert_eq!(s.finish(1, a[1].ticket.id), Reply::Accepted(2));
        assert!(!s.is_complete(), "an abandoned job is not done");
        // A new generation forgets it.
        s.restart([3]);
        assert!(s.abandoned().is_empty());
    }

    #[test]
    fn failures_in_one_slot_alone_do_not_abandon_a_job() {
        let mut s = ready(2);
        s.restart([1, 2, 3]);
        let a = s.assign();
        assert_eq!(jobs(&a), [(0, 1), (1, 2)]);
        // Worker 0 stays busy; slot 1's worker and its replacements in
        // turn die on job 2.
        for round in 0..4 {
            assert!(s.fail(1));
            assert!(s.abandoned().is_empty(), "round {round}: one slot's fault");
            assert!(s.replace(1));
            s.ready(1);
            let b = s.assign();
            assert_eq!(jobs(&b), [(1, 2)]);
            assert_eq!(b[0].ticket.failed_on, 0b10);
            assert_eq!(b[0].ticket.attempt, round + 1);
        }
        // Another slot's failure on it as well abandons it.
        assert_eq!(s.finish(0, a[0].ticket.id), Reply::Accepted(1));
        assert!(s.fail(1));
        let c = s.assign();
        assert_eq!(jobs(&c), [(0, 2)]);
        assert!(s.fail(0));
        assert_eq!(s.abandoned(), [2]);
    }

    #[test]
    fn a_replaced_worker_loads_then_takes_work() {
        let mut s = ready(2);
        s.restart([1, 2, 3]);
        let a = s.assign();
        assert!(!s.replace(0), "only a failed worker is replaced");
        assert!(s.fail(0));
        assert!(s.replace(0));
        assert_eq!(s.state(0), Some(WorkerState::Starting));
        assert_eq!(s.alive(), 2);
        // The old worker's reply, should one come, is not the new one's.
        assert_eq!(s.finish(0, a[0].ticket.id), Reply::Unexpected);
        assert!(s.assign().is_empty(), "loading: no work yet");
        s.ready(0);
        let b = s.assign();
        assert_eq!(jobs(&b), [(0, 1)], "the lost job goes first");
        assert_eq!(b[0].ticket.attempt, 1);
        assert!(!s.replace(5));
    }

    #[test]
    fn completion_counts_pushed_jobs_too() {
        let mut s = ready(1);
        assert!(s.is_complete(), "nothing to do is done");
        s.restart([1]);
        assert!(!s.is_complete());
        let a = s.assign();
        // A result asks for a refinement: it comes after the queue.
        s.push(9);
        assert_eq!(s.finish(0, a[0].ticket.id), Reply::Accepted(1));
        assert!(!s.is_complete());
        let a = s.assign();
        assert_eq!(jobs(&a), [(0, 9)]);
        assert!(!s.is_complete(), "a job in flight is not done yet");
        assert_eq!(s.finish(0, a[0].ticket.id), Reply::Accepted(9));
        assert!(s.is_complete());
        assert_eq!(
            s.progress(),
            Progress {
                done: 2,
                total: 2,
                in_flight: 0,
                queued: 0
            }
        );
    }
}
