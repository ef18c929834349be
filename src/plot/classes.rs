//! The classes of the domain maps (the paper's figure 4): their colours,
//! names and the one order in which every legend lists them.

use super::{DrawResult, FONT};
use crate::model::studies::scan::{Cell, CellClass};
use plotters::coord::Shift;
use plotters::prelude::*;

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

/// Where a class stands in a legend: walking by number of peaks (symmetric
/// before asymmetric), then running, then walking and running.
pub fn legend_rank(class: &CellClass) -> (u8, usize, bool) {
    match *class {
        CellClass::None => (0, 0, false),
        CellClass::Walking { peaks, symmetric } => (1, peaks, !symmetric),
        CellClass::Running => (2, 0, false),
        CellClass::WalkingAndRunning { .. } => (3, 0, false),
    }
}

/// The distinct classes among `classes` other than `none`, in legend order
/// ([`legend_rank`]); the overlap class is not split by its walking gait.
pub fn legend_classes<'a>(classes: impl IntoIterator<Item = &'a CellClass>) -> Vec<CellClass> {
    let mut out: Vec<CellClass> = Vec::new();
    for c in classes {
        let class = match *c {
            CellClass::WalkingAndRunning { .. } => CellClass::WalkingAndRunning {
                peaks: 0,
                symmetric: false,
            },
            other => other,
        };
        if class != CellClass::None && !out.contains(&class) {
            // In rank order, after any of equal rank (a few classes: no sort).
            let at = out.partition_point(|c| legend_rank(c) <= legend_rank(&class));
            out.insert(at, class);
        }
    }
    out
}

/// The classes of `cells` in legend order ([`legend_classes`]).
pub fn classes_present(cells: &[Cell]) -> Vec<CellClass> {
    legend_classes(cells.iter().map(|c| &c.class))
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
