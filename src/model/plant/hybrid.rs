//! The event-driven integrator of the hybrid system.
//!
//! [`Hybrid`] integrates the continuous dynamics with [`Method`] (DOP853 by default) and, after
//! each accepted step, looks for guard crossings of the armed events (those
//! with an entry in [`transition`]) on the step's dense output. The earliest
//! crossing is located by a bracketing root finder (Illinois) to
//! [`SolverConfig::event_tol`], the state there is taken from the
//! interpolant, the reset is applied and integration restarts from the event.
//! A handled guard is set to the sign it has after its crossing, so the event
//! does not fire again at the instant it was handled.

use super::dynamics::{derivative, State};
use super::events::{
    apply, guard, guard_reads, transition, Contacts, Direction, EventKind, Phase, Reset,
};
use super::integrator::{Dense, IntegratorError, Method, Span, Stepper, Tolerances, Vec4};
use super::params::Params;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Numerical settings shared by every simulation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolverConfig {
    /// Relative and absolute tolerance of the integrator.
    pub tol: f64,
    /// Largest integrator step, in units of the time scale sqrt(l0/g).
    pub max_step: f64,
    /// Width (s) to which event times are located.
    pub event_tol: f64,
    /// Most integrator steps one simulation may take (bounded work).
    pub max_steps: u64,
    /// The Runge–Kutta pair.
    pub method: Method,
}

impl Default for SolverConfig {
    fn default() -> Self {
        SolverConfig {
            tol: 1e-12,
            max_step: 0.05,
            event_tol: 1e-13,
            max_steps: 200_000,
            method: Method::Dop853,
        }
    }
}

impl SolverConfig {
    /// The same settings with tolerance `tol`.
    pub fn with_tol(self, tol: f64) -> SolverConfig {
        SolverConfig { tol, ..self }
    }
}

/// Why a simulation could not continue.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum SimError {
    /// The integrator failed.
    Integrator(IntegratorError),
    /// More than [`SolverConfig::max_steps`] steps were needed.
    WorkLimit {
        /// Simulated time (s) reached.
        t: f64,
    },
    /// The simulation already ended at a terminal event.
    Ended,
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Integrator(e) => write!(f, "integration failed: {e}"),
            SimError::WorkLimit { t } => write!(f, "work limit reached at t = {t} s"),
            SimError::Ended => write!(f, "the simulation has ended"),
        }
    }
}

impl std::error::Error for SimError {}

impl From<IntegratorError> for SimError {
    fn from(e: IntegratorError) -> Self {
        SimError::Integrator(e)
    }
}

/// An event as it happened.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EventRecord {
    /// What happened.
    pub kind: EventKind,
    /// When (s).
    pub time: f64,
    /// The COM state at that instant.
    pub state: State,
    /// Phase before the event.
    pub phase_before: Phase,
    /// Contacts after the reset.
    pub contacts: Contacts,
}

/// Why [`Hybrid::run_until`] returned.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stop {
    /// An event happened (the simulation stands just after it).
    Event(EventRecord),
    /// The requested time was reached.
    Reached,
}

/// A piece of trajectory `[t_start, t_end]` inside one integrator step, under fixed contacts.
#[derive(Clone, Copy, Debug)]
pub struct Piece {
    /// The step.
    pub span: Span,
    /// Start of the piece (s).
    pub t_start: f64,
    /// End of the piece (s): the step's end, or the event that cut it.
    pub t_end: f64,
    /// Contacts during the piece.
    pub contacts: Contacts,
    params: Params,
}

impl Piece {
    /// The step's continuous extension (costs three evaluations with DOP853).
    pub fn dense(&self) -> Dense {
        let (p, feet) = (self.params, self.contacts.feet);
        self.span.dense(&|s: &Vec4| derivative(&p, &feet, s))
    }
}

const N_EVENTS: usize = EventKind::ALL.len();

/// The hybrid system being integrated.
#[derive(Clone, Debug)]
pub struct Hybrid {
    params: Params,
    cfg: SolverConfig,
    stepper: Stepper,
    contacts: Contacts,
    guards: [f64; N_EVENTS],
    /// Which events have an entry in the transition table under `contacts`.
    armed: [bool; N_EVENTS],
    ended: bool,
}

