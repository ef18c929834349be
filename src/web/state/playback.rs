//! The live run's playback ([`App`]'s side of it): a restart at the
//! choices' start or at an apex state, the ghost alongside, advancing in
//! time or to the next event, and what each event does (apexes on the
//! section, pushes, the gait's status, the notices of a stopped run).

use super::app::{App, MAX_APEX_LOG};
use super::choices::{Choice, StartMode};
use super::config;
use super::run::{section_point, status_text, Origin, Run};
use super::text;
use super::words;
use bslip::i18n::{Args, Number};
use bslip::model::maps::monitor::GaitStatus;
use bslip::model::plant::events::EventKind;
use bslip::model::plant::hybrid::EventRecord;
use bslip::model::plant::params::Params;
use bslip::model::plant::simulation::Sample;

impl App {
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
        let c = self.choices;
        let ((dx, y), origin) = match (c.start, self.stable_fixed_point()) {
            _ if pending => ((0.0, c.apex_y), Origin::Pending),
            (StartMode::FixedPoint, Some(fp)) => ((fp.dx.unwrap_or(0.0), fp.y), Origin::FixedPoint),
            (StartMode::FixedPoint, None) => (
                (0.0, c.apex_y),
                Origin::Apex(Some(words::ta(
                    "reason-no-stable-fixed-point",
                    Args::new().str("gait", c.gait.as_str()),
                ))),
            ),
            (StartMode::Apex, _) => ((0.0, c.apex_y), Origin::Apex(None)),
        };
        self.begin(&p, dx, y, origin, !pending);
    }

    /// Starts the run at the apex (Δx, y) of the shown gait, playing
    /// (a click on the return map's section): the fixed point, if any,
    /// stays what the ghost follows.
    pub fn start_from_apex(&mut self, dx: f64, y: f64) {
        self.history.clear();
        self.trail.clear();
        self.push_pending = None;
        self.dirty = true;
        let Some(p) = self.params else {
            return;
        };
        if self.begin(&p, dx, y, Origin::Apex(None), true) {
            self.choices.apply(Choice::Play(true));
        }
    }

    /// The run from (Δx, y) with its section trail and ghost; false (and
    /// a notice when `tell`) if it cannot start there.
    fn begin(&mut self, p: &Params, dx: f64, y: f64, origin: Origin, tell: bool) -> bool {
        let c = self.choices;
        self.section.clear();
        self.ghost = None;
        match Run::start(p, &self.cfg, c.gait, dx, y, origin) {
            Ok(run) => {
                let s = run.sim.sample();
                self.trail.push_back((s.state.pos.x, s.state.pos.y));
                self.history.push_back(s);
                self.section.push_back(match c.gait {
                    bslip::model::maps::gait::Gait::Walking => [dx, y],
                    bslip::model::maps::gait::Gait::Running => [0.0, y],
                });
                self.run = Some(run);
                if c.ghost {
                    self.ghost = self.stable_fixed_point().and_then(|fp| {
                        Run::start(
                            p,
                            &self.cfg,
                            c.gait,
                            fp.dx.unwrap_or(0.0),
                            fp.y,
                            Origin::FixedPoint,
                        )
                        .ok()
                        .map(|r| r.sim)
                    });
                }
                true
            }
            Err(e) => {
                self.run = None;
                // A placeholder that cannot start says nothing: the real
                // start follows with the worker's answer.
                if tell {
                    self.notice(words::ta(
                        "notice-cannot-start",
                        Args::new().str("reason", text::apex_error(&e)),
                    ));
                }
                false
            }
        }
    }

    /// Brings the ghost to the run's time (it stops where its own
    /// simulation would fail, which at a fixed point it does not).
    fn sync_ghost(&mut self) {
        let (Some(run), Some(g)) = (self.run.as_ref(), self.ghost.as_mut()) else {
            return;
        };
        let dt = run.sim.time() - g.time();
        if dt > 0.0 && !g.ended() {
            let mut none = Vec::new();
            if g.advance(dt, f64::INFINITY, &mut none).is_err() {
                self.ghost = None;
            }
        }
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
                failed = Some(stopped(&e));
                Vec::new()
            }
        };
        if run.sim.ended() {
            run.finished = true;
        }
        if run.finished {
            self.dirty = true; // the Play button and readouts show the end
        }
        if let Some(n) = failed {
            self.notice(n);
        }
        self.absorb(samples, &events);
        self.sync_ghost();
    }

    /// Pauses and advances to the next event (or `until_apex`: to the next
    /// apex). Nothing moves while the fixed point is being searched.
    pub fn step_to_event(&mut self, until_apex: bool) {
        self.choices.apply(Choice::Play(false));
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
                    self.notice(stopped(&e));
                    return;
                }
            };
            let is_apex = e.kind == EventKind::Apex;
            self.absorb(samples, &[e]);
            self.sync_ghost();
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
            while self.trail.len() > config::TRAIL_POINTS {
                self.trail.pop_front();
            }
            while self.section.len() > config::SECTION_TRAIL {
                self.section.pop_front();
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
        if let Some(status) = run.on_event(&p, e) {
            // Announce changes of gait, not every completed step.
            if std::mem::discriminant(&status) != before {
                self.announce = Some(status_text(&status));
            }
            if matches!(
                status,
                GaitStatus::Walking { .. } | GaitStatus::Running { .. }
            ) {
                if let Some(at) = section_point(e) {
                    self.section.push_back(at);
                }
            }
        }
        self.dirty = true;
        if e.kind == EventKind::Apex && self.apex_log.len() < MAX_APEX_LOG {
            self.apex_log.push(*e);
        }
        if !Run::can_push_at(e) {
            return;
        }
        let Some(dy) = self.push_pending.take() else {
            return;
        };
        match run.push(&p, &self.cfg, e, dy) {
            Ok(()) => {
                if let Some(at) = section_point(e) {
                    self.section.push_back([at[0], at[1] + dy]);
                }
                self.announce = Some(words::ta(
                    "announce-pushed",
                    Args::new().num("mm", Number::signed(dy * 1000.0, 1)),
                ));
            }
            Err(err) => self.notice(words::ta(
                "notice-push-not-applied",
                Args::new().str("reason", text::apex_error(&err)),
            )),
        }
    }
}

/// "simulation stopped: …" in the words on screen.
fn stopped(e: &bslip::model::plant::hybrid::SimError) -> String {
    words::ta(
        "notice-simulation-stopped",
        Args::new().str("reason", words::tr(&bslip::words::sim_error(e))),
    )
}
