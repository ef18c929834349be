//! Phases, events, guards and resets of the hybrid model (paper §2, appendix a, d).
//!
//! Each event is a named guard — a scalar function of the state that crosses
//! zero in one direction when the event happens — plus a named reset of the
//! leg contacts. Which events can happen in which phase, and what they do, is
//! the single table in [`transition`].

use super::dynamics::{Feet, Leg};
use super::integrator::Vec4;
use super::params::Params;
use serde::{Deserialize, Serialize};

/// Support phase, derived from which legs are in stance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    /// No leg on the ground.
    Flight,
    /// Exactly this leg on the ground.
    Single(Leg),
    /// Both legs on the ground.
    Double,
}

impl Phase {
    /// Human-readable name.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Flight => "flight",
            Phase::Single(_) => "single support",
            Phase::Double => "double support",
        }
    }
}

/// The contact configuration: the stance feet, and which leg may land from flight.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Contacts {
    /// Foot point x of each leg in stance (`None` in swing).
    pub feet: Feet,
    /// The leg allowed to land from flight: the one that did not take off last
    /// (legs alternate, appendix d: only one leg lands at a time).
    pub flight_lander: Leg,
}

impl Contacts {
    /// Single support on `leg` with its foot at `foot`.
    pub fn single(leg: Leg, foot: f64) -> Contacts {
        let mut feet = [None, None];
        feet[leg.index()] = Some(foot);
        Contacts {
            feet,
            flight_lander: leg.other(),
        }
    }
    /// Flight; `lander` is the leg that lands next.
    pub fn flight(lander: Leg) -> Contacts {
        Contacts {
            feet: [None, None],
            flight_lander: lander,
        }
    }
    /// The support phase.
    pub fn phase(&self) -> Phase {
        match self.feet {
            [None, None] => Phase::Flight,
            [Some(_), None] => Phase::Single(Leg::Left),
            [None, Some(_)] => Phase::Single(Leg::Right),
            [Some(_), Some(_)] => Phase::Double,
        }
    }
    /// Foot point of `leg`, if in stance.
    pub fn foot(&self, leg: Leg) -> Option<f64> {
        self.feet[leg.index()]
    }
}

/// Events of the hybrid system.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum EventKind {
    /// A swing leg strikes the ground: the COM height falls through y_TD = l0 sin α0.
    Touchdown(Leg),
    /// A stance leg lifts off: its length grows through l0.
    Takeoff(Leg),
    /// A highest point of the COM path: vy falls through 0.
    Apex,
    /// The forward motion stops: vx falls through 0.
    TurnBack,
    /// The COM reaches the ground: y falls through 0. Terminal.
    Ground,
}

impl EventKind {
    /// Every event, in the order guards are evaluated.
    pub const ALL: [EventKind; 7] = [
        EventKind::Touchdown(Leg::Left),
        EventKind::Touchdown(Leg::Right),
        EventKind::Takeoff(Leg::Left),
        EventKind::Takeoff(Leg::Right),
        EventKind::Apex,
        EventKind::TurnBack,
        EventKind::Ground,
    ];

    /// Index into [`EventKind::ALL`].
    pub fn index(self) -> usize {
        match self {
            EventKind::Touchdown(l) => l.index(),
            EventKind::Takeoff(l) => 2 + l.index(),
            EventKind::Apex => 4,
            EventKind::TurnBack => 5,
            EventKind::Ground => 6,
        }
    }

    /// The direction in which the guard crosses zero when the event happens.
    pub fn direction(self) -> Direction {
        match self {
            EventKind::Takeoff(_) => Direction::Rising,
            _ => Direction::Falling,
        }
    }

    /// Short name, e.g. "touchdown right".
    pub fn name(self) -> String {
        let leg = |l: Leg| match l {
            Leg::Left => "left",
            Leg::Right => "right",
        };
        match self {
            EventKind::Touchdown(l) => format!("touchdown {}", leg(l)),
            EventKind::Takeoff(l) => format!("takeoff {}", leg(l)),
            EventKind::Apex => "apex".into(),
            EventKind::TurnBack => "turn back".into(),
            EventKind::Ground => "ground".into(),
        }
    }
}