impl Hybrid {
    /// Starts at `state` (time 0) with `contacts`. `handled` is an event that
    /// counts as having just happened (e.g. the apex a step starts from).
    pub fn new(
        params: Params,
        cfg: SolverConfig,
        state: State,
        contacts: Contacts,
        handled: Option<EventKind>,
    ) -> Hybrid {
        let y = state.to_array();
        let f = derivative(&params, &contacts.feet, &y);
        let ts = params.time_scale();
        let tol = Tolerances::new(cfg.tol, cfg.max_step * ts);
        // First trial step: a small fraction of the time scale; the controller adapts.
        let stepper = Stepper::new(cfg.method, 0.0, y, f, 1e-3 * ts, tol);
        let mut h = Hybrid {
            params,
            cfg,
            stepper,
            contacts,
            guards: [0.0; N_EVENTS],
            armed: [false; N_EVENTS],
            ended: false,
        };
        h.refresh_guards(&y, handled);
        h
    }

    fn refresh_guards(&mut self, y: &Vec4, handled: Option<EventKind>) {
        let phase = self.contacts.phase();
        for e in EventKind::ALL {
            self.armed[e.index()] = transition(phase, e, &self.contacts).is_some();
        }
        for e in EventKind::ALL {
            self.guards[e.index()] = guard(e, &self.params, &self.contacts, y);
        }
        if let Some(e) = handled {
            self.guards[e.index()] = e.direction().after();
        }
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.stepper.t()
    }
    /// Moves the clock to `t` without changing the state (for a run that
    /// continues another one).
    pub fn set_time(&mut self, t: f64) {
        let y = self.stepper.y();
        let f = derivative(&self.params, &self.contacts.feet, &y);
        self.stepper.restart(t, y, f);
    }
    /// Current COM state.
    pub fn state(&self) -> State {
        State::from_array(self.stepper.y())
    }
    /// Current contacts.
    pub fn contacts(&self) -> Contacts {
        self.contacts
    }
    /// Current phase.
    pub fn phase(&self) -> Phase {
        self.contacts.phase()
    }
    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }
    /// True after a terminal event.
    pub fn ended(&self) -> bool {
        self.ended
    }
    /// Integrator steps taken (accepted, rejected).
    pub fn work(&self) -> (u64, u64) {
        (self.stepper.accepted, self.stepper.rejected)
    }

    /// Integrates until the next event or until `t_limit`, handing every
    /// piece of trajectory to `observe`.
    pub fn run_until<O: FnMut(&Piece)>(
        &mut self,
        t_limit: f64,
        observe: &mut O,
    ) -> Result<Stop, SimError> {
        if self.ended {
            return Err(SimError::Ended);
        }
        loop {
            let t0 = self.stepper.t();
            if t0 >= t_limit {
                return Ok(Stop::Reached);
            }
            if self.stepper.accepted + self.stepper.rejected >= self.cfg.max_steps {
                return Err(SimError::WorkLimit { t: t0 });
            }
            let params = self.params;
            let feet = self.contacts.feet;
            let rhs = move |s: &Vec4| derivative(&params, &feet, s);
            let span = self.stepper.step(&rhs, t_limit - t0)?;
            let contacts = self.contacts;
            let piece = |t_end| Piece {
                span,
                t_start: t0,
                t_end,
                contacts,
                params,
            };
            match self.first_crossing(&span, &rhs) {
                None => {
                    observe(&piece(span.t1()));
                    for e in EventKind::ALL {
                        self.guards[e.index()] = guard(e, &params, &contacts, &span.y1);
                    }
                }
                Some((te, kind, y)) => {
                    observe(&piece(te));
                    let phase_before = contacts.phase();
                    let tr = transition(phase_before, kind, &contacts)
                        .expect("only armed events are located");
                    self.contacts = apply(tr.reset, &params, &contacts, &y);
                    debug_assert_eq!(self.contacts.phase(), tr.next);
                    let f = derivative(&params, &self.contacts.feet, &y);
                    self.stepper.restart(te, y, f);
                    self.refresh_guards(&y, Some(kind));
                    if tr.reset == Reset::Stop {
                        self.ended = true;
                    }
                    return Ok(Stop::Event(EventRecord {
                        kind,
                        time: te,
                        state: State::from_array(y),
                        phase_before,
                        contacts: self.contacts,
                    }));
                }
            }
        }
    }

    /// The earliest crossing of an armed guard inside `span`: its time, kind
    /// and state. Sign changes are screened on the end points and a cubic
    /// Hermite midpoint; only a step that shows one builds the continuous
    /// extension and locates the crossing on it.
    fn first_crossing<F: Fn(&Vec4) -> Vec4>(
        &self,
        span: &Span,
        rhs: &F,
    ) -> Option<(f64, EventKind, Vec4)> {
        let tm = span.t0 + 0.5 * span.h;
        self.crossing(span, &span.hermite(tm), None)?;
        let dense = span.dense(rhs);
        let (te, kind) = self.crossing(span, &dense.eval(tm), Some(&dense))?;
        Some((te, kind, dense.eval(te)))
    }

    /// The earliest crossing given the state `ym` at the step's midpoint.
    /// With `dense`, crossings are located on it; without, the first bracket
    /// found is returned (its start time), for screening.
    fn crossing(&self, span: &Span, ym: &Vec4, dense: Option<&Dense>) -> Option<(f64, EventKind)> {
        let tm = span.t0 + 0.5 * span.h;
        let mut best: Option<(f64, EventKind)> = None;
        for e in EventKind::ALL {
            if !self.armed[e.index()] {
                continue;
            }
            let dir = e.direction();
            let g0 = self.guards[e.index()];
            let gm = guard(e, &self.params, &self.contacts, ym);
            // The midpoint catches a guard that dips and recovers within a step.
            let bracket = if dir.crossed(g0, gm) {
                Some((span.t0, g0, tm, gm))
            } else {
                let g1 = guard(e, &self.params, &self.contacts, &span.y1);
                dir.crossed(gm, g1).then_some((tm, gm, span.t1(), g1))
            };
            let Some((a, ga, b, gb)) = bracket else {
                continue;
            };
            let Some(dense) = dense else {
                return Some((a, e));
            };
            if best.is_some_and(|(t, _)| t <= a) {
                continue;
            }
            let reads = guard_reads(e);
            let g = |t: f64| guard(e, &self.params, &self.contacts, &dense.eval_only(t, reads));
            let te = locate(&g, dir, (a, ga), (b, gb), self.cfg.event_tol);
            if best.is_none_or(|(t, _)| te < t) {
                best = Some((te, e));
            }
        }
        best
    }
}

