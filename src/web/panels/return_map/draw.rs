//! Drawing the return map: the basin image scaled onto the plot, axes, the
//! fixed points (stable filled, unstable hollow, labelled with |λ|max) with
//! their eigen-directions (`plot::basin::eigen_strokes`, the CLI figure's
//! geometry), the live apexes joined step to step, and the keyboard
//! cursor. Running: the cobweb of y_{i+1} = R(y_i) with the diagonal, the
//! graph, the live iterates as a staircase (`model::studies::cobweb`) and
//! the basin as a band along the y axis.

use super::state::ReturnMap;
use crate::panels::label::{self, Box4};
use crate::shell::dom;
use crate::shell::theme::Palette;
use crate::state::app::App;
use crate::state::redraw::{Key, Print};
use crate::state::words;
use bslip::i18n::{Args, Number};
use bslip::model::maps::fixed_points::FixedPoint;
use bslip::model::maps::gait::Gait;
use bslip::model::studies::cobweb::cobweb;
use bslip::plot::basin::{eigen_strokes, StrokeKind};
use web_sys::CanvasRenderingContext2d;

/// Red of an unstable direction (as the CLI's figure).
const UNSTABLE: &str = "#c80000";

/// While the basin fills, its new cells are drawn at most this often (ms).
const BASIN_REDRAW_MS: f64 = 50.0;

/// What the canvas would show: the basin's level, the run's apexes, the
/// cursor, the fixed points, the gait and any problem at once; new cells
/// of the same level at most every `BASIN_REDRAW_MS`.
pub fn key(rm: &ReturnMap, app: &App) -> Key {
    let fill = rm.fill();
    let last = app.section.back().map_or([f64::NAN; 2], |p| *p);
    let cursor = rm
        .cursor
        .map_or([u64::MAX; 2], |(i, j)| [i as u64, j as u64]);
    let mut now = Print::default()
        .u(fill.spacing() as u64)
        .b(fill.is_complete())
        .b(fill.is_checked())
        .u(app.section.len() as u64)
        .fs(&last)
        .u(cursor[0])
        .u(cursor[1])
        .b(app.choices.gait == Gait::Running)
        .b(rm.problem.is_some())
        .u(rm.fills());
    if let Some(a) = &app.analysis {
        let s = app.choices.spec();
        now = now
            .fs(&[s.alpha0_deg, s.stiffness, s.energy])
            .u(a.fixed_points.len() as u64);
    }
    let filling = (!fill.is_complete() && fill.has_first_picture()) || fill.is_checking();
    let soon = Print::default().u(rm.revision);
    if filling {
        Key::with_soon(now, soon, BASIN_REDRAW_MS)
    } else {
        Key::at_once(now.u(rm.revision))
    }
}

/// The plot's rectangle on the canvas (device pixels) and the data range
/// it spans.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Left edge.
    pub left: f64,
    /// Top edge.
    pub top: f64,
    /// Width.
    pub width: f64,
    /// Height.
    pub height: f64,
    /// Data x from, to.
    pub x: (f64, f64),
    /// Data y from, to.
    pub y: (f64, f64),
}

impl Frame {
    /// Pixel x of data x.
    pub fn px(&self, x: f64) -> f64 {
        self.left + (x - self.x.0) / (self.x.1 - self.x.0) * self.width
    }

    /// Pixel y of data y (up).
    pub fn py(&self, y: f64) -> f64 {
        self.top + (self.y.1 - y) / (self.y.1 - self.y.0) * self.height
    }

    /// Data (x, y) at pixel (x, y), if inside.
    pub fn at(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        let inside = (self.left..=self.left + self.width).contains(&x)
            && (self.top..=self.top + self.height).contains(&y);
        inside.then(|| {
            (
                self.x.0 + (x - self.left) / self.width * (self.x.1 - self.x.0),
                self.y.1 - (y - self.top) / self.height * (self.y.1 - self.y.0),
            )
        })
    }

    /// Pixels per metre along x and y (y negative: screens grow down).
    pub fn scale(&self) -> (f64, f64) {
        (
            self.width / (self.x.1 - self.x.0),
            -self.height / (self.y.1 - self.y.0),
        )
    }
}

