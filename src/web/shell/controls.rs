//! DOM wiring: sliders and number boxes, presets, selects, playback,
//! sharing, embedding, export, theme, help and keyboard. Every input
//! becomes an [`Action`] for [`crate::page::Page::act`]; `super::sync`
//! then shows the choices in the inputs.

use super::sync::{bool_text, input};
use super::{dom, export};
use crate::page::Shared;
use crate::panels::domains as map;
use crate::panels::Panel;
use crate::state::action::Action;
use crate::state::choices::{Choice, StartMode};
use crate::state::quantity::{self, Quantity};
use crate::state::{text, url, words};
use bslip::model::maps::gait::Gait;
use bslip::model::studies::presets;
use wasm_bindgen::JsCast;
use web_sys::{
    Element, Event, HtmlElement, HtmlInputElement, HtmlSelectElement, HtmlTextAreaElement,
    KeyboardEvent,
};

/// The slider and the number box of `q`: a value read (in the units shown)
/// becomes its choice in SI units.
fn wire_quantity(page: &Shared, q: &'static Quantity) {
    let slider = input(q.input);
    let number = input(&format!("{}-num", q.input));
    // The range and step are the configuration's, whatever index.html says.
    for i in [&slider, &number] {
        i.set_min(&text::num(q.shown(q.range.min)));
        i.set_max(&text::num(q.shown(q.range.max)));
        i.set_step(&text::num(q.step));
    }
    {
        let page = page.clone();
        let s = slider.clone();
        dom::on(&slider, "input", move |_: Event| {
            if let Ok(v) = s.value().parse::<f64>() {
                page.borrow_mut().act([Action::Choose(q.choice(q.si(v)))]);
            }
        });
    }
    let page = page.clone();
    let n = number.clone();
    dom::on(&number, "change", move |_: Event| {
        let text = n.value();
        // A refused text is replaced by the value kept (`sync`).
        page.borrow_mut().act([Action::Enter {
            number: q.number,
            text,
        }]);
    });
}

/// Calls `f` with the new value of the select `#id`.
fn on_select(page: &Shared, id: &str, f: impl Fn(&Shared, &str) + 'static) {
    let page = page.clone();
    let sel: HtmlSelectElement = dom::by_id(id);
    let s = sel.clone();
    dom::on(&sel, "change", move |_: Event| f(&page, &s.value()));
}

/// The choice a select makes of its value, if any.
fn select_choice(page: &Shared, id: &str, choice: fn(&str) -> Option<Choice>) {
    on_select(page, id, move |page, v| {
        if let Some(c) = choice(v) {
            page.borrow_mut().act([Action::Choose(c)]);
        }
    });
}

fn button(page: &Shared, id: &str, f: impl Fn(&Shared) + 'static) {
    let page = page.clone();
    let b: Element = dom::by_id(id);
    dom::on(&b, "click", move |_: Event| f(&page));
}

/// A button or key's action.
fn act(page: &Shared, a: Action) {
    page.borrow_mut().act([a]);
}

fn base_url() -> String {
    let href = dom::window().location().href().unwrap_or_default();
    let end = href.find(['?', '#']).unwrap_or(href.len());
    href[..end].to_string()
}

/// The link to the page's state, with `extra` pairs.
fn share_link(page: &Shared, extra: &[(&str, &str)]) -> String {
    let q = url::query(&page.borrow().app.choices, extra);
    format!("{}?{q}", base_url())
}

fn show_share(label: &str, text: &str) {
    dom::set_text("share-label", label);
    let ta: HtmlTextAreaElement = dom::by_id("share-text");
    ta.set_value(text);
    if let Some(e) = dom::document().get_element_by_id("share-box") {
        let _ = e.remove_attribute("hidden");
    }
    ta.select();
    let clip = dom::window().navigator().clipboard();
    let _ = clip.write_text(text);
}

