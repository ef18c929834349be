//! One step of walking or running, apex to apex (paper §2, appendix b, d).
//!
//! A walking step starts at an apex in single support of one leg, state
//! `(Δx, y)` with `Δx = x_COM − x_foot`, `vy = 0` and `vx` from the system
//! energy, and ends at the next apex in single support of the other leg. A
//! running step starts at an apex in flight (state `y`) and ends at the next
//! apex in flight. Either ends in the next apex or in a typed [`StepFailure`].

use super::failure::StepFailure;
use super::monitor::{StepKind, StepMonitor, Verdict};
use crate::model::plant::apex::{running_start, walking_start, WalkingApex};
use crate::model::plant::dynamics::Leg;
use crate::model::plant::events::{Contacts, EventKind};
use crate::model::plant::hybrid::{EventRecord, Hybrid, Piece, SolverConfig, Stop};
use crate::model::plant::params::Params;
use serde::{Deserialize, Serialize};

/// Longest step, in units of the time scale sqrt(l0/g) (≈ 9.6 s for l0 = 1 m).
pub const STEP_TIME_LIMIT: f64 = 30.0;

/// A completed walking step. Leg names follow the paper's figure 2: the step
/// starts in single support of the left leg at x_foot = 0.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WalkingStep {
    /// The apex the step started from (Δx measured from the left foot at 0).
    pub start: WalkingApex,
    /// The next apex (Δx measured from the right foot).
    pub apex: WalkingApex,
    /// Touchdown of the right leg.
    pub touchdown: EventRecord,
    /// Takeoff of the left leg.
    pub takeoff: EventRecord,
    /// The apex event in right single support.
    pub apex_event: EventRecord,
    /// Where the right foot landed (m), with the left foot at 0: the step length.
    pub step_length: f64,
}

impl WalkingStep {
    /// Duration apex to apex (s).
    pub fn duration(&self) -> f64 {
        self.apex_event.time
    }
    /// Double-support duration (s).
    pub fn double_support(&self) -> f64 {
        self.takeoff.time - self.touchdown.time
    }
    /// Horizontal distance travelled by the COM from apex to apex (m).
    pub fn distance(&self) -> f64 {
        self.apex_event.state.pos.x - self.start.dx
    }
}

/// A completed running step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunningStep {
    /// The next apex height (m).
    pub y: f64,
    /// Touchdown of the landing leg.
    pub touchdown: EventRecord,
    /// Its takeoff.
    pub takeoff: EventRecord,
    /// The apex event in flight.
    pub apex_event: EventRecord,
}

/// Watches a step as it is computed: every piece of trajectory and every
/// event, in the order they happen (for the variational equations of
/// [`super::variational`]). The unit type watches nothing.
pub trait StepObserver {
    /// Whether [`StepObserver::piece`] wants the pieces (if not, the
    /// integrator does not build them).
    const PIECES: bool = true;
    /// A piece of trajectory under fixed contacts (one integrator step, or
    /// the part of one before an event).
    fn piece(&mut self, _piece: &Piece) {}
    /// An event, after the pieces that lead to it.
    fn event(&mut self, _event: &EventRecord) {}
}

impl StepObserver for () {
    const PIECES: bool = false;
}

/// Runs events through `monitor` until the step ends; returns the apex event.
fn run_step<O: StepObserver>(
    p: &Params,
    h: &mut Hybrid,
    monitor: &mut StepMonitor,
    observer: &mut O,
) -> Result<EventRecord, StepFailure> {
    let limit = STEP_TIME_LIMIT * p.time_scale();
    loop {
        let pieces: Option<&mut dyn FnMut(&Piece)> = if O::PIECES {
            Some(&mut |piece| observer.piece(piece))
        } else {
            None
        };
        let e = match h.run_until(limit, pieces)? {
            Stop::Event(e) => e,
            Stop::Reached => return Err(StepFailure::NoApex { limit }),
        };
        observer.event(&e);
        match monitor.on_event(p, &e) {
            Verdict::Continue => {}
            Verdict::Done => return Ok(e),
            Verdict::Failed(f) => return Err(f),
        }
    }
}

/// One walking step from `apex` (appendix b).
pub fn walking_step(
    p: &Params,
    cfg: &SolverConfig,
    apex: WalkingApex,
) -> Result<WalkingStep, StepFailure> {
    walking_step_observed(p, cfg, apex, &mut ())
}

/// [`walking_step`], showing every piece and event to `observer`.
pub fn walking_step_observed<O: StepObserver>(
    p: &Params,
    cfg: &SolverConfig,
    apex: WalkingApex,
    observer: &mut O,
) -> Result<WalkingStep, StepFailure> {
    let start = walking_start(p, apex).map_err(StepFailure::InvalidApex)?;
    let contacts = Contacts::single(Leg::Left, 0.0);
    let mut h = Hybrid::new(*p, *cfg, start, contacts, Some(EventKind::Apex));
    let mut monitor = StepMonitor::new(StepKind::Walking { stance: Leg::Left });
    let e = run_step(p, &mut h, &mut monitor, observer)?;
    let (Some(touchdown), Some(takeoff)) = (monitor.touchdown, monitor.takeoff) else {
        unreachable!("a walking step ends after a touchdown and a takeoff");
    };
    let foot = e.contacts.foot(Leg::Right).expect("right leg in stance");
    Ok(WalkingStep {
        start: apex,
        apex: WalkingApex {
            dx: e.state.pos.x - foot,
            y: e.state.pos.y,
        },
        touchdown,
        takeoff,
        apex_event: e,
        step_length: foot,
    })
}

/// One running step from a flight apex at height `y` (appendix d).
pub fn running_step(p: &Params, cfg: &SolverConfig, y: f64) -> Result<RunningStep, StepFailure> {
    running_step_observed(p, cfg, y, &mut ())
}

/// [`running_step`], showing every piece and event to `observer`.
pub fn running_step_observed<O: StepObserver>(
    p: &Params,
    cfg: &SolverConfig,
    y: f64,
    observer: &mut O,
) -> Result<RunningStep, StepFailure> {
    let start = running_start(p, y).map_err(StepFailure::InvalidApex)?;
    let contacts = Contacts::flight(Leg::Right);
    let mut h = Hybrid::new(*p, *cfg, start, contacts, Some(EventKind::Apex));
    let mut monitor = StepMonitor::new(StepKind::Running);
    let e = run_step(p, &mut h, &mut monitor, observer)?;
    let (Some(touchdown), Some(takeoff)) = (monitor.touchdown, monitor.takeoff) else {
        unreachable!("a running step ends after a touchdown and a takeoff");
    };
    Ok(RunningStep {
        y: e.state.pos.y,
        touchdown,
        takeoff,
        apex_event: e,
    })
}
