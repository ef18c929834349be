//! The catalogue's syntax: the subset of Project Fluent (FTL 1.0,
//! <https://projectfluent.org/fluent/guide/>) that bslip's message files
//! use, parsed into a [`Catalogue`]. Anything outside it is refused with a
//! [`CatalogueError`] naming the line and column and what is not supported,
//! never skipped (Fluent's own parsers skip broken entries as "junk").
//!
//! Supported:
//! - comments `#`, `##`, `###` (a space or the end of the line after them);
//! - messages `id = pattern`, with attributes (`.title = …`, `.aria-label =
//!   …`) and multiline patterns (continuation lines indented; the common
//!   indentation is removed, as Fluent does);
//! - terms `-name = pattern` and references to them `{ -name }`;
//! - placeables: variables `{ $name }`, message references `{ other-id }`
//!   and `{ other-id.attr }`, string literals `{ "{" }` (escapes `\"`,
//!   `\\`, `\uXXXX`, `\UXXXXXX`), number literals `{ 5 }`;
//! - select expressions on a variable, `{ $n -> [one] … *[other] … }`, with
//!   keys that are plural categories, other names (for string variables)
//!   or number literals, exactly one default `*[…]`.
//!
//! Not supported (an error): functions (`NUMBER(…)`, `DATETIME(…)`: a
//! number's digits come with the argument, [`super::number::Number`]),
//! terms with arguments, select expressions on anything but a variable,
//! and any line that is none of the above.
//!
//! This file: the parser; what it makes is `catalogue.rs`'s (re-exported
//! here).

pub use super::catalogue::{
    Catalogue, CatalogueError, Element, Entries, EntriesIter, Entry, Expr, Key, Pattern, Problem,
};
use super::lang::Lang;

/// A raw pattern piece before the common indentation is removed.
enum Raw {
    Text(String),
    Indent(usize),
    Expr(Expr),
}

struct Parser<'s> {
    src: &'s str,
    b: &'s [u8],
    pos: usize,
}

type Res<T> = Result<T, CatalogueError>;

impl<'s> Parser<'s> {
    /// The error `problem` at byte `at` (one function, not one per result
    /// type: the page's wasm is smaller).
    fn error(&self, at: usize, problem: Problem) -> CatalogueError {
        let before = &self.src[..at.min(self.src.len())];
        let line = before.matches('\n').count() + 1;
        let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        CatalogueError {
            line,
            column,
            problem,
        }
    }

    fn err<T>(&self, at: usize, problem: Problem) -> Res<T> {
        Err(self.error(at, problem))
    }

    fn peek(&self) -> Option<u8> {
        self.b.get(self.pos).copied()
    }

    fn at(&self, i: usize) -> Option<u8> {
        self.b.get(i).copied()
    }

    fn line_of(&self, at: usize) -> usize {
        self.src[..at].matches('\n').count() + 1
    }

    fn skip_inline(&mut self) {
        while self.peek() == Some(b' ') {
            self.pos += 1;
        }
    }

