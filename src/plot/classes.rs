//! The classes of the domain maps (the paper's figure 4): their colours,
//! names and the one order in which every legend lists them.

use super::layout::{DrawResult, FONT};
use crate::model::studies::scan::{Cell, CellClass};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Walking with this many peaks or more has one colour and one legend entry.
pub const SHARED_PEAKS: usize = 8;

/// The colour of a class on the domain maps. Walking by number of peaks
/// (symmetric dark, asymmetric light; 8 and more share one), running red,
/// both black.
pub fn class_color(class: &CellClass) -> RGBColor {
    // (symmetric, asymmetric) per number of peaks 1, 2, …, ≥ SHARED_PEAKS.
    const WALK: [(RGBColor, RGBColor); SHARED_PEAKS] = [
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

/// The legend text of a legend entry ([`legend_classes`]): as
/// [`class_label`], but the entry of walking with [`SHARED_PEAKS`] peaks
/// stands for every count from there on ("8+ peaks").
pub fn legend_label(class: &CellClass) -> String {
    match *class {
        CellClass::Walking { peaks, symmetric } if peaks >= SHARED_PEAKS => format!(
            "walking, {SHARED_PEAKS}+ peaks, {}",
            if symmetric { "symmetric" } else { "asymmetric" }
        ),
        _ => class_label(class),
    }
}

/// The short legend text of a legend entry, for a legend with little room:
/// "2 peaks, sym.", "8+ peaks, asym.", "running", "walk & run" (one peak
/// is "1 peaks": the rare class does not pay for its own wording).
pub fn legend_short(class: &CellClass) -> String {
    match *class {
        CellClass::Walking { peaks, symmetric } => format!(
            "{}{} peaks, {}",
            peaks.min(SHARED_PEAKS),
            if peaks >= SHARED_PEAKS { "+" } else { "" },
            if symmetric { "sym." } else { "asym." }
        ),
        CellClass::WalkingAndRunning { .. } => "walk & run".into(),
        _ => class_label(class),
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

/// The distinct legend entries among `classes` other than `none`, in legend
/// order ([`legend_rank`]): the overlap class is not split by its walking
/// gait, and walking with [`SHARED_PEAKS`] peaks or more (one colour) is one
/// entry per symmetry, shown by [`legend_label`].
pub fn legend_classes<'a>(classes: impl IntoIterator<Item = &'a CellClass>) -> Vec<CellClass> {
    let mut out: Vec<CellClass> = Vec::new();
    for c in classes {
        let class = match *c {
            CellClass::WalkingAndRunning { .. } => CellClass::WalkingAndRunning {
                peaks: 0,
                symmetric: false,
            },
            CellClass::Walking { peaks, symmetric } if peaks > SHARED_PEAKS => CellClass::Walking {
                peaks: SHARED_PEAKS,
                symmetric,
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
        area.draw(&Text::new(legend_label(class), (44, y - 1), font.clone()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn walk(peaks: usize, symmetric: bool) -> CellClass {
        CellClass::Walking { peaks, symmetric }
    }

    #[test]
    fn a_legend_lists_one_entry_per_colour() {
        let classes = [
            walk(11, false),
            walk(2, true),
            walk(9, false),
            walk(8, false),
            walk(10, true),
            CellClass::None,
            walk(2, true),
        ];
        let legend = legend_classes(&classes);
        assert_eq!(
            legend,
            vec![
                walk(2, true),
                walk(SHARED_PEAKS, true),
                walk(SHARED_PEAKS, false)
            ]
        );
        // Every class has the colour of its entry, and entries' colours differ.
        for c in &classes[..5] {
            let entry = legend.iter().find(|e| class_color(e) == class_color(c));
            assert!(entry.is_some(), "{c:?} has no entry of its colour");
        }
        for (i, a) in legend.iter().enumerate() {
            for b in &legend[i + 1..] {
                assert_ne!(class_color(a), class_color(b));
            }
        }
        assert_eq!(legend_label(&legend[2]), "walking, 8+ peaks, asymmetric");
        assert_eq!(legend_label(&legend[0]), class_label(&legend[0]));
        assert_eq!(legend_short(&legend[2]), "8+ peaks, asym.");
        assert_eq!(legend_short(&walk(2, true)), "2 peaks, sym.");
    }
}
