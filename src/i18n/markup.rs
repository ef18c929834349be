//! Inline markup in a message: a few text-level HTML elements without
//! attributes (`<kbd>Space</kbd>`, `α<sub>0</sub>`, `<i>title</i>`,
//! `<b>Try:</b>`), which the page builds as elements with text, never by
//! parsing HTML (nothing from a catalogue is inserted as HTML). `&lt;`,
//! `&gt;` and `&amp;` stand for `<`, `>` and `&`. Anything else that looks
//! like a tag is a [`MarkupError`].

use std::fmt;

/// The elements a message may contain.
pub const ELEMENTS: [&str; 6] = ["kbd", "sub", "sup", "i", "b", "abbr"];

/// A piece of a message's text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Span {
    /// Plain text.
    Text(String),
    /// An element of [`ELEMENTS`] with its (plain) text.
    Element(&'static str, String),
}

/// Markup the page does not build.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MarkupError {
    /// Byte offset in the text.
    pub at: usize,
    /// What is wrong.
    pub what: &'static str,
}

impl fmt::Display for MarkupError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "at character {}: {} (allowed: <kbd>, <sub>, <sup>, <i>, <b>, <abbr> without attributes or nesting; &lt; &gt; &amp;)",
            self.at, self.what
        )
    }
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

/// `text` as spans.
pub fn parse(text: &str) -> Result<Vec<Span>, MarkupError> {
    let mut out = Vec::new();
    let mut rest = text;
    let mut offset = 0;
    while let Some(open) = rest.find('<') {
        if open > 0 {
            out.push(Span::Text(unescape(&rest[..open])));
        }
        let after = &rest[open + 1..];
        let name_len = after.find('>').ok_or(MarkupError {
            at: offset + open,
            what: "a < that opens no tag (write &lt;)",
        })?;
        let name = &after[..name_len];
        let Some(el) = ELEMENTS.iter().copied().find(|e| *e == name) else {
            return Err(MarkupError {
                at: offset + open,
                what: "an element that is not allowed, or with attributes",
            });
        };
        let body = &after[name_len + 1..];
        let close = format!("</{el}>");
        let end = body.find(&close).ok_or(MarkupError {
            at: offset + open,
            what: "an element that is not closed",
        })?;
        let inner = &body[..end];
        if inner.contains('<') {
            return Err(MarkupError {
                at: offset + open,
                what: "nested elements",
            });
        }
        out.push(Span::Element(el, unescape(inner)));
        let used = open + 1 + name_len + 1 + end + close.len();
        offset += used;
        rest = &rest[used..];
    }
    if rest.contains('>') {
        return Err(MarkupError {
            at: offset + rest.find('>').unwrap_or(0),
            what: "a > outside a tag (write &gt;)",
        });
    }
    if !rest.is_empty() {
        out.push(Span::Text(unescape(rest)));
    }
    Ok(out)
}

/// The text without its markup (what a screen reader or `textContent` gets).
pub fn plain(spans: &[Span]) -> String {
    spans
        .iter()
        .map(|s| match s {
            Span::Text(t) | Span::Element(_, t) => t.as_str(),
        })
        .collect()
}
