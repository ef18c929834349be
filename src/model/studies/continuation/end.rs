//! A branch's end located as the zero of a margin (`super::margin`): the
//! point of the branch where the step's last admissible event order
//! grazes, found by the secant method on the margin along the arclength σ
//! of the hyperplanes orthogonal to the tangent at the point the
//! bisection reached (`super::locate::locate_end`), to
//! [`ContinuationConfig::locate_tol`] in σ (`docs/continuation.md`, "the
//! end of the branch").
//!
//! Along the branch a margin vanishes linearly at its end, even where the
//! Jacobian grows without bound there (for A's branch in k the least
//! rising minimum of vy falls by 2.1e-4 m/s per 1e-5 m of y*, evenly to
//! 1 %, while |λ| grows past 500), so the secant converges superlinearly.
//! Points past the end cannot be reached: a correction there fails, or
//! converges to a point whose margin is not positive. Either bounds the
//! next trial (the midpoint between the last point reached and it); since
//! near a grazing a correction can also fail because its predicted point
//! (on the tangent at the last point reached, off the branch by about
//! κ s²/2) lies past the grazing while the branch point does not, the
//! bound is forgotten once a nearer point is reached. Trials aim short of
//! the secant's zero ([`AIM`]) for the same reason.
//!
//! Where the map's own noise keeps corrections from converging near the
//! end — the apex flattens (ÿ → 0), so its horizontal place, fixed by
//! vy = 0, moves by the integrator's error in vy divided by ÿ, and
//! ∂R_Δx/∂y grows like 1/sqrt of the margin off the branch — the zero is
//! extrapolated from the last three points reached by quadratics in σ
//! (the margin, the parameter and the state are smooth along the branch
//! there: A's branch in Es has y* − (l0 − mg/k) = 4.6e-4 m per J, to 1 %).

use super::change::EndCause;
use super::config::ContinuationConfig;
use super::linear::{axpy, dot, sub, Vector};
use super::margin::Margin;
use super::problem::{EvalError, Orbit};
use super::tracer::{correct, point_at, tangent_at, Point, System};
use crate::model::maps::linalg::Mat2;

/// Most trials of one location.
const MAX_TRIALS: usize = 60;

/// The fraction of the secant's step to its zero that a trial goes: short
/// of it, so that the predicted point, off the branch by about κ s²/2 on
/// a curve of curvature κ, still lies on the branch's side of the
/// grazing; the gap shrinks tenfold per trial and faster as the secant
/// closes in.
const AIM: f64 = 0.9;

/// The end of a branch on a margin.
#[derive(Clone, Debug, PartialEq)]
pub struct MarginEnd {
    /// The end: the last point reached, within the tolerance of the
    /// margin's zero, or the zero extrapolated from the last points
    /// reached (`extrapolated` > 0; its state Jacobian extrapolated with
    /// it, its parameter derivatives those of `reached`).
    pub point: Point,
    /// The last point of the branch reached (a fixed point to the
    /// corrector's tolerance).
    pub reached: Point,
    /// The margin that vanishes there.
    pub margin: Margin,
    /// Its value at `point`.
    pub value: f64,
    /// The arclength over which `point` was extrapolated from the last
    /// point reached (0: it was reached).
    pub extrapolated: f64,
    /// Why the branch does not go on: the branch's extension evaluated
    /// [`ContinuationConfig::past_end`] past the zero.
    pub cause: EndCause,
}

/// Why no margin locates the end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NoMarginEnd {
    /// No tangent at the point reached, or no point behind it.
    NoStart,
    /// No margin is positive and falling there with its zero within
    /// [`ContinuationConfig::end_step`].
    NoMargin,
    /// The branch could not be followed to the margin's zero: the last
    /// point reached has the margin `value`, predicted `gap` (arclength)
    /// short of its zero.
    Unreached {
        /// The margin.
        margin: Margin,
        /// Its value at the last point reached.
        value: f64,
        /// The predicted arclength from there to the zero.
        gap: f64,
    },
}

