//! The map panel itself: its state, the offscreen picture and the panel interface (see the module's documentation).

use crate::panels::panel::{Panel, Tick, View};
use crate::shell::dom;
use crate::state::choices::Choices;
use crate::state::config::MAP_SLICE;
use crate::state::protocol::Request;
use crate::state::quantity::STIFFNESS;
use crate::state::redraw::{Key, Print};
use crate::state::words;
use crate::workers::{budget, Pool};
use bslip::i18n::{Args, Number};
use bslip::model::studies::continuation::Curve;
use bslip::model::studies::scan::{CellClass, ScanGrid};
use bslip::plot::class_color;
use bslip::plot::classes::SHARED_PEAKS;
use bslip::schedule::{CurveFill, DomainCell, MapAnswer};
use wasm_bindgen::{Clamped, JsCast};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, ImageData};

/// While the map fills, new results are drawn at most this often (ms):
/// each redraw takes main-thread time from the cores the workers use.
pub(super) const REDRAW_MS: f64 = 100.0;

/// A point of the map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DomainPoint {
    /// α0 (deg).
    pub alpha_deg: f64,
    /// k (N/m).
    pub stiffness: f64,
}

impl DomainPoint {
    /// The parameters chosen.
    pub fn of(c: &Choices) -> DomainPoint {
        DomainPoint {
            alpha_deg: c.alpha_deg,
            stiffness: c.stiffness,
        }
    }
}

/// A worker's answer to the map's work.
pub struct MapReply {
    /// The request's id.
    pub id: u32,
    /// The results.
    pub answer: MapAnswer,
    /// The worker's time computing them (ms).
    pub busy_ms: f64,
}

/// How long the current scan took (ms), once it got there.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DomainTimes {
    /// To the complete coarse picture.
    pub coarse_ms: Option<f64>,
    /// To the complete map (regions and curves).
    pub full_ms: Option<f64>,
    /// To the curves (traced and merged).
    pub curves_ms: Option<f64>,
    /// Fine cells computed so far (the rest is filled).
    pub cells: usize,
    /// The workers' time computing the cells so far, summed over the
    /// workers (ms): against `full_ms` × workers, what the posting and the
    /// replies cost.
    pub busy_ms: f64,
    /// When the last worker became ready, since the scan started (ms).
    pub ready_ms: Option<f64>,
    /// When the first worker became ready, since the scan started (ms;
    /// `None` if every worker was ready before): `full_ms` minus this is
    /// the fill once work can go out, which the pool's size can speed up.
    pub first_ready_ms: Option<f64>,
    /// How long the scan's lines were held back since it started, while
    /// the return map's basin filled or the panel was hidden (ms):
    /// `full_ms` minus this is the map's own fill time.
    pub held_ms: f64,
}

/// An offscreen canvas with one pixel per cell of a grid, k growing upwards.
pub(super) struct Image {
    pub(super) canvas: HtmlCanvasElement,
    pub(super) ctx: CanvasRenderingContext2d,
    pub(super) columns: usize,
    pub(super) rows: usize,
}

impl Image {
    pub(super) fn new(grid: &ScanGrid) -> Option<Image> {
        let canvas: HtmlCanvasElement = dom::document()
            .create_element("canvas")
            .ok()?
            .dyn_into()
            .ok()?;
        canvas.set_width(grid.alpha().len() as u32);
        canvas.set_height(grid.k().len() as u32);
        let ctx = canvas.get_context("2d").ok()??.dyn_into().ok()?;
        Some(Image {
            canvas,
            ctx,
            columns: grid.alpha().len(),
            rows: grid.k().len(),
        })
    }

    /// Paints the picture (cell `k · columns + α0`; `none` cells and those
    /// not known yet transparent).
    pub(super) fn paint(&self, classes: &[Option<CellClass>]) {
        let mut px = vec![0u8; classes.len() * 4];
        for (i, class) in classes.iter().enumerate() {
            if let Some(c) = class.filter(|c| *c != CellClass::None) {
                let col = class_color(&c);
                let row = self.rows - 1 - i / self.columns;
                let at = (row * self.columns + i % self.columns) * 4;
                px[at..at + 4].copy_from_slice(&[col.0, col.1, col.2, 255]);
            }
        }
        if let Ok(img) = ImageData::new_with_u8_clamped_array(Clamped(&px), self.columns as u32) {
            let _ = self.ctx.put_image_data(&img, 0.0, 0.0);
        }
    }
}