/// The plot's frame on a canvas of `w` × `h` device pixels for the
/// current grid (cell-centred extents) and gait.
pub fn frame(rm: &ReturnMap, w: f64, h: f64) -> Option<Frame> {
    let g = rm.grid()?;
    let dpr = dom::dpr();
    let half = |a: &bslip::model::studies::scan::Axis| {
        if a.len() > 1 {
            a.step / 2.0
        } else {
            0.0
        }
    };
    let yr = (g.y.from - half(&g.y), g.y.to + half(&g.y));
    let (left, bottom) = (64.0 * dpr, 40.0 * dpr);
    let (top, right) = (12.0 * dpr, 14.0 * dpr);
    let x = match g.gait {
        Gait::Walking => (g.dx.from - half(&g.dx), g.dx.to + half(&g.dx)),
        Gait::Running => yr,
    };
    let width = (w - left - right).max(10.0);
    let height = (h - top - bottom).max(10.0);
    Some(Frame {
        left,
        top,
        width,
        height,
        x,
        y: yr,
    })
}

/// Tick values: about `n` round numbers from `lo` to `hi`.
fn ticks(lo: f64, hi: f64, n: f64) -> Vec<f64> {
    let raw = (hi - lo) / n;
    if !(raw.is_finite() && raw > 0.0) {
        return Vec::new();
    }
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|i| i as f64 * step).collect()
}

/// A tick label: up to three decimals, no sign on zero.
fn label(v: f64, step: f64) -> String {
    let d = if step >= 1.0 {
        0
    } else {
        (-step.log10()).ceil().clamp(0.0, 4.0) as usize
    };
    // The language's decimal separator; no sign on zero, U+2212 for a minus.
    let t = words::fixed(v, d as u8);
    match t.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None => t,
    }
}

/// The axes, their tick labels (measured: centred under their ticks,
/// right-aligned beside them) and titles
/// (`xs`, `ys`: the full wording, then a short one for little room).
fn axes(c: &CanvasRenderingContext2d, f: &Frame, pal: &Palette, xs: [&str; 2], ys: [&str; 2]) {
    let dpr = dom::dpr();
    let w = c.canvas().map_or(f64::INFINITY, |e| e.width() as f64);
    c.set_stroke_style_str(pal.ink);
    c.set_line_width(1.0 * dpr);
    c.stroke_rect(f.left, f.top, f.width, f.height);
    c.set_fill_style_str(pal.ink);
    let px = 12.0 * dpr;
    label::set_font(c, px);
    let xt = ticks(f.x.0, f.x.1, 6.0);
    let xstep = xt.get(1).zip(xt.first()).map_or(1.0, |(b, a)| b - a);
    // (About six round values along the axis: room for each label.)
    for x in &xt {
        let px = f.px(*x);
        c.begin_path();
        c.move_to(px, f.top + f.height);
        c.line_to(px, f.top + f.height + 5.0 * dpr);
        c.stroke();
        let text = label(*x, xstep);
        let half = label::width(c, &text) / 2.0;
        if px - half >= 0.0 && px + half <= w {
            let _ = c.fill_text(&text, px - half, f.top + f.height + 18.0 * dpr);
        }
    }
    let yt = ticks(f.y.0, f.y.1, 5.0);
    let ystep = yt.get(1).zip(yt.first()).map_or(1.0, |(b, a)| b - a);
    for y in &yt {
        let py = f.py(*y);
        c.begin_path();
        c.move_to(f.left - 5.0 * dpr, py);
        c.line_to(f.left, py);
        c.stroke();
        let text = label(*y, ystep);
        // Right of the rotated y title (its ink ends about 17 px in).
        let x = (f.left - 8.0 * dpr - label::width(c, &text)).max(20.0 * dpr);
        let _ = c.fill_text(&text, x, py + 4.0 * dpr);
    }
    if let Some(xs) = label::fitting(c, &xs, w - 8.0 * dpr) {
        let tw = label::width(c, xs);
        let x =
            (f.left + (f.width - tw) / 2.0).clamp(4.0 * dpr, (w - 4.0 * dpr - tw).max(4.0 * dpr));
        let _ = c.fill_text(xs, x, f.top + f.height + 34.0 * dpr);
    }
    if let Some(ys) = label::fitting(c, &ys, f.height) {
        c.save();
        let _ = c.translate(14.0 * dpr, f.top + (f.height + label::width(c, ys)) / 2.0);
        let _ = c.rotate(-std::f64::consts::FRAC_PI_2);
        let _ = c.fill_text(ys, 0.0, 0.0);
        c.restore();
    }
}

