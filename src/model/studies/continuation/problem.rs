//! The continuation problem: fixed points of an apex return map R (or of
//! its second iterate R∘R) as zeros of F(u, q) = R(s(u); p(q)) − s(u), in
//! the map's free coordinates u and one or two scaled parameters q.
//!
//! The apex state is always s = (Δx, y). A walking orbit has u = (Δx, y).
//! A **symmetric** walking orbit (Δx* = 0, paper figure 3 A and C) has
//! u = y with Δx = 0 held, and the one equation R_Δx(0, y) = 0: a step
//! from mid-stance (the COM above the foot) ends at mid-stance. Its other
//! component, R_y(0, y) − y, vanishes on the symmetric branch by the gait's
//! symmetry, which is checked at every point (`symmetry_residual`), not
//! assumed. (The y-equation would not do: at the branch point where the
//! asymmetric gaits cross, ∂R_y/∂y = 1 and ∂R_y/∂q = 0 there, so its
//! solutions cross too; ∂R_Δx/∂y stays away from zero there. At a fold of
//! the symmetric branch ∂R_Δx/∂y = 0 and the parameter turns, a regular
//! fold.) A **mirror-symmetric** walking orbit (a multi-peak gait whose
//! apex is off midstance, Δx* ≠ 0, `super::mirror`) has u = (Δx, y) and
//! the equations R_Δx(s) − Δx = 0 and σ(s) = 0, R_y(s) − y checked the
//! same way. A running orbit has u = y (the state's Δx is unused).
//!
//! Parameters are scaled so that one unit of q is comparable to the
//! others in the arclength: 1° of α0, and for the paper's body 1 kN/m of
//! k and 10 J of Es; for another body the same k̂ = k l0/(m g) and
//! Ês = Es/(m g l0) ([`scale`]), so that bodies of the same dimensionless
//! parameters follow the same branch, point for point.

use crate::model::maps::failure::StepFailure;
use crate::model::maps::gait::Gait;
use crate::model::maps::linalg::{eigenvalues2, Complex, Mat2};
use crate::model::maps::param::Param;
use crate::model::maps::sensitivity::{running_sensitivity, walking_sensitivity};
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::{Body, ParamError, Params};
use serde::{Deserialize, Serialize};

use super::linear::Vector;
use super::mirror::mirror_offset;

/// The relative difference step of the mirror offset's gradient.
pub const MIRROR_STEP: f64 = 1e-6;

/// Which fixed points are followed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Orbit {
    /// Walking, u = (Δx, y).
    Walking,
    /// Symmetric walking, u = y with Δx = 0.
    SymmetricWalking,
    /// Symmetric walking whose apex is not at midstance (multi-peak gaits
    /// with a valley at midstance): u = (Δx, y), the equations
    /// R_Δx(s) − Δx = 0 and the mirror offset σ(s) = 0 (`super::mirror`).
    MirrorWalking,
    /// Running, u = y.
    Running,
}

impl Orbit {
    /// The number of free coordinates u.
    pub fn dim(self) -> usize {
        match self {
            Orbit::Walking | Orbit::MirrorWalking => 2,
            Orbit::SymmetricWalking | Orbit::Running => 1,
        }
    }

    /// The gait.
    pub fn gait(self) -> Gait {
        match self {
            Orbit::Walking | Orbit::SymmetricWalking | Orbit::MirrorWalking => Gait::Walking,
            Orbit::Running => Gait::Running,
        }
    }

    /// The apex state (Δx, y) of the coordinates `u`.
    pub fn state(self, u: &[f64]) -> [f64; 2] {
        match self {
            Orbit::Walking | Orbit::MirrorWalking => [u[0], u[1]],
            Orbit::SymmetricWalking | Orbit::Running => [0.0, u[0]],
        }
    }

    /// The coordinates u of the apex state `s` (its first `dim` entries used).
    pub fn coordinates(self, s: [f64; 2]) -> [f64; 2] {
        match self {
            Orbit::Walking | Orbit::MirrorWalking => s,
            Orbit::SymmetricWalking | Orbit::Running => [s[1], 0.0],
        }
    }
}

