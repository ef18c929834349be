//! The mirror offset σ of a walking apex: whether the single support it
//! starts in is symmetric about midstance.
//!
//! A single stance leg's flow is reversible about its foot: the mirror
//! x − x_f → −(x − x_f), vx → vx, vy → −vy with time reversed maps its
//! solutions onto solutions. The apex a walking step starts from is the
//! first apex of its single support (the return map ends at the first apex
//! in the next leg's single support). If the single support is symmetric
//! about midstance, its last apex before the swing leg lands is the first
//! one's mirror: σ = Δx_first + Δx_last = 0. With one apex in single
//! support (A, C) first and last coincide and σ = 2 Δx, so σ = 0 is
//! Δx = 0. A multi-peak gait with two (or four) apexes in single support,
//! a valley between them at midstance, is symmetric with Δx* ≠ 0: σ = 0
//! picks it out where Δx = 0 does not (`docs/continuation.md`).

use crate::model::maps::failure::StepFailure;
use crate::model::maps::step::STEP_TIME_LIMIT;
use crate::model::plant::apex::{walking_start, WalkingApex};
use crate::model::plant::dynamics::Leg;
use crate::model::plant::events::{Contacts, EventKind, Phase};
use crate::model::plant::hybrid::{SolverConfig, Stop};
use crate::model::plant::params::Params;

/// σ(s; p) = Δx + Δx_last (m): the apex `s` = (Δx, y) in single support of
/// a leg with its foot at 0, and the last apex of that single support
/// before the other leg lands (s itself if there is none). A failure of
/// the flow before the touchdown is the step's failure.
pub fn mirror_offset(p: &Params, cfg: &SolverConfig, s: [f64; 2]) -> Result<f64, StepFailure> {
    let apex = WalkingApex { dx: s[0], y: s[1] };
    let start = walking_start(p, apex).map_err(StepFailure::InvalidApex)?;
    let contacts = Contacts::single(Leg::Left, 0.0);
    let mut h =
        crate::model::plant::hybrid::Hybrid::new(*p, *cfg, start, contacts, Some(EventKind::Apex));
    let limit = STEP_TIME_LIMIT * p.time_scale();
    let mut last = s[0];
    loop {
        let e = match h.run_until(limit, None)? {
            Stop::Event(e) => e,
            Stop::Reached => return Err(StepFailure::NoApex { limit }),
        };
        match (e.phase_before, e.kind) {
            (Phase::Single(Leg::Left), EventKind::Apex) => last = e.state.pos.x,
            (Phase::Single(Leg::Left), EventKind::Touchdown(Leg::Right)) => return Ok(s[0] + last),
            (_, EventKind::TurnBack) => {
                return Err(StepFailure::TurnedBack { time: e.time });
            }
            (_, EventKind::Takeoff(_)) => return Err(StepFailure::TookOff { time: e.time }),
            _ => {
                return Err(StepFailure::Fell {
                    time: e.time,
                    y: e.state.pos.y,
                })
            }
        }
    }
}
