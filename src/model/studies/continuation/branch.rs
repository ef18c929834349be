//! One-parameter continuation of a fixed point (walking or running, period
//! one or two) in α0, k or Es: a [`Continuation`] steps along the branch
//! from a start to a target value of the parameter, records each point
//! with its eigenvalues, and locates every change between two points as a
//! typed [`Change`] (BifurcationKit's and AUTO's event list). The result is
//! a [`Branch`]; a branch that cannot be started is a
//! [`ContinuationError`], never the input state.

use super::change::{Change, ChangeKind, EndCause};
use super::config::ContinuationConfig;
use super::linear::{axpy, dot, Vector};
use super::locate::{locate_end, locate_zero};
use super::problem::{scale, Eval, EvalError, Orbit, Period, Problem};
use super::system::FixedPoints;
use super::test_functions::{changes_sign, TestKind, TestValues};
use super::tracer::{
    correct, distance, point_at, tangent_at, CorrectorFailure, Point, System, Tracer,
};
use crate::model::maps::failure::StepFailure;
use crate::model::maps::fixed_points::{FixedPoint, FoundBy};
use crate::model::maps::gait::Gait;
use crate::model::maps::linalg::{eigenvector2, Complex};
use crate::model::maps::param::Param;
use crate::model::plant::params::{ParamError, ParamSpec, Params};
use serde::{Deserialize, Serialize};
use std::fmt;

/// A point of a branch: a fixed point at one parameter value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BranchPoint {
    /// The varied parameter's value (deg, N/m or J).
    pub value: f64,
    /// Δx* (walking).
    pub dx: Option<f64>,
    /// y* (m).
    pub y: f64,
    /// Period two: the apex (Δx, y) after the first step, where the second
    /// step starts (walking: Δx from the new stance foot; running: Δx 0).
    pub second: Option<[f64; 2]>,
    /// The eigenvalues (of R, or of R∘R for period two), larger modulus first.
    pub eigenvalues: Vec<Complex>,
    /// max |λ|.
    pub max_abs_eigenvalue: f64,
    /// Every |λ| < 1.
    pub stable: bool,
    /// |R^period(s) − s| (m).
    pub residual: f64,
}

impl BranchPoint {
    fn of(problem: &Problem, param: Param, e: &Eval) -> BranchPoint {
        let eigenvalues = e.eigenvalues(problem.orbit);
        let max_abs = eigenvalues.iter().map(|l| l.abs()).fold(0.0, f64::max);
        let r = problem.residual(e);
        let walking = problem.orbit.gait() == Gait::Walking;
        BranchPoint {
            value: param.value(&e.params),
            dx: walking.then_some(e.state[0]),
            y: e.state[1],
            second: (problem.period == Period::Two).then(|| e.images[0]),
            max_abs_eigenvalue: max_abs,
            stable: max_abs < 1.0,
            eigenvalues,
            residual: r[0].hypot(r[1]).max(problem.symmetry_residual(e).abs()),
        }
    }

    /// The fixed point this is, for the analyses of `maps` and `studies`
    /// (period one: of R; period two: the eigenvalues are those of R∘R).
    pub fn fixed_point(&self, gait: Gait) -> FixedPoint {
        FixedPoint {
            gait,
            dx: self.dx,
            y: self.y,
            eigenvalues: self.eigenvalues.clone(),
            eigenvectors: Vec::new(),
            max_abs_eigenvalue: self.max_abs_eigenvalue,
            stable: self.stable,
            residual: self.residual,
            found_by: FoundBy::NewtonFromGuess,
            seeds: Vec::new(),
        }
    }
}

