//! The parameter domains of the paper's figure 4: a slice α0 × k by class
//! (4b), small multiples over Es with the average speed (4a).

use super::classes::{
    class_color, classes_present, draw_class_legend, legend_classes, legend_label,
};
use super::layout::{has_room, DrawResult, FONT};
use crate::model::studies::scan::{Cell, CellClass, SpeedSummary};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

/// A chart of figure 4 (both axes in f64).
pub type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Layout of a domain map (α0 horizontal in degrees, k vertical in kN/m).
#[derive(Clone, Debug, PartialEq)]
pub struct DomainMap {
    /// Caption (may be empty).
    pub title: String,
    /// α0 extent of the plot (deg).
    pub alpha_range: (f64, f64),
    /// k extent of the plot (N/m).
    pub k_range: (f64, f64),
    /// Width of a cell (deg).
    pub alpha_step: f64,
    /// Height of a cell (N/m).
    pub k_step: f64,
    /// Labelled markers: (label, α0 in deg, k in N/m).
    pub marks: Vec<(String, f64, f64)>,
    /// A crosshair at (α0, k), e.g. the page's current parameters.
    pub crosshair: Option<(f64, f64)>,
    /// Whether to draw the legend.
    pub legend: bool,
}

impl DomainMap {
    /// A layout that fits `cells` (the extents and the cell size of their grid).
    pub fn fit(cells: &[Cell], title: &str) -> DomainMap {
        let step = |vals: Vec<f64>| {
            let mut v = vals;
            v.sort_by(f64::total_cmp);
            v.dedup();
            let s = v
                .windows(2)
                .map(|w| w[1] - w[0])
                .fold(f64::INFINITY, f64::min);
            let (lo, hi) = (
                v.first().copied().unwrap_or(0.0),
                v.last().copied().unwrap_or(1.0),
            );
            (lo, hi, if s.is_finite() { s } else { 1.0 })
        };
        let (a0, a1, da) = step(cells.iter().map(|c| c.alpha_deg).collect());
        let (k0, k1, dk) = step(cells.iter().map(|c| c.k).collect());
        DomainMap {
            title: title.to_string(),
            alpha_range: (a0 - da / 2.0, a1 + da / 2.0),
            k_range: (k0 - dk / 2.0, k1 + dk / 2.0),
            alpha_step: da,
            k_step: dk,
            marks: Vec::new(),
            crosshair: None,
            legend: true,
        }
    }
}

/// Runs of equal class along each line of constant k: (α0 from, α0 to, k, class).
fn class_runs(cells: &[Cell], alpha_step: f64) -> Vec<(f64, f64, f64, CellClass)> {
    let mut sorted: Vec<&Cell> = cells.iter().filter(|c| c.stable).collect();
    sorted.sort_by(|a, b| {
        a.k.total_cmp(&b.k)
            .then(a.alpha_deg.total_cmp(&b.alpha_deg))
    });
    let mut runs: Vec<(f64, f64, f64, CellClass)> = Vec::new();
    for c in sorted {
        if let Some(last) = runs.last_mut() {
            let adjacent = (c.alpha_deg - last.1 - alpha_step).abs() < 1e-6 * alpha_step;
            if last.2 == c.k && last.3 == c.class && adjacent {
                last.1 = c.alpha_deg;
                continue;
            }
        }
        runs.push((c.alpha_deg, c.alpha_deg, c.k, c.class));
    }
    runs
}

/// The least room (px) of a chart of figure 4: its y and x label areas (46,
/// 36), margins (8 on each side), caption (about 24) and 16 px of plot.
const CHART_ROOM: (u32, u32) = (46 + 16 + 16, 36 + 16 + 24 + 16);

/// Draws the domain map of `cells` (one Es slice): each cell a rectangle in
/// its class's colour (see [`class_color`]), `none` cells left white.
pub fn draw_domain_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cells: &[Cell],
    map: &DomainMap,
) -> DrawResult<DB> {
    draw_domain_map_with(area, cells, map, &mut |_| Ok(()))
}

/// Something drawn over a domain map's cells, before its marks and legend
/// (its labelled series join the legend).
pub type Overlay<'o, DB> = dyn for<'a, 'b> FnMut(&'b mut Chart<'a, DB>) -> DrawResult<DB> + 'o;

