//! The margins of a branch's end: functions of a branch point that are
//! positive along the branch and vanish where its step stops existing
//! (paper appendix b: the step's events must keep their order). A branch
//! that ends at a grazing ends where one of them reaches zero, so the end
//! is located as that margin's zero (`super::end`), not as the place where
//! corrections stop converging (`docs/continuation.md`, "the end of the
//! branch").
//!
//! Each margin is dimensionless (lengths in l0, accelerations in g,
//! speeds in sqrt(g l0)):
//!
//! - [`Margin::LegAtRest`]: 1 − |s|/l0, the stance leg at its rest length at
//!   the apex (past it the apex needs a leg longer than l0);
//! - [`Margin::ApexPeak`]: −ÿ/g at the apex, which is a highest point only
//!   while the leg's vertical force is below the weight (past it the
//!   apex is a valley between two new peaks, and the step ends at the first);
//! - [`Margin::ApexGraze`]: the smallest local minimum of vy, while vy > 0,
//!   in the step's last single support before its apex. The apex guard vy
//!   falls through 0 (`plant::events`): where such a minimum reaches 0 the
//!   guard grazes and, past it, a spurious apex ends the step just after
//!   the takeoff: the map is defined but jumps (`not_smooth`; where that
//!   apex lies below the touchdown height, the step falls). A's branch
//!   ends so in k (25.77 kN/m, past its fold) and in α0 (60.04°).
//!
//! The apex sinking to the touchdown height, (y − l0 sin α0)/l0, is not
//! one of them: where C's branch ends so (76.23°, 17.5 kN/m, 816 J) an
//! eigenvalue grows through +1 within 1e-7° of that zero (0.97 at the
//! bisected end, 1.0004 at the zero), a change that is not located there,
//! and the end's curve, traced inside the margin (`super::system`), then
//! bounds no stable domain. Such an end is bisected as before.

use super::problem::{Eval, Orbit, Period, Problem};
use crate::model::maps::step::{walking_step_observed, StepObserver};
use crate::model::plant::apex::WalkingApex;
use crate::model::plant::dynamics::{derivative, Leg};
use crate::model::plant::events::{Direction, Phase};
use crate::model::plant::hybrid::{locate, Piece};
use crate::model::plant::params::Params;
use serde::{Deserialize, Serialize};

/// Time (units of the time scale sqrt(l0/g)) to which the minimum of vy is
/// located (vy is flat there: its error is quadratic in this).
const MINIMUM_TIME_TOL: f64 = 1e-11;

/// A margin of a branch's end.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Margin {
    /// 1 − |s|/l0 (walking).
    LegAtRest,
    /// −ÿ/g at the apex (walking).
    ApexPeak,
    /// The smallest local minimum of vy/sqrt(g l0) with vy > 0 in the last
    /// single support of the step (walking, period one).
    ApexGraze,
}

impl Margin {
    /// Every margin, in the order they are tried.
    pub const ALL: [Margin; 3] = [Margin::LegAtRest, Margin::ApexPeak, Margin::ApexGraze];

    /// Its value at the branch point `e` of `problem`, or `None` where it
    /// does not apply (the orbit, or no local minimum of vy in the step).
    pub fn value(self, problem: &Problem, e: &Eval) -> Option<f64> {
        let p = &e.params;
        let (l0, g) = (p.leg_length(), p.gravity());
        let [dx, y] = e.state;
        let walking = problem.orbit != Orbit::Running;
        match self {
            Margin::LegAtRest if walking => Some(1.0 - dx.hypot(y) / l0),
            Margin::ApexPeak if walking => {
                let feet = [Some(0.0), None];
                Some(-derivative(p, &feet, &[dx, y, 0.0, 0.0])[3] / g)
            }
            Margin::ApexGraze if walking && problem.period == Period::One => {
                least_rising_minimum(p, problem, e.state).map(|v| v / (g * l0).sqrt())
            }
            _ => None,
        }
    }
}

/// The smallest local minimum of vy (m/s) with vy > 0 in the right leg's
/// single support of the walking step from `s` (the step's last single
/// support), or `None` if there is none or the step fails.
fn least_rising_minimum(p: &Params, problem: &Problem, s: [f64; 2]) -> Option<f64> {
    let mut watch = Minima {
        p: *p,
        tol: MINIMUM_TIME_TOL * p.time_scale(),
        least: None,
    };
    let apex = WalkingApex { dx: s[0], y: s[1] };
    walking_step_observed(p, &problem.solver, apex, &mut watch).ok()?;
    watch.least
}

/// Watches the last single support for local minima of vy: zeros of ÿ
/// rising, located on the dense output.
struct Minima {
    p: Params,
    tol: f64,
    least: Option<f64>,
}

impl StepObserver for Minima {
    fn piece(&mut self, piece: &Piece) {
        if piece.contacts.phase() != Phase::Single(Leg::Right) || piece.t_end <= piece.t_start {
            return;
        }
        let dense = piece.dense();
        let (p, feet) = (self.p, piece.contacts.feet);
        let ay = |t: f64| derivative(&p, &feet, &dense.eval(t))[3];
        let (a, b) = (piece.t_start, piece.t_end);
        let (ga, gb) = (ay(a), ay(b));
        if !(ga < 0.0 && gb >= 0.0) {
            return;
        }
        let t = locate(&ay, Direction::Rising, (a, ga), (b, gb), self.tol);
        let vy = dense.eval(t)[3];
        if vy > 0.0 && self.least.is_none_or(|l| vy < l) {
            self.least = Some(vy);
        }
    }
}