/// The map panel.
pub struct DomainsPanel {
    pub(super) canvas: HtmlCanvasElement,
    pub(super) ctx: CanvasRenderingContext2d,
    pub(super) scan: CurveFill,
    /// The scan stopped at a batch that every worker it went to failed on
    /// (told once).
    pub stopped: bool,
    /// The picture of the current scan.
    pub(super) image: Option<Image>,
    /// The picture changed since it was painted.
    pub(super) repaint: bool,
    pub(super) started_ms: f64,
    /// How long the current scan took.
    pub times: DomainTimes,
    /// Bumped when the scan starts or loses a worker (drawn at once).
    pub(super) revision: u64,
    /// Bumped when results arrive (drawn at most every [`REDRAW_MS`]).
    pub(super) results: u64,
    /// The cell under the pointer or the keyboard cursor.
    pub cursor: Option<DomainPoint>,
    /// New lines are held back (the return map's basin goes first).
    pub(super) held: bool,
    /// The panel is not shown: no scan starts, and new lines of one in
    /// progress are held back (an embed that shows no map computes none).
    pub(super) hidden: bool,
    /// Since when (ms), while held or hidden.
    pub(super) held_since: Option<f64>,
}

impl DomainsPanel {
    /// The map on `#map`, computed by a pool of `workers` workers (the
    /// page's [`Pool`], shared with the basin).
    pub fn attach(workers: usize) -> DomainsPanel {
        let canvas: HtmlCanvasElement = dom::by_id("map");
        let ctx = dom::context_2d(&canvas);
        DomainsPanel {
            canvas,
            ctx,
            scan: CurveFill::new(MAP_SLICE, workers),
            stopped: false,
            image: None,
            repaint: false,
            started_ms: 0.0,
            times: DomainTimes::default(),
            revision: 0,
            results: 0,
            cursor: None,
            held: false,
            hidden: false,
            held_since: None,
        }
    }

    /// Whether the workers are computing the current slice (shown, started,
    /// not complete, and a worker alive).
    pub fn filling(&self) -> bool {
        !self.hidden
            && self.scan.alive() > 0
            && self.scan.abandoned().is_none()
            && self.scan.grid().is_some()
            && !self.scan.is_complete()
    }

    /// Holds back new lines while `held` (lines in flight finish); posts
    /// again when released.
    pub fn hold(&mut self, held: bool, pool: &mut Pool, now: f64) {
        self.held = held;
        self.held_changed(pool, now);
    }

    /// Whether the panel is shown: while it is not, no scan starts
    /// ([`DomainsPanel::scan`] is not called) and one in progress pauses, lines
    /// in flight finishing; it goes on when shown again.
    pub fn show(&mut self, shown: bool, pool: &mut Pool, now: f64) {
        if self.hidden != shown {
            return;
        }
        self.hidden = !shown;
        self.held_changed(pool, now);
    }

    /// Counts the time new lines were held back, and posts once they are not.
    fn held_changed(&mut self, pool: &mut Pool, now: f64) {
        if self.held || self.hidden {
            self.held_since.get_or_insert(now);
        } else {
            if let Some(since) = self.held_since.take() {
                if self.times.full_ms.is_none() {
                    self.times.held_ms += now - since.max(self.started_ms);
                }
            }
            self.post(pool, now);
        }
    }

    /// Starts (or restarts) the scan of the slice at `energy`, unless it is
    /// the current one; results of a scan in progress become stale.
    pub fn scan(&mut self, energy: f64, pool: &mut Pool, now: f64) {
        if self.scan.energy() == Some(energy) {
            return;
        }
        self.started_ms = now;
        self.times = DomainTimes::default();
        self.image = None;
        self.stopped = false;
        if self.scan.start(energy).is_ok() {
            self.image = self.scan.grid().and_then(Image::new);
        }
        self.revision += 1;
        self.post(pool, now);
    }

