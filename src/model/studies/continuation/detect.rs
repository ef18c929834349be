//! The changes between two points of a branch: every test function that
//! changes sign over a step is located as a typed [`Change`] (two
//! crossings in one step are found by probing when an eigenvalue lies
//! near the critical value).

use super::branch::{Continuation, Marks, CROSSING_NEAR, PERIOD_ONE};
use super::change::{Change, ChangeKind};
use super::linear::{dot, sub, Vector};
use super::locate::locate_zero;
use super::problem::{Eval, Orbit, Period};
use super::record::BranchPoint;
use super::system::FixedPoints;
use super::test_functions::{changes_sign, TestKind, TestValues};
use super::tracer::{correct, point_at, tangent_at, Point, System};
use crate::model::maps::linalg::{eigenvector2, Complex};

/// A test function of opposite signs at two points of a step.
struct Bracket {
    test: TestKind,
    from: Point,
    f_from: f64,
    to: Point,
    f_to: f64,
    /// The direction the zero is sought along from `from`.
    tangent: Vector,
    /// The arclength from `from` to `to` along `tangent`.
    sigma: f64,
    stable_before: bool,
    stable_after: bool,
}

/// How near the critical value (+1, −1, or the unit circle) an eigenvalue
/// at an end of a step must lie for the step to be searched for two
/// crossings ([`Continuation::double_crossing`]).
pub const NEAR_CRITICAL: f64 = 0.1;

/// How near at one end alone (the other end farther than
/// [`NEAR_CRITICAL`]) for the same search: a pair of crossings close to
/// that end.
pub const VERY_NEAR_CRITICAL: f64 = 0.02;

/// Points evenly inside a step where such a search looks first when only
/// one end is near (two, the thirds, when both are).
const SCAN: usize = 4;

/// Rounds (two probes each) of the ternary search that follows.
const PROBES: usize = 8;

/// Whether an eigenvalue at `e` lies within `near` of where `test`
/// vanishes.
fn near_critical(test: TestKind, orbit: Orbit, e: &Eval, near: f64) -> bool {
    let eig = e.eigenvalues(orbit);
    match test {
        TestKind::PlusOne => eig.iter().any(|l| l.im == 0.0 && (l.re - 1.0).abs() < near),
        TestKind::MinusOne => eig.iter().any(|l| l.im == 0.0 && (l.re + 1.0).abs() < near),
        TestKind::ComplexPair => eig
            .iter()
            .any(|l| l.im != 0.0 && (l.abs() - 1.0).abs() < near),
    }
}

