//! The live run: a [`Simulation`] with its [`GaitTracker`] (the step maps'
//! verdicts, and the live step's speed and length), where it started, and
//! whether it is over. The physics is the model's; this only starts,
//! pushes and words it.

use super::words;
use bslip::model::maps::gait::Gait;
use bslip::model::maps::monitor::{GaitStatus, GaitTracker, LiveStep, StepKind};
use bslip::model::plant::apex::{apex_state, ApexError, WalkingApex};
use bslip::model::plant::dynamics::Leg;
use bslip::model::plant::events::{EventKind, Phase};
use bslip::model::plant::hybrid::{EventRecord, SolverConfig};
use bslip::model::plant::params::Params;
use bslip::model::plant::simulation::{Sample, Simulation};

/// Where the current run started and why.
#[derive(Clone, Debug, PartialEq)]
pub enum Origin {
    /// From the stable fixed point.
    FixedPoint,
    /// From the chosen apex height (with the reason when a fixed point was wanted).
    Apex(Option<String>),
    /// A placeholder at the apex height, held at t = 0 while the worker
    /// searches the fixed point it should start from; never advanced.
    Pending,
}

/// The zero of the energy plot: the energies at the run's start (J).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyZero {
    /// Forward kinetic energy ½ m vx².
    pub kinetic_x: f64,
    /// Potential energy m g y.
    pub potential: f64,
}

/// The live run.
pub struct Run {
    /// The simulation.
    pub sim: Simulation,
    /// Its step-by-step verdicts and the live step's speed and length.
    pub tracker: GaitTracker,
    /// Where it started.
    pub origin: Origin,
    /// The motion is over (the COM reached the ground, it turned back, or
    /// the numerics stopped): nothing more to play.
    pub finished: bool,
    /// The energies at the start.
    pub energy_zero: EnergyZero,
}

/// A tracker for a simulation that is at an apex of a step of `kind` now.
fn tracker_at(sim: &Simulation, kind: StepKind) -> GaitTracker {
    let s = sim.sample();
    GaitTracker::from_apex(kind, s.time, &s.state, &s.contacts)
}

impl Run {
    /// A run of `gait` from the apex (Δx, y) (running: from the flight apex
    /// at height `y`), at t = 0.
    pub fn start(
        p: &Params,
        cfg: &SolverConfig,
        gait: Gait,
        dx: f64,
        y: f64,
        origin: Origin,
    ) -> Result<Run, ApexError> {
        let (sim, kind) = match gait {
            Gait::Walking => (
                Simulation::walking(p, cfg, WalkingApex { dx, y })?,
                StepKind::Walking { stance: Leg::Left },
            ),
            Gait::Running => (Simulation::running(p, cfg, y)?, StepKind::Running),
        };
        let e = sim.sample().energies;
        Ok(Run {
            energy_zero: EnergyZero {
                kinetic_x: e.kinetic_x,
                potential: e.potential,
            },
            tracker: tracker_at(&sim, kind),
            sim,
            origin,
            finished: false,
        })
    }

    /// The last completed step's speed and step length.
    pub fn live(&self) -> LiveStep {
        self.tracker.live()
    }

    /// Feeds event `e` to the tracker: the new status when it changed. A
    /// failed step that turned back, and the COM on the ground, end the run.
    pub fn on_event(&mut self, p: &Params, e: &EventRecord) -> Option<GaitStatus> {
        let status = self.tracker.on_event(p, e);
        let turned_back =
            matches!(status, Some(GaitStatus::Failed { .. })) && e.kind == EventKind::TurnBack;
        if turned_back || e.kind == EventKind::Ground {
            self.finished = true;
        }
        status
    }

    /// Whether `e` is an apex from which a push can restart the motion (in
    /// single support or flight).
    pub fn can_push_at(e: &EventRecord) -> bool {
        e.kind == EventKind::Apex && matches!(e.contacts.phase(), Phase::Single(_) | Phase::Flight)
    }

    /// Restarts the motion at the apex `e` raised (or lowered) by `dy` at
    /// the same Es, with a new tracker from there.
    pub fn push(
        &mut self,
        p: &Params,
        cfg: &SolverConfig,
        e: &EventRecord,
        dy: f64,
    ) -> Result<(), ApexError> {
        let stance = match e.contacts.phase() {
            Phase::Single(l) => Some(l),
            _ => None,
        };
        let foot = stance.and_then(|l| e.contacts.foot(l));
        let state = apex_state(p, e.state.pos.x, foot, e.state.pos.y + dy)?;
        let kind = match stance {
            Some(l) => StepKind::Walking { stance: l },
            None => StepKind::Running,
        };
        let mut sim = Simulation::new(p, cfg, state, e.contacts, Some(EventKind::Apex));
        sim.set_time(e.time);
        self.tracker = tracker_at(&sim, kind);
        self.sim = sim;
        Ok(())
    }
}

/// The gait as it happens, in the words on screen (`bslip::words::gait_status`).
pub fn status_text(s: &GaitStatus) -> String {
    words::tr(&bslip::words::gait_status(s, words::tr))
}

/// The same in English, for the host's messages (`bslip:gait`), which stay
/// the same in every language.
pub fn status_text_en(s: &GaitStatus) -> String {
    words::en(&bslip::words::gait_status(s, words::en))
}

/// The point of the return map's section of an apex event `e`: walking
/// [Δx, y] with Δx = x_COM − x_foot of the stance leg (appendix b), running
/// [0, y] (appendix d); None for an apex in double support.
pub fn section_point(e: &EventRecord) -> Option<[f64; 2]> {
    match e.contacts.phase() {
        Phase::Single(l) => Some([e.state.pos.x - e.contacts.foot(l)?, e.state.pos.y]),
        Phase::Flight => Some([0.0, e.state.pos.y]),
        Phase::Double => None,
    }
}

/// The numbers of a sample that a drawing shows: two samples with the same
/// are drawn alike (the stage and the plots compare them to skip a redraw).
pub fn sample_key(s: &Sample) -> [f64; 9] {
    let (p, v, g) = (s.state.pos, s.state.vel, s.grf);
    [s.time, p.x, p.y, v.x, v.y, g[0].x, g[0].y, g[1].x, g[1].y]
}
