//! A period doubling or a Neimark–Sacker point of a symmetric walking
//! branch, located on the full problem.
//!
//! A symmetric branch is followed on the symmetric problem: Δx = 0 held,
//! R_Δx(0, y) = 0 solved for y (`Orbit::SymmetricWalking`). Where
//! ∂R_Δx/∂y is small, that equation hardly fixes y. Seen at 816 J,
//! 14 kN/m, at the second of the two period doublings near 61.4°: the
//! eigenvector of the other eigenvalue (−1.94) is (2e-8, 1), so
//! ∂R_Δx/∂y ≈ 2e-8, and the point located on the symmetric problem had
//! R_y(0, y) − y = 9e-8 and lay 4e-5° off.
//!
//! On the full problem R(s) = s, an eigenvalue −1 or a complex pair on the
//! unit circle leaves J − I regular (there its eigenvalues were −2.94 and
//! −2), so these changes are located there, between the full problem's
//! fixed points at the bracket's parameter values. (A branch point, λ = +1,
//! is the other way round: located on the symmetric problem, where it is a
//! regular zero; see `branch.rs`.)

use super::branch::Continuation;
use super::linear::{dot, sub};
use super::locate::locate_zero;
use super::problem::{Eval, Orbit};
use super::system::FixedPoints;
use super::test_functions::changes_sign;
use super::tracer::{correct, tangent_at, Point, System};

impl Continuation {
    /// The zero of `psi` (det(J + I) or det J − 1) between `a` and `b`, points of the
    /// symmetric problem, located on the full problem; `None` if this is
    /// not a symmetric walking branch, if a fixed point of the full
    /// problem is not found at `a`'s or `b`'s parameter value, or if `psi`
    /// does not change sign between them there.
    pub(super) fn locate_on_full(
        &self,
        a: &Point,
        b: &Point,
        psi: &dyn Fn(&Eval) -> f64,
    ) -> Option<Point> {
        let sys = &self.sys;
        if sys.problem.orbit != Orbit::SymmetricWalking {
            return None;
        }
        let mut problem = sys.problem.clone();
        problem.orbit = Orbit::Walking;
        let cfg = &self.cfg;
        let full = FixedPoints::new(problem, cfg);
        let (n, m) = (sys.unknowns(), full.unknowns());
        // The full problem's fixed point at `p`'s parameter values, from
        // `p`'s apex (Newton with the parameters held).
        let lift = |p: &Point| -> Option<Point> {
            let mut x = [0.0; 4];
            let l0 = p.eval.params.leg_length();
            x[0] = p.eval.state[0] / l0;
            x[1] = p.eval.state[1] / l0;
            x[2..m].copy_from_slice(&p.x[n - (m - 2)..n]);
            let mut hold = [0.0; 4];
            hold[m - 1] = 1.0;
            correct(&full, cfg, &x, &hold).ok().map(|(pt, _)| pt)
        };
        let (fa_point, fb_point) = (lift(a)?, lift(b)?);
        let (fa, fb) = (psi(&fa_point.eval), psi(&fb_point.eval));
        if !changes_sign(fa, fb) {
            return None;
        }
        let d = sub(&fb_point.x, &fa_point.x);
        let t = tangent_at(&full, &fa_point, &d)?;
        let sigma = dot(&t, &d, m);
        Some(locate_zero(
            &full, cfg, &fa_point, &t, fa, &fb_point, sigma, fb, psi,
        ))
    }
}
