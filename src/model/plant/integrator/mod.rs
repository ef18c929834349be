//! Adaptive embedded Runge–Kutta integrators with dense output.
//!
//! Two methods share one stepper and one step-size controller:
//! - [`Method::Dop853`]: Dormand–Prince 8(5,3) with a 7th-order continuous
//!   extension (Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.10). The default:
//!   at the tight tolerances a clean Jacobian needs it takes several times
//!   fewer right-hand-side evaluations than DOPRI5 (see ARCHITECTURE.md).
//! - [`Method::Dopri5`]: Dormand–Prince 5(4) with Shampine's 4th-order
//!   continuous extension (ibid. §II.5–6). Kept as an independent second
//!   method: tests check that both give the same fixed points.
//!
//! The state is the fixed-size vector `[x, y, vx, vy]`; the right-hand side is
//! autonomous. [`Stepper::step`] makes one accepted step (retrying rejected
//! ones) and returns it as a [`Span`]. A span interpolates cheaply by a cubic
//! Hermite polynomial ([`Span::hermite`], for detecting sign changes) and,
//! on demand, by the method's own continuous extension ([`Span::dense`], for
//! locating events and sampling).

// Component loops over the 4-vector read best with indices.
#![allow(clippy::needless_range_loop)]

mod dop853_tableau;
mod dopri5_tableau;
pub mod fixed_step;
mod method;

pub use method::Method;

use serde::{Deserialize, Serialize};
use std::fmt;

/// The integrator's state vector `[x, y, vx, vy]`.
pub type Vec4 = [f64; 4];

/// Error control settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tolerances {
    /// Relative tolerance per component.
    pub rtol: f64,
    /// Absolute tolerance per component (in the state's units: m, m/s).
    pub atol: f64,
    /// Largest step (s).
    pub max_step: f64,
}

impl Tolerances {
    /// Tolerance `tol` (relative and absolute) with steps no longer than `max_step`.
    pub fn new(tol: f64, max_step: f64) -> Tolerances {
        Tolerances {
            rtol: tol,
            atol: tol,
            max_step,
        }
    }
}

/// Why the integrator stopped.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum IntegratorError {
    /// The right-hand side or the solution became NaN or infinite at time `t`.
    NonFinite {
        /// Time (s) of the step that failed.
        t: f64,
    },
    /// The step size fell below the floor set by rounding at time `t`.
    StepTooSmall {
        /// Time (s) of the step that failed.
        t: f64,
    },
}

impl fmt::Display for IntegratorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IntegratorError::NonFinite { t } => write!(f, "state became non-finite at t = {t} s"),
            IntegratorError::StepTooSmall { t } => write!(f, "step size underflow at t = {t} s"),
        }
    }
}

impl std::error::Error for IntegratorError {}

/// `y + h Σ w_j k_j` over the stages with non-zero weight.
#[inline(always)]
fn combine(y: &Vec4, h: f64, w: &[f64], k: &[Vec4]) -> Vec4 {
    let mut acc = [0.0; 4];
    for (wj, kj) in w.iter().zip(k) {
        if *wj != 0.0 {
            for i in 0..4 {
                acc[i] += wj * kj[i];
            }
        }
    }
    let mut out = *y;
    for i in 0..4 {
        out[i] += h * acc[i];
    }
    out
}

/// `x^(-1/order)`; three square roots for order 8 instead of a `powf`.
#[inline]
fn inverse_root(x: f64, order: u32) -> f64 {
    match order {
        8 => 1.0 / x.sqrt().sqrt().sqrt(),
        _ => x.powf(-1.0 / order as f64),
    }
}

#[inline]
fn finite(v: &Vec4) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// One accepted step `[t0, t0 + h]`, with what its interpolants need.
#[derive(Clone, Copy, Debug)]
pub struct Span {
    method: Method,
    /// Start time (s).
    pub t0: f64,
    /// Step size (s).
    pub h: f64,
    /// State at the start.
    pub y0: Vec4,
    /// State at the end.
    pub y1: Vec4,
    /// Derivative at the start.
    pub f0: Vec4,
    /// Derivative at the end.
    pub f1: Vec4,
    // Stages 1..=12 (DOP853) or 1..=6 (DOPRI5; the rest zero).
    k: [Vec4; 12],
}

