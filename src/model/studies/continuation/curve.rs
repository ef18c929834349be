//! Two-parameter continuation of a located change in the plane of α0 and
//! k at fixed Es: the curve along which it persists, followed in both
//! directions from the change to the window's edge or to where it ends,
//! with the reason.
//!
//! - A change of the eigenvalues (fold, branch point, period doubling,
//!   Neimark–Sacker) solves F = 0 together with its test function ψ = 0 in
//!   (u, α0, k) by pseudo-arclength continuation ([`super::system::ChangeCurve`]).
//!   A Neimark–Sacker curve ends where its pair turns real: at λ = +1 it
//!   meets a fold or branch-point curve, at λ = −1 a period-doubling curve.
//! - A branch end where the apex itself becomes impossible (the stance leg
//!   at rest length at the apex, the apex at touchdown height) is such a
//!   curve too, with that margin as ψ.
//! - Any other branch end (a step that fails past it: double support
//!   vanishes, the leading leg lifts first, …) is traced as an edge: each
//!   next point is located by continuing the branch across the edge along
//!   the normal of the curve so far, and bisecting where it ends
//!   ([`super::system::Across`]).

use super::branch::SYMMETRIC_START;
use super::change::{Change, ChangeKind, EndCause};
use super::config::ContinuationConfig;
use super::linear::{axpy, Vector};
use super::locate::{locate_end, locate_zero};
use super::problem::{scale, Eval, Orbit, Period, Problem};
use super::system::{Across, ChangeCurve, CurveTest};
use super::test_functions::{changes_sign, discriminant, TestKind};
use super::tracer::{correct, distance, tangent_at, Point, System, Tracer};
use crate::model::maps::failure::StepFailure;
use crate::model::maps::gait::Gait;
use crate::model::maps::linalg::Complex;
use crate::model::maps::param::Param;
use crate::model::plant::apex::ApexError;
use crate::model::plant::params::{ParamError, Params};
use serde::{Deserialize, Serialize};
use std::fmt;

/// A window of the (α0, k) plane: α0 in degrees, k in N/m.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Window {
    /// α0 from, to (deg).
    pub alpha: (f64, f64),
    /// k from, to (N/m).
    pub k: (f64, f64),
}

impl Window {
    /// Whether (α0, k) lies inside (edges included).
    pub fn contains(&self, alpha: f64, k: f64) -> bool {
        alpha >= self.alpha.0 && alpha <= self.alpha.1 && k >= self.k.0 && k <= self.k.1
    }
}

/// A point of a curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurvePoint {
    /// α0 (deg).
    pub alpha_deg: f64,
    /// k (N/m).
    pub k: f64,
    /// Δx* (walking).
    pub dx: Option<f64>,
    /// y* (m).
    pub y: f64,
    /// The eigenvalues there.
    pub eigenvalues: Vec<Complex>,
    /// Here the change separates a stable gait from an unstable one (the
    /// eigenvalues not on the unit circle lie inside it; at an edge: the
    /// gait inside is stable).
    pub bounds_stability: bool,
}

/// How a curve ends (at each of its two ends).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "end")]
pub enum CurveEnd {
    /// It leaves the window: its last point is on the window's edge.
    Window,
    /// A step fails past it: it ends at a grazing edge.
    Grazes {
        /// Which failure.
        cause: EndCause,
    },
    /// A Neimark–Sacker pair turns real: it meets the curve of λ = +1
    /// (`plus_one`) or of λ = −1.
    Meets {
        /// At λ = +1 (a fold or branch-point curve), else −1 (period doubling).
        plus_one: bool,
    },
    /// An edge where the branch, followed across it, turns back (a fold)
    /// instead of ending: the edge meets a fold curve.
    Turns,
    /// It came back to where it started.
    Closed,
    /// The most points allowed.
    PointLimit,
    /// It could not be followed on (no convergence, no point across).
    Lost,
}

