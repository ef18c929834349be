//! Drawing the paper's figures with plotters, generic over any
//! [`DrawingBackend`](plotters::prelude::DrawingBackend): the CLI draws into SVG, the page draws the same
//! into a canvas (plotters-canvas).
//!
//! - [`classes`]: the classes of the domain maps: colours, names, the one
//!   legend order.
//! - [`pattern`]: figure 3, the stance pattern, with a [`PatternStyle`] for
//!   what the page draws differently (theme, device pixels, % stance axis).
//! - [`domains`]: figure 4, the parameter domains.
//! - [`boundaries`]: the boundary curves of continuation over figure 4b.
//! - [`bifurcation`]: a branch of gaits against a parameter, with its changes.
//! - [`layout`]: what every figure lays out with: the room an area has,
//!   the labels' font, text sizes and fitting.
//! - [`thin`]: fewer points for the same polyline in pixels.
//!
//! Pure drawing: no I/O, no native-only crate; only the plotters features
//! both targets enable (`line_series`, `area_series`).

pub mod basin;
pub mod bifurcation;
pub mod boundaries;
pub mod classes;
pub mod domains;
pub mod layout;
pub mod pattern;
pub mod thin;

pub use classes::{
    class_color, class_label, classes_present, draw_class_legend, legend_classes, legend_label,
    legend_rank, legend_short,
};
pub use domains::{draw_domain_map, draw_energy_domains, draw_speed_panel, DomainMap};
pub use layout::{
    fit_words, font, has_room, label_count, text_size, tick_in, DrawResult, Ticks, FONT,
};
pub use pattern::{
    draw_stance_pattern, draw_stance_pattern_labelled, draw_stance_patterns, PatternColors,
    PatternLabels, PatternStyle, StanceAxes, StanceX, COLOR_DOUBLE_SUPPORT, COLOR_PENDULUM,
    COLOR_X, COLOR_Y,
};
