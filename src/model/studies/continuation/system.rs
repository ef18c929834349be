//! The two systems the tracer continues: the fixed-point equations in one
//! parameter (a branch), and the fixed-point equations with a test
//! function in two parameters (the curve along which a change persists).

use super::config::ContinuationConfig;
use super::linear::{Matrix, Vector};
use super::problem::{Eval, EvalError, Orbit, Problem};
use super::test_functions::TestKind;
use super::tracer::{Point, System};
use crate::model::maps::param::Param;
use serde::{Deserialize, Serialize};

/// How far inside its edge (units of l0) a margin curve is traced.
pub const EDGE_INSIDE: f64 = 1e-7;

/// What vanishes along a two-parameter curve besides F.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CurveTest {
    /// An eigenvalue on the unit circle.
    Eigen(TestKind),
    /// The stance leg at its rest length at the apex: |s| − l0 (walking;
    /// traced [`EDGE_INSIDE`] inside).
    LegAtRest,
    /// The apex at the touchdown height: y − l0 sin α0 (traced
    /// [`EDGE_INSIDE`] above).
    ApexAtTouchdown,
}

/// F(u, q) = R(s; p) − s = 0 in one free parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct FixedPoints {
    /// The problem (one free parameter).
    pub problem: Problem,
    /// The residual's tolerance (m).
    pub tol: f64,
    /// The largest |R_y(0, y) − y| (m) a symmetric branch's point may have.
    pub symmetry_tol: f64,
}

impl FixedPoints {
    /// The system of `problem` with the config's tolerance.
    pub fn new(problem: Problem, cfg: &ContinuationConfig) -> FixedPoints {
        let tol = cfg.residual_tol * problem.base.leg_length();
        let symmetry_tol = cfg.symmetry_tol * problem.base.leg_length();
        FixedPoints {
            problem,
            tol,
            symmetry_tol,
        }
    }
}

impl System for FixedPoints {
    fn problem(&self) -> &Problem {
        &self.problem
    }

    fn unknowns(&self) -> usize {
        self.problem.unknowns()
    }

    fn evaluate(&self, x: &Vector) -> Result<(Vector, Matrix, Eval), EvalError> {
        let e = self.problem.eval(x, true)?;
        let d = self.problem.orbit.dim();
        let f = self.problem.residual(&e);
        let rows = self.problem.residual_rows(&e);
        let mut r = [0.0; 4];
        let mut m = [[0.0; 4]; 4];
        for i in 0..d {
            r[i] = f[i] / self.tol;
            for c in 0..4 {
                m[i][c] = rows[i][c] / self.tol;
            }
        }
        Ok((r, m, e))
    }

    /// A symmetric branch's point must be a fixed point of the whole map.
    /// Its one equation R_Δx(0, y) = 0 also holds on the symmetric
    /// period-two orbits (a reversible map: two steps from one mid-stance
    /// apex to the next return), whose branch crosses at each period
    /// doubling; near one, Newton can land on it, where R_y(0, y) − y ≠ 0.
    fn rejects(&self, point: &Point) -> Option<f64> {
        let asym = self.problem.symmetry_residual(&point.eval).abs();
        (asym > self.symmetry_tol).then_some(asym)
    }
}

/// F(u, q1, q2) = 0 and ψ(u, q1, q2) = 0 for a test function ψ, in two
/// free parameters. ψ's gradient is taken by forward differences of the
/// exact Jacobian (step [`ContinuationConfig::gradient_step`]) once per
/// correction (a chord method in that row); ψ itself, and so the curve,
/// is exact. The margins' gradients are exact.
#[derive(Clone, Debug, PartialEq)]
pub struct ChangeCurve {
    /// The problem (two free parameters).
    pub problem: Problem,
    /// The test function.
    pub test: CurveTest,
    /// The residual's tolerance (m).
    pub tol: f64,
    /// The test function's tolerance.
    pub test_tol: f64,
    /// The relative difference step.
    pub gradient_step: f64,
    /// ψ's gradient by differences, kept for the rest of a correction.
    kept: std::cell::Cell<Option<Vector>>,
}

impl ChangeCurve {
    /// The curve of `test` = 0 for `problem` with the config's tolerances.
    pub fn new(problem: Problem, test: CurveTest, cfg: &ContinuationConfig) -> ChangeCurve {
        let tol = cfg.residual_tol * problem.base.leg_length();
        ChangeCurve {
            problem,
            test,
            tol,
            test_tol: cfg.test_tol,
            gradient_step: cfg.gradient_step,
            kept: std::cell::Cell::new(None),
        }
    }

    /// ψ at an evaluation (for a complex pair det J − 1 also where the pair
    /// is real: the tracer's caller stops there).
    pub fn psi(&self, e: &Eval) -> f64 {
        let j = &e.jacobian;
        match self.test {
            CurveTest::Eigen(TestKind::ComplexPair) => j[0][0] * j[1][1] - j[0][1] * j[1][0] - 1.0,
            // det(J ∓ I) = (λ1 ∓ 1)(λ2 ∓ 1), scaled by 1 + |tr J| so that
            // its noise (about 1e-9 of the entries) does not grow with the
            // other eigenvalue (a fold of C's branch has λ2 ≈ 46); smooth,
            // unlike a division by the other factor.
            CurveTest::Eigen(t) => {
                let psi = t.value(self.problem.orbit, j).unwrap_or(f64::NAN);
                psi / (1.0 + (j[0][0] + j[1][1]).abs())
            }
            // A hair inside the map's domain, so that Newton's iterates
            // around the curve can be evaluated; in units of l0.
            CurveTest::LegAtRest => {
                let l0 = e.params.leg_length();
                e.state[0].hypot(e.state[1]) / l0 - (1.0 - EDGE_INSIDE)
            }
            CurveTest::ApexAtTouchdown => {
                let l0 = e.params.leg_length();
                (e.state[1] - e.params.touchdown_height()) / l0 - EDGE_INSIDE
            }
        }
    }
}

