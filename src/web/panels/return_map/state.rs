//! The return map panel's state and work: the basin's fill, its image,
//! the apex section's view ([`ReturnMap`]); drawn by `draw.rs`, said by
//! `info.rs`, driven by `panel.rs`.

use crate::panels::panel::Busy;
use crate::shell::dom;
use crate::state::app::App;
use crate::state::choices::Choices;
use crate::state::config::{BASIN_BLOCKS, BASIN_COARSE, BASIN_RUNNING_BLOCKS, COBWEB_POINTS};
use crate::state::protocol::basin as wire;
use crate::state::protocol::Request;
use crate::state::words;
use crate::workers::{budget, Pool};
use bslip::i18n::{Args, Number};
use bslip::model::maps::failure::FailureKind;
use bslip::model::maps::fixed_points::FoundBy;
use bslip::model::maps::gait::Gait;
use bslip::model::plant::params::{ParamSpec, Params};
use bslip::model::studies::basin::{BasinGrid, Outcome};
use bslip::model::studies::scan::{Axis, Guess};
use bslip::plot::basin::outcome_color;
use bslip::schedule::basin::square;
use bslip::schedule::{BasinFill, Filled};
use wasm_bindgen::{Clamped, JsCast};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, ImageData};
use wire::{BasinData, BasinJob};

/// How long the current basin took (ms from its start), once it got there.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BasinTimes {
    /// To the first (coarse) picture.
    pub first_ms: Option<f64>,
    /// To full resolution.
    pub full_ms: Option<f64>,
    /// To the end of the check: every cell computed (it waits while the
    /// α0 × k map fills).
    pub checked_ms: Option<f64>,
    /// How long the fill was held back since it started, while the α0 × k
    /// map went first (counted in the times above).
    pub held_ms: f64,
}

/// What a fill is of: parameters, grid, N, and the attractor's Newton
/// start where the readouts' stable gait was found from one (the search
/// misses it: `studies::basin::attractors_from`), so that the basin has
/// the attractor the readouts show.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct FillOf {
    pub(super) spec: ParamSpec,
    pub(super) grid: BasinGrid,
    pub(super) steps: u32,
    pub(super) start: Option<[f64; 2]>,
}

impl FillOf {
    /// The start as the worker's job carries it.
    fn starts(&self) -> Guess {
        let mut g = Guess::default();
        match (self.start, self.grid.gait) {
            (Some(s), Gait::Walking) => g.walking.push(s),
            (Some(s), Gait::Running) => g.running.push(s[1]),
            (None, _) => {}
        }
        g
    }
}

/// The stable fixed point of `app`'s analysis of the current parameters
/// for `gait`, if the search missed it and Newton found it from a start.
fn found_from_start(app: &App, gait: Gait) -> Option<[f64; 2]> {
    let a = app.analysis.as_ref()?;
    let fp = &a.fixed_points[a.stable_index(gait)?].fixed_point;
    (fp.found_by == FoundBy::NewtonFromGuess).then(|| [fp.dx.unwrap_or(0.0), fp.y])
}

/// The basin's pixels: one per cell, y growing upwards.
pub(super) struct Image {
    pub(super) canvas: HtmlCanvasElement,
    pub(super) ctx: CanvasRenderingContext2d,
    pub(super) cols: usize,
    pub(super) rows: usize,
    pub(super) rgba: Vec<u8>,
    /// The buffer holds pixels the canvas does not yet.
    pub(super) stale: bool,
}

impl Image {
    fn new(cols: usize, rows: usize) -> Option<Image> {
        let canvas: HtmlCanvasElement = dom::document()
            .create_element("canvas")
            .ok()?
            .dyn_into()
            .ok()?;
        canvas.set_width(cols as u32);
        canvas.set_height(rows as u32);
        let ctx = canvas.get_context("2d").ok()??.dyn_into().ok()?;
        Some(Image {
            canvas,
            ctx,
            cols,
            rows,
            rgba: vec![0; cols * rows * 4],
            stale: false,
        })
    }

    /// Paints cell (i, j), computed at a level of `spacing`, over the cells
    /// it stands for.
    fn paint(&mut self, i: usize, j: usize, spacing: usize, o: &Outcome, n: u32) {
        let c = outcome_color(o, n);
        for (jj, ii) in square(i, j, spacing, self.cols, self.rows) {
            let k = ((self.rows - 1 - jj) * self.cols + ii) * 4;
            self.rgba[k..k + 4].copy_from_slice(&[c.0, c.1, c.2, 255]);
        }
        self.stale = true;
    }

