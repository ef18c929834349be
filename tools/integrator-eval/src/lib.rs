//! The benchmark problem of issue #2 and the integrators under test.
//!
//! Problem: single support of a walking step at the paper's example A
//! (α0 = 69°, k = 14 kN/m, m = 80 kg, l0 = 1 m, g = 9.81 m/s², Es = 816 J),
//! from the apex (Δx = 0, y = 0.9708346674 m, vy = 0, vx from Es) with the
//! stance foot at x = 0, to the touchdown of the swing leg: y falls through
//! y_TD = l0 sin α0. Every solver uses `bslip::model::dynamics::derivative`.

use bslip::model::dynamics::{derivative, Feet, Leg, State};
use bslip::model::events::{Contacts, Direction, EventKind};
use bslip::model::hybrid::{locate, Hybrid, SolverConfig, Stop};
use bslip::model::integrator::{Method, Stepper, Tolerances, Vec4};
use bslip::model::params::Params;
use differential_equations::control::ControlFlag;
use differential_equations::interpolate::Interpolation;
use differential_equations::ode::{solve_ode, OrdinaryNumericalMethod, ODE};
use differential_equations::prelude::ExplicitRungeKutta;
use differential_equations::solout::{CrossingDirection, Event, EventConfig, EventSolout, Solout};
use differential_equations::solution::Solution;
use differential_equations::status::Status;
use std::cell::{Cell, RefCell};

/// Apex height (m) of the benchmark start.
pub const APEX_Y: f64 = 0.9708346674;
/// Left leg in stance with its foot at x = 0; right leg swinging.
pub const FEET: Feet = [Some(0.0), None];
/// Integration limit in units of sqrt(l0/g) (bslip's `STEP_TIME_LIMIT`).
pub const LIMIT: f64 = 30.0;

/// Example A of the paper.
pub fn params() -> Params {
    Params::paper(69.0, 14_000.0, 816.0).expect("valid parameters")
}

/// The apex state `[x, y, vx, vy]`: vx = sqrt(2Es/m − (k/m)(l0 − y)² − 2 g y).
pub fn initial_state(p: &Params) -> Vec4 {
    let (m, k, l0, g, es) = (
        p.mass(),
        p.stiffness(),
        p.leg_length(),
        p.gravity(),
        p.energy(),
    );
    let y = APEX_Y;
    let vx = (2.0 * es / m - (k / m) * (l0 - y) * (l0 - y) - 2.0 * g * y).sqrt();
    [0.0, y, vx, 0.0]
}

/// System energy (J) of a single-support state.
pub fn energy(p: &Params, s: &Vec4) -> f64 {
    let l = s[0].hypot(s[1]);
    let c = p.leg_length() - l;
    0.5 * p.mass() * (s[2] * s[2] + s[3] * s[3])
        + p.body_weight() * s[1]
        + 0.5 * p.stiffness() * c * c
}

fn t_end(p: &Params) -> f64 {
    LIMIT * p.time_scale()
}

/// What a solver reports at the touchdown event.
#[derive(Clone, Copy, Debug)]
pub struct Outcome {
    /// Touchdown time (s).
    pub t: f64,
    /// State there.
    pub state: Vec4,
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps.
    pub rejected: u64,
    /// Right-hand-side evaluations, when the solver reports or lets us count them.
    pub rhs_evals: Option<u64>,
    /// With `analyse`: the touchdown located again on the same interpolant,
    /// down to adjacent floats, and the interpolated state there. `t` minus
    /// this time is the root finder's own error; its distance from the
    /// reference is the integrator's and dense output's.
    pub exact: Option<(f64, Vec4)>,
}

/// bslip's production path: `Hybrid` with every guard armed for single
/// support, stopped at the first event (touchdown of the right leg).
pub fn ours_hybrid(p: &Params, cfg: &SolverConfig) -> Outcome {
    let start = State::from_array(initial_state(p));
    let mut h = Hybrid::new(
        *p,
        *cfg,
        start,
        Contacts::single(Leg::Left, 0.0),
        Some(EventKind::Apex),
    );
    match h.run_until(t_end(p), &mut |_| {}) {
        Ok(Stop::Event(e)) => {
            assert_eq!(e.kind, EventKind::Touchdown(Leg::Right), "first event");
            let (accepted, rejected) = h.work();
            Outcome {
                t: e.time,
                state: e.state.to_array(),
                accepted,
                rejected,
                rhs_evals: None,
                exact: None,
            }
        }
        other => panic!("no touchdown: {other:?}"),
    }
}

