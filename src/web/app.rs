//! The page's state and what happens to it: parameter changes, restarts,
//! playback, pushes. No DOM here; `controls`, `stage`, `plots` and
//! `readouts` read and draw it.

use super::config::{self, GaitPref, StartMode};
use super::protocol::AnalyseResult;
use crate::model::dynamics::Leg;
use crate::model::events::{Contacts, EventKind, Phase};
use crate::model::fixed_points::FixedPoint;
use crate::model::hybrid::{EventRecord, SolverConfig};
use crate::model::monitor::{GaitStatus, GaitTracker, StepKind};
use crate::model::params::{ParamSpec, Params};
use crate::model::simulation::{Sample, Simulation};
use crate::model::step::{apex_state, ApexError};
use std::collections::VecDeque;

/// The user's choices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ui {
    /// α0 (deg).
    pub alpha: f64,
    /// k (kN/m).
    pub k_kn: f64,
    /// Es (J).
    pub energy: f64,
    /// Gait to show.
    pub gait: GaitPref,
    /// Restart mode.
    pub start: StartMode,
    /// Apex height for the apex start (m).
    pub apex_y: f64,
    /// Playback speed.
    pub speed: f64,
    /// Push size (m).
    pub push: f64,
}

impl Ui {
    /// The parameter spec of these choices.
    pub fn spec(&self) -> ParamSpec {
        ParamSpec::new(self.alpha, self.k_kn * 1000.0, self.energy)
    }
}

/// Where the current run started and why.
#[derive(Clone, Debug, PartialEq)]
pub enum Origin {
    /// From the stable fixed point.
    FixedPoint,
    /// From the chosen apex height (with the reason when a fixed point was wanted).
    Apex(Option<String>),
}

/// The live run.
pub struct Run {
    /// The simulation.
    pub sim: Simulation,
    /// Its step-by-step verdicts.
    pub tracker: GaitTracker,
    /// Where it started.
    pub origin: Origin,
    /// The last apex (time, x) for the live speed.
    pub last_apex: Option<(f64, f64)>,
    /// Live speed (m/s) of the last completed step, apex to apex.
    pub speed: Option<f64>,
    /// Distance (m) between the last two foot points.
    pub step_length: Option<f64>,
    /// Foot points touched, for the step length.
    pub last_foot: Option<f64>,
    /// Forward kinetic and potential energy at the start (J), the zero of the energy plot.
    pub energy_ref: (f64, f64),
}

/// The page's state.
pub struct App {
    /// The user's choices.
    pub ui: Ui,
    /// Valid parameters of `ui` (None while they are invalid).
    pub params: Option<Params>,
    /// Solver settings.
    pub cfg: SolverConfig,
    /// The live run (None if no valid start exists).
    pub run: Option<Run>,
    /// Playing.
    pub playing: bool,
    /// Samples in the plot window.
    pub history: VecDeque<Sample>,
    /// COM path for the trail.
    pub trail: VecDeque<(f64, f64)>,
    /// The worker's latest analysis of exactly `ui.spec()`.
    pub analysis: Option<AnalyseResult>,
    /// Request id expected for the current parameters.
    pub awaiting: Option<u32>,
    /// A push waiting for the next apex.
    pub push_pending: Option<f64>,
    /// Something changed that the readouts must show.
    pub dirty: bool,
    /// Status announcements for the live region.
    pub announce: Option<String>,
    /// Messages for the notice bar.
    pub notices: Vec<String>,
}

impl App {
    /// A page with choices `ui`, not yet started.
    pub fn new(ui: Ui) -> App {
        App {
            ui,
            params: Params::new(ui.spec()).ok(),
            cfg: SolverConfig::default(),
            run: None,
            playing: false,
            history: VecDeque::new(),
            trail: VecDeque::new(),
            analysis: None,
            awaiting: None,
            push_pending: None,
            dirty: true,
            announce: None,
            notices: Vec::new(),
        }
    }

    /// Applies new parameter choices; the caller then asks the worker.
    pub fn set_ui(&mut self, ui: Ui) {
        let params_changed = ui.spec() != self.ui.spec();
        let restart = params_changed
            || ui.gait != self.ui.gait
            || ui.start != self.ui.start
            || ui.apex_y != self.ui.apex_y;
        self.ui = ui;
        if params_changed {
            self.params = Params::new(ui.spec()).ok();
            self.analysis = None;
        }
        if restart {
            // With a fixed-point start, wait for the worker's answer (a frame or two).
            if self.ui.start == StartMode::Apex || !params_changed {
                self.restart();
            }
        }
        self.dirty = true;
    }

