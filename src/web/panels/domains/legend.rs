//! [`Legend`]: where the map's legend goes and how an entry's words fit
//! there: each entry a swatch and its words in one or two lines
//! ([`crate::panels::label::wrapped`]), below each other while they fit.
//! An entry whose words do not fit is not drawn (nor any after it), so no
//! swatch goes without its name.

use crate::panels::label;
use crate::shell::dom;
use web_sys::CanvasRenderingContext2d as Ctx;

/// An entry's first row (its swatch's) and each further line of its
/// words (CSS px).
const ROW: f64 = 20.0;
const LINE: f64 = 14.0;
/// The most lines of an entry's words.
const LINES: usize = 2;

/// The legend's place on the canvas (device px).
pub(super) struct Legend {
    /// The swatches' left edge.
    pub x: f64,
    /// The room for an entry's words, right of its swatch.
    pub room: f64,
    /// The lowest y an entry may reach.
    pub bottom: f64,
}

impl Legend {
    /// The words of an entry at `y`, as they fit, and the entry's height;
    /// `None` where not even a word fits, or the entry would reach below
    /// the bottom.
    pub(super) fn entry(&self, c: &Ctx, text: &str, y: f64) -> Option<(Vec<String>, f64)> {
        let dpr = dom::dpr();
        let lines = label::wrapped(c, text, self.room, LINES);
        let tall = (ROW + LINE * lines.len().saturating_sub(1) as f64) * dpr;
        (!lines.is_empty() && y + tall <= self.bottom).then_some((lines, tall))
    }

    /// Draws an entry's lines right of its swatch, the entry's top at `y`.
    pub(super) fn words(&self, c: &Ctx, lines: &[String], y: f64) {
        let dpr = dom::dpr();
        for (i, line) in lines.iter().enumerate() {
            let at = y + (12.0 + LINE * i as f64) * dpr;
            let _ = c.fill_text(line, self.x + 20.0 * dpr, at);
        }
    }
}