/// The same algorithm as `Hybrid` (Hermite screen, DOP853 dense output,
/// Illinois root finder) written out for the one touchdown guard, with a
/// counted right-hand side. `Hybrid` screens five armed guards per step;
/// this loop screens one.
pub fn ours_direct(p: &Params, tol: f64, max_step: f64, event_tol: f64, analyse: bool) -> Outcome {
    ours_direct_impl(p, tol, max_step, event_tol, analyse, &[]).0
}

/// The step of bslip's DOP853 that contains the touchdown: its interpolant
/// (the method's 7th-order continuous extension) sampled at fractions `fracs`
/// of the step, as (t, state).
pub fn ours_touchdown_step(p: &Params, tol: f64, max_step: f64, fracs: &[f64]) -> Vec<(f64, Vec4)> {
    ours_direct_impl(p, tol, max_step, 1e-13, false, fracs).1
}

/// A reference state at time `t`: bslip DOP853 at tol 1e-14 with steps
/// ≤ 1e-3·sqrt(l0/g), the last step cut to land on `t` (no interpolation).
pub fn reference_at(p: &Params, t: f64) -> Vec4 {
    let rhs = |s: &Vec4| derivative(p, &FEET, s);
    let y0 = initial_state(p);
    let h = 1e-3 * p.time_scale();
    let mut st = Stepper::new(
        Method::Dop853,
        0.0,
        y0,
        rhs(&y0),
        h,
        Tolerances::new(1e-14, h),
    );
    while st.t() < t {
        st.step(&rhs, t - st.t()).expect("integrator");
    }
    assert_eq!(st.t(), t, "landed on t");
    st.y()
}

fn ours_direct_impl(
    p: &Params,
    tol: f64,
    max_step: f64,
    event_tol: f64,
    analyse: bool,
    fracs: &[f64],
) -> (Outcome, Vec<(f64, Vec4)>) {
    let count = Cell::new(0u64);
    let rhs = |s: &Vec4| {
        count.set(count.get() + 1);
        derivative(p, &FEET, s)
    };
    let y0 = initial_state(p);
    let f0 = rhs(&y0);
    let ts = p.time_scale();
    let mut st = Stepper::new(
        Method::Dop853,
        0.0,
        y0,
        f0,
        1e-3 * ts,
        Tolerances::new(tol, max_step),
    );
    let y_td = p.touchdown_height();
    let g = |s: &Vec4| s[1] - y_td;
    let dir = Direction::Falling;
    let limit = t_end(p);
    let mut g0 = g(&y0);
    loop {
        assert!(st.t() < limit, "no touchdown");
        let span = st.step(&rhs, limit - st.t()).expect("integrator");
        let tm = span.t0 + 0.5 * span.h;
        let g1 = g(&span.y1);
        let gh = g(&span.hermite(tm));
        if dir.crossed(g0, gh) || dir.crossed(gh, g1) {
            let dense = span.dense(&rhs);
            let gm = g(&dense.eval(tm));
            let bracket = if dir.crossed(g0, gm) {
                Some(((span.t0, g0), (tm, gm)))
            } else if dir.crossed(gm, g1) {
                Some(((tm, gm), (span.t1(), g1)))
            } else {
                None
            };
            if let Some((a, b)) = bracket {
                let gt = |t: f64| g(&dense.eval(t));
                let te = locate(&gt, dir, a, b, event_tol);
                let evals = count.get();
                let exact = analyse.then(|| {
                    let t = locate(&gt, dir, a, b, 0.0);
                    (t, dense.eval(t))
                });
                let samples = fracs
                    .iter()
                    .map(|f| {
                        let t = span.t0 + f * span.h;
                        (t, dense.eval(t))
                    })
                    .collect();
                let out = Outcome {
                    t: te,
                    state: dense.eval(te),
                    accepted: st.accepted,
                    rejected: st.rejected,
                    rhs_evals: Some(evals),
                    exact,
                };
                return (out, samples);
            }
        }
        g0 = g1;
    }
}

/// The single-support ODE and the touchdown event, for `differential-equations`.
pub struct SingleSupport {
    p: Params,
    y_td: f64,
}

impl SingleSupport {
    /// At parameters `p`.
    pub fn new(p: &Params) -> SingleSupport {
        SingleSupport {
            p: *p,
            y_td: p.touchdown_height(),
        }
    }
}

impl ODE<f64, [f64; 4]> for SingleSupport {
    fn diff(&self, _t: f64, y: &[f64; 4], dydt: &mut [f64; 4]) {
        *dydt = derivative(&self.p, &FEET, y);
    }
}