/// One point reached: σ, the point, the margin there.
struct Reached {
    sigma: f64,
    point: Point,
    m: f64,
}

/// The end of the branch near `reached` (the bisection's last point, `dir`
/// the direction of travel there) as the zero of the margin that explains
/// it, or why there is none.
pub fn locate_margin_end<S: System>(
    sys: &S,
    cfg: &ContinuationConfig,
    reached: &Point,
    dir: &Vector,
) -> Result<MarginEnd, NoMarginEnd> {
    let problem = sys.problem();
    let n = sys.unknowns();
    let t = tangent_at(sys, reached, dir).ok_or(NoMarginEnd::NoStart)?;
    // Behind the point reached (further back where the map's noise keeps
    // corrections from converging near the end).
    let behind = [1.0, 10.0, 100.0]
        .iter()
        .find_map(|f| point_at(sys, cfg, &reached.x, &t, -f * cfg.margin_probe).ok())
        .ok_or(NoMarginEnd::NoStart)?;
    let sigma_of = |x: &Vector| dot(&t, &sub(x, &reached.x), n);
    // The margin whose zero the secant through the two points puts
    // nearest ahead.
    let mut chosen: Option<(Margin, f64, f64, f64)> = None;
    for margin in Margin::ALL {
        let (Some(m1), Some(m0)) = (
            margin.value(problem, &reached.eval),
            margin.value(problem, &behind.eval),
        ) else {
            continue;
        };
        let slope = (m1 - m0) / (0.0 - sigma_of(&behind.x));
        if !(m1 > 0.0 && slope < 0.0) {
            continue;
        }
        let gap = m1 / -slope;
        if gap <= cfg.end_step && chosen.is_none_or(|c| gap < c.3) {
            chosen = Some((margin, m0, m1, gap));
        }
    }
    let (margin, m0, m1, _) = chosen.ok_or(NoMarginEnd::NoMargin)?;
    // Every point reached, in the order of σ.
    let mut seen = vec![
        Reached {
            sigma: sigma_of(&behind.x),
            point: behind,
            m: m0,
        },
        Reached {
            sigma: 0.0,
            point: reached.clone(),
            m: m1,
        },
    ];
    // The last trial that failed since the last point reached: the next
    // trial lies before it.
    let mut hi = f64::INFINITY;
    let mut zero = 0.0;
    for _ in 0..MAX_TRIALS {
        let [prev, lo] = [&seen[seen.len() - 2], &seen[seen.len() - 1]];
        let slope = (lo.m - prev.m) / (lo.sigma - prev.sigma);
        zero = if slope < 0.0 {
            lo.sigma + lo.m / -slope
        } else {
            f64::INFINITY
        };
        if zero - lo.sigma <= cfg.locate_tol || hi - lo.sigma <= cfg.locate_tol {
            break;
        }
        let s = (lo.sigma + AIM * (zero - lo.sigma)).min(0.5 * (lo.sigma + hi));
        if !s.is_finite() {
            break;
        }
        // On the tangent at the last point reached, in the hyperplane at s.
        let Some(tl) = tangent_at(sys, &lo.point, &t) else {
            break;
        };
        let pred = axpy(&lo.point.x, (s - lo.sigma) / dot(&t, &tl, n), &tl);
        let trial = correct(sys, cfg, &pred, &t)
            .ok()
            .and_then(|(pt, _)| margin.value(problem, &pt.eval).map(|m| (pt, m)));
        match trial {
            Some((point, m)) if m > 0.0 => {
                // A failure may have been the prediction's own (off the
                // branch by more than the margin allows): forgotten.
                hi = f64::INFINITY;
                seen.push(Reached {
                    sigma: sigma_of(&point.x),
                    point,
                    m,
                });
            }
            _ => hi = s,
        }
    }
    let [prev, lo] = [&seen[seen.len() - 2], &seen[seen.len() - 1]];
    let gap = zero - lo.sigma;
    let q = lo.point.x[n - 1];
    let past_by = cfg.past_end * q.abs().max(1.0);
    if gap <= cfg.locate_tol {
        // The branch's extension just past the zero, on the last chord.
        let chord = sub(&lo.point.x, &prev.point.x);
        let past = axpy(
            &lo.point.x,
            (zero + past_by - lo.sigma) / (lo.sigma - prev.sigma),
            &chord,
        );
        let cause = extension_cause(sys, &past);
        return Ok(MarginEnd {
            reached: lo.point.clone(),
            point: lo.point.clone(),
            margin,
            value: lo.m,
            cause,
            extrapolated: 0.0,
        });
    }
    let value = lo.m;
    extrapolate(sys, cfg, &t, margin, &mut seen, gap, past_by).ok_or(NoMarginEnd::Unreached {
        margin,
        value,
        gap,
    })
}

