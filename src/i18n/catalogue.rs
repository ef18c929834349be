//! A parsed message file ([`Catalogue`]): its messages and terms by id
//! ([`Entries`]), each a pattern of text and placeables ([`Element`],
//! [`Expr`]); and what can be wrong in a file ([`CatalogueError`],
//! [`Problem`]). The syntax that makes one is `syntax.rs`'s.

use super::lang::Lang;
use std::fmt;

/// A key of a select expression's variant.
#[derive(Clone, Debug, PartialEq)]
pub enum Key {
    /// A name: a plural category (`one`, `other`) or a string's value.
    Name(String),
    /// A number literal: matches a number argument of that value.
    Number(f64),
}

/// An expression inside `{ }`.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// `$name`.
    Var(String),
    /// `other-id` or `other-id.attr`.
    Message(String, Option<String>),
    /// `-term` or `-term.attr`.
    Term(String, Option<String>),
    /// `"text"`, escapes resolved.
    Str(String),
    /// A number literal, as written.
    Num(String),
    /// `$var -> [key] … *[default] …`.
    Select {
        /// The variable selected on.
        var: String,
        /// The variants, in the file's order.
        variants: Vec<(Key, Pattern)>,
        /// The index of the default variant.
        default: usize,
    },
}

/// A piece of a pattern.
#[derive(Clone, Debug, PartialEq)]
pub enum Element {
    /// Text as it is shown.
    Text(String),
    /// A placeable.
    Expr(Expr),
}

/// A pattern: text and placeables.
pub type Pattern = Vec<Element>;

/// A message or a term: its value and attributes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Entry {
    /// The value (a message may have attributes only).
    pub value: Option<Pattern>,
    /// The attributes by name, in the file's order.
    pub attributes: Vec<(String, Pattern)>,
    /// The line of its id.
    pub line: usize,
}

/// Entries by id, sorted (a `Vec` searched by bisection: smaller in the
/// page's wasm than a `BTreeMap`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Entries(Vec<(String, Entry)>);

/// The iterator of [`Entries`] by reference.
pub type EntriesIter<'a> = std::iter::Map<
    std::slice::Iter<'a, (String, Entry)>,
    fn(&(String, Entry)) -> (&String, &Entry),
>;

impl Entries {
    fn find(&self, id: &str) -> Result<usize, usize> {
        self.0.binary_search_by(|(k, _)| k.as_str().cmp(id))
    }

    /// The entry `id`.
    pub fn get(&self, id: &str) -> Option<&Entry> {
        self.find(id).ok().map(|i| &self.0[i].1)
    }

    /// Adds `entry` as `id`; if one is there, `id` back with its line.
    pub(crate) fn insert(&mut self, id: String, entry: Entry) -> Result<(), (String, usize)> {
        match self.find(&id) {
            Ok(i) => Err((id, self.0[i].1.line)),
            Err(i) => {
                self.0.insert(i, (id, entry));
                Ok(())
            }
        }
    }

    /// The ids, sorted.
    pub fn keys(&self) -> impl Iterator<Item = &String> {
        self.0.iter().map(|(k, _)| k)
    }

    /// How many.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// None at all.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// (id, entry), sorted by id.
    pub fn iter(&self) -> EntriesIter<'_> {
        self.0.iter().map(|(k, v)| (k, v))
    }
}

impl<'a> IntoIterator for &'a Entries {
    type Item = (&'a String, &'a Entry);
    type IntoIter = EntriesIter<'a>;
    fn into_iter(self) -> EntriesIter<'a> {
        self.iter()
    }
}

impl std::ops::Index<&str> for Entries {
    type Output = Entry;
    /// The entry `id`; panics if there is none (tests).
    fn index(&self, id: &str) -> &Entry {
        self.get(id).unwrap_or_else(|| panic!("no entry {id}"))
    }
}

/// A parsed message file of one language.
#[derive(Clone, Debug, PartialEq)]
pub struct Catalogue {
    /// Its language.
    pub lang: Lang,
    /// The messages by id.
    pub messages: Entries,
    /// The terms by name (without the `-`).
    pub terms: Entries,
}

/// What is wrong at a place of a message file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Problem {
    /// A line that is not a message, a term, a comment or the indented
    /// continuation of one.
    NotAnEntry,
    /// A `#` not followed by a space.
    BadComment,
    /// Expected an identifier (a letter, then letters, digits, `-`, `_`).
    ExpectedIdentifier,
    /// Expected `=` after the id.
    ExpectedEquals,
    /// A message with neither a value nor attributes, a term or attribute
    /// without a value, or a variant without text.
    EmptyPattern,
    /// The id was defined before (on the given line).
    Duplicate(String, usize),
    /// A `}` outside a placeable (write `{ "}" }`).
    UnbalancedBrace,
    /// A placeable not closed by `}`.
    UnclosedPlaceable,
    /// Expected a variable, message, term, string or number in `{ }`.
    ExpectedExpression,
    /// A string literal not closed on its line.
    UnclosedString,
    /// An unknown escape in a string literal.
    BadEscape,
    /// Expected `[key]` or `*[key]` in a select expression.
    ExpectedVariant,
    /// A select expression without exactly one default `*[…]`.
    DefaultVariant,
    /// Something Fluent allows but this subset does not.
    Unsupported(&'static str),
    /// Text after the end of an entry on its line.
    ExpectedLineEnd,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Problem::NotAnEntry => write!(f, "not a message, term or comment (a message is `id = text`; continuation lines are indented)"),
            Problem::BadComment => write!(f, "a comment is #, ## or ### followed by a space"),
            Problem::ExpectedIdentifier => write!(f, "expected an identifier (a letter, then letters, digits, - or _)"),
            Problem::ExpectedEquals => write!(f, "expected = after the identifier"),
            Problem::EmptyPattern => write!(f, "expected text: a message needs a value or attributes, a term, attribute or variant a value"),
            Problem::Duplicate(id, line) => write!(f, "{id} is defined twice (first on line {line})"),
            Problem::UnbalancedBrace => write!(f, "a }} outside a placeable (write {{ \"}}\" }} for the character)"),
            Problem::UnclosedPlaceable => write!(f, "expected }} to close the placeable"),
            Problem::ExpectedExpression => write!(f, "expected $variable, message-id, -term, \"string\" or a number inside {{ }}"),
            Problem::UnclosedString => write!(f, "the string literal is not closed on its line"),
            Problem::BadEscape => write!(f, "unknown escape in a string literal (allowed: \\\\, \\\", \\uXXXX, \\UXXXXXX)"),
            Problem::ExpectedVariant => write!(f, "expected a variant [key] or *[key] of the select expression"),
            Problem::DefaultVariant => write!(f, "a select expression needs exactly one default variant *[key]"),
            Problem::Unsupported(what) => write!(f, "not supported by bslip's catalogues: {what} (docs/translating.md)"),
            Problem::ExpectedLineEnd => write!(f, "expected the end of the line"),
        }
    }
}

/// A message file that cannot be read, with the place (1-based).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CatalogueError {
    /// The line.
    pub line: usize,
    /// The column (in characters).
    pub column: usize,
    /// What is wrong there.
    pub problem: Problem,
}

impl fmt::Display for CatalogueError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "line {}, column {}: {}",
            self.line, self.column, self.problem
        )
    }
}

impl std::error::Error for CatalogueError {}
