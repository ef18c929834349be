//! A bifurcation diagram: one quantity of a gait (y*, the speed, |λ|max)
//! against the varied parameter along one or more branches, stable parts
//! solid and unstable parts dashed, each change marked and labelled. The
//! caller turns a `model::studies::continuation::Branch` into plain lines
//! and marks (the CLI's `bslip figure bifurcation`, later the page).

use super::layout::{font, has_room, label_count, text_size, tick_in, DrawResult, Ticks};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One branch as a line of (x, y, stable) points, in the order followed.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchLine {
    /// The points: the parameter (as shown), the quantity, stability.
    pub points: Vec<(f64, f64, bool)>,
    /// Its name in the legend.
    pub label: String,
}

/// A change on a branch: where, and its short label (`NS`, `PD`, …).
#[derive(Clone, Debug, PartialEq)]
pub struct ChangeMark {
    /// The parameter (as shown).
    pub x: f64,
    /// The quantity.
    pub y: f64,
    /// The label drawn beside the mark.
    pub label: String,
}

/// What a bifurcation diagram shows.
#[derive(Clone, Debug, PartialEq)]
pub struct BifurcationPlot {
    /// The caption.
    pub title: String,
    /// The horizontal axis (the varied parameter, with its unit).
    pub x_label: String,
    /// The vertical axis (the quantity, with its unit).
    pub y_label: String,
    /// The branches.
    pub lines: Vec<BranchLine>,
    /// The changes.
    pub marks: Vec<ChangeMark>,
    /// The legend's words for a stable and an unstable branch (the CLI's
    /// `stable`, `unstable`; the page's in its language).
    pub keys: [String; 2],
}

/// Colours and size of a diagram: the CLI's (the default) or a page theme's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BifurcationStyle {
    /// The background.
    pub background: RGBColor,
    /// Text, axes, marks.
    pub ink: RGBColor,
    /// The colours of successive branches.
    pub lines: [RGBColor; 4],
    /// Text, lines and marks relative to the CLI's (device pixels per px).
    pub scale: f64,
    /// The tick labels' numbers.
    pub ticks: Ticks,
}

impl Default for BifurcationStyle {
    /// Black on white at 1 px per px, as `bslip figure bifurcation`.
    fn default() -> Self {
        BifurcationStyle {
            background: WHITE,
            ink: BLACK,
            lines: [
                RGBColor(31, 90, 160),
                RGBColor(200, 90, 20),
                RGBColor(40, 140, 60),
                RGBColor(120, 60, 150),
            ],
            scale: 1.0,
            ticks: Ticks::Plotters,
        }
    }
}

/// Where the plot lies in the drawing area: its pixel columns and the
/// parameter range they span (to turn a click into a parameter value).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlotFrame {
    /// The plot's left and right pixel columns.
    pub columns: (i32, i32),
    /// The parameter at those columns.
    pub x: (f64, f64),
    /// The plot's top and bottom pixel rows.
    pub rows: (i32, i32),
    /// The quantity at those rows.
    pub y: (f64, f64),
}

impl PlotFrame {
    /// The parameter at pixel column `px` (None outside the plot).
    pub fn value_at(&self, px: f64) -> Option<f64> {
        let (a, b) = (self.columns.0 as f64, self.columns.1 as f64);
        (b > a && (a..=b).contains(&px))
            .then(|| self.x.0 + (px - a) / (b - a) * (self.x.1 - self.x.0))
    }
}

/// The least room (px): label areas, margins, caption, some plot.
const ROOM: (u32, u32) = (56 + 16 + 24, 40 + 16 + 24 + 24);

/// Runs of points of equal stability, each run including the first point
/// of the next so that the line is unbroken.
fn runs(points: &[(f64, f64, bool)]) -> Vec<(bool, Vec<(f64, f64)>)> {
    let mut out: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
    for (i, &(x, y, stable)) in points.iter().enumerate() {
        match out.last_mut() {
            Some((s, run)) if *s == stable => run.push((x, y)),
            _ => {
                let mut run = Vec::new();
                if i > 0 {
                    run.push((points[i - 1].0, points[i - 1].1));
                }
                run.push((x, y));
                out.push((stable, run));
            }
        }
    }
    out
}