impl Continuation {
    /// Locates every change whose test function changes sign between `a`
    /// and `b` (at arclength `sigma` along `t` from `a`), in the order met.
    /// On a period-two branch, an eigenvalue of D(R∘R) at +1 where R fixes
    /// the state is the period doubling of a period-one gait that the
    /// branch has met: that point is returned (the branch ends there).
    pub(super) fn detect(
        &mut self,
        a: &Point,
        t: &Vector,
        ma: Marks,
        b: &Point,
        sigma: f64,
        mb: Marks,
    ) -> Option<Point> {
        let mut collapse = None;
        let orbit = self.sys.problem.orbit;
        let start = a;
        let mut found: Vec<(f64, Change)> = Vec::new();
        // Each bracket: a test function of opposite signs at its two ends,
        // with the stability on either side.
        let mut candidates: Vec<Bracket> = Vec::new();
        let whole = |test, fa, fb| Bracket {
            test,
            from: a.clone(),
            f_from: fa,
            to: b.clone(),
            f_to: fb,
            tangent: *t,
            sigma,
            stable_before: ma.stable,
            stable_after: mb.stable,
        };
        let pairs = [
            (
                TestKind::PlusOne,
                Some(ma.tests.plus_one),
                Some(mb.tests.plus_one),
            ),
            (
                TestKind::MinusOne,
                Some(ma.tests.minus_one),
                Some(mb.tests.minus_one),
            ),
            (
                TestKind::ComplexPair,
                ma.tests.complex_pair,
                mb.tests.complex_pair,
            ),
        ];
        for (test, fa, fb) in pairs {
            let (Some(fa), Some(fb)) = (fa, fb) else {
                continue;
            };
            if changes_sign(fa, fb) {
                candidates.push(whole(test, fa, fb));
            } else if let Some(pair) = self.double_crossing(test, a, t, fa, b, sigma, fb) {
                candidates.extend(pair.map(|mut k| {
                    k.stable_before = if k.from.x == a.x {
                        ma.stable
                    } else {
                        k.stable_before
                    };
                    k.stable_after = if k.to.x == b.x {
                        mb.stable
                    } else {
                        k.stable_after
                    };
                    k
                }));
            }
        }
        for k in candidates {
            let Bracket {
                test,
                from,
                f_from: fa,
                to,
                f_to: fb,
                tangent,
                sigma,
                stable_before,
                stable_after,
            } = k;
            let (a, b, t) = (&from, &to, &tangent);
            let psi = |e: &Eval| match test {
                TestKind::ComplexPair => {
                    let j = &e.jacobian;
                    j[0][0] * j[1][1] - j[0][1] * j[1][0] - 1.0
                }
                _ => test.value(orbit, &e.jacobian).unwrap_or(f64::NAN),
            };
            let fold = changes_sign(ma.tq, mb.tq);
            // An asymmetric branch crossing the symmetric one: located on
            // the symmetric branch, where the crossing is a regular zero
            // (the asymmetric branch's equations are singular there).
            // A multi-peak gait's symmetric branch has Δx* ≠ 0: there the
            // crossing is located on the mirror-symmetric problem instead.
            let crossing = (test == TestKind::PlusOne && !fold && orbit == Orbit::Walking)
                .then(|| {
                    self.locate_crossing(a, b, &psi, Orbit::SymmetricWalking)
                        .or_else(|| self.locate_crossing(a, b, &psi, Orbit::MirrorWalking))
                })
                .flatten();
            let at = crossing
                .unwrap_or_else(|| locate_zero(&self.sys, &self.cfg, a, t, fa, b, sigma, fb, &psi));
            let n = self.sys.unknowns();
            let period_one = self.sys.problem.period == Period::Two && {
                let (r, st) = (at.eval.images[0], at.eval.state);
                (r[0] - st[0]).hypot(r[1] - st[1]) < PERIOD_ONE * self.sys.problem.base.leg_length()
            };
            if period_one {
                collapse = Some(at.clone());
            }
            let kind = match test {
                TestKind::PlusOne if period_one => ChangeKind::PeriodDoubling,
                TestKind::PlusOne if fold => ChangeKind::Fold,
                TestKind::PlusOne => ChangeKind::Pitchfork,
                TestKind::MinusOne => ChangeKind::PeriodDoubling,
                TestKind::ComplexPair => {
                    let l = e_upper(&at.eval, orbit);
                    ChangeKind::NeimarkSacker {
                        angle_deg: l.im.atan2(l.re).abs().to_degrees(),
                    }
                }
            };
            let s = if at.x[..n] == start.x[..n] || self.sys.problem.orbit.dim() != 2 {
                dot(t, &sub(&at.x, &start.x), n)
            } else {
                // The symmetric point's coordinates differ: order by q.
                (at.eval.params.spec().alpha0_deg - start.eval.params.spec().alpha0_deg).abs()
            };
            // A symmetric branch's period doubling or Neimark–Sacker
            // point: located on the full problem, where it is a regular
            // zero (on_full.rs).
            let at = match test {
                TestKind::MinusOne | TestKind::ComplexPair => {
                    self.locate_on_full(a, b, &psi).unwrap_or(at)
                }
                TestKind::PlusOne => at,
            };
            found.push((
                s,
                self.change_at(kind, &at, stable_before, stable_after, ma.tq),
            ));
        }
        found.sort_by(|x, y| x.0.total_cmp(&y.0));
        self.branch
            .changes
            .extend(found.into_iter().map(|(_, c)| c));
        collapse
    }

