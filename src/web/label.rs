//! Canvas labels measured before they are placed (the canvases drawn by
//! hand: stage, map, return map): the labels' font ([`bslip::plot::FONT`])
//! at a size, a text's width in it (`measureText`), the first of several
//! wordings that fits a room, text broken into lines of a width, and
//! boxes that must not overlap.

use web_sys::CanvasRenderingContext2d as Ctx;

/// A label's ink above its baseline, in font sizes (capitals, Δ, brackets).
pub const ASCENT: f64 = 0.8;
/// A label's ink below its baseline, in font sizes (descenders, brackets).
pub const DESCENT: f64 = 0.25;

/// Sets `c`'s font to the labels' at `px` device pixels (rounded).
pub fn set_font(c: &Ctx, px: f64) {
    c.set_font(&format!("{}px {}", px.round(), bslip::plot::FONT));
}

/// The width of `text` in `c`'s font (device px).
pub fn width(c: &Ctx, text: &str) -> f64 {
    c.measure_text(text).map_or(0.0, |m| m.width())
}

/// The first of `texts` no wider than `room`.
pub fn fitting<'a>(c: &Ctx, texts: &[&'a str], room: f64) -> Option<&'a str> {
    texts.iter().copied().find(|t| width(c, t) <= room)
}

/// `text` broken at spaces into lines no wider than `room` (a word wider
/// than `room` alone on its line).
pub fn lines(c: &Ctx, text: &str, room: f64) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match out.last_mut() {
            Some(line) if width(c, &format!("{line} {word}")) <= room => {
                line.push(' ');
                line.push_str(word);
            }
            _ => out.push(word.to_string()),
        }
    }
    out
}

/// A label's box (device px): left, top, right, bottom.
pub type Box4 = [f64; 4];

/// The box of `text` drawn at (`x`, baseline `y`) in a font of `px`.
pub fn ink(c: &Ctx, text: &str, x: f64, y: f64, px: f64) -> Box4 {
    [x, y - ASCENT * px, x + width(c, text), y + DESCENT * px]
}

/// Whether two boxes overlap.
pub fn overlap(a: &Box4, b: &Box4) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

/// Whether `b` lies inside `outer`.
pub fn inside(b: &Box4, outer: &Box4) -> bool {
    b[0] >= outer[0] && b[1] >= outer[1] && b[2] <= outer[2] && b[3] <= outer[3]
}