impl Event<f64, [f64; 4]> for SingleSupport {
    fn config(&self) -> EventConfig {
        // y − y_TD from positive to non-positive; stop at the first one.
        EventConfig::new(CrossingDirection::Negative, Some(1))
    }
    fn event(&self, _t: f64, y: &[f64; 4]) -> f64 {
        y[1] - self.y_td
    }
}

/// Which `differential-equations` method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeMethod {
    /// `ExplicitRungeKutta::dop853()`.
    Dop853,
    /// `ExplicitRungeKutta::rkv989e()` (Verner 9(8), 9th-order interpolant): an
    /// independent method for the reference.
    Verner98,
}

/// How the touchdown is located with `differential-equations`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeEvents {
    /// The crate's own `EventSolout` (Brent–Dekker on the interpolant).
    Brent,
    /// A `Solout` written here: the same sign test, then bslip's Illinois
    /// root finder (`hybrid::locate`, bracket 1e-13 s) on the crate's interpolant.
    Illinois,
}

/// A `Solout` that locates the falling zero of y − y_TD with bslip's root
/// finder on the method's interpolant, stores only that point and stops.
pub struct IllinoisSolout {
    y_td: f64,
    tol: f64,
    last_g: Option<f64>,
}

impl IllinoisSolout {
    /// Touchdown at height `y_td`, located to a bracket of `tol` seconds.
    pub fn new(y_td: f64, tol: f64) -> IllinoisSolout {
        IllinoisSolout {
            y_td,
            tol,
            last_g: None,
        }
    }
}

impl Solout<f64, [f64; 4]> for IllinoisSolout {
    fn solout<I>(
        &mut self,
        t_curr: f64,
        t_prev: f64,
        y_curr: &[f64; 4],
        _y_prev: &[f64; 4],
        interpolator: &mut I,
        solution: &mut Solution<f64, [f64; 4]>,
    ) -> ControlFlag<f64, [f64; 4]>
    where
        I: Interpolation<f64, [f64; 4]> + ?Sized,
    {
        let g1 = y_curr[1] - self.y_td;
        let dir = Direction::Falling;
        let g0 = self.last_g.replace(g1);
        match g0 {
            Some(g0) if dir.crossed(g0, g1) => {
                let cell = RefCell::new(interpolator);
                let y_at = |t: f64| cell.borrow_mut().interpolate(t).expect("inside the step");
                let g = |t: f64| y_at(t)[1] - self.y_td;
                let te = locate(&g, dir, (t_prev, g0), (t_curr, g1), self.tol);
                solution.push(te, y_at(te));
                ControlFlag::Terminate
            }
            _ => ControlFlag::Continue,
        }
    }
}

fn de_solve<S>(
    p: &Params,
    mut method: S,
    events: DeEvents,
    analyse: bool,
    fracs: &[f64],
) -> (Outcome, Vec<(f64, Vec4)>)
where
    S: OrdinaryNumericalMethod<f64, [f64; 4]> + Interpolation<f64, [f64; 4]>,
{
    let sys = SingleSupport::new(p);
    let y0 = initial_state(p);
    let tf = t_end(p);
    let sol = match events {
        DeEvents::Brent => {
            let mut solout = EventSolout::new(&sys, 0.0, tf);
            solve_ode(&mut method, &sys, 0.0, tf, &y0, &mut solout)
        }
        DeEvents::Illinois => {
            let mut solout = IllinoisSolout::new(sys.y_td, SolverConfig::default().event_tol);
            solve_ode(&mut method, &sys, 0.0, tf, &y0, &mut solout)
        }
    }
    .expect("solve");
    assert!(
        matches!(sol.status, Status::Interrupted),
        "stopped by the event"
    );
    let t = *sol.t.last().expect("event point");
    let state = *sol.y.last().expect("event point");
    let exact = analyse.then(|| {
        // The method still holds its last step: locate the root on its
        // interpolant by bisection down to adjacent floats.
        let (mut a, mut b) = (method.t_prev(), method.t());
        let mut y = |t: f64| method.interpolate(t).expect("inside the step");
        assert!(
            y(a)[1] > sys.y_td && y(b)[1] <= sys.y_td,
            "the last step brackets the event"
        );
        loop {
            let c = 0.5 * (a + b);
            if !(c > a && c < b) {
                break;
            }
            if y(c)[1] > sys.y_td {
                a = c;
            } else {
                b = c;
            }
        }
        (b, y(b))
    });
    let (t0, t1) = (method.t_prev(), method.t());
    let samples = fracs
        .iter()
        .map(|f| {
            let t = if *f == 1.0 { t1 } else { t0 + f * (t1 - t0) };
            (t, method.interpolate(t).expect("inside the step"))
        })
        .collect();
    let out = Outcome {
        t,
        state,
        accepted: sol.steps.accepted as u64,
        rejected: sol.steps.rejected as u64,
        rhs_evals: Some(sol.evals.function as u64),
        exact,
    };
    (out, samples)
}

