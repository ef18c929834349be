//! Damped Newton on `R(s) − s` for the apex return maps, with the maps'
//! exact derivatives ([`super::variational`]).
//!
//! One routine serves both maps: the walking map's points are `[Δx, y]`
//! with a 2×2 Jacobian, the running map's are heights `y` with a scalar
//! derivative ([`MapPoint`]).

use super::failure::StepFailure;
use super::linalg::{solve2, Mat2};

/// A point of a return map's domain and what Newton needs of it.
pub trait MapPoint: Copy {
    /// The map's derivative at a point.
    type Jacobian: Copy + PartialEq + std::fmt::Debug;
    /// `self − other`.
    fn minus(self, other: Self) -> Self;
    /// `self + t · d`.
    fn plus(self, d: Self, t: f64) -> Self;
    /// The Euclidean norm.
    fn norm(self) -> f64;
    /// The Newton step δ with `(J − I) δ = −r`, or `None` when `J − I` is
    /// singular to working precision.
    fn newton_step(jac: &Self::Jacobian, r: Self) -> Option<Self>;
    /// Broyden's rank-one update of an estimate `jac` of the map's
    /// derivative so that it maps the step `ds` to the change `dv` of the
    /// map's value (the secant condition).
    fn secant_update(jac: &mut Self::Jacobian, ds: Self, dv: Self);
}

impl MapPoint for f64 {
    type Jacobian = f64;
    fn minus(self, other: f64) -> f64 {
        self - other
    }
    fn plus(self, d: f64, t: f64) -> f64 {
        self + t * d
    }
    fn norm(self) -> f64 {
        self.abs()
    }
    fn newton_step(jac: &f64, r: f64) -> Option<f64> {
        let slope = jac - 1.0;
        let d = -r / slope;
        (slope != 0.0 && d.is_finite()).then_some(d)
    }
    fn secant_update(jac: &mut f64, ds: f64, dv: f64) {
        if ds != 0.0 {
            *jac = dv / ds;
        }
    }
}

impl MapPoint for [f64; 2] {
    type Jacobian = Mat2;
    fn minus(self, other: [f64; 2]) -> [f64; 2] {
        [self[0] - other[0], self[1] - other[1]]
    }
    fn plus(self, d: [f64; 2], t: f64) -> [f64; 2] {
        [self[0] + t * d[0], self[1] + t * d[1]]
    }
    fn norm(self) -> f64 {
        self[0].hypot(self[1])
    }
    fn newton_step(jac: &Mat2, r: [f64; 2]) -> Option<[f64; 2]> {
        let m = [[jac[0][0] - 1.0, jac[0][1]], [jac[1][0], jac[1][1] - 1.0]];
        solve2(&m, [-r[0], -r[1]])
    }
    fn secant_update(jac: &mut Mat2, ds: [f64; 2], dv: [f64; 2]) {
        let dd = ds[0] * ds[0] + ds[1] * ds[1];
        if dd > 0.0 {
            for (row, d) in jac.iter_mut().zip(dv) {
                let u = d - (row[0] * ds[0] + row[1] * ds[1]);
                row[0] += u * ds[0] / dd;
                row[1] += u * ds[1] / dd;
            }
        }
    }
}

/// A root already known, and how close an iterate must come to it to be
/// taken for it (and end the run).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Known<S> {
    /// Where it is.
    pub at: S,
    /// The capture distance (m).
    pub radius: f64,
}

/// The first of `known` that `s` lies within the radius of.
fn captured<S: MapPoint>(known: &[Known<S>], s: S) -> Option<usize> {
    known.iter().position(|k| k.at.minus(s).norm() < k.radius)
}

/// Settings of a Newton run (lengths in m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonConfig {
    /// Most iterations.
    pub iterations: usize,
    /// |R(s) − s| at which the run has converged.
    pub residual_tol: f64,
    /// Longest Newton step.
    pub max_move: f64,
}

/// Halvings of a Newton step before the run gives up.
const BACKTRACKS: usize = 8;

