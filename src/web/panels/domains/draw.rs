//! Drawing the map: the cells (the offscreen picture scaled up), axes,
//! progress, the crosshair at the current parameters, the cursor and the
//! legend of the classes present. Its extent is the fine grid's.

use super::legend::Legend;
use super::panel::{DomainPoint, DomainsPanel};
use crate::panels::label;
use crate::shell::dom;
use crate::shell::theme::Palette;
use crate::state::quantity::STIFFNESS;
use crate::state::words;
use bslip::i18n::{Args, Lang, Number};
use bslip::model::studies::scan::Axis;
use bslip::model::studies::scan::CellClass;
use bslip::plot::classes::SHARED_PEAKS;
use bslip::plot::{class_color, legend_classes, legend_label, legend_short};

/// Axis labels every 5° of α0 and every 5 kN/m of k.
const TICK_ALPHA: f64 = 5.0;
const TICK_K: f64 = 5_000.0;
/// Classes the legend lists at most.
const LEGEND_ROWS: usize = 14;
/// The labels' font size (CSS px).
const FONT_PX: f64 = 12.0;
/// The widest legend entries there are, full and short (`plot::legend_label`,
/// `plot::legend_short`): the legend's room is theirs, so that the plot
/// keeps its place while classes appear.
const WIDEST: [&str; 2] = ["walking, 8+ peaks, asymmetric", "8+ peaks, asym."];

/// [`WIDEST`] in the words on screen (another language has no short
/// entries: its full ones are measured for both).
fn widest_legend() -> [String; 2] {
    if words::lang() == Lang::En {
        return WIDEST.map(String::from);
    }
    let walking = CellClass::Walking {
        peaks: SHARED_PEAKS,
        symmetric: false,
    };
    let w = words::tr(&bslip::words::cell_class(&walking, true, SHARED_PEAKS));
    [w.clone(), w]
}

