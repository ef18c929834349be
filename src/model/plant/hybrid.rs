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
    apply, guard, guard_rate, guard_reads, transition, Contacts, Direction, EventKind, Phase, Reset,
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
    /// piece of trajectory to `observe`, if given (without an observer no
    /// piece is built).
    ///
    /// The observer is a trait object, not a type parameter: with the
    /// integrator inlined this loop is about 25 kB of wasm, and one copy
    /// serves every caller (a call per accepted step costs nothing against
    /// the step's twelve right-hand sides).
    pub fn run_until(
        &mut self,
        t_limit: f64,
        mut observe: Option<&mut dyn FnMut(&Piece)>,
    ) -> Result<Stop, SimError> {
        if self.ended {
            return Err(SimError::Ended);
        }
        loop {
            let t0 = self.stepper.t();
            // A limit within rounding ahead is reached: an event located
            // that close before it (or a caller's target a few ulps on)
            // leaves nothing to integrate, and a step to it would fail as
            // too small (seen in WebKit at t = 0.007 s).
            if t0 >= t_limit || t_limit - t0 <= self.stepper.floor() {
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
                    if let Some(o) = observe.as_mut() {
                        o(&piece(span.t1()));
                    }
                    for e in EventKind::ALL {
                        self.guards[e.index()] = guard(e, &params, &contacts, &span.y1);
                    }
                }
                Some((te, kind, y)) => {
                    if let Some(o) = observe.as_mut() {
                        o(&piece(te));
                    }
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
    /// and state.
    ///
    /// The screen is cheap: a guard is suspect when it changes sign between
    /// the step's ends and a cubic Hermite midpoint of the state, or when
    /// the cubic through its values and rates (∇g · f) at the ends turns
    /// back inside the step and comes close to zero — a guard that dips
    /// through zero and recovers within one step, as a leg that just
    /// reaches its rest length before the apex. Only a step with a suspect
    /// builds the continuous extension; on it each suspect's sign change is
    /// bracketed at the midpoint (or, for a turning guard, at its extremum)
    /// and located by [`locate`].
    fn first_crossing<F: Fn(&Vec4) -> Vec4>(
        &self,
        span: &Span,
        rhs: &F,
    ) -> Option<(f64, EventKind, Vec4)> {
        let tm = span.t0 + 0.5 * span.h;
        let ym = span.hermite(tm);
        let mut suspects = [Suspect::No; N_EVENTS];
        let mut any = false;
        for e in EventKind::ALL {
            if !self.armed[e.index()] {
                continue;
            }
            let dir = e.direction();
            let g0 = self.guards[e.index()];
            let gm = guard(e, &self.params, &self.contacts, &ym);
            let g1 = guard(e, &self.params, &self.contacts, &span.y1);
            let suspect = if dir.crossed(g0, gm) || dir.crossed(gm, g1) {
                Suspect::Crosses
            } else if dir.is_before(g0) && dir.is_before(g1) {
                let r0 = guard_rate(e, &self.contacts, &span.y0, &span.f0);
                let r1 = guard_rate(e, &self.contacts, &span.y1, &span.f1);
                match turning_point(dir, g0, r0, g1, r1, span.h) {
                    Some(s) => Suspect::Turns(span.t0 + s * span.h),
                    None => Suspect::No,
                }
            } else {
                Suspect::No
            };
            any |= suspect != Suspect::No;
            suspects[e.index()] = suspect;
        }
        if !any {
            return None;
        }
        let dense = span.dense(rhs);
        let mut best: Option<(f64, EventKind)> = None;
        for e in EventKind::ALL {
            let suspect = suspects[e.index()];
            if suspect == Suspect::No {
                continue;
            }
            let dir = e.direction();
            let reads = guard_reads(e);
            let g = |t: f64| guard(e, &self.params, &self.contacts, &dense.eval_only(t, reads));
            let Some((a, b)) = self.first_bracket(span, dir, &g, self.guards[e.index()], suspect)
            else {
                continue;
            };
            if best.is_some_and(|(t, _)| t <= a.0) {
                continue;
            }
            let te = locate(&g, dir, a, b, self.cfg.event_tol);
            if best.is_none_or(|(t, _)| te < t) {
                best = Some((te, e));
            }
        }
        let (te, kind) = best?;
        Some((te, kind, dense.eval(te)))
    }

    /// The first bracket `((a, g(a)), (b, g(b)))` of a sign change of `g` in
    /// direction `dir` inside the step, `g0` its value at the start: on the
    /// continuous extension at the step's midpoint and end, and for a
    /// turning guard from its extremum (golden-section search around the
    /// cubic's estimate).
    #[allow(clippy::type_complexity)]
    fn first_bracket<G: Fn(f64) -> f64>(
        &self,
        span: &Span,
        dir: Direction,
        g: &G,
        g0: f64,
        suspect: Suspect,
    ) -> Option<((f64, f64), (f64, f64))> {
        let (tm, t1) = (span.t0 + 0.5 * span.h, span.t1());
        let (gm, g1) = (g(tm), g(t1));
        if dir.crossed(g0, gm) {
            return Some(((span.t0, g0), (tm, gm)));
        }
        if dir.crossed(gm, g1) {
            return Some(((tm, gm), (t1, g1)));
        }
        let Suspect::Turns(tc) = suspect else {
            return None;
        };
        // Towards the side after the event: a maximum of a rising guard, a
        // minimum of a falling one.
        let toward = |t: f64| match dir {
            Direction::Rising => g(t),
            Direction::Falling => -g(t),
        };
        let half = 0.25 * span.h;
        let (lo, hi) = ((tc - half).max(span.t0), (tc + half).min(span.t1()));
        let te = golden_max(&toward, lo, hi, 1e-4 * span.h);
        let ge = g(te);
        dir.crossed(g0, ge).then_some(((span.t0, g0), (te, ge)))
    }
}

/// What the screen thinks of a guard in a step.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Suspect {
    /// No sign change expected.
    No,
    /// A sign change between samples of the cubic Hermite state.
    Crosses,
    /// The guard turns back towards zero near this time.
    Turns(f64),
}

/// Where (as a fraction of the step) the cubic with values `g0`, `g1` and
/// rates `r0`, `r1` at the ends of a step of length `h` has an interior
/// extremum on the side of zero the event lies on, or within half of the
/// smaller end value of zero; `None` when it has none.
fn turning_point(dir: Direction, g0: f64, r0: f64, g1: f64, r1: f64, h: f64) -> Option<f64> {
    if !(r0.is_finite() && r1.is_finite()) {
        return None;
    }
    // The Hermite basis bounds the cubic: it stays within (4/27) h (|r0| +
    // |r1|) of the ends' convex combination, so a guard farther than that
    // from zero at both ends cannot come near it (most steps end here).
    let near = 0.5 * g0.abs().min(g1.abs());
    if near >= 4.0 / 27.0 * h * (r0.abs() + r1.abs()) {
        return None;
    }
    // p(s) = a s³ + b s² + c s + d on [0, 1], p(0) = g0, p(1) = g1,
    // p'(0) = h r0, p'(1) = h r1.
    let (c, d) = (h * r0, g0);
    let a = 2.0 * (g0 - g1) + h * (r0 + r1);
    let b = 3.0 * (g1 - g0) - h * (2.0 * r0 + r1);
    let p = |s: f64| ((a * s + b) * s + c) * s + d;
    // p'(s) = 3a s² + 2b s + c = 0.
    let mut roots = [f64::NAN; 2];
    if a.abs() < 1e-300 {
        if b != 0.0 {
            roots[0] = -c / (2.0 * b);
        }
    } else {
        let disc = b * b - 3.0 * a * c;
        if disc >= 0.0 {
            let q = disc.sqrt();
            roots = [(-b - q) / (3.0 * a), (-b + q) / (3.0 * a)];
        }
    }
    roots
        .into_iter()
        .filter(|s| *s > 0.0 && *s < 1.0)
        .find(|&s| {
            let v = p(s);
            match dir {
                Direction::Rising => v > -near,
                Direction::Falling => v < near,
            }
        })
}

/// The maximum of `f` on `[a, b]` by golden-section search (to `tol`),
/// assuming it is unimodal there; the better end if that is higher.
fn golden_max<F: Fn(f64) -> f64>(f: &F, mut a: f64, mut b: f64, tol: f64) -> f64 {
    const R: f64 = 0.618_033_988_749_894_9;
    let (ends_a, ends_b) = (a, b);
    let mut x1 = b - R * (b - a);
    let mut x2 = a + R * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..100 {
        if b - a <= tol {
            break;
        }
        if f1 < f2 {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + R * (b - a);
            f2 = f(x2);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - R * (b - a);
            f1 = f(x1);
        }
    }
    let mid = if f1 > f2 { x1 } else { x2 };
    [ends_a, ends_b, mid]
        .into_iter()
        .max_by(|x, y| f(*x).total_cmp(&f(*y)))
        .unwrap_or(mid)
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