/// Halvings of a Broyden step with a fresh (exact) derivative before the
/// run gives up, and with a carried estimate before it is refreshed.
const BROYDEN_BACKTRACKS: [usize; 2] = [3, 1];

/// How a Newton run ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NewtonOutcome<S: MapPoint> {
    /// Converged to `s` with residual `residual`.
    Converged {
        /// The root.
        s: S,
        /// |R(s) − s| (m).
        residual: f64,
        /// The map's derivative at `s`.
        jacobian: S::Jacobian,
    },
    /// Came within the capture radius of the known root with this index.
    NearKnown(usize),
    /// The map failed at the start.
    StartFailed(StepFailure),
    /// No step decreased the residual, or the iterations ran out.
    Stalled,
}

/// Damped Newton on `R(s) − s` from `s0`, where `start` is the map's value
/// and derivative at `s0` (`map` gives the value at any point, `map_d` the
/// value and the derivative).
///
/// Each iteration takes the Newton step (at most `max_move` long) and halves
/// it until the residual decreases (Armijo's condition), trying each point
/// with `map` alone and taking the derivative only at the point accepted;
/// an iterate within the radius of one of `known` ends the run there.
pub fn newton<S, M, D>(
    map: &M,
    map_d: &D,
    s0: S,
    start: Result<(S, S::Jacobian), StepFailure>,
    cfg: &NewtonConfig,
    known: &[Known<S>],
) -> NewtonOutcome<S>
where
    S: MapPoint,
    M: Fn(S) -> Result<S, StepFailure>,
    D: Fn(S) -> Result<(S, S::Jacobian), StepFailure>,
{
    let (mut rs, mut jac) = match start {
        Ok(v) => v,
        Err(e) => return NewtonOutcome::StartFailed(e),
    };
    let mut s = s0;
    for _ in 0..cfg.iterations {
        if let Some(i) = captured(known, s) {
            return NewtonOutcome::NearKnown(i);
        }
        let r = rs.minus(s);
        let rn = r.norm();
        if rn < cfg.residual_tol {
            return polished(map_d, s, r, jac);
        }
        let Some(mut d) = S::newton_step(&jac, r) else {
            return NewtonOutcome::Stalled;
        };
        let dn = d.norm();
        if dn > cfg.max_move {
            d = d.plus(d, cfg.max_move / dn - 1.0);
        }
        let mut t = 1.0;
        let mut accepted = None;
        for _ in 0..BACKTRACKS {
            let sn = s.plus(d, t);
            if let Ok(v) = map(sn) {
                if v.minus(sn).norm() < (1.0 - 1e-4 * t) * rn {
                    accepted = Some(sn);
                    break;
                }
            }
            t *= 0.5;
        }
        let Some((sn, (v, j))) = accepted.and_then(|sn| map_d(sn).ok().map(|vj| (sn, vj))) else {
            // No decrease along the exact Newton direction: at the map's
            // noise level, or not near a root.
            return if rn < 1e3 * cfg.residual_tol {
                NewtonOutcome::Converged {
                    s,
                    residual: rn,
                    jacobian: jac,
                }
            } else {
                NewtonOutcome::Stalled
            };
        };
        s = sn;
        rs = v;
        jac = j;
    }
    let rn = rs.minus(s).norm();
    if rn < cfg.residual_tol {
        NewtonOutcome::Converged {
            s,
            residual: rn,
            jacobian: jac,
        }
    } else {
        NewtonOutcome::Stalled
    }
}

