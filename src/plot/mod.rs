//! Drawing the paper's figures with plotters, generic over any
//! [`DrawingBackend`]: the CLI draws into SVG, the page draws the same
//! into a canvas (plotters-canvas).
//!
//! - [`classes`]: the classes of the domain maps: colours, names, the one
//!   legend order.
//! - [`pattern`]: figure 3, the stance pattern, with a [`PatternStyle`] for
//!   what the page draws differently (theme, device pixels, % stance axis).
//! - [`domains`]: figure 4, the parameter domains.
//!
//! Pure drawing: no I/O, no native-only crate; only the plotters features
//! both targets enable (`line_series`, `area_series`).

pub mod basin;
pub mod classes;
pub mod domains;
pub mod pattern;

pub use classes::{
    class_color, class_label, classes_present, draw_class_legend, legend_classes, legend_label,
    legend_rank,
};
pub use domains::{draw_domain_map, draw_energy_domains, draw_speed_panel, DomainMap};
pub use pattern::{
    draw_stance_pattern, draw_stance_pattern_labelled, draw_stance_patterns, PatternColors,
    PatternLabels, PatternStyle, StanceAxes, StanceX, COLOR_DOUBLE_SUPPORT, COLOR_PENDULUM,
    COLOR_X, COLOR_Y,
};

use plotters::coord::Shift;
use plotters::prelude::*;

/// What a drawing function returns.
pub type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Whether `area` spans at least `w` × `h` pixels.
///
/// Every figure checks this before it lays out its charts, and draws
/// nothing more when it fails: in a smaller area the title, margins and
/// label areas leave a chart of negative size, and plotters' arithmetic on
/// negative sizes overflows (a panic in a debug build, a hang of the page
/// in a release build). Measured on the pixel range, which stays signed
/// where [`DrawingArea::dim_in_pixel`] would wrap.
pub fn has_room<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, w: u32, h: u32) -> bool {
    let (x, y) = area.get_pixel_range();
    let span = |r: std::ops::Range<i32>| i64::from(r.end) - i64::from(r.start);
    span(x) >= i64::from(w) && span(y) >= i64::from(h)
}

/// Font family of every label.
const FONT: &str = "sans-serif";

/// The labels' font (sans-serif) at `px` pixels. Named by its
/// [`FontFamily`] variant, not parsed from its name: parsing lowercases the
/// name, which would put Unicode case tables into the page's wasm.
pub fn font(px: f64) -> FontDesc<'static> {
    FontDesc::new(FontFamily::SansSerif, px, FontStyle::Normal)
}
