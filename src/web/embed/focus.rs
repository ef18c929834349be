//! Keys and focus in a host page, and full screen.
//!
//! The page's shortcuts are keys of its own document, so in an iframe they
//! act only while it has focus, and the host's keys (a slide deck's
//! arrows) reach the host otherwise. Nothing here takes the focus on
//! loading. In an iframe, Esc gives the focus back to the host
//! (`bslip:escape` tells the host page, and the parent window is focused),
//! and a hint says so while the page has focus. The Fullscreen button
//! (Fullscreen API) shows the whole page full screen, in an embed too
//! (the iframe needs `allowfullscreen`).

use super::outbound;
use crate::page::Shared;
use crate::shell::dom;
use crate::state::words;
use wasm_bindgen::JsCast;
use web_sys::{Event, HtmlElement, KeyboardEvent};

/// Wires Esc and the hint (only `embedded`) and the Fullscreen button.
pub fn wire(page: &Shared, embedded: bool) {
    fullscreen_button();
    if !embedded {
        return;
    }
    let doc = dom::document();
    let Some(body) = doc.body() else {
        return;
    };
    let Ok(hint) = doc.create_element("p") else {
        return;
    };
    hint.set_id("focus-hint");
    hint.set_class_name("focus-hint");
    hint.set_text_content(Some(&words::t("embed-focus-hint")));
    let _ = hint.set_attribute("role", "status");
    let _ = hint.set_attribute("hidden", "");
    let _ = body.append_child(&hint);
    let show = |on: bool| {
        let h = dom::document().get_element_by_id("focus-hint");
        if let Some(h) = h {
            if on {
                let _ = h.remove_attribute("hidden");
            } else {
                let _ = h.set_attribute("hidden", "");
            }
        }
    };
    dom::on(&dom::window(), "focus", move |_: Event| show(true));
    dom::on(&dom::window(), "blur", move |_: Event| show(false));
    let page = page.clone();
    dom::on(&doc, "keydown", move |e: KeyboardEvent| {
        if e.key() != "Escape" {
            return;
        }
        if let Some(a) = dom::document().active_element() {
            if let Some(h) = a.dyn_ref::<HtmlElement>() {
                let _ = h.blur();
            }
        }
        show(false);
        let p = page.borrow();
        p.host.broadcast(&outbound::Obj::message("escape").done());
        if let Ok(Some(parent)) = dom::window().parent() {
            let _ = parent.focus();
        }
    });
}

/// The Fullscreen button in the stage panel: the whole page full screen,
/// and back. Hidden where full screen is not allowed (an iframe without
/// `allowfullscreen`).
fn fullscreen_button() {
    let doc = dom::document();
    let Some(button) = doc.get_element_by_id("fullscreen") else {
        return;
    };
    if !doc.fullscreen_enabled() {
        let _ = button.set_attribute("hidden", "");
        return;
    }
    let _ = button.remove_attribute("hidden");
    dom::on(&button, "click", move |_: Event| {
        let doc = dom::document();
        if doc.fullscreen_element().is_some() {
            doc.exit_fullscreen();
        } else if let Some(root) = doc.document_element() {
            let _ = root.request_fullscreen();
        }
    });
    dom::on(&doc, "fullscreenchange", move |_: Event| {
        let on = dom::document().fullscreen_element().is_some();
        dom::set_attr(
            "fullscreen",
            "aria-pressed",
            if on { "true" } else { "false" },
        );
        dom::set_text(
            "fullscreen",
            &words::t(if on { "fullscreen-exit" } else { "fullscreen" }),
        );
    });
}
