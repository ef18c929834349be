//! Colours of the default and the projector theme, for the canvases.

use super::dom;
use plotters::style::RGBColor;
use web_sys::HtmlCanvasElement;

/// The canvas colours of one theme (CSS hex strings).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Palette {
    /// Canvas background.
    pub background: &'static str,
    /// Background of a plot's area (the map's empty cells).
    pub panel: &'static str,
    /// Text, axes, ground.
    pub ink: &'static str,
    /// Secondary text and grid.
    pub muted: &'static str,
    /// The left leg and its curves.
    pub left: &'static str,
    /// The right leg and its curves.
    pub right: &'static str,
    /// The point mass.
    pub mass: &'static str,
    /// The COM trail.
    pub trail: &'static str,
    /// Sum curves.
    pub sum: &'static str,
    /// Double-support shading.
    pub shade: &'static str,
    /// Third and fourth series (energies).
    pub series3: &'static str,
    /// Fourth series.
    pub series4: &'static str,
    /// Size of text, marks and lines on the canvases relative to the
    /// default (the projector's are read from the back of a lecture hall).
    pub scale: f64,
    /// The thinnest curve of a plot (CSS px).
    pub min_line: f64,
    /// Leg lengths across the stage's width (fewer: a larger walker).
    pub stage_span: f64,
}

/// The light default.
pub const LIGHT: Palette = Palette {
    background: "#ffffff",
    panel: "#f4f4f4",
    ink: "#1b1b1b",
    muted: "#8a8a8a",
    left: "#1f5fbf",
    right: "#d2600f",
    mass: "#444444",
    trail: "#9db7df",
    sum: "#1b1b1b",
    shade: "#e4e4e4",
    series3: "#117733",
    series4: "#aa3377",
    scale: 1.0,
    min_line: 1.0,
    stage_span: 3.0,
};

/// High contrast on black, for projectors.
pub const PROJECTOR: Palette = Palette {
    background: "#000000",
    panel: "#111111",
    ink: "#ffffff",
    muted: "#bbbbbb",
    left: "#5ab0ff",
    right: "#ffa040",
    mass: "#ffffff",
    trail: "#3d6e9e",
    sum: "#ffffff",
    shade: "#333333",
    series3: "#66ff66",
    series4: "#ff77cc",
    // Tick labels 11 → 16.5 px, axis titles 12 → 18 px, legends 16.5 px.
    scale: 1.5,
    min_line: 2.5,
    stage_span: 2.2,
};

/// Parses `#rrggbb` (the palette's own constants).
pub fn rgb(hex: &str) -> RGBColor {
    let v = u32::from_str_radix(hex.trim_start_matches('#'), 16).unwrap_or(0);
    RGBColor((v >> 16) as u8, (v >> 8) as u8, v as u8)
}

/// How a canvas is drawn apart from its content: its size in device
/// pixels, the device pixel ratio and the theme (by its background and
/// scale). Part of what each canvas compares to skip a redraw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Look {
    /// The canvas's size in device pixels.
    pub size: (u32, u32),
    /// The device pixel ratio.
    pub dpr: f64,
    /// The theme: its background and scale.
    pub theme: (&'static str, f64),
}

impl Look {
    /// The look of `canvas` (fitted to its box) in the theme `pal`.
    pub fn of(canvas: &HtmlCanvasElement, pal: &Palette) -> Look {
        Look {
            size: (canvas.width(), canvas.height()),
            dpr: dom::dpr(),
            theme: (pal.background, pal.scale),
        }
    }
}
