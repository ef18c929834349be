//! Canvas labels measured before they are placed (the canvases drawn by
//! hand: stage, map, return map): the labels' font ([`bslip::plot::FONT`])
//! at a size, a text's width in it (`measureText`, remembered by the
//! page's language, the font and the text: the same labels are measured
//! every frame), the first of several wordings that fits a room, and boxes
//! that must not overlap.

use std::cell::RefCell;
use web_sys::CanvasRenderingContext2d as Ctx;

/// How many widths are remembered; past that the memory starts afresh.
const REMEMBERED: usize = 256;

/// A remembered width: the language and font, the text, the width.
type Width = (String, String, f64);

thread_local! {
    static WIDTHS: RefCell<Vec<Width>> = const { RefCell::new(Vec::new()) };
}

/// Sets `c`'s font to the labels' at `px` device pixels (rounded).
pub fn set_font(c: &Ctx, px: f64) {
    c.set_font(&format!("{}px {}", px.round(), bslip::plot::FONT));
}

/// The width of `text` in `c`'s font (device px).
pub fn width(c: &Ctx, text: &str) -> f64 {
    let lang = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.document_element())
        .and_then(|e| e.get_attribute("lang"))
        .unwrap_or_default();
    let font = format!("{lang} {}", c.font());
    let known = WIDTHS.with_borrow(|ws| {
        ws.iter()
            .find(|(f, t, _)| *f == font && t == text)
            .map(|e| e.2)
    });
    if let Some(w) = known {
        return w;
    }
    let w = c.measure_text(text).map_or(0.0, |m| m.width());
    WIDTHS.with_borrow_mut(|ws| {
        if ws.len() >= REMEMBERED {
            ws.clear();
        }
        ws.push((font, text.to_string(), w));
    });
    w
}

/// `text` in at most `lines` lines no wider than `room` in `c`'s font
/// ([`bslip::plot::layout::wrap_words`]).
pub fn wrapped(c: &Ctx, text: &str, room: f64, lines: usize) -> Vec<String> {
    bslip::plot::layout::wrap_words(text, room, lines, |t| width(c, t))
}

/// The first of `texts` no wider than `room`.
pub fn fitting<'a>(c: &Ctx, texts: &[&'a str], room: f64) -> Option<&'a str> {
    texts.iter().copied().find(|t| width(c, t) <= room)
}

/// A label's box (device px): left, top, right, bottom.
pub type Box4 = [f64; 4];

/// Whether two boxes overlap.
pub fn overlap(a: &Box4, b: &Box4) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

/// Whether `b` lies inside `outer`.
pub fn inside(b: &Box4, outer: &Box4) -> bool {
    b[0] >= outer[0] && b[1] >= outer[1] && b[2] <= outer[2] && b[3] <= outer[3]
}

/// The start of `text` up to its first colon or ellipsis (a sentence's
/// short form where the whole does not fit: "No valid start", "searching").
pub fn first_clause(text: &str) -> &str {
    let end = text.find([':', '…', '：']).unwrap_or(text.len());
    text[..end].trim_end()
}
