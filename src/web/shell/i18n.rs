//! The page's language in the DOM (issue 21): the language menu, each
//! further language's catalogue fetched when it is chosen (or taken from
//! the offline bundle's `window.bslipLocales`, which carries every
//! language), the static text of index.html (`data-i18n` ids) written
//! again, `<html lang>`, and `window.bslipText(id, args)` for the lesson
//! script. The words themselves are `crate::state::words`.

use super::dom;
use crate::page::Shared;
use crate::state::action::Action;
use crate::state::choices::Choice;
use crate::state::words::{self, attr, t};
use bslip::i18n::markup::{self, Span};
use bslip::i18n::{Args, Catalogue, Lang, Number};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Element, Event, HtmlSelectElement};

/// The text of `lang`'s catalogue where the page has it without a fetch:
/// the offline bundle's `window.bslipLocales[tag]`.
fn bundled(lang: Lang) -> Option<String> {
    let all = js_sys::Reflect::get(&dom::window(), &"bslipLocales".into()).ok()?;
    if all.is_undefined() || all.is_null() {
        return None;
    }
    js_sys::Reflect::get(&all, &lang.tag().into())
        .ok()?
        .as_string()
}

/// Asks for the language the choices name, once per change of it (each
/// frame and at the start; the menu, `lang=`, `bslip:set {lang}` and
/// `<bslip-lab lang>` all change the choice).
pub fn follow(page: &Shared) {
    let (want, asked) = {
        let p = page.borrow();
        (p.app.choices.lang, p.lang_asked)
    };
    if asked != Some(want) {
        page.borrow_mut().lang_asked = Some(want);
        load(page, want);
    }
}

/// English, from the file the loader fetched beside the module (or the
/// offline bundle's copy): first of all at the start. Without it the page
/// shows message ids (`[param-alpha]`): `locales/` must be served with it.
pub fn english() {
    let text = bundled(Lang::En).unwrap_or_default();
    match Catalogue::parse(Lang::En, &text) {
        Ok(cat) => words::set_english(cat),
        Err(e) => web_sys::console::error_1(&format!("locales/en.ftl: {e}").into()),
    }
}

/// Shows `lang` now if its words are at hand (English, the offline
/// bundle's), else fetches `locales/{tag}.ftl` and shows it when it
/// arrives, if the page still wants it then. A file that cannot be read
/// or parsed leaves the words as they are, with a notice.
pub fn load(page: &Shared, lang: Lang) {
    if lang == Lang::En {
        show(page, None);
        return;
    }
    if let Some(text) = bundled(lang) {
        parsed(page, lang, &text);
        return;
    }
    let page = page.clone();
    let url = format!("locales/{}.ftl", lang.tag());
    let fetched = dom::window().fetch_with_str(&url);
    let on_text = Closure::once(move |v: JsValue| {
        let resp: web_sys::Response = v.unchecked_into();
        match resp.ok().then(|| resp.text().ok()).flatten() {
            Some(p) => {
                let page2 = page.clone();
                let done = Closure::once(move |s: JsValue| {
                    parsed(&page2, lang, &s.as_string().unwrap_or_default());
                });
                let _ = p.then(&done);
                done.forget();
            }
            None => failed(&page, lang, &format!("HTTP {}", resp.status())),
        }
    });
    let _ = fetched.then(&on_text);
    on_text.forget();
}

fn failed(page: &Shared, lang: Lang, why: &str) {
    let n = words::ta(
        "notice-locale-failed",
        Args::new()
            .str("file", format!("locales/{}.ftl", lang.tag()))
            .str("reason", why)
            .str("language", words::lang().native_name()),
    );
    page.borrow_mut().app.notice(n);
}

fn parsed(page: &Shared, lang: Lang, text: &str) {
    if page.borrow().app.choices.lang != lang {
        return; // Another language was chosen meanwhile.
    }
    match Catalogue::parse(lang, text) {
        Ok(cat) => show(page, Some(cat)),
        Err(e) => failed(page, lang, &e.to_string()),
    }
}

/// Shows `cat` (None: English): the static text, the menu, `<html lang>`;
/// the panels and readouts follow (their redraw keys carry the words'
/// generation).
fn show(page: &Shared, cat: Option<Catalogue>) {
    words::install(cat);
    apply_static();
    let mut p = page.borrow_mut();
    p.words_changed();
}

/// The language menu's entries (each language in its own name).
fn fill_menu() {
    let Some(sel) = dom::document().get_element_by_id("lang") else {
        return;
    };
    sel.set_text_content(None);
    for l in Lang::ALL {
        if let Ok(o) = dom::document().create_element("option") {
            let _ = o.set_attribute("value", l.tag());
            let _ = o.set_attribute("lang", l.tag());
            o.set_text_content(Some(l.short_name()));
            let _ = o.set_attribute("title", l.native_name());
            let _ = sel.append_child(&o);
        }
    }
}

