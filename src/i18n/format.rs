//! Formatting a message: its id, typed arguments ([`Args`]: numbers with
//! their digits, strings), the language's catalogue with English behind it,
//! and the language's number format and plural rules ([`NumberFormat`],
//! [`PluralRules`]). A failure is a typed [`FormatError`], never the id
//! passed off as text (except by [`Localizer::text`], which says so).

use super::lang::Lang;
use super::number::{apply_sign, Digits, Number, NumberFormat, Plural, PluralRules};
use super::syntax::{Catalogue, Element, Entry, Expr, Key, Pattern};
use std::collections::BTreeSet;
use std::fmt;

/// An argument's value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A number, shown in the language's format; selects by its plural
    /// category (or a number key of its value).
    Num(Number),
    /// A string, shown as it is; selects the variant of its name.
    Str(String),
}

/// The arguments of a message, by name (without the `$`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Args {
    items: Vec<(&'static str, Value)>,
}

impl Args {
    /// No arguments.
    pub fn new() -> Args {
        Args::default()
    }

    /// With the number `$name`.
    pub fn num(mut self, name: &'static str, n: Number) -> Args {
        self.items.push((name, Value::Num(n)));
        self
    }

    /// With the string `$name`.
    pub fn str(mut self, name: &'static str, s: impl Into<String>) -> Args {
        self.items.push((name, Value::Str(s.into())));
        self
    }

    /// `$name`'s value (the last one given).
    pub fn get(&self, name: &str) -> Option<&Value> {
        self.items
            .iter()
            .rev()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v)
    }

    /// The names given.
    pub fn names(&self) -> impl Iterator<Item = &'static str> + '_ {
        self.items.iter().map(|(n, _)| *n)
    }
}

/// A message to show: its id and arguments (what `bslip::words` builds
/// from the model's typed values).
#[derive(Clone, Debug, PartialEq)]
pub struct Msg {
    /// The message id.
    pub id: &'static str,
    /// Its arguments.
    pub args: Args,
}

impl Msg {
    /// Message `id` with `args`.
    pub fn new(id: &'static str, args: Args) -> Msg {
        Msg { id, args }
    }

    /// Message `id` without arguments.
    pub fn plain(id: &'static str) -> Msg {
        Msg::new(id, Args::new())
    }
}

/// Why a message could not be formatted.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FormatProblem {
    /// No message of that id (or term of that name).
    UnknownMessage,
    /// The message has no attribute of that name.
    UnknownAttribute(String),
    /// The message has attributes only.
    NoValue,
    /// An argument the message uses was not given.
    MissingArgument(String),
    /// Message references nested deeper than [`MAX_DEPTH`] (a cycle).
    TooDeep,
}

/// A failure to format message `id`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FormatError {
    /// The message (or `-term`) it concerns.
    pub id: String,
    /// What went wrong.
    pub problem: FormatProblem,
}

impl fmt::Display for FormatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let id = &self.id;
        match &self.problem {
            FormatProblem::UnknownMessage => write!(f, "no message {id}"),
            FormatProblem::UnknownAttribute(a) => write!(f, "message {id} has no attribute .{a}"),
            FormatProblem::NoValue => write!(f, "message {id} has attributes only, no value"),
            FormatProblem::MissingArgument(a) => write!(f, "message {id} needs the argument ${a}"),
            FormatProblem::TooDeep => write!(
                f,
                "message {id}: references nested deeper than {MAX_DEPTH} (a cycle?)"
            ),
        }
    }
}

impl std::error::Error for FormatError {}

/// The deepest nesting of message and term references.
pub const MAX_DEPTH: usize = 8;

/// Formats messages of one language, falling back to English.
pub struct Localizer<'a> {
    /// The language's catalogue.
    pub main: &'a Catalogue,
    /// English, for a message the language lacks (None: no fallback).
    pub fallback: Option<&'a Catalogue>,
    /// The number format.
    pub numbers: &'a dyn NumberFormat,
    /// The plural rules.
    pub plurals: &'a dyn PluralRules,
}

struct Scope<'a> {
    cat: &'a Catalogue,
    numbers: &'a dyn NumberFormat,
    plurals: &'a dyn PluralRules,
}

