//! Pseudo-arclength continuation of the zeros of n − 1 equations in n
//! unknowns (Keller; Allgower & Georg): the predictor steps along the
//! tangent (the null vector of the equations' derivative), the corrector
//! is Newton's method on the equations bordered by the hyperplane through
//! the predicted point orthogonal to the tangent, and the step length
//! adapts to the corrector's work. It goes round folds, where the
//! parameter turns back.
//!
//! One machine serves both one-parameter branches (the fixed-point
//! equations in (u, q)) and two-parameter curves (the fixed-point
//! equations and a test function in (u, q1, q2)): a [`System`].

use super::config::ContinuationConfig;
use super::linear::{axpy, dot, max_abs, norm, solve, sub, tangent, Matrix, Vector};
use super::problem::{Eval, EvalError, Problem};

/// Equations to continue: `rows() = unknowns() − 1` of them.
pub trait System {
    /// The problem whose map is evaluated.
    fn problem(&self) -> &Problem;
    /// The number of unknowns n (≤ 4).
    fn unknowns(&self) -> usize;
    /// The residual (n − 1 entries, each already divided by its
    /// tolerance), its derivative rows (likewise scaled) and the map's
    /// evaluation at `x`.
    fn evaluate(&self, x: &Vector) -> Result<(Vector, Matrix, Eval), EvalError>;
    /// A new correction begins (a system may keep derivatives it computed
    /// by differences for the rest of a correction).
    fn begin(&self) {}
    /// Why a point the corrector converged to is not on the curve after
    /// all, as a measure (m), or None (the default: every zero counts).
    /// A rejected point is a failed step: the step is halved and tried
    /// again.
    fn rejects(&self, _point: &Point) -> Option<f64> {
        None
    }
}

/// A point on the curve with the map there.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// The unknowns.
    pub x: Vector,
    /// The map at `x`.
    pub eval: Eval,
    /// The scaled residual's derivative rows at `x`.
    pub rows: Matrix,
}

/// Why a correction failed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CorrectorFailure {
    /// The map failed (at the predicted point itself if `at_start`).
    Eval {
        /// The failure.
        error: EvalError,
        /// At the first iterate (the predicted point).
        at_start: bool,
    },
    /// Newton did not converge within the iterations allowed.
    NoConvergence,
    /// The bordered system was singular.
    Singular,
    /// Newton converged to a zero the system rejects
    /// ([`System::rejects`]), by this measure (m).
    Rejected {
        /// The system's measure of the point.
        measure: f64,
    },
}

/// Newton on [equations; t·(x − x_pred)] = 0 from `x_pred`: the point on
/// the curve in the hyperplane through `x_pred` orthogonal to `t`, and the
/// iterations it took.
pub fn correct<S: System>(
    sys: &S,
    cfg: &ContinuationConfig,
    x_pred: &Vector,
    t: &Vector,
) -> Result<(Point, usize), CorrectorFailure> {
    let n = sys.unknowns();
    sys.begin();
    let mut x = *x_pred;
    let mut last_step = f64::INFINITY;
    for it in 0..cfg.max_iterations {
        let (r, rows, eval) = sys.evaluate(&x).map_err(|error| CorrectorFailure::Eval {
            error,
            at_start: it == 0,
        })?;
        let converged = max_abs(&r, n - 1) <= 1.0 && last_step <= cfg.step_tol;
        if converged {
            return Ok((Point { x, eval, rows }, it));
        }
        let mut a = rows;
        a[n - 1] = *t;
        let mut g = r;
        g[n - 1] = dot(
            t,
            &[
                x[0] - x_pred[0],
                x[1] - x_pred[1],
                x[2] - x_pred[2],
                x[3] - x_pred[3],
            ],
            n,
        );
        let minus_g = [-g[0], -g[1], -g[2], -g[3]];
        let d = solve(&a, &minus_g, n).ok_or(CorrectorFailure::Singular)?;
        last_step = max_abs(&d, n);
        x = axpy(&x, 1.0, &d);
    }
    Err(CorrectorFailure::NoConvergence)
}

/// The unit tangent at `point`, oriented along `prev`.
pub fn tangent_at<S: System>(sys: &S, point: &Point, prev: &Vector) -> Option<Vector> {
    tangent(&point.rows, sys.unknowns(), prev)
}

/// An accepted step.
#[derive(Clone, Debug, PartialEq)]
pub struct Accepted {
    /// The point it started from.
    pub from: Point,
    /// The tangent there (the direction of the predictor).
    pub from_tangent: Vector,
    /// The step's arclength along `from_tangent`: the new point lies in the
    /// hyperplane `from_tangent · (x − from.x) = sigma`.
    pub sigma: f64,
}