/// A fixed point's marker at (x, y) pixels with its label `#n |λ|max`:
/// above right of it, or in another corner where that leaves the plot
/// (`plot`) or covers a label `placed` before; none where no corner is free.
fn marker(
    c: &CanvasRenderingContext2d,
    at: (f64, f64),
    (fp, n): (&FixedPoint, usize),
    pal: &Palette,
    plot: &Box4,
    placed: &mut Vec<Box4>,
) {
    let dpr = dom::dpr();
    c.begin_path();
    let _ = c.arc(at.0, at.1, 6.0 * dpr, 0.0, std::f64::consts::TAU);
    c.set_fill_style_str(if fp.stable { pal.ink } else { pal.background });
    c.fill();
    c.set_stroke_style_str(pal.ink);
    c.set_line_width(2.0 * dpr);
    c.stroke();
    let text = words::ta(
        "returnmap-marker",
        Args::new()
            .num("number", Number::int(n as f64))
            .num("lambda", Number::fixed(fp.max_abs_eigenvalue, 3)),
    );
    label::set_font(c, 12.0 * dpr);
    let (w, h) = (label::width(c, &text) + 6.0 * dpr, 16.0 * dpr);
    // The background box's corner, right or left of the marker, above or below.
    let spot = [(8.0, -22.0), (-8.0, -22.0), (8.0, 6.0), (-8.0, 6.0)]
        .into_iter()
        .map(|(dx, dy)| {
            let x = if dx > 0.0 {
                at.0 + dx * dpr
            } else {
                at.0 + dx * dpr - w
            };
            [x, at.1 + dy * dpr, x + w, at.1 + dy * dpr + h]
        })
        .find(|b| label::inside(b, plot) && !placed.iter().any(|p| label::overlap(b, p)));
    let Some(b) = spot else {
        return;
    };
    placed.push(b);
    c.set_fill_style_str(pal.background);
    c.set_global_alpha(0.8);
    c.fill_rect(b[0], b[1], w, h);
    c.set_global_alpha(1.0);
    c.set_fill_style_str(pal.ink);
    let _ = c.fill_text(&text, b[0] + 3.0 * dpr, b[1] + 12.0 * dpr);
}

/// The eigen-directions of `fp` at pixel `at`.
fn eigen(c: &CanvasRenderingContext2d, at: (f64, f64), fp: &FixedPoint, f: &Frame, pal: &Palette) {
    let dpr = dom::dpr();
    for s in eigen_strokes(fp, f.scale(), dpr) {
        let (color, width, alpha) = match (s.kind, s.unstable) {
            (StrokeKind::Ring, _) => (pal.ink, 1.0, 0.45),
            (_, true) => (UNSTABLE, 2.0, 1.0),
            (_, false) => (pal.ink, 2.0, 1.0),
        };
        c.set_global_alpha(alpha);
        c.set_stroke_style_str(color);
        c.set_line_width(width * dpr);
        c.begin_path();
        for (k, p) in s.points.iter().enumerate() {
            if k == 0 {
                c.move_to(at.0 + p.0, at.1 + p.1);
            } else {
                c.line_to(at.0 + p.0, at.1 + p.1);
            }
        }
        c.stroke();
    }
    c.set_global_alpha(1.0);
}

/// The fixed points of the shown gait, numbered as in the panel's list.
pub fn fixed_points(app: &App) -> Vec<&FixedPoint> {
    app.analysis.as_ref().map_or(Vec::new(), |a| {
        a.fixed_points
            .iter()
            .map(|d| &d.fixed_point)
            .filter(|f| f.gait == app.choices.gait)
            .collect()
    })
}