    /// Puts the buffer to the canvas if it changed.
    pub(super) fn flush(&mut self) {
        if !self.stale {
            return;
        }
        self.stale = false;
        if let Ok(img) = ImageData::new_with_u8_clamped_array(Clamped(&self.rgba), self.cols as u32)
        {
            let _ = self.ctx.put_image_data(&img, 0.0, 0.0);
        }
    }
}

/// Which outcomes the basin holds so far (for the legend).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Present {
    /// Attractor `i` is bit `i` (the first 16).
    pub targets: u16,
    /// Failure kind `FailureKind::ALL[k]` is bit `k`.
    pub failures: u16,
    /// Some cell wandered for N steps.
    pub wandering: bool,
}

impl Present {
    fn add(&mut self, o: &Outcome) {
        match *o {
            Outcome::Converged { target, .. } => self.targets |= 1 << target.min(15),
            Outcome::Failed { failure, .. } => {
                if let Some(k) = FailureKind::ALL.iter().position(|f| *f == failure) {
                    self.failures |= 1 << k;
                }
            }
            Outcome::Wandering => self.wandering = true,
        }
    }
}

/// The return map panel.
pub struct ReturnMap {
    pub(super) canvas: HtmlCanvasElement,
    pub(super) ctx: CanvasRenderingContext2d,
    pub(super) fill: BasinFill,
    pub(super) fill_of: Option<FillOf>,
    pub(super) image: Option<Image>,
    /// The basin's attractors [Δx, y], numbered as the outcomes' targets.
    pub attractors: Vec<[f64; 2]>,
    /// The running map's graph (y, R(y)).
    pub graph: Vec<(f64, Option<f64>)>,
    /// The hand-out that carries the graph request.
    pub(super) graph_pending: Option<u32>,
    /// Outcomes in the basin so far.
    pub present: Present,
    /// Bumped at every change of the basin.
    pub revision: u64,
    /// Fills started (a test hook: `data-fill`).
    pub(super) fills: u32,
    pub(super) started_ms: f64,
    /// Since when (ms), while the fill is held back.
    pub(super) held_since: Option<f64>,
    /// How long the current basin took.
    pub times: BasinTimes,
    /// The cell under the pointer or the keyboard cursor (Δx index, y index).
    pub cursor: Option<(usize, usize)>,
    /// The basin's level (spacing, complete, checked) the info lines
    /// below the plot were last written for.
    pub(super) info_level: Option<(usize, bool, bool)>,
    /// The map's workers can take basin work.
    pub(super) workers: usize,
    /// Why there is no basin (no workers, invalid parameters), if so.
    pub problem: Option<String>,
    /// The panel is shown: while it is not, no batch is posted (a fill in
    /// progress pauses, the batches in flight finishing).
    pub(super) shown: bool,
    /// What the legend shows.
    pub(super) legend_key: Option<(Present, u32, usize, usize)>,
    /// What the list of fixed points shows.
    pub(super) points_key: Option<(ParamSpec, Gait, usize, bool)>,
}

/// The whole region where apex states of `gait` exist at `p`:
/// [Δx from, Δx to, y from, y to] (`BasinGrid::default_for`).
pub fn whole_section(p: &Params, gait: Gait) -> [f64; 4] {
    let g = BasinGrid::default_for(p, gait, 2);
    [g.dx.from, g.dx.to, g.y.from, g.y.to]
}

/// The view chosen, or the whole section.
pub fn view(c: &Choices, p: &Params) -> [f64; 4] {
    c.section.unwrap_or_else(|| whole_section(p, c.gait))
}

/// The basin grid of the view `v` for `gait`: `BASIN_BLOCKS` blocks of
/// `BASIN_COARSE` cells (running: y only).
pub fn grid_of(gait: Gait, v: [f64; 4]) -> Option<BasinGrid> {
    let axis = |from: f64, to: f64, blocks: usize| {
        let n = blocks * BASIN_COARSE;
        Axis {
            from,
            to,
            step: (to - from) / n as f64,
        }
    };
    let (dx, y) = match gait {
        Gait::Walking => (
            axis(v[0], v[1], BASIN_BLOCKS.0),
            axis(v[2], v[3], BASIN_BLOCKS.1),
        ),
        Gait::Running => (Axis::single(0.0), axis(v[2], v[3], BASIN_RUNNING_BLOCKS)),
    };
    BasinGrid::new(gait, dx, y).ok()
}