/// Why a branch stopped.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "stop")]
pub enum BranchStop {
    /// It reached the target value; its last point is there.
    Reached,
    /// It turned back (at folds) and left the window at the start's side;
    /// its last point is there.
    LeftWindow,
    /// It ended: the last change is its [`ChangeKind::BranchEnd`].
    Ended,
    /// It came back to its start (a closed branch).
    Closed,
    /// It has the most points allowed.
    PointLimit,
    /// A period-two branch met a period-one gait (at that gait's period
    /// doubling, the last change): the two steps became one.
    PeriodOne,
    /// A symmetric branch lost its symmetry: R_y(0, y) − y is no longer
    /// zero (its last point is the last symmetric one).
    SymmetryLost {
        /// |R_y(0, y) − y| (m) at the first point that was not symmetric.
        residual: f64,
    },
}

/// A branch of fixed points.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Branch {
    /// The orbit followed.
    pub orbit: Orbit,
    /// One step or two per period.
    pub period: Period,
    /// The parameter varied.
    pub param: Param,
    /// The parameters at the start.
    pub start: ParamSpec,
    /// The points, in the order followed.
    pub points: Vec<BranchPoint>,
    /// The changes located between them, in the order met.
    pub changes: Vec<Change>,
    /// Why it stopped (`None` while it is followed).
    pub stop: Option<BranchStop>,
}

impl Branch {
    /// The gait.
    pub fn gait(&self) -> Gait {
        self.orbit.gait()
    }
}

/// Why a branch could not be started.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "why")]
pub enum ContinuationError {
    /// The parameters at the start or the target are invalid.
    Params {
        /// The rejected parameter.
        error: ParamError,
    },
    /// The step from the start state fails.
    Step {
        /// The failure.
        failure: StepFailure,
    },
    /// Newton from the start state does not converge to a fixed point.
    NoFixedPoint,
    /// The target equals the start value.
    EmptyRange,
}

impl fmt::Display for ContinuationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ContinuationError::Params { error } => write!(f, "{error}"),
            ContinuationError::Step { failure } => {
                write!(f, "no fixed point to start from: the step {failure}")
            }
            ContinuationError::NoFixedPoint => {
                write!(
                    f,
                    "no fixed point to start from: Newton from the start state does not converge"
                )
            }
            ContinuationError::EmptyRange => write!(f, "the target equals the start value"),
        }
    }
}

impl std::error::Error for ContinuationError {}

/// Where to start and where to go.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Start {
    /// The parameters at the start.
    pub params: Params,
    /// The gait.
    pub gait: Gait,
    /// One step or two per period.
    pub period: Period,
    /// An apex state (Δx, y) near a fixed point (running: Δx unused).
    pub state: [f64; 2],
    /// The parameter to vary.
    pub param: Param,
    /// Its target value (deg, N/m or J).
    pub to: f64,
}

/// The test values and tangent at a point, as the event detection sees them.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Marks {
    tests: TestValues,
    /// dq/dσ: the parameter's component of the tangent.
    tq: f64,
    stable: bool,
}

/// A test function of opposite signs at two points of a step.
struct Bracket {
    test: TestKind,
    from: Point,
    f_from: f64,
    to: Point,
    f_to: f64,
    /// The direction the zero is sought along from `from`.
    tangent: Vector,
    /// The arclength from `from` to `to` along `tangent`.
    sigma: f64,
    stable_before: bool,
    stable_after: bool,
}

/// How near the critical value (+1, −1, or the unit circle) an eigenvalue
/// at an end of a step must lie for the step to be searched for two
/// crossings ([`Continuation::double_crossing`]).
pub const NEAR_CRITICAL: f64 = 0.1;

/// Rounds (two probes each) of such a search.
const PROBES: usize = 8;

/// Whether an eigenvalue at `e` lies within [`NEAR_CRITICAL`] of where
/// `test` vanishes.
fn near_critical(test: TestKind, orbit: Orbit, e: &Eval) -> bool {
    let eig = e.eigenvalues(orbit);
    match test {
        TestKind::PlusOne => eig
            .iter()
            .any(|l| l.im == 0.0 && (l.re - 1.0).abs() < NEAR_CRITICAL),
        TestKind::MinusOne => eig
            .iter()
            .any(|l| l.im == 0.0 && (l.re + 1.0).abs() < NEAR_CRITICAL),
        TestKind::ComplexPair => eig
            .iter()
            .any(|l| l.im != 0.0 && (l.abs() - 1.0).abs() < NEAR_CRITICAL),
    }
}