/// One step of the map (period one) or two (period two, R∘R).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Period {
    /// Fixed points of R.
    One,
    /// Fixed points of R∘R: period-two gaits (two different steps in turn).
    Two,
}

impl Period {
    /// Steps per period.
    pub fn steps(self) -> usize {
        match self {
            Period::One => 1,
            Period::Two => 2,
        }
    }
}

/// The continuation's unit of `param` for `body`: 1° of α0; 1000 N/m of
/// k and 10 J of Es for the paper's body ([`Body::PAPER`]), and for
/// another the same k̂ and Ês (k in units of m g/l0, Es of m g l0).
pub fn scale(param: Param, body: &Body) -> f64 {
    let paper = Body::PAPER;
    let weight = |b: &Body| b.mass * b.gravity;
    match param {
        Param::Alpha0 => 1.0,
        Param::Stiffness => {
            1000.0 * (weight(body) / body.leg_length) / (weight(&paper) / paper.leg_length)
        }
        Param::Energy => {
            10.0 * (weight(body) * body.leg_length) / (weight(&paper) * paper.leg_length)
        }
    }
}

/// Why the map could not be evaluated at a point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum EvalError {
    /// A step failed (which event, and when).
    Step(StepFailure),
    /// The parameters left their allowed range.
    Params(ParamError),
}

/// The fixed parameters, the orbit followed and the free parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// The parameters; the free ones are overwritten at each point.
    pub base: Params,
    /// The orbit.
    pub orbit: Orbit,
    /// Its period.
    pub period: Period,
    /// The free parameters (one or two), in the order of q.
    pub free: Vec<Param>,
    /// The integrator.
    pub solver: SolverConfig,
}

/// The map (R or R∘R) at one point with its derivatives.
#[derive(Clone, Debug, PartialEq)]
pub struct Eval {
    /// The parameters there.
    pub params: Params,
    /// The apex state s = (Δx, y).
    pub state: [f64; 2],
    /// The states after each step (period one: R(s); two: R(s), R(R(s))).
    pub images: Vec<[f64; 2]>,
    /// ∂(R^period)/∂s (running: only the entry `[1][1]` = dR/dy).
    pub jacobian: Mat2,
    /// ∂(R^period)/∂q for each free parameter (per scaled unit), if asked for.
    pub dq: Vec<[f64; 2]>,
    /// [`Orbit::MirrorWalking`]: the mirror offset σ (m) and, if asked for
    /// with ∂/∂q, its gradient by (u, q) (forward differences).
    pub mirror: Option<(f64, Option<Vector>)>,
}

impl Eval {
    /// R^period(s).
    pub fn image(&self) -> [f64; 2] {
        *self.images.last().expect("one step at least")
    }

    /// The eigenvalues of the Jacobian: two for walking, one for running;
    /// larger modulus first.
    pub fn eigenvalues(&self, orbit: Orbit) -> Vec<Complex> {
        match orbit {
            Orbit::Running => vec![Complex {
                re: self.jacobian[1][1],
                im: 0.0,
            }],
            _ => eigenvalues2(&self.jacobian).to_vec(),
        }
    }
}

/// One step's value R(s), Jacobian and parameter derivatives.
type OneStep = ([f64; 2], Mat2, Vec<[f64; 2]>);

fn mul(a: &Mat2, b: &Mat2) -> Mat2 {
    let mut c = [[0.0; 2]; 2];
    for (i, row) in c.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = a[i][0] * b[0][j] + a[i][1] * b[1][j];
        }
    }
    c
}

impl Problem {
    /// The number of free coordinates and parameters (the unknowns).
    pub fn unknowns(&self) -> usize {
        self.orbit.dim() + self.free.len()
    }

    /// The continuation's unit of `param` for this problem's body ([`scale`]).
    pub fn unit(&self, param: Param) -> f64 {
        scale(param, &self.base.spec().body())
    }

