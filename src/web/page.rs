//! The page: everything it holds ([`Page`]) and the frame loop; its start
//! is `start.rs`.

use crate::embed::host::Host;
use crate::panels::branches::BranchesPanel;
use crate::panels::domains::{DomainsPanel, MapReply};
use crate::panels::panel::{Busy, Panel, Tick};
use crate::panels::pattern::PatternPlot;
use crate::panels::plots::LivePlots;
use crate::panels::return_map::ReturnMap;
use crate::panels::stage::Stage;
use crate::panels::step::step;
use crate::shell::perf::Perf;
use crate::shell::{dom, readouts, sync, theme};
use crate::state::action::Action;
use crate::state::app::{App, Receipt};
use crate::state::choices::Panels;
use crate::state::protocol::Response;
use crate::state::redraw::Drawn;
use crate::state::url;
use crate::state::words;
use crate::workers::pool::Lost;
use crate::workers::single::Fault;
use crate::workers::{Pool, Role, SingleWorker};
use bslip::i18n::{Args, Lang, Number};
use bslip::schedule::first;
use std::cell::RefCell;
use std::rc::Rc;

/// Everything the page holds.
pub struct Page {
    /// State.
    pub app: App,
    /// The fixed-point worker.
    pub fixed: SingleWorker,
    /// The branches panel's worker.
    pub branches: SingleWorker,
    /// The branches panel.
    pub branch_panel: BranchesPanel,
    /// The workers of the map and the basin.
    pub pool: Pool,
    /// The animation.
    pub stage: Stage,
    /// Live plots.
    pub plots: LivePlots,
    /// Stance pattern.
    pub pattern: PatternPlot,
    /// Parameter map.
    pub map: DomainsPanel,
    /// The return map: apex section or cobweb, basin of attraction.
    pub returnmap: ReturnMap,
    /// Each panel's last drawing, in the order of [`Page::frame`]'s loop.
    drawn: [Drawn; 6],
    /// Frame timing.
    pub perf: Perf,
    last_frame: Option<f64>,
    shown_notices: Option<u64>,
    /// The language whose words were last asked for (fetched or shown).
    pub lang_asked: Option<Lang>,
    /// The page's query pairs and the notices they gave, in the words
    /// shown: a language switch writes them again in the new words.
    url_pairs: Vec<(String, String)>,
    url_notices: Vec<String>,
    /// The page's side of an embedding host page.
    pub host: Host,
}

/// The page, shared by the event handlers.
pub type Shared = Rc<RefCell<Page>>;

/// A worker's failure notice, "opened from disk, …" when the page was (`file:`).
fn from_disk(notice: String) -> String {
    if dom::window().location().protocol().as_deref() == Ok("file:") {
        words::ta("notice-from-disk", Args::new().str("notice", notice))
    } else {
        notice
    }
}

use dom::now;

/// What a page is made of when it starts ([`Page::new`]): its state and
/// its workers, and the URL's query pairs with the notices they gave.
pub struct Parts {
    /// The state, the URL's actions taken.
    pub app: App,
    /// The fixed-point worker.
    pub fixed: SingleWorker,
    /// The branches panel's worker.
    pub branches: SingleWorker,
    /// The workers of the map and the basin.
    pub pool: Pool,
    /// The page's query pairs.
    pub url_pairs: Vec<(String, String)>,
    /// The notices they gave.
    pub url_notices: Vec<String>,
}

