//! One Runge–Kutta step of a given size for a system of any dimension.
//!
//! The adaptive [`super::Stepper`] chooses the steps of the COM's motion;
//! the variational equations of the return maps
//! ([`crate::model::maps::variational`]) are carried along exactly those steps with
//! the same tableau. Applying the same Runge–Kutta scheme with the same step
//! sizes to the variational equations gives the derivative of the numerical
//! flow itself (internal numerical differentiation), so the derivative is as
//! accurate as the trajectory and has no difference step.

use super::method::Method;
use super::{dop853_tableau, dopri5_tableau};

/// `y + h Σ_j w_j k_j` over the stages with non-zero weight.
#[inline(always)]
fn combine<const N: usize>(y: &[f64; N], h: f64, w: &[f64], k: &[[f64; N]]) -> [f64; N] {
    let mut out = *y;
    for (wj, kj) in w.iter().zip(k) {
        if *wj != 0.0 {
            let c = h * wj;
            for (o, v) in out.iter_mut().zip(kj) {
                *o += c * v;
            }
        }
    }
    out
}

/// The state after one step of size `h` from `y0` of `y' = rhs(y)` with the
/// 5th-order (DOPRI5) or 8th-order (DOP853) solution of `method`. No error
/// control: the step size is the caller's.
pub fn rk_step<const N: usize, F: Fn(&[f64; N]) -> [f64; N]>(
    method: Method,
    rhs: &F,
    y0: &[f64; N],
    h: f64,
) -> [f64; N] {
    match method {
        Method::Dopri5 => {
            use dopri5_tableau as t;
            let mut k = [[0.0; N]; 6];
            k[0] = rhs(y0);
            for s in 1..6 {
                k[s] = rhs(&combine(y0, h, &t::A[s - 1][..s], &k[..s]));
            }
            combine(y0, h, &t::B, &k)
        }
        Method::Dop853 => {
            use dop853_tableau as t;
            let mut k = [[0.0; N]; 12];
            k[0] = rhs(y0);
            for s in 1..12 {
                k[s] = rhs(&combine(y0, h, &t::A[s - 1][..s], &k[..s]));
            }
            combine(y0, h, &t::B, &k)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn order_of_each_method_on_a_known_solution() {
        // y' = [y1, -y0] (rotation): exact solution known. Halving the step
        // divides the one-step error by 2^(p+1).
        let rhs = |y: &[f64; 2]| [y[1], -y[0]];
        let exact = |t: f64| [t.sin(), t.cos()];
        for (method, p) in [(Method::Dopri5, 5), (Method::Dop853, 8)] {
            let err = |h: f64| {
                let y = rk_step(method, &rhs, &[0.0, 1.0], h);
                let e = exact(h);
                (y[0] - e[0]).abs().max((y[1] - e[1]).abs())
            };
            let ratio = err(0.4) / err(0.2);
            let expect = 2f64.powi(p + 1);
            assert!(
                ratio > 0.6 * expect && ratio < 1.6 * expect,
                "{method:?}: ratio {ratio}, expected about {expect}"
            );
        }
    }

    #[test]
    fn agrees_with_the_adaptive_stepper_on_its_own_step() {
        // The adaptive stepper's accepted step and a fixed step of the same
        // size from the same state give the same state.
        use super::super::{Stepper, Tolerances};
        let rhs = |s: &[f64; 4]| [s[2], s[3], -s[0], -4.0 * s[1]];
        for method in [Method::Dopri5, Method::Dop853] {
            let y0 = [1.0, 0.0, 0.0, 1.0];
            let mut st = Stepper::new(method, 0.0, y0, rhs(&y0), 0.1, Tolerances::new(1e-10, 1.0));
            let span = st.step(&rhs, 1.0).unwrap();
            let y = rk_step(method, &rhs, &y0, span.h);
            for i in 0..4 {
                assert!((y[i] - span.y1[i]).abs() < 1e-15, "{method:?} {i}");
            }
        }
    }
}
