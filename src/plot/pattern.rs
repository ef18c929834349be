//! The stance pattern of the paper's figure 3, one implementation for the
//! CLI's SVG and the page's canvas: three panels — Fx and Fy; Δy with the
//! inverted pendulum's Δy dashed; ΔEk,x and ΔEp — double supports shaded.
//! A [`PatternStyle`] says what differs: colours (the page's themes), the
//! size of fonts and lines (device pixels), and the x axis (time since
//! touchdown, or % of stance). Its default is the CLI's figure.

use super::layout::{
    fit_words, font, has_room, label_count, text_size, tick_in, DrawResult, Ticks,
};
use crate::model::studies::analysis::StancePattern;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Horizontal GRF, forward kinetic energy.
pub const COLOR_X: RGBColor = RGBColor(31, 119, 180);
/// Vertical GRF, potential energy, COM height.
pub const COLOR_Y: RGBColor = RGBColor(214, 39, 40);
/// The inverted pendulum's Δy (dashed).
pub const COLOR_PENDULUM: RGBColor = RGBColor(90, 90, 90);
/// Double-support shading.
pub const COLOR_DOUBLE_SUPPORT: RGBColor = RGBColor(225, 225, 225);

/// Common axis ranges of several stance patterns, so that panels compare.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StanceAxes {
    /// Longest stance (s): the time axis of every column.
    pub time_max: f64,
    /// GRF range (body weights).
    pub force: (f64, f64),
    /// Δy range (m).
    pub dy: (f64, f64),
    /// Energy-change range (J).
    pub energy: (f64, f64),
}

impl StanceAxes {
    /// Ranges that hold every pattern of `patterns`, with a margin.
    pub fn fit(patterns: &[&StancePattern]) -> StanceAxes {
        let range = |f: &dyn Fn(&StancePattern) -> Vec<f64>| {
            let (lo, hi) = patterns
                .iter()
                .flat_map(|p| f(p))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v), hi.max(v))
                });
            let pad = 0.08 * (hi - lo).max(1e-9);
            (lo - pad, hi + pad)
        };
        StanceAxes {
            time_max: patterns
                .iter()
                .map(|p| p.stance_time)
                .fold(0.0, f64::max)
                .max(1e-6),
            force: range(&|p| p.fx.iter().chain(&p.fy).copied().collect()),
            dy: range(&|p| p.dy.iter().chain(&p.pendulum_dy).copied().collect()),
            energy: range(&|p| p.d_ek_x.iter().chain(&p.d_ep).copied().collect()),
        }
    }
}

/// The x axis of a stance pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StanceX {
    /// Seconds since touchdown, to the longest stance of the figure.
    Time,
    /// Per cent of the stance, 0 to 100.
    Percent,
}

/// The colours of a stance pattern.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatternColors {
    /// Background (the legend's, lightened).
    pub background: RGBColor,
    /// Text, axes; the zero line and the legend's border, lightened.
    pub ink: RGBColor,
    /// Fx.
    pub fx: RGBColor,
    /// Fy.
    pub fy: RGBColor,
    /// Δy.
    pub dy: RGBColor,
    /// The inverted pendulum's Δy.
    pub pendulum: RGBColor,
    /// ΔEk,x.
    pub kinetic: RGBColor,
    /// ΔEp.
    pub potential: RGBColor,
    /// Double-support shading.
    pub double_support: RGBColor,
    /// Grid lines (none when `None`).
    pub grid: Option<RGBColor>,
}

/// How a stance pattern is drawn; [`PatternStyle::default`] is the CLI's
/// `bslip figure 3`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatternStyle {
    /// Colours.
    pub colors: PatternColors,
    /// Device pixels per pixel of the default: multiplies every font size,
    /// margin, label area, line width and dash.
    pub scale: f64,
    /// The x axis.
    pub x: StanceX,
    /// The tick labels' numbers.
    pub ticks: Ticks,
}