/// Draws the panel.
pub fn draw(rm: &ReturnMap, app: &App, pal: &Palette) {
    let c = &rm.ctx;
    let (w, h) = (rm.canvas.width() as f64, rm.canvas.height() as f64);
    let dpr = dom::dpr();
    c.set_fill_style_str(pal.background);
    c.fill_rect(0.0, 0.0, w, h);
    let Some(f) = frame(rm, w, h) else {
        c.set_fill_style_str(pal.ink);
        label::set_font(c, 14.0 * dpr);
        let none = words::t("returnmap-no-basin");
        let text = rm.problem.as_deref().unwrap_or(&none);
        if let Some(text) = label::fitting(c, &[text, &none], w - 24.0 * dpr) {
            let _ = c.fill_text(text, 12.0 * dpr, 24.0 * dpr);
        }
        return;
    };
    c.set_fill_style_str(pal.panel);
    c.fill_rect(f.left, f.top, f.width, f.height);
    let gait = app.choices.gait;
    // The basin: walking over the plot, running as a band along the y axis.
    if let Some(img) = &rm.image {
        c.set_image_smoothing_enabled(false);
        let (x, wd) = match gait {
            Gait::Walking => (f.left, f.width),
            Gait::Running => (f.left, 12.0 * dpr),
        };
        let _ = c.draw_image_with_html_canvas_element_and_dw_and_dh(
            &img.canvas,
            x,
            f.top,
            wd,
            f.height,
        );
    }
    let line = |pts: &mut dyn Iterator<Item = (f64, f64)>, color: &str, width: f64| {
        c.set_stroke_style_str(color);
        c.set_line_width(width * dpr);
        c.begin_path();
        let mut first = true;
        for (x, y) in pts {
            if first {
                c.move_to(x, y);
                first = false;
            } else {
                c.line_to(x, y);
            }
        }
        c.stroke();
    };
    c.save();
    c.begin_path();
    c.rect(f.left, f.top, f.width, f.height);
    c.clip();
    let fps = fixed_points(app);
    let plot = [f.left, f.top, f.left + f.width, f.top + f.height];
    let mut placed = Vec::new();
    match gait {
        Gait::Walking => {
            for (n, fp) in fps.iter().enumerate() {
                let at = (f.px(fp.dx.unwrap_or(0.0)), f.py(fp.y));
                eigen(c, at, fp, &f, pal);
                marker(c, at, (fp, n + 1), pal, &plot, &mut placed);
            }
            // The live apexes, joined step to step.
            let pts: Vec<(f64, f64)> = app
                .section
                .iter()
                .map(|p| (f.px(p[0]), f.py(p[1])))
                .collect();
            line(&mut pts.iter().copied(), pal.left, 1.5);
            c.set_fill_style_str(pal.left);
            for (k, p) in pts.iter().enumerate() {
                let r = if k + 1 == pts.len() { 5.0 } else { 3.0 };
                c.begin_path();
                let _ = c.arc(p.0, p.1, r * dpr, 0.0, std::f64::consts::TAU);
                c.fill();
            }
        }
        Gait::Running => {
            // The diagonal, the graph of R, the fixed points on the diagonal.
            line(
                &mut [(f.x.0, f.x.0), (f.x.1, f.x.1)]
                    .into_iter()
                    .map(|(a, b)| (f.px(a), f.py(b))),
                pal.muted,
                1.0,
            );
            let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
            for &(y, next) in &rm.graph {
                match next {
                    Some(n) => runs
                        .last_mut()
                        .map(|r| r.push((f.px(y), f.py(n))))
                        .unwrap_or(()),
                    None => runs.push(Vec::new()),
                }
            }
            for r in runs.iter().filter(|r| r.len() > 1) {
                line(&mut r.iter().copied(), pal.ink, 2.0);
            }
            let ys: Vec<f64> = app.section.iter().map(|p| p[1]).collect();
            let stairs: Vec<(f64, f64)> = cobweb(&ys)
                .into_iter()
                .map(|p| (f.px(p[0]), f.py(p[1])))
                .collect();
            line(&mut stairs.iter().copied(), pal.right, 1.5);
            c.set_fill_style_str(pal.right);
            if let Some(p) = stairs.last() {
                c.begin_path();
                let _ = c.arc(p.0, p.1, 5.0 * dpr, 0.0, std::f64::consts::TAU);
                c.fill();
            }
            for (n, fp) in fps.iter().enumerate() {
                let at = (f.px(fp.y), f.py(fp.y));
                marker(c, at, (fp, n + 1), pal, &plot, &mut placed);
            }
        }
    }
    // The keyboard cursor.
    if let (Some((i, j)), Some(g)) = (rm.cursor, rm.grid()) {
        let s = g.state(i, j);
        let (x, y) = match gait {
            Gait::Walking => (f.px(s[0]), f.py(s[1])),
            Gait::Running => (f.px(s[1]), f.py(s[1])),
        };
        c.set_stroke_style_str(pal.right);
        c.set_line_width(2.0 * dpr);
        c.stroke_rect(x - 6.0 * dpr, y - 6.0 * dpr, 12.0 * dpr, 12.0 * dpr);
    }
    c.restore();
    match gait {
        Gait::Walking => {
            let (x, y) = (words::t("returnmap-axis-dx"), words::t("returnmap-axis-y"));
            axes(c, &f, pal, [&x, "Δx (m)"], [&y, "y (m)"])
        }
        Gait::Running => {
            let (x, y) = (
                words::t("returnmap-axis-yi"),
                words::t("returnmap-axis-next"),
            );
            axes(c, &f, pal, [&x, "y_i (m)"], [&y, "y_i+1 (m)"])
        }
    }
}
