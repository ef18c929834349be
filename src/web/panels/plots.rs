//! The live plots (GRF per leg and their sum, Δy, ΔEk,x and ΔEp over a
//! scrolling window), drawn with plotters on a canvas, and the steady-state
//! stance pattern of the current fixed point (the paper's figure 3), drawn
//! by [`bslip::plot::draw_stance_pattern`] in the page's style.

use super::canvas::Canvas;
use super::panel::{Panel, View};
use crate::shell::dom;
use crate::shell::theme::{rgb, Palette};
use crate::state::app::{sample_key, App};
use crate::state::config;
use crate::state::redraw::{Key, Print};
use crate::state::words;
use bslip::plot::{has_room, label_count, text_size, tick_in};
use plotters::coord::Shift;
use plotters::prelude::*;
use web_sys::HtmlCanvasElement;

type Area = DrawingArea<Canvas, Shift>;
type Fail = Box<dyn std::error::Error>;

fn font(px: f64, color: RGBColor) -> TextStyle<'static> {
    bslip::plot::font((px * dom::dpr()).round()).color(&color)
}

/// Range of `values` padded by 10 %, at least `min_span` wide around their middle.
fn span<I: Iterator<Item = f64>>(values: I, min_span: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (-min_span / 2.0, min_span / 2.0);
    }
    let pad = 0.1 * (hi - lo);
    let (mut lo, mut hi) = (lo - pad, hi + pad);
    if hi - lo < min_span {
        let mid = 0.5 * (lo + hi);
        lo = mid - min_span / 2.0;
        hi = mid + min_span / 2.0;
    }
    (lo, hi)
}

/// One curve of a live plot: its points, colour, width (px) and dashing.
struct Curve {
    points: Vec<(f64, f64)>,
    color: &'static str,
    width: f64,
    dashed: bool,
}

fn curve(points: impl Iterator<Item = (f64, f64)>, color: &'static str, width: f64) -> Curve {
    Curve {
        points: points.collect(),
        color,
        width,
        dashed: false,
    }
}

fn dashed(points: impl Iterator<Item = (f64, f64)>, color: &'static str, width: f64) -> Curve {
    Curve {
        dashed: true,
        ..curve(points, color, width)
    }
}

/// One chart of one panel: axes, a y label, and the curves.
fn chart(
    area: &Area,
    pal: &Palette,
    (x, y): ((f64, f64), (f64, f64)),
    (x_desc, y_desc): (&str, &str),
    curves: &[Curve],
) -> Result<(), Fail> {
    let dpr = dom::dpr() * pal.scale;
    let x_area = if x_desc.is_empty() { 22.0 } else { 36.0 };
    // Margins, label areas and a plot (see bslip::plot::has_room).
    let room = |px: f64| (px * dpr) as u32;
    if !has_room(area, room(52.0 + 12.0 + 16.0), room(x_area + 12.0 + 16.0)) {
        return Ok(());
    }
    // As many time labels as fit (measured: the latest time is the
    // widest), and room right of the axis for half the last one.
    let labels = font(11.0 * pal.scale, rgb(pal.ink));
    let label_w = text_size(area, &format!("{:.1}", x.1), &labels).0;
    let plot_w = area.dim_in_pixel().0 as i32 - room(52.0 + 12.0) as i32;
    let plot_h = area.dim_in_pixel().1 as i32 - ((x_area + 12.0) * dpr) as i32;
    let label_h = text_size(area, "0", &labels).1;
    // The y axis's words only where they fit along it (rotated), else
    // none: the panel's legend names the curves.
    let desc_font = font(12.0 * pal.scale, rgb(pal.ink));
    let y_desc = if text_size(area, y_desc, &desc_font).0 <= plot_h {
        y_desc
    } else {
        ""
    };
    let mut ch = ChartBuilder::on(area)
        .margin((6.0 * dpr) as i32)
        .margin_right(((6.0 * dpr) as i32).max(label_w / 2 + 2))
        .x_label_area_size((x_area * dpr) as i32)
        .y_label_area_size((52.0 * dpr) as i32)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)?;
    // Tick labels in the language's numbers (plotters' own are "0.5").
    let lang = words::lang();
    let tick = |v: &f64| tick_in(lang, *v);
    ch.configure_mesh()
        .x_labels(label_count(plot_w, label_w, 6))
        .y_labels(label_count(plot_h, 2 * label_h, 5))
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(labels)
        .axis_desc_style(desc_font)
        .axis_style(rgb(pal.ink))
        // One light line between two labelled ones (plotters' default is
        // up to ten: each line is a stroke of its own to rasterise, and the
        // mesh was most of a redraw's strokes).
        .max_light_lines(1)
        .light_line_style(rgb(pal.shade).mix(0.6))
        .bold_line_style(rgb(pal.shade))
        .draw()?;
    for c in curves {
        let width = (c.width * dpr).max(pal.min_line * dom::dpr()).round();
        let style = rgb(c.color).stroke_width(width as u32);
        let points = c.points.iter().copied();
        if c.dashed {
            let (dash, gap) = ((5.0 * dpr) as i32, (3.0 * dpr) as i32);
            ch.draw_series(DashedLineSeries::new(points, dash, gap, style))?;
        } else {
            ch.draw_series(LineSeries::new(points, style))?;
        }
    }
    Ok(())
}