    /// The parameters at the scaled values `q`.
    pub fn params_at(&self, q: &[f64]) -> Result<Params, ParamError> {
        let mut spec = self.base.spec();
        for (param, v) in self.free.iter().zip(q) {
            spec = param.set(spec, v * self.unit(*param));
        }
        Params::new(spec)
    }

    /// The apex state (m) at the coordinates `u` (units of l0).
    pub fn state_at(&self, u: &[f64]) -> [f64; 2] {
        let l0 = self.base.leg_length();
        self.orbit.state(u).map(|v| v * l0)
    }

    /// The point x = (u, q) of the apex state `s` and the parameters `p`:
    /// u in units of l0 (so that bodies of the same dimensionless
    /// parameters have the same points, [`scale`]).
    pub fn point(&self, s: [f64; 2], p: &Params) -> Vector {
        let d = self.orbit.dim();
        let l0 = self.base.leg_length();
        let mut x = [0.0; 4];
        let u = self.orbit.coordinates(s);
        for (xi, ui) in x.iter_mut().zip(&u).take(d) {
            *xi = ui / l0;
        }
        for (i, param) in self.free.iter().enumerate() {
            x[d + i] = param.value(p) / self.unit(*param);
        }
        x
    }

    /// One step of the map at `s` with `p`: R(s), ∂R/∂s and, if asked,
    /// ∂R/∂p for the free parameters (per unit of each).
    fn one_step(&self, p: &Params, s: [f64; 2], with_dp: bool) -> Result<OneStep, EvalError> {
        let params: &[Param] = if with_dp { &self.free } else { &[] };
        match self.orbit.gait() {
            Gait::Walking => {
                let w = walking_sensitivity(p, &self.solver, s, params).map_err(EvalError::Step)?;
                Ok((w.value, w.jacobian, w.dp))
            }
            Gait::Running => {
                let r =
                    running_sensitivity(p, &self.solver, s[1], params).map_err(EvalError::Step)?;
                let jac = [[0.0, 0.0], [0.0, r.derivative]];
                Ok((
                    [0.0, r.value],
                    jac,
                    r.dp.iter().map(|d| [0.0, *d]).collect(),
                ))
            }
        }
    }

    /// The map at the point `x` = (u, q), with ∂/∂q if `with_dp`.
    pub fn eval(&self, x: &Vector, with_dp: bool) -> Result<Eval, EvalError> {
        let d = self.orbit.dim();
        let p = self
            .params_at(&x[d..d + self.free.len()])
            .map_err(EvalError::Params)?;
        let s = self.state_at(&x[..d]);
        let (r1, j1, dp1) = self.one_step(&p, s, with_dp)?;
        let (images, jacobian, dp) = match self.period {
            Period::One => (vec![r1], j1, dp1),
            Period::Two => {
                let (r2, j2, dp2) = self.one_step(&p, r1, with_dp)?;
                // D(R∘R) = J(R(s)) J(s); ∂(R∘R)/∂p = J(R(s)) ∂R/∂p(s) + ∂R/∂p(R(s)).
                let dp = dp1
                    .iter()
                    .zip(&dp2)
                    .map(|(a, b)| {
                        [
                            j2[0][0] * a[0] + j2[0][1] * a[1] + b[0],
                            j2[1][0] * a[0] + j2[1][1] * a[1] + b[1],
                        ]
                    })
                    .collect();
                (vec![r1, r2], mul(&j2, &j1), dp)
            }
        };
        let dq = dp
            .iter()
            .zip(&self.free)
            .map(|(v, param)| {
                let unit = self.unit(*param);
                [v[0] * unit, v[1] * unit]
            })
            .collect();
        let mirror = match self.orbit {
            Orbit::MirrorWalking => Some(self.mirror(x, &p, s, with_dp)?),
            _ => None,
        };
        Ok(Eval {
            params: p,
            state: s,
            images,
            jacobian,
            dq,
            mirror,
        })
    }