/// A curve in the (α0, k) plane along which one kind of change persists.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Curve {
    /// The change (at the seed).
    pub kind: ChangeKind,
    /// The gait.
    pub gait: Gait,
    /// One step or two per period.
    pub period: Period,
    /// Followed on the symmetric branch.
    pub symmetric: bool,
    /// The energy (J).
    pub energy: f64,
    /// The points, from one end to the other.
    pub points: Vec<CurvePoint>,
    /// How each end ends: `ends[0]` at `points[0]`, `ends[1]` at the last.
    pub ends: [CurveEnd; 2],
    /// The seed's (α0, k), where the change was located on a branch.
    pub seed: (f64, f64),
}

/// Why a curve could not be traced from a change.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "why")]
pub enum CurveError {
    /// The change's parameters are invalid.
    Params {
        /// The rejected parameter.
        error: ParamError,
    },
    /// The seed could not be put on the curve.
    NoSeed,
    /// An edge must be seeded by a branch in α0 or k.
    NotInPlane,
}

impl fmt::Display for CurveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CurveError::Params { error } => write!(f, "{error}"),
            CurveError::NoSeed => write!(f, "the change could not be followed in two parameters"),
            CurveError::NotInPlane => write!(f, "an edge is traced from a branch in alpha or k"),
        }
    }
}

impl std::error::Error for CurveError {}

/// Steps over which a curve must advance by at least the first step.
const STALL: usize = 16;

/// The two free parameters, in the order of q.
const PLANE: [Param; 2] = [Param::Alpha0, Param::Stiffness];

/// The problem of a change in the plane.
fn plane_problem(change: &Change, cfg: &ContinuationConfig) -> Result<Problem, CurveError> {
    let base = Params::new(change.params).map_err(|error| CurveError::Params { error })?;
    // A symmetric gait with its apex off midstance (Δx* ≠ 0: multi-peak
    // gaits) is followed on the mirror-symmetric problem.
    let at_midstance = change.dx.unwrap_or(0.0).abs() < SYMMETRIC_START * base.leg_length();
    let orbit = match (change.gait, change.on_symmetric_branch()) {
        (Gait::Running, _) => Orbit::Running,
        (Gait::Walking, true) if at_midstance => Orbit::SymmetricWalking,
        (Gait::Walking, true) => Orbit::MirrorWalking,
        (Gait::Walking, false) => Orbit::Walking,
    };
    Ok(Problem {
        base,
        orbit,
        period: change.period,
        free: PLANE.to_vec(),
        solver: cfg.solver,
    })
}

fn curve_point(problem: &Problem, e: &Eval, bounds_stability: bool) -> CurvePoint {
    CurvePoint {
        alpha_deg: e.params.alpha0_deg(),
        k: e.params.stiffness(),
        dx: (problem.orbit.gait() == Gait::Walking).then_some(e.state[0]),
        y: e.state[1],
        eigenvalues: e.eigenvalues(problem.orbit),
        bounds_stability,
    }
}

/// Whether the eigenvalues not on the unit circle at a change of `test`
/// lie inside it.
fn bounds_stability(test: CurveTest, orbit: Orbit, e: &Eval) -> bool {
    let eig = e.eigenvalues(orbit);
    let target = match test {
        CurveTest::Eigen(TestKind::PlusOne) => 1.0,
        CurveTest::Eigen(TestKind::MinusOne) => -1.0,
        CurveTest::Eigen(TestKind::ComplexPair) => return true,
        CurveTest::LegAtRest | CurveTest::ApexAtTouchdown => {
            return eig.iter().all(|l| l.abs() < 1.0)
        }
    };
    if eig.len() < 2 {
        return true;
    }
    let d = |l: &Complex| (l.re - target).hypot(l.im);
    let other = if d(&eig[0]) <= d(&eig[1]) {
        eig[1]
    } else {
        eig[0]
    };
    other.abs() < 1.0
}