/// Finds where `g` crosses zero in direction `dir` inside `[a, b]`, given
/// `g(a)` strictly before and `g(b)` after the crossing, to a bracket no wider
/// than `tol`. Returns the bracket's far end, where the crossing has happened.
/// Illinois variant of regula falsi with a bisection safeguard.
pub fn locate<G: Fn(f64) -> f64>(
    g: &G,
    dir: Direction,
    (mut a, mut ga): (f64, f64),
    (mut b, mut gb): (f64, f64),
    tol: f64,
) -> f64 {
    let mut side = 0i8;
    for it in 0..200 {
        if b - a <= tol || gb == 0.0 {
            break;
        }
        let mut c = if it % 4 == 3 {
            0.5 * (a + b)
        } else {
            b - gb * (b - a) / (gb - ga)
        };
        if !(c > a && c < b) {
            c = 0.5 * (a + b);
        }
        let gc = g(c);
        if dir.crossed(ga, gc) {
            b = c;
            gb = gc;
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            ga = gc;
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locate_finds_roots_in_both_directions() {
        let f = |t: f64| (t - 0.3).powi(3) + 0.01 * (t - 0.3);
        let r = locate(&f, Direction::Rising, (0.0, f(0.0)), (1.0, f(1.0)), 1e-14);
        assert!((r - 0.3).abs() < 1e-13, "{r}");
        assert!(f(r) >= 0.0);
        let g = |t: f64| -f(t);
        let r = locate(&g, Direction::Falling, (0.0, g(0.0)), (1.0, g(1.0)), 1e-14);
        assert!((r - 0.3).abs() < 1e-13);
        assert!(g(r) <= 0.0);
    }
}
