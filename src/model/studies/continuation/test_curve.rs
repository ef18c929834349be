//! A test-function curve: a change of the eigenvalues (or the apex's own
//! limit) continued in (u, α0, k) with its test function ψ = 0
//! ([`super::system::ChangeCurve`]), one way from the change (`sign`: +1
//! forward, −1 backward; `curve.rs` joins the two).

use super::change::{Change, EndCause};
use super::config::ContinuationConfig;
use super::locate::{locate_end, locate_zero};
use super::plane_curve::{
    clip, curve_point, outside, CurveEnd, CurveError, CurvePoint, Window, PLANE, STALL,
};
use super::problem::{Eval, Orbit, Problem};
use super::system::{ChangeCurve, CurveTest};
use super::test_functions::{changes_sign, discriminant, TestKind};
use super::tracer::{correct, distance, tangent_at, Tracer};
use crate::model::maps::linalg::Complex;

/// The discriminant ((tr J)/2)² − det J within which a curve of the complex
/// pair has met the real axis (located meetings reach about 1e-13).
const MEETS_TOL: f64 = 1e-8;

/// Whether the eigenvalues not on the unit circle at a change of `test`
/// lie inside it.
pub(super) fn bounds_stability(test: CurveTest, orbit: Orbit, e: &Eval) -> bool {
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

/// A test-function curve one way (`sign`) from the change: the seed's
/// point, the points after it and how that half ends.
pub(super) fn trace_test(
    change: &Change,
    problem: Problem,
    test: CurveTest,
    window: &Window,
    cfg: &ContinuationConfig,
    sign: f64,
) -> Result<(CurvePoint, Vec<CurvePoint>, CurveEnd), CurveError> {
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
                        // Where the corrections fail before the zero (J − I
                        // or J + I turns singular there, the meeting point
                        // of the curves), the point past it with a real
                        // pair is no point of this curve: the curve ends at
                        // its last point with the complex pair.
                        let f = psi(&at.eval);
                        let past = changes_sign(da, f) && f.abs() > MEETS_TOL;
                        let j = &at.eval.jacobian;
                        if !past {
                            pts.push(mark(&at.eval));
                        }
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
    Ok((mark(&seed.eval), pts, end))
}
