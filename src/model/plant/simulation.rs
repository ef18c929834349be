//! The object the animation steps: any sequence of flight, single and double
//! support, advanced by a time `dt` at a time, reporting each event as it
//! happens and sampling the motion at a fixed interval for the plots.

use super::apex::{running_start, walking_start, ApexError, WalkingApex};
use super::dynamics::{energies, ground_reaction, Energies, Leg, State};
use super::events::{Contacts, EventKind, Phase};
use super::hybrid::{EventRecord, Hybrid, SimError, SolverConfig, Stop};
use super::params::Params;
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// What the plots need at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Time (s).
    pub time: f64,
    /// COM state.
    pub state: State,
    /// Contacts (foot points).
    pub contacts: Contacts,
    /// Ground reaction force under each leg (N).
    pub grf: [DVec2; 2],
    /// Energies (J).
    pub energies: Energies,
}

/// A running simulation.
#[derive(Clone, Debug)]
pub struct Simulation {
    hybrid: Hybrid,
    next_sample: f64,
}

impl Simulation {
    /// Starts at `state` with `contacts`; `handled` counts as just happened.
    pub fn new(
        p: &Params,
        cfg: &SolverConfig,
        state: State,
        contacts: Contacts,
        handled: Option<EventKind>,
    ) -> Simulation {
        Simulation {
            hybrid: Hybrid::new(*p, *cfg, state, contacts, handled),
            next_sample: 0.0,
        }
    }

    /// Starts from a walking apex in left single support (foot at x = 0).
    pub fn walking(
        p: &Params,
        cfg: &SolverConfig,
        apex: WalkingApex,
    ) -> Result<Simulation, ApexError> {
        let s = walking_start(p, apex)?;
        Ok(Simulation::new(
            p,
            cfg,
            s,
            Contacts::single(Leg::Left, 0.0),
            Some(EventKind::Apex),
        ))
    }

    /// Starts from a running apex in flight at height `y` (x = 0).
    pub fn running(p: &Params, cfg: &SolverConfig, y: f64) -> Result<Simulation, ApexError> {
        let s = running_start(p, y)?;
        Ok(Simulation::new(
            p,
            cfg,
            s,
            Contacts::flight(Leg::Right),
            Some(EventKind::Apex),
        ))
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.hybrid.time()
    }
    /// Moves the clock to `t` (a run that continues another one).
    pub fn set_time(&mut self, t: f64) {
        self.hybrid.set_time(t);
        self.next_sample = t;
    }
    /// Current phase.
    pub fn phase(&self) -> Phase {
        self.hybrid.phase()
    }
    /// True after the COM reached the ground.
    pub fn ended(&self) -> bool {
        self.hybrid.ended()
    }
    /// The parameters.
    pub fn params(&self) -> &Params {
        self.hybrid.params()
    }

    /// The current instant as a sample.
    pub fn sample(&self) -> Sample {
        sample_of(
            self.hybrid.params(),
            self.time(),
            self.hybrid.state(),
            self.hybrid.contacts(),
        )
    }

    /// Advances by `dt` (or to a terminal event), appending to `samples` every
    /// instant that is a multiple of `sample_dt`, and returns the events.
    pub fn advance(
        &mut self,
        dt: f64,
        sample_dt: f64,
        samples: &mut Vec<Sample>,
    ) -> Result<Vec<EventRecord>, SimError> {
        let target = self.time() + dt.max(0.0);
        let mut events = Vec::new();
        while self.time() < target && !self.ended() {
            match self.run(target, sample_dt, samples)? {
                Stop::Event(e) => events.push(e),
                Stop::Reached => break,
            }
        }
        Ok(events)
    }

    /// Advances to the next event (at most `max_dt` ahead).
    pub fn advance_to_event(
        &mut self,
        max_dt: f64,
        sample_dt: f64,
        samples: &mut Vec<Sample>,
    ) -> Result<Option<EventRecord>, SimError> {
        if self.ended() {
            return Ok(None);
        }
        let limit = self.time() + max_dt;
        Ok(match self.run(limit, sample_dt, samples)? {
            Stop::Event(e) => Some(e),
            Stop::Reached => None,
        })
    }

    fn run(
        &mut self,
        limit: f64,
        sample_dt: f64,
        samples: &mut Vec<Sample>,
    ) -> Result<Stop, SimError> {
        let p = *self.hybrid.params();
        let next = &mut self.next_sample;
        let sample_dt = if sample_dt > 0.0 {
            sample_dt
        } else {
            f64::INFINITY
        };
        self.hybrid.run_until(
            limit,
            Some(&mut |piece| {
                if *next > piece.t_end {
                    return;
                }
                let dense = piece.dense();
                while *next <= piece.t_end {
                    if *next >= piece.t_start {
                        let s = State::from_array(dense.eval(*next));
                        samples.push(sample_of(&p, *next, s, piece.contacts));
                    }
                    *next += sample_dt;
                }
            }),
        )
    }
}

fn sample_of(p: &Params, time: f64, state: State, contacts: Contacts) -> Sample {
    Sample {
        time,
        state,
        contacts,
        grf: ground_reaction(p, &contacts.feet, state.pos),
        energies: energies(p, &contacts.feet, &state),
    }
}
