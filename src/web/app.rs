//! The page's state and what happens to it: parameter changes, restarts,
//! playback, pushes. No DOM here; `controls`, `stage`, `plots` and
//! `readouts` read and draw it.

use super::config::{self, GaitPref, Preset, StartMode};
use super::protocol::{AnalyseResult, Request, Response};
use super::text;
use crate::model::maps::fixed_points::FixedPoint;
use crate::model::maps::monitor::{GaitStatus, GaitTracker, StepKind};
use crate::model::plant::apex::{apex_state, ApexError};
use crate::model::plant::dynamics::Leg;
use crate::model::plant::events::{Contacts, EventKind, Phase};
use crate::model::plant::hybrid::{EventRecord, SolverConfig};
use crate::model::plant::params::{ParamSpec, Params};
use crate::model::plant::simulation::{Sample, Simulation};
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
    /// A placeholder at the apex height, held at t = 0 while the worker
    /// searches the fixed point it should start from; never advanced.
    Pending,
}

/// What became of a worker reply.
#[derive(Clone, Debug, PartialEq)]
pub enum Receipt {
    /// The analysis of the latest request: stored (and the run restarted if
    /// it waited for the fixed point).
    Accepted,
    /// The latest request's parameters were rejected (the message is a notice).
    Rejected(String),
    /// A reply to an older request: dropped.
    Stale,
    /// Not an analysis reply.
    Ignored,
}