/// [`draw_domain_map`] with `overlay` drawn over the cells (e.g. boundary
/// curves, `super::boundaries`).
pub fn draw_domain_map_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cells: &[Cell],
    map: &DomainMap,
    overlay: &mut Overlay<'_, DB>,
) -> DrawResult<DB> {
    let kn = |k: f64| k / 1000.0;
    if !has_room(area, CHART_ROOM.0, CHART_ROOM.1) {
        return Ok(());
    }
    let mut builder = ChartBuilder::on(area);
    builder
        .margin(8)
        .x_label_area_size(36)
        .y_label_area_size(46);
    if !map.title.is_empty() {
        builder.caption(&map.title, (FONT, 16));
    }
    let mut chart = builder.build_cartesian_2d(
        map.alpha_range.0..map.alpha_range.1,
        kn(map.k_range.0)..kn(map.k_range.1),
    )?;
    axes(
        &mut chart,
        "angle of attack α0 (deg)",
        "leg stiffness k (kN/m)",
    )?;
    let (da, dk) = (map.alpha_step / 2.0, kn(map.k_step) / 2.0);
    chart.draw_series(class_runs(cells, map.alpha_step).into_iter().map(
        |(a0, a1, k, class)| {
            Rectangle::new(
                [(a0 - da, kn(k) - dk), (a1 + da, kn(k) + dk)],
                class_color(&class).filled(),
            )
        },
    ))?;
    overlay(&mut chart)?;
    if map.legend {
        for class in classes_present(cells) {
            let color = class_color(&class);
            chart
                .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())?
                .label(legend_label(&class))
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 12, y + 5)], color.filled())
                });
        }
    }
    for (label, a, k) in &map.marks {
        let mark = EmptyElement::at((*a, kn(*k)))
            + Circle::new((0, 0), 5, BLACK.stroke_width(2))
            + Text::new(
                label.clone(),
                (7, -16),
                (FONT, 15).into_font().color(&BLACK),
            );
        chart.draw_series(std::iter::once(mark))?;
    }
    if let Some((a, k)) = map.crosshair {
        let k = kn(k);
        let style = BLACK.mix(0.7).stroke_width(1);
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(map.alpha_range.0, k), (map.alpha_range.1, k)],
            style,
        )))?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(a, kn(map.k_range.0)), (a, kn(map.k_range.1))],
            style,
        )))?;
    }
    if map.legend {
        series_legend(&mut chart, SeriesLabelPosition::LowerRight)?;
    }
    Ok(())
}

/// The paper's figure 4a as small multiples: one domain map per Es slice
/// (`slices`: Es and its cells), each captioned with its Es and the average
/// speed of its stable solutions, and a last panel of the average speed
/// (with its range) over Es per gait. `columns` maps per row.
pub fn draw_energy_domains<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    slices: &[(f64, &[Cell])],
    speeds: &[SpeedSummary],
    columns: usize,
) -> DrawResult<DB> {
    area.fill(&WHITE)?;
    let columns = columns.max(1);
    let panels = slices.len() + 2;
    let rows = panels.div_ceil(columns);
    let grid = area.split_evenly((rows, columns));
    let mut all = Vec::new();
    for (i, (energy, cells)) in slices.iter().enumerate() {
        let speed = speeds
            .iter()
            .filter(|s| s.energy == *energy)
            .map(|s| format!(", {} {:.2} m/s", s.gait_name(), s.mean))
            .collect::<String>();
        let mut map = DomainMap::fit(cells, &format!("Es = {energy} J{speed}"));
        map.legend = false;
        draw_domain_map(&grid[i], cells, &map)?;
        all.extend(classes_present(cells));
    }
    draw_speed_panel(&grid[slices.len()], speeds)?;
    draw_class_legend(&grid[slices.len() + 1], &legend_classes(&all))
}

/// Average speed over Es, per gait, with the range of speeds as a bar.
pub fn draw_speed_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    speeds: &[SpeedSummary],
) -> DrawResult<DB> {
    let (mut e0, mut e1, mut v1) = (f64::INFINITY, f64::NEG_INFINITY, 0.5f64);
    for s in speeds {
        e0 = e0.min(s.energy);
        e1 = e1.max(s.energy);
        v1 = v1.max(s.max);
    }
    if !e0.is_finite() {
        (e0, e1) = (0.0, 1.0);
    }
    if !has_room(area, CHART_ROOM.0, CHART_ROOM.1) {
        return Ok(());
    }
    let pad = 0.05 * (e1 - e0).max(50.0);
    let mut chart = ChartBuilder::on(area)
        .caption("average speed of the stable solutions", (FONT, 16))
        .margin(8)
        .x_label_area_size(36)
        .y_label_area_size(46)
        .build_cartesian_2d((e0 - pad)..(e1 + pad), 0.0..(1.15 * v1))?;
    axes(&mut chart, "system energy Es (J)", "speed (m/s)")?;
    for (name, color) in [
        (
            "walking",
            class_color(&CellClass::Walking {
                peaks: 2,
                symmetric: true,
            }),
        ),
        ("running", class_color(&CellClass::Running)),
    ] {
        let of: Vec<&SpeedSummary> = speeds.iter().filter(|s| s.gait_name() == name).collect();
        if of.is_empty() {
            continue;
        }
        chart.draw_series(of.iter().map(|s| {
            PathElement::new(
                vec![(s.energy, s.min), (s.energy, s.max)],
                color.stroke_width(2),
            )
        }))?;
        chart
            .draw_series(
                of.iter()
                    .map(|s| Circle::new((s.energy, s.mean), 4, color.filled())),
            )?
            .label(name)
            .legend(move |(x, y)| Circle::new((x + 6, y), 4, color.filled()));
    }
    series_legend(&mut chart, SeriesLabelPosition::UpperLeft)
}

/// The axes of a figure 4 chart, described by `x` and `y`, without a grid.
fn axes<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    x: &str,
    y: &str,
) -> DrawResult<DB> {
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(x)
        .y_desc(y)
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .draw()
}

/// The legend of the labelled series of a figure 4 chart, at `position`.
fn series_legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    position: SeriesLabelPosition,
) -> DrawResult<DB> {
    chart
        .configure_series_labels()
        .position(position)
        .label_font((FONT, 12))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.5))
        .draw()
}