impl ChangeCurve {
    /// ψ's gradient by forward differences (backward where a step forward
    /// leaves the map's domain).
    fn gradient(&self, x: &Vector, psi: f64) -> Result<Vector, EvalError> {
        let mut g = [0.0; 4];
        for (c, gc) in g.iter_mut().enumerate().take(self.unknowns()) {
            let h = self.gradient_step * x[c].abs().max(1.0);
            let mut xh = *x;
            xh[c] += h;
            *gc = match self.problem.eval(&xh, false) {
                Ok(eh) => (self.psi(&eh) - psi) / h,
                Err(_) => {
                    xh[c] = x[c] - h;
                    (psi - self.psi(&self.problem.eval(&xh, false)?)) / h
                }
            };
        }
        Ok(g)
    }

    /// The margins' gradients, exactly (margins and apex coordinates in
    /// units of l0): |s| by the apex coordinates, and −cos α0 by α0 (per
    /// scaled unit) for the touchdown height.
    fn margin_gradient(&self, e: &Eval) -> Vector {
        let mut g = [0.0; 4];
        let d = self.problem.orbit.dim();
        match (self.test, self.problem.orbit) {
            (CurveTest::LegAtRest, Orbit::Walking) => {
                let l = e.state[0].hypot(e.state[1]);
                g[0] = e.state[0] / l;
                g[1] = e.state[1] / l;
            }
            (CurveTest::LegAtRest, _) => g[0] = 1.0,
            (CurveTest::ApexAtTouchdown, _) => {
                g[d - 1] = 1.0;
                for (i, param) in self.problem.free.iter().enumerate() {
                    if *param == Param::Alpha0 {
                        let a = e.params.alpha0();
                        let unit = self.problem.unit(*param);
                        g[d + i] = -a.cos() * unit.to_radians();
                    }
                }
            }
            (CurveTest::Eigen(_), _) => {}
        }
        g
    }
}

impl System for ChangeCurve {
    fn problem(&self) -> &Problem {
        &self.problem
    }

    fn unknowns(&self) -> usize {
        self.problem.unknowns()
    }

    fn begin(&self) {
        self.kept.set(None);
    }

    fn evaluate(&self, x: &Vector) -> Result<(Vector, Matrix, Eval), EvalError> {
        let n = self.unknowns();
        let d = self.problem.orbit.dim();
        let e = self.problem.eval(x, true)?;
        let f = self.problem.residual(&e);
        let rows = self.problem.residual_rows(&e);
        let psi = self.psi(&e);
        let mut r = [0.0; 4];
        let mut m = [[0.0; 4]; 4];
        for i in 0..d {
            r[i] = f[i] / self.tol;
            for c in 0..4 {
                m[i][c] = rows[i][c] / self.tol;
            }
        }
        r[d] = psi / self.test_tol;
        let grad = match self.test {
            CurveTest::Eigen(_) => match self.kept.get() {
                Some(g) => g,
                None => {
                    let g = self.gradient(x, psi)?;
                    self.kept.set(Some(g));
                    g
                }
            },
            CurveTest::LegAtRest | CurveTest::ApexAtTouchdown => self.margin_gradient(&e),
        };
        for c in 0..n {
            m[d][c] = grad[c] / self.test_tol;
        }
        Ok((r, m, e))
    }
}

/// F(u, q(θ)) = 0 along a line of the parameters' plane,
/// q(θ) = `origin` + θ `dir` (scaled units): a branch across an edge.
#[derive(Clone, Debug, PartialEq)]
pub struct Across {
    /// The problem (two free parameters).
    pub problem: Problem,
    /// The line's point at θ = 0.
    pub origin: [f64; 2],
    /// Its direction (unit).
    pub dir: [f64; 2],
    /// The residual's tolerance (m).
    pub tol: f64,
}

impl Across {
    /// The full point (u, q1, q2) of the line's point x = (u, θ).
    pub fn full(&self, x: &Vector) -> Vector {
        let d = self.problem.orbit.dim();
        let mut f = *x;
        f[d] = self.origin[0] + x[d] * self.dir[0];
        f[d + 1] = self.origin[1] + x[d] * self.dir[1];
        f
    }
}

impl System for Across {
    fn problem(&self) -> &Problem {
        &self.problem
    }

    fn unknowns(&self) -> usize {
        self.problem.orbit.dim() + 1
    }

    fn evaluate(&self, x: &Vector) -> Result<(Vector, Matrix, Eval), EvalError> {
        let d = self.problem.orbit.dim();
        let e = self.problem.eval(&self.full(x), true)?;
        let f = self.problem.residual(&e);
        let rows = self.problem.residual_rows(&e);
        let mut r = [0.0; 4];
        let mut m = [[0.0; 4]; 4];
        for i in 0..d {
            r[i] = f[i] / self.tol;
            m[i][..d].copy_from_slice(&rows[i][..d]);
            m[i][d] = rows[i][d] * self.dir[0] + rows[i][d + 1] * self.dir[1];
            for v in &mut m[i][..=d] {
                *v /= self.tol;
            }
        }
        Ok((r, m, e))
    }
}