/// Damped quasi-Newton (Broyden) on `R(s) − s` from `s0`, where the map
/// gave `start`: cheap steps for a search that starts many runs far from
/// any fixed point.
///
/// `jac` carries an estimate of the map's derivative between calls (a
/// neighbouring start's saves an evaluation); each accepted step updates it
/// by the secant condition. When it is missing, or gives no decrease within
/// two halvings, it is replaced by the exact derivative (`map_d`) at the
/// current point, which then gets a full line search. A converged run's
/// `jacobian` is the estimate, not the exact derivative: polish the root
/// with [`newton`] for that.
pub fn broyden<S, M, D>(
    map: &M,
    map_d: &D,
    s0: S,
    start: Result<S, StepFailure>,
    jac: &mut Option<S::Jacobian>,
    cfg: &NewtonConfig,
    known: &[Known<S>],
) -> NewtonOutcome<S>
where
    S: MapPoint,
    M: Fn(S) -> Result<S, StepFailure>,
    D: Fn(S) -> Result<(S, S::Jacobian), StepFailure>,
{
    let mut rs = match start {
        Ok(v) => v,
        Err(e) => return NewtonOutcome::StartFailed(e),
    };
    let mut s = s0;
    for _ in 0..cfg.iterations {
        if let Some(i) = captured(known, s) {
            return NewtonOutcome::NearKnown(i);
        }
        let r = rs.minus(s);
        let rn = r.norm();
        if rn < cfg.residual_tol {
            let jacobian = match *jac {
                Some(j) => j,
                None => match map_d(s) {
                    Ok((_, j)) => j,
                    Err(_) => return NewtonOutcome::Stalled,
                },
            };
            return NewtonOutcome::Converged {
                s,
                residual: rn,
                jacobian,
            };
        }
        let mut accepted = None;
        // The carried estimate first, then the exact derivative.
        for _ in 0..2 {
            let fresh = jac.is_none();
            let j = match *jac {
                Some(j) => j,
                None => match map_d(s) {
                    Ok((_, j)) => {
                        *jac = Some(j);
                        j
                    }
                    Err(_) => return NewtonOutcome::Stalled,
                },
            };
            if let Some(mut d) = S::newton_step(&j, r) {
                let dn = d.norm();
                if dn > cfg.max_move {
                    d = d.plus(d, cfg.max_move / dn - 1.0);
                }
                let mut t = 1.0;
                for _ in 0..BROYDEN_BACKTRACKS[if fresh { 0 } else { 1 }] {
                    let sn = s.plus(d, t);
                    if let Ok(v) = map(sn) {
                        if v.minus(sn).norm() < (1.0 - 1e-4 * t) * rn {
                            accepted = Some((sn, v));
                            break;
                        }
                    }
                    t *= 0.5;
                }
            }
            if accepted.is_some() || fresh {
                break;
            }
            *jac = None;
        }
        let Some((sn, v)) = accepted else {
            // No decrease even with the exact derivative: at the map's
            // noise level, or not near a root.
            return match *jac {
                Some(j) if rn < 1e3 * cfg.residual_tol => NewtonOutcome::Converged {
                    s,
                    residual: rn,
                    jacobian: j,
                },
                _ => NewtonOutcome::Stalled,
            };
        };
        if let Some(j) = jac.as_mut() {
            S::secant_update(j, sn.minus(s), v.minus(rs));
        }
        s = sn;
        rs = v;
    }
    let rn = rs.minus(s).norm();
    match *jac {
        Some(j) if rn < cfg.residual_tol => NewtonOutcome::Converged {
            s,
            residual: rn,
            jacobian: j,
        },
        _ => NewtonOutcome::Stalled,
    }
}