/// A one-parameter continuation in progress.
#[derive(Clone, Debug, PartialEq)]
pub struct Continuation {
    pub(super) sys: FixedPoints,
    pub(super) cfg: ContinuationConfig,
    tracer: Tracer,
    marks: Marks,
    /// The window of the scaled parameter [lo, hi] and the target's side.
    window: (f64, f64),
    target_high: bool,
    start_x: Vector,
    /// The largest distance from the start so far.
    farthest: f64,
    branch: Branch,
}

/// |Δx| (units of l0) below which a start is on a symmetric branch.
pub const SYMMETRIC_START: f64 = 1e-9;

/// How near (units of l0) the mirror-symmetric gait must lie to the points
/// of an asymmetric branch that bracket their crossing.
pub const CROSSING_NEAR: f64 = 0.02;

/// |R(s) − s| (units of l0) below which a point of a period-two branch is
/// a period-one gait.
pub const PERIOD_ONE: f64 = 1e-6;

impl Continuation {
    /// Starts at the fixed point near `start.state` (Newton at the start's
    /// parameters), towards `start.to`. A walking start with
    /// |Δx*| < [`SYMMETRIC_START`] l0 follows the symmetric branch.
    pub fn new(start: &Start, cfg: &ContinuationConfig) -> Result<Continuation, ContinuationError> {
        let param = start.param;
        let from = param.value(&start.params);
        param
            .with(&start.params, start.to)
            .map_err(|error| ContinuationError::Params { error })?;
        if start.to == from {
            return Err(ContinuationError::EmptyRange);
        }
        let orbit = match start.gait {
            Gait::Running => Orbit::Running,
            Gait::Walking => Orbit::Walking,
        };
        let mut problem = Problem {
            base: start.params,
            orbit,
            period: start.period,
            free: vec![param],
            solver: cfg.solver,
        };
        // Newton at the start's parameters: the hyperplane q = q0.
        let fix = |problem: &Problem, state: [f64; 2]| {
            let mut fixed_q = [0.0; 4];
            fixed_q[problem.unknowns() - 1] = 1.0;
            let sys = FixedPoints::new(problem.clone(), cfg);
            let x0 = problem.point(state, &start.params);
            correct(&sys, cfg, &x0, &fixed_q).map_err(|e| match e {
                CorrectorFailure::Eval {
                    error: EvalError::Step(failure),
                    ..
                } => ContinuationError::Step { failure },
                CorrectorFailure::Eval {
                    error: EvalError::Params(error),
                    ..
                } => ContinuationError::Params { error },
                _ => ContinuationError::NoFixedPoint,
            })
        };
        let (mut pt, _) = fix(&problem, start.state)?;
        if orbit == Orbit::Walking
            && start.period == Period::One
            && pt.eval.state[0].abs() < SYMMETRIC_START * start.params.leg_length()
        {
            problem.orbit = Orbit::SymmetricWalking;
            pt = fix(&problem, pt.eval.state)?.0;
        }
        let sys = FixedPoints::new(problem, cfg);
        let n = sys.unknowns();
        let (q0, qt) = (from / scale(param), start.to / scale(param));
        let mut dir = [0.0; 4];
        dir[n - 1] = (qt - q0).signum();
        Continuation::from_point(sys, cfg, pt, &dir, (q0.min(qt), q0.max(qt)), qt > q0)
    }