impl Default for PatternStyle {
    fn default() -> PatternStyle {
        PatternStyle {
            colors: PatternColors {
                background: WHITE,
                ink: BLACK,
                fx: COLOR_X,
                fy: COLOR_Y,
                dy: COLOR_Y,
                pendulum: COLOR_PENDULUM,
                kinetic: COLOR_X,
                potential: COLOR_Y,
                double_support: COLOR_DOUBLE_SUPPORT,
                grid: None,
            },
            scale: 1.0,
            x: StanceX::Time,
            ticks: Ticks::Plotters,
        }
    }
}

impl PatternStyle {
    /// `px` pixels, scaled, rounded to whole device pixels.
    fn px(&self, px: f64) -> i32 {
        (px * self.scale).round() as i32
    }

    /// A line `px` wide, scaled (at least one device pixel).
    fn line(&self, px: f64) -> u32 {
        (px * self.scale).round().max(1.0) as u32
    }

    /// The label font at `px` pixels, scaled, in ink.
    pub fn font(&self, px: f64) -> TextStyle<'static> {
        font(px * self.scale).color(&self.colors.ink)
    }
}

/// One series of a panel: legend label, short label, values, colour, dashed.
type Series<'a> = (&'a str, &'a str, &'a [f64], RGBColor, bool);

/// The legend of a panel in its upper right corner, laid out as plotters'
/// series labels: a box (background, border) holding each series' label
/// after a stretch of its line (`keys`: label, short label, line, length of
/// the stretch). Its labels are measured by the backend's text estimate;
/// where they do not fit the plot's width, the short labels; where those do
/// not either, no legend. Drawn here rather than by plotters, whose series
/// labels parse a default font name and so carry Unicode case tables into
/// the page's wasm.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    keys: &[(&str, &str, ShapeStyle, i32)],
    style: &PatternStyle,
) -> DrawResult<DB> {
    let font = style.font(11.0);
    let size = font.font.get_size();
    // Lines 1.25 font sizes apart, as plotters' multi-line text.
    let line_y = |i: usize| (i as f64 * size * 1.25).round() as i32;
    let (margin, key_area, inset) = (style.px(10.0), style.px(30.0), style.px(5.0));
    let (room_w, room_h) = (area.dim_in_pixel().0 as i32, area.dim_in_pixel().1 as i32);
    let (mut long, mut brief) = (0, 0);
    for (l, b, _, _) in keys {
        long = long.max(text_size(area, l, &font).0);
        brief = brief.max(text_size(area, b, &font).0);
    }
    let extra = key_area + 2 * margin + 2 * inset;
    let short = long + extra > room_w;
    let w = if short { brief } else { long } + key_area + 2 * margin;
    let h = line_y(keys.len().saturating_sub(1)) + size.round() as i32 + 2 * margin;
    if w + 2 * inset > room_w || h + 2 * inset > room_h {
        return Ok(());
    }
    let (x, y) = (room_w - w - inset, inset);
    let corners = [(x, y), (x + w, y + h)];
    let c = &style.colors;
    area.draw(&Rectangle::new(corners, c.background.mix(0.8).filled()))?;
    area.draw(&Rectangle::new(corners, c.ink.mix(0.3)))?;
    let (tx, ty) = (x + key_area + margin, y + margin);
    for (i, (long, brief, _, _)) in keys.iter().enumerate() {
        let label = if short { *brief } else { *long };
        area.draw(&Text::new(label, (tx, ty + line_y(i)), &font))?;
    }
    for (i, (_, _, line, length)) in keys.iter().enumerate() {
        let (kx, ky) = (x + margin, ty + line_y(i) + (size / 2.0) as i32);
        area.draw(&PathElement::new(vec![(kx, ky), (kx + length, ky)], *line))?;
    }
    Ok(())
}

/// One column of figure 3: the stance pattern of one solution in three
/// panels — Fx and Fy; Δy with the inverted pendulum's Δy dashed; ΔEk,x and
/// ΔEp — over the time since touchdown (or % of stance), double supports
/// shaded, under `title`.
pub fn draw_stance_pattern<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pattern: &StancePattern,
    title: &str,
    axes: &StanceAxes,
    style: &PatternStyle,
) -> DrawResult<DB> {
    draw_stance_pattern_labelled(area, pattern, title, axes, style, &PatternLabels::ENGLISH)
}