/// A chart's legend along its top, right of the y labels: each item a
/// stretch of its line and its label, as wide as the label measures in the
/// canvas's font; an item that does not fit on the line goes to the next.
fn legend(area: &Area, pal: &Palette, items: &[(&str, &str)]) -> Result<(), Fail> {
    let dpr = dom::dpr() * pal.scale;
    let right = area.dim_in_pixel().0 as i32;
    let style = font(11.0 * pal.scale, rgb(pal.ink));
    let px = |v: f64| (v * dpr) as i32;
    let (mut x, mut y) = (px(60.0), 0);
    for (label, color) in items {
        let item = px(20.0) + text_size(area, label, &style).0;
        if x > px(60.0) && x + item > right {
            (x, y) = (px(60.0), y + px(14.0));
        }
        if x + item > right {
            break;
        }
        area.draw(&PathElement::new(
            vec![(x, y + px(10.0)), (x + px(16.0), y + px(10.0))],
            rgb(color).stroke_width(px(2.5) as u32),
        ))?;
        area.draw(&Text::new(
            label.to_string(),
            (x + px(20.0), y + px(4.0)),
            style.clone(),
        ))?;
        x += item + px(14.0);
    }
    Ok(())
}

/// The live plots canvas.
pub struct LivePlots {
    canvas: HtmlCanvasElement,
}

impl LivePlots {
    /// On `#plots`.
    pub fn attach() -> LivePlots {
        LivePlots {
            canvas: dom::by_id("plots"),
        }
    }
}

/// While the workers fill a map, new samples are drawn at most this often
/// (ms): the plots' drawing and rasterising are the largest part of a
/// frame's main-thread time, and the workers share the cores with it.
const WAIT_WHILE_FILLING_MS: f64 = 50.0;

impl Panel for LivePlots {
    fn name(&self) -> &'static str {
        "plots"
    }

    fn canvas(&self) -> &HtmlCanvasElement {
        &self.canvas
    }

    fn key(&self, view: &View<'_>) -> Key {
        let app = view.app;
        let run = app.run.as_ref();
        let mut now = Print::default().b(app.choices.present);
        if let Some(p) = app.params {
            now = now.fs(&[p.alpha0_deg(), p.stiffness(), p.energy()]);
        }
        if let Some(r) = run {
            now = now.fs(&[r.energy_zero.kinetic_x, r.energy_zero.potential]);
        }
        let mut soon = Print::default()
            .opt(run.map(|r| r.sim.time()))
            .u(app.history.len() as u64);
        for s in [app.history.front(), app.history.back()]
            .into_iter()
            .flatten()
        {
            soon = soon.fs(&sample_key(s));
        }
        let busy = view.busy.map || view.busy.basin;
        Key::with_soon(now, soon, if busy { WAIT_WHILE_FILLING_MS } else { 0.0 })
    }

    fn draw(&mut self, view: &View<'_>) -> Result<(), String> {
        self.draw_plots(view.app, view.pal)
            .map_err(|e| e.to_string())
    }
}