    /// Starts at the branch point `pt` of `sys`, heading along `dir` (the
    /// tangent is oriented by it), within the window of the scaled
    /// parameter `window`, whose upper end is the target if `target_high`.
    pub(super) fn from_point(
        sys: FixedPoints,
        cfg: &ContinuationConfig,
        pt: Point,
        dir: &Vector,
        window: (f64, f64),
        target_high: bool,
    ) -> Result<Continuation, ContinuationError> {
        let param = sys.problem.free[0];
        let t = tangent_at(&sys, &pt, dir).ok_or(ContinuationError::NoFixedPoint)?;
        let marks = marks_of(&sys, &pt, &t);
        let branch = Branch {
            orbit: sys.problem.orbit,
            period: sys.problem.period,
            param,
            start: pt.eval.params.spec(),
            points: vec![BranchPoint::of(&sys.problem, param, &pt.eval)],
            changes: Vec::new(),
            stop: None,
        };
        Ok(Continuation {
            cfg: *cfg,
            marks,
            window,
            target_high,
            start_x: pt.x,
            farthest: 0.0,
            tracer: Tracer {
                point: pt,
                tangent: t,
                h: cfg.initial_step,
            },
            sys,
            branch,
        })
    }

    /// The branch so far.
    pub fn branch(&self) -> &Branch {
        &self.branch
    }

    /// Follows the branch to its end and returns it.
    pub fn run(mut self) -> Branch {
        while self.step().is_none() {}
        self.branch
    }

    /// One step along the branch: `None` while it goes on, or why it stopped.
    pub fn step(&mut self) -> Option<BranchStop> {
        if let Some(s) = self.branch.stop {
            return Some(s);
        }
        if self.branch.points.len() >= self.cfg.max_points {
            return self.stop(BranchStop::PointLimit);
        }
        let n = self.sys.unknowns();
        let acc = match self.tracer.step(&self.sys, &self.cfg) {
            Ok(acc) => acc,
            Err(stuck) => {
                let from = self.tracer.point.clone();
                let t = self.tracer.tangent;
                let (end, cause) = locate_end(&self.sys, &self.cfg, &from, &t, stuck.sigma);
                let before = self.marks;
                let change = self.change_at(
                    ChangeKind::BranchEnd { cause },
                    &end,
                    before.stable,
                    false,
                    before.tq,
                );
                if end.x != from.x {
                    self.push(&end);
                }
                self.branch.changes.push(change);
                return self.stop(BranchStop::Ended);
            }
        };
        let mut new = self.tracer.point.clone();
        let mut sigma = acc.sigma;
        let q = new.x[n - 1];
        let mut stop = None;
        // Past the window: the point at its edge instead, and stop there.
        if q < self.window.0 || q > self.window.1 {
            let high = q > self.window.1;
            let edge = if high { self.window.1 } else { self.window.0 };
            if let Some(pt) = self.point_at_value(&acc.from, &new, edge) {
                sigma = dot(&acc.from_tangent, &sub(&pt.x, &acc.from.x), n);
                new = pt;
            }
            stop = Some(if high == self.target_high {
                BranchStop::Reached
            } else {
                BranchStop::LeftWindow
            });
        }
        // A symmetric branch must stay symmetric.
        let asym = self.sys.problem.symmetry_residual(&new.eval).abs();
        if asym > self.cfg.symmetry_tol * self.sys.problem.base.leg_length() {
            return self.stop(BranchStop::SymmetryLost { residual: asym });
        }
        let t_new = self.tracer.tangent;
        let marks = marks_of(&self.sys, &new, &t_new);
        let collapse = self.detect(&acc.from, &acc.from_tangent, self.marks, &new, sigma, marks);
        self.marks = marks;
        if let Some(at) = collapse {
            // A period-two branch that has met a period-one gait ends there.
            self.push(&at);
            return self.stop(BranchStop::PeriodOne);
        }
        self.push(&new);
        // Back at the start after going round (an isola).
        let from_start = distance(&new.x, &self.start_x, n);
        self.farthest = self.farthest.max(from_start);
        if stop.is_none() && self.farthest > 4.0 * sigma && from_start < sigma {
            stop = Some(BranchStop::Closed);
        }
        match stop {
            Some(s) => self.stop(s),
            None => None,
        }
    }

