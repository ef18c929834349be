//! Drawing the map: the cells (the offscreen picture scaled up), axes,
//! progress, the crosshair at the current parameters, the cursor and the
//! legend of the classes present. Its extent is the fine grid's.

use super::{DomainPoint, DomainsPanel};
use crate::shell::dom;
use crate::shell::theme::Palette;
use crate::state::quantity::STIFFNESS;
use bslip::model::studies::scan::Axis;
use bslip::plot::{class_color, legend_classes, legend_label};

/// Axis labels every 5° of α0 and every 5 kN/m of k.
const TICK_ALPHA: f64 = 5.0;
const TICK_K: f64 = 5_000.0;
/// Classes the legend lists at most.
const LEGEND_ROWS: usize = 14;

/// Where the cells go on the canvas: the plot's rectangle (device pixels)
/// and the axes it spans (each cell centred on its value).
struct Frame {
    left: f64,
    top: f64,
    width: f64,
    height: f64,
    alpha: Axis,
    k: Axis,
}

/// The extent of `axis` from the first cell's edge to the last's.
fn extent(axis: &Axis) -> (f64, f64) {
    (
        axis.value(0) - axis.step / 2.0,
        axis.value(axis.len() - 1) + axis.step / 2.0,
    )
}

/// The nearest value of `axis` to `v`, clamped to the axis.
fn nearest(axis: &Axis, v: f64) -> f64 {
    let i = ((v - axis.from) / axis.step).round();
    axis.value(i.clamp(0.0, (axis.len() - 1) as f64) as usize)
}

/// The multiples of `every` from `lo` to `hi`.
fn ticks(lo: f64, hi: f64, every: f64) -> impl Iterator<Item = f64> {
    ((lo / every).ceil() as i64..=(hi / every).floor() as i64).map(move |i| i as f64 * every)
}

impl Frame {
    fn x_of(&self, alpha: f64) -> f64 {
        let (lo, hi) = extent(&self.alpha);
        self.left + (alpha - lo) / (hi - lo) * self.width
    }

    fn y_of(&self, k: f64) -> f64 {
        let (lo, hi) = extent(&self.k);
        self.top + (hi - k) / (hi - lo) * self.height
    }

    /// The cell at canvas pixel (x, y), if inside the plot.
    fn at(&self, x: f64, y: f64) -> Option<DomainPoint> {
        let inside = (self.left..=self.left + self.width).contains(&x)
            && (self.top..=self.top + self.height).contains(&y);
        if !inside {
            return None;
        }
        let (a0, a1) = extent(&self.alpha);
        let (k0, k1) = extent(&self.k);
        Some(DomainPoint {
            alpha_deg: nearest(&self.alpha, a0 + (x - self.left) / self.width * (a1 - a0)),
            stiffness: nearest(&self.k, k1 - (y - self.top) / self.height * (k1 - k0)),
        })
    }

    /// Whether `p` lies in the slice.
    fn contains(&self, p: DomainPoint) -> bool {
        let last = |a: &Axis| a.value(a.len() - 1);
        (self.alpha.value(0)..=last(&self.alpha)).contains(&p.alpha_deg)
            && (self.k.value(0)..=last(&self.k)).contains(&p.stiffness)
    }
}

impl DomainsPanel {
    fn frame(&self) -> Frame {
        let dpr = dom::dpr();
        let (w, h) = (self.canvas.width() as f64, self.canvas.height() as f64);
        let (left, right, top, bottom) = (56.0 * dpr, 190.0 * dpr, 26.0 * dpr, 40.0 * dpr);
        let axes = self.scan.axes();
        Frame {
            left,
            top,
            width: (w - left - right).max(10.0),
            height: (h - top - bottom).max(10.0),
            alpha: axes.alpha,
            k: axes.k,
        }
    }

    /// The cell at canvas pixel (x, y), if inside the plot.
    pub fn at_pixel(&self, x: f64, y: f64) -> Option<DomainPoint> {
        self.frame().at(x, y)
    }

    /// The cursor moved one cell by the arrows (`dx`, `dy` in cells) from
    /// the cursor, or from `current` if there is none; kept in the slice.
    pub fn step_cursor(&mut self, current: DomainPoint, dx: f64, dy: f64) {
        let from = self.cursor.unwrap_or(current);
        let f = self.frame();
        self.cursor = Some(DomainPoint {
            alpha_deg: nearest(&f.alpha, from.alpha_deg + dx * f.alpha.step),
            stiffness: nearest(&f.k, from.stiffness + dy * f.k.step),
        });
    }