impl LivePlots {
    /// Draws the window of history.
    fn draw_plots(&self, app: &App, pal: &Palette) -> Result<(), Fail> {
        let backend = Canvas::on(&self.canvas).ok_or("no canvas context")?;
        let root = backend.into_drawing_area();
        root.fill(&rgb(pal.background))?;
        let (Some(p), Some(run)) = (app.params, app.run.as_ref()) else {
            return Ok(());
        };
        let now = run.sim.time();
        // The last PLOT_WINDOW seconds of simulated time.
        let x = (now - config::PLOT_WINDOW, now.max(1e-6));
        let bw = p.body_weight();
        let h = &app.history;
        // The presentation layout: the forces alone, over the whole canvas.
        let present = app.choices.present;
        // Three plots stacked, or side by side on a wide, low canvas (the
        // first screen's row under the stage), each with its time axis.
        let (cw, chh) = root.dim_in_pixel();
        let side_by_side = !present && cw as f64 > 2.2 * chh as f64;
        let rows = root.split_evenly(match (present, side_by_side) {
            (true, _) => (1, 1),
            (false, true) => (1, 3),
            (false, false) => (3, 1),
        });

        // Ground reaction forces in body weights.
        let grf = |i: usize, vertical: bool| {
            h.iter()
                .map(move |s| (s.time, if vertical { s.grf[i].y } else { s.grf[i].x } / bw))
        };
        let fy_sum = h.iter().map(|s| (s.time, (s.grf[0].y + s.grf[1].y) / bw));
        let yr = span(
            h.iter().flat_map(|s| {
                [
                    s.grf[0].x / bw,
                    s.grf[1].x / bw,
                    (s.grf[0].y + s.grf[1].y) / bw,
                ]
            }),
            1.6,
        );
        let yr = (yr.0.min(-0.4), yr.1.max(1.4));
        let forces = [
            curve(fy_sum, pal.sum, 1.0),
            curve(grf(0, true), pal.left, 2.2),
            curve(grf(1, true), pal.right, 2.2),
            dashed(grf(0, false), pal.left, 1.5),
            dashed(grf(1, false), pal.right, 1.5),
        ];
        let time = words::t("plot-time-axis");
        let x_desc = if present || side_by_side {
            time.as_str()
        } else {
            ""
        };
        chart(
            &rows[0],
            pal,
            (x, yr),
            (x_desc, &words::t("plot-grf-axis")),
            &forces,
        )?;
        let (left, right, sum, fx) = (
            words::t("plot-fy-left"),
            words::t("plot-fy-right"),
            words::t("plot-fy-sum"),
            words::t("plot-fx-dashed"),
        );
        legend(
            &rows[0],
            pal,
            &[
                (left.as_str(), pal.left),
                (right.as_str(), pal.right),
                (sum.as_str(), pal.sum),
                (fx.as_str(), pal.muted),
            ],
        )?;
        if present {
            return Ok(root.present()?);
        }

        // Vertical displacement relative to the landing height.
        let y_td = p.touchdown_height();
        let yr = span(h.iter().map(|s| s.state.pos.y - y_td), 0.02);
        let dy = [curve(
            h.iter().map(|s| (s.time, s.state.pos.y - y_td)),
            pal.ink,
            2.0,
        )];
        chart(
            &rows[1],
            pal,
            (x, yr),
            (x_desc, &words::t("plot-dy-axis")),
            &dy,
        )?;
        legend(
            &rows[1],
            pal,
            &[(words::t("plot-dy-legend").as_str(), pal.ink)],
        )?;

        // Forward kinetic and potential energy, relative to the run's start.
        let (ek0, ep0) = (run.energy_zero.kinetic_x, run.energy_zero.potential);
        let ekx = h.iter().map(|s| (s.time, s.energies.kinetic_x - ek0));
        let ep = h.iter().map(|s| (s.time, s.energies.potential - ep0));
        let yr = span(
            h.iter()
                .flat_map(|s| [s.energies.kinetic_x - ek0, s.energies.potential - ep0]),
            20.0,
        );
        let energies = [curve(ekx, pal.series3, 2.0), curve(ep, pal.series4, 2.0)];
        chart(
            &rows[2],
            pal,
            (x, yr),
            (&time, &words::t("plot-energy-axis")),
            &energies,
        )?;
        legend(
            &rows[2],
            pal,
            &[("ΔEk,x", pal.series3), ("ΔEp", pal.series4)],
        )?;
        root.present()?;
        Ok(())
    }
}