/// The test function of a change, if it is traced as a test-function curve.
fn curve_test(kind: &ChangeKind) -> Option<CurveTest> {
    match kind {
        ChangeKind::Fold | ChangeKind::Pitchfork => Some(CurveTest::Eigen(TestKind::PlusOne)),
        ChangeKind::PeriodDoubling => Some(CurveTest::Eigen(TestKind::MinusOne)),
        ChangeKind::NeimarkSacker { .. } => Some(CurveTest::Eigen(TestKind::ComplexPair)),
        ChangeKind::BranchEnd {
            cause:
                EndCause::Step {
                    failure: StepFailure::InvalidApex(a),
                },
        } => match a {
            ApexError::LegTooLong { .. } => Some(CurveTest::LegAtRest),
            ApexError::BelowTouchdown { .. } => Some(CurveTest::ApexAtTouchdown),
            _ => None,
        },
        ChangeKind::BranchEnd { .. } => None,
    }
}

/// The curve of `change` in the (α0, k) plane at its Es, within `window`.
pub fn trace_curve(
    change: &Change,
    window: &Window,
    cfg: &ContinuationConfig,
) -> Result<Curve, CurveError> {
    let problem = plane_problem(change, cfg)?;
    let (points, ends) = match curve_test(&change.kind) {
        Some(test) => trace_test(change, problem.clone(), test, window, cfg)?,
        None => trace_edge(change, problem.clone(), window, cfg)?,
    };
    Ok(Curve {
        kind: change.kind,
        gait: change.gait,
        period: change.period,
        symmetric: matches!(
            problem.orbit,
            Orbit::SymmetricWalking | Orbit::MirrorWalking
        ),
        energy: change.params.energy,
        points,
        ends,
        seed: (change.params.alpha0_deg, change.params.stiffness),
    })
}

/// The point where `b`'s plane coordinates left `window`, at its edge.
fn clip<S: System>(
    sys: &S,
    cfg: &ContinuationConfig,
    a: &Point,
    b: &Point,
    window: &Window,
    d: usize,
) -> Option<Point> {
    let lim = [
        (
            window.alpha.0 / scale(PLANE[0]),
            window.alpha.1 / scale(PLANE[0]),
        ),
        (window.k.0 / scale(PLANE[1]), window.k.1 / scale(PLANE[1])),
    ];
    // The first edge crossed, by the fraction of the step.
    let mut best: Option<(f64, usize, f64)> = None;
    for (i, (lo, hi)) in lim.iter().enumerate() {
        let (qa, qb) = (a.x[d + i], b.x[d + i]);
        for edge in [*lo, *hi] {
            if (qa - edge) * (qb - edge) < 0.0 || (qb == edge && qa != edge) {
                let w = (edge - qa) / (qb - qa);
                if best.is_none_or(|(bw, _, _)| w < bw) {
                    best = Some((w, i, edge));
                }
            }
        }
    }
    let (w, i, edge) = best?;
    let mut x = axpy(
        &a.x,
        w,
        &[
            b.x[0] - a.x[0],
            b.x[1] - a.x[1],
            b.x[2] - a.x[2],
            b.x[3] - a.x[3],
        ],
    );
    x[d + i] = edge;
    let mut t = [0.0; 4];
    t[d + i] = 1.0;
    correct(sys, cfg, &x, &t).ok().map(|(p, _)| p)
}

fn outside(window: &Window, e: &Eval) -> bool {
    !window.contains(e.params.alpha0_deg(), e.params.stiffness())
}