    /// σ at the point `x` (apex `s`, parameters `p`) and, if `with_grad`,
    /// its gradient by (u, q): forward differences, step
    /// [`MIRROR_STEP`] (backward where a step forward fails).
    fn mirror(
        &self,
        x: &Vector,
        p: &Params,
        s: [f64; 2],
        with_grad: bool,
    ) -> Result<(f64, Option<Vector>), EvalError> {
        let sigma_at =
            |p: &Params, s: [f64; 2]| mirror_offset(p, &self.solver, s).map_err(EvalError::Step);
        let sigma = sigma_at(p, s)?;
        if !with_grad {
            return Ok((sigma, None));
        }
        let d = self.orbit.dim();
        let mut g = [0.0; 4];
        for (c, gc) in g.iter_mut().enumerate().take(self.unknowns()) {
            let h = MIRROR_STEP * x[c].abs().max(1.0);
            let at = |xh: &Vector| -> Result<f64, EvalError> {
                let ph = self
                    .params_at(&xh[d..d + self.free.len()])
                    .map_err(EvalError::Params)?;
                sigma_at(&ph, self.state_at(&xh[..d]))
            };
            let mut xh = *x;
            xh[c] += h;
            *gc = match at(&xh) {
                Ok(v) => (v - sigma) / h,
                Err(_) => {
                    xh[c] = x[c] - h;
                    (sigma - at(&xh)?) / h
                }
            };
        }
        Ok((sigma, Some(g)))
    }

    /// The residual F(u, q) = R(s) − s in the free coordinates (first
    /// `dim` entries).
    pub fn residual(&self, e: &Eval) -> [f64; 2] {
        let r = e.image();
        match self.orbit {
            Orbit::Walking => [r[0] - e.state[0], r[1] - e.state[1]],
            Orbit::SymmetricWalking => [r[0], 0.0],
            Orbit::MirrorWalking => [r[0] - e.state[0], e.mirror.map_or(f64::NAN, |m| m.0)],
            Orbit::Running => [r[1] - e.state[1], 0.0],
        }
    }

    /// The rows of ∂F/∂(u, q) (first `dim` rows, `unknowns` columns): F in
    /// metres, u in units of l0 (so ∂F/∂u = (J − I) l0), q per unit.
    pub fn residual_rows(&self, e: &Eval) -> [[f64; 4]; 2] {
        let d = self.orbit.dim();
        let l = self.base.leg_length();
        let j = &e.jacobian;
        let mut rows = [[0.0; 4]; 2];
        match self.orbit {
            Orbit::Walking => {
                rows[0][..2].copy_from_slice(&[(j[0][0] - 1.0) * l, j[0][1] * l]);
                rows[1][..2].copy_from_slice(&[j[1][0] * l, (j[1][1] - 1.0) * l]);
            }
            Orbit::SymmetricWalking => rows[0][0] = j[0][1] * l,
            Orbit::MirrorWalking => {
                rows[0][..2].copy_from_slice(&[(j[0][0] - 1.0) * l, j[0][1] * l]);
                // σ's gradient is by differences in x itself.
                if let Some((_, Some(g))) = e.mirror {
                    rows[1] = g;
                }
            }
            Orbit::Running => rows[0][0] = (j[1][1] - 1.0) * l,
        }
        for (i, dq) in e.dq.iter().enumerate() {
            match self.orbit {
                Orbit::Walking => {
                    rows[0][d + i] = dq[0];
                    rows[1][d + i] = dq[1];
                }
                Orbit::SymmetricWalking | Orbit::MirrorWalking => rows[0][d + i] = dq[0],
                Orbit::Running => rows[0][d + i] = dq[1],
            }
        }
        rows
    }

    /// For a symmetric orbit, R_y(s) − y: zero on the symmetric branch.
    pub fn symmetry_residual(&self, e: &Eval) -> f64 {
        match self.orbit {
            Orbit::SymmetricWalking | Orbit::MirrorWalking => e.image()[1] - e.state[1],
            _ => 0.0,
        }
    }
}
