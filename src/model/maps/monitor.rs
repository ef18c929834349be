//! The rules that turn a stream of events into steps and failures
//! (appendix b, d). The step maps and the animation share them.

use super::failure::StepFailure;
use crate::model::plant::dynamics::{Leg, State};
use crate::model::plant::events::{Contacts, EventKind, Phase};
use crate::model::plant::hybrid::EventRecord;
use crate::model::plant::params::Params;
use serde::{Deserialize, Serialize};

/// The gait a step is measured in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StepKind {
    /// Apex in single support of `stance` → apex in the other leg's single support.
    Walking {
        /// The leg in stance at the starting apex.
        stance: Leg,
    },
    /// Apex in flight → stance → apex in flight.
    Running,
}

/// What one event means for the step in progress.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// The step goes on.
    Continue,
    /// The step ended at this apex event.
    Done,
    /// The step failed.
    Failed(StepFailure),
}

/// Follows one step through its events.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepMonitor {
    /// The gait measured.
    pub kind: StepKind,
    /// The first touchdown of the step.
    pub touchdown: Option<EventRecord>,
    /// The takeoff that ends the first stance (walking: of the trailing leg).
    pub takeoff: Option<EventRecord>,
}

impl StepMonitor {
    /// A monitor for a step of `kind` starting now.
    pub fn new(kind: StepKind) -> StepMonitor {
        StepMonitor {
            kind,
            touchdown: None,
            takeoff: None,
        }
    }

    /// Judges `e`, the next event of the motion.
    pub fn on_event(&mut self, p: &Params, e: &EventRecord) -> Verdict {
        let time = e.time;
        let y = e.state.pos.y;
        let fell = Verdict::Failed(StepFailure::Fell { time, y });
        match (e.phase_before, e.kind) {
            (_, EventKind::TurnBack) => return Verdict::Failed(StepFailure::TurnedBack { time }),
            (_, EventKind::Ground) => return fell,
            _ => {}
        }
        match self.kind {
            StepKind::Walking { stance: s } => {
                let o = s.other();
                match (e.phase_before, e.kind) {
                    (Phase::Single(l), EventKind::Touchdown(t)) if l == s && t == o => {
                        self.touchdown = Some(*e);
                        Verdict::Continue
                    }
                    (Phase::Single(_), EventKind::Takeoff(_)) => {
                        Verdict::Failed(StepFailure::TookOff { time })
                    }
                    (Phase::Double, EventKind::Takeoff(l)) if l == s => {
                        self.takeoff = Some(*e);
                        Verdict::Continue
                    }
                    (Phase::Double, EventKind::Takeoff(_)) => {
                        Verdict::Failed(StepFailure::LeadingLegLifted { time })
                    }
                    // The swing leg lands again before the apex: a stumble.
                    (Phase::Single(l), EventKind::Touchdown(_)) if l == o => fell,
                    (Phase::Single(l), EventKind::Apex) if l == o => {
                        if y < p.touchdown_height() {
                            fell
                        } else {
                            Verdict::Done
                        }
                    }
                    // Apexes in the first single support or in double support
                    // are not the step's end.
                    _ => Verdict::Continue,
                }
            }
            StepKind::Running => match (e.phase_before, e.kind) {
                (Phase::Flight, EventKind::Touchdown(_)) if self.takeoff.is_some() => fell,
                (Phase::Flight, EventKind::Touchdown(_)) => {
                    self.touchdown = Some(*e);
                    Verdict::Continue
                }
                (Phase::Single(_), EventKind::Touchdown(_)) => {
                    Verdict::Failed(StepFailure::DoubleSupport { time })
                }
                (Phase::Single(_), EventKind::Takeoff(_)) => {
                    self.takeoff = Some(*e);
                    Verdict::Continue
                }
                (Phase::Flight, EventKind::Apex) if self.takeoff.is_some() => {
                    if y < p.touchdown_height() {
                        fell
                    } else {
                        Verdict::Done
                    }
                }
                _ => Verdict::Continue,
            },
        }
    }