    /// Posts the cells the scan hands out now.
    fn post(&mut self, pool: &mut Pool, now: f64) {
        if self.held || self.hidden {
            return;
        }
        for r in self.scan.requests() {
            let budget = budget::map_cells(r.work.len());
            let req = Request::Map {
                id: r.id,
                grid: r.grid,
                work: r.work,
            };
            pool.post(r.worker, &req, now, budget);
        }
    }

    /// Worker `i` has loaded: give it work.
    pub fn on_ready(&mut self, i: usize, pool: &mut Pool, now: f64) {
        self.times.ready_ms = Some(now - self.started_ms);
        self.times
            .first_ready_ms
            .get_or_insert(now - self.started_ms);
        self.scan.ready(i);
        self.post(pool, now);
    }

    /// Worker `i` failed, and was `replaced` by a new one or not: its cells
    /// go to another worker. What became of the map, in words (None if the
    /// worker had failed already); a batch that every worker it went to
    /// failed on stops the scan, and the sentence says which cells.
    pub fn on_failed(
        &mut self,
        i: usize,
        replaced: bool,
        pool: &mut Pool,
        now: f64,
    ) -> Option<String> {
        if !self.scan.fail(i) {
            return None;
        }
        if replaced {
            self.scan.replace(i);
        }
        self.revision += 1;
        self.post(pool, now);
        if let Some((_, items, (alpha, k))) = self.scan.abandoned() {
            if !self.stopped {
                self.stopped = true;
                return Some(words::ta(
                    "map-outcome-stopped",
                    Args::new()
                        .num("cells", Number::int(items as f64))
                        .num("alpha", Number::fixed(alpha, 2))
                        .num("k", Number::fixed(STIFFNESS.shown(k), 2)),
                ));
            }
        }
        let left = self.scan.alive();
        Some(match (replaced, left) {
            (true, _) => words::t("map-outcome-replaced"),
            (false, 0) => words::t("map-outcome-none-left"),
            (false, _) => words::ta(
                "map-outcome-going-on",
                Args::new().num("workers", Number::int(left as f64)),
            ),
        })
    }

    /// Worker `i` answered request `id`, having computed for `busy_ms`.
    pub fn on_answer(&mut self, i: usize, reply: MapReply, pool: &mut Pool, now: f64) {
        let MapReply {
            id,
            answer,
            busy_ms,
        } = reply;
        if self.scan.on_answer(i, id, answer) {
            self.times.busy_ms += busy_ms;
            self.repaint = true;
            if self.times.coarse_ms.is_none() && self.scan.coarse_done() {
                self.times.coarse_ms = Some(now - self.started_ms);
            }
            if self.times.curves_ms.is_none() && !self.scan.curves().is_empty() {
                self.times.curves_ms = Some(now - self.started_ms);
            }
            if self.times.full_ms.is_none() && self.scan.is_complete() {
                self.times.full_ms = Some(now - self.started_ms);
                publish_curves(self.scan.energy(), self.scan.curves());
            }
            self.times.cells = self.scan.computed();
            self.results += 1;
        }
        self.post(pool, now);
    }

    /// A sentence about the cell at `at`.
    pub fn describe(&self, at: DomainPoint) -> String {
        let class = |c: &CellClass| words::tr(&bslip::words::cell_class(c, false, SHARED_PEAKS));
        let what = match self.scan.cell_at(at.alpha_deg, at.stiffness) {
            None => words::t("map-cell-not-computed"),
            Some(DomainCell::Filled(c)) => {
                words::ta("map-cell-filled", Args::new().str("class", class(&c)))
            }
            Some(DomainCell::Computed(c)) => {
                let shown = match (c.max_abs_eigenvalue, c.speed) {
                    (Some(_), Some(_)) => "both",
                    (Some(_), None) => "lambda",
                    (None, Some(_)) => "speed",
                    (None, None) => "none",
                };
                words::ta(
                    "map-cell-computed",
                    Args::new()
                        .str("shown", shown)
                        .str("class", class(&c.class))
                        .num(
                            "lambda",
                            Number::fixed(c.max_abs_eigenvalue.unwrap_or(0.0), 3),
                        )
                        .num("speed", Number::fixed(c.speed.unwrap_or(0.0), 2)),
                )
            }
        };
        let cell = words::ta(
            "map-cell",
            Args::new()
                .num("alpha", Number::fixed(at.alpha_deg, 2))
                .num("k", Number::fixed(STIFFNESS.shown(at.stiffness), 2))
                .str("what", what),
        );
        match self.curve_at(at) {
            Some(c) => words::ta(
                "map-cell-on-curve",
                Args::new()
                    .str("cell", cell)
                    .str("curve", curve_name(c, false)),
            ),
            None => cell,
        }
    }