    /// Stores the worker's analysis if it is for the current parameters; restarts
    /// when a fixed-point start was waiting for it.
    pub fn accept(&mut self, id: u32, result: AnalyseResult) {
        if self.awaiting != Some(id) {
            return; // stale
        }
        self.awaiting = None;
        let matches = self.params.is_some_and(|p| {
            p.alpha0_deg() == result.params.alpha_deg
                && p.stiffness() == result.params.k
                && p.energy() == result.params.energy
        });
        if !matches {
            return;
        }
        self.analysis = Some(result);
        if self.ui.start == StartMode::FixedPoint || self.run.is_none() {
            self.restart();
        }
        self.dirty = true;
    }

    /// The stable fixed point of the shown gait, if any.
    pub fn stable_fixed_point(&self) -> Option<&FixedPoint> {
        let a = self.analysis.as_ref()?;
        let i = match self.ui.gait {
            GaitPref::Walking => a.walking,
            GaitPref::Running => a.running,
        }?;
        Some(&a.fixed_points[i].fixed_point)
    }

    /// Starts a new run from the fixed point or the apex height.
    pub fn restart(&mut self) {
        self.history.clear();
        self.trail.clear();
        self.push_pending = None;
        let Some(p) = self.params else {
            self.run = None;
            self.dirty = true;
            return;
        };
        let fp = self.stable_fixed_point().cloned();
        let (start, why) = match (self.ui.start, fp) {
            (StartMode::FixedPoint, Some(fp)) => ((fp.dx.unwrap_or(0.0), fp.y), None),
            (StartMode::FixedPoint, None) if self.analysis.is_some() => (
                (0.0, self.ui.apex_y),
                Some(format!(
                    "no stable {} fixed point here",
                    self.ui.gait.as_str()
                )),
            ),
            _ => ((0.0, self.ui.apex_y), None),
        };
        let origin_fp =
            why.is_none() && self.ui.start == StartMode::FixedPoint && self.analysis.is_some();
        match self.start_at(&p, start.0, start.1) {
            Ok(run) => {
                let mut run = run;
                run.origin = if origin_fp {
                    Origin::FixedPoint
                } else {
                    Origin::Apex(why)
                };
                self.run = Some(run);
            }
            Err(e) => {
                self.run = None;
                self.notices
                    .push(format!("cannot start from y = {:.3} m: {e}", start.1));
            }
        }
        if let Some(r) = &self.run {
            let s = r.sim.sample();
            self.trail.push_back((s.state.pos.x, s.state.pos.y));
            self.history.push_back(s);
        }
        self.dirty = true;
    }

    fn start_at(&self, p: &Params, dx: f64, y: f64) -> Result<Run, ApexError> {
        let (sim, kind) = match self.ui.gait {
            GaitPref::Walking => (
                Simulation::walking(p, &self.cfg, crate::model::step::WalkingApex { dx, y })?,
                StepKind::Walking { stance: Leg::Left },
            ),
            GaitPref::Running => (Simulation::running(p, &self.cfg, y)?, StepKind::Running),
        };
        let e = sim.sample().energies;
        Ok(Run {
            energy_ref: (e.kinetic_x, e.potential),
            sim,
            tracker: GaitTracker::new(kind),
            origin: Origin::Apex(None),
            last_apex: Some((0.0, dx)),
            speed: None,
            step_length: None,
            last_foot: if kind == StepKind::Running {
                None
            } else {
                Some(0.0)
            },
        })
    }

    /// Advances the run by `dt` seconds of simulated time.
    pub fn advance(&mut self, dt: f64) {
        let Some(run) = self.run.as_mut() else {
            return;
        };
        if run.sim.ended() {
            self.playing = false;
            return;
        }
        let mut samples = Vec::new();
        let events = match run.sim.advance(dt, config::SAMPLE_DT, &mut samples) {
            Ok(e) => e,
            Err(e) => {
                self.notices.push(format!("simulation stopped: {e}"));
                self.playing = false;
                Vec::new()
            }
        };
        self.absorb(samples, &events);
    }

