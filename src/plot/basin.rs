//! A basin of attraction (`model::studies::basin`) on the walking apex
//! section Δx × y: every cell coloured by where it goes within N steps (one
//! colour per attractor, lighter with more steps; one colour per failure
//! kind; grey for wandering), the fixed points (stable filled, unstable
//! hollow) labelled with |λ|max, and the eigen-directions of the exact
//! Jacobian at each (`docs/jacobian.md`): a real pair as two segments along
//! the eigenvectors, of length proportional to |λ|; a complex pair as the
//! arc that a small disturbance turns through in one step of the
//! linearised map. Generic over any [`DrawingBackend`] (SVG in the CLI).

use super::layout::{has_room, DrawResult, FONT};
use crate::model::maps::failure::FailureKind;
use crate::model::maps::fixed_points::FixedPoint;
use crate::model::maps::linalg::Complex;
use crate::model::studies::basin::{Basin, Outcome};
use crate::model::studies::scan::Axis;
use crate::model::studies::stability::describe;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Cells that wandered for N steps.
pub const WANDERING: RGBColor = RGBColor(150, 150, 150);

/// Eigen-directions along which a disturbance grows (|λ| > 1).
const UNSTABLE: RGBColor = RGBColor(200, 0, 0);

/// How much lighter (towards white) a cell that arrives after N steps is
/// than one that starts at the attractor.
const LIGHTEST: f64 = 0.8;

/// Pixels of eigenvector segment per unit of |λ|, and the longest segment.
const SEGMENT_PX: f64 = 28.0;
const SEGMENT_MAX_PX: f64 = 90.0;

/// Pixels from a fixed point to the start of its one-step arc.
const ARC_PX: f64 = 36.0;

/// The colour of attractor `i` (cells that arrive there at once).
pub fn attractor_color(i: usize) -> RGBColor {
    const COLORS: [RGBColor; 5] = [
        RGBColor(31, 119, 180),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
        RGBColor(23, 190, 207),
        RGBColor(140, 86, 75),
    ];
    COLORS[i % COLORS.len()]
}

/// The colour of a failure kind.
pub fn failure_color(kind: FailureKind) -> RGBColor {
    match kind {
        FailureKind::Fell => RGBColor(214, 39, 40),
        FailureKind::TookOff => RGBColor(255, 187, 60),
        FailureKind::TurnedBack => RGBColor(227, 119, 194),
        FailureKind::LeadingLegLifted => RGBColor(255, 127, 14),
        FailureKind::DoubleSupport => RGBColor(188, 189, 34),
        FailureKind::NoApex => RGBColor(90, 60, 40),
        FailureKind::InvalidApex => RGBColor(240, 236, 226),
        FailureKind::Numerical => RGBColor(0, 0, 0),
    }
}

/// `c` moved the fraction `f` (0–1) of the way to white.
fn lighter(c: RGBColor, f: f64) -> RGBColor {
    let mix = |v: u8| (v as f64 + (255.0 - v as f64) * f.clamp(0.0, 1.0)).round() as u8;
    RGBColor(mix(c.0), mix(c.1), mix(c.2))
}

/// The colour of a cell's outcome, with `n` the most steps (N): an
/// attractor's colour, lighter the more steps it took.
pub fn outcome_color(outcome: &Outcome, n: u32) -> RGBColor {
    match *outcome {
        Outcome::Converged { target, steps } => lighter(
            attractor_color(target),
            LIGHTEST * steps as f64 / n.max(1) as f64,
        ),
        Outcome::Failed { failure, .. } => failure_color(failure),
        Outcome::Wandering => WANDERING,
    }
}

/// What to draw: the basin, every fixed point of the map (stable and
/// unstable; the stable ones are the basin's attractors), N, a caption.
#[derive(Clone, Copy, Debug)]
pub struct BasinView<'a> {
    /// The basin (walking).
    pub basin: &'a Basin,
    /// Every fixed point, numbered `#1, #2, …` in this order.
    pub fixed_points: &'a [FixedPoint],
    /// N, the most steps per cell.
    pub steps: u32,
    /// Caption (may be empty).
    pub title: &'a str,
}