impl Scope<'_> {
    fn lang(&self) -> Lang {
        self.cat.lang
    }

    fn number(&self, n: &Number) -> String {
        apply_sign(n, self.numbers.format(self.lang(), n))
    }

    fn entry(&self, id: &str, attr: Option<&str>, term: bool) -> Result<&Pattern, FormatError> {
        let map = if term {
            &self.cat.terms
        } else {
            &self.cat.messages
        };
        let fail = |problem| FormatError {
            id: if term {
                format!("-{id}")
            } else {
                id.to_string()
            },
            problem,
        };
        let e: &Entry = map
            .get(id)
            .ok_or_else(|| fail(FormatProblem::UnknownMessage))?;
        match attr {
            None => e.value.as_ref().ok_or_else(|| fail(FormatProblem::NoValue)),
            Some(a) => e
                .attributes
                .iter()
                .find(|(n, _)| n == a)
                .map(|(_, p)| p)
                .ok_or_else(|| fail(FormatProblem::UnknownAttribute(a.to_string()))),
        }
    }

    fn pattern(
        &self,
        id: &str,
        p: &Pattern,
        args: &Args,
        depth: usize,
        out: &mut String,
    ) -> Result<(), FormatError> {
        if depth > MAX_DEPTH {
            return Err(FormatError {
                id: id.to_string(),
                problem: FormatProblem::TooDeep,
            });
        }
        for e in p {
            match e {
                Element::Text(t) => out.push_str(t),
                Element::Expr(x) => self.expr(id, x, args, depth, out)?,
            }
        }
        Ok(())
    }

    fn arg<'v>(&self, id: &str, args: &'v Args, name: &str) -> Result<&'v Value, FormatError> {
        args.get(name).ok_or_else(|| FormatError {
            id: id.to_string(),
            problem: FormatProblem::MissingArgument(name.to_string()),
        })
    }

    fn expr(
        &self,
        id: &str,
        x: &Expr,
        args: &Args,
        depth: usize,
        out: &mut String,
    ) -> Result<(), FormatError> {
        match x {
            Expr::Var(name) => match self.arg(id, args, name)? {
                Value::Num(n) => out.push_str(&self.number(n)),
                Value::Str(s) => out.push_str(s),
            },
            Expr::Str(s) | Expr::Num(s) => out.push_str(s),
            Expr::Message(m, attr) => {
                let p = self.entry(m, attr.as_deref(), false)?;
                self.pattern(m, p, args, depth + 1, out)?;
            }
            Expr::Term(t, attr) => {
                let p = self.entry(t, attr.as_deref(), true)?;
                self.pattern(t, p, &Args::new(), depth + 1, out)?;
            }
            Expr::Select {
                var,
                variants,
                default,
            } => {
                let chosen = match self.arg(id, args, var)? {
                    Value::Str(s) => variants
                        .iter()
                        .position(|(k, _)| matches!(k, Key::Name(n) if n == s)),
                    Value::Num(n) => {
                        let shown = self.shown_value(n);
                        let exact = variants
                            .iter()
                            .position(|(k, _)| matches!(k, Key::Number(v) if *v == shown));
                        let cat: Plural = self.plurals.plural(self.lang(), n);
                        exact.or_else(|| {
                            variants
                                .iter()
                                .position(|(k, _)| matches!(k, Key::Name(n) if n == cat.key()))
                        })
                    }
                };
                let (_, p) = &variants[chosen.unwrap_or(*default)];
                self.pattern(id, p, args, depth, out)?;
            }
        }
        Ok(())
    }

    /// The value of `n` as its digits show it (for number keys such as
    /// `[0]`): rounded to its fraction digits.
    fn shown_value(&self, n: &Number) -> f64 {
        match n.digits {
            Digits::Fraction { max, .. } => {
                let p = 10f64.powi(max.min(20) as i32);
                (n.value * p).round() / p
            }
            Digits::Significant(_) => n.value,
        }
    }
}

impl<'a> Localizer<'a> {
    fn scope(&self, cat: &'a Catalogue) -> Scope<'a> {
        Scope {
            cat,
            numbers: self.numbers,
            plurals: self.plurals,
        }
    }

    fn in_catalogue(
        &self,
        cat: &'a Catalogue,
        id: &str,
        attr: Option<&str>,
        args: &Args,
    ) -> Result<String, FormatError> {
        let s = self.scope(cat);
        let p = s.entry(id, attr, false)?;
        let mut out = String::new();
        s.pattern(id, p, args, 0, &mut out)?;
        Ok(out)
    }

    /// The value of message `id` with `args`, in the language, else in
    /// English (with English numbers: a message the language lacks is
    /// English throughout); the language's error when neither has it.
    pub fn format(&self, id: &str, args: &Args) -> Result<String, FormatError> {
        self.format_attr(id, None, args)
    }

    /// The attribute `attr` of message `id` (`None`: its value), as
    /// [`Localizer::format`].
    pub fn format_attr(
        &self,
        id: &str,
        attr: Option<&str>,
        args: &Args,
    ) -> Result<String, FormatError> {
        match self.in_catalogue(self.main, id, attr, args) {
            Ok(s) => Ok(s),
            Err(e) => match self.fallback {
                Some(en) if !std::ptr::eq(en, self.main) => {
                    self.in_catalogue(en, id, attr, args).map_err(|_| e)
                }
                _ => Err(e),
            },
        }
    }

    /// `msg` formatted; if that fails (which the tests rule out for the
    /// page's own messages), its id in brackets, `[notice-x]`, so that the
    /// gap shows on screen and in the tests.
    pub fn text(&self, msg: &Msg) -> String {
        self.format(msg.id, &msg.args)
            .unwrap_or_else(|_| format!("[{}]", msg.id))
    }
}

impl Catalogue {
    /// The message ids.
    pub fn ids(&self) -> impl Iterator<Item = &str> {
        self.messages.keys().map(String::as_str)
    }

    /// The variables (`$name`, without `$`) message `id` uses in its value
    /// and attributes, selectors included; None if there is no such message.
    pub fn variables(&self, id: &str) -> Option<BTreeSet<String>> {
        let e = self.messages.get(id)?;
        let mut out = BTreeSet::new();
        for p in e.value.iter().chain(e.attributes.iter().map(|(_, p)| p)) {
            collect(p, &mut out);
        }
        Some(out)
    }

    /// The attribute names of message `id`.
    pub fn attribute_names(&self, id: &str) -> Option<BTreeSet<String>> {
        let e = self.messages.get(id)?;
        Some(e.attributes.iter().map(|(n, _)| n.clone()).collect())
    }
}

fn collect(p: &Pattern, out: &mut BTreeSet<String>) {
    for e in p {
        if let Element::Expr(x) = e {
            collect_expr(x, out);
        }
    }
}

fn collect_expr(x: &Expr, out: &mut BTreeSet<String>) {
    match x {
        Expr::Var(v) => {
            out.insert(v.clone());
        }
        Expr::Select { var, variants, .. } => {
            out.insert(var.clone());
            for (_, p) in variants {
                collect(p, out);
            }
        }
        Expr::Message(..) | Expr::Term(..) | Expr::Str(_) | Expr::Num(_) => {}
    }
}
