//! The live plots (GRF per leg and their sum, Δy, ΔEk,x and ΔEp over a
//! scrolling window) and the steady-state stance pattern of the current fixed
//! point (the paper's figure 3), drawn with plotters on canvases.

use super::app::App;
use super::config;
use super::dom;
use super::theme::{rgb, Palette};
use crate::model::studies::analysis::StancePattern;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use web_sys::HtmlCanvasElement;

/// Makes the canvas's pixel size match its CSS size times the device pixel ratio.
pub fn fit_canvas(canvas: &HtmlCanvasElement) {
    let dpr = dom::dpr();
    let w = (canvas.client_width() as f64 * dpr).round().max(50.0) as u32;
    let h = (canvas.client_height() as f64 * dpr).round().max(50.0) as u32;
    if canvas.width() != w {
        canvas.set_width(w);
    }
    if canvas.height() != h {
        canvas.set_height(h);
    }
}

type Area = DrawingArea<CanvasBackend, Shift>;
type Fail = Box<dyn std::error::Error>;

fn font(px: f64, color: RGBColor) -> TextStyle<'static> {
    ("sans-serif", (px * dom::dpr()).round())
        .into_font()
        .color(&color)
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

/// One chart of one panel: axes, a y label, and the series drawn by `draw`.
fn chart<F>(
    area: &Area,
    pal: &Palette,
    x: (f64, f64),
    y: (f64, f64),
    x_desc: &str,
    y_desc: &str,
    draw: F,
) -> Result<(), Fail>
where
    F: FnOnce(
        &mut ChartContext<
            '_,
            CanvasBackend,
            Cartesian2d<
                plotters::coord::types::RangedCoordf64,
                plotters::coord::types::RangedCoordf64,
            >,
        >,
    ) -> Result<(), Fail>,
{
    let dpr = dom::dpr();
    let x_area = if x_desc.is_empty() { 22.0 } else { 36.0 };
    let mut ch = ChartBuilder::on(area)
        .margin((6.0 * dpr) as i32)
        .x_label_area_size((x_area * dpr) as i32)
        .y_label_area_size((52.0 * dpr) as i32)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)?;
    ch.configure_mesh()
        .x_labels(6)
        .y_labels(5)
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(font(11.0, rgb(pal.ink)))
        .axis_desc_style(font(12.0, rgb(pal.ink)))
        .axis_style(rgb(pal.ink))
        .light_line_style(rgb(pal.shade).mix(0.6))
        .bold_line_style(rgb(pal.shade))
        .draw()?;
    draw(&mut ch)?;
    Ok(())
}

