//! The page's side of the embedding ([`Host`]): the accepted origin, the
//! parent window, and what the host has heard of.

use super::outbound;
use crate::shell::dom;
use crate::state::app::App;
use bslip::embed as protocol;
use wasm_bindgen::prelude::*;
use web_sys::Window;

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
pub fn post(target: &Window, origin: &str, v: &JsValue) {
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
    pub fn accepts(&self, origin: &str) -> bool {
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