impl Page {
    /// The page of `parts`, its panels attached to their canvases.
    pub fn new(parts: Parts) -> Page {
        let n = parts.pool.len();
        Page {
            app: parts.app,
            fixed: parts.fixed,
            branches: parts.branches,
            branch_panel: BranchesPanel::attach(),
            pool: parts.pool,
            stage: Stage::attach(),
            plots: LivePlots::attach(),
            pattern: PatternPlot::attach(),
            returnmap: ReturnMap::attach(n),
            map: DomainsPanel::attach(n),
            drawn: Default::default(),
            perf: Perf::default(),
            last_frame: None,
            shown_notices: None,
            lang_asked: None,
            url_pairs: parts.url_pairs,
            url_notices: parts.url_notices,
            host: Host::new(),
        }
    }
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
        if let Some(r) = self.fixed.send(req, now()) {
            self.on_response(r);
        }
    }

    /// What became of a single worker after a fault, in the notice bar;
    /// on the main thread now, asks again.
    fn on_fault(&mut self, role: Role, f: Fault) {
        let (replaced, main) = match role {
            Role::FixedPoints => (
                "notice-fixed-worker-replaced",
                "notice-fixed-worker-main-thread",
            ),
            Role::Branches => (
                "notice-branches-worker-replaced",
                "notice-branches-worker-main-thread",
            ),
        };
        match f {
            Fault::Replaced(why) => {
                let n = words::ta(replaced, Args::new().str("reason", why));
                self.app.notice(from_disk(n));
            }
            Fault::MainThread { reason, again } => {
                let n = words::ta(
                    main,
                    Args::new()
                        .str("reason", reason)
                        .str("again", if again { "yes" } else { "no" }),
                );
                self.app.notice(from_disk(n));
                match role {
                    Role::FixedPoints => self.request_analysis(),
                    Role::Branches => self.app.forget_branch(),
                }
            }
        }
    }

    /// Asks the branches worker for the branch the choices show, if the
    /// panel is shown and it was not asked already (moving the varied
    /// slider keeps the branch).
    fn request_branch(&mut self) {
        if !Panels::shows(&self.app.choices, "branches") {
            return;
        }
        if let Some(req) = self.app.branch_request() {
            if let Some(r) = self.branches.send(req, now()) {
                self.on_branch_reply(r);
            }
        }
    }

    /// Handles a reply of the branches worker.
    pub fn on_branch_reply(&mut self, r: Response) {
        if let Response::WorkerFailed { reason } = &r {
            if let Some(f) = self.branches.fail(reason, now()) {
                self.on_fault(Role::Branches, f);
            }
            return;
        }
        self.branches.on_response(&r, now());
        if let Receipt::Rejected(msg) = self.app.receive(r) {
            self.branch_panel.problem = Some(msg);
        }
    }

    /// A worker of the pool failed or missed a deadline: the map and the
    /// basin hand its work to the others (or to its replacement), and the
    /// notice bar says what became of the map.
    fn on_lost(&mut self, l: Lost) {
        let (t, steps) = (now(), self.app.choices.basin_steps);
        self.returnmap
            .on_failed(l.slot, l.replaced, &mut self.pool, steps, t);
        if let Some(msg) = self.map.on_failed(l.slot, l.replaced, &mut self.pool, t) {
            let n = words::ta(
                "notice-map-worker-failed",
                Args::new()
                    .num("worker", Number::int(l.slot as f64 + 1.0))
                    .str("reason", l.reason.clone())
                    .str("outcome", msg),
            );
            self.app.notice(from_disk(n));
        }
    }

    /// Checks every worker's deadlines (each frame).
    fn check_workers(&mut self) {
        if let Some(f) = self.fixed.check(now()) {
            self.on_fault(Role::FixedPoints, f);
        }
        if let Some(f) = self.branches.check(now()) {
            self.on_fault(Role::Branches, f);
        }
        for l in self.pool.check(now()) {
            self.on_lost(l);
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
            if let Some(f) = self.fixed.fail(reason, now()) {
                self.on_fault(Role::FixedPoints, f);
            }
            return;
        }
        self.fixed.on_response(&r, now());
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
            let by = if self.fixed.is_worker() {
                "worker"
            } else {
                "main-thread"
            };
            dom::set_attr("fp", "data-computed-by", by);
            self.perf.worker_ms = elapsed;
            self.stage.recenter();
        }
    }

    /// A reply (or the failure) of map worker `i`.
    pub fn on_map_reply(&mut self, i: usize, r: Response) {
        let t0 = now();
        self.on_map_reply_(i, r);
        self.perf.part("mapReply", now() - t0);
    }
    fn on_map_reply_(&mut self, i: usize, r: Response) {
        let (steps, t) = (self.app.choices.basin_steps, now());
        self.pool.answered(i, &r);
        match r {
            Response::Ready => {
                self.pool.ready(i);
                self.map.on_ready(i, &mut self.pool, t);
                self.returnmap.on_ready(i, &mut self.pool, steps, t);
            }
            Response::Working { .. } => self.pool.heard(i, t),
            Response::Basin { id, result } => {
                self.returnmap.on_basin(i, id, result, t, &mut self.pool);
            }
            Response::Map {
                id,
                answer,
                elapsed_ms,
            } => {
                let reply = MapReply {
                    id,
                    answer,
                    busy_ms: elapsed_ms,
                };
                self.map.on_answer(i, reply, &mut self.pool, t)
            }
            Response::WorkerFailed { reason } => {
                if let Some(l) = self.pool.fail(i, &reason, t) {
                    self.on_lost(l);
                }
            }
            Response::Analysis { .. } | Response::Branch { .. } => {}
        }
    }

    /// One animation frame at time `t` (ms): the workers' deadlines, the
    /// run, then every panel through [`step`] (the one loop: each
    /// updated, each shown one drawn when its redraw key asks), the
    /// readouts, the host's messages, the notices.
    pub fn frame(&mut self, t: f64) {
        let began = now();
        let dt = self
            .last_frame
            .map_or(0.0, |l| ((t - l) / 1000.0).clamp(0.0, 0.1));
        self.last_frame = Some(t);
        self.check_workers();
        self.request_branch();
        let t0 = now();
        self.app.advance(dt * self.app.choices.speed);
        self.perf.part("advance", now() - t0);
        let pal = self.palette();
        let busy = Busy {
            map: self.map.filling(),
            basin: self.returnmap.filling(),
            first: first(
                dom::in_view(self.map.canvas()),
                dom::in_view(self.returnmap.canvas()),
            ),
        };
        let Page {
            app,
            pool,
            stage,
            plots,
            pattern,
            map,
            returnmap,
            branch_panel,
            drawn,
            perf,
            ..
        } = self;
        let panels: [&mut dyn Panel; 6] = [stage, plots, pattern, map, returnmap, branch_panel];
        // Every shown canvas is fitted to its box before anything writes
        // to the DOM this frame (a layout read then is free).
        let shown = panels
            .each_ref()
            .map(|p| Panels::shows(&app.choices, p.name()));
        let fitted: Vec<bool> = panels
            .iter()
            .zip(shown)
            .map(|(p, s)| s && dom::fit_canvas(p.canvas()))
            .collect();
        let mut pattern_drawn = false;
        for (i, panel) in panels.into_iter().enumerate() {
            let mut tick = Tick {
                app,
                pool,
                pal: &pal,
                now: t,
                shown: shown[i],
                busy,
            };
            let drew = step(panel, &mut drawn[i], &mut tick, fitted[i], perf);
            pattern_drawn |= drew && i == 2;
        }
        self.perf.map = self.map.times;
        let done = self.returnmap.times.full_ms.is_some() && self.perf.basin.full_ms.is_none();
        self.perf.basin = self.returnmap.times;
        if done {
            // The frames of the fill, as they were when it completed.
            self.perf.publish();
        }
        if self.app.dirty {
            self.app.dirty = false;
            let t0 = now();
            readouts::update(&mut self.app);
            self.perf.part("readouts", now() - t0);
        }
        sync::sync_playing(&self.app);
        self.host.after_frame(&mut self.app);
        self.show_notices();
        let end = now();
        self.perf.record(t, end - t, end - began);
        if !pattern_drawn {
            self.perf.plain(end - t);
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
                words::ta(
                    "notice-earlier-hidden",
                    Args::new().num("count", Number::int(self.app.notices_dropped as f64)),
                ),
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

    /// Carries out `actions` ([`App::dispatch`], the one way anything
    /// changes), then what follows: asks the worker again if the
    /// parameters changed, recentres the camera after a restart, starts
    /// the frame clock afresh, applies a new view, shows the choices in the
    /// inputs.
    pub fn act(&mut self, actions: impl IntoIterator<Item = Action>) {
        let t0 = now();
        let fx = self.app.dispatch(actions);
        if fx.params {
            self.request_analysis();
        }
        if fx.restarted {
            self.stage.recenter();
        }
        if fx.clock {
            self.resume_clock();
        }
        if fx.view {
            sync::apply_view(&self.app.choices);
        }
        sync::sync(&self.app.choices);
        self.perf.part("choose", now() - t0);
    }

    /// The words on screen changed (`shell::i18n`): the readouts, the
    /// notices, the controls' own words written again; the panels redraw
    /// by their keys. The run, the parameters and the panels stay.
    pub fn words_changed(&mut self) {
        self.app.dirty = true;
        self.shown_notices = None;
        let (_, fresh) = url::parse(self.url_pairs.clone());
        for (old, new) in self.url_notices.iter().zip(&fresh) {
            if let Some(n) = self.app.notices.iter_mut().find(|n| *n == old) {
                n.clone_from(new);
            }
        }
        self.url_notices = fresh;
        self.returnmap.forget_words();
        self.branch_panel.forget_words();
        sync::relabel(&self.app);
    }

    /// Resets the frame clock (after a pause, so the first frame does not jump).
    pub fn resume_clock(&mut self) {
        self.last_frame = None;
    }
}