    /// Advances to the next event (or `until_apex`: to the next apex).
    pub fn step_to_event(&mut self, until_apex: bool) {
        for _ in 0..64 {
            let Some(run) = self.run.as_mut() else {
                return;
            };
            let mut samples = Vec::new();
            let e = match run
                .sim
                .advance_to_event(5.0, config::SAMPLE_DT, &mut samples)
            {
                Ok(Some(e)) => e,
                _ => return,
            };
            let is_apex = e.kind == EventKind::Apex;
            self.absorb(samples, &[e]);
            if !until_apex || is_apex {
                return;
            }
        }
    }

    fn absorb(&mut self, samples: Vec<Sample>, events: &[EventRecord]) {
        for s in samples {
            self.trail.push_back((s.state.pos.x, s.state.pos.y));
            self.history.push_back(s);
        }
        if let Some(run) = self.run.as_ref() {
            let now = run.sim.time();
            while self
                .history
                .front()
                .is_some_and(|s| s.time < now - config::PLOT_WINDOW)
            {
                self.history.pop_front();
            }
            while self.trail.len() > 2400 {
                self.trail.pop_front();
            }
        }
        for e in events {
            self.on_event(e);
        }
    }

    fn on_event(&mut self, e: &EventRecord) {
        let Some(p) = self.params else {
            return;
        };
        let Some(run) = self.run.as_mut() else {
            return;
        };
        let before = std::mem::discriminant(&run.tracker.status());
        if let Some(status) = run.tracker.on_event(&p, e) {
            // Announce changes of gait, not every completed step.
            if std::mem::discriminant(&status) != before {
                self.announce = Some(status_text(&status));
            }
            self.dirty = true;
            if matches!(status, GaitStatus::Failed { .. }) && e.kind == EventKind::TurnBack {
                self.playing = false;
            }
        }
        match e.kind {
            EventKind::Touchdown(l) => {
                if let Some(f) = e.contacts.foot(l) {
                    if let Some(prev) = run.last_foot {
                        run.step_length = Some(f - prev);
                    }
                    run.last_foot = Some(f);
                }
            }
            EventKind::Apex => {
                let interesting = matches!(e.contacts.phase(), Phase::Single(_) | Phase::Flight);
                if interesting {
                    if let Some((t0, x0)) = run.last_apex {
                        if e.time > t0 {
                            let v = (e.state.pos.x - x0) / (e.time - t0);
                            run.speed = Some(v);
                        }
                    }
                    run.last_apex = Some((e.time, e.state.pos.x));
                    if let Some(dy) = self.push_pending.take() {
                        self.apply_push(dy, e);
                    }
                }
                self.dirty = true;
            }
            EventKind::Ground => {
                self.playing = false;
                self.dirty = true;
            }
            _ => self.dirty = true,
        }
    }

    /// Raises (or lowers) the apex that just happened by `dy`, keeping Es.
    fn apply_push(&mut self, dy: f64, e: &EventRecord) {
        let Some(p) = self.params else {
            return;
        };
        let Some(run) = self.run.as_mut() else {
            return;
        };
        let foot = match e.contacts.phase() {
            Phase::Single(l) => e.contacts.foot(l),
            _ => None,
        };
        match apex_state(&p, e.state.pos.x, foot, e.state.pos.y + dy) {
            Ok(state) => {
                let kind = match e.contacts.phase() {
                    Phase::Single(l) => StepKind::Walking { stance: l },
                    _ => StepKind::Running,
                };
                let contacts: Contacts = e.contacts;
                let mut sim =
                    Simulation::new(&p, &self.cfg, state, contacts, Some(EventKind::Apex));
                sim.set_time(e.time);
                run.sim = sim;
                run.tracker = GaitTracker::new(kind);
                self.announce = Some(format!("pushed: apex {:+.1} mm", dy * 1000.0));
            }
            Err(err) => self.notices.push(format!("push not applied: {err}")),
        }
    }

    /// The phase now.
    pub fn phase(&self) -> Option<Phase> {
        self.run.as_ref().map(|r| r.sim.phase())
    }
}

/// A sentence for the gait status.
pub fn status_text(s: &GaitStatus) -> String {
    match s {
        GaitStatus::Starting => "starting".to_string(),
        GaitStatus::Walking { steps } => format!("walking ({steps} steps)"),
        GaitStatus::Running { steps } => format!("running ({steps} steps)"),
        GaitStatus::Failed { failure, steps } => {
            let what = match failure.code() {
                "fell" => "fell",
                "took_off" => "took off",
                "turned_back" => "turned back",
                "leading_leg_lifted" => "stumbled",
                "double_support" => "landed on both legs",
                _ => "stopped",
            };
            format!("{what} after {steps} steps: {failure}")
        }
    }
}
