//! A curve in the plane of α0 and k as it is traced ([`Curve`]): its
//! window, points, ends and errors, and what both tracers share (a point
//! recorded, a step clipped at the window, the two halves joined).

use super::change::{ChangeKind, EndCause};
use super::config::ContinuationConfig;
use super::linear::{axpy, Vector};
use super::problem::{Eval, Period, Problem};
use super::tracer::{correct, Point, System};
use crate::model::maps::gait::Gait;
use crate::model::maps::linalg::Complex;
use crate::model::maps::param::Param;
use crate::model::plant::params::ParamError;
use serde::{Deserialize, Serialize};
use std::fmt;

/// A window of the (α0, k) plane: α0 in degrees, k in N/m.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Window {
    /// α0 from, to (deg).
    pub alpha: (f64, f64),
    /// k from, to (N/m).
    pub k: (f64, f64),
}

impl Window {
    /// Whether (α0, k) lies inside (edges included).
    pub fn contains(&self, alpha: f64, k: f64) -> bool {
        alpha >= self.alpha.0 && alpha <= self.alpha.1 && k >= self.k.0 && k <= self.k.1
    }
}

/// A point of a curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurvePoint {
    /// α0 (deg).
    pub alpha_deg: f64,
    /// k (N/m).
    pub k: f64,
    /// Δx* (walking).
    pub dx: Option<f64>,
    /// y* (m).
    pub y: f64,
    /// The eigenvalues there.
    pub eigenvalues: Vec<Complex>,
    /// Here the change separates a stable gait from an unstable one (the
    /// eigenvalues not on the unit circle lie inside it; at an edge: the
    /// gait inside is stable).
    pub bounds_stability: bool,
}

/// How a curve ends (at each of its two ends).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "end")]
pub enum CurveEnd {
    /// It leaves the window: its last point is on the window's edge.
    Window,
    /// A step fails past it: it ends at a grazing edge.
    Grazes {
        /// Which failure.
        cause: EndCause,
    },
    /// A Neimark–Sacker pair turns real: it meets the curve of λ = +1
    /// (`plus_one`) or of λ = −1.
    Meets {
        /// At λ = +1 (a fold or branch-point curve), else −1 (period doubling).
        plus_one: bool,
    },
    /// An edge where the branch, followed across it, turns back (a fold)
    /// instead of ending: the edge meets a fold curve.
    Turns,
    /// It came back to where it started.
    Closed,
    /// The most points allowed.
    PointLimit,
    /// It could not be followed on (no convergence, no point across).
    Lost,
}

/// A curve in the (α0, k) plane along which one kind of change persists.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Curve {
    /// The change (at the seed).
    pub kind: ChangeKind,
    /// The gait.
    pub gait: Gait,
    /// One step or two per period.
    pub period: Period,
    /// Followed on the symmetric branch.
    pub symmetric: bool,
    /// The energy (J).
    pub energy: f64,
    /// The points, from one end to the other.
    pub points: Vec<CurvePoint>,
    /// How each end ends: `ends[0]` at `points[0]`, `ends[1]` at the last.
    pub ends: [CurveEnd; 2],
    /// The seed's (α0, k), where the change was located on a branch.
    pub seed: (f64, f64),
}

/// Why a curve could not be traced from a change.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "why")]
pub enum CurveError {
    /// The change's parameters are invalid.
    Params {
        /// The rejected parameter.
        error: ParamError,
    },
    /// The seed could not be put on the curve.
    NoSeed,
    /// An edge must be seeded by a branch in α0 or k.
    NotInPlane,
}

impl fmt::Display for CurveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CurveError::Params { error } => write!(f, "{error}"),
            CurveError::NoSeed => write!(f, "the change could not be followed in two parameters"),
            CurveError::NotInPlane => write!(f, "an edge is traced from a branch in alpha or k"),
        }
    }
}

impl std::error::Error for CurveError {}

/// Steps over which a curve must advance by at least the first step.
pub(super) const STALL: usize = 16;

/// The two free parameters, in the order of q.
pub(super) const PLANE: [Param; 2] = [Param::Alpha0, Param::Stiffness];

pub(super) fn curve_point(problem: &Problem, e: &Eval, bounds_stability: bool) -> CurvePoint {
    CurvePoint {
        alpha_deg: e.params.alpha0_deg(),
        k: e.params.stiffness(),
        dx: (problem.orbit.gait() == Gait::Walking).then_some(e.state[0]),
        y: e.state[1],
        eigenvalues: e.eigenvalues(problem.orbit),
        bounds_stability,
    }
}

/// The point where `b`'s plane coordinates left `window`, at its edge.
pub(super) fn clip<S: System>(
    sys: &S,
    cfg: &ContinuationConfig,
    a: &Point,
    b: &Point,
    window: &Window,
    d: usize,
) -> Option<Point> {
    let unit = |i: usize| sys.problem().unit(PLANE[i]);
    let lim = [
        (window.alpha.0 / unit(0), window.alpha.1 / unit(0)),
        (window.k.0 / unit(1), window.k.1 / unit(1)),
    ];
    // The first edge crossed, by the fraction of the step.
    let mut best: Option<(f64, usize, f64)> = None;
    for (i, (lo, hi)) in lim.iter().enumerate() {
        let (qa, qb) = (a.x[d + i], b.x[d + i]);
        for edge in [*lo, *hi] {
            if (qa - edge) * (qb - edge) < 0.0 || (qb == edge && qa != edge) {
                let w = (edge - qa) / (qb - qa);
                if best.is_none_or(|(bw, _, _)| w < bw) {
                    best = Some((w, i, edge));
                }
            }
        }
    }
    let (w, i, edge) = best?;
    let mut x = axpy(
        &a.x,
        w,
        &[
            b.x[0] - a.x[0],
            b.x[1] - a.x[1],
            b.x[2] - a.x[2],
            b.x[3] - a.x[3],
        ],
    );
    x[d + i] = edge;
    let mut t = [0.0; 4];
    t[d + i] = 1.0;
    correct(sys, cfg, &x, &t).ok().map(|(p, _)| p)
}

pub(super) fn outside(window: &Window, e: &Eval) -> bool {
    !window.contains(e.params.alpha0_deg(), e.params.stiffness())
}

/// The curve from its two halves (each from the seed outwards).
pub(super) fn join(
    seed: CurvePoint,
    halves: Vec<(Vec<CurvePoint>, CurveEnd)>,
) -> (Vec<CurvePoint>, [CurveEnd; 2]) {
    let mut it = halves.into_iter();
    let (fwd, end_f) = it.next().unwrap_or((Vec::new(), CurveEnd::Lost));
    let (back, end_b) = it.next().unwrap_or((Vec::new(), CurveEnd::Closed));
    let mut pts: Vec<CurvePoint> = back.into_iter().rev().collect();
    pts.push(seed);
    pts.extend(fwd);
    (pts, [end_b, end_f])
}

/// The plane coordinates (scaled) of a point of `problem`.
pub(super) fn plane_of(x: &Vector, d: usize) -> [f64; 2] {
    [x[d], x[d + 1]]
}