    /// Draws the map, with the crosshair at `current`.
    pub fn draw_map(&mut self, current: DomainPoint, pal: &Palette) {
        let c = &self.ctx;
        let dpr = dom::dpr();
        let (w, h) = (self.canvas.width() as f64, self.canvas.height() as f64);
        c.set_fill_style_str(pal.background);
        c.fill_rect(0.0, 0.0, w, h);
        let f = self.frame();
        let (l, t, pw, ph) = (f.left, f.top, f.width, f.height);
        c.set_fill_style_str(pal.panel);
        c.fill_rect(l, t, pw, ph);
        c.set_image_smoothing_enabled(false);
        if let Some(image) = &self.image {
            if std::mem::take(&mut self.repaint) {
                image.paint(self.scan.image());
            }
            // The picture's pixels scaled up onto the plot.
            let _ =
                c.draw_image_with_html_canvas_element_and_dw_and_dh(&image.canvas, l, t, pw, ph);
        }
        // Axes.
        c.set_stroke_style_str(pal.ink);
        c.set_fill_style_str(pal.ink);
        c.set_line_width(1.0 * dpr);
        c.stroke_rect(l, t, pw, ph);
        c.set_font(&format!("{}px sans-serif", (12.0 * dpr).round()));
        let last = |a: &Axis| a.value(a.len() - 1);
        for a in ticks(f.alpha.value(0), last(&f.alpha), TICK_ALPHA) {
            let _ = c.fill_text(
                &format!("{a:.0}°"),
                f.x_of(a) - 9.0 * dpr,
                t + ph + 16.0 * dpr,
            );
        }
        for k in ticks(f.k.value(0), last(&f.k), TICK_K) {
            let label = format!("{:.0}", STIFFNESS.shown(k));
            let _ = c.fill_text(&label, l - 24.0 * dpr, f.y_of(k) + 4.0 * dpr);
        }
        let _ = c.fill_text("α0 [deg]", l + pw / 2.0 - 20.0 * dpr, t + ph + 32.0 * dpr);
        let _ = c.fill_text("k [kN/m]", 4.0 * dpr, t - 8.0 * dpr);
        let energy = self.scan.energy().unwrap_or(f64::NAN);
        let cells = self.scan.counts().0;
        let progress = match self.times.full_ms {
            Some(ms) => format!(
                "Es = {energy:.0} J · full resolution in {:.1} s ({cells} cells computed)",
                ms / 1000.0
            ),
            None if self.scan.coarse_done() => {
                format!("Es = {energy:.0} J · refining the boundaries… {cells} cells")
            }
            None if self.scan.grid().is_some() => {
                format!("Es = {energy:.0} J · coarse grid… {cells} cells")
            }
            None => format!("Es = {energy:.0} J"),
        };
        let _ = c.fill_text(&progress, l, t - 8.0 * dpr);
        // Crosshair at the current parameters.
        if f.contains(current) {
            let (x, y) = (f.x_of(current.alpha_deg), f.y_of(current.stiffness));
            c.set_line_width(1.5 * dpr);
            c.begin_path();
            c.move_to(x, t);
            c.line_to(x, t + ph);
            c.move_to(l, y);
            c.line_to(l + pw, y);
            c.stroke();
        }
        if let Some(at) = self.cursor {
            c.set_line_width(2.0 * dpr);
            let (cw, ch) = (pw / f.alpha.len() as f64, ph / f.k.len() as f64);
            let (x, y) = (f.x_of(at.alpha_deg), f.y_of(at.stiffness));
            c.stroke_rect(x - cw, y - ch, 2.0 * cw, 2.0 * ch);
        }
        // Legend: the classes present, in the figures' order.
        let classes = legend_classes(self.scan.cells().map(|cell| &cell.class));
        let x0 = l + pw + 12.0 * dpr;
        let mut y = t + 6.0 * dpr;
        for class in classes.iter().take(LEGEND_ROWS) {
            let col = class_color(class);
            c.set_fill_style_str(&format!("rgb({},{},{})", col.0, col.1, col.2));
            c.fill_rect(x0, y, 14.0 * dpr, 14.0 * dpr);
            c.set_fill_style_str(pal.ink);
            let _ = c.fill_text(&legend_label(class), x0 + 20.0 * dpr, y + 12.0 * dpr);
            y += 20.0 * dpr;
        }
        if classes.is_empty() && self.times.full_ms.is_some() {
            let _ = c.fill_text("no stable gait here", x0, y + 12.0 * dpr);
        }
        let trouble = if self.scan.workers() == 0 {
            Some("needs Web Workers, and this browser started none")
        } else if self.scan.alive() == 0 {
            Some("the map's workers failed (see the notice)")
        } else if self.stopped {
            Some("stopped: some cells failed twice (see the notice)")
        } else {
            None
        };
        if let Some(text) = trouble {
            let _ = c.fill_text(text, l + 10.0 * dpr, t + 20.0 * dpr);
        }
    }
}