/// The continuous extension of one step.
#[derive(Clone, Copy, Debug)]
pub struct Dense {
    t0: f64,
    h: f64,
    r: [Vec4; 8],
}

impl Dense {
    /// Interpolated state at `t` (meant for `t` inside the step).
    #[inline]
    pub fn eval(&self, t: f64) -> Vec4 {
        self.eval_only(t, [true; 4])
    }

    /// The components of [`Dense::eval`] marked in `which` (the others are
    /// zero): cheaper where only some are needed, as by an event's guard.
    #[inline]
    pub fn eval_only(&self, t: f64, which: [bool; 4]) -> Vec4 {
        let s = (t - self.t0) / self.h;
        let s1 = 1.0 - s;
        let r = &self.r;
        let mut out = [0.0; 4];
        for i in 0..4 {
            if !which[i] {
                continue;
            }
            // Hairer's nested form; DOPRI5 leaves r[5..8] zero.
            let inner = r[4][i] + s * (r[5][i] + s1 * (r[6][i] + s * r[7][i]));
            out[i] = r[0][i] + s * (r[1][i] + s1 * (r[2][i] + s * (r[3][i] + s1 * inner)));
        }
        out
    }
}

impl Span {
    /// End time (s).
    pub fn t1(&self) -> f64 {
        self.t0 + self.h
    }

    /// Cubic Hermite interpolation from the ends' states and derivatives
    /// (order 3): cheap, for detecting sign changes only.
    #[inline]
    pub fn hermite(&self, t: f64) -> Vec4 {
        let s = (t - self.t0) / self.h;
        let h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
        let h10 = s * (1.0 - s) * (1.0 - s);
        let h01 = s * s * (3.0 - 2.0 * s);
        let h11 = s * s * (s - 1.0);
        let mut out = [0.0; 4];
        for i in 0..4 {
            out[i] = h00 * self.y0[i]
                + self.h * h10 * self.f0[i]
                + h01 * self.y1[i]
                + self.h * h11 * self.f1[i];
        }
        out
    }

    /// The method's continuous extension (DOP853: three more evaluations of `rhs`).
    pub fn dense<F: Fn(&Vec4) -> Vec4>(&self, rhs: &F) -> Dense {
        let h = self.h;
        let mut r = [[0.0; 4]; 8];
        for i in 0..4 {
            let ydiff = self.y1[i] - self.y0[i];
            let bspl = h * self.f0[i] - ydiff;
            r[0][i] = self.y0[i];
            r[1][i] = ydiff;
            r[2][i] = bspl;
            r[3][i] = ydiff - h * self.f1[i] - bspl;
        }
        match self.method {
            Method::Dopri5 => {
                let mut k = [[0.0; 4]; 7];
                k[..6].copy_from_slice(&self.k[..6]);
                k[6] = self.f1;
                r[4] = combine(&[0.0; 4], h, &dopri5_tableau::D, &k);
            }
            Method::Dop853 => {
                use dop853_tableau as t;
                let mut k = [[0.0; 4]; 16];
                k[..12].copy_from_slice(&self.k);
                k[12] = self.f1;
                for (row, w) in t::A_DENSE.iter().enumerate() {
                    k[13 + row] = rhs(&combine(&self.y0, h, w, &k[..13 + row]));
                }
                for (j, d) in t::D.iter().enumerate() {
                    r[4 + j] = combine(&[0.0; 4], h, d, &k);
                }
            }
        }
        Dense {
            t0: self.t0,
            h: self.h,
            r,
        }
    }
}

// Step size controller (Hairer's defaults for each method).
const SAFETY: f64 = 0.9;