impl ReturnMap {
    /// The words changed: the legend and the fixed points' lines are
    /// written again.
    pub fn forget_words(&mut self) {
        self.legend_key = None;
        self.points_key = None;
    }

    /// The panel on `#returnmap`, for the map's `workers` workers.
    pub fn attach(workers: usize) -> ReturnMap {
        let canvas: HtmlCanvasElement = dom::by_id("returnmap");
        let ctx = dom::context_2d(&canvas);
        ReturnMap {
            canvas,
            ctx,
            fill: BasinFill::new(workers),
            fill_of: None,
            image: None,
            attractors: Vec::new(),
            graph: Vec::new(),
            graph_pending: None,
            present: Present::default(),
            revision: 0,
            fills: 0,
            started_ms: 0.0,
            held_since: None,
            times: BasinTimes::default(),
            cursor: None,
            info_level: None,
            workers,
            problem: None,
            shown: false,
            legend_key: None,
            points_key: None,
        }
    }

    /// The canvas (for the PNG export).
    pub fn canvas(&self) -> &HtmlCanvasElement {
        &self.canvas
    }

    /// The current fill's grid.
    pub fn grid(&self) -> Option<&BasinGrid> {
        self.fill.grid()
    }

    /// Whether the map's workers are filling the basin (shown, started,
    /// not complete, and a worker alive).
    pub fn filling(&self) -> bool {
        self.shown
            && self.fill.alive() > 0
            && self.fill.grid().is_some()
            && !self.fill.is_complete()
    }

    /// Fills started so far.
    pub fn fills(&self) -> u64 {
        self.fills as u64
    }

    /// The fill.
    pub fn fill(&self) -> &BasinFill {
        &self.fill
    }

    /// Worker `i` has loaded.
    pub fn on_ready(&mut self, i: usize, pool: &mut Pool, steps: u32, now: f64) {
        self.fill.ready(i);
        self.post(pool, steps, now);
    }

    /// Worker `i` failed, and was `replaced` by a new one or not: its batch
    /// goes to another worker, unless every worker it went to failed on
    /// it (the fill stops and says so).
    pub fn on_failed(&mut self, i: usize, replaced: bool, pool: &mut Pool, steps: u32, now: f64) {
        if self.fill.fail(i) {
            self.graph_pending = None;
        }
        if replaced {
            self.fill.replace(i);
        }
        if self.fill.alive() == 0 {
            self.problem = Some(words::t("returnmap-needs-workers"));
        } else if let Some(cells) = self.fill.abandoned() {
            self.problem = Some(words::ta(
                "returnmap-stopped",
                Args::new().num("cells", Number::int(cells.len() as f64)),
            ));
        }
        self.revision += 1;
        self.post(pool, steps, now);
    }

    /// Starts (or restarts) the basin for the choices in `app` if they
    /// changed and the panel is `shown`; posts work. While not `shown` it
    /// posts nothing: a fill pauses, and goes on when the panel is shown
    /// again. The domain map shares the workers (`busy`): while it fills
    /// and goes first ([`Busy::basin_held`]) the whole fill waits, and the
    /// check (every cell the refinement left) waits while it fills at all;
    /// each goes on once the map is done. (The map, in turn, holds its
    /// lines while the basin fills and goes first: [`ReturnMap::filling`].)
    pub fn update(&mut self, app: &App, shown: bool, now: f64, pool: &mut Pool, busy: Busy) {
        let map_filling = busy.map;
        let c = &app.choices;
        let key = app.params.and_then(|p| {
            Some(FillOf {
                spec: p.spec(),
                grid: grid_of(c.gait, view(c, &p))?,
                steps: c.basin_steps,
                start: found_from_start(app, c.gait),
            })
        });
        let resumed = shown && !self.shown;
        self.shown = shown;
        if shown && key != self.fill_of {
            self.fill_of = key;
            self.restart(now);
            self.post(pool, c.basin_steps, now);
        } else if resumed {
            self.post(pool, c.basin_steps, now);
        }
        let held = busy.basin_held();
        let released = self.fill.held() && !held;
        match (self.fill.held(), held) {
            (false, true) => self.held_since = Some(now),
            (true, false) => {
                if let Some(since) = self.held_since.take() {
                    self.times.held_ms += now - since.max(self.started_ms);
                }
            }
            _ => {}
        }
        self.fill.set_held(held);
        self.fill.set_check_held(map_filling);
        if shown && (released || (self.fill.is_checking() && !map_filling)) {
            self.post(pool, c.basin_steps, now);
        }
    }