/// Shows `lang` in the menu.
pub fn sync_menu(lang: Lang) {
    if let Some(sel) = dom::document()
        .get_element_by_id("lang")
        .and_then(|e| e.dyn_into::<HtmlSelectElement>().ok())
    {
        if sel.value() != lang.tag() {
            sel.set_value(lang.tag());
        }
    }
}

/// The menu's options and its change event, and `window.bslipText`.
pub fn wire(page: &Shared) {
    fill_menu();
    if let Some(sel) = dom::document().get_element_by_id("lang") {
        let page = page.clone();
        let s: HtmlSelectElement = sel.clone().unchecked_into();
        dom::on(&sel, "change", move |_: Event| {
            if let Some(l) = Lang::from_tag(&s.value()) {
                page.borrow_mut().act([Action::Choose(Choice::Lang(l))]);
            }
        });
    }
    install_text_hook();
}

/// `window.bslipText(id, args)`: a message in the page's language for the
/// lesson script (`args`: an object of numbers, shown with their own
/// digits, and strings).
fn install_text_hook() {
    let f = Closure::<dyn Fn(String, JsValue) -> String>::new(|id: String, args: JsValue| {
        let mut a = Args::new();
        if args.is_object() {
            let keys = js_sys::Object::keys(args.unchecked_ref::<js_sys::Object>());
            for k in keys.iter() {
                let Some(name) = k.as_string() else { continue };
                // Argument names are the catalogue's: leak-free 'static names.
                let Some(name) = static_name(&name) else {
                    continue;
                };
                let v = js_sys::Reflect::get(&args, &k).unwrap_or(JsValue::NULL);
                if let Some(n) = v.as_f64() {
                    let decimals = if n.fract() == 0.0 { 0 } else { 2 };
                    a = a.num(name, Number::fixed(n, decimals));
                } else if let Some(s) = v.as_string() {
                    a = a.str(name, s);
                }
            }
        }
        if id.starts_with("lesson-") {
            words::format(&id, &a)
        } else {
            format!("[{id}]")
        }
    });
    let _ = js_sys::Reflect::set(&dom::window(), &"bslipText".into(), f.as_ref());
    f.forget();
}

/// The argument names of the lesson's messages.
fn static_name(name: &str) -> Option<&'static str> {
    ["scene", "scenes", "name"].into_iter().find(|n| *n == name)
}

/// Every `data-i18n` element of the page in the language on screen: the
/// message's value as its text (an element without child elements; a
/// `-rich` message as its inline elements), each attribute of the message
/// as the element's attribute; `<html lang>` and the document's title.
pub fn apply_static() {
    let lang = words::lang();
    if let Some(html) = dom::document().document_element() {
        let _ = html.set_attribute("lang", lang.tag());
    }
    for e in dom::all("[data-i18n]") {
        let Some(id) = e.get_attribute("data-i18n") else {
            continue;
        };
        apply(&e, &id);
    }
    dom::document().set_title(&t("page-title"));
    for e in dom::all("meta[name=description]") {
        let _ = e.set_attribute("content", &t("page-description"));
    }
    sync_menu(lang);
}

fn apply(e: &Element, id: &str) {
    for a in ["title", "aria-label"] {
        if let Some(v) = attr(id, a) {
            let _ = e.set_attribute(a, &v);
        }
    }
    if id.ends_with("-rich") {
        let text = if id == "page-footer-rich" {
            words::format(
                id,
                &Args::new()
                    .num("mass", Number::int(80))
                    .num("leg", Number::int(1))
                    .num("gravity", Number::fixed(9.81, 2)),
            )
        } else {
            words::format(id, &Args::new())
        };
        rich(e, &text);
        return;
    }
    if e.child_element_count() == 0 {
        if let Some(v) = words::value(id) {
            if e.text_content().as_deref() != Some(v.as_str()) {
                e.set_text_content(Some(&v));
            }
        }
    }
}

/// `text`'s inline markup built as elements under `e` (never as HTML).
fn rich(e: &Element, text: &str) {
    let spans = markup::parse(text).unwrap_or_else(|_| vec![Span::Text(text.to_string())]);
    let doc = dom::document();
    e.set_text_content(None);
    for s in spans {
        match s {
            Span::Text(s) => {
                let _ = e.append_with_str_1(&s);
            }
            Span::Element(tag, text) => {
                if let Ok(el) = doc.create_element(tag) {
                    el.set_text_content(Some(&text));
                    let _ = e.append_child(&el);
                }
            }
        }
    }
}