/// A test-function curve in both directions from the change.
fn trace_test(
    change: &Change,
    problem: Problem,
    test: CurveTest,
    window: &Window,
    cfg: &ContinuationConfig,
) -> Result<(Vec<CurvePoint>, [CurveEnd; 2]), CurveError> {
    let d = problem.orbit.dim();
    let n = d + 2;
    let sys = ChangeCurve::new(problem, test, cfg);
    let x0 = sys
        .problem
        .point([change.dx.unwrap_or(0.0), change.y], &sys.problem.base);
    // Onto the curve with the seed's own parameter held.
    let held = PLANE.iter().position(|p| *p == change.param).unwrap_or(0);
    let mut t_hold = [0.0; 4];
    t_hold[d + held] = 1.0;
    let (seed, _) = correct(&sys, cfg, &x0, &t_hold).map_err(|_| CurveError::NoSeed)?;
    let orbit = sys.problem.orbit;
    let mark = |e: &Eval| curve_point(&sys.problem, e, bounds_stability(test, orbit, e));
    let mut halves: Vec<(Vec<CurvePoint>, CurveEnd)> = Vec::new();
    for sign in [1.0, -1.0] {
        let mut prev = [0.0; 4];
        prev[d + 1 - held] = sign;
        let t = tangent_at(&sys, &seed, &prev)
            .or_else(|| {
                let mut alt = [0.0; 4];
                alt[d + held] = sign;
                tangent_at(&sys, &seed, &alt)
            })
            .ok_or(CurveError::NoSeed)?;
        let mut tracer = Tracer {
            point: seed.clone(),
            tangent: t,
            h: cfg.initial_step,
        };
        let mut pts = Vec::new();
        let mut farthest: f64 = 0.0;
        // The arclength of the last STALL steps: a curve that crawls has
        // met a singular point (it is not followed on).
        let mut recent: std::collections::VecDeque<f64> = std::collections::VecDeque::new();
        let end = loop {
            if pts.len() >= cfg.max_points {
                break CurveEnd::PointLimit;
            }
            if recent.len() == STALL && recent.iter().sum::<f64>() < cfg.initial_step {
                break CurveEnd::Lost;
            }
            match tracer.step(&sys, cfg) {
                Err(stuck) => {
                    let (last, cause) =
                        locate_end(&sys, cfg, &tracer.point, &tracer.tangent, stuck.sigma);
                    if last.x != tracer.point.x {
                        pts.push(mark(&last.eval));
                    }
                    break match cause {
                        EndCause::NotSmooth => CurveEnd::Lost,
                        cause => CurveEnd::Grazes { cause },
                    };
                }
                Ok(acc) => {
                    let new = tracer.point.clone();
                    recent.push_back(acc.sigma);
                    if recent.len() > STALL {
                        recent.pop_front();
                    }
                    if outside(window, &new.eval) {
                        if let Some(p) = clip(&sys, cfg, &acc.from, &new, window, d) {
                            pts.push(mark(&p.eval));
                        }
                        break CurveEnd::Window;
                    }
                    if test == CurveTest::Eigen(TestKind::ComplexPair) {
                        let (da, db) = (
                            discriminant(&acc.from.eval.jacobian),
                            discriminant(&new.eval.jacobian),
                        );
                        if changes_sign(da, db) {
                            let psi = |e: &Eval| discriminant(&e.jacobian);
                            let at = locate_zero(
                                &sys,
                                cfg,
                                &acc.from,
                                &acc.from_tangent,
                                da,
                                &new,
                                acc.sigma,
                                db,
                                &psi,
                            );
                            let j = &at.eval.jacobian;
                            pts.push(mark(&at.eval));
                            break CurveEnd::Meets {
                                plus_one: j[0][0] + j[1][1] > 0.0,
                            };
                        }
                    }
                    pts.push(mark(&new.eval));
                    let r = distance(&new.x, &seed.x, n);
                    farthest = farthest.max(r);
                    if farthest > 4.0 * acc.sigma && r < acc.sigma {
                        break CurveEnd::Closed;
                    }
                }
            }
        };
        halves.push((pts, end));
        if matches!(end, CurveEnd::Closed) {
            break;
        }
    }
    Ok(join(mark(&seed.eval), halves))
}

