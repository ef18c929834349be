//! The browser app (wasm32 only). No physics here: it calls [`crate::model`]
//! and draws.
//!
//! - [`app`]: the page's state and its transitions.
//! - [`controls`]: DOM wiring of sliders, buttons and keys; [`url`]: URL state.
//! - [`stage`], [`plots`], [`readouts`]: drawing.
//! - [`client`], [`worker`], [`protocol`]: the Web Worker that searches fixed points.
//! - [`export`], [`perf`], [`theme`], [`config`], [`dom`]: helpers.

pub mod app;
pub mod client;
pub mod config;
pub mod controls;
pub mod dom;
pub mod export;
pub mod map;
pub mod perf;
pub mod plots;
pub mod protocol;
pub mod readouts;
pub mod stage;
pub mod theme;
pub mod url;
pub mod worker;

use app::App;
use client::Client;
use map::MapPanel;
use perf::Perf;
use plots::{LivePlots, PatternPlot};
use protocol::Response;
use stage::Stage;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// Everything the page holds.
pub struct Page {
    /// State.
    pub app: App,
    /// The worker.
    pub client: Client,
    /// The animation.
    pub stage: Stage,
    /// Live plots.
    pub plots: LivePlots,
    /// Stance pattern.
    pub pattern: PatternPlot,
    /// Parameter map.
    pub map: MapPanel,
    map_drawn_at: (f64, f64),
    /// Frame timing.
    pub perf: Perf,
    /// Projector theme on.
    pub projector: bool,
    /// The stance pattern must be redrawn.
    pub pattern_dirty: bool,
    last_frame: Option<f64>,
    shown_notices: usize,
}

/// The page, shared by the event handlers.
pub type Shared = Rc<RefCell<Page>>;

fn now() -> f64 {
    dom::window().performance().map(|p| p.now()).unwrap_or(0.0)
}

impl Page {
    /// The palette of the current theme.
    pub fn palette(&self) -> theme::Palette {
        if self.projector {
            theme::PROJECTOR
        } else {
            theme::LIGHT
        }
    }

    /// Asks the worker about the current parameters.
    pub fn request_analysis(&mut self) {
        if self.app.params.is_none() {
            self.app.awaiting = None;
            return;
        }
        let (id, answer) = self.client.analyse(self.app.ui.spec(), now);
        self.app.awaiting = Some(id);
        if let Some(r) = answer {
            self.on_response(r);
        }
    }

    /// Handles a worker reply.
    pub fn on_response(&mut self, r: Response) {
        self.client.on_response(&r);
        if r == Response::WorkerFailed {
            let why = if dom::window().location().protocol().as_deref() == Ok("file:") {
                "opened from disk"
            } else {
                "the Web Worker could not start"
            };
            self.app.notices.push(format!(
                "{why}: fixed points are computed on the main thread (the animation may pause briefly)"
            ));
            self.request_analysis();
            return;
        }
        if let Response::Analysis { id, result } = r {
            match result {
                Ok(res) => {
                    self.perf.worker_ms = Some(res.elapsed_ms);
                    self.app.accept(id, *res);
                    self.stage.recenter();
                    self.pattern_dirty = true;
                }
                Err(msg) => self.app.notices.push(msg),
            }
        }
    }

    /// A reply from map worker `i`.
    pub fn on_map_reply(&mut self, i: usize, text: &str) {
        match serde_json::from_str::<Response>(text) {
            Ok(Response::Ready) => self.map.on_ready(i),
            Ok(Response::ScanLine {
                id, line, cells, ..
            }) => {
                let cells = cells.iter().map(crate::model::scan::Cell::from).collect();
                self.map.on_line(i, id, line, cells, now())
            }
            Ok(Response::WorkerFailed) => self.map.on_failed(i),
            _ => {}
        }
    }

    fn update_map(&mut self, t: f64) {
        self.map.scan(self.app.ui.energy, t);
        let current = (self.app.ui.alpha, self.app.ui.k_kn * 1000.0);
        if self.map.dirty || current != self.map_drawn_at {
            self.map_drawn_at = current;
            let pal = self.palette();
            self.map.draw(current, &pal);
            self.perf.map_ms = (self.map.coarse_ms, self.map.full_ms);
        }
    }