    /// Two crossings of `test` within one step: its values at `a` and `b`
    /// have the same sign, but at both ends an eigenvalue lies within
    /// [`NEAR_CRITICAL`] of where the test vanishes, or at one end within
    /// [`VERY_NEAR_CRITICAL`], so it may cross and cross back between them
    /// (two period doublings a tenth of a degree apart at 61.4°; A's pair
    /// at 783.1 and 783.8 J in Es, in a step of 2.5 J from an end with
    /// λ = −1.001). Probes evenly along the step, then a ternary search
    /// around the least of them, look for a point of the other sign; if
    /// one is found, the two brackets on either side of it. (Without it
    /// the pair is found or missed by the step sizes' accident.)
    #[allow(clippy::too_many_arguments)]
    fn double_crossing(
        &self,
        test: TestKind,
        a: &Point,
        t: &Vector,
        fa: f64,
        b: &Point,
        sigma: f64,
        fb: f64,
    ) -> Option<[Bracket; 2]> {
        let orbit = self.sys.problem.orbit;
        let near = |near| {
            (
                near_critical(test, orbit, &a.eval, near),
                near_critical(test, orbit, &b.eval, near),
            )
        };
        let (wide, tight) = (near(NEAR_CRITICAL), near(VERY_NEAR_CRITICAL));
        if !((wide.0 && wide.1) || tight.0 || tight.1) || sigma.abs() <= 1e3 * self.cfg.locate_tol {
            return None;
        }
        let sign = fa.signum();
        let value = |e: &Eval| -> f64 {
            match test {
                TestKind::ComplexPair => TestValues::of(orbit, &e.jacobian)
                    .complex_pair
                    .unwrap_or(f64::NAN),
                _ => test.value(orbit, &e.jacobian).unwrap_or(f64::NAN),
            }
        };
        let n = self.sys.unknowns();
        let at = |s: f64| -> Option<(Point, f64)> {
            let p = point_at(&self.sys, &self.cfg, &a.x, t, s).ok()?;
            let f = value(&p.eval);
            f.is_finite().then_some((p, f))
        };
        // sign·ψ is positive at both ends. First points evenly over
        // (0, σ): one of the other sign is the middle (a pair 0.7 J apart
        // next to an end where ψ is already 1e-3 was missed by probes at
        // thirds).
        // Else, if the least of them lies lower than its neighbours, a
        // ternary search between them.
        let (ga, gb) = (sign * fa, sign * fb);
        let mut xs = vec![0.0];
        let mut gs = vec![ga];
        let mut mid = None;
        // Near at both ends, the thirds; near at one end alone, where the
        // pair may hide close to it, more.
        let scan = if wide.0 && wide.1 { 2 } else { SCAN };
        for i in 1..=scan {
            let x = sigma * i as f64 / (scan + 1) as f64;
            let (p, f) = at(x)?;
            if sign * f <= 0.0 {
                mid = Some((p, f));
                break;
            }
            xs.push(x);
            gs.push(sign * f);
        }
        xs.push(sigma);
        gs.push(gb);
        if mid.is_none() {
            let i = (0..gs.len()).min_by(|&i, &j| gs[i].total_cmp(&gs[j]))?;
            if i == 0 || i == gs.len() - 1 {
                return None;
            }
            let (mut lo, mut hi) = (xs[i - 1], xs[i + 1]);
            for _ in 0..PROBES {
                let (x1, x2) = (lo + (hi - lo) / 3.0, lo + 2.0 * (hi - lo) / 3.0);
                let (p1, f1) = at(x1)?;
                let (p2, f2) = at(x2)?;
                let (g1, g2) = (sign * f1, sign * f2);
                if g1 <= 0.0 {
                    mid = Some((p1, f1));
                    break;
                }
                if g2 <= 0.0 {
                    mid = Some((p2, f2));
                    break;
                }
                if g1 < g2 {
                    hi = x2;
                } else {
                    lo = x1;
                }
            }
        }
        let (mid, fm) = mid?;
        let stable_mid = mid.eval.eigenvalues(orbit).iter().all(|l| l.abs() < 1.0);
        // From the middle on along the branch's own tangent there (the
        // step's, from `a`, may meet the branch at a slant).
        let t_mid = tangent_at(&self.sys, &mid, &sub(&b.x, &mid.x)).unwrap_or(*t);
        let to_b = dot(&t_mid, &sub(&b.x, &mid.x), n);
        Some([
            Bracket {
                test,
                from: a.clone(),
                f_from: fa,
                to: mid.clone(),
                f_to: fm,
                tangent: *t,
                sigma: dot(t, &sub(&mid.x, &a.x), n),
                stable_before: false,
                stable_after: stable_mid,
            },
            Bracket {
                test,
                from: mid,
                f_from: fm,
                to: b.clone(),
                f_to: fb,
                tangent: t_mid,
                sigma: to_b,
                stable_before: stable_mid,
                stable_after: false,
            },
        ])
    }

