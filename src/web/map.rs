//! The parameter map: the α0 × k slice at the current Es, coloured by the
//! class of each cell (the paper's figure 4b), computed by two Web Workers,
//! coarse to fine. Hover shows a cell, a click (or Enter) moves the sliders
//! there, the current parameters show as a crosshair.
//!
//! Each cell is drawn as one pixel of an offscreen canvas (coarse and fine
//! grids apart), scaled up onto the visible one, so a redraw is two image
//! copies and the axes whatever the number of cells.

use super::client;
use super::dom;
use super::protocol::{self, Request, Response};
use super::theme::Palette;
use crate::model::maps::gait::GaitChoice;
use crate::model::studies::scan::{
    line_hints, line_phases, Axis, Cell, CellClass, Guess, ScanGrid,
};
use crate::plot::{class_color, class_label};
use wasm_bindgen::prelude::*;
use wasm_bindgen::{Clamped, JsCast};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, ImageData, Worker};

/// α0 range of the map (deg) and its fine step: the slice.
pub const ALPHA: (f64, f64, f64) = (60.0, 80.0, 0.25);
/// k range (N/m) and fine step.
pub const K: (f64, f64, f64) = (5_000.0, 30_000.0, 250.0);
/// Coarse steps, for the first picture (11 × 11 cells).
pub const COARSE: (f64, f64) = (2.0, 2_500.0);
/// Number of scan workers.
pub const WORKERS: usize = 2;

/// One resolution of the map.
struct Layer {
    grid: ScanGrid,
    lines: Vec<Option<Vec<Cell>>>,
    image: HtmlCanvasElement,
    ctx: CanvasRenderingContext2d,
    done: usize,
}

impl Layer {
    fn new(grid: ScanGrid) -> Option<Layer> {
        let image: HtmlCanvasElement = dom::document()
            .create_element("canvas")
            .ok()?
            .dyn_into()
            .ok()?;
        image.set_width(grid.alpha().len() as u32);
        image.set_height(grid.k().len() as u32);
        let ctx = image.get_context("2d").ok()??.dyn_into().ok()?;
        Some(Layer {
            lines: vec![None; grid.lines()],
            grid,
            image,
            ctx,
            done: 0,
        })
    }

    fn complete(&self) -> bool {
        self.done == self.lines.len()
    }

    /// Paints line `line` (fixed k) as one row of pixels, k growing upwards.
    fn paint(&mut self, line: usize, cells: &[Cell]) {
        let mut px = Vec::with_capacity(cells.len() * 4);
        for c in cells {
            let col = class_color(&c.class);
            let alpha = if c.class == CellClass::None { 0 } else { 255 };
            px.extend_from_slice(&[col.0, col.1, col.2, alpha]);
        }
        if let Ok(img) = ImageData::new_with_u8_clamped_array(Clamped(&px), cells.len() as u32) {
            let row = self.grid.k().len() - 1 - line;
            let _ = self.ctx.put_image_data(&img, 0.0, row as f64);
        }
    }

    fn cell_at(&self, alpha: f64, k: f64) -> Option<&Cell> {
        let a = self.grid.alpha();
        let kk = self.grid.k();
        let ia = ((alpha - a.from) / a.step).round();
        let ik = ((k - kk.from) / kk.step).round();
        if ia < 0.0 || ik < 0.0 || ia as usize >= a.len() || ik as usize >= kk.len() {
            return None;
        }
        self.lines.get(ik as usize)?.as_ref()?.get(ia as usize)
    }
}

/// A scan worker and the line it is computing: (scan id, coarse?, line).
struct ScanWorker {
    worker: Worker,
    ready: bool,
    failed: bool,
    busy: Option<(u32, bool, usize)>,
}