    fn stop(&mut self, s: BranchStop) -> Option<BranchStop> {
        self.branch.stop = Some(s);
        Some(s)
    }

    fn push(&mut self, pt: &Point) {
        let p = BranchPoint::of(&self.sys.problem, self.branch.param, &pt.eval);
        self.branch.points.push(p);
    }

    /// The branch point at the scaled parameter value `q` between `a` and
    /// `b` (Newton in the hyperplane q = const from the interpolation).
    fn point_at_value(&self, a: &Point, b: &Point, q: f64) -> Option<Point> {
        let n = self.sys.unknowns();
        let (qa, qb) = (a.x[n - 1], b.x[n - 1]);
        let w = if qb != qa { (q - qa) / (qb - qa) } else { 1.0 };
        let mut x = axpy(&a.x, w, &sub(&b.x, &a.x));
        x[n - 1] = q;
        let mut e = [0.0; 4];
        e[n - 1] = 1.0;
        correct(&self.sys, &self.cfg, &x, &e).ok().map(|(p, _)| p)
    }

    /// Locates every change whose test function changes sign between `a`
    /// and `b` (at arclength `sigma` along `t` from `a`), in the order met.
    /// On a period-two branch, an eigenvalue of D(R∘R) at +1 where R fixes
    /// the state is the period doubling of a period-one gait that the
    /// branch has met: that point is returned (the branch ends there).
    fn detect(
        &mut self,
        a: &Point,
        t: &Vector,
        ma: Marks,
        b: &Point,
        sigma: f64,
        mb: Marks,
    ) -> Option<Point> {
        let mut collapse = None;
        let orbit = self.sys.problem.orbit;
        let start = a;
        let mut found: Vec<(f64, Change)> = Vec::new();
        // Each bracket: a test function of opposite signs at its two ends,
        // with the stability on either side.
        let mut candidates: Vec<Bracket> = Vec::new();
        let whole = |test, fa, fb| Bracket {
            test,
            from: a.clone(),
            f_from: fa,
            to: b.clone(),
            f_to: fb,
            tangent: *t,
            sigma,
            stable_before: ma.stable,
            stable_after: mb.stable,
        };
        let pairs = [
            (
                TestKind::PlusOne,
                Some(ma.tests.plus_one),
                Some(mb.tests.plus_one),
            ),
            (
                TestKind::MinusOne,
                Some(ma.tests.minus_one),
                Some(mb.tests.minus_one),
            ),
            (
                TestKind::ComplexPair,
                ma.tests.complex_pair,
                mb.tests.complex_pair,
            ),
        ];
        for (test, fa, fb) in pairs {
            let (Some(fa), Some(fb)) = (fa, fb) else {
                continue;
            };
            if changes_sign(fa, fb) {
                candidates.push(whole(test, fa, fb));
            } else if let Some(pair) = self.double_crossing(test, a, t, fa, b, sigma, fb) {
                candidates.extend(pair.map(|mut k| {
                    k.stable_before = if k.from.x == a.x {
                        ma.stable
                    } else {
                        k.stable_before
                    };
                    k.stable_after = if k.to.x == b.x {
                        mb.stable
                    } else {
                        k.stable_after
                    };
                    k
                }));
            }
        }
        for k in candidates {
            let Bracket {
                test,
                from,
                f_from: fa,
                to,
                f_to: fb,
                tangent,
                sigma,
                stable_before,
                stable_after,
            } = k;
            let (a, b, t) = (&from, &to, &tangent);
            let psi = |e: &Eval| match test {
                TestKind::ComplexPair => {
                    let j = &e.jacobian;
                    j[0][0] * j[1][1] - j[0][1] * j[1][0] - 1.0
                }
                _ => test.value(orbit, &e.jacobian).unwrap_or(f64::NAN),
            };
            let fold = changes_sign(ma.tq, mb.tq);
            // An asymmetric branch crossing the symmetric one: located on
            // the symmetric branch, where the crossing is a regular zero
            // (the asymmetric branch's equations are singular there).
            // A multi-peak gait's symmetric branch has Δx* ≠ 0: there the
            // crossing is located on the mirror-symmetric problem instead.
            let crossing = (test == TestKind::PlusOne && !fold && orbit == Orbit::Walking)
                .then(|| {
                    self.locate_crossing(a, b, &psi, Orbit::SymmetricWalking)
                        .or_else(|| self.locate_crossing(a, b, &psi, Orbit::MirrorWalking))
                })
                .flatten();
            let at = crossing
                .unwrap_or_else(|| locate_zero(&self.sys, &self.cfg, a, t, fa, b, sigma, fb, &psi));
            let n = self.sys.unknowns();
            let period_one = self.sys.problem.period == Period::Two && {
                let (r, st) = (at.eval.images[0], at.eval.state);
                (r[0] - st[0]).hypot(r[1] - st[1]) < PERIOD_ONE * self.sys.problem.base.leg_length()
            };
            if period_one {
                collapse = Some(at.clone());
            }
            let kind = match test {
                TestKind::PlusOne if period_one => ChangeKind::PeriodDoubling,
                TestKind::PlusOne if fold => ChangeKind::Fold,
                TestKind::PlusOne => ChangeKind::Pitchfork,
                TestKind::MinusOne => ChangeKind::PeriodDoubling,
                TestKind::ComplexPair => {
                    let l = e_upper(&at.eval, orbit);
                    ChangeKind::NeimarkSacker {
                        angle_deg: l.im.atan2(l.re).abs().to_degrees(),
                    }
                }
            };
            let s = if at.x[..n] == start.x[..n] || self.sys.problem.orbit.dim() != 2 {
                dot(t, &sub(&at.x, &start.x), n)
            } else {
                // The symmetric point's coordinates differ: order by q.
                (at.eval.params.spec().alpha0_deg - start.eval.params.spec().alpha0_deg).abs()
            };
            // A symmetric branch's period doubling or Neimark–Sacker
            // point: located on the full problem, where it is a regular
            // zero (on_full.rs).
            let at = match test {
                TestKind::MinusOne | TestKind::ComplexPair => {
                    self.locate_on_full(a, b, &psi).unwrap_or(at)
                }
                TestKind::PlusOne => at,
            };
            found.push((
                s,
                self.change_at(kind, &at, stable_before, stable_after, ma.tq),
            ));
        }
        found.sort_by(|x, y| x.0.total_cmp(&y.0));
        self.branch
            .changes
            .extend(found.into_iter().map(|(_, c)| c));
        collapse
    }