/// The words of a stance pattern's axes and legends: the page gives its
/// language's (the catalogue's `pattern-axis-*`, `pattern-pendulum`,
/// docs/translating.md); symbols (Fx, Fy, Δy, ΔEk,x, ΔEp) stay.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatternLabels<'a> {
    /// The x axis over time: "time since touchdown (s)".
    pub time: &'a str,
    /// The x axis over % stance: "stance (%)".
    pub stance: &'a str,
    /// The force chart's y axis: "GRF (bw)".
    pub grf: &'a str,
    /// The height chart's y axis: "Δy (m)".
    pub dy: &'a str,
    /// The energy chart's y axis: "ΔE (J)".
    pub energy: &'a str,
    /// The legend of the rigid leg's Δy: "inverted pendulum".
    pub pendulum: &'a str,
    /// The same, short, where the long one does not fit: "pendulum".
    pub pendulum_short: &'a str,
}

impl PatternLabels<'static> {
    /// The CLI's (and the English page's) words.
    pub const ENGLISH: PatternLabels<'static> = PatternLabels {
        time: "time since touchdown (s)",
        stance: "stance (%)",
        grf: "GRF (bw)",
        dy: "Δy (m)",
        energy: "ΔE (J)",
        pendulum: "inverted pendulum",
        pendulum_short: "pendulum",
    };
}

