//! The page's words (issue 21): the language shown, its catalogue with
//! English behind it, and the one number format of the screen.
//!
//! One set of words per thread (the page's main thread; natively each test
//! thread starts in English), so that any code that writes text for the
//! screen calls [`tr`] / [`t`] / [`num`] without a localizer threaded
//! through every panel. Switching the language is [`install`]; what is on
//! screen is written again by the page (its panels' redraw keys carry
//! [`generation`]). Numbers for URLs, CSV, JSON and `postMessage` never go
//! through here: they keep `text::num` / `format!` with a decimal point.
//!
//! Numbers and plurals are `bslip::i18n::Cldr` (a decimal separator per
//! language and the CLDR plural rules of the six languages, in Rust), not
//! the browser's `Intl`: the same digits natively (the page's core is
//! tested natively) and in every browser, no `js_sys::Intl` glue, and its
//! rounding is already the one the tests check against `Intl`
//! (`tools/i18n/check-intl.mjs`).

use bslip::i18n::{Args, Catalogue, Cldr, Lang, Localizer, Msg, Number};
use std::cell::RefCell;

struct Words {
    en: Catalogue,
    other: Option<Catalogue>,
    generation: u32,
}

/// English before [`set_english`]: natively the file compiled in (the
/// tests' words); in the page none, until the page has read the file the
/// loader fetched beside the module (not compiled in: 6 kB gzip less wasm).
fn english_at_first() -> Catalogue {
    #[cfg(not(target_arch = "wasm32"))]
    let cat = bslip::i18n::english();
    #[cfg(target_arch = "wasm32")]
    let cat = Catalogue::parse(Lang::En, "");
    // en.ftl is parsed by `tests/i18n.rs`, and "" is an empty catalogue.
    cat.expect("www/locales/en.ftl parses (tests/i18n.rs)")
}

thread_local! {
    static WORDS: RefCell<Words> = RefCell::new(Words {
        en: english_at_first(),
        other: None,
        generation: 0,
    });
}

/// The English catalogue (the fallback of every language) from now on.
pub fn set_english(en: Catalogue) {
    WORDS.with(|w| {
        let mut w = w.borrow_mut();
        w.en = en;
        w.generation = w.generation.wrapping_add(1);
    })
}

fn with<R>(f: impl FnOnce(&Localizer) -> R) -> R {
    WORDS.with(|w| {
        let w = w.borrow();
        let l = Localizer {
            main: w.other.as_ref().unwrap_or(&w.en),
            fallback: Some(&w.en),
            numbers: &Cldr,
            plurals: &Cldr,
        };
        f(&l)
    })
}

/// The language on screen.
pub fn lang() -> Lang {
    WORDS.with(|w| w.borrow().other.as_ref().map_or(Lang::En, |c| c.lang))
}

/// Bumped by every [`install`]: part of the redraw key of whatever shows words.
pub fn generation() -> u32 {
    WORDS.with(|w| w.borrow().generation)
}

/// Shows `cat`'s language from now on (`None`: English).
pub fn install(cat: Option<Catalogue>) {
    WORDS.with(|w| {
        let mut w = w.borrow_mut();
        w.other = cat.filter(|c| c.lang != Lang::En);
        w.generation = w.generation.wrapping_add(1);
    })
}

/// `msg` in the language on screen (`[id]` for a message no catalogue has:
/// the tests rule that out for the page's messages).
pub fn tr(msg: &Msg) -> String {
    with(|l| l.text(msg))
}

/// `msg` in English whatever the language on screen (what the page says
/// to a host page in `postMessage` stays the same in every language).
pub fn en(msg: &Msg) -> String {
    WORDS.with(|w| {
        let w = w.borrow();
        Localizer {
            main: &w.en,
            fallback: None,
            numbers: &Cldr,
            plurals: &Cldr,
        }
        .text(msg)
    })
}

/// The message `id` (any string: ids read from the DOM or from the lesson
/// script) with `args`; `[id]` for an unknown one.
pub fn format(id: &str, args: &Args) -> String {
    with(|l| l.format(id, args).unwrap_or_else(|_| format!("[{id}]")))
}

/// The message `id` without arguments.
pub fn t(id: &'static str) -> String {
    tr(&Msg::plain(id))
}

/// The message `id` with `args`.
pub fn ta(id: &'static str, args: Args) -> String {
    tr(&Msg::new(id, args))
}

/// The attribute `attr` of message `id` (`.title`, `.aria-label`), if the
/// message has it.
pub fn attr(id: &str, attr: &str) -> Option<String> {
    with(|l| l.format_attr(id, Some(attr), &Args::new()).ok())
}

/// The value of `id`, if the message has one (no `[id]` marker).
pub fn value(id: &str) -> Option<String> {
    with(|l| l.format(id, &Args::new()).ok())
}

/// `n` as the language on screen writes it (decimal comma in de, es, fr,
/// pt-BR): the one number format of the screen.
pub fn num(n: Number) -> String {
    use bslip::i18n::{number::apply_sign, NumberFormat};
    let lang = lang();
    apply_sign(&n, Cldr.format(lang, &n))
}

/// [`num`] of `v` with `decimals` fraction digits.
pub fn fixed(v: f64, decimals: u8) -> String {
    num(Number::fixed(v, decimals))
}

/// [`num`] of `v` with `decimals` fraction digits and a sign.
pub fn signed(v: f64, decimals: u8) -> String {
    num(Number::signed(v, decimals))
}
