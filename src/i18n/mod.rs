//! The page's words in six languages (issue 21): message catalogues in
//! Project Fluent's syntax (`www/locales/{tag}.ftl`, a documented subset:
//! [`syntax`]), formatted with typed arguments ([`mod@format`]), numbers and
//! plural categories through two traits the page implements with the
//! browser's `Intl` ([`number`]), the language chosen from `lang=`, the
//! browser's preferences and English ([`lang`]), and inline markup that a
//! message may carry ([`markup`]). The model's typed values as messages
//! are `bslip::words` (stability, failures, gait status, phases, classes).
//!
//! Pure, like `embed` and `schedule`: no DOM, no web-sys, no I/O, no model;
//! native and wasm32, tested natively (`tests/i18n.rs`). Its own package,
//! `bslip-i18n`, so that the page's wasm gets it optimised for size. English is built in
//! ([`EN_FTL`]); the page fetches another language's file when it is chosen.
//! How to add a language: docs/translating.md.

pub mod catalogue;
pub mod format;
pub mod lang;
pub mod markup;
pub mod number;
pub mod syntax;

pub use format::{Args, FormatError, FormatProblem, Localizer, Msg, Value};
pub use lang::{negotiate, Choice, Lang, Source};
pub use number::{Cldr, Digits, Number, NumberFormat, Plural, PluralRules, Sign};
pub use syntax::{Catalogue, CatalogueError, Problem};

/// The English catalogue, built into the page (and the fallback of every
/// other language).
pub const EN_FTL: &str = include_str!("../../www/locales/en.ftl");

/// The English catalogue, parsed; its syntax is checked by the tests, so
/// this cannot fail for the file the build embeds.
pub fn english() -> Result<Catalogue, CatalogueError> {
    Catalogue::parse(Lang::En, EN_FTL)
}