    /// The point where the asymmetric branch between `a` and `b` crosses
    /// the symmetric branch of `orbit` (Δx = 0, or the mirror-symmetric
    /// one): on the symmetric problem, the zero of `psi` (det(J − I))
    /// between its points at the parameter values of `a` and `b`. For the
    /// mirror-symmetric problem those points must lie within
    /// [`CROSSING_NEAR`] l0 of `a` and `b` (not another gait's).
    fn locate_crossing(
        &self,
        a: &Point,
        b: &Point,
        psi: &dyn Fn(&Eval) -> f64,
        orbit: Orbit,
    ) -> Option<Point> {
        let mut problem = self.sys.problem.clone();
        problem.orbit = orbit;
        let sym = FixedPoints::new(problem, &self.cfg);
        let n = self.sys.unknowns();
        let m = sym.unknowns();
        let l0 = self.sys.problem.base.leg_length();
        let on_symmetric = |p: &Point| {
            let mut x = [0.0; 4];
            let u = orbit.coordinates([p.x[0], p.x[1]]);
            x[..m - 1].copy_from_slice(&u[..m - 1]);
            x[m - 1] = p.x[n - 1];
            let mut hold = [0.0; 4];
            hold[m - 1] = 1.0;
            correct(&sym, &self.cfg, &x, &hold)
                .ok()
                .map(|(pt, _)| pt)
                .filter(|s| {
                    let near = (s.eval.state[0] - p.eval.state[0])
                        .hypot(s.eval.state[1] - p.eval.state[1])
                        < CROSSING_NEAR * l0;
                    let periodic =
                        sym.problem.symmetry_residual(&s.eval).abs() < self.cfg.symmetry_tol * l0;
                    orbit == Orbit::SymmetricWalking || (near && periodic)
                })
        };
        let (sa, sb) = (on_symmetric(a)?, on_symmetric(b)?);
        let (fa, fb) = (psi(&sa.eval), psi(&sb.eval));
        if !changes_sign(fa, fb) {
            return None;
        }
        let d = sub(&sb.x, &sa.x);
        let t = tangent_at(&sym, &sa, &d)?;
        let sigma = dot(&t, &d, m);
        Some(locate_zero(
            &sym, &self.cfg, &sa, &t, fa, &sb, sigma, fb, psi,
        ))
    }

    pub(super) fn change_at(
        &self,
        kind: ChangeKind,
        at: &Point,
        stable_before: bool,
        stable_after: bool,
        direction: f64,
    ) -> Change {
        let problem = &self.sys.problem;
        let point = BranchPoint::of(problem, self.branch.param, &at.eval);
        let eigenvector = critical_eigenvector(&kind, &at.eval, problem.orbit);
        Change {
            kind,
            gait: problem.orbit.gait(),
            period: problem.period,
            param: self.branch.param,
            value: point.value,
            params: at.eval.params.spec(),
            dx: point.dx,
            y: point.y,
            eigenvalues: point.eigenvalues,
            eigenvector,
            max_abs_eigenvalue: point.max_abs_eigenvalue,
            symmetric: matches!(
                problem.orbit,
                Orbit::SymmetricWalking | Orbit::MirrorWalking
            ),
            stable_before,
            stable_after,
            direction: if direction > 0.0 {
                1.0
            } else if direction < 0.0 {
                -1.0
            } else {
                0.0
            },
        }
    }
}

/// The eigenvalue with non-negative imaginary part of the larger modulus.
fn e_upper(e: &Eval, orbit: Orbit) -> Complex {
    let eig = e.eigenvalues(orbit);
    let l = eig[0];
    Complex {
        re: l.re,
        im: l.im.abs(),
    }
}

/// The walking eigenvector of the eigenvalue a change puts on the unit
/// circle: the one nearest +1 (fold, pitchfork), −1 (period doubling), or
/// the complex pair's upper member (Neimark–Sacker).
fn critical_eigenvector(kind: &ChangeKind, e: &Eval, orbit: Orbit) -> Option<[Complex; 2]> {
    if orbit == Orbit::Running {
        return None;
    }
    let eig = e.eigenvalues(orbit);
    let near = |target: f64| {
        eig.iter()
            .copied()
            .min_by(|a, b| {
                let d = |l: &Complex| (l.re - target).hypot(l.im);
                d(a).total_cmp(&d(b))
            })
            .expect("two eigenvalues")
    };
    let l = match kind {
        ChangeKind::Fold | ChangeKind::Pitchfork => near(1.0),
        ChangeKind::PeriodDoubling => near(-1.0),
        ChangeKind::NeimarkSacker { .. } => e_upper(e, orbit),
        ChangeKind::BranchEnd { .. } => return None,
    };
    Some(eigenvector2(&e.jacobian, l, 0))
}
