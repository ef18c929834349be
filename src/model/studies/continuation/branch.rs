//! One-parameter continuation of a fixed point (walking or running, period
//! one or two) in α0, k or Es: a [`Continuation`] steps along the branch
//! from a start to a target value of the parameter, records each point
//! with its eigenvalues, and locates every change between two points as a
//! typed [`Change`] (BifurcationKit's and AUTO's event list). The result is
//! a [`Branch`]; a branch that cannot be started is a
//! [`ContinuationError`], never the input state.

//!
//! This file: the start ([`Start`]) and the stepping; the changes found
//! between two points are `detect.rs`'s, the branch recorded `record.rs`'s.

use super::change::ChangeKind;
use super::config::ContinuationConfig;
use super::end::locate_margin_end;
use super::linear::{axpy, dot, sub, Vector};
use super::locate::locate_end;
use super::problem::{EvalError, Orbit, Period, Problem};
use super::record::{Branch, BranchPoint, BranchStop, ContinuationError};
use super::system::FixedPoints;
use super::test_functions::TestValues;
use super::tracer::{
    correct, distance, tangent_at, CorrectorFailure, Point, Stuck, System, Tracer,
};
use crate::model::maps::gait::Gait;
use crate::model::maps::param::Param;
use crate::model::plant::params::Params;
use serde::Serialize;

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
pub(super) struct Marks {
    pub(super) tests: TestValues,
    /// dq/dσ: the parameter's component of the tangent.
    pub(super) tq: f64,
    pub(super) stable: bool,
}

/// A one-parameter continuation in progress.
#[derive(Clone, Debug, PartialEq)]
pub struct Continuation {
    pub(super) sys: FixedPoints,
    pub(super) cfg: ContinuationConfig,
    pub(super) tracer: Tracer,
    pub(super) marks: Marks,
    /// The window of the scaled parameter [lo, hi] and the target's side.
    pub(super) window: (f64, f64),
    pub(super) target_high: bool,
    pub(super) start_x: Vector,
    /// The largest distance from the start so far.
    pub(super) farthest: f64,
    pub(super) branch: Branch,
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
        let unit = sys.problem.unit(param);
        let (q0, qt) = (from / unit, start.to / unit);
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
            Err(Stuck {
                failure: CorrectorFailure::Rejected { measure },
                ..
            }) => {
                // Off the symmetric branch at every step length tried.
                return self.stop(BranchStop::SymmetryLost { residual: measure });
            }
            Err(stuck) => {
                let from = self.tracer.point.clone();
                let t = self.tracer.tangent;
                // Near the end (bisected coarsely), the zero of the margin
                // that explains it; where none does, the end bisected
                // (`docs/continuation.md`, the end of the branch).
                let coarse = ContinuationConfig {
                    locate_tol: self.cfg.end_bisect_tol,
                    ..self.cfg
                };
                let (near, _) = locate_end(&self.sys, &coarse, &from, &t, stuck.sigma);
                let (end, reached, cause) = match locate_margin_end(&self.sys, &self.cfg, &near, &t)
                {
                    Ok(on) => (on.point, on.reached, on.cause),
                    Err(_) => {
                        let (end, cause) = locate_end(&self.sys, &self.cfg, &from, &t, stuck.sigma);
                        (end.clone(), end, cause)
                    }
                };
                let before = self.marks;
                let change = self.change_at(
                    ChangeKind::BranchEnd { cause },
                    &end,
                    before.stable,
                    false,
                    before.tq,
                );
                if reached.x != from.x {
                    self.push(&reached);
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
        // A symmetric branch's points are checked by the tracer
        // (`FixedPoints::rejects`); the edge point too.
        if let Some(asym) = self.sys.rejects(&new) {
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
        // Back at the start after going round (an isola): the last step
        // passes the start, within a tenth of its length (a step's chord
        // lies within about θ/8 of the arc it spans, θ the tangent's turn
        // over it). A point merely within a step of the start does not
        // close the branch: past a fold the other branch comes back beside
        // it (running in Es from 1600 J, 0.1 m higher).
        let from_start = distance(&new.x, &self.start_x, n);
        self.farthest = self.farthest.max(from_start);
        let passes = segment_distance(&self.start_x, &acc.from.x, &new.x, n) < CLOSE * sigma;
        if stop.is_none() && self.farthest > 4.0 * sigma && from_start < sigma && passes {
            stop = Some(BranchStop::Closed);
        }
        match stop {
            Some(s) => self.stop(s),
            None => None,
        }
    }

    pub(super) fn stop(&mut self, s: BranchStop) -> Option<BranchStop> {
        self.branch.stop = Some(s);
        Some(s)
    }

    pub(super) fn push(&mut self, pt: &Point) {
        let p = BranchPoint::of(&self.sys.problem, self.branch.param, &pt.eval);
        self.branch.points.push(p);
    }

    /// The branch point at the scaled parameter value `q` between `a` and
    /// `b` (Newton in the hyperplane q = const from the interpolation).
    pub(super) fn point_at_value(&self, a: &Point, b: &Point, q: f64) -> Option<Point> {
        let n = self.sys.unknowns();
        let (qa, qb) = (a.x[n - 1], b.x[n - 1]);
        let w = if qb != qa { (q - qa) / (qb - qa) } else { 1.0 };
        let mut x = axpy(&a.x, w, &sub(&b.x, &a.x));
        x[n - 1] = q;
        let mut e = [0.0; 4];
        e[n - 1] = 1.0;
        correct(&self.sys, &self.cfg, &x, &e).ok().map(|(p, _)| p)
    }
}

pub(super) fn marks_of<S: System>(sys: &S, pt: &Point, t: &Vector) -> Marks {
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

/// A branch closes where its step passes its start within this fraction of
/// the step's length.
const CLOSE: f64 = 0.1;

/// The distance of `p` from the segment from `a` to `b` (first `n` entries).
fn segment_distance(p: &Vector, a: &Vector, b: &Vector, n: usize) -> f64 {
    let d = sub(b, a);
    let len2 = dot(&d, &d, n);
    let t = if len2 > 0.0 {
        (dot(&sub(p, a), &d, n) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    distance(p, &axpy(a, t, &d), n)
}
