//! What every figure lays out with: the result of a drawing, the room an
//! area has, the labels' font, the size of a text and how it fits.

use crate::i18n::number::apply_sign;
use crate::i18n::{Cldr, Lang, Number, NumberFormat};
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

/// How a figure writes the numbers of its tick labels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Ticks {
    /// Plotters' own ("0.5", "8.0"): the CLI's figures.
    #[default]
    Plotters,
    /// In a language's numbers ([`tick_in`]): the page's figures.
    In(Lang),
}

/// A tick label in `lang`'s numbers: CLDR's decimal mark, and as many
/// digits as the value needs, to 1e-6 ("0,5", "8", "0,97" in German).
pub fn tick_in(lang: Lang, v: f64) -> String {
    let n = Number::compact((v * 1e6).round() / 1e6 + 0.0);
    apply_sign(&n, Cldr.format(lang, &n))
}

/// `text` in at most `lines` lines no wider than `room` by `width`,
/// broken between words (at spaces). A word wider than `room`, and the last
/// line where more words follow, are cut short with "…". Where nothing is
/// cut, the lines joined by spaces are the text's words; no line is empty.
/// No lines where not even the first character and "…" fit (or `lines` is
/// 0): the only case in which a text gets none.
pub fn wrap_words(text: &str, room: f64, lines: usize, width: impl Fn(&str) -> f64) -> Vec<String> {
    let fits = |t: &str| width(t) <= room;
    // `t` cut to what fits with "…" (at least one character), or None.
    let cut = |t: &str| -> Option<String> {
        let mut end = t.len();
        loop {
            end = t[..end].char_indices().next_back()?.0;
            let head = t[..end].trim_end();
            if head.is_empty() {
                return None;
            }
            let short = format!("{head}…");
            if fits(&short) {
                return Some(short);
            }
        }
    };
    let words: Vec<&str> = text.split(' ').filter(|w| !w.is_empty()).collect();
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < words.len() && out.len() < lines {
        let last = out.len() + 1 == lines;
        let mut line = words[i].to_string();
        i += 1;
        while i < words.len() && fits(&format!("{line} {}", words[i])) {
            line = format!("{line} {}", words[i]);
            i += 1;
        }
        if last && i < words.len() {
            // More words than lines: the last line shows that it goes on.
            line = format!("{line} {}", words[i..].join(" "));
            i = words.len();
        }
        if !fits(&line) {
            match cut(&line) {
                Some(short) => line = short,
                None => break,
            }
        }
        out.push(line);
    }
    out
}

/// How many tick labels `width` (pixels) of axis holds, at most `most`, for
/// labels `label` pixels long: at least 1.6 label lengths from one to the
/// next.
pub fn label_count(width: i32, label: i32, most: usize) -> usize {
    ((width as f64 / (1.6 * label.max(1) as f64)) as usize).clamp(1, most)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 10 px a character.
    fn mono(t: &str) -> f64 {
        10.0 * t.chars().count() as f64
    }

    #[test]
    fn words_wrap_into_the_room_and_are_cut_only_where_they_must() {
        // (text, room px, lines, expected)
        let table: [(&str, f64, usize, &[&str]); 9] = [
            ("fold (λ = +1)", 200.0, 2, &["fold (λ = +1)"]),
            (
                "Neimark–Sacker (|λ| = 1)",
                150.0,
                2,
                &["Neimark–Sacker", "(|λ| = 1)"],
            ),
            (
                "Gehen, 2 Maxima, symmetrisch",
                160.0,
                2,
                &["Gehen, 2 Maxima,", "symmetrisch"],
            ),
            (
                "Gehen, 8+ Maxima, asymmetrisch",
                120.0,
                2,
                &["Gehen, 8+", "Maxima, asy…"],
            ),
            ("Verzweigungspunkt", 100.0, 2, &["Verzweigu…"]),
            ("a b", 10.0, 2, &["a", "b"]),
            ("ab", 10.0, 2, &[]),
            ("ab", 20.0, 0, &[]),
            ("  two  spaces ", 200.0, 2, &["two spaces"]),
        ];
        for (text, room, lines, want) in table {
            let got = wrap_words(text, room, lines, mono);
            assert_eq!(got, want, "{text:?} in {room} px, {lines} lines");
        }
    }

    #[test]
    fn wrapped_lines_fit_and_keep_the_words_in_order() {
        let text =
            "the complex pair of eigenvalues leaves the unit circle: past it a disturbance circles";
        for room in [30.0, 60.0, 95.0, 140.0, 300.0, 2000.0] {
            for lines in 1..6 {
                let got = wrap_words(text, room, lines, mono);
                assert!(
                    !got.is_empty() && got.len() <= lines,
                    "{room} px, {lines}: {got:?}"
                );
                assert!(
                    got.iter().all(|l| mono(l) <= room && !l.is_empty()),
                    "{room}: {got:?}"
                );
                let joined = got.join(" ");
                if !joined.contains('…') {
                    assert_eq!(joined, text, "uncut: every word");
                }
                // What shows is the text's, in order: each character shown
                // (but "…") is found after the one before it.
                let mut rest = text.chars();
                for ch in joined.chars().filter(|c| *c != '…' && *c != ' ') {
                    assert!(rest.any(|t| t == ch), "{room} px, {lines}: {got:?}");
                }
            }
        }
    }

    #[test]
    fn a_tick_is_written_in_the_languages_numbers() {
        let table = [
            (Lang::En, 0.5, "0.5"),
            (Lang::De, 0.5, "0,5"),
            (Lang::Fr, -0.02, "-0,02"),
            (Lang::De, 8.0, "8"),
            (Lang::En, 0.97, "0.97"),
            (Lang::De, -0.0, "0"),
            (Lang::En, 0.1 + 0.2, "0.3"),
        ];
        for (lang, v, want) in table {
            assert_eq!(tick_in(lang, v), want, "{lang:?} {v}");
        }
    }
}
