//! An edge: a branch end where a step fails, traced point by point by
//! continuing the branch across the curve so far along its normal and
//! bisecting where it ends ([`super::system::Across`]).

use super::change::Change;
use super::config::ContinuationConfig;
use super::linear::Vector;
use super::locate::locate_end;
use super::plane_curve::{curve_point, plane_of, CurveEnd, CurveError, CurvePoint, Window, PLANE};
use super::problem::{Eval, Problem};
use super::system::Across;
use super::tracer::{correct, tangent_at, Tracer};

/// An edge one way (`sign`: +1 forward, −1 backward) from the change: each
/// next point by continuing the branch across the curve so far and
/// locating where it ends. The seed's point, the points after it and how
/// that half ends.
pub(super) fn trace_edge(
    change: &Change,
    problem: Problem,
    window: &Window,
    cfg: &ContinuationConfig,
    sign: f64,
) -> Result<(CurvePoint, Vec<CurvePoint>, CurveEnd), CurveError> {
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
                let unit = |i: usize| problem.unit(PLANE[i]);
                if !window.contains(qn[0] * unit(0), qn[1] * unit(1)) {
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
    Ok((seed_pt, pts, end))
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