    /// The monitor of the step after a completed one.
    pub fn next(&self) -> StepMonitor {
        StepMonitor::new(match self.kind {
            StepKind::Walking { stance } => StepKind::Walking {
                stance: stance.other(),
            },
            StepKind::Running => StepKind::Running,
        })
    }
}

/// The gait as the animation shows it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "status")]
pub enum GaitStatus {
    /// The first step is under way.
    Starting,
    /// `steps` walking steps completed.
    Walking {
        /// Completed steps.
        steps: u32,
    },
    /// `steps` running steps completed.
    Running {
        /// Completed steps.
        steps: u32,
    },
    /// A step failed after `steps` good ones.
    Failed {
        /// The failure.
        failure: StepFailure,
        /// Good steps before it.
        steps: u32,
    },
}

/// The scalars of a live motion's last completed step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LiveStep {
    /// Average forward speed (m/s) from the step's starting apex to its
    /// ending one; `None` until a step with a known start has completed.
    pub speed: Option<f64>,
    /// Distance (m) between the last two foot points: the step length.
    pub step_length: Option<f64>,
}

/// Follows a motion step after step; the verdicts are those of the step
/// maps, and the step's speed and length those of a step of the map
/// (apex to apex; foot point to foot point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitTracker {
    monitor: Option<StepMonitor>,
    status: GaitStatus,
    steps: u32,
    /// The apex the current step started from: (time, x).
    last_apex: Option<(f64, f64)>,
    /// The last foot point planted.
    last_foot: Option<f64>,
    live: LiveStep,
}

impl GaitTracker {
    /// A tracker for a motion that starts at an apex of a step of `kind`
    /// (where and when unknown: the first step has no speed).
    pub fn new(kind: StepKind) -> GaitTracker {
        GaitTracker {
            monitor: Some(StepMonitor::new(kind)),
            status: GaitStatus::Starting,
            steps: 0,
            last_apex: None,
            last_foot: None,
            live: LiveStep::default(),
        }
    }

    /// A tracker for a motion that starts at the apex `state` at `time` with
    /// `contacts` (its stance foot, if any, counts as the last foot point).
    pub fn from_apex(kind: StepKind, time: f64, state: &State, contacts: &Contacts) -> GaitTracker {
        let stance = Leg::BOTH.iter().find_map(|l| contacts.foot(*l));
        GaitTracker {
            last_apex: Some((time, state.pos.x)),
            last_foot: stance,
            ..GaitTracker::new(kind)
        }
    }

    /// The current status.
    pub fn status(&self) -> GaitStatus {
        self.status
    }

    /// The last completed step's speed and length.
    pub fn live(&self) -> LiveStep {
        self.live
    }