/// Crossing direction of a guard.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// From positive to zero or negative.
    Falling,
    /// From negative to zero or positive.
    Rising,
}

impl Direction {
    /// True when `g` lies strictly on the side a guard has before its event.
    #[inline]
    pub fn is_before(self, g: f64) -> bool {
        match self {
            Direction::Falling => g > 0.0,
            Direction::Rising => g < 0.0,
        }
    }
    /// Sign a guard has just after its event.
    pub fn after(self) -> f64 {
        match self {
            Direction::Falling => -1.0,
            Direction::Rising => 1.0,
        }
    }
    /// True when a guard going from `before` to `now` crossed in this direction.
    /// Strict on the old side, so a guard sitting at zero does not fire.
    #[inline]
    pub fn crossed(self, before: f64, now: f64) -> bool {
        match self {
            Direction::Falling => before > 0.0 && now <= 0.0,
            Direction::Rising => before < 0.0 && now >= 0.0,
        }
    }
}

/// The guard of `event` at state `s` under `contacts`.
#[inline]
pub fn guard(event: EventKind, p: &Params, contacts: &Contacts, s: &Vec4) -> f64 {
    match event {
        EventKind::Touchdown(_) => s[1] - p.touchdown_height(),
        EventKind::Takeoff(leg) => match contacts.foot(leg) {
            Some(f) => {
                let dx = s[0] - f;
                dx * dx + s[1] * s[1] - p.leg_length() * p.leg_length()
            }
            None => f64::NAN,
        },
        EventKind::Apex => s[3],
        EventKind::TurnBack => s[2],
        EventKind::Ground => s[1],
    }
}

/// The time derivative of the guard of `event` at state `s` moving with
/// `f = ṡ` (∇g · f): what tells a guard that turns back inside a step.
#[inline]
pub fn guard_rate(event: EventKind, contacts: &Contacts, s: &Vec4, f: &Vec4) -> f64 {
    match event {
        EventKind::Touchdown(_) | EventKind::Ground => f[1],
        EventKind::Takeoff(leg) => match contacts.foot(leg) {
            Some(foot) => 2.0 * ((s[0] - foot) * f[0] + s[1] * f[1]),
            None => f64::NAN,
        },
        EventKind::Apex => f[3],
        EventKind::TurnBack => f[2],
    }
}

/// The components of the state `[x, y, vx, vy]` that the guard of `event` reads.
pub fn guard_reads(event: EventKind) -> [bool; 4] {
    match event {
        EventKind::Touchdown(_) | EventKind::Ground => [false, true, false, false],
        EventKind::Takeoff(_) => [true, true, false, false],
        EventKind::Apex => [false, false, false, true],
        EventKind::TurnBack => [false, false, true, false],
    }
}

/// What an event does to the contacts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reset {
    /// Plant the foot of `Leg` at x_COM + l0 cos α0.
    PlantFoot(Leg),
    /// Lift the foot of `Leg`; the other leg becomes the next to land from flight.
    LiftFoot(Leg),
    /// Nothing changes: the event only marks a moment.
    Mark,
    /// The simulation ends.
    Stop,
}

/// A transition: the reset and the phase after it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Transition {
    /// The reset to apply.
    pub reset: Reset,
    /// The phase after the reset.
    pub next: Phase,
}

/// The transition table: what `event` does in `phase`, or `None` when the
/// event cannot happen there (its guard is not armed).
pub fn transition(phase: Phase, event: EventKind, contacts: &Contacts) -> Option<Transition> {
    use EventKind as E;
    use Phase as P;
    let t = |reset, next| Some(Transition { reset, next });
    match (phase, event) {
        // Only the alternating leg may land from flight.
        (P::Flight, E::Touchdown(l)) if l == contacts.flight_lander => {
            t(Reset::PlantFoot(l), P::Single(l))
        }
        (P::Single(s), E::Touchdown(l)) if l != s => t(Reset::PlantFoot(l), P::Double),
        (P::Single(s), E::Takeoff(l)) if l == s => t(Reset::LiftFoot(l), P::Flight),
        (P::Double, E::Takeoff(l)) => t(Reset::LiftFoot(l), P::Single(l.other())),
        (p, E::Apex | E::TurnBack) => t(Reset::Mark, p),
        (p, E::Ground) => t(Reset::Stop, p),
        _ => None,
    }
}

