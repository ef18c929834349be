//! The two systems the tracer continues: the fixed-point equations in one
//! parameter (a branch), and the fixed-point equations with a test
//! function in two parameters (the curve along which a change persists).

use super::config::ContinuationConfig;
use super::linear::{Matrix, Vector};
use super::problem::{Eval, EvalError, Problem};
use super::test_functions::TestKind;
use super::tracer::System;

/// F(u, q) = R(s; p) − s = 0 in one free parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct FixedPoints {
    /// The problem (one free parameter).
    pub problem: Problem,
    /// The residual's tolerance (m).
    pub tol: f64,
}

impl FixedPoints {
    /// The system of `problem` with the config's tolerance.
    pub fn new(problem: Problem, cfg: &ContinuationConfig) -> FixedPoints {
        let tol = cfg.residual_tol * problem.base.leg_length();
        FixedPoints { problem, tol }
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
}

/// F(u, q1, q2) = 0 and ψ(u, q1, q2) = 0 for a test function ψ, in two
/// free parameters. ψ's gradient is taken by forward differences of the
/// exact Jacobian (step [`ContinuationConfig::gradient_step`]); ψ itself,
/// and so the curve, is exact.
#[derive(Clone, Debug, PartialEq)]
pub struct ChangeCurve {
    /// The problem (two free parameters).
    pub problem: Problem,
    /// The test function.
    pub test: TestKind,
    /// The residual's tolerance (m).
    pub tol: f64,
    /// The test function's tolerance.
    pub test_tol: f64,
    /// The relative difference step.
    pub gradient_step: f64,
}

impl ChangeCurve {
    /// The curve of `test` = 0 for `problem` with the config's tolerances.
    pub fn new(problem: Problem, test: TestKind, cfg: &ContinuationConfig) -> ChangeCurve {
        let tol = cfg.residual_tol * problem.base.leg_length();
        ChangeCurve {
            problem,
            test,
            tol,
            test_tol: cfg.test_tol,
            gradient_step: cfg.gradient_step,
        }
    }

    /// ψ at an evaluation (for a complex pair det J − 1 also where the pair
    /// is real: the tracer's caller stops there).
    pub fn psi(&self, e: &Eval) -> f64 {
        let j = &e.jacobian;
        match self.test {
            TestKind::ComplexPair => j[0][0] * j[1][1] - j[0][1] * j[1][0] - 1.0,
            t => t.value(self.problem.orbit, j).unwrap_or(f64::NAN),
        }
    }
}

impl System for ChangeCurve {
    fn problem(&self) -> &Problem {
        &self.problem
    }

    fn unknowns(&self) -> usize {
        self.problem.unknowns()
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
        for c in 0..n {
            let h = self.gradient_step * x[c].abs().max(1.0);
            let mut xh = *x;
            xh[c] += h;
            let eh = self.problem.eval(&xh, false)?;
            m[d][c] = (self.psi(&eh) - psi) / h / self.test_tol;
        }
        Ok((r, m, e))
    }
}