    /// The curve through the cell at `at` (within one cell's diagonal).
    pub fn curve_at(&self, at: DomainPoint) -> Option<&Curve> {
        let a = &self.scan.axes().alpha;
        let k = &self.scan.axes().k;
        let within = a.step.hypot(k.step / 1000.0) * 0.75;
        self.scan.curve_near(at.alpha_deg, at.stiffness, within)
    }
}

/// `window.bslipMapCurves`: the complete map's Es and curves, each its kind
/// (`ChangeKind::code`) and its points as α0 (deg), k (N/m) pairs, for the
/// tests that compare them with `bslip boundaries`.
pub(super) fn publish_curves(energy: Option<f64>, curves: &[Curve]) {
    use wasm_bindgen::JsValue;
    let set = |o: &js_sys::Object, k: &str, v: &JsValue| {
        let _ = js_sys::Reflect::set(o, &JsValue::from_str(k), v);
    };
    let list = js_sys::Array::new();
    for c in curves {
        let o = js_sys::Object::new();
        set(&o, "kind", &JsValue::from_str(c.kind.code()));
        set(&o, "symmetric", &JsValue::from_bool(c.symmetric));
        let xy: Vec<f64> = c.points.iter().flat_map(|p| [p.alpha_deg, p.k]).collect();
        set(
            &o,
            "points",
            &js_sys::Float64Array::from(xy.as_slice()).into(),
        );
        list.push(&o);
    }
    let o = js_sys::Object::new();
    set(&o, "energy", &JsValue::from_f64(energy.unwrap_or(f64::NAN)));
    set(&o, "curves", &list);
    set(&dom::window(), "bslipMapCurves", &o);
}

/// A curve's name in words (`short`: the legend's).
pub fn curve_name(c: &Curve, short: bool) -> String {
    let kind = c.kind.code();
    let args = Args::new().str("kind", kind);
    words::ta(
        if short {
            "map-curve-short"
        } else {
            "map-curve"
        },
        args,
    )
}

impl Panel for DomainsPanel {
    fn name(&self) -> &'static str {
        "map"
    }

    fn canvas(&self) -> &HtmlCanvasElement {
        &self.canvas
    }

    /// Computed only while shown (the embed view shows none): hidden, a
    /// scan pauses; shown, the scan of the current Es goes on or starts.
    /// New lines wait while the basin fills and goes first ([`Busy::map_held`]).
    ///
    /// [`Busy::map_held`]: crate::panels::panel::Busy::map_held
    fn update(&mut self, tick: &mut Tick<'_>) {
        self.show(tick.shown, tick.pool, tick.now);
        if tick.shown {
            self.scan(tick.app.choices.energy, tick.pool, tick.now);
        }
        let held = tick.busy.map_held();
        if self.held != held {
            self.hold(held, tick.pool, tick.now);
        }
    }

    /// The crosshair, the cursor, the scan and its completion at once;
    /// new cells at most every `REDRAW_MS`.
    fn key(&self, view: &View<'_>) -> Key {
        let c = &view.app.choices;
        let cursor = self
            .cursor
            .map_or([f64::NAN; 2], |m| [m.alpha_deg, m.stiffness]);
        let now = Print::default()
            .fs(&[c.alpha_deg, c.stiffness])
            .fs(&cursor)
            .u(self.revision)
            .opt(self.scan.energy())
            .b(self.scan.is_complete())
            .u(self.scan.curves().len() as u64)
            .b(self.stopped);
        Key::with_soon(now, Print::default().u(self.results), REDRAW_MS)
    }

    fn draw(&mut self, view: &View<'_>) -> Result<(), String> {
        self.draw_map(DomainPoint::of(&view.app.choices), view.pal);
        Ok(())
    }
}