impl BasinView<'_> {
    /// The number (`#n`, from 1) of the fixed point that is attractor `i`.
    fn number_of_attractor(&self, i: usize) -> Option<usize> {
        let a = self.basin.attractors.get(i)?;
        self.fixed_points
            .iter()
            .position(|f| f.dx == a.dx && f.y == a.y)
            .map(|k| k + 1)
    }
}

/// The extent of an axis's cells: the values ± half a step (a single value
/// gets ± `half`).
fn extent(a: &Axis, half: f64) -> (f64, f64, f64) {
    let h = if a.len() > 1 { a.step / 2.0 } else { half };
    (a.value(0) - h, a.value(a.len() - 1) + h, h)
}

/// Draws the basin into `area`: the map with the fixed points and their
/// eigen-directions, a legend on the right, and below one line per fixed
/// point with its stability in words.
pub fn draw_basin<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &BasinView,
) -> DrawResult<DB> {
    area.fill(&WHITE)?;
    let area = if view.title.is_empty() {
        area.clone()
    } else {
        area.titled(view.title, (FONT, 17))?
    };
    if !has_room(&area, 0, 0) {
        return Ok(());
    }
    let (_, height) = area.dim_in_pixel();
    let notes_px = 12 + 18 * view.fixed_points.len() as u32;
    let (upper, notes) = area.split_vertically(height.saturating_sub(notes_px));
    let (width, _) = upper.dim_in_pixel();
    let (map, legend) = upper.split_horizontally(width.saturating_sub(250));
    draw_map(&map, view)?;
    draw_legend(&legend, view)?;
    draw_notes(&notes, view)
}

fn draw_map<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, view: &BasinView) -> DrawResult<DB> {
    // The margins, label areas and a plot.
    if !has_room(area, 62 + 20 + 16, 40 + 20 + 16) {
        return Ok(());
    }
    let grid = &view.basin.grid;
    let (x0, x1, hx) = extent(&grid.dx, 0.01);
    let (y0, y1, hy) = extent(&grid.y, 0.001);
    let mut chart = ChartBuilder::on(area)
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(62)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("Δx = x_COM − x_foot at the apex (m)")
        .y_desc("apex height y (m)")
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .draw()?;
    // Runs of one colour along each row of constant y.
    let columns = grid.dx.len();
    let mut runs: Vec<(usize, usize, usize, RGBColor)> = Vec::new();
    for (n, o) in view.basin.outcomes.iter().enumerate() {
        let (i, j) = (n % columns, n / columns);
        let color = outcome_color(o, view.steps);
        match runs.last_mut() {
            Some(run) if run.2 == j && run.3 == color && run.1 + 1 == i => run.1 = i,
            _ => runs.push((i, i, j, color)),
        }
    }
    chart.draw_series(runs.into_iter().map(|(i0, i1, j, color)| {
        let y = grid.y.value(j);
        Rectangle::new(
            [
                (grid.dx.value(i0) - hx, y - hy),
                (grid.dx.value(i1) + hx, y + hy),
            ],
            color.filled(),
        )
    }))?;
    // Pixels per metre on each axis (y grows downwards on the screen).
    let (px, py) = chart.plotting_area().get_pixel_range();
    let scale = (
        (px.end - px.start) as f64 / (x1 - x0),
        -((py.end - py.start) as f64) / (y1 - y0),
    );
    // The fixed points in the plot: labels first, then the eigen-directions
    // over them, then the markers on top.
    let shown: Vec<(usize, &FixedPoint, (f64, f64))> = view
        .fixed_points
        .iter()
        .enumerate()
        .map(|(k, fp)| (k, fp, (fp.dx.unwrap_or(0.0), fp.y)))
        .filter(|(_, _, at)| (x0..=x1).contains(&at.0) && (y0..=y1).contains(&at.1))
        .collect();
    for &(k, fp, at) in &shown {
        let turn = describe(fp)
            .turn_deg
            .map(|t| format!(", turns {t:.0}°/step"))
            .unwrap_or_default();
        let label = format!("#{} |λ|max {:.3}{turn}", k + 1, fp.max_abs_eigenvalue);
        let width = (6.6 * label.chars().count() as f64) as i32 + 6;
        let tag = EmptyElement::at(at)
            + Rectangle::new([(8, -22), (8 + width, -5)], WHITE.mix(0.75).filled())
            + Text::new(label, (11, -20), (FONT, 13).into_font().color(&BLACK));
        chart.draw_series(std::iter::once(tag))?;
    }
    for &(_, fp, at) in &shown {
        for element in eigen_directions(fp, scale) {
            chart.draw_series(std::iter::once(EmptyElement::at(at) + element))?;
        }
    }
    for &(_, fp, at) in &shown {
        let fill = if fp.stable { BLACK } else { WHITE };
        let marker = EmptyElement::at(at)
            + Circle::new((0, 0), 6, fill.filled())
            + Circle::new((0, 0), 6, BLACK.stroke_width(2));
        chart.draw_series(std::iter::once(marker))?;
    }
    Ok(())
}