/// Adaptive stepper for an autonomous system.
#[derive(Clone, Debug)]
pub struct Stepper {
    method: Method,
    t: f64,
    y: Vec4,
    f: Vec4,
    h: f64,
    tol: Tolerances,
    /// Accepted steps so far.
    pub accepted: u64,
    /// Rejected steps so far.
    pub rejected: u64,
}

impl Stepper {
    /// A stepper at `(t, y)` with derivative `f = rhs(y)` and first trial step `h`.
    pub fn new(method: Method, t: f64, y: Vec4, f: Vec4, h: f64, tol: Tolerances) -> Stepper {
        Stepper {
            method,
            t,
            y,
            f,
            h: h.min(tol.max_step),
            tol,
            accepted: 0,
            rejected: 0,
        }
    }

    /// Current time.
    pub fn t(&self) -> f64 {
        self.t
    }

    /// The shortest step the stepper takes at its current time: 16 ulps of
    /// max(|t|, 1 s). A time closer than this ahead counts as reached
    /// (a step to it would be rounding, not integration).
    pub fn floor(&self) -> f64 {
        16.0 * f64::EPSILON * self.t.abs().max(1.0)
    }
    /// Current state.
    pub fn y(&self) -> Vec4 {
        self.y
    }

    /// Moves the stepper to a new point (after an event's reset), keeping its step size.
    pub fn restart(&mut self, t: f64, y: Vec4, f: Vec4) {
        self.t = t;
        self.y = y;
        self.f = f;
    }

    #[inline]
    fn scale(&self, y0: &Vec4, y1: &Vec4, i: usize) -> f64 {
        self.tol.atol + self.tol.rtol * y0[i].abs().max(y1[i].abs())
    }

    /// One trial step of size `h`: the new state, the stages and the scaled error.
    #[inline]
    fn trial<F: Fn(&Vec4) -> Vec4>(&self, rhs: &F, h: f64) -> (Vec4, [Vec4; 12], f64) {
        let y0 = &self.y;
        let mut k = [[0.0; 4]; 12];
        k[0] = self.f;
        match self.method {
            Method::Dopri5 => {
                use dopri5_tableau as t;
                macro_rules! stages {
                    ($($s:literal)*) => {$(
                        k[$s] = rhs(&combine(y0, h, &t::A[$s - 1][..$s], &k[..$s]));
                    )*};
                }
                stages!(1 2 3 4 5);
                let y1 = combine(y0, h, &t::B, &k[..6]);
                // The error needs f(y1), which is also the next step's first stage.
                let f1 = rhs(&y1);
                k[6] = f1;
                let e = combine(&[0.0; 4], h, &t::E, &k[..7]);
                let mut sum = 0.0;
                for i in 0..4 {
                    let q = e[i] / self.scale(y0, &y1, i);
                    sum += q * q;
                }
                (y1, k, (sum / 4.0).sqrt())
            }
            Method::Dop853 => {
                use dop853_tableau as t;
                // Unrolled so that each stage's weights are constants and zero
                // weights vanish at compile time.
                macro_rules! stages {
                    ($($s:literal)*) => {$(
                        k[$s] = rhs(&combine(y0, h, &t::A[$s - 1][..$s], &k[..$s]));
                    )*};
                }
                stages!(1 2 3 4 5 6 7 8 9 10 11);
                let y1 = combine(y0, h, &t::B, &k);
                let mut err5 = [0.0; 4];
                let mut err3 = [0.0; 4];
                for i in 0..4 {
                    let mut bk = 0.0;
                    let mut ek = 0.0;
                    for j in 0..12 {
                        bk += t::B[j] * k[j][i];
                        ek += t::ER[j] * k[j][i];
                    }
                    err3[i] = bk - t::BHH[0] * k[0][i] - t::BHH[1] * k[8][i] - t::BHH[2] * k[11][i];
                    err5[i] = ek;
                }
                let (mut e5, mut e3) = (0.0, 0.0);
                for i in 0..4 {
                    let sc = self.scale(y0, &y1, i);
                    e5 += (err5[i] / sc) * (err5[i] / sc);
                    e3 += (err3[i] / sc) * (err3[i] / sc);
                }
                let mut deno = e5 + 0.01 * e3;
                if deno <= 0.0 {
                    deno = 1.0;
                }
                (y1, k, h.abs() * e5 * (1.0 / (4.0 * deno)).sqrt())
            }
        }
    }