    /// Spaces and line ends.
    fn skip_blank(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\n' | b'\r')) {
            self.pos += 1;
        }
    }

    /// At a line end (or the end): consumes it.
    fn line_end(&mut self) -> Res<()> {
        self.skip_inline();
        match self.peek() {
            None => Ok(()),
            Some(b'\n') => {
                self.pos += 1;
                Ok(())
            }
            Some(b'\r') if self.at(self.pos + 1) == Some(b'\n') => {
                self.pos += 2;
                Ok(())
            }
            _ => self.err(self.pos, Problem::ExpectedLineEnd),
        }
    }

    fn identifier(&mut self) -> Res<String> {
        let start = self.pos;
        if !self.peek().is_some_and(|c| c.is_ascii_alphabetic()) {
            return self.err(start, Problem::ExpectedIdentifier);
        }
        while self
            .peek()
            .is_some_and(|c| c.is_ascii_alphanumeric() || c == b'-' || c == b'_')
        {
            self.pos += 1;
        }
        Ok(self.src[start..self.pos].to_string())
    }

    fn resource(mut self, lang: Lang) -> Res<Catalogue> {
        let mut cat = Catalogue {
            lang,
            messages: Entries::default(),
            terms: Entries::default(),
        };
        // A byte-order mark is not text.
        if self.src.starts_with('\u{feff}') {
            self.pos = 3;
        }
        while let Some(c) = self.peek() {
            match c {
                b'\n' => self.pos += 1,
                b'\r' if self.at(self.pos + 1) == Some(b'\n') => self.pos += 2,
                b' ' => {
                    self.skip_inline();
                    if !matches!(self.peek(), None | Some(b'\n' | b'\r')) {
                        return self.err(self.pos, Problem::NotAnEntry);
                    }
                }
                b'#' => {
                    let start = self.pos;
                    let hashes = self.b[start..].iter().take_while(|&&h| h == b'#').count();
                    self.pos += hashes;
                    if hashes > 3 || !matches!(self.peek(), None | Some(b' ' | b'\n' | b'\r')) {
                        return self.err(start, Problem::BadComment);
                    }
                    while !matches!(self.peek(), None | Some(b'\n')) {
                        self.pos += 1;
                    }
                }
                b'-' => {
                    self.pos += 1;
                    let (id, entry) = self.entry()?;
                    if entry.value.is_none() {
                        return self.err(self.pos, Problem::EmptyPattern);
                    }
                    insert(&self, &mut cat.terms, id, entry, "-")?;
                }
                c if c.is_ascii_alphabetic() => {
                    let (id, entry) = self.entry()?;
                    insert(&self, &mut cat.messages, id, entry, "")?;
                }
                _ => return self.err(self.pos, Problem::NotAnEntry),
            }
        }
        Ok(cat)
    }

    /// `id = pattern` and its attributes, up to and with the line end.
    fn entry(&mut self) -> Res<(String, Entry)> {
        let start = self.pos;
        let id = self.identifier()?;
        self.skip_inline();
        if self.peek() != Some(b'=') {
            return self.err(self.pos, Problem::ExpectedEquals);
        }
        self.pos += 1;
        self.skip_inline();
        let value = self.pattern()?;
        let mut attributes = Vec::new();
        loop {
            // An attribute: a line end, blanks, then `.`.
            let save = self.pos;
            self.skip_blank();
            if self.peek() != Some(b'.') || self.pos == save {
                self.pos = save;
                break;
            }
            self.pos += 1;
            let name = self.identifier()?;
            self.skip_inline();
            if self.peek() != Some(b'=') {
                return self.err(self.pos, Problem::ExpectedEquals);
            }
            self.pos += 1;
            self.skip_inline();
            match self.pattern()? {
                Some(p) => attributes.push((name, p)),
                None => return self.err(self.pos, Problem::EmptyPattern),
            }
        }
        if value.is_none() && attributes.is_empty() {
            return self.err(self.pos, Problem::EmptyPattern);
        }
        self.line_end()?;
        Ok((
            id,
            Entry {
                value,
                attributes,
                line: self.line_of(start),
            },
        ))
    }

    /// A pattern from here: the rest of the line and its indented
    /// continuation lines. None if there is no text at all.
    fn pattern(&mut self) -> Res<Option<Pattern>> {
        let mut raw: Vec<Raw> = Vec::new();
        loop {
            match self.peek() {
                None => break,
                Some(b'{') => raw.push(Raw::Expr(self.placeable()?)),
                Some(b'}') => return self.err(self.pos, Problem::UnbalancedBrace),
                Some(b'\n' | b'\r') => {
                    // A continuation: after blank lines, an indented line
                    // that does not start a variant, an attribute or `}`.
                    let mut p = self.pos;
                    let mut newlines = 0;
                    let (indent, q) = loop {
                        match (self.at(p), self.at(p + 1)) {
                            (Some(b'\n'), _) => p += 1,
                            (Some(b'\r'), Some(b'\n')) => p += 2,
                            _ => break (0, p),
                        }
                        newlines += 1;
                        let spaces = self.b[p..].iter().take_while(|&&c| c == b' ').count();
                        if matches!(self.at(p + spaces), Some(b'\n' | b'\r')) {
                            p += spaces;
                            continue;
                        }
                        break (spaces, p + spaces);
                    };
                    let next = self.at(q);
                    if indent == 0
                        || next.is_none()
                        || matches!(next, Some(b'[' | b'*' | b'.' | b'}'))
                    {
                        break;
                    }
                    if !raw.is_empty() {
                        raw.push(Raw::Text("\n".repeat(newlines)));
                    }
                    raw.push(Raw::Indent(indent));
                    self.pos = q;
                }
                Some(_) => {
                    let start = self.pos;
                    while !matches!(self.peek(), None | Some(b'{' | b'}' | b'\n' | b'\r')) {
                        self.pos += 1;
                    }
                    raw.push(Raw::Text(self.src[start..self.pos].to_string()));
                }
            }
        }
        // Fluent's dedentation: the common indentation of the continuation
        // lines goes; the rest stays.
        let common = raw
            .iter()
            .filter_map(|r| match r {
                Raw::Indent(n) => Some(*n),
                _ => None,
            })
            .min()
            .unwrap_or(0);
        let mut out: Pattern = Vec::new();
        for r in raw {
            let piece = match r {
                Raw::Text(t) => t,
                Raw::Indent(n) => " ".repeat(n - common),
                Raw::Expr(e) => {
                    out.push(Element::Expr(e));
                    continue;
                }
            };
            match out.last_mut() {
                Some(Element::Text(t)) => t.push_str(&piece),
                _ => out.push(Element::Text(piece)),
            }
        }
        // Trailing blanks of the last line are not text.
        if let Some(Element::Text(t)) = out.last_mut() {
            let kept = t.trim_end_matches([' ', '\n', '\r']).len();
            t.truncate(kept);
            if t.is_empty() {
                out.pop();
            }
        }
        out.retain(|e| !matches!(e, Element::Text(t) if t.is_empty()));
        Ok((!out.is_empty()).then_some(out))
    }

    fn placeable(&mut self) -> Res<Expr> {
        let open = self.pos;
        self.pos += 1; // `{`
        self.skip_blank();
        let e = self.inline_expression()?;
        self.skip_blank();
        let e = if self.b[self.pos..].starts_with(b"->") {
            let Expr::Var(var) = e else {
                return self.err(
                    self.pos,
                    Problem::Unsupported("a select expression on anything but a $variable"),
                );
            };
            self.pos += 2;
            self.select(var)?
        } else {
            e
        };
        self.skip_blank();
        if self.peek() != Some(b'}') {
            let at = if self.peek().is_none() {
                open
            } else {
                self.pos
            };
            return self.err(at, Problem::UnclosedPlaceable);
        }
        self.pos += 1;
        Ok(e)
    }

    fn select(&mut self, var: String) -> Res<Expr> {
        let mut variants = Vec::new();
        let mut default = None;
        loop {
            self.skip_blank();
            let at = self.pos;
            let star = self.peek() == Some(b'*');
            if star {
                self.pos += 1;
            }
            if self.peek() != Some(b'[') {
                if star || variants.is_empty() || self.peek() != Some(b'}') {
                    return self.err(self.pos, Problem::ExpectedVariant);
                }
                break;
            }
            self.pos += 1;
            self.skip_blank();
            let key = if self.peek().is_some_and(|c| c.is_ascii_digit() || c == b'-') {
                let lit = self.number_literal()?;
                Key::Number(lit.parse().unwrap_or(f64::NAN))
            } else {
                Key::Name(self.identifier()?)
            };
            self.skip_blank();
            if self.peek() != Some(b']') {
                return self.err(self.pos, Problem::ExpectedVariant);
            }
            self.pos += 1;
            self.skip_inline();
            let Some(value) = self.pattern()? else {
                return self.err(self.pos, Problem::EmptyPattern);
            };
            if star {
                if default.is_some() {
                    return self.err(at, Problem::DefaultVariant);
                }
                default = Some(variants.len());
            }
            variants.push((key, value));
        }
        match default {
            Some(default) => Ok(Expr::Select {
                var,
                variants,
                default,
            }),
            None => self.err(self.pos, Problem::DefaultVariant),
        }
    }

    fn number_literal(&mut self) -> Res<String> {
        let start = self.pos;
        if self.peek() == Some(b'-') {
            self.pos += 1;
        }
        if !self.digits() {
            return self.err(start, Problem::ExpectedExpression);
        }
        if self.peek() == Some(b'.') {
            self.pos += 1;
            if !self.digits() {
                return self.err(self.pos, Problem::ExpectedExpression);
            }
        }
        Ok(self.src[start..self.pos].to_string())
    }

    /// Skips ASCII digits: whether there was one.
    fn digits(&mut self) -> bool {
        let s = self.pos;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.pos += 1;
        }
        self.pos > s
    }

    /// An optional `.attr` after a message or term reference.
    fn attribute_name(&mut self) -> Res<Option<String>> {
        if self.peek() == Some(b'.') {
            self.pos += 1;
            return self.identifier().map(Some);
        }
        Ok(None)
    }

    fn inline_expression(&mut self) -> Res<Expr> {
        match self.peek() {
            Some(b'$') => {
                self.pos += 1;
                Ok(Expr::Var(self.identifier()?))
            }
            Some(b'-') if self.at(self.pos + 1).is_some_and(|c| c.is_ascii_digit()) => {
                Ok(Expr::Num(self.number_literal()?))
            }
            Some(b'-') => {
                self.pos += 1;
                let id = self.identifier()?;
                let attr = self.attribute_name()?;
                self.skip_blank();
                if self.peek() == Some(b'(') {
                    return self.err(self.pos, Problem::Unsupported("terms with arguments"));
                }
                Ok(Expr::Term(id, attr))
            }
            Some(b'"') => self.string_literal().map(Expr::Str),
            Some(c) if c.is_ascii_digit() => Ok(Expr::Num(self.number_literal()?)),
            Some(b'{') => self.placeable(),
            Some(c) if c.is_ascii_alphabetic() => {
                let start = self.pos;
                let id = self.identifier()?;
                if self.peek() == Some(b'(') {
                    return self.err(
                        start,
                        Problem::Unsupported(
                            "functions such as NUMBER() or DATETIME() (a number's digits come with the argument)",
                        ),
                    );
                }
                let attr = self.attribute_name()?;
                Ok(Expr::Message(id, attr))
            }
            _ => self.err(self.pos, Problem::ExpectedExpression),
        }
    }

    fn string_literal(&mut self) -> Res<String> {
        let open = self.pos;
        self.pos += 1;
        let mut out = String::new();
        loop {
            let start = self.pos;
            while !matches!(self.peek(), None | Some(b'"' | b'\\' | b'\n' | b'\r')) {
                self.pos += 1;
            }
            out.push_str(&self.src[start..self.pos]);
            match self.peek() {
                Some(b'"') => {
                    self.pos += 1;
                    return Ok(out);
                }
                Some(b'\\') => {
                    let at = self.pos;
                    self.pos += 1;
                    match self.peek() {
                        Some(c @ (b'\\' | b'"')) => {
                            out.push(c as char);
                            self.pos += 1;
                        }
                        Some(c @ (b'u' | b'U')) => {
                            let n = if c == b'u' { 4 } else { 6 };
                            let hex = self.src.get(self.pos + 1..self.pos + 1 + n);
                            let ch = hex
                                .filter(|h| h.bytes().all(|b| b.is_ascii_hexdigit()))
                                .and_then(|h| u32::from_str_radix(h, 16).ok())
                                .and_then(char::from_u32);
                            match ch {
                                Some(ch) => out.push(ch),
                                None => return self.err(at, Problem::BadEscape),
                            }
                            self.pos += 1 + n;
                        }
                        _ => return self.err(at, Problem::BadEscape),
                    }
                }
                _ => return self.err(open, Problem::UnclosedString),
            }
        }
    }
}

/// Adds `entry` as `id` (shown with `prefix`: "-" for a term) unless it is there.
fn insert(p: &Parser, map: &mut Entries, id: String, entry: Entry, prefix: &str) -> Res<()> {
    let line = entry.line;
    map.insert(id, entry).map_err(|(id, first)| {
        let before = p.src.split('\n').take(line - 1).map(|l| l.len() + 1).sum();
        p.error(before, Problem::Duplicate(format!("{prefix}{id}"), first))
    })
}

impl Catalogue {
    /// Parses the message file `src` of language `lang`.
    pub fn parse(lang: Lang, src: &str) -> Result<Catalogue, CatalogueError> {
        Parser {
            src,
            b: src.as_bytes(),
            pos: 0,
        }
        .resource(lang)
    }
}
