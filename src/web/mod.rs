//! The browser app (wasm32 only). No physics here: it calls [`bslip::model`]
//! and draws.
//!
//! - [`choices`]: what the user chose, held once in SI units, and the one
//!   way it changes; [`app`]: the page's state and its transitions;
//!   [`run`]: the live run.
//! - [`controls`]: DOM wiring of sliders, buttons and keys; [`url`]: the
//!   choices in the URL and share links.
//! - [`stage`], [`plots`], [`readouts`], [`map`]: drawing.
//! - [`client`], [`worker`], [`protocol`]: the Web Workers (fixed points,
//!   map; the map's scheduling is [`bslip::schedule`]).
//! - Guided scenes (`lesson=paper`) are not here: the page's loader starts
//!   `www/bslip-lesson.js` on lesson pages (`scripts/offline-bundle.mjs`),
//!   which drives the page through [`embed`]'s message API.
//! - [`embed`]: the message API for host pages and the focus rules of an embed.
//! - [`text`]: numbers and messages; [`label`]: canvas labels measured before
//!   they are placed; [`export`], [`perf`], [`mod@bench`], [`theme`],
//!   [`config`], [`dom`]: helpers.
#![cfg(target_arch = "wasm32")]

pub mod app;
pub mod bench;
pub mod choices;
pub mod client;
pub mod config;
pub mod controls;
pub mod dom;
pub mod embed;
pub mod export;
pub mod label;
pub mod map;
pub mod perf;
pub mod plots;
pub mod protocol;
pub mod readouts;
pub mod returnmap;
pub mod run;
pub mod stage;
pub mod text;
pub mod theme;
pub mod url;
pub mod worker;

use app::{App, Receipt};
use bslip::model::studies::analysis::StancePattern;
use bslip::model::studies::scan::Cell;
use choices::{Choice, Choices};
use client::Client;
use map::{MapPanel, MapPoint};
use perf::Perf;
use plots::{LivePlots, PatternPlot};
use protocol::Response;
use returnmap::ReturnMap;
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
    /// The return map: apex section or cobweb, basin of attraction.
    pub returnmap: ReturnMap,
    map_drawn_at: Option<MapPoint>,
    /// Frame timing.
    pub perf: Perf,
    /// The stance pattern must be redrawn.
    pub pattern_dirty: bool,
    last_frame: Option<f64>,
    /// Counts frames: the live plots' turn while a map fills.
    plots_turn: u32,
    shown_notices: Option<u64>,
    /// The page's side of an embedding host page.
    pub host: embed::Host,
}

/// The page, shared by the event handlers.
pub type Shared = Rc<RefCell<Page>>;

/// "opened from disk, " when the page was (`file:`), else nothing: the start
/// of a worker's failure notice.
fn disk_prefix() -> &'static str {
    if dom::window().location().protocol().as_deref() == Ok("file:") {
        "opened from disk, "
    } else {
        ""
    }
}

fn now() -> f64 {
    dom::window().performance().map(|p| p.now()).unwrap_or(0.0)
}

impl Page {
    /// The palette of the current theme.
    pub fn palette(&self) -> theme::Palette {
        if self.app.choices.projector {
            theme::PROJECTOR
        } else {
            theme::LIGHT
        }
    }

    /// Asks the worker about the current parameters (a new request id:
    /// replies to older requests are dropped).
    pub fn request_analysis(&mut self) {
        let Some(req) = self.app.analysis_request() else {
            return;
        };
        if let Some(r) = self.client.send(req, now) {
            self.on_response(r);
        }
    }

    /// Handles a reply of the fixed-point worker.
    pub fn on_response(&mut self, r: Response) {
        let t0 = now();
        self.on_response_(r);
        self.perf.part("analysisReply", now() - t0);
    }
    fn on_response_(&mut self, r: Response) {
        if let Response::WorkerFailed { reason } = &r {
            if !self.client.is_worker() {
                return; // already replaced by the main thread
            }
            self.client.on_response(&r);
            self.app.notice(format!(
                "{}the fixed-point worker failed ({reason}): fixed points are computed on the main thread (the animation may pause briefly)",
                disk_prefix()
            ));
            self.request_analysis();
            return;
        }
        self.client.on_response(&r);
        let elapsed = match &r {
            Response::Analysis {
                result: Ok(res), ..
            } => Some(res.elapsed_ms),
            _ => None,
        };
        let receipt = self.app.receive(r);
        if matches!(receipt, Receipt::Accepted | Receipt::Rejected(_)) {
            self.host.analysed();
        }
        if receipt == Receipt::Accepted {
            // Where the shown analysis was computed (for tests and the curious).
            let by = if self.client.is_worker() {
                "worker"
            } else {
                "main-thread"
            };
            dom::set_attr("fp", "data-computed-by", by);
            self.perf.worker_ms = elapsed;
            self.stage.recenter();
            self.pattern_dirty = true;
        }
    }