/// A class's legend entry in the words on screen (`short`: English's short
/// form where the legend has little room).
pub fn legend_words(class: &CellClass, short: bool) -> String {
    match (words::lang(), short) {
        (Lang::En, true) => legend_short(class),
        (Lang::En, false) => legend_label(class),
        _ => words::tr(&bslip::words::cell_class(class, true, SHARED_PEAKS)),
    }
}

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
    /// Whether the legend's labels are short, and its width (device px),
    /// as measured: the full labels where they take at most 45 % of the
    /// canvas, else the short ones.
    fn legend_room(&self) -> (bool, f64) {
        let dpr = dom::dpr();
        let c = &self.ctx;
        label::set_font(c, FONT_PX * dpr);
        let w = self.canvas.width() as f64;
        let widest = widest_legend();
        let full = label::width(c, &widest[0]) + 36.0 * dpr;
        if full <= 0.45 * w {
            (false, full)
        } else {
            (
                true,
                (label::width(c, &widest[1]) + 36.0 * dpr).min(0.45 * w),
            )
        }
    }

    fn frame(&self) -> Frame {
        let dpr = dom::dpr();
        let (w, h) = (self.canvas.width() as f64, self.canvas.height() as f64);
        let (left, top, bottom) = (56.0 * dpr, 26.0 * dpr, 40.0 * dpr);
        let right = self.legend_room().1;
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
        // Where the plot is (CSS px) and what it spans, for the tests.
        if self.scan.is_complete() {
            let (a0, a1) = extent(&f.alpha);
            let (k0, k1) = extent(&f.k);
            let v = [l / dpr, t / dpr, pw / dpr, ph / dpr, a0, a1, k0, k1];
            let _ = js_sys::Reflect::set(
                &dom::window(),
                &wasm_bindgen::JsValue::from_str("bslipMapFrame"),
                &js_sys::Float64Array::from(&v[..]).into(),
            );
        }
        // The curves over the cells, clipped to the plot.
        c.save();
        c.begin_path();
        c.rect(l, t, pw, ph);
        c.clip();
        self.draw_curves(|a, k| (f.x_of(a), f.y_of(k)));
        c.restore();
        // Axes.
        c.set_stroke_style_str(pal.ink);
        c.set_fill_style_str(pal.ink);
        c.set_line_width(1.0 * dpr);
        c.stroke_rect(l, t, pw, ph);
        let px = FONT_PX * dpr;
        label::set_font(c, px);
        let gap = 6.0 * dpr;
        let last = |a: &Axis| a.value(a.len() - 1);
        // Tick labels centred under their ticks (k's right-aligned beside
        // theirs), every second or fourth where they would touch.
        // (Every α0 label has two digits: one width for all.)
        let pitch = f.x_of(TICK_ALPHA) - f.x_of(0.0);
        let half = label::width(c, "80°") / 2.0;
        let every = if pitch >= 2.0 * half + gap {
            1
        } else if 2.0 * pitch >= 2.0 * half + gap {
            2
        } else {
            4
        };
        for (i, a) in ticks(f.alpha.value(0), last(&f.alpha), TICK_ALPHA).enumerate() {
            if i % every == 0 {
                let text = words::ta("map-tick-alpha", Args::new().num("alpha", Number::int(a)));
                let _ = c.fill_text(&text, f.x_of(a) - half, t + ph + 16.0 * dpr);
            }
        }
        let pitch = f.y_of(0.0) - f.y_of(TICK_K);
        let every = if pitch >= 1.3 * px { 1 } else { 2 };
        for (i, k) in ticks(f.k.value(0), last(&f.k), TICK_K).enumerate() {
            let text = format!("{:.0}", STIFFNESS.shown(k));
            let x = l - 4.0 * dpr - label::width(c, &text);
            if i % every == 0 {
                let _ = c.fill_text(&text, x.max(0.0), f.y_of(k) + 4.0 * dpr);
            }
        }
        let title = words::t("map-axis-alpha");
        let half = label::width(c, &title) / 2.0;
        let _ = c.fill_text(&title, (l + pw / 2.0 - half).max(0.0), t + ph + 32.0 * dpr);
        // The k axis's unit, then the progress after it, in the words that fit.
        let unit = words::t("map-axis-k");
        let _ = c.fill_text(&unit, 4.0 * dpr, t - 8.0 * dpr);
        let from = l.max(4.0 * dpr + label::width(c, &unit) + 2.0 * gap);
        let energy = self.scan.energy().unwrap_or(f64::NAN);
        let cells = self.scan.computed();
        let args = Args::new()
            .num("energy", Number::int(energy.round()))
            .num("cells", Number::int(cells as f64))
            .num("curves", Number::int(self.scan.curves().len() as f64));
        let full = match self.times.full_ms {
            Some(ms) => words::ta(
                "map-progress-complete",
                args.clone().num("seconds", Number::fixed(ms / 1000.0, 1)),
            ),
            None if !self.scan.curves().is_empty() => {
                words::ta("map-progress-refining", args.clone())
            }
            None if self.scan.coarse_done() => words::ta("map-progress-curves", args.clone()),
            None if self.scan.grid().is_some() => words::ta("map-progress-coarse", args.clone()),
            None => words::ta("map-progress-idle", args.clone()),
        };
        let es = words::ta("map-progress-idle", args);
        if let Some(text) = label::fitting(c, &[&full, &es], w - from - 4.0 * dpr) {
            let _ = c.fill_text(text, from, t - 8.0 * dpr);
        }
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
        // Legend: the classes present, in the figures' order, then the
        // curves' kinds, as many entries as fit below each other, each in
        // one or two lines.
        let classes = legend_classes(self.scan.cells().map(|cell| &cell.class));
        let short = self.legend_room().0;
        let x0 = l + pw + 12.0 * dpr;
        let legend = Legend {
            x: x0,
            room: w - x0 - 20.0 * dpr - 2.0 * dpr,
            bottom: h - 6.0 * dpr,
        };
        let mut y = t + 6.0 * dpr;
        let mut all = true;
        for class in classes.iter().take(LEGEND_ROWS) {
            let Some((lines, tall)) = legend.entry(c, &legend_words(class, short), y) else {
                all = false;
                break;
            };
            let col = class_color(class);
            c.set_fill_style_str(&format!("rgb({},{},{})", col.0, col.1, col.2));
            c.fill_rect(x0, y, 14.0 * dpr, 14.0 * dpr);
            c.set_fill_style_str(pal.ink);
            legend.words(c, &lines, y);
            y += tall;
        }
        if all {
            y = self.curves_legend(pal, &legend, y);
        }
        if classes.is_empty() && self.times.full_ms.is_some() {
            let none = words::t("map-no-stable-gait");
            if let Some(text) = label::fitting(c, &[&none, label::first_clause(&none)], w - x0) {
                let _ = c.fill_text(text, x0, y + 12.0 * dpr);
            }
        }
        let trouble = if self.scan.workers() == 0 {
            Some(words::t("map-no-workers"))
        } else if self.scan.alive() == 0 {
            Some(words::t("map-workers-failed"))
        } else if self.stopped {
            Some(words::t("map-stopped"))
        } else {
            None
        };
        let texts = trouble.as_deref().map(|t| [t, label::first_clause(t)]);
        if let Some(text) = texts.and_then(|texts| label::fitting(c, &texts, pw - 20.0 * dpr)) {
            let _ = c.fill_text(text, l + 10.0 * dpr, t + 20.0 * dpr);
        }
    }
}