/// Draws the diagram into `area` as the CLI does.
pub fn draw_bifurcation<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    plot: &BifurcationPlot,
) -> DrawResult<DB> {
    draw_bifurcation_styled(area, plot, &BifurcationStyle::default(), None).map(|_| ())
}

/// Draws the diagram into `area` in `style`, with the current point
/// `current` (x, y) ringed; where the plot lies, if it was drawn. The
/// legend (the branches, stable solid, unstable dashed) is laid out by
/// hand along the plot's top (plotters' series labels parse a font name,
/// which would put Unicode case tables into the page's wasm).
pub fn draw_bifurcation_styled<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    plot: &BifurcationPlot,
    style: &BifurcationStyle,
    current: Option<(f64, f64)>,
) -> Result<Option<PlotFrame>, DrawingAreaErrorKind<DB::ErrorType>> {
    let s = style.scale;
    let px = |v: f64| (v * s).round() as i32;
    area.fill(&style.background)?;
    if !has_room(area, (ROOM.0 as f64 * s) as u32, (ROOM.1 as f64 * s) as u32) {
        return Ok(None);
    }
    let all = plot
        .lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| (p.0, p.1)));
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (x, y) in all
        .chain(plot.marks.iter().map(|m| (m.x, m.y)))
        .chain(current)
    {
        if x.is_finite() && y.is_finite() {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    if !x0.is_finite() {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    let pad = |a: f64, b: f64| 0.05 * (b - a).abs().max(1e-9);
    let (padx, pady) = (pad(x0, x1), pad(y0, y1));
    // The legend's row above the plot.
    let legend_h = px(18.0);
    let ink = style.ink;
    let caption = font(16.0 * s).color(&ink);
    let mut chart = ChartBuilder::on(area)
        .caption(&plot.title, caption)
        .margin(px(12.0))
        .margin_top(px(12.0) + legend_h)
        .x_label_area_size(px(40.0))
        .y_label_area_size(px(56.0))
        .build_cartesian_2d((x0 - padx)..(x1 + padx), (y0 - pady)..(y1 + pady))?;
    // As many tick labels as fit (measured: a label like "30.0" and its
    // gap), along each axis.
    let tick_font = font(12.0 * s).color(&ink);
    let (cols, rows) = chart.plotting_area().get_pixel_range();
    let tick_w = text_size(area, "00.00", &tick_font).0;
    let tick_h = text_size(area, "0", &tick_font).1;
    let mut mesh = chart.configure_mesh();
    let local = |v: &f64| match style.ticks {
        Ticks::In(lang) => tick_in(lang, *v),
        Ticks::Plotters => String::new(), // not a formatter then
    };
    if let Ticks::In(_) = style.ticks {
        mesh.x_label_formatter(&local).y_label_formatter(&local);
    }
    mesh.disable_mesh()
        .x_labels(label_count(cols.end - cols.start, tick_w, 10))
        .y_labels(label_count(rows.end - rows.start, 2 * tick_h, 10))
        .x_desc(plot.x_label.as_str())
        .y_desc(plot.y_label.as_str())
        .label_style(font(12.0 * s).color(&ink))
        .axis_desc_style(font(13.0 * s).color(&ink))
        .axis_style(ink)
        .draw()?;
    for (i, line) in plot.lines.iter().enumerate() {
        let color = style.lines[i % style.lines.len()];
        for (stable, run) in runs(&line.points) {
            if stable {
                chart.draw_series(LineSeries::new(run, color.stroke_width(px(2.0) as u32)))?;
            } else {
                chart.draw_series(DashedLineSeries::new(
                    run,
                    px(6.0),
                    px(4.0),
                    color.stroke_width(px(1.0).max(1) as u32),
                ))?;
            }
        }
    }
    // Each mark's label right of it, or left where it would cross the
    // plot's right edge; a label that would overlap one already placed
    // (two changes at nearly the same point) is left out, its dot stays.
    let (cols, rows) = chart.plotting_area().get_pixel_range();
    let mark_font = font(13.0 * s).color(&ink);
    let mut placed: Vec<(i32, i32, i32, i32)> = Vec::new();
    for m in &plot.marks {
        let (tw, th) = text_size(area, &m.label, &mark_font);
        let (mx, my) = chart.backend_coord(&(m.x, m.y));
        let right = mx + px(6.0);
        let dx = if right + tw > cols.end {
            -px(6.0) - tw
        } else {
            px(6.0)
        };
        let (x0, y0) = (mx + dx, (my - px(16.0)).max(rows.start));
        let rect = (x0, y0, x0 + tw, y0 + th);
        let clear = !placed
            .iter()
            .any(|r| rect.0 < r.2 && r.0 < rect.2 && rect.1 < r.3 && r.1 < rect.3);
        let dot = EmptyElement::at((m.x, m.y)) + Circle::new((0, 0), px(4.0), ink.filled());
        chart.draw_series(std::iter::once(dot))?;
        if clear && x0 >= cols.start {
            placed.push(rect);
            area.draw(&Text::new(m.label.clone(), (x0, y0), mark_font.clone()))?;
        }
    }
    if let Some(c) = current {
        let ring =
            EmptyElement::at(c) + Circle::new((0, 0), px(7.0), ink.stroke_width(px(2.0) as u32));
        chart.draw_series(std::iter::once(ring))?;
    }
    // The legend: each branch's colour, then the stable and unstable keys.
    let mut keys: Vec<(String, RGBColor, bool)> = plot
        .lines
        .iter()
        .enumerate()
        .filter(|(_, l)| !l.label.is_empty())
        .map(|(i, l)| (l.label.clone(), style.lines[i % style.lines.len()], true))
        .collect();
    keys.push((plot.keys[0].clone(), ink, true));
    keys.push((plot.keys[1].clone(), ink, false));
    let label_font = font(12.0 * s).color(&ink);
    // In the top margin, above the caption (a centred caption and the
    // legend at the left would overlap on a narrow canvas).
    let (mut x, y) = (cols.start, px(12.0) / 2);
    for (label, color, solid) in keys {
        let w = px(20.0) + text_size(area, &label, &label_font).0;
        if x + w > cols.end {
            break;
        }
        let yl = y + legend_h / 2;
        if solid {
            area.draw(&PathElement::new(
                vec![(x, yl), (x + px(16.0), yl)],
                color.stroke_width(px(2.0) as u32),
            ))?;
        } else {
            for (a, b) in [(0.0, 6.0), (10.0, 16.0)] {
                area.draw(&PathElement::new(
                    vec![(x + px(a), yl), (x + px(b), yl)],
                    color.stroke_width(px(1.0).max(1) as u32),
                ))?;
            }
        }
        area.draw(&Text::new(
            label,
            (x + px(20.0), yl - px(7.0)),
            label_font.clone(),
        ))?;
        x += w + px(12.0);
    }
    Ok(Some(PlotFrame {
        columns: (cols.start, cols.end),
        x: (x0 - padx, x1 + padx),
        rows: (rows.start, rows.end),
        y: (y1 + pady, y0 - pady),
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_split_by_stability_and_stay_joined() {
        let pts = [
            (0.0, 0.0, true),
            (1.0, 1.0, true),
            (2.0, 2.0, false),
            (3.0, 3.0, false),
            (4.0, 4.0, true),
        ];
        let r = runs(&pts);
        assert_eq!(r.len(), 3);
        assert_eq!(r[0], (true, vec![(0.0, 0.0), (1.0, 1.0)]));
        assert_eq!(r[1], (false, vec![(1.0, 1.0), (2.0, 2.0), (3.0, 3.0)]));
        assert_eq!(r[2], (true, vec![(3.0, 3.0), (4.0, 4.0)]));
    }
}

#[cfg(test)]
mod frame_tests {
    use super::*;

    #[test]
    fn a_pixel_column_of_the_plot_is_a_parameter_value() {
        let f = PlotFrame {
            columns: (100, 300),
            x: (10.0, 20.0),
            rows: (0, 100),
            y: (1.0, 0.0),
        };
        assert_eq!(f.value_at(100.0), Some(10.0));
        assert_eq!(f.value_at(200.0), Some(15.0));
        assert_eq!(f.value_at(300.0), Some(20.0));
        assert_eq!(f.value_at(99.0), None);
        assert_eq!(f.value_at(301.0), None);
    }
}
