//! What every figure lays out with: the result of a drawing, the room an
//! area has, the labels' font, the size of a text and how it fits.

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

/// The labels' font stack, the same on the canvases and in the CLI's SVG:
/// families with Arial's metrics on each engine's usual systems — Arial
/// (Windows, macOS, iOS and iPadOS), Liberation Sans (Linux; Debian's
/// `fonts-liberation`), Arimo (ChromeOS), Helvetica (older macOS) — then
/// the generic sans-serif (Android's Roboto). Every label is still
/// measured where it is placed (the backend's text estimate, `measureText`
/// in the page), so a wider fallback moves or shortens labels rather than
/// overlapping them.
pub const FONT: &str = "Arial, Liberation Sans, Arimo, Helvetica, sans-serif";

/// The labels' font ([`FONT`]) at `px` pixels. Named by its
/// [`FontFamily::Name`] variant, not parsed from its name: parsing
/// lowercases the name, which would put Unicode case tables into the
/// page's wasm.
pub fn font(px: f64) -> FontDesc<'static> {
    FontDesc::new(FontFamily::Name(FONT), px, FontStyle::Normal)
}

/// The size (width, height in pixels) of `text` in `font` as the backend
/// of `area` estimates it (`DrawingBackend::estimate_text_size`, turned
/// with the font's transform like `FontDesc::box_size`): plotters' layout
/// of the font — on a canvas the browser's layout of the font (a measured
/// span, which the page's backend remembers), in SVG a per-character
/// estimate.
pub fn text_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    font: &TextStyle,
) -> (i32, i32) {
    area.estimate_text_size(text, font)
        .map_or((0, 0), |(w, h)| {
            let (w, h) = font.font.get_transform().transform(w as i32, h as i32);
            (w.abs(), h.abs())
        })
}

/// `text` as it fits `room` pixels in `font` on `area`: whole, or its
/// first words and "…"; `None` where not even the first word does.
pub fn fit_words<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    font: &TextStyle,
    room: i32,
) -> Option<String> {
    let mut t = text.to_string();
    while text_size(area, &t, font).0 > room {
        let cut = t.trim_end_matches('…').rfind(' ')?;
        t.truncate(cut);
        t.push('…');
    }
    Some(t)
}

/// How many tick labels `width` (pixels) of axis holds, at most `most`, for
/// labels `label` pixels long: at least 1.6 label lengths from one to the
/// next.
pub fn label_count(width: i32, label: i32, most: usize) -> usize {
    ((width as f64 / (1.6 * label.max(1) as f64)) as usize).clamp(1, most)
}
