//! The page inside a host page (`docs/embedding.md`): the message API
//! (window.postMessage) and the focus rules of an embed.
//!
//! - Inbound: every `message` event from an accepted origin (`origin=` in
//!   the URL; default any) is parsed by [`bslip::embed`] and carried out by
//!   [`commands`]; replies (`bslip:state`, `bslip:error`) go to the event's
//!   source with its origin as the target origin.
//! - Outbound ([`outbound`]): `bslip:ready` once, then `bslip:fixed-point`
//!   when an analysis arrives, `bslip:apex` at every apex, `bslip:gait` when
//!   the gait changes, `bslip:resize` when the content's height changes, to
//!   the parent window (target origin: the accepted one, else `*`).
//! - [`host`]: [`Host`], the page's side of the embedding (what the page
//!   holds, and tells the host each frame).
//! - [`focus`]: Esc hands the focus back to the host, the hint that says
//!   so, the Fullscreen button.

pub mod commands;
pub mod focus;
pub mod host;
pub mod outbound;

pub use host::Host;

use crate::page::Shared;
use crate::shell::dom;
use crate::state::words;
use bslip::embed::message::HostNotice;
use bslip::embed::{self as protocol, Parsed};
use bslip::i18n::Args;
use host::post;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{MessageEvent, Window};

/// Reads one `message` event and answers it.
#[inline(never)]
fn on_message(page: &Shared, e: &MessageEvent) {
    let origin = e.origin();
    if !page.borrow().host.accepts(&origin) {
        return; // not from the accepted origin: neither read nor answered
    }
    // The data as JSON; a value that cannot be written so (a cycle, nested
    // too deep for the browser) is answered if its `type` is bslip's.
    let data = e.data();
    let parsed = match js_sys::JSON::stringify(&data)
        .ok()
        .and_then(|s| s.as_string())
    {
        Some(text) => protocol::parse_text(&text),
        None => {
            let ty = js_sys::Reflect::get(&data, &JsValue::from_str("type"))
                .ok()
                .and_then(|t| t.as_string());
            protocol::message::not_json(ty.as_deref())
        }
    };
    let reply = match parsed {
        Parsed::NotOurs => return,
        Parsed::Rejected(r) => {
            outbound::error_message(&r.message, &[], r.about.as_deref(), r.id.as_ref())
        }
        Parsed::Command(inbound) => {
            let mut p = page.borrow_mut();
            let mut notices: Vec<String> = inbound.notices.iter().map(host_notice).collect();
            match commands::answer(inbound.command.clone(), &mut notices) {
                commands::Answer::State => outbound::state_message(&p.app, inbound.id.as_ref()),
                commands::Answer::Act(acts) => {
                    p.act(acts);
                    if notices.is_empty() {
                        return;
                    }
                    outbound::error_message(
                        &notices.join("; "),
                        &notices,
                        Some(command_type(&inbound.command)),
                        inbound.id.as_ref(),
                    )
                }
            }
        }
    };
    let Some(source) = e.source() else {
        return;
    };
    // Replies go back to the sender only, at its own origin ("null" for a
    // sandboxed or file:// sender, which only "*" reaches).
    let target = if origin == "null" || origin.is_empty() {
        "*"
    } else {
        origin.as_str()
    };
    post(source.unchecked_ref::<Window>(), target, &reply);
}

/// A host message's notice in the page's words.
fn host_notice(n: &HostNotice) -> String {
    match n {
        HostNotice::UnknownParam { key, allowed } => words::ta(
            "notice-embed-ignored-param",
            Args::new()
                .str("key", key.as_str())
                .str("allowed", allowed.as_str()),
        ),
        HostNotice::ParamType { key } => words::ta(
            "notice-embed-param-type",
            Args::new().str("key", key.as_str()),
        ),
        HostNotice::PushOutside {
            value,
            allowed,
            using,
        } => words::ta(
            "notice-embed-push-outside",
            Args::new()
                .str("value", value.as_str())
                .str("allowed", allowed.as_str())
                .str("using", using.as_str()),
        ),
    }
}

/// The `type` of a command, for error replies.
fn command_type(c: &protocol::Command) -> &'static str {
    use protocol::Command as C;
    match c {
        C::Set(_) => "bslip:set",
        C::Preset(_) => "bslip:preset",
        C::Play => "bslip:play",
        C::Pause => "bslip:pause",
        C::Reset => "bslip:reset",
        C::Step { .. } => "bslip:step",
        C::Push(_) => "bslip:push",
        C::Panels(_) => "bslip:panels",
        C::Theme(_) => "bslip:theme",
        C::Get => "bslip:get",
    }
}

/// Starts listening, reports the content's height, wires the focus rules
/// and says `bslip:ready`.
pub fn attach(page: &Shared) {
    {
        let page = page.clone();
        dom::on(&dom::window(), "message", move |e: MessageEvent| {
            on_message(&page, &e)
        });
    }
    let embedded = page.borrow().host.embedded();
    focus::wire(page, embedded);
    if embedded {
        watch_height(page);
    }
    let p = page.borrow();
    p.host.broadcast(&outbound::Obj::message("ready").done());
}

/// Sends `bslip:resize` with the content's height (CSS px) whenever it changes.
fn watch_height(page: &Shared) {
    let Some(body) = dom::document().body() else {
        return;
    };
    let page = page.clone();
    let b = body.clone();
    let last = std::cell::Cell::new(0.0);
    let cb = Closure::<dyn FnMut(JsValue)>::new(move |_: JsValue| {
        let h = b.get_bounding_client_rect().height().ceil();
        if h != last.get() {
            if let Ok(p) = page.try_borrow() {
                last.set(h);
                p.host
                    .broadcast(&outbound::Obj::message("resize").num("height", h).done());
            }
        }
    });
    if let Ok(obs) = web_sys::ResizeObserver::new(cb.as_ref().unchecked_ref()) {
        obs.observe(&body);
        // Both live as long as the page.
        std::mem::forget(obs);
    }
    cb.forget();
}