/// Applies `reset` at state `s`.
pub fn apply(reset: Reset, p: &Params, contacts: &Contacts, s: &Vec4) -> Contacts {
    let mut c = *contacts;
    match reset {
        Reset::PlantFoot(l) => c.feet[l.index()] = Some(s[0] + p.touchdown_offset()),
        Reset::LiftFoot(l) => {
            c.feet[l.index()] = None;
            c.flight_lander = l.other();
        }
        Reset::Mark | Reset::Stop => {}
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_next_phase_agrees_with_reset() {
        let p = Params::paper(69.0, 14_000.0, 816.0).unwrap();
        let s = [0.1, 0.9, 1.0, -0.1];
        let configs = [
            Contacts::flight(Leg::Left),
            Contacts::flight(Leg::Right),
            Contacts::single(Leg::Left, 0.0),
            Contacts::single(Leg::Right, 0.0),
            Contacts {
                feet: [Some(-0.3), Some(0.3)],
                flight_lander: Leg::Left,
            },
        ];
        let mut armed = 0;
        for c in configs {
            for e in EventKind::ALL {
                if let Some(tr) = transition(c.phase(), e, &c) {
                    armed += 1;
                    assert_eq!(apply(tr.reset, &p, &c, &s).phase(), tr.next, "{c:?} {e:?}");
                    // A takeoff guard is armed only on a stance leg: it is finite.
                    assert!(guard(e, &p, &c, &s).is_finite());
                }
            }
        }
        // flight: 1 lander + 3 marks; single: 1 TD + 1 TO + 3; double: 2 TO + 3.
        assert_eq!(armed, 4 + 4 + 5 + 5 + 5);
    }

    #[test]
    fn a_guard_reads_only_the_components_it_names() {
        let p = Params::paper(69.0, 14_000.0, 816.0).unwrap();
        let c = Contacts {
            feet: [Some(-0.3), Some(0.3)],
            flight_lander: Leg::Left,
        };
        let s = [0.1, 0.9, 1.0, -0.1];
        for e in EventKind::ALL {
            let reads = guard_reads(e);
            for i in 0..4 {
                let mut t = s;
                t[i] += 0.5;
                let changed = guard(e, &p, &c, &t) != guard(e, &p, &c, &s);
                assert_eq!(changed, reads[i], "{e:?} component {i}");
            }
        }
    }

    #[test]
    fn a_guards_rate_is_its_derivative_along_the_motion() {
        let p = Params::paper(69.0, 14_000.0, 816.0).unwrap();
        let c = Contacts {
            feet: [Some(-0.3), Some(0.3)],
            flight_lander: Leg::Left,
        };
        let s = [0.1, 0.9, 1.0, -0.1];
        let f = [1.0, -0.1, 0.4, 2.5];
        let h = 1e-7;
        let moved = [
            s[0] + h * f[0],
            s[1] + h * f[1],
            s[2] + h * f[2],
            s[3] + h * f[3],
        ];
        for e in EventKind::ALL {
            let fd = (guard(e, &p, &c, &moved) - guard(e, &p, &c, &s)) / h;
            let r = guard_rate(e, &c, &s, &f);
            assert!((fd - r).abs() < 1e-5, "{e:?}: {fd} vs {r}");
        }
    }

    #[test]
    fn crossing_is_one_directional_and_strict() {
        assert!(Direction::Falling.crossed(1.0, -1.0));
        assert!(Direction::Falling.crossed(1.0, 0.0));
        assert!(!Direction::Falling.crossed(0.0, -1.0));
        assert!(!Direction::Falling.crossed(-1.0, 1.0));
        assert!(Direction::Rising.crossed(-1.0, 1.0));
        assert!(!Direction::Rising.crossed(1.0, -1.0));
        assert!(!Direction::Rising.crossed(0.0, 1.0));
    }
}