    /// A reply (or the failure) of map worker `i`.
    pub fn on_map_reply(&mut self, i: usize, r: Response) {
        let t0 = now();
        self.on_map_reply_(i, r);
        self.perf.part("mapReply", now() - t0);
    }
    fn on_map_reply_(&mut self, i: usize, r: Response) {
        let steps = self.app.choices.basin_steps;
        match r {
            Response::Ready => {
                self.map.on_ready(i, now());
                self.returnmap.on_ready(i, &self.map, steps);
            }
            Response::Basin { id, result } => {
                self.returnmap.on_basin(i, id, result, now(), &self.map);
            }
            Response::ScanCells {
                id,
                cells,
                results,
                elapsed_ms,
            } => {
                let results: Vec<Cell> = results.iter().map(Cell::from).collect();
                self.map
                    .on_cells(i, id, &cells, &results, now(), elapsed_ms)
            }
            Response::WorkerFailed { reason } => {
                self.returnmap.on_failed(i, &self.map, steps);
                if let Some(msg) = self.map.on_failed(i, &reason) {
                    self.app.notice(format!("{}{msg}", disk_prefix()));
                }
            }
            Response::Analysis { .. } => {}
        }
    }

    fn update_returnmap(&mut self, t: f64) {
        let shown = choices::Panels::shows(&self.app.choices, "returnmap");
        let t0 = now();
        self.returnmap.update(&self.app, shown, t, &mut self.map);
        self.perf.part("returnmapUpdate", now() - t0);
        if shown {
            let pal = self.palette();
            if let Some(ms) = self.returnmap.draw(&self.app, &pal, now) {
                self.perf.returnmap(ms);
                self.perf.part("returnmapDraw", ms);
            }
            let done = self.returnmap.times.full_ms.is_some() && self.perf.basin.full_ms.is_none();
            self.perf.basin = self.returnmap.times;
            if done {
                // The frames of the fill, as they were when it completed.
                self.perf.publish();
            }
        }
    }

    fn update_map(&mut self, t: f64) {
        // A hidden map computes nothing (the embed view shows none).
        let shown = choices::Panels::shows(&self.app.choices, "map");
        self.map.show(shown, t);
        if shown {
            self.map.scan(self.app.choices.energy, t);
        }
        let current = MapPoint::of(&self.app.choices);
        if self.map.due(t) || Some(current) != self.map_drawn_at {
            self.map_drawn_at = Some(current);
            let pal = self.palette();
            self.map.draw(current, &pal);
            self.perf.map = self.map.times;
        }
    }

    /// One animation frame at time `t` (ms).
    pub fn frame(&mut self, t: f64) {
        let dt = self
            .last_frame
            .map_or(0.0, |l| ((t - l) / 1000.0).clamp(0.0, 0.1));
        self.last_frame = Some(t);
        let t0 = now();
        self.app.advance(dt * self.app.choices.speed);
        self.perf.part("advance", now() - t0);
        let pal = self.palette();
        // Before anything writes to the DOM this frame (a layout read then is free).
        self.returnmap
            .fit(choices::Panels::shows(&self.app.choices, "returnmap"));
        let t_stage = now();
        self.stage.draw(&self.app, &pal);
        let t_plots = now();
        if let Some(run) = &self.app.run {
            // For tests and assistive tools: the clock and phase as attributes.
            dom::set_attr("stage", "data-time", &format!("{:.4}", run.sim.time()));
            dom::set_attr("stage", "data-phase", run.sim.phase().name());
        }
        // While the workers fill a map, the live plots skip frames
        // (config::PLOTS_EVERY_WHILE_FILLING).
        self.plots_turn = (self.plots_turn + 1) % config::PLOTS_EVERY_WHILE_FILLING;
        if self.plots_turn == 0 || !(self.map.filling() || self.returnmap.filling()) {
            if let Err(e) = self.plots.draw(&self.app, &pal) {
                web_sys::console::warn_1(&format!("plots: {e}").into());
            }
        }
        let t_after = now();
        self.perf.parts(t_plots - t_stage, t_after - t_plots);
        self.perf.part("stage", t_plots - t_stage);
        self.perf.part("plots", t_after - t_plots);
        self.perf.part("beforeStage", t_stage - t);
        // A pattern not shown stays due: it is drawn when its canvas is.
        let mut pattern_drawn = false;
        if self.pattern_dirty {
            let t0 = now();
            let (pat, title) = self.pattern_view();
            match self.pattern.draw(pat, &title, &pal) {
                Ok(drawn) => pattern_drawn = drawn,
                Err(e) => {
                    pattern_drawn = true;
                    web_sys::console::warn_1(&format!("pattern: {e}").into());
                }
            }
            self.pattern_dirty = !pattern_drawn;
            self.perf.part("pattern", now() - t0);
        }
        if self.app.dirty {
            self.app.dirty = false;
            let t0 = now();
            readouts::update(&mut self.app);
            self.perf.part("readouts", now() - t0);
        }
        controls::sync_playing(&self.app);
        let t0 = now();
        self.update_map(t);
        self.perf.part("map", now() - t0);
        self.perf.part("beforeMap", t0 - t);
        self.update_returnmap(t);
        self.host.after_frame(&mut self.app);
        self.show_notices();
        self.perf.record(t, now() - t);
        if !pattern_drawn {
            self.perf.plain(now() - t);
        }
    }