/// Wires every control to the page.
pub fn wire(page: &Shared) {
    for q in &quantity::QUANTITIES {
        wire_quantity(page, q);
    }
    for b in dom::all("[data-preset]") {
        let name = b.get_attribute("data-preset").unwrap_or_default();
        let Some(pr) = presets::preset(&name) else {
            continue;
        };
        let page = page.clone();
        dom::on(&b, "click", move |_: Event| {
            page.borrow_mut().act([Action::Choose(Choice::Preset(pr))]);
        });
    }
    for e in dom::all("input[name=start]") {
        let page = page.clone();
        let r: HtmlInputElement = e.clone().unchecked_into();
        dom::on(&e, "change", move |_: Event| {
            if let Ok(m) = r.value().parse::<StartMode>() {
                page.borrow_mut().act([Action::Choose(Choice::Start(m))]);
            }
        });
    }
    select_choice(page, "gait", |v| v.parse::<Gait>().ok().map(Choice::Gait));
    select_choice(page, "speed", |v| v.parse().ok().map(Choice::Speed));
    select_choice(page, "push-size", |v| v.parse().ok().map(Choice::Push));
    button(page, "play", |p| act(p, Action::TogglePlay));
    button(page, "step-event", |p| {
        act(p, Action::Step { until_apex: false })
    });
    button(page, "step-apex", |p| {
        act(p, Action::Step { until_apex: true })
    });
    button(page, "reset", |p| act(p, Action::Reset));
    button(page, "push", |p| act(p, Action::Push(None)));
    button(page, "share", |page| {
        show_share(&words::t("share-link-label"), &share_link(page, &[]));
    });
    button(page, "embed", |page| {
        let src = share_link(page, &[("embed", "1")])
            .replace('&', "&amp;")
            .replace('"', "&quot;");
        let title = words::t("share-iframe-title")
            .replace('&', "&amp;")
            .replace('"', "&quot;")
            .replace('<', "&lt;");
        let snippet = format!(
            "<iframe src=\"{src}\" width=\"900\" height=\"600\" style=\"border:0\" title=\"{title}\" loading=\"lazy\"></iframe>"
        );
        show_share(&words::t("share-embed-label"), &snippet);
    });
    button(page, "notice-close", |p| act(p, Action::DismissNotices));
    button(page, "share-close", |_| {
        let _ = dom::by_id::<Element>("share-box").set_attribute("hidden", "");
    });
    button(page, "export-csv", |page| {
        let text = export::csv(&page.borrow().app);
        export::download_text(&text, "bslip-plots.csv", "text/csv");
    });
    button(page, "export-png", |page| {
        let p = page.borrow();
        let canvases = [p.stage.canvas(), p.plots.canvas(), p.pattern.canvas()];
        if let Some(url) = export::png(&canvases, p.palette().background) {
            export::download(&url, "bslip.png");
        }
    });
    button(page, "theme", |page| {
        let on = !page.borrow().app.choices.projector;
        act(page, Action::Choose(Choice::Projector(on)));
    });
    button(page, "help-toggle", |_| toggle_help());
    map::input::wire(page);
    crate::panels::return_map::input::wire(page);
    crate::panels::branches_input::wire(page);
    wire_keys(page);
}

/// Keyboard: Space plays/pauses unless a control that uses Space has
/// focus; N, A, R, P and ? as the help says.
fn wire_keys(page: &Shared) {
    let page = page.clone();
    dom::on(&dom::document(), "keydown", move |e: KeyboardEvent| {
        if e.ctrl_key() || e.meta_key() || e.alt_key() {
            return;
        }
        let active = dom::document().active_element();
        let tag = active
            .as_ref()
            .map(|a| a.tag_name().to_ascii_lowercase())
            .unwrap_or_default();
        let kind = active
            .as_ref()
            .and_then(|a| a.get_attribute("type"))
            .unwrap_or_default();
        let typing = tag == "textarea" || tag == "select" || (tag == "input" && kind != "range");
        if typing {
            return;
        }
        match e.key().as_str() {
            " " if tag != "button" => {
                e.prevent_default();
                act(&page, Action::TogglePlay);
            }
            "n" | "N" => act(&page, Action::Step { until_apex: false }),
            "a" | "A" => act(&page, Action::Step { until_apex: true }),
            "r" | "R" => act(&page, Action::Reset),
            "p" | "P" => act(&page, Action::Push(None)),
            "?" => toggle_help(),
            _ => {}
        }
    });
}

fn toggle_help() {
    let help: HtmlElement = dom::by_id("help");
    let open = help.hidden();
    help.set_hidden(!open);
    dom::set_attr("help-toggle", "aria-expanded", bool_text(open));
}