/// The map panel.
pub struct MapPanel {
    canvas: HtmlCanvasElement,
    ctx: CanvasRenderingContext2d,
    workers: Vec<ScanWorker>,
    scan_id: u32,
    energy: f64,
    coarse: Option<Layer>,
    fine: Option<Layer>,
    /// Lines still to send: (coarse?, line).
    queue: Vec<(bool, usize)>,
    started_ms: f64,
    /// Time to the complete coarse picture and to full resolution (ms).
    pub coarse_ms: Option<f64>,
    /// Time to full resolution (ms).
    pub full_ms: Option<f64>,
    /// The map must be redrawn.
    pub dirty: bool,
    /// The cell under the pointer or the keyboard cursor: (α0, k).
    pub cursor: Option<(f64, f64)>,
    /// Fine lines computed per worker reply (for tests).
    pub lines_done: usize,
}

fn axis(from: f64, to: f64, step: f64) -> Axis {
    Axis { from, to, step }
}

impl MapPanel {
    /// The map on `#map`, with its workers (none if they cannot start:
    /// then the map stays empty and says why). Their replies, and their
    /// failures as [`Response::WorkerFailed`], go to `on_reply` with the
    /// worker's index.
    pub fn attach<F: Fn(usize, Response) + Clone + 'static>(on_reply: F) -> MapPanel {
        let canvas: HtmlCanvasElement = dom::by_id("map");
        let ctx = dom::context_2d(&canvas);
        let mut workers = Vec::new();
        for index in 0..WORKERS {
            let f = on_reply.clone();
            let role = format!("map-{}", index + 1);
            let Some(w) = client::spawn_worker(&role, move |r| f(index, r)) else {
                break;
            };
            workers.push(ScanWorker {
                worker: w,
                ready: false,
                failed: false,
                busy: None,
            });
        }
        MapPanel {
            canvas,
            ctx,
            workers,
            scan_id: 0,
            energy: f64::NAN,
            coarse: None,
            fine: None,
            queue: Vec::new(),
            started_ms: 0.0,
            coarse_ms: None,
            full_ms: None,
            dirty: true,
            cursor: None,
            lines_done: 0,
        }
    }

    /// True when some worker can compute.
    pub fn has_workers(&self) -> bool {
        self.workers.iter().any(|w| !w.failed)
    }

    /// Starts (or restarts) the scan of the slice at `energy`, dropping any
    /// scan in progress (late replies of the old scan are ignored).
    pub fn scan(&mut self, energy: f64, now: f64) {
        if energy == self.energy {
            return;
        }
        self.energy = energy;
        self.scan_id = self.scan_id.wrapping_add(1);
        self.started_ms = now;
        self.coarse_ms = None;
        self.full_ms = None;
        self.lines_done = 0;
        let e = axis(energy, energy, 1.0);
        let coarse = ScanGrid::new(
            axis(ALPHA.0, ALPHA.1, COARSE.0),
            axis(K.0, K.1, COARSE.1),
            e,
        )
        .ok();
        let fine = ScanGrid::new(axis(ALPHA.0, ALPHA.1, ALPHA.2), axis(K.0, K.1, K.2), e).ok();
        self.coarse = coarse.and_then(Layer::new);
        self.fine = fine.and_then(Layer::new);
        self.queue.clear();
        if let Some(c) = &self.coarse {
            for phase in line_phases(&c.grid) {
                self.queue.extend(phase.into_iter().map(|l| (true, l)));
            }
        }
        if let Some(f) = &self.fine {
            for phase in line_phases(&f.grid) {
                self.queue.extend(phase.into_iter().map(|l| (false, l)));
            }
        }
        self.queue.reverse(); // pop() from the end
        self.dirty = true;
        for i in 0..self.workers.len() {
            if self.workers[i].ready && self.workers[i].busy.is_none() {
                self.dispatch(i);
            }
        }
    }

    fn hints(&self, coarse: bool, line: usize) -> Vec<Guess> {
        let layer = if coarse { &self.coarse } else { &self.fine };
        let Some(layer) = layer else {
            return Vec::new();
        };
        let mut hints = line_hints(&layer.grid, line, &layer.lines);
        // Fine lines also start from the nearest coarse cell's fixed point.
        if let (false, Some(c)) = (coarse, &self.coarse) {
            let k = layer.grid.k().value(line);
            for (i, h) in hints.iter_mut().enumerate() {
                let a = layer.grid.alpha().value(i);
                let (sa, sk) = (COARSE.0, COARSE.1);
                let near = ((a / sa).round() * sa, ((k - K.0) / sk).round() * sk + K.0);
                if let Some(cell) = c.cell_at(near.0, near.1) {
                    h.add(cell);
                }
            }
        }
        hints
    }

    fn dispatch(&mut self, i: usize) {
        let Some((coarse, line)) = self.queue.pop() else {
            self.workers[i].busy = None;
            return;
        };
        let layer = if coarse { &self.coarse } else { &self.fine };
        let Some(grid) = layer.as_ref().map(|l| l.grid) else {
            return;
        };
        let req = Request::ScanLine {
            id: self.scan_id,
            grid,
            line,
            hints: self.hints(coarse, line),
            gait: GaitChoice::Both,
        };
        let _ = self.workers[i]
            .worker
            .post_message(&JsValue::from_str(&protocol::encode(&req)));
        self.workers[i].busy = Some((self.scan_id, coarse, line));
    }

    /// Worker `i` has loaded: give it work.
    pub fn on_ready(&mut self, i: usize) {
        if let Some(w) = self.workers.get_mut(i).filter(|w| !w.failed) {
            w.ready = true;
            if w.busy.is_none() {
                self.dispatch(i);
            }
        }
    }

    /// Worker `i` failed: it is stopped, its line goes to another worker,
    /// and the returned sentence says so (None if it had failed already).
    pub fn on_failed(&mut self, i: usize, reason: &str) -> Option<String> {
        let w = self.workers.get_mut(i).filter(|w| !w.failed)?;
        w.worker.terminate();
        w.failed = true;
        w.ready = false;
        if let Some((id, coarse, line)) = w.busy.take() {
            if id == self.scan_id {
                self.queue.push((coarse, line));
            }
        }
        self.dirty = true;
        let left = self.workers.iter().filter(|w| !w.failed).count();
        // An idle worker takes the returned line.
        if let Some(j) = (0..self.workers.len())
            .find(|&j| self.workers[j].ready && self.workers[j].busy.is_none())
        {
            self.dispatch(j);
        }
        Some(if left == 0 {
            format!(
                "map worker {} failed ({reason}): the map cannot be computed",
                i + 1
            )
        } else {
            format!(
                "map worker {} failed ({reason}): the map goes on with {left} worker{}",
                i + 1,
                if left == 1 { "" } else { "s" }
            )
        })
    }

    /// Worker `i` replied with the cells of `line` of scan `id`.
    pub fn on_line(&mut self, i: usize, id: u32, line: usize, cells: Vec<Cell>, now: f64) {
        let Some(busy) = self
            .workers
            .get(i)
            .filter(|w| !w.failed)
            .and_then(|w| w.busy)
        else {
            return;
        };
        let (_, coarse, _) = busy;
        if id == self.scan_id && busy == (id, coarse, line) {
            let layer = if coarse {
                self.coarse.as_mut()
            } else {
                self.fine.as_mut()
            };
            if let Some(layer) = layer {
                if layer.lines[line].is_none() {
                    layer.paint(line, &cells);
                    layer.lines[line] = Some(cells);
                    layer.done += 1;
                }
            }
            if !coarse {
                self.lines_done += 1;
            }
            if self.coarse_ms.is_none() && self.coarse.as_ref().is_some_and(Layer::complete) {
                self.coarse_ms = Some(now - self.started_ms);
            }
            if self.full_ms.is_none() && self.fine.as_ref().is_some_and(Layer::complete) {
                self.full_ms = Some(now - self.started_ms);
            }
            self.dirty = true;
        }
        self.dispatch(i);
    }

    /// The cell at (α0, k): fine if computed, else coarse.
    pub fn cell_at(&self, alpha: f64, k: f64) -> Option<&Cell> {
        self.fine
            .as_ref()
            .and_then(|f| f.cell_at(alpha, k))
            .or_else(|| self.coarse.as_ref().and_then(|c| c.cell_at(alpha, k)))
    }

    fn plot_rect(&self) -> (f64, f64, f64, f64) {
        let dpr = dom::dpr();
        let (w, h) = (self.canvas.width() as f64, self.canvas.height() as f64);
        let (left, right, top, bottom) = (56.0 * dpr, 190.0 * dpr, 26.0 * dpr, 40.0 * dpr);
        (
            left,
            top,
            (w - left - right).max(10.0),
            (h - top - bottom).max(10.0),
        )
    }

    /// (α0, k) at canvas pixel (x, y), if inside the plot.
    pub fn at_pixel(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        let (l, t, w, h) = self.plot_rect();
        if x < l || x > l + w || y < t || y > t + h {
            return None;
        }
        let a = ALPHA.0 - ALPHA.2 / 2.0 + (x - l) / w * (ALPHA.1 - ALPHA.0 + ALPHA.2);
        let k = K.1 + K.2 / 2.0 - (y - t) / h * (K.1 - K.0 + K.2);
        Some((
            ((a - ALPHA.0) / ALPHA.2).round().clamp(0.0, 80.0) * ALPHA.2 + ALPHA.0,
            ((k - K.0) / K.2).round().clamp(0.0, 100.0) * K.2 + K.0,
        ))
    }

    /// Draws the map, with the crosshair at `current` (α0, k).
    pub fn draw(&mut self, current: (f64, f64), pal: &Palette) {
        self.dirty = false;
        super::plots::fit_canvas(&self.canvas);
        let c = &self.ctx;
        let dpr = dom::dpr();
        let (w, h) = (self.canvas.width() as f64, self.canvas.height() as f64);
        c.set_fill_style_str(pal.background);
        c.fill_rect(0.0, 0.0, w, h);
        let (l, t, pw, ph) = self.plot_rect();
        c.set_fill_style_str(if pal.background == "#000000" {
            "#111111"
        } else {
            "#f4f4f4"
        });
        c.fill_rect(l, t, pw, ph);
        let plot_bg = if pal.background == "#000000" {
            "#111111"
        } else {
            "#f4f4f4"
        };
        c.set_image_smoothing_enabled(false);
        if let Some(coarse) = &self.coarse {
            let _ =
                c.draw_image_with_html_canvas_element_and_dw_and_dh(&coarse.image, l, t, pw, ph);
        }
        if let Some(fine) = &self.fine {
            // Where a fine line is done, it alone counts (its empty cells too).
            let n = fine.lines.len() as f64;
            c.set_fill_style_str(plot_bg);
            for (line, _) in fine.lines.iter().enumerate().filter(|(_, l)| l.is_some()) {
                let row = n - 1.0 - line as f64;
                c.fill_rect(l, t + row / n * ph, pw, (ph / n).ceil());
            }
            let _ = c.draw_image_with_html_canvas_element_and_dw_and_dh(&fine.image, l, t, pw, ph);
        }
        // Axes.
        c.set_stroke_style_str(pal.ink);
        c.set_fill_style_str(pal.ink);
        c.set_line_width(1.0 * dpr);
        c.stroke_rect(l, t, pw, ph);
        c.set_font(&format!("{}px sans-serif", (12.0 * dpr).round()));
        let x_of = |a: f64| l + (a - ALPHA.0 + ALPHA.2 / 2.0) / (ALPHA.1 - ALPHA.0 + ALPHA.2) * pw;
        let y_of = |k: f64| t + (K.1 + K.2 / 2.0 - k) / (K.1 - K.0 + K.2) * ph;
        for a in (60..=80).step_by(5) {
            let x = x_of(a as f64);
            let _ = c.fill_text(&format!("{a}°"), x - 9.0 * dpr, t + ph + 16.0 * dpr);
        }
        for k in (5..=30).step_by(5) {
            let y = y_of(k as f64 * 1000.0);
            let _ = c.fill_text(&format!("{k}"), l - 24.0 * dpr, y + 4.0 * dpr);
        }
        let _ = c.fill_text("α0 [deg]", l + pw / 2.0 - 20.0 * dpr, t + ph + 32.0 * dpr);
        let _ = c.fill_text("k [kN/m]", 4.0 * dpr, t - 8.0 * dpr);
        let progress = match (&self.fine, self.full_ms) {
            (_, Some(ms)) => format!(
                "Es = {:.0} J · full resolution in {:.1} s",
                self.energy,
                ms / 1000.0
            ),
            (Some(f), None) => format!(
                "Es = {:.0} J · computing {}/{} lines…",
                self.energy,
                f.done,
                f.lines.len()
            ),
            _ => format!("Es = {:.0} J", self.energy),
        };
        let _ = c.fill_text(&progress, l, t - 8.0 * dpr);
        // Crosshair at the current parameters.
        let (ca, ck) = current;
        if (ALPHA.0..=ALPHA.1).contains(&ca) && (K.0..=K.1).contains(&ck) {
            c.set_stroke_style_str(pal.ink);
            c.set_line_width(1.5 * dpr);
            c.begin_path();
            c.move_to(x_of(ca), t);
            c.line_to(x_of(ca), t + ph);
            c.move_to(l, y_of(ck));
            c.line_to(l + pw, y_of(ck));
            c.stroke();
        }
        if let Some((a, k)) = self.cursor {
            c.set_stroke_style_str(pal.ink);
            c.set_line_width(2.0 * dpr);
            let (cw, chh) = (pw / 81.0, ph / 101.0);
            c.stroke_rect(x_of(a) - cw, y_of(k) - chh, 2.0 * cw, 2.0 * chh);
        }
        // Legend: the classes present.
        let mut seen: Vec<CellClass> = Vec::new();
        for layer in [&self.fine, &self.coarse].into_iter().flatten() {
            for cell in layer.lines.iter().flatten().flatten() {
                if cell.class != CellClass::None && !seen.contains(&cell.class) {
                    seen.push(cell.class);
                }
            }
        }
        seen.sort_by_key(|c| format!("{c:?}"));
        let x0 = l + pw + 12.0 * dpr;
        let mut y = t + 6.0 * dpr;
        for class in seen.iter().take(14) {
            let col = class_color(class);
            c.set_fill_style_str(&format!("rgb({},{},{})", col.0, col.1, col.2));
            c.fill_rect(x0, y, 14.0 * dpr, 14.0 * dpr);
            c.set_fill_style_str(pal.ink);
            let _ = c.fill_text(&class_label(class), x0 + 20.0 * dpr, y + 12.0 * dpr);
            y += 20.0 * dpr;
        }
        if seen.is_empty() && self.full_ms.is_some() {
            let _ = c.fill_text("no stable gait here", x0, y + 12.0 * dpr);
        }
        if self.workers.is_empty() {
            let _ = c.fill_text(
                "needs Web Workers (serve the page over HTTP)",
                l + 10.0 * dpr,
                t + 20.0 * dpr,
            );
        } else if !self.has_workers() {
            let _ = c.fill_text(
                "the map's workers failed (see the notice)",
                l + 10.0 * dpr,
                t + 20.0 * dpr,
            );
        }
    }

    /// A sentence about the cell at (α0, k).
    pub fn describe(&self, alpha: f64, k: f64) -> String {
        let head = format!("α0 = {alpha:.2}°, k = {:.2} kN/m: ", k / 1000.0);
        match self.cell_at(alpha, k) {
            None => format!("{head}not computed yet"),
            Some(c) => {
                let mut s = format!("{head}{}", class_label(&c.class));
                if let Some(l) = c.max_abs_eigenvalue {
                    s.push_str(&format!(", |λ|max = {l:.3}"));
                }
                if let Some(v) = c.speed {
                    s.push_str(&format!(", v = {v:.2} m/s"));
                }
                s
            }
        }
    }
}