fn legend(area: &Area, pal: &Palette, items: &[(&str, &str)]) -> Result<(), Fail> {
    let dpr = dom::dpr();
    let (w, _) = area.dim_in_pixel();
    let mut x = (60.0 * dpr) as i32;
    for (label, color) in items {
        let c = rgb(color);
        area.draw(&PathElement::new(
            vec![
                (x, (10.0 * dpr) as i32),
                (x + (16.0 * dpr) as i32, (10.0 * dpr) as i32),
            ],
            c.stroke_width((2.5 * dpr) as u32),
        ))?;
        area.draw(&Text::new(
            label.to_string(),
            (x + (20.0 * dpr) as i32, (4.0 * dpr) as i32),
            font(11.0, rgb(pal.ink)),
        ))?;
        x += ((label.len() as f64 * 7.0 + 34.0) * dpr) as i32;
        if x > w as i32 {
            break;
        }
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
    /// The canvas (for the PNG export).
    pub fn canvas(&self) -> &HtmlCanvasElement {
        &self.canvas
    }

    /// Draws the window of history.
    pub fn draw(&self, app: &App, pal: &Palette) -> Result<(), Fail> {
        fit_canvas(&self.canvas);
        let backend =
            CanvasBackend::with_canvas_object(self.canvas.clone()).ok_or("no canvas context")?;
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
        let rows = root.split_evenly((3, 1));
        let dpr = dom::dpr();
        let lw = |w: f64| (w * dpr).max(1.0) as u32;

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
        chart(&rows[0], pal, x, yr, "", "GRF [bw]", |ch| {
            ch.draw_series(LineSeries::new(fy_sum, rgb(pal.sum).stroke_width(lw(1.0))))?;
            ch.draw_series(LineSeries::new(
                grf(0, true),
                rgb(pal.left).stroke_width(lw(2.2)),
            ))?;
            ch.draw_series(LineSeries::new(
                grf(1, true),
                rgb(pal.right).stroke_width(lw(2.2)),
            ))?;
            ch.draw_series(DashedLineSeries::new(
                grf(0, false),
                (5.0 * dpr) as i32,
                (3.0 * dpr) as i32,
                rgb(pal.left).stroke_width(lw(1.5)),
            ))?;
            ch.draw_series(DashedLineSeries::new(
                grf(1, false),
                (5.0 * dpr) as i32,
                (3.0 * dpr) as i32,
                rgb(pal.right).stroke_width(lw(1.5)),
            ))?;
            Ok(())
        })?;
        legend(
            &rows[0],
            pal,
            &[
                ("Fy left", pal.left),
                ("Fy right", pal.right),
                ("Fy sum", pal.sum),
                ("Fx dashed", pal.muted),
            ],
        )?;

        // Vertical displacement relative to the landing height.
        let y_td = p.touchdown_height();
        let yr = span(h.iter().map(|s| s.state.pos.y - y_td), 0.02);
        chart(&rows[1], pal, x, yr, "", "Δy [m]", |ch| {
            ch.draw_series(LineSeries::new(
                h.iter().map(|s| (s.time, s.state.pos.y - y_td)),
                rgb(pal.ink).stroke_width(lw(2.0)),
            ))?;
            Ok(())
        })?;
        legend(&rows[1], pal, &[("Δy = y − l0 sin α0", pal.ink)])?;

        // Forward kinetic and potential energy, relative to the run's start.
        let (ek0, ep0) = run.energy_ref;
        let ekx = h.iter().map(|s| (s.time, s.energies.kinetic_x - ek0));
        let ep = h.iter().map(|s| (s.time, s.energies.potential - ep0));
        let yr = span(
            h.iter()
                .flat_map(|s| [s.energies.kinetic_x - ek0, s.energies.potential - ep0]),
            20.0,
        );
        chart(&rows[2], pal, x, yr, "time [s]", "ΔE [J]", |ch| {
            ch.draw_series(LineSeries::new(ekx, rgb(pal.series3).stroke_width(lw(2.0))))?;
            ch.draw_series(LineSeries::new(ep, rgb(pal.series4).stroke_width(lw(2.0))))?;
            Ok(())
        })?;
        legend(
            &rows[2],
            pal,
            &[("ΔEk,x", pal.series3), ("ΔEp", pal.series4)],
        )?;
        root.present()?;
        Ok(())
    }
}

/// The stance-pattern canvas.
pub struct PatternPlot {
    canvas: HtmlCanvasElement,
}

impl PatternPlot {
    /// On `#pattern`.
    pub fn attach() -> PatternPlot {
        PatternPlot {
            canvas: dom::by_id("pattern"),
        }
    }

    /// Draws `pattern` (or a note when there is none).
    pub fn draw(
        &self,
        pattern: Option<&StancePattern>,
        title: &str,
        pal: &Palette,
    ) -> Result<(), Fail> {
        fit_canvas(&self.canvas);
        let backend =
            CanvasBackend::with_canvas_object(self.canvas.clone()).ok_or("no canvas context")?;
        let root = backend.into_drawing_area();
        root.fill(&rgb(pal.background))?;
        let dpr = dom::dpr();
        let (top, body) = root.split_vertically((22.0 * dpr) as u32);
        top.draw(&Text::new(
            title.to_string(),
            ((8.0 * dpr) as i32, (4.0 * dpr) as i32),
            font(13.0, rgb(pal.ink)),
        ))?;
        let Some(pat) = pattern else {
            root.present()?;
            return Ok(());
        };
        let lw = |w: f64| (w * dpr).max(1.0) as u32;
        let rows = body.split_evenly((3, 1));
        let x = (0.0, 100.0);
        let pts = |v: &Vec<f64>| {
            pat.percent
                .iter()
                .copied()
                .zip(v.iter().copied())
                .collect::<Vec<_>>()
        };
        let shade =
            |ch: &mut ChartContext<'_, CanvasBackend, _>, y: (f64, f64)| -> Result<(), Fail> {
                ch.draw_series(pat.double_support.iter().map(|(a, b)| {
                    Rectangle::new([(*a, y.0), (*b, y.1)], rgb(pal.shade).filled())
                }))?;
                Ok(())
            };
        let yr = span(pat.fx.iter().chain(&pat.fy).copied(), 1.0);
        chart(&rows[0], pal, x, yr, "", "F [bw]", |ch| {
            shade(ch, yr)?;
            ch.draw_series(LineSeries::new(
                pts(&pat.fy),
                rgb(pal.right).stroke_width(lw(2.2)),
            ))?;
            ch.draw_series(LineSeries::new(
                pts(&pat.fx),
                rgb(pal.left).stroke_width(lw(2.2)),
            ))?;
            Ok(())
        })?;
        legend(&rows[0], pal, &[("Fy", pal.right), ("Fx", pal.left)])?;
        let yr = span(pat.dy.iter().chain(&pat.pendulum_dy).copied(), 0.02);
        chart(&rows[1], pal, x, yr, "", "Δy [m]", |ch| {
            shade(ch, yr)?;
            ch.draw_series(DashedLineSeries::new(
                pts(&pat.pendulum_dy),
                (6.0 * dpr) as i32,
                (4.0 * dpr) as i32,
                rgb(pal.muted).stroke_width(lw(1.8)),
            ))?;
            ch.draw_series(LineSeries::new(
                pts(&pat.dy),
                rgb(pal.ink).stroke_width(lw(2.2)),
            ))?;
            Ok(())
        })?;
        legend(
            &rows[1],
            pal,
            &[("Δy", pal.ink), ("inverted pendulum (dashed)", pal.muted)],
        )?;
        let yr = span(pat.d_ek_x.iter().chain(&pat.d_ep).copied(), 10.0);
        chart(&rows[2], pal, x, yr, "stance [%]", "ΔE [J]", |ch| {
            shade(ch, yr)?;
            ch.draw_series(LineSeries::new(
                pts(&pat.d_ek_x),
                rgb(pal.series3).stroke_width(lw(2.2)),
            ))?;
            ch.draw_series(LineSeries::new(
                pts(&pat.d_ep),
                rgb(pal.series4).stroke_width(lw(2.2)),
            ))?;
            Ok(())
        })?;
        legend(
            &rows[2],
            pal,
            &[("ΔEk,x", pal.series3), ("ΔEp", pal.series4)],
        )?;
        root.present()?;
        Ok(())
    }
}