/// [`draw_stance_pattern`] with the axes' and legends' words `labels`.
pub fn draw_stance_pattern_labelled<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pattern: &StancePattern,
    title: &str,
    axes: &StanceAxes,
    style: &PatternStyle,
    labels: &PatternLabels,
) -> DrawResult<DB> {
    let c = &style.colors;
    let title_font = style.font(16.0);
    let room = area.dim_in_pixel().0 as i32 - style.px(8.0);
    let title = fit_words(area, title, &title_font, room).unwrap_or_default();
    let area = area.titled(&title, title_font)?;
    // Three charts, each with its margins, label areas and a plot.
    let (chart_w, chart_h) = (
        style.px(48.0 + 12.0 + 14.0 + 16.0),
        style.px(36.0 + 12.0 + 16.0),
    );
    if !has_room(&area, chart_w as u32, 3 * chart_h as u32) {
        return Ok(());
    }
    let panels = area.split_evenly((3, 1));
    let (xs, x_max, x_desc, ds): (&[f64], f64, &str, Vec<(f64, f64)>) = match style.x {
        StanceX::Time => (
            &pattern.time,
            axes.time_max,
            labels.time,
            pattern
                .double_support
                .iter()
                .map(|(a, b)| {
                    (
                        a / 100.0 * pattern.stance_time,
                        b / 100.0 * pattern.stance_time,
                    )
                })
                .collect(),
        ),
        StanceX::Percent => (
            &pattern.percent,
            100.0,
            labels.stance,
            pattern.double_support.clone(),
        ),
    };
    let x_end = match style.x {
        StanceX::Time => pattern.stance_time,
        StanceX::Percent => 100.0,
    };
    let specs: [(&str, (f64, f64), [Series; 2]); 3] = [
        (
            labels.grf,
            axes.force,
            [
                ("Fx", "Fx", &pattern.fx, c.fx, false),
                ("Fy", "Fy", &pattern.fy, c.fy, false),
            ],
        ),
        (
            labels.dy,
            axes.dy,
            [
                ("Δy", "Δy", &pattern.dy, c.dy, false),
                (
                    labels.pendulum,
                    labels.pendulum_short,
                    &pattern.pendulum_dy,
                    c.pendulum,
                    true,
                ),
            ],
        ),
        (
            labels.energy,
            axes.energy,
            [
                ("ΔEk,x", "ΔEk,x", &pattern.d_ek_x, c.kinetic, false),
                ("ΔEp", "ΔEp", &pattern.d_ep, c.potential, false),
            ],
        ),
    ];
    let width = style.line(2.0);
    // As many x labels as fit (measured: the widest, "100" or the longest
    // time), and room right of the axis for half the last one.
    let widest = match style.x {
        StanceX::Time => format!("{x_max:.2}"),
        StanceX::Percent => "100".to_string(),
    };
    let label_w = text_size(&area, &widest, &style.font(11.0)).0;
    let plot_w = area.dim_in_pixel().0 as i32 - style.px(48.0 + 12.0);
    let x_labels = label_count(plot_w, label_w, 5);
    for (panel, (desc, range, series)) in panels.iter().zip(specs) {
        let mut builder = ChartBuilder::on(panel);
        let right = style.px(6.0).max(label_w / 2 + style.px(2.0));
        builder
            .margin(style.px(6.0))
            .margin_right(right)
            .x_label_area_size(style.px(36.0))
            .y_label_area_size(style.px(48.0));
        let mut chart = builder.build_cartesian_2d(0.0..x_max, range.0..range.1)?;
        let mut mesh = chart.configure_mesh();
        match c.grid {
            Some(g) => mesh.bold_line_style(g).light_line_style(g.mix(0.6)),
            None => mesh.disable_mesh(),
        };
        let whole = |v: &f64| format!("{v:.0}");
        if style.x == StanceX::Percent {
            mesh.x_label_formatter(&whole);
        }
        let local = |v: &f64| match style.ticks {
            Ticks::In(lang) => tick_in(lang, *v),
            Ticks::Plotters => String::new(), // not a formatter then
        };
        if let Ticks::In(_) = style.ticks {
            mesh.y_label_formatter(&local);
            if style.x == StanceX::Time {
                mesh.x_label_formatter(&local);
            }
        }
        // The axis titles in the words that fit, centred on the plot: x
        // within the panel's width less the y labels (less the room right
        // of the plot), y within the plot's height.
        let (w, h) = panel.dim_in_pixel();
        let desc_font = style.font(12.0);
        let x_room = w as i32 - style.px(54.0) + right;
        let y_room = h as i32 - style.px(48.0);
        mesh.x_desc(fit_words(panel, x_desc, &desc_font, x_room).unwrap_or_default())
            .y_desc(fit_words(panel, desc, &desc_font, y_room).unwrap_or_default())
            .x_labels(x_labels)
            .y_labels(5)
            .label_style(style.font(11.0))
            .axis_desc_style(desc_font)
            .axis_style(c.ink)
            .draw()?;
        chart.draw_series(ds.iter().map(|&(a, b)| {
            Rectangle::new([(a, range.0), (b, range.1)], c.double_support.filled())
        }))?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (x_end, 0.0)],
            c.ink.mix(0.3),
        )))?;
        let mut keys = Vec::new();
        for (label, short, values, color, dashed) in series {
            let points = xs.iter().copied().zip(values.iter().copied());
            let line = color.stroke_width(width);
            if dashed {
                let (dash, gap) = (style.px(6.0) as u32, style.px(4.0) as u32);
                chart.draw_series(DashedLineSeries::new(points, dash, gap, line))?;
            } else {
                chart.draw_series(LineSeries::new(points, line))?;
            }
            keys.push((
                label,
                short,
                line,
                style.px(if dashed { 8.0 } else { 16.0 }),
            ));
        }
        draw_legend(&chart.plotting_area().strip_coord_spec(), &keys, style)?;
    }
    Ok(())
}

/// The paper's figure 3: one column per (label, pattern), on common axes,
/// in the default style.
pub fn draw_stance_patterns<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    columns: &[(&str, &StancePattern)],
) -> DrawResult<DB> {
    let style = PatternStyle::default();
    area.fill(&style.colors.background)?;
    if columns.is_empty() {
        return Ok(());
    }
    let patterns: Vec<&StancePattern> = columns.iter().map(|(_, p)| *p).collect();
    let axes = StanceAxes::fit(&patterns);
    for (cell, (label, pattern)) in area.split_evenly((1, columns.len())).iter().zip(columns) {
        draw_stance_pattern(cell, pattern, label, &axes, &style)?;
    }
    Ok(())
}
