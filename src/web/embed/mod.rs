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
//! - [`focus`]: Esc hands the focus back to the host, the hint that says
//!   so, the Fullscreen button.

pub mod commands;
pub mod focus;
pub mod outbound;

use crate::page::Shared;
use crate::shell::dom;
use crate::state::app::App;
use bslip::embed::{self as protocol, Parsed};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{MessageEvent, Window};

/// The most apexes a frame reports (the rest are dropped: the host hears
/// of the latest).
const MAX_APEXES: usize = 16;

/// The page's side of the embedding.
#[derive(Default)]
pub struct Host {
    /// The accepted origin (`origin=`, as `bslip::embed::url::origin`
    /// writes it), None for any.
    accepted: Option<String>,
    /// The page's own origin (its own scripts, e.g. the lesson, are
    /// always accepted; not for `null`, the origin of every file:// page).
    own: String,
    /// The window that embeds the page, if any.
    parent: Option<Window>,
    /// The gait key last reported.
    gait: Option<&'static str>,
    /// An analysis arrived that the host has not heard of.
    analysed: bool,
}

/// The page is the top window (not in a frame).
fn parent_window() -> Option<Window> {
    let w = dom::window();
    let parent = w.parent().ok().flatten()?;
    if JsValue::from(&parent) == JsValue::from(&w) {
        None
    } else {
        Some(parent)
    }
}

/// Posts `v` to `target` with `origin` as the target origin.
fn post(target: &Window, origin: &str, v: &JsValue) {
    // A closed or navigated-away window refuses: nothing to tell.
    let _ = target.post_message(v, origin);
}

impl Host {
    /// The host of this page, from its URL (`origin=`).
    pub fn new() -> Host {
        let accepted = dom::query_pairs()
            .into_iter()
            .find(|(k, _)| k == "origin")
            .and_then(|(_, v)| protocol::url::origin(&v));
        Host {
            accepted,
            own: dom::window().location().origin().unwrap_or_default(),
            parent: parent_window(),
            gait: None,
            analysed: false,
        }
    }

    /// Whether the page is embedded in another window.
    pub fn embedded(&self) -> bool {
        self.parent.is_some()
    }

    /// The target origin of outbound messages.
    fn target_origin(&self) -> &str {
        self.accepted.as_deref().unwrap_or("*")
    }

    /// Sends `v` to the embedding window, if any.
    pub fn broadcast(&self, v: &JsValue) {
        if let Some(p) = &self.parent {
            post(p, self.target_origin(), v);
        }
    }

    /// A message from `origin` is accepted.
    fn accepts(&self, origin: &str) -> bool {
        self.accepted
            .as_deref()
            .is_none_or(|a| protocol::url::same_origin(a, origin))
            || (origin == self.own && origin != "null")
    }

    /// An analysis arrived (or was refused): the host hears of it after the frame.
    pub fn analysed(&mut self) {
        self.analysed = true;
    }

    /// After a frame: the apexes passed, a change of gait, a new analysis.
    #[inline(never)]
    pub fn after_frame(&mut self, app: &mut App) {
        let apexes = std::mem::take(&mut app.apex_log);
        if self.parent.is_none() {
            self.analysed = false;
            return;
        }
        let skip = apexes.len().saturating_sub(MAX_APEXES);
        for e in &apexes[skip..] {
            self.broadcast(&outbound::apex_message(e));
        }
        let (key, _, _) = outbound::gait_status(app);
        if self.gait != Some(key) {
            self.gait = Some(key);
            self.broadcast(&outbound::gait_message(app));
        }
        if std::mem::take(&mut self.analysed) {
            self.broadcast(&outbound::fixed_point_message(app));
        }
    }
}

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
            let mut notices = inbound.notices.clone();
            match commands::run(&mut p, inbound.command.clone(), &mut notices) {
                commands::Answer::State => outbound::state_message(&p.app, inbound.id.as_ref()),
                commands::Answer::Done if notices.is_empty() => return,
                commands::Answer::Done => outbound::error_message(
                    &notices.join("; "),
                    &notices,
                    Some(command_type(&inbound.command)),
                    inbound.id.as_ref(),
                ),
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
