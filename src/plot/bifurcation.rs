//! A bifurcation diagram: one quantity of a gait (y*, the speed, |λ|max)
//! against the varied parameter along one or more branches, stable parts
//! solid and unstable parts dashed, each change marked and labelled. The
//! caller turns a `model::studies::continuation::Branch` into plain lines
//! and marks (the CLI's `bslip figure bifurcation`, later the page).

use super::{font, has_room, DrawResult, FONT};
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
}

/// The colours of successive branches.
const LINE_COLORS: [RGBColor; 4] = [
    RGBColor(31, 90, 160),
    RGBColor(200, 90, 20),
    RGBColor(40, 140, 60),
    RGBColor(120, 60, 150),
];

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

/// Draws the diagram into `area`.
pub fn draw_bifurcation<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    plot: &BifurcationPlot,
) -> DrawResult<DB> {
    area.fill(&WHITE)?;
    if !has_room(area, ROOM.0, ROOM.1) {
        return Ok(());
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
    for (x, y) in all.chain(plot.marks.iter().map(|m| (m.x, m.y))) {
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
    let (px, py) = (pad(x0, x1), pad(y0, y1));
    let mut chart = ChartBuilder::on(area)
        .caption(&plot.title, (FONT, 16))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(56)
        .build_cartesian_2d((x0 - px)..(x1 + px), (y0 - py)..(y1 + py))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(plot.x_label.as_str())
        .y_desc(plot.y_label.as_str())
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .draw()?;
    for (i, line) in plot.lines.iter().enumerate() {
        let color = LINE_COLORS[i % LINE_COLORS.len()];
        for (stable, run) in runs(&line.points) {
            if stable {
                chart.draw_series(LineSeries::new(run, color.stroke_width(2)))?;
            } else {
                chart.draw_series(DashedLineSeries::new(run, 6, 4, color.stroke_width(1)))?;
            }
        }
        chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
            .label(line.label.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
            });
    }
    // The stable/unstable key.
    let grey = RGBColor(90, 90, 90);
    chart
        .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
        .label("stable")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], grey.stroke_width(2)));
    chart
        .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
        .label("unstable")
        .legend(move |(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (6, 0)], grey.stroke_width(1))
                + PathElement::new(vec![(10, 0), (16, 0)], grey.stroke_width(1))
        });
    for m in &plot.marks {
        let mark = EmptyElement::at((m.x, m.y))
            + Circle::new((0, 0), 4, BLACK.filled())
            + Text::new(m.label.clone(), (6, -16), font(13.0).color(&BLACK));
        chart.draw_series(std::iter::once(mark))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 12))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.5))
        .draw()?;
    Ok(())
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