    /// Two crossings of `test` within one step: its values at `a` and `b`
    /// have the same sign, but at both ends an eigenvalue lies within
    /// [`NEAR_CRITICAL`] of where the test vanishes, so it may cross and
    /// cross back between them (two period doublings a tenth of a degree
    /// apart). A ternary search for the least |ψ| along the step looks for
    /// a point of the other sign; if one is found, the two brackets on
    /// either side of it. (Without it the pair is found or missed by the
    /// step sizes' accident.)
    #[allow(clippy::too_many_arguments)]
    fn double_crossing(
        &self,
        test: TestKind,
        a: &Point,
        t: &Vector,
        fa: f64,
        b: &Point,
        sigma: f64,
        fb: f64,
    ) -> Option<[Bracket; 2]> {
        let orbit = self.sys.problem.orbit;
        if !(near_critical(test, orbit, &a.eval) && near_critical(test, orbit, &b.eval))
            || sigma.abs() <= 1e3 * self.cfg.locate_tol
        {
            return None;
        }
        let sign = fa.signum();
        let value = |e: &Eval| -> f64 {
            match test {
                TestKind::ComplexPair => TestValues::of(orbit, &e.jacobian)
                    .complex_pair
                    .unwrap_or(f64::NAN),
                _ => test.value(orbit, &e.jacobian).unwrap_or(f64::NAN),
            }
        };
        let n = self.sys.unknowns();
        let at = |s: f64| -> Option<(Point, f64)> {
            let p = point_at(&self.sys, &self.cfg, &a.x, t, s).ok()?;
            let f = value(&p.eval);
            f.is_finite().then_some((p, f))
        };
        // A ternary search on sign·ψ (positive at both ends) over (0, σ):
        // probes at a third and two thirds; it goes on only while a probe
        // lies lower than both ends (an interior minimum), so a test
        // function that merely approaches zero costs two corrections.
        let (ga, gb) = (sign * fa, sign * fb);
        let (mut lo, mut hi) = (0.0, sigma);
        let mut mid = None;
        for round in 0..PROBES {
            let (x1, x2) = (lo + (hi - lo) / 3.0, lo + 2.0 * (hi - lo) / 3.0);
            let (p1, f1) = at(x1)?;
            let (p2, f2) = at(x2)?;
            let (g1, g2) = (sign * f1, sign * f2);
            if g1 <= 0.0 {
                mid = Some((p1, f1));
                break;
            }
            if g2 <= 0.0 {
                mid = Some((p2, f2));
                break;
            }
            if round == 0 && g1.min(g2) >= ga.min(gb) {
                return None;
            }
            if g1 < g2 {
                hi = x2;
            } else {
                lo = x1;
            }
        }
        let (mid, fm) = mid?;
        let stable_mid = mid.eval.eigenvalues(orbit).iter().all(|l| l.abs() < 1.0);
        // From the middle on along the branch's own tangent there (the
        // step's, from `a`, may meet the branch at a slant).
        let t_mid = tangent_at(&self.sys, &mid, &sub(&b.x, &mid.x)).unwrap_or(*t);
        let to_b = dot(&t_mid, &sub(&b.x, &mid.x), n);
        Some([
            Bracket {
                test,
                from: a.clone(),
                f_from: fa,
                to: mid.clone(),
                f_to: fm,
                tangent: *t,
                sigma: dot(t, &sub(&mid.x, &a.x), n),
                stable_before: false,
                stable_after: stable_mid,
            },
            Bracket {
                test,
                from: mid,
                f_from: fm,
                to: b.clone(),
                f_to: fb,
                tangent: t_mid,
                sigma: to_b,
                stable_before: stable_mid,
                stable_after: false,
            },
        ])
    }