/// The most notices kept (older ones are counted, not shown).
pub const MAX_NOTICES: usize = 20;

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
    /// The motion is over (the COM reached the ground, it turned back, or
    /// the numerics stopped): nothing more to play.
    pub finished: bool,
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
    /// The user wants the animation to play (Play pressed, a preset chosen,
    /// autoplay). A run that ends does not change it; the run plays only
    /// while [`App::is_playing`].
    pub playing: bool,
    /// Samples in the plot window.
    pub history: VecDeque<Sample>,
    /// COM path for the trail.
    pub trail: VecDeque<(f64, f64)>,
    /// The worker's latest analysis of exactly `ui.spec()`.
    pub analysis: Option<AnalyseResult>,
    /// Id of the latest analysis request: the only reply accepted.
    pub awaiting: Option<u32>,
    /// The next request id.
    next_id: u32,
    /// A push waiting for the next apex.
    pub push_pending: Option<f64>,
    /// Something changed that the readouts must show.
    pub dirty: bool,
    /// Status announcements for the live region.
    pub announce: Option<String>,
    /// Messages for the notice bar: every distinct problem since the user
    /// last dismissed them, oldest first (at most [`MAX_NOTICES`]).
    pub notices: Vec<String>,
    /// Notices dropped for the cap.
    pub notices_dropped: usize,
    /// Bumped whenever `notices` changes (the page redraws the bar then).
    pub notices_rev: u64,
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
            next_id: 1,
            push_pending: None,
            dirty: true,
            announce: None,
            notices: Vec::new(),
            notices_dropped: 0,
            notices_rev: 0,
        }
    }

    /// Adds a notice unless the same text is already shown.
    pub fn notice(&mut self, msg: impl Into<String>) {
        let msg = msg.into();
        if self.notices.contains(&msg) {
            return;
        }
        self.notices.push(msg);
        if self.notices.len() > MAX_NOTICES {
            self.notices.remove(0);
            self.notices_dropped += 1;
        }
        self.notices_rev += 1;
    }

    /// Forgets the notices (the user dismissed them).
    pub fn dismiss_notices(&mut self) {
        self.notices.clear();
        self.notices_dropped = 0;
        self.notices_rev += 1;
    }

    /// True while a fixed-point start waits for the worker's analysis of the
    /// current parameters: the run is a placeholder and does not move.
    pub fn pending_fixed_point(&self) -> bool {
        self.ui.start == StartMode::FixedPoint && self.params.is_some() && self.analysis.is_none()
    }

    /// True while a valid run plays: the user wants it to, it has started
    /// (not waiting for the fixed point) and it is not over.
    pub fn is_playing(&self) -> bool {
        self.playing
            && !self.pending_fixed_point()
            && self.run.as_ref().is_some_and(|r| !r.finished)
    }

    /// The request for the analysis of the current parameters, with a new
    /// id; from now on only its reply is accepted. None (and nothing awaited)
    /// while the parameters are invalid.
    pub fn analysis_request(&mut self) -> Option<Request> {
        let Some(p) = self.params else {
            self.awaiting = None;
            return None;
        };
        let id = self.next_id;
        self.next_id = self.next_id.wrapping_add(1).max(1);
        self.awaiting = Some(id);
        Some(Request::Analyse { id, spec: p.spec() })
    }

    /// Takes a worker reply: the analysis of the latest request is stored,
    /// anything older is dropped.
    pub fn receive(&mut self, r: Response) -> Receipt {
        let Response::Analysis { id, result } = r else {
            return Receipt::Ignored;
        };
        if self.awaiting != Some(id) {
            return Receipt::Stale;
        }
        self.awaiting = None;
        match result {
            Ok(res) => {
                self.accept(*res);
                Receipt::Accepted
            }
            Err(msg) => {
                self.notice(msg.clone());
                self.dirty = true;
                Receipt::Rejected(msg)
            }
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
            // Replies to earlier requests are for other parameters.
            self.awaiting = None;
        }
        if restart {
            // With a fixed-point start and new parameters this is a
            // placeholder until the worker's answer (a frame or two).
            self.restart();
        }
        self.dirty = true;
    }

    /// Chooses a preset: its parameters and gait, the fixed-point start, and
    /// play (whatever played or failed before).
    pub fn apply_preset(&mut self, pr: &Preset) {
        let ui = Ui {
            alpha: pr.alpha,
            k_kn: pr.k_kn,
            energy: pr.energy,
            gait: pr.gait,
            start: StartMode::FixedPoint,
            ..self.ui
        };
        if ui == self.ui {
            // The same preset again: start it afresh.
            self.restart();
        } else {
            self.set_ui(ui);
        }
        self.playing = true;
        self.announce = Some(format!("preset {}", pr.name));
        self.dirty = true;
    }

    /// Play/pause: pauses a playing run; otherwise plays, from the start
    /// again if the run is over.
    pub fn toggle_play(&mut self) {
        if self.is_playing() {
            self.playing = false;
        } else {
            if self.run.as_ref().is_some_and(|r| r.finished) {
                self.restart();
            }
            self.playing = true;
            if self.run.is_none() && !self.pending_fixed_point() {
                self.announce = Some("no valid start: nothing to play".into());
            }
        }
        self.dirty = true;
    }

    /// Stores the analysis of the current parameters; a fixed-point start
    /// that waited for it starts now.
    fn accept(&mut self, result: AnalyseResult) {
        self.analysis = Some(result);
        if self.ui.start == StartMode::FixedPoint {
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

    /// Starts a new run from the fixed point or the apex height (a held
    /// placeholder while the fixed point is still being searched).
    pub fn restart(&mut self) {
        self.history.clear();
        self.trail.clear();
        self.push_pending = None;
        self.dirty = true;
        let Some(p) = self.params else {
            self.run = None;
            return;
        };
        let pending = self.pending_fixed_point();
        let fp = self.stable_fixed_point().cloned();
        let (start, origin) = match (self.ui.start, fp) {
            _ if pending => ((0.0, self.ui.apex_y), Origin::Pending),
            (StartMode::FixedPoint, Some(fp)) => ((fp.dx.unwrap_or(0.0), fp.y), Origin::FixedPoint),
            (StartMode::FixedPoint, None) => (
                (0.0, self.ui.apex_y),
                Origin::Apex(Some(format!(
                    "no stable {} fixed point here",
                    self.ui.gait.as_str()
                ))),
            ),
            (StartMode::Apex, _) => ((0.0, self.ui.apex_y), Origin::Apex(None)),
        };
        match self.start_at(&p, start.0, start.1) {
            Ok(mut run) => {
                run.origin = origin;
                let s = run.sim.sample();
                self.trail.push_back((s.state.pos.x, s.state.pos.y));
                self.history.push_back(s);
                self.run = Some(run);
            }
            Err(e) => {
                self.run = None;
                // A placeholder that cannot start says nothing: the real
                // start follows with the worker's answer.
                if !pending {
                    self.notice(format!("cannot start: {}", text::apex_error(&e)));
                }
            }
        }
    }

    fn start_at(&self, p: &Params, dx: f64, y: f64) -> Result<Run, ApexError> {
        let (sim, kind) = match self.ui.gait {
            GaitPref::Walking => (
                Simulation::walking(
                    p,
                    &self.cfg,
                    crate::model::plant::apex::WalkingApex { dx, y },
                )?,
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
            finished: false,
            last_foot: if kind == StepKind::Running {
                None
            } else {
                Some(0.0)
            },
        })
    }

    /// Advances the run by `dt` seconds of simulated time.
    /// Nothing happens unless [`App::is_playing`].
    pub fn advance(&mut self, dt: f64) {
        if !self.is_playing() {
            return;
        }
        let Some(run) = self.run.as_mut() else {
            return;
        };
        let mut samples = Vec::new();
        let mut failed = None;
        let events = match run.sim.advance(dt, config::SAMPLE_DT, &mut samples) {
            Ok(e) => e,
            Err(e) => {
                run.finished = true;
                failed = Some(e.to_string());
                Vec::new()
            }
        };
        if run.sim.ended() {
            run.finished = true;
        }
        if run.finished {
            self.dirty = true; // the Play button and readouts show the end
        }
        if let Some(e) = failed {
            self.notice(format!("simulation stopped: {e}"));
        }
        self.absorb(samples, &events);
    }

    /// Pauses and advances to the next event (or `until_apex`: to the next
    /// apex). Nothing moves while the fixed point is being searched.
    pub fn step_to_event(&mut self, until_apex: bool) {
        self.playing = false;
        self.dirty = true;
        if self.pending_fixed_point() {
            return;
        }
        for _ in 0..64 {
            let Some(run) = self.run.as_mut() else {
                return;
            };
            if run.finished {
                return;
            }
            let mut samples = Vec::new();
            let e = match run
                .sim
                .advance_to_event(5.0, config::SAMPLE_DT, &mut samples)
            {
                Ok(Some(e)) => e,
                Ok(None) => {
                    if run.sim.ended() {
                        run.finished = true;
                    }
                    return;
                }
                Err(e) => {
                    run.finished = true;
                    self.notice(format!("simulation stopped: {e}"));
                    return;
                }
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
                run.finished = true;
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
                run.finished = true;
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
                self.announce = Some(format!("pushed: apex {} mm", text::signed(dy * 1000.0, 1)));
            }
            Err(err) => self.notice(format!("push not applied: {}", text::apex_error(&err))),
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
            format!(
                "{what} after {steps} steps: {}",
                text::step_failure(failure)
            )
        }
    }
}