/// An axis label: at most four decimals, no trailing zeros, no sign on zero.
fn tick(v: f64) -> String {
    let text = format!("{v:.4}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    match text {
        "-0" | "" => "0".to_string(),
        t => t.to_string(),
    }
}

/// A path in pixels relative to a fixed point.
type Path = PathElement<(i32, i32)>;

fn pixel(v: (f64, f64)) -> (i32, i32) {
    (v.0.round() as i32, v.1.round() as i32)
}

/// What a stroke of the eigen-directions is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StrokeKind {
    /// A segment along a real eigenvector.
    Segment,
    /// A dash of the dotted ellipse a complex pair turns on.
    Ring,
    /// The arc one step turns through (complex pair).
    Arc,
    /// The arrowhead at the arc's end.
    Head,
}

/// One stroke of a fixed point's eigen-directions, in pixels relative to
/// the fixed point (y downwards, as on a screen).
#[derive(Clone, Debug, PartialEq)]
pub struct Stroke {
    /// What it is.
    pub kind: StrokeKind,
    /// Its points.
    pub points: Vec<(f64, f64)>,
    /// Along a direction where |λ| > 1 (drawn red).
    pub unstable: bool,
}

/// The eigen-directions of `fp` as strokes around it (`scale`: pixels
/// per metre along Δx and y, negative y for a screen), for `px` pixels
/// per unit of the figure (1 in the CLI's SVG; the device pixel ratio in
/// the page): a real pair as segments along each eigenvector,
/// |λ| · 28 px to each side (at most 90 px); a
/// complex pair λ = r e^{iθ} with eigenvector a + ib as the path of one
/// step of the linearised map from a disturbance cos φ0 · a − sin φ0 · b
/// on the ellipse it turns on (dotted): r^t (cos(φ0 + tθ) · a − sin(φ0 +
/// tθ) · b) for t from 0 to 1, with an arrowhead.
pub fn eigen_strokes(fp: &FixedPoint, scale: (f64, f64), px: f64) -> Vec<Stroke> {
    let on_screen =
        |v: &[Complex], part: fn(&Complex) -> f64| (part(&v[0]) * scale.0, part(&v[1]) * scale.1);
    let mut out = Vec::new();
    let (Some(lead), Some(v)) = (fp.eigenvalues.first(), fp.eigenvectors.first()) else {
        return out;
    };
    if v.len() < 2 {
        return out;
    }
    if lead.im != 0.0 {
        let a = on_screen(v, |c| c.re);
        let b = on_screen(v, |c| c.im);
        let (r, theta) = (lead.abs(), lead.im.atan2(lead.re));
        // The disturbance cos φ · a − sin φ · b; one step takes φ to φ + θ
        // and shrinks (or grows) it by r.
        let ellipse = |phi: f64| {
            let (cos, sin) = (phi.cos(), phi.sin());
            (cos * a.0 - sin * b.0, cos * a.1 - sin * b.1)
        };
        let angles = |n: usize| (0..n).map(move |k| k as f64 * std::f64::consts::TAU / n as f64);
        let reach = angles(72)
            .map(|phi| {
                let (x, y) = ellipse(phi);
                x.hypot(y)
            })
            .fold(0.0, f64::max);
        if reach <= 0.0 || !reach.is_finite() {
            return out;
        }
        let c = ARC_PX * px / reach;
        let point = |phi0: f64, t: f64| {
            let (x, y) = ellipse(phi0 + t * theta);
            (c * r.powf(t) * x, c * r.powf(t) * y)
        };
        // Start where the arc's middle lies lowest and leftmost on the
        // screen, away from the label (above right).
        let phi0 = angles(8)
            .max_by(|p, q| {
                let score = |phi: f64| {
                    let (x, y) = point(phi, 0.5);
                    y - x
                };
                score(*p).total_cmp(&score(*q))
            })
            .unwrap_or(0.0);
        let ring: Vec<(f64, f64)> = angles(36).map(|phi| point(phi, 0.0)).collect();
        for pair in ring.chunks(2) {
            out.push(Stroke {
                kind: StrokeKind::Ring,
                points: pair.to_vec(),
                unstable: false,
            });
        }
        let arc: Vec<(f64, f64)> = (0..=24).map(|k| point(phi0, k as f64 / 24.0)).collect();
        let (end, before) = (point(phi0, 1.0), point(phi0, 0.9));
        let (dx, dy) = (end.0 - before.0, end.1 - before.1);
        let len = dx.hypot(dy).max(1e-9);
        let (ux, uy) = (dx / len, dy / len);
        let head = |side: f64| {
            (
                end.0 - 8.0 * px * ux + side * 4.5 * px * uy,
                end.1 - 8.0 * px * uy - side * 4.5 * px * ux,
            )
        };
        let unstable = r > 1.0;
        out.push(Stroke {
            kind: StrokeKind::Arc,
            points: arc,
            unstable,
        });
        out.push(Stroke {
            kind: StrokeKind::Head,
            points: vec![head(1.0), end, head(-1.0)],
            unstable,
        });
    } else {
        for (l, v) in fp.eigenvalues.iter().zip(&fp.eigenvectors) {
            let d = on_screen(v, |c| c.re);
            let norm = d.0.hypot(d.1);
            if v.len() < 2 || norm <= 0.0 || !norm.is_finite() {
                continue;
            }
            let half = (SEGMENT_PX * l.abs()).min(SEGMENT_MAX_PX) * px / norm;
            out.push(Stroke {
                kind: StrokeKind::Segment,
                points: vec![(-half * d.0, -half * d.1), (half * d.0, half * d.1)],
                unstable: l.abs() > 1.0,
            });
        }
    }
    out
}