    /// The point where the asymmetric branch between `a` and `b` crosses
    /// the symmetric branch of `orbit` (Δx = 0, or the mirror-symmetric
    /// one): on the symmetric problem, the zero of `psi` (det(J − I))
    /// between its points at the parameter values of `a` and `b`. For the
    /// mirror-symmetric problem those points must lie within
    /// [`CROSSING_NEAR`] l0 of `a` and `b` (not another gait's).
    fn locate_crossing(
        &self,
        a: &Point,
        b: &Point,
        psi: &dyn Fn(&Eval) -> f64,
        orbit: Orbit,
    ) -> Option<Point> {
        let mut problem = self.sys.problem.clone();
        problem.orbit = orbit;
        let sym = FixedPoints::new(problem, &self.cfg);
        let n = self.sys.unknowns();
        let m = sym.unknowns();
        let l0 = self.sys.problem.base.leg_length();
        let on_symmetric = |p: &Point| {
            let mut x = [0.0; 4];
            let u = orbit.coordinates([p.x[0], p.x[1]]);
            x[..m - 1].copy_from_slice(&u[..m - 1]);
            x[m - 1] = p.x[n - 1];
            let mut hold = [0.0; 4];
            hold[m - 1] = 1.0;
            correct(&sym, &self.cfg, &x, &hold)
                .ok()
                .map(|(pt, _)| pt)
                .filter(|s| {
                    let near = (s.eval.state[0] - p.eval.state[0])
                        .hypot(s.eval.state[1] - p.eval.state[1])
                        < CROSSING_NEAR * l0;
                    let periodic =
                        sym.problem.symmetry_residual(&s.eval).abs() < self.cfg.symmetry_tol * l0;
                    orbit == Orbit::SymmetricWalking || (near && periodic)
                })
        };
        let (sa, sb) = (on_symmetric(a)?, on_symmetric(b)?);
        let (fa, fb) = (psi(&sa.eval), psi(&sb.eval));
        if !changes_sign(fa, fb) {
            return None;
        }
        let d = sub(&sb.x, &sa.x);
        let t = tangent_at(&sym, &sa, &d)?;
        let sigma = dot(&t, &d, m);
        Some(locate_zero(
            &sym, &self.cfg, &sa, &t, fa, &sb, sigma, fb, psi,
        ))
    }

