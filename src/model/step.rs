//! One step of walking or running, apex to apex (paper §2, appendix b, d).
//!
//! A walking step starts at an apex in single support of one leg, state
//! `(Δx, y)` with `Δx = x_COM − x_foot`, `vy = 0` and `vx` from the system
//! energy, and ends at the next apex in single support of the other leg. A
//! running step starts at an apex in flight (state `y`) and ends at the next
//! apex in flight. Either ends in the next apex or in a typed [`StepFailure`].

use super::dynamics::{Leg, State};
use super::events::{Contacts, EventKind};
use super::hybrid::{EventRecord, Hybrid, Piece, SimError, SolverConfig, Stop};
use super::monitor::{StepKind, StepMonitor, Verdict};
use super::params::Params;
use glam::DVec2;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Longest step, in units of the time scale sqrt(l0/g) (≈ 9.6 s for l0 = 1 m).
pub const STEP_TIME_LIMIT: f64 = 30.0;

/// A walking apex state (appendix b).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WalkingApex {
    /// Δx = x_COM − x_foot of the stance leg (m); positive when the COM is ahead.
    pub dx: f64,
    /// Apex height y (m).
    pub y: f64,
}

/// Why an apex state cannot start a step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum ApexError {
    /// Δx or y is NaN or infinite.
    NotFinite,
    /// y ≤ 0: the COM is not above the ground.
    BelowGround {
        /// The apex height (m).
        y: f64,
    },
    /// The stance leg would be longer than its rest length.
    LegTooLong {
        /// Leg length sqrt(Δx² + y²) (m).
        length: f64,
        /// Rest length l0 (m).
        l0: f64,
    },
    /// An apex below the touchdown height y_TD: the swing leg would be in the ground.
    BelowTouchdown {
        /// The apex height (m).
        y: f64,
        /// y_TD (m).
        y_td: f64,
    },
    /// The energy does not cover the potential and elastic energy at this state.
    EnergyTooLow {
        /// Es (J).
        energy: f64,
        /// Potential + elastic energy at the apex (J).
        needed: f64,
    },
}

impl fmt::Display for ApexError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ApexError::NotFinite => write!(f, "apex state must be finite numbers"),
            ApexError::BelowGround { y } => write!(f, "invalid y = {y}: allowed range is y > 0 m"),
            ApexError::LegTooLong { length, l0 } => write!(
                f,
                "invalid apex: stance leg length sqrt(dx^2 + y^2) = {length} m exceeds l0 = {l0} m"
            ),
            ApexError::BelowTouchdown { y, y_td } => write!(
                f,
                "invalid y = {y}: an apex needs y >= y_TD = l0 sin(alpha) = {y_td} m"
            ),
            ApexError::EnergyTooLow { energy, needed } => write!(
                f,
                "invalid apex: energy {energy} J is below the {needed} J of potential and spring energy there"
            ),
        }
    }
}

impl std::error::Error for ApexError {}

/// How a step failed (appendix b).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum StepFailure {
    /// The start state is not a valid apex.
    InvalidApex(ApexError),
    /// The forward velocity reversed.
    TurnedBack {
        /// When (s).
        time: f64,
    },
    /// A walking step entered flight: the stance leg took off in single support.
    TookOff {
        /// When (s).
        time: f64,
    },
    /// The model fell: the next apex was below y_TD, the swing leg landed before
    /// the apex, or the COM reached the ground.
    Fell {
        /// When (s).
        time: f64,
        /// COM height then (m).
        y: f64,
    },
    /// In double support the leading leg lifted before the trailing leg.
    LeadingLegLifted {
        /// When (s).
        time: f64,
    },
    /// A running step touched down with the second leg (double support).
    DoubleSupport {
        /// When (s).
        time: f64,
    },
    /// No apex within [`STEP_TIME_LIMIT`].
    NoApex {
        /// The time bound (s).
        limit: f64,
    },
    /// The numerics failed (should not happen for valid parameters).
    Numerical(SimError),
}