    /// One animation frame at time `t` (ms).
    pub fn frame(&mut self, t: f64) {
        let dt = self
            .last_frame
            .map_or(0.0, |l| ((t - l) / 1000.0).clamp(0.0, 0.1));
        self.last_frame = Some(t);
        if self.app.playing {
            self.app.advance(dt * self.app.ui.speed);
        }
        let pal = self.palette();
        let t_stage = now();
        self.stage.draw(&self.app, &pal);
        let t_plots = now();
        if let Some(run) = &self.app.run {
            // For tests and assistive tools: the clock and phase as attributes.
            dom::set_attr("stage", "data-time", &format!("{:.4}", run.sim.time()));
            dom::set_attr("stage", "data-phase", run.sim.phase().name());
        }
        if let Err(e) = self.plots.draw(&self.app, &pal) {
            web_sys::console::warn_1(&format!("plots: {e}").into());
        }
        let t_after = now();
        self.perf.parts(t_plots - t_stage, t_after - t_plots);
        if self.pattern_dirty {
            self.pattern_dirty = false;
            let (pat, title) = self.pattern_view();
            if let Err(e) = self.pattern.draw(pat, &title, &pal) {
                web_sys::console::warn_1(&format!("pattern: {e}").into());
            }
        }
        if self.app.dirty {
            self.app.dirty = false;
            readouts::update(&mut self.app);
            controls::sync_playing(&self.app);
        }
        self.update_map(t);
        self.show_notices();
        self.perf.record(t, now() - t);
    }

    fn pattern_view(&self) -> (Option<&crate::model::analysis::StancePattern>, String) {
        let gait = self.app.ui.gait;
        let Some(a) = self.app.analysis.as_ref() else {
            return (None, "Steady-state stance pattern: searching…".into());
        };
        let an = match gait {
            config::GaitPref::Walking => a.walking_analysis.as_ref(),
            config::GaitPref::Running => a.running_analysis.as_ref(),
        };
        match an {
            Some(an) => (
                Some(&an.pattern),
                format!(
                    "Stance of one leg at the stable fixed point ({:.3} s; double support shaded)",
                    an.pattern.stance_time
                ),
            ),
            None => (
                None,
                format!(
                    "No stable {} fixed point: no steady-state pattern",
                    gait.as_str()
                ),
            ),
        }
    }

    fn show_notices(&mut self) {
        if self.app.notices.len() == self.shown_notices {
            return;
        }
        self.shown_notices = self.app.notices.len();
        let start = self.app.notices.len().saturating_sub(3);
        let text = self.app.notices[start..].join(" · ");
        dom::set_text("notice", &text);
        if let Some(e) = dom::document().get_element_by_id("notice") {
            let _ = e.remove_attribute("hidden");
        }
    }

    /// Resets the frame clock (after a pause, so the first frame does not jump).
    pub fn resume_clock(&mut self) {
        self.last_frame = None;
    }
}

/// Starts the page: reads the URL, wires the controls, spawns the worker and
/// runs the animation loop.
pub fn start() {
    console_error_panic_hook::set_once();
    let (url_state, notices) = controls::read_url();
    let ui = controls::initial_ui(&url_state);
    let mut app = App::new(ui);
    app.notices.extend(notices);
    app.playing = url_state.autoplay.unwrap_or(!url_state.embed);
    let page: Shared = Rc::new(RefCell::new(Page {
        app,
        client: Client::Local { next_id: 1 },
        stage: Stage::attach(),
        plots: LivePlots::attach(),
        pattern: PatternPlot::attach(),
        map: MapPanel::attach(|_, _| {}),
        map_drawn_at: (f64::NAN, f64::NAN),
        perf: Perf::default(),
        projector: url_state.projector,
        pattern_dirty: true,
        last_frame: None,
        shown_notices: 0,
    }));
    // The worker answers into the page.
    let weak = Rc::downgrade(&page);
    let client = Client::spawn(move |text| {
        let Some(page) = weak.upgrade() else {
            return;
        };
        let Ok(r) = serde_json::from_str::<Response>(&text) else {
            return;
        };
        page.borrow_mut().on_response(r);
    });
    // The map's workers answer into the page too.
    let weak = Rc::downgrade(&page);
    let map = MapPanel::attach(move |i, text| {
        if let Some(page) = weak.upgrade() {
            page.borrow_mut().on_map_reply(i, &text);
        }
    });
    {
        let mut p = page.borrow_mut();
        p.map = map;
        if !client.is_worker() {
            p.app
                .notices
                .push("Web Workers unavailable: computing on the main thread".into());
        }
        p.client = client;
        // Start at once from the apex height; the fixed point follows from the worker.
        p.app.restart();
        p.request_analysis();
    }
    controls::apply_view(&url_state);
    controls::wire(&page);
    controls::sync_inputs(&page.borrow().app.ui);
    run_loop(page);
}

fn run_loop(page: Shared) {
    type FrameFn = Closure<dyn FnMut(f64)>;
    let cell: Rc<RefCell<Option<FrameFn>>> = Rc::new(RefCell::new(None));
    let again = cell.clone();
    *cell.borrow_mut() = Some(Closure::new(move |t: f64| {
        page.borrow_mut().frame(t);
        if let Some(cb) = again.borrow().as_ref() {
            let _ = dom::window().request_animation_frame(cb.as_ref().unchecked_ref());
        }
    }));
    let first = cell.borrow();
    if let Some(cb) = first.as_ref() {
        let _ = dom::window().request_animation_frame(cb.as_ref().unchecked_ref());
    }
}