/// Where no correction converges near the zero (the map's own noise grows
/// there, as where the apex flattens: its horizontal place is fixed by
/// vy = 0 at a rate ÿ → 0), the zero extrapolated from the last three
/// points reached (`seen`, in the order of σ; a third one behind the first
/// two if there are only two, predicted on their chord): the quadratic
/// through their margins, and the point on the quadratic through them.
/// `None` if no third point is reached, or if the quadratic has no zero
/// within `2 gap` ahead of the last point.
fn extrapolate<S: System>(
    sys: &S,
    cfg: &ContinuationConfig,
    t: &Vector,
    margin: Margin,
    seen: &mut Vec<Reached>,
    gap: f64,
    past_by: f64,
) -> Option<MarginEnd> {
    let problem = sys.problem();
    let n = sys.unknowns();
    if seen.len() < 3 {
        let (a, b) = (&seen[0], &seen[1]);
        let back = a.sigma - (b.sigma - a.sigma).max(gap);
        let chord = sub(&b.point.x, &a.point.x);
        let pred = axpy(&a.point.x, (back - a.sigma) / (b.sigma - a.sigma), &chord);
        let (point, _) = correct(sys, cfg, &pred, t).ok()?;
        let m = margin.value(problem, &point.eval)?;
        let sigma = a.sigma + dot(t, &sub(&point.x, &a.point.x), n);
        seen.insert(0, Reached { sigma, point, m });
    }
    let lo = &seen[seen.len() - 1];
    let nodes: Vec<(f64, Vector, f64)> = seen[seen.len() - 3..]
        .iter()
        .map(|r| (r.sigma, r.point.x, r.m))
        .collect();
    let d = (lo.sigma - nodes[0].0).max(gap);
    // Lagrange's weights at σ.
    let weights = |s: f64| -> [f64; 3] {
        let mut w = [1.0; 3];
        for (i, wi) in w.iter_mut().enumerate() {
            for (j, node) in nodes.iter().enumerate() {
                if i != j {
                    *wi *= (s - node.0) / (nodes[i].0 - node.0);
                }
            }
        }
        w
    };
    let m_at = |s: f64| -> f64 { weights(s).iter().zip(&nodes).map(|(w, nd)| w * nd.2).sum() };
    // Newton on the quadratic from the secant's zero.
    let mut s = lo.sigma + gap;
    for _ in 0..20 {
        let h = 1e-3 * d;
        let slope = (m_at(s + h) - m_at(s - h)) / (2.0 * h);
        let step = m_at(s) / slope;
        s -= step;
        if step.abs() <= 1e-3 * cfg.locate_tol {
            break;
        }
    }
    if !(s > lo.sigma && s <= lo.sigma + 2.0 * gap) {
        return None;
    }
    let x_at = |s: f64| -> Vector {
        let w = weights(s);
        let mut x = [0.0; 4];
        for (wi, nd) in w.iter().zip(&nodes) {
            x = axpy(&x, *wi, &nd.1);
        }
        x
    };
    // The map at the end itself is singular (off the branch its Jacobian
    // grows without bound there, and Newton cannot converge near it): the
    // parameters, the state, the images and the state Jacobian (whence the
    // end's eigenvalues) are the extrapolation's, on the same quadratics;
    // the parameter derivatives the last point's.
    let x = x_at(s);
    let dim = problem.orbit.dim();
    let w = weights(s);
    let evals: Vec<&super::problem::Eval> = seen[seen.len() - 3..]
        .iter()
        .map(|r| &r.point.eval)
        .collect();
    let mut eval = lo.point.eval.clone();
    eval.params = problem.params_at(&x[dim..dim + problem.free.len()]).ok()?;
    eval.state = problem.state_at(&x[..dim]);
    let on = |f: &dyn Fn(&super::problem::Eval) -> f64| -> f64 {
        w.iter().zip(&evals).map(|(wi, e)| wi * f(e)).sum()
    };
    let j = &mut eval.jacobian;
    if problem.orbit == Orbit::Running {
        j[1][1] = on(&|e| e.jacobian[1][1]);
    } else {
        let tr = on(&|e| e.jacobian[0][0] + e.jacobian[1][1]);
        let det = on(&|e| {
            let m = &e.jacobian;
            m[0][0] * m[1][1] - m[0][1] * m[1][0]
        });
        *j = with_invariants(*j, tr, det)?;
    }
    for (k, image) in eval.images.iter_mut().enumerate() {
        *image = [0.0; 2];
        for (wi, e) in w.iter().zip(&evals) {
            let from = e.images.get(k)?;
            image[0] += wi * from[0];
            image[1] += wi * from[1];
        }
    }
    let value = margin.value(problem, &eval)?;
    let cause = extension_cause(sys, &x_at(s + past_by));
    let point = Point {
        x,
        eval,
        rows: lo.point.rows,
    };
    Some(MarginEnd {
        point,
        reached: lo.point.clone(),
        margin,
        value,
        cause,
        extrapolated: s - lo.sigma,
    })
}