impl StepFailure {
    /// A short machine-readable name.
    pub fn code(&self) -> &'static str {
        match self {
            StepFailure::InvalidApex(_) => "invalid_apex",
            StepFailure::TurnedBack { .. } => "turned_back",
            StepFailure::TookOff { .. } => "took_off",
            StepFailure::Fell { .. } => "fell",
            StepFailure::LeadingLegLifted { .. } => "leading_leg_lifted",
            StepFailure::DoubleSupport { .. } => "double_support",
            StepFailure::NoApex { .. } => "no_apex",
            StepFailure::Numerical(_) => "numerical",
        }
    }
}

impl fmt::Display for StepFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepFailure::InvalidApex(e) => write!(f, "{e}"),
            StepFailure::TurnedBack { time } => write!(f, "turned backward at t = {time:.4} s"),
            StepFailure::TookOff { time } => {
                write!(f, "took off in single support at t = {time:.4} s")
            }
            StepFailure::Fell { time, y } => {
                write!(f, "fell at t = {time:.4} s (COM height {y:.4} m)")
            }
            StepFailure::LeadingLegLifted { time } => {
                write!(f, "the leading leg lifted first at t = {time:.4} s")
            }
            StepFailure::DoubleSupport { time } => {
                write!(
                    f,
                    "second leg touched down in a running step at t = {time:.4} s"
                )
            }
            StepFailure::NoApex { limit } => write!(f, "no apex within {limit:.2} s"),
            StepFailure::Numerical(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for StepFailure {}

impl From<SimError> for StepFailure {
    fn from(e: SimError) -> Self {
        StepFailure::Numerical(e)
    }
}

/// The COM state of a walking apex: stance foot at x = 0, vx from Es (appendix b).
pub fn walking_start(p: &Params, apex: WalkingApex) -> Result<State, ApexError> {
    apex_state(p, apex.dx, Some(0.0), apex.y)
}

/// The COM state of a running apex at x = 0 in flight.
pub fn running_start(p: &Params, y: f64) -> Result<State, ApexError> {
    apex_state(p, 0.0, None, y)
}

/// The COM state of an apex at `(x, y)` with `vy = 0` and `vx > 0` from the
/// system energy: in single support on a foot at `foot`, or in flight (`None`).
pub fn apex_state(p: &Params, x: f64, foot: Option<f64>, y: f64) -> Result<State, ApexError> {
    if !x.is_finite() || !y.is_finite() || foot.is_some_and(|f| !f.is_finite()) {
        return Err(ApexError::NotFinite);
    }
    if y <= 0.0 {
        return Err(ApexError::BelowGround { y });
    }
    // Below y_TD the swing leg would already be through the ground.
    if y < p.touchdown_height() {
        return Err(ApexError::BelowTouchdown {
            y,
            y_td: p.touchdown_height(),
        });
    }
    let elastic = match foot {
        Some(f) => {
            let length = (x - f).hypot(y);
            if length > p.leg_length() {
                return Err(ApexError::LegTooLong {
                    length,
                    l0: p.leg_length(),
                });
            }
            let c = p.leg_length() - length;
            0.5 * p.stiffness() * c * c
        }
        None => 0.0,
    };
    let needed = elastic + p.body_weight() * y;
    let vx2 = 2.0 * (p.energy() - needed) / p.mass();
    if vx2.is_nan() || vx2 <= 0.0 {
        return Err(ApexError::EnergyTooLow {
            energy: p.energy(),
            needed,
        });
    }
    Ok(State {
        pos: DVec2::new(x, y),
        vel: DVec2::new(vx2.sqrt(), 0.0),
    })
}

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
    /// A piece of trajectory under fixed contacts (one integrator step, or
    /// the part of one before an event).
    fn piece(&mut self, _piece: &Piece) {}
    /// An event, after the pieces that lead to it.
    fn event(&mut self, _event: &EventRecord) {}
}

impl StepObserver for () {}

/// Runs events through `monitor` until the step ends; returns the apex event.
fn run_step<O: StepObserver>(
    p: &Params,
    h: &mut Hybrid,
    monitor: &mut StepMonitor,
    observer: &mut O,
) -> Result<EventRecord, StepFailure> {
    let limit = STEP_TIME_LIMIT * p.time_scale();
    loop {
        let e = match h.run_until(limit, &mut |piece| observer.piece(piece))? {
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