    fn pattern_view(&self) -> (Option<&StancePattern>, String) {
        let gait = self.app.choices.gait;
        let Some(a) = self.app.analysis.as_ref() else {
            return (None, "Steady-state stance pattern: searching…".into());
        };
        match a.analysis(gait) {
            Some(an) => (
                Some(&an.pattern),
                format!(
                    "Stance at the stable fixed point ({:.3} s)",
                    an.pattern.stance_time
                ),
            ),
            None => (
                None,
                format!("No stable {gait} fixed point: no steady state"),
            ),
        }
    }

    /// The notice bar: every current notice, one per line, as text.
    fn show_notices(&mut self) {
        if self.shown_notices == Some(self.app.notices_rev) {
            return;
        }
        self.shown_notices = Some(self.app.notices_rev);
        let doc = dom::document();
        let (Some(bar), Some(list)) = (
            doc.get_element_by_id("notice"),
            doc.get_element_by_id("notice-list"),
        ) else {
            return;
        };
        list.set_text_content(None);
        let mut lines: Vec<String> = self.app.notices.clone();
        if self.app.notices_dropped > 0 {
            lines.insert(
                0,
                format!("({} earlier notices not shown)", self.app.notices_dropped),
            );
        }
        for line in &lines {
            if let Ok(li) = doc.create_element("li") {
                li.set_text_content(Some(line));
                let _ = list.append_child(&li);
            }
        }
        if lines.is_empty() {
            let _ = bar.set_attribute("hidden", "");
        } else {
            let _ = bar.remove_attribute("hidden");
        }
    }

    /// Applies `changes` to the choices ([`App::choose`]): asks the worker
    /// again if the parameters changed, and shows the choices in the inputs.
    pub fn choose(&mut self, changes: impl IntoIterator<Item = Choice>) {
        let t0 = now();
        self.choose_(changes);
        self.perf.part("choose", now() - t0);
    }

    fn choose_(&mut self, changes: impl IntoIterator<Item = Choice>) {
        let effect = self.app.choose(changes);
        if effect.params {
            self.request_analysis();
        }
        if effect.restarted {
            self.stage.recenter();
        }
        self.pattern_dirty = true;
        controls::sync(&self.app.choices);
    }

    /// Resets the frame clock (after a pause, so the first frame does not jump).
    pub fn resume_clock(&mut self) {
        self.last_frame = None;
    }
}

/// Starts the page: reads the URL, wires the controls, spawns the workers
/// (once each) and runs the animation loop.
pub fn start() {
    console_error_panic_hook::set_once();
    bench::install();
    let (changes, notices) = url::parse(url::pairs());
    let choices = Choices::default().with(changes);
    let mut app = App::new(choices);
    for n in notices {
        app.notice(n);
    }
    // The workers answer into the page, which they reach through a weak
    // reference (they only call back later, from their message events).
    let page: Shared = Rc::new_cyclic(|weak: &std::rc::Weak<RefCell<Page>>| {
        let w = weak.clone();
        let client = Client::spawn(move |r| {
            if let Some(page) = w.upgrade() {
                page.borrow_mut().on_response(r);
            }
        });
        let w = weak.clone();
        let map = MapPanel::attach(move |i, r| {
            if let Some(page) = w.upgrade() {
                page.borrow_mut().on_map_reply(i, r);
            }
        });
        RefCell::new(Page {
            app,
            client,
            stage: Stage::attach(),
            plots: LivePlots::attach(),
            pattern: PatternPlot::attach(),
            returnmap: ReturnMap::attach(map.workers()),
            map,
            map_drawn_at: None,
            perf: Perf::default(),
            pattern_dirty: true,
            last_frame: None,
            plots_turn: 0,
            shown_notices: None,
            host: embed::Host::new(),
        })
    });
    {
        let mut p = page.borrow_mut();
        if !p.client.is_worker() {
            p.app
                .notice("Web Workers unavailable: computing on the main thread");
        }
        // A placeholder at the apex height until the worker's fixed point
        // (or, for an apex start, the run itself).
        p.app.restart();
        p.request_analysis();
    }
    controls::apply_view(&choices);
    controls::wire(&page);
    controls::sync(&choices);
    embed::attach(&page);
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