/// The curve from its two halves (each from the seed outwards).
fn join(
    seed: CurvePoint,
    halves: Vec<(Vec<CurvePoint>, CurveEnd)>,
) -> (Vec<CurvePoint>, [CurveEnd; 2]) {
    let mut it = halves.into_iter();
    let (fwd, end_f) = it.next().unwrap_or((Vec::new(), CurveEnd::Lost));
    let (back, end_b) = it.next().unwrap_or((Vec::new(), CurveEnd::Closed));
    let mut pts: Vec<CurvePoint> = back.into_iter().rev().collect();
    pts.push(seed);
    pts.extend(fwd);
    (pts, [end_b, end_f])
}

/// The plane coordinates (scaled) of a point of `problem`.
fn plane_of(x: &Vector, d: usize) -> [f64; 2] {
    [x[d], x[d + 1]]
}

/// An edge: each next point by continuing the branch across the curve so
/// far and locating where it ends.
fn trace_edge(
    change: &Change,
    problem: Problem,
    window: &Window,
    cfg: &ContinuationConfig,
) -> Result<(Vec<CurvePoint>, [CurveEnd; 2]), CurveError> {
    let held = PLANE
        .iter()
        .position(|p| *p == change.param)
        .ok_or(CurveError::NotInPlane)?;
    let d = problem.orbit.dim();
    let tol = cfg.residual_tol * problem.base.leg_length();
    let x0 = problem.point([change.dx.unwrap_or(0.0), change.y], &problem.base);
    let q0 = plane_of(&x0, d);
    // The outward normal: the seed branch's direction of travel.
    let mut n0 = [0.0; 2];
    n0[held] = if change.direction < 0.0 { -1.0 } else { 1.0 };
    let fine = ContinuationConfig {
        locate_tol: 1e-7,
        ..*cfg
    };
    let stable = change.stable_before;
    let mark = |e: &Eval, stable: bool| curve_point(&problem, e, stable);
    let seed_pt = {
        let sys = Across {
            problem: problem.clone(),
            origin: q0,
            dir: n0,
            tol,
        };
        let mut x = x0;
        x[d] = 0.0;
        let e = sys.problem.eval(&sys.full(&x), false);
        match e {
            Ok(e) => mark(&e, stable),
            Err(_) => return Err(CurveError::NoSeed),
        }
    };
    let mut halves = Vec::new();
    for sign in [1.0, -1.0] {
        let mut pts: Vec<CurvePoint> = Vec::new();
        // The last edge point's state, and the state of the last start
        // inside (the better guess: the edge point's own state may lie just
        // outside the next point's domain).
        let (mut q, mut u) = (q0, [x0[0], x0[1]]);
        let mut u_in: Option<[f64; 2]> = None;
        let mut n = n0;
        let mut tau = [-sign * n0[1], sign * n0[0]];
        let mut h = cfg.initial_step * 4.0;
        let end = loop {
            if pts.len() >= cfg.max_points {
                break CurveEnd::PointLimit;
            }
            if h < 1e-4 {
                break CurveEnd::Lost;
            }
            let p = [q[0] + h * tau[0], q[1] + h * tau[1]];
            let guesses: Vec<[f64; 2]> = u_in.into_iter().chain([u]).collect();
            match cross(&problem, &fine, tol, p, n, &guesses, h) {
                Crossed::End { at, theta } => {
                    // Until two points give the curve's direction, any
                    // crossing will do; then a large offset means the
                    // step was too long for the curve's bend.
                    if !pts.is_empty() && theta.abs() > 0.5 * h {
                        h *= 0.5;
                        continue;
                    }
                    let qn = plane_of(&at.x_full, d);
                    if !window.contains(qn[0] * scale(PLANE[0]), qn[1] * scale(PLANE[1])) {
                        break CurveEnd::Window;
                    }
                    let step = [qn[0] - q[0], qn[1] - q[1]];
                    let len = step[0].hypot(step[1]);
                    if len == 0.0 {
                        break CurveEnd::Lost;
                    }
                    let t_new = [step[0] / len, step[1] / len];
                    // The normal keeps its side.
                    let mut n_new = [t_new[1], -t_new[0]];
                    if n_new[0] * n[0] + n_new[1] * n[1] < 0.0 {
                        n_new = [-n_new[0], -n_new[1]];
                    }
                    pts.push(mark(&at.eval, at.stable));
                    q = qn;
                    u = [at.eval_u[0], at.eval_u[1]];
                    u_in = Some(at.start_u);
                    tau = t_new;
                    n = n_new;
                    if theta.abs() < 0.1 * h {
                        h = (h * 1.5).min(4.0 * cfg.max_step);
                    }
                }
                Crossed::Turns => break CurveEnd::Turns,
                Crossed::NoStart => h *= 0.5,
            }
        };
        halves.push((pts, end));
    }
    Ok(join(seed_pt, halves))
}