/// A converged run's last point, after one more Newton step if that lowers
/// the residual further (to the map's noise level: with the exact
/// derivative one step squares the error).
fn polished<S, M>(map: &M, s: S, r: S, jac: S::Jacobian) -> NewtonOutcome<S>
where
    S: MapPoint,
    M: Fn(S) -> Result<(S, S::Jacobian), StepFailure>,
{
    let done = |s, residual, jacobian| NewtonOutcome::Converged {
        s,
        residual,
        jacobian,
    };
    let rn = r.norm();
    let Some(d) = S::newton_step(&jac, r) else {
        return done(s, rn, jac);
    };
    let sn = s.plus(d, 1.0);
    match map(sn) {
        Ok((v, j)) if v.minus(sn).norm() < rn => done(sn, v.minus(sn).norm(), j),
        _ => done(s, rn, jac),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CFG: NewtonConfig = NewtonConfig {
        iterations: 30,
        residual_tol: 1e-12,
        max_move: 1.0,
    };

    fn known(points: &[f64]) -> Vec<Known<f64>> {
        points
            .iter()
            .map(|&at| Known { at, radius: 1e-6 })
            .collect()
    }

    #[test]
    fn converges_quadratically_on_a_smooth_map() {
        // R(s) = s + (s0² − 2, s1 − s0/2): root (√2, √2/2). Newton with the
        // exact derivative reaches it to rounding from a rough start.
        let map = |s: [f64; 2]| {
            let v = [s[0] + s[0] * s[0] - 2.0, s[1] + s[1] - 0.5 * s[0]];
            Ok((v, [[1.0 + 2.0 * s[0], 0.0], [-0.5, 2.0]]))
        };
        let s0 = [1.0, 0.0];
        let plain = |s: [f64; 2]| map(s).map(|(v, _)| v);
        match newton(&plain, &map, s0, map(s0), &CFG, &[]) {
            NewtonOutcome::Converged { s, residual, .. } => {
                assert!((s[0] - 2f64.sqrt()).abs() < 1e-12, "{s:?}");
                assert!((s[1] - 0.5 * 2f64.sqrt()).abs() < 1e-12);
                assert!(residual < 1e-12);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn broyden_converges_and_carries_its_estimate() {
        // The same map as above; Broyden starts without an estimate, takes
        // the exact derivative once, and reaches the root by secant updates.
        let calls = std::cell::Cell::new((0, 0));
        let value = |s: [f64; 2]| [s[0] + s[0] * s[0] - 2.0, s[1] + s[1] - 0.5 * s[0]];
        let plain = |s: [f64; 2]| {
            calls.set((calls.get().0 + 1, calls.get().1));
            Ok(value(s))
        };
        let exact = |s: [f64; 2]| {
            calls.set((calls.get().0, calls.get().1 + 1));
            Ok((value(s), [[1.0 + 2.0 * s[0], 0.0], [-0.5, 2.0]]))
        };
        let s0 = [1.0, 0.0];
        let mut jac = None;
        match broyden(&plain, &exact, s0, Ok(value(s0)), &mut jac, &CFG, &[]) {
            NewtonOutcome::Converged { s, residual, .. } => {
                assert!((s[0] - 2f64.sqrt()).abs() < 1e-11, "{s:?}");
                assert!(residual < CFG.residual_tol);
            }
            other => panic!("{other:?}"),
        }
        let (p, d) = calls.get();
        assert_eq!(d, 1, "one exact derivative");
        assert!(p > 3, "{p} secant steps");
        // The estimate is kept for the next run.
        assert!(jac.is_some());
    }

    #[test]
    fn failures_stalls_and_known_roots_are_reported() {
        // A 1-D map with no fixed point: R(y) = y + 1 + y².
        let no_root = |y: f64| Ok((y + 1.0 + y * y, 1.0 + 2.0 * y));
        let plain = |y: f64| no_root(y).map(|(v, _)| v);
        assert_eq!(
            newton(&plain, &no_root, 0.0, no_root(0.0), &CFG, &[]),
            NewtonOutcome::Stalled
        );
        // R(y) = y/2 + 1: root 2; a known root nearby captures the run.
        let lin = |y: f64| Ok((0.5 * y + 1.0, 0.5));
        let plain = |y: f64| lin(y).map(|(v, _)| v);
        assert_eq!(
            newton(&plain, &lin, 0.0, lin(0.0), &CFG, &known(&[5.0, 2.0])),
            NewtonOutcome::NearKnown(1)
        );
        let fail = Err(StepFailure::NoApex { limit: 1.0 });
        assert!(matches!(
            newton(&plain, &lin, 0.0, fail, &CFG, &[]),
            NewtonOutcome::StartFailed(StepFailure::NoApex { .. })
        ));
    }
}