    fn restart(&mut self, now: f64) {
        self.attractors.clear();
        self.graph.clear();
        self.graph_pending = None;
        self.present = Present::default();
        self.times = BasinTimes::default();
        self.started_ms = now;
        self.revision += 1;
        self.fills += 1;
        self.image = None;
        self.problem = None;
        match self.fill_of {
            Some(k) => {
                self.fill.start(k.grid, BASIN_COARSE);
                self.image = Image::new(k.grid.dx.len(), k.grid.y.len());
                if self.workers == 0 {
                    self.problem = Some(words::ta(
                        "returnmap-no-basin-reason",
                        Args::new().str("reason", words::t("map-no-workers")),
                    ));
                } else if self.fill.alive() == 0 {
                    self.problem = Some(words::t("returnmap-needs-workers"));
                }
            }
            None => {
                self.fill.stop();
                self.problem = Some(words::ta(
                    "returnmap-no-basin-reason",
                    Args::new().str("reason", words::t("readout-invalid-params")),
                ));
            }
        }
    }

    /// Posts the batches the fill hands out now.
    fn post(&mut self, pool: &mut Pool, steps: u32, now: f64) {
        let Some(key) = self.fill_of.filter(|_| self.shown) else {
            return;
        };
        for r in self.fill.requests() {
            let graph = if key.grid.gait == Gait::Running
                && self.graph.is_empty()
                && self.graph_pending.is_none()
            {
                self.graph_pending = Some(r.id);
                COBWEB_POINTS
            } else {
                0
            };
            let job = BasinJob {
                grid: key.grid,
                steps,
                radius: bslip::model::studies::basin::BasinSettings::default().radius,
                graph,
                starts: key.starts(),
                cells: r.cells,
            };
            let budget = budget::basin_cells(job.cells.len(), steps);
            let req = Request::Basin {
                id: r.id,
                spec: key.spec,
                job: job.pack(),
            };
            pool.post(r.worker, &req, now, budget);
        }
    }

    /// Worker `i` answered hand-out `id`.
    pub fn on_basin(
        &mut self,
        i: usize,
        id: u32,
        result: Result<Vec<f64>, String>,
        now: f64,
        pool: &mut Pool,
    ) {
        let steps = self.fill_of.map_or(30, |k| k.steps);
        if self.graph_pending == Some(id) {
            self.graph_pending = None;
        }
        match result {
            Err(msg) => {
                // The worker refused the parameters: say so, stop asking.
                if self.fill.on_refused(i, id) {
                    self.problem = Some(words::ta(
                        "returnmap-no-basin-reason",
                        Args::new().str("reason", msg.as_str()),
                    ));
                    self.revision += 1;
                }
            }
            Ok(numbers) => {
                // A reply that is none frees the worker; its batch is asked again.
                let data = BasinData::unpack(&numbers).unwrap_or(BasinData {
                    outcomes: Vec::new(),
                    attractors: Vec::new(),
                    graph: Vec::new(),
                    elapsed_ms: 0.0,
                });
                let outcomes = &data.outcomes;
                if !data.graph.is_empty() && self.graph.is_empty() {
                    self.graph = data.graph.clone();
                }
                if let Some(Filled { cells, spacing }) = self.fill.on_batch(i, id, outcomes) {
                    self.attractors = data.attractors.clone();
                    if let Some(img) = self.image.as_mut() {
                        for (c, o) in cells.iter().zip(outcomes) {
                            img.paint(c.0 as usize, c.1 as usize, spacing, o, steps);
                            self.present.add(o);
                        }
                    }
                    self.revision += 1;
                    if self.times.first_ms.is_none() && self.fill.has_first_picture() {
                        self.times.first_ms = Some(now - self.started_ms);
                    }
                    if self.times.full_ms.is_none() && self.fill.is_complete() {
                        self.times.full_ms = Some(now - self.started_ms);
                    }
                    if self.times.checked_ms.is_none() && self.fill.is_checked() {
                        self.times.checked_ms = Some(now - self.started_ms);
                    }
                }
            }
        }
        self.post(pool, steps, now);
    }
}