/// What continuing a branch across an edge found.
enum Crossed {
    /// The branch ends at `at`, `theta` from the predicted point along the normal.
    End { at: Box<EdgePoint>, theta: f64 },
    /// The branch turns back before it ends.
    Turns,
    /// No fixed point inside to start from.
    NoStart,
}

/// A located point of an edge.
struct EdgePoint {
    x_full: Vector,
    eval: Eval,
    eval_u: [f64; 2],
    /// The state of the crossing's start inside.
    start_u: [f64; 2],
    stable: bool,
}

/// Continues the branch along the line p + θ n from inside (θ = −h/2,
/// −h or −2h, Newton from each of the apex coordinates `guesses`) until it
/// ends, and locates the end.
fn cross(
    problem: &Problem,
    cfg: &ContinuationConfig,
    tol: f64,
    p: [f64; 2],
    n: [f64; 2],
    guesses: &[[f64; 2]],
    h: f64,
) -> Crossed {
    let d = problem.orbit.dim();
    let sys = Across {
        problem: problem.clone(),
        origin: p,
        dir: n,
        tol,
    };
    let mut hold = [0.0; 4];
    hold[d] = 1.0;
    let mut start = None;
    'search: for u in guesses {
        for theta0 in [-0.5 * h, -h, -2.0 * h] {
            let mut x = [u[0], u[1], 0.0, 0.0];
            x[d] = theta0;
            if let Ok((pt, _)) = correct(&sys, cfg, &x, &hold) {
                start = Some(pt);
                break 'search;
            }
        }
    }
    let Some(start) = start else {
        return Crossed::NoStart;
    };
    let Some(t) = tangent_at(&sys, &start, &hold) else {
        return Crossed::NoStart;
    };
    let start_u = [start.x[0], start.x[1]];
    let mut tracer = Tracer {
        point: start,
        tangent: t,
        h: 0.25 * h,
    };
    for _ in 0..32 {
        let tq = tracer.tangent[d];
        match tracer.step(&sys, cfg) {
            Ok(_) => {
                if tracer.tangent[d] * tq < 0.0 {
                    return Crossed::Turns;
                }
                if tracer.point.x[d] > 4.0 * h {
                    return Crossed::NoStart;
                }
            }
            Err(stuck) => {
                let (last, _) = locate_end(&sys, cfg, &tracer.point, &tracer.tangent, stuck.sigma);
                let theta = last.x[d];
                let eig = last.eval.eigenvalues(problem.orbit);
                return Crossed::End {
                    at: Box::new(EdgePoint {
                        x_full: sys.full(&last.x),
                        eval_u: [last.x[0], last.x[1]],
                        start_u,
                        stable: eig.iter().all(|l| l.abs() < 1.0),
                        eval: last.eval,
                    }),
                    theta,
                };
            }
        }
    }
    Crossed::NoStart
}
