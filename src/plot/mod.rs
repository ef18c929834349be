//! Drawing the paper's figures with plotters, generic over any
//! [`DrawingBackend`]: the CLI draws into SVG, the page can draw the same
//! into a canvas (plotters-canvas).
//!
//! Pure drawing: no I/O, no native-only crate; only the plotters features
//! both targets enable (`line_series`, `area_series`).

pub mod basin;

use crate::model::studies::analysis::StancePattern;
use crate::model::studies::scan::{Cell, CellClass, SpeedSummary};
use plotters::coord::Shift;
use plotters::prelude::*;

/// What a drawing function returns.
pub type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Horizontal GRF, forward kinetic energy.
pub const COLOR_X: RGBColor = RGBColor(31, 119, 180);
/// Vertical GRF, potential energy, COM height.
pub const COLOR_Y: RGBColor = RGBColor(214, 39, 40);
/// The inverted pendulum's Δy (dashed).
pub const COLOR_PENDULUM: RGBColor = RGBColor(90, 90, 90);
/// Double-support shading.
pub const COLOR_DOUBLE_SUPPORT: RGBColor = RGBColor(225, 225, 225);

/// Font family of every label.
const FONT: &str = "sans-serif";

/// The colour of a class on the domain maps. Walking by number of peaks
/// (symmetric dark, asymmetric light; 8 and more share one), running red,
/// both black.
pub fn class_color(class: &CellClass) -> RGBColor {
    // (symmetric, asymmetric) per number of peaks 1, 2, …, ≥ 8.
    const WALK: [(RGBColor, RGBColor); 8] = [
        (RGBColor(140, 140, 140), RGBColor(190, 190, 190)),
        (RGBColor(31, 119, 180), RGBColor(255, 127, 14)),
        (RGBColor(44, 160, 44), RGBColor(152, 223, 138)),
        (RGBColor(148, 103, 189), RGBColor(197, 176, 213)),
        (RGBColor(140, 86, 75), RGBColor(196, 156, 148)),
        (RGBColor(227, 119, 194), RGBColor(247, 182, 210)),
        (RGBColor(188, 189, 34), RGBColor(219, 219, 141)),
        (RGBColor(23, 190, 207), RGBColor(158, 218, 229)),
    ];
    match *class {
        CellClass::None => RGBColor(255, 255, 255),
        CellClass::Walking { peaks, symmetric } => {
            let (s, a) = WALK[peaks.clamp(1, WALK.len()) - 1];
            if peaks == 0 {
                RGBColor(100, 100, 100)
            } else if symmetric {
                s
            } else {
                a
            }
        }
        CellClass::Running => RGBColor(214, 39, 40),
        CellClass::WalkingAndRunning { .. } => RGBColor(0, 0, 0),
    }
}

/// The legend text of a class.
pub fn class_label(class: &CellClass) -> String {
    match *class {
        CellClass::None => "no stable gait".into(),
        CellClass::Walking { peaks, symmetric } => format!(
            "walking, {peaks} peak{}, {}",
            if peaks == 1 { "" } else { "s" },
            if symmetric { "symmetric" } else { "asymmetric" }
        ),
        CellClass::Running => "running".into(),
        CellClass::WalkingAndRunning { .. } => "walking and running".into(),
    }
}

/// The distinct classes of `cells` other than `none`, in a stable order.
pub fn classes_present(cells: &[Cell]) -> Vec<CellClass> {
    let key = |c: &CellClass| match *c {
        CellClass::None => (0, 0, 0),
        CellClass::Walking { peaks, symmetric } => (1, peaks, usize::from(!symmetric)),
        CellClass::Running => (2, 0, 0),
        CellClass::WalkingAndRunning { .. } => (3, 0, 0),
    };
    let mut out: Vec<CellClass> = Vec::new();
    for c in cells {
        let class = match c.class {
            // The legend does not split the overlap class.
            CellClass::WalkingAndRunning { .. } => CellClass::WalkingAndRunning {
                peaks: 0,
                symmetric: false,
            },
            other => other,
        };
        if class != CellClass::None && !out.contains(&class) {
            out.push(class);
        }
    }
    out.sort_by_key(key);
    out
}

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

/// Draws the domain map of `cells` (one Es slice): each cell a rectangle in
/// its class's colour (see [`class_color`]), `none` cells left white.
pub fn draw_domain_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cells: &[Cell],
    map: &DomainMap,
) -> DrawResult<DB> {
    let kn = |k: f64| k / 1000.0;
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
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("angle of attack α0 (deg)")
        .y_desc("leg stiffness k (kN/m)")
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .draw()?;
    let (da, dk) = (map.alpha_step / 2.0, kn(map.k_step) / 2.0);
    chart.draw_series(class_runs(cells, map.alpha_step).into_iter().map(
        |(a0, a1, k, class)| {
            Rectangle::new(
                [(a0 - da, kn(k) - dk), (a1 + da, kn(k) + dk)],
                class_color(&class).filled(),
            )
        },
    ))?;
    if map.legend {
        for class in classes_present(cells) {
            let color = class_color(&class);
            chart
                .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())?
                .label(class_label(&class))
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
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .label_font((FONT, 12))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.5))
            .draw()?;
    }
    Ok(())
}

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