/// Why the tracer could not step on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stuck {
    /// The last failure.
    pub failure: CorrectorFailure,
    /// The step length it was tried at.
    pub sigma: f64,
}

/// The moving end of a curve: the last point, its tangent and the step.
#[derive(Clone, Debug, PartialEq)]
pub struct Tracer {
    /// The last point.
    pub point: Point,
    /// Its unit tangent, in the direction of travel.
    pub tangent: Vector,
    /// The next step's length.
    pub h: f64,
}

impl Tracer {
    /// One predictor–corrector step with step-size control: halves the
    /// step on any failure or a tangent turning by more than the config's
    /// angle; a map failure at a predicted point closer than
    /// [`ContinuationConfig::end_step`], or a step shorter than
    /// [`ContinuationConfig::min_step`], ends the tracing ([`Stuck`]).
    pub fn step<S: System>(
        &mut self,
        sys: &S,
        cfg: &ContinuationConfig,
    ) -> Result<Accepted, Stuck> {
        let n = sys.unknowns();
        loop {
            let pred = axpy(&self.point.x, self.h, &self.tangent);
            let outcome = correct(sys, cfg, &pred, &self.tangent).and_then(|(pt, it)| {
                let moved = distance(&pt.x, &pred, n);
                if moved > cfg.verify_correction * self.h && !self.confirmed(sys, cfg, &pt, moved) {
                    return Err(CorrectorFailure::NoConvergence);
                }
                if let Some(measure) = sys.rejects(&pt) {
                    return Err(CorrectorFailure::Rejected { measure });
                }
                let t = tangent_at(sys, &pt, &self.tangent).ok_or(CorrectorFailure::Singular)?;
                if dot(&t, &self.tangent, n) < cfg.min_cos {
                    return Err(CorrectorFailure::NoConvergence);
                }
                // The chord to the new point must run along both tangents
                // too: a corrector that converged onto a neighbouring
                // branch (past a fold, where the two lie close and nearly
                // parallel) leaves along a chord across them.
                let chord = sub(&pt.x, &self.point.x);
                let len = norm(&chord, n);
                if len > 0.0
                    && (dot(&chord, &self.tangent, n) < cfg.min_cos * len
                        || dot(&chord, &t, n) < cfg.min_cos * len)
                {
                    return Err(CorrectorFailure::NoConvergence);
                }
                Ok((pt, t, it))
            });
            match outcome {
                Ok((pt, t, it)) => {
                    let from = std::mem::replace(&mut self.point, pt);
                    let from_tangent = std::mem::replace(&mut self.tangent, t);
                    let sigma = self.h;
                    // `it` Newton steps (the last one checked converged).
                    self.h = if it <= 3 {
                        (self.h * 1.6).min(cfg.max_step)
                    } else if it >= 5 {
                        self.h * 0.6
                    } else {
                        self.h
                    };
                    return Ok(Accepted {
                        from,
                        from_tangent,
                        sigma,
                    });
                }
                Err(failure) => {
                    let at_edge = matches!(failure, CorrectorFailure::Eval { at_start: true, .. })
                        && self.h <= cfg.end_step;
                    if at_edge || self.h * 0.5 < cfg.min_step {
                        return Err(Stuck {
                            failure,
                            sigma: self.h,
                        });
                    }
                    self.h *= 0.5;
                }
            }
        }
    }

    /// Whether two half steps from the last point arrive within half of
    /// `moved` (the correction that led to it) of `pt`
    /// ([`ContinuationConfig::verify_correction`]).
    fn confirmed<S: System>(
        &self,
        sys: &S,
        cfg: &ContinuationConfig,
        pt: &Point,
        moved: f64,
    ) -> bool {
        let n = sys.unknowns();
        let half = 0.5 * self.h;
        let first = axpy(&self.point.x, half, &self.tangent);
        let Ok((p1, _)) = correct(sys, cfg, &first, &self.tangent) else {
            return false;
        };
        let Some(t1) = tangent_at(sys, &p1, &self.tangent) else {
            return false;
        };
        let second = axpy(&p1.x, half, &t1);
        let Ok((p2, _)) = correct(sys, cfg, &second, &t1) else {
            return false;
        };
        distance(&p2.x, &pt.x, n) <= 0.5 * moved
    }
}

/// The point at arclength `sigma` from `from` along `t` (corrected onto the
/// curve in the hyperplane orthogonal to `t`).
pub fn point_at<S: System>(
    sys: &S,
    cfg: &ContinuationConfig,
    from: &Vector,
    t: &Vector,
    sigma: f64,
) -> Result<Point, CorrectorFailure> {
    correct(sys, cfg, &axpy(from, sigma, t), t).map(|(p, _)| p)
}

/// The distance of two points in the continuation's units.
pub fn distance(a: &Vector, b: &Vector, n: usize) -> f64 {
    norm(&[a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]], n)
}