/// The eigen-directions of `fp` as plotters paths ([`eigen_strokes`]).
fn eigen_directions(fp: &FixedPoint, scale: (f64, f64)) -> Vec<Path> {
    eigen_strokes(fp, scale, 1.0)
        .into_iter()
        .map(|s| {
            let points: Vec<(i32, i32)> = s.points.into_iter().map(pixel).collect();
            let style = match (s.kind, s.unstable) {
                (StrokeKind::Ring, _) => BLACK.mix(0.45).stroke_width(1),
                (_, true) => UNSTABLE.stroke_width(2),
                (_, false) => BLACK.stroke_width(2),
            };
            PathElement::new(points, style)
        })
        .collect()
}

/// The legend: the outcomes present, then the marks.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &BasinView,
) -> DrawResult<DB> {
    let font = (FONT, 13).into_font().color(&BLACK);
    area.draw(&Text::new(
        format!("within N = {} steps:", view.steps),
        (8, 6),
        font.clone(),
    ))?;
    let mut y = 32;
    let mut line = |area: &DrawingArea<DB, Shift>, swatches: &[RGBColor], text: String| {
        let row = y;
        y += 22;
        for (s, c) in swatches.iter().enumerate() {
            let x = 8 + 12 * s as i32;
            area.draw(&Rectangle::new([(x, row), (x + 12, row + 12)], c.filled()))?;
        }
        area.draw(&Rectangle::new(
            [(8, row), (8 + 12 * swatches.len().max(1) as i32, row + 12)],
            BLACK.mix(0.3),
        ))?;
        area.draw(&Text::new(text, (50, row - 1), font.clone()))
    };
    let outcomes = &view.basin.outcomes;
    for i in 0..view.basin.attractors.len() {
        let shades: Vec<RGBColor> = [0.0, 0.5, 1.0]
            .iter()
            .map(|f| lighter(attractor_color(i), LIGHTEST * f))
            .collect();
        let name = view
            .number_of_attractor(i)
            .map(|n| format!("#{n}"))
            .unwrap_or_else(|| format!("attractor {i}"));
        line(area, &shades, format!("arrives at {name}: 0 … N steps"))?;
    }
    for kind in FailureKind::ALL {
        let present = outcomes
            .iter()
            .any(|o| matches!(o, Outcome::Failed { failure, .. } if *failure == kind));
        if present {
            line(
                area,
                &[failure_color(kind)],
                format!("fails: {}", kind.label()),
            )?;
        }
    }
    if outcomes.contains(&Outcome::Wandering) {
        line(area, &[WANDERING], "wanders for N steps".to_string())?;
    }
    y += 12;
    let (x, texts) = (
        20,
        [
            "stable fixed point",
            "unstable fixed point",
            "eigenvector, length ∝ |λ|",
            "one step's turn (complex λ)",
        ],
    );
    let row = |k: i32| y + 22 * k + 6;
    area.draw(&Circle::new((x, row(0)), 6, BLACK.filled()))?;
    area.draw(&Circle::new((x, row(1)), 6, BLACK.stroke_width(2)))?;
    area.draw(&PathElement::new(
        vec![(x - 12, row(2) + 4), (x + 12, row(2) - 4)],
        BLACK.stroke_width(2),
    ))?;
    let turn: Vec<(i32, i32)> = (0..=8)
        .map(|k| {
            let a = -1.2 + 2.4 * k as f64 / 8.0;
            (
                x - 6 + (10.0 * a.cos()) as i32,
                row(3) - (10.0 * a.sin()) as i32,
            )
        })
        .collect();
    area.draw(&PathElement::new(turn, BLACK.stroke_width(2)))?;
    for (k, text) in texts.into_iter().enumerate() {
        area.draw(&Text::new(text, (50, row(k as i32) - 7), font.clone()))?;
    }
    y += 22 * texts.len() as i32;
    area.draw(&Text::new(
        "red: |λ| > 1 (unstable direction)",
        (8, y + 4),
        font.clone(),
    ))?;
    Ok(())
}

/// One line per fixed point: its number, apex state, |λ|max and the words.
fn draw_notes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &BasinView,
) -> DrawResult<DB> {
    let font = (FONT, 13).into_font().color(&BLACK);
    for (k, fp) in view.fixed_points.iter().enumerate() {
        // No sign on a Δx that rounds to zero.
        let dx = fp.dx.unwrap_or(0.0);
        let dx = if dx.abs() < 5e-5 { 0.0 } else { dx };
        let text = format!(
            "#{} {} at Δx = {:.4} m, y = {:.4} m, |λ|max {:.3}: {}",
            k + 1,
            if fp.stable { "stable" } else { "unstable" },
            dx,
            fp.y,
            fp.max_abs_eigenvalue,
            describe(fp).sentence
        );
        area.draw(&Text::new(text, (72, 4 + 18 * k as i32), font.clone()))?;
    }
    Ok(())
}