/// One column of figure 3: the stance pattern of one solution in three
/// panels — Fx and Fy; Δy with the inverted pendulum's Δy dashed; ΔEk,x and
/// ΔEp — over the time since touchdown, double supports shaded.
pub fn draw_stance_pattern<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pattern: &StancePattern,
    title: &str,
    axes: &StanceAxes,
) -> DrawResult<DB> {
    let area = area.titled(title, (FONT, 16))?;
    let panels = area.split_evenly((3, 1));
    let t = |i: usize| pattern.time[i];
    let ds: Vec<(f64, f64)> = pattern
        .double_support
        .iter()
        .map(|(a, b)| {
            (
                a / 100.0 * pattern.stance_time,
                b / 100.0 * pattern.stance_time,
            )
        })
        .collect();
    type Series<'a> = (&'a str, &'a [f64], RGBColor, bool);
    let specs: [(&str, (f64, f64), Vec<Series>); 3] = [
        (
            "GRF (bw)",
            axes.force,
            vec![
                ("Fx", &pattern.fx, COLOR_X, false),
                ("Fy", &pattern.fy, COLOR_Y, false),
            ],
        ),
        (
            "Δy (m)",
            axes.dy,
            vec![
                ("Δy", &pattern.dy, COLOR_Y, false),
                (
                    "inverted pendulum",
                    &pattern.pendulum_dy,
                    COLOR_PENDULUM,
                    true,
                ),
            ],
        ),
        (
            "ΔE (J)",
            axes.energy,
            vec![
                ("ΔEk,x", &pattern.d_ek_x, COLOR_X, false),
                ("ΔEp", &pattern.d_ep, COLOR_Y, false),
            ],
        ),
    ];
    for (panel, (desc, range, series)) in panels.iter().zip(specs) {
        let mut chart = ChartBuilder::on(panel)
            .margin(6)
            .x_label_area_size(36)
            .y_label_area_size(48)
            .build_cartesian_2d(0.0..axes.time_max, range.0..range.1)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("time since touchdown (s)")
            .y_desc(desc)
            .x_labels(5)
            .y_labels(5)
            .label_style((FONT, 11))
            .axis_desc_style((FONT, 12))
            .draw()?;
        chart.draw_series(ds.iter().map(|&(a, b)| {
            Rectangle::new([(a, range.0), (b, range.1)], COLOR_DOUBLE_SUPPORT.filled())
        }))?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (pattern.stance_time, 0.0)],
            BLACK.mix(0.3),
        )))?;
        for (label, values, color, dashed) in series {
            let points = (0..values.len()).map(|i| (t(i), values[i]));
            let style = color.stroke_width(2);
            if dashed {
                chart
                    .draw_series(DashedLineSeries::new(points, 6, 4, style))?
                    .label(label)
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 8, y)], color.stroke_width(2))
                    });
            } else {
                chart
                    .draw_series(LineSeries::new(points, style))?
                    .label(label)
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
                    });
            }
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font((FONT, 11))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK.mix(0.3))
            .draw()?;
    }
    Ok(())
}

/// The paper's figure 3: one column per (label, pattern), on common axes.
pub fn draw_stance_patterns<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    columns: &[(&str, &StancePattern)],
) -> DrawResult<DB> {
    area.fill(&WHITE)?;
    if columns.is_empty() {
        return Ok(());
    }
    let patterns: Vec<&StancePattern> = columns.iter().map(|(_, p)| *p).collect();
    let axes = StanceAxes::fit(&patterns);
    for (cell, (label, pattern)) in area.split_evenly((1, columns.len())).iter().zip(columns) {
        draw_stance_pattern(cell, pattern, label, &axes)?;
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
    let mut classes: Vec<CellClass> = Vec::new();
    for c in all {
        if !classes.contains(&c) {
            classes.push(c);
        }
    }
    let probe: Vec<Cell> = classes
        .iter()
        .map(|class| Cell {
            class: *class,
            stable: true,
            ..legend_cell()
        })
        .collect();
    draw_class_legend(&grid[slices.len() + 1], &classes_present(&probe))
}

fn legend_cell() -> Cell {
    Cell {
        alpha_deg: 0.0,
        k: 0.0,
        energy: 0.0,
        class: CellClass::None,
        peaks: None,
        symmetric: None,
        stable: false,
        dx: None,
        y: None,
        max_abs_eigenvalue: None,
        speed: None,
        vertical_excursion: None,
        found_by: crate::model::studies::scan::CellSource::Search,
        running_y: None,
    }
}

/// A legend of `classes` (their colours and names), one per line, in `area`.
pub fn draw_class_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    classes: &[CellClass],
) -> DrawResult<DB> {
    let font = (FONT, 14).into_font().color(&BLACK);
    area.draw(&Text::new("classes", (20, 16), font.clone()))?;
    for (i, class) in classes.iter().enumerate() {
        let y = 44 + 22 * i as i32;
        area.draw(&Rectangle::new(
            [(20, y), (36, y + 12)],
            class_color(class).filled(),
        ))?;
        area.draw(&Text::new(class_label(class), (44, y - 1), font.clone()))?;
    }
    Ok(())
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
    let pad = 0.05 * (e1 - e0).max(50.0);
    let mut chart = ChartBuilder::on(area)
        .caption("average speed of the stable solutions", (FONT, 16))
        .margin(8)
        .x_label_area_size(36)
        .y_label_area_size(46)
        .build_cartesian_2d((e0 - pad)..(e1 + pad), 0.0..(1.15 * v1))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("system energy Es (J)")
        .y_desc("speed (m/s)")
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .draw()?;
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
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .label_font((FONT, 12))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.5))
        .draw()?;
    Ok(())
}