/// The step of the crate's DOP853 that contains the touchdown: its
/// interpolant sampled at fractions `fracs` of the step, as (t, state).
pub fn de_touchdown_step(p: &Params, tol: f64, h_max: f64, fracs: &[f64]) -> Vec<(f64, Vec4)> {
    let m = ExplicitRungeKutta::dop853()
        .rtol(tol)
        .atol(tol)
        .h_max(h_max);
    de_solve(p, m, DeEvents::Illinois, false, fracs).1
}

/// `differential-equations` through its low-level `solve_ode` with an event
/// `Solout` (only the event point is stored): the leanest use of the crate.
pub fn de_event(
    p: &Params,
    method: DeMethod,
    events: DeEvents,
    tol: f64,
    h_max: f64,
    analyse: bool,
) -> Outcome {
    match method {
        DeMethod::Dop853 => {
            de_solve(
                p,
                ExplicitRungeKutta::dop853()
                    .rtol(tol)
                    .atol(tol)
                    .h_max(h_max)
                    .max_steps(1_000_000),
                events,
                analyse,
                &[],
            )
            .0
        }
        DeMethod::Verner98 => {
            de_solve(
                p,
                ExplicitRungeKutta::rkv989e()
                    .rtol(tol)
                    .atol(tol)
                    .h_max(h_max)
                    .max_steps(1_000_000),
                events,
                analyse,
                &[],
            )
            .0
        }
    }
}

/// `differential-equations` through its documented builder:
/// `IVP::ode(..).event(..).method(dop853()).solve()` (stores every step too).
pub fn de_builder(p: &Params, tol: f64, h_max: f64) -> Outcome {
    use differential_equations::prelude::IVP;
    let sys = SingleSupport::new(p);
    let y0 = initial_state(p);
    let sol = IVP::ode(&sys, 0.0, t_end(p), y0)
        .event(&sys)
        .method(
            ExplicitRungeKutta::dop853()
                .rtol(tol)
                .atol(tol)
                .h_max(h_max),
        )
        .solve()
        .expect("solve");
    Outcome {
        t: *sol.t.last().expect("event point"),
        state: *sol.y.last().expect("event point"),
        accepted: sol.steps.accepted as u64,
        rejected: sol.steps.rejected as u64,
        rhs_evals: Some(sol.evals.function as u64),
        exact: None,
    }
}

/// A known root for the crate's event locator alone: y' = p'(t), y(0) = p(0)
/// with the cubic p(t) = −0.4334 u − 0.9 u² + 3 u³, u = t − r, so y = p exactly
/// (DOP853 and its interpolant are exact for cubics up to rounding) and y
/// falls through 0 at t = r. Returns the event time the crate's
/// `EventSolout` reports, for r = the touchdown time of the benchmark.
pub fn de_brent_on_cubic(r: f64, h_max: f64) -> f64 {
    struct Cubic {
        r: f64,
    }
    impl Cubic {
        fn p(&self, t: f64) -> f64 {
            let u = t - self.r;
            u * (-0.4334 + u * (-0.9 + 3.0 * u))
        }
    }
    impl ODE<f64, [f64; 1]> for Cubic {
        fn diff(&self, t: f64, _y: &[f64; 1], dydt: &mut [f64; 1]) {
            let u = t - self.r;
            dydt[0] = -0.4334 + u * (-1.8 + 9.0 * u);
        }
    }
    impl Event<f64, [f64; 1]> for Cubic {
        fn config(&self) -> EventConfig {
            EventConfig::new(CrossingDirection::Negative, Some(1))
        }
        fn event(&self, _t: f64, y: &[f64; 1]) -> f64 {
            y[0]
        }
    }
    let sys = Cubic { r };
    let mut method = ExplicitRungeKutta::dop853()
        .rtol(1e-12)
        .atol(1e-12)
        .h_max(h_max);
    let mut solout = EventSolout::new(&sys, 0.0, 1.0);
    let sol = solve_ode(&mut method, &sys, 0.0, 1.0, &[sys.p(0.0)], &mut solout).expect("solve");
    assert!(
        matches!(sol.status, Status::Interrupted),
        "stopped by the event"
    );
    *sol.t.last().expect("event point")
}