    fn change_at(
        &self,
        kind: ChangeKind,
        at: &Point,
        stable_before: bool,
        stable_after: bool,
        direction: f64,
    ) -> Change {
        let problem = &self.sys.problem;
        let point = BranchPoint::of(problem, self.branch.param, &at.eval);
        let eigenvector = critical_eigenvector(&kind, &at.eval, problem.orbit);
        Change {
            kind,
            gait: problem.orbit.gait(),
            period: problem.period,
            param: self.branch.param,
            value: point.value,
            params: at.eval.params.spec(),
            dx: point.dx,
            y: point.y,
            eigenvalues: point.eigenvalues,
            eigenvector,
            max_abs_eigenvalue: point.max_abs_eigenvalue,
            symmetric: matches!(
                problem.orbit,
                Orbit::SymmetricWalking | Orbit::MirrorWalking
            ),
            stable_before,
            stable_after,
            direction: if direction > 0.0 {
                1.0
            } else if direction < 0.0 {
                -1.0
            } else {
                0.0
            },
        }
    }
}

/// `a − b`.
fn sub(a: &Vector, b: &Vector) -> Vector {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]
}

fn marks_of<S: System>(sys: &S, pt: &Point, t: &Vector) -> Marks {
    let orbit = sys.problem().orbit;
    let n = sys.unknowns();
    let eig = pt.eval.eigenvalues(orbit);
    let max_abs = eig.iter().map(|l| l.abs()).fold(0.0, f64::max);
    Marks {
        tests: TestValues::of(orbit, &pt.eval.jacobian),
        tq: t[n - 1],
        stable: max_abs < 1.0,
    }
}

/// The eigenvalue with non-negative imaginary part of the larger modulus.
fn e_upper(e: &Eval, orbit: Orbit) -> Complex {
    let eig = e.eigenvalues(orbit);
    let l = eig[0];
    Complex {
        re: l.re,
        im: l.im.abs(),
    }
}

/// The walking eigenvector of the eigenvalue a change puts on the unit
/// circle: the one nearest +1 (fold, pitchfork), −1 (period doubling), or
/// the complex pair's upper member (Neimark–Sacker).
fn critical_eigenvector(kind: &ChangeKind, e: &Eval, orbit: Orbit) -> Option<[Complex; 2]> {
    if orbit == Orbit::Running {
        return None;
    }
    let eig = e.eigenvalues(orbit);
    let near = |target: f64| {
        eig.iter()
            .copied()
            .min_by(|a, b| {
                let d = |l: &Complex| (l.re - target).hypot(l.im);
                d(a).total_cmp(&d(b))
            })
            .expect("two eigenvalues")
    };
    let l = match kind {
        ChangeKind::Fold | ChangeKind::Pitchfork => near(1.0),
        ChangeKind::PeriodDoubling => near(-1.0),
        ChangeKind::NeimarkSacker { .. } => e_upper(e, orbit),
        ChangeKind::BranchEnd { .. } => return None,
    };
    Some(eigenvector2(&e.jacobian, l, 0))
}

/// Whether `cause` is a step failure of `kind` (for tests and words).
pub fn ends_with(change: &Change, kind: crate::model::maps::failure::FailureKind) -> bool {
    matches!(change.kind, ChangeKind::BranchEnd { cause: EndCause::Step { failure } } if failure.kind() == kind)
}