/// `j` with the trace `tr` and the determinant `det`: its diagonal shifted
/// by the same amount and its off-diagonal entries scaled by the same
/// factor. Near an end where the apex flattens, ∂R_Δx/∂y grows along the
/// branch like 1/sqrt of the margin and ∂R_y/∂Δx shrinks as it grows, so
/// the entries cannot be extrapolated, while the trace and the determinant
/// (whence the eigenvalues) are smooth (A's branch in Es: the product of
/// the two within 2e-4 over the last 1.7e-4 J, ∂R_Δx/∂y from 3.4e5 to
/// 6.3e5). `None` where the scaling would change the off-diagonal's sign.
fn with_invariants(j: Mat2, tr: f64, det: f64) -> Option<Mat2> {
    let shift = 0.5 * (tr - j[0][0] - j[1][1]);
    let (a, d) = (j[0][0] + shift, j[1][1] + shift);
    let bc = j[0][1] * j[1][0];
    let r = (a * d - det) / bc;
    if !(r.is_finite() && r > 0.0) {
        return None;
    }
    let f = r.sqrt();
    Some([[a, f * j[0][1]], [f * j[1][0], d]])
}

/// Why the branch does not go on, from `past`, its extension just past
/// the margin's zero: the step's failure there, or, where the step is
/// defined (it ends at another apex, as the spurious one just after the
/// takeoff where the apex guard grazes above the touchdown height),
/// [`EndCause::NotSmooth`].
fn extension_cause<S: System>(sys: &S, past: &Vector) -> EndCause {
    match sys.evaluate(past) {
        Err(EvalError::Step(failure)) => EndCause::Step { failure },
        Err(EvalError::Params(error)) => EndCause::Params { error },
        Ok(_) => EndCause::NotSmooth,
    }
}