    /// Feeds the next event; returns the new status when it changed.
    pub fn on_event(&mut self, p: &Params, e: &EventRecord) -> Option<GaitStatus> {
        let m = self.monitor.as_mut()?;
        let verdict = m.on_event(p, e);
        if let EventKind::Touchdown(l) = e.kind {
            if let Some(f) = e.contacts.foot(l) {
                if let Some(prev) = self.last_foot {
                    self.live.step_length = Some(f - prev);
                }
                self.last_foot = Some(f);
            }
        }
        match verdict {
            Verdict::Continue => None,
            Verdict::Done => {
                self.steps += 1;
                if let Some((t0, x0)) = self.last_apex {
                    if e.time > t0 {
                        self.live.speed = Some((e.state.pos.x - x0) / (e.time - t0));
                    }
                }
                self.last_apex = Some((e.time, e.state.pos.x));
                self.status = match m.kind {
                    StepKind::Walking { .. } => GaitStatus::Walking { steps: self.steps },
                    StepKind::Running => GaitStatus::Running { steps: self.steps },
                };
                self.monitor = Some(m.next());
                Some(self.status)
            }
            Verdict::Failed(failure) => {
                self.status = GaitStatus::Failed {
                    failure,
                    steps: self.steps,
                };
                self.monitor = None;
                Some(self.status)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::maps::step::walking_step;
    use crate::model::plant::apex::WalkingApex;
    use crate::model::plant::hybrid::SolverConfig;
    use crate::model::plant::simulation::Simulation;

    #[test]
    fn live_speed_and_step_length_are_those_of_the_step_map() {
        // At A's fixed point every step is the same: the tracker's speed and
        // step length equal the map's step (computed separately).
        let p = Params::paper(69.0, 14_000.0, 816.0).unwrap();
        let cfg = SolverConfig::default();
        let apex = WalkingApex {
            dx: 0.0,
            y: 0.970834667442457,
        };
        let step = walking_step(&p, &cfg, apex).unwrap();
        let mut sim = Simulation::walking(&p, &cfg, apex).unwrap();
        let start = sim.sample().state;
        let mut tr = GaitTracker::from_apex(
            StepKind::Walking { stance: Leg::Left },
            0.0,
            &start,
            &Contacts::single(Leg::Left, 0.0),
        );
        assert_eq!(tr.live(), LiveStep::default());
        let mut lives = Vec::new();
        for e in sim.advance(2.0, 0.0, &mut Vec::new()).unwrap() {
            if let Some(GaitStatus::Walking { .. }) = tr.on_event(&p, &e) {
                lives.push(tr.live());
            }
        }
        assert!(lives.len() >= 3, "{lives:?}");
        let speed = step.distance() / step.duration();
        for l in lives {
            assert!((l.speed.unwrap() - speed).abs() < 1e-8, "{l:?} vs {speed}");
            assert!(
                (l.step_length.unwrap() - step.step_length).abs() < 1e-8,
                "{l:?}"
            );
        }
        // Without a known start the first step has no speed.
        let mut sim = Simulation::walking(&p, &cfg, apex).unwrap();
        let mut tr = GaitTracker::new(StepKind::Walking { stance: Leg::Left });
        for e in sim.advance(0.5, 0.0, &mut Vec::new()).unwrap() {
            tr.on_event(&p, &e);
        }
        assert_eq!(tr.status(), GaitStatus::Walking { steps: 1 });
        assert_eq!(tr.live().speed, None);
    }

    #[test]
    fn tracker_agrees_with_the_step_map_over_several_steps() {
        let p = Params::paper(69.0, 14_000.0, 816.0).unwrap();
        let cfg = SolverConfig::default();
        // Near the stable fixed point: keeps walking; higher up: takes off.
        for (y, expect_fail) in [(0.9708, false), (0.999, true)] {
            let apex = WalkingApex { dx: 0.0, y };
            let mut sim = Simulation::walking(&p, &cfg, apex).unwrap();
            let mut tr = GaitTracker::new(StepKind::Walking { stance: Leg::Left });
            let mut first_apex = None;
            for e in sim.advance(3.0, 0.0, &mut Vec::new()).unwrap() {
                if let Some(GaitStatus::Walking { steps: 1 }) = tr.on_event(&p, &e) {
                    first_apex = Some(e.state.pos.y);
                }
            }
            let map = walking_step(&p, &cfg, apex);
            match (map, tr.status()) {
                (Ok(s), GaitStatus::Walking { steps }) => {
                    assert!(!expect_fail && steps >= 5, "{steps}");
                    assert!((first_apex.unwrap() - s.apex.y).abs() < 1e-9);
                }
                (Err(f), GaitStatus::Failed { failure, steps: 0 }) => {
                    assert!(expect_fail);
                    assert_eq!(f.code(), failure.code());
                }
                (m, t) => panic!("map {m:?} vs tracker {t:?}"),
            }
        }
    }
}