    /// Makes one accepted step no longer than `h_cap` and returns it.
    pub fn step<F: Fn(&Vec4) -> Vec4>(
        &mut self,
        rhs: &F,
        h_cap: f64,
    ) -> Result<Span, IntegratorError> {
        let (order, fac_min, fac_max) = match self.method {
            Method::Dopri5 => (5, 0.2, 10.0),
            Method::Dop853 => (8, 0.333, 6.0),
        };
        let floor = self.floor();
        let mut rejected_here = false;
        loop {
            let capped = self.h >= h_cap;
            let h = if capped { h_cap } else { self.h };
            if h.is_nan() || h <= floor {
                return Err(IntegratorError::StepTooSmall { t: self.t });
            }
            let (y1, k, err) = self.trial(rhs, h);
            if !err.is_finite() || !finite(&y1) {
                self.rejected += 1;
                self.h = h * 0.2;
                if self.h.is_nan() || self.h <= floor {
                    return Err(IntegratorError::NonFinite { t: self.t });
                }
                rejected_here = true;
                continue;
            }
            let fac = if err == 0.0 {
                fac_max
            } else {
                (SAFETY * inverse_root(err, order)).clamp(fac_min, fac_max)
            };
            if err <= 1.0 {
                let f1 = match self.method {
                    Method::Dopri5 => k[6],
                    Method::Dop853 => rhs(&y1),
                };
                if !finite(&f1) {
                    self.rejected += 1;
                    self.h = h * 0.2;
                    rejected_here = true;
                    continue;
                }
                let fac = if rejected_here { fac.min(1.0) } else { fac };
                // A step shortened to hit `h_cap` keeps the controller's suggestion.
                if !capped || fac < 1.0 {
                    self.h = (h * fac).min(self.tol.max_step);
                }
                let span = Span {
                    method: self.method,
                    t0: self.t,
                    h,
                    y0: self.y,
                    y1,
                    f0: self.f,
                    f1,
                    k,
                };
                self.t += h;
                self.y = y1;
                self.f = f1;
                self.accepted += 1;
                return Ok(span);
            }
            self.rejected += 1;
            rejected_here = true;
            self.h = h * fac.min(1.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Two decoupled harmonic oscillators: exact solution known.
    fn rhs(s: &Vec4) -> Vec4 {
        [s[2], s[3], -s[0], -4.0 * s[1]]
    }
    fn exact(t: f64) -> Vec4 {
        [t.cos(), (2.0 * t).sin() / 2.0, -t.sin(), (2.0 * t).cos()]
    }

    fn integrate(method: Method, tol: f64, t_end: f64) -> (Vec4, u64) {
        let y0 = exact(0.0);
        let mut s = Stepper::new(method, 0.0, y0, rhs(&y0), 1e-3, Tolerances::new(tol, 1.0));
        while s.t() < t_end {
            s.step(&rhs, t_end - s.t()).unwrap();
        }
        (s.y(), s.accepted)
    }

    fn max_err(a: &Vec4, b: &Vec4) -> f64 {
        (0..4).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max)
    }

    #[test]
    fn tableaus_are_consistent() {
        // Row sums of A are the nodes c; weights sum to one; error weights to zero.
        use dop853_tableau as t;
        for (i, row) in t::A.iter().enumerate() {
            let s: f64 = row.iter().sum();
            assert!((s - t::C[i + 1]).abs() < 1e-13, "DOP853 row {}", i + 2);
        }
        for (i, row) in t::A_DENSE.iter().enumerate() {
            let s: f64 = row.iter().sum();
            assert!(
                (s - t::C[13 + i]).abs() < 1e-13,
                "DOP853 dense row {}",
                i + 14
            );
        }
        assert!((t::B.iter().sum::<f64>() - 1.0).abs() < 1e-14);
        assert!(t::ER.iter().sum::<f64>().abs() < 1e-13);
        assert!((t::BHH.iter().sum::<f64>() - 1.0).abs() < 1e-14);
        use dopri5_tableau as d;
        let c = [0.2, 0.3, 0.8, 8.0 / 9.0, 1.0];
        for (i, row) in d::A.iter().enumerate() {
            assert!((row.iter().sum::<f64>() - c[i]).abs() < 1e-14);
        }
        assert!((d::B.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert!(d::E.iter().sum::<f64>().abs() < 1e-15);
    }

    #[test]
    fn error_shrinks_with_tolerance() {
        for method in [Method::Dopri5, Method::Dop853] {
            let mut last = f64::INFINITY;
            for tol in [1e-6, 1e-8, 1e-10, 1e-12] {
                let (y, _) = integrate(method, tol, 10.0);
                let err = max_err(&y, &exact(10.0));
                assert!(err < 300.0 * tol, "{method:?} tol {tol}: err {err}");
                assert!(
                    err < last,
                    "{method:?}: error must shrink as tolerance tightens"
                );
                last = err;
            }
        }
    }

    #[test]
    fn step_counts_follow_the_order() {
        // Steps grow like tol^(-1/p): ×1e4 tighter → ×6.3 (p = 5) or ×3.2 (p = 8).
        for (method, lo, hi) in [(Method::Dopri5, 5.0, 7.5), (Method::Dop853, 2.5, 4.0)] {
            let (_, n1) = integrate(method, 1e-7, 20.0);
            let (_, n2) = integrate(method, 1e-11, 20.0);
            let ratio = n2 as f64 / n1 as f64;
            assert!((lo..hi).contains(&ratio), "{method:?}: ratio {ratio}");
        }
    }

    #[test]
    fn dense_output_is_accurate_inside_steps() {
        for method in [Method::Dopri5, Method::Dop853] {
            let tol = 1e-10;
            let y0 = exact(0.0);
            let mut s = Stepper::new(method, 0.0, y0, rhs(&y0), 1e-3, Tolerances::new(tol, 1.0));
            let mut worst_dense: f64 = 0.0;
            let mut worst_hermite: f64 = 0.0;
            for _ in 0..40 {
                let span = s.step(&rhs, 10.0).unwrap();
                let dense = span.dense(&rhs);
                // The global error at the step's start is carried along; compare
                // with the exact solution through that start.
                let base = max_err(&span.y0, &exact(span.t0));
                for j in 0..=10 {
                    let t = span.t0 + span.h * j as f64 / 10.0;
                    let e = exact(t);
                    worst_dense = worst_dense.max(max_err(&dense.eval(t), &e) - base);
                    worst_hermite = worst_hermite.max(max_err(&span.hermite(t), &e) - base);
                }
                assert!(max_err(&dense.eval(span.t1()), &span.y1) < 1e-14);
                assert!(max_err(&dense.eval(span.t0), &span.y0) < 1e-15);
            }
            assert!(worst_dense < 50.0 * tol, "{method:?}: dense {worst_dense}");
            // The cubic is much coarser than the method's own extension.
            assert!(worst_hermite > worst_dense, "{method:?}");
        }
    }

    #[test]
    fn non_finite_rhs_is_an_error() {
        for method in [Method::Dopri5, Method::Dop853] {
            let bad = |_: &Vec4| [f64::NAN; 4];
            let mut s = Stepper::new(
                method,
                0.0,
                [0.0; 4],
                [0.0; 4],
                1e-3,
                Tolerances::new(1e-8, 1.0),
            );
            assert!(matches!(
                s.step(&bad, 1.0),
                Err(IntegratorError::NonFinite { .. })
            ));
        }
    }
}
