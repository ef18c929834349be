//! The inputs made to show the state (the page calls these after its
//! actions; no handler here): the embed view and the panels shown, the
//! sliders, selects and theme, the play button, the controls' words.

use super::dom;
use crate::state::app::App;
use crate::state::choices::Choices;
use crate::state::config;
use crate::state::quantity;
use crate::state::words;
use bslip::i18n::{Args, Number};
use bslip::model::studies::presets;
use wasm_bindgen::JsCast;
use web_sys::{Element, HtmlInputElement, HtmlSelectElement};

/// The embed view and panel visibility (from the URL at the start, and
/// again when a host page changes the panels).
pub fn apply_view(c: &Choices) {
    let Some(body) = dom::document().body() else {
        return;
    };
    let cl = body.class_list();
    if c.embed {
        let _ = cl.add_1("embed");
    }
    if c.present {
        let _ = cl.add_1("present");
        // The plots canvas shows the forces alone (plots.rs).
        let _ = dom::by_id::<Element>("plots").set_attribute("data-i18n", "plots-canvas-present");
        if let Some(v) = words::attr("plots-canvas-present", "aria-label") {
            dom::set_attr("plots", "aria-label", &v);
        }
    }
    if let Some(panels) = c.panels {
        for e in dom::all("[data-panel]") {
            let name = e.get_attribute("data-panel").unwrap_or_default();
            let show = panels.contains(&name);
            let _ = e.class_list().toggle_with_force("hidden-panel", !show);
            let _ = cl.toggle_with_force(&format!("show-{name}"), show && c.embed);
        }
    }
}

/// The input element `id`.
pub fn input(id: &str) -> HtmlInputElement {
    dom::by_id(id)
}

/// Sets the value of an input or select unless it already shows `value`.
fn set_value(id: &str, value: &str) {
    let e: Element = dom::by_id(id);
    if let Some(i) = e.dyn_ref::<HtmlInputElement>() {
        if i.value() != value {
            i.set_value(value);
        }
    } else if let Some(s) = e.dyn_ref::<HtmlSelectElement>() {
        if s.value() != value {
            s.set_value(value);
        }
    }
}

/// Shows `c` in the inputs, the selects and the theme.
pub fn sync(c: &Choices) {
    for q in &quantity::QUANTITIES {
        let text = q.text(q.get(c));
        set_value(q.input, &text);
        set_value(&format!("{}-num", q.input), &text);
    }
    set_value("gait", c.gait.as_str());
    let speed = config::SPEEDS
        .iter()
        .find(|s| (**s - c.speed).abs() < 1e-9)
        .copied()
        .unwrap_or(1.0);
    set_value("speed", &format!("{speed}"));
    set_value("push-size", &format!("{}", c.push));
    for e in dom::all("input[name=start]") {
        if let Ok(r) = e.dyn_into::<HtmlInputElement>() {
            r.set_checked(r.value() == c.start.as_str());
        }
    }
    if let Some(body) = dom::document().body() {
        let _ = body
            .class_list()
            .toggle_with_force("projector", c.projector);
    }
    dom::set_attr("theme", "aria-pressed", bool_text(c.projector));
    crate::panels::return_map::info::sync(c);
    set_value("branch-axis", c.branch_axis.as_str());
}

/// An ARIA boolean.
pub fn bool_text(on: bool) -> &'static str {
    if on {
        "true"
    } else {
        "false"
    }
}

/// Shows the play state on the play button: pressed only while a valid
/// run plays.
pub fn sync_playing(app: &App) {
    let on = app.is_playing();
    dom::set_text(
        "play",
        &words::t(if on { "play-pause" } else { "play-play" }),
    );
    dom::set_attr("play", "aria-pressed", bool_text(on));
}

/// The controls' words that index.html cannot hold (`data-i18n` covers
/// the rest): the presets' titles, the push and speed options with the
/// language's numbers, the play button. Called at the start and after a
/// language switch.
pub fn relabel(app: &App) {
    for b in dom::all("[data-preset]") {
        let name = b.get_attribute("data-preset").unwrap_or_default();
        let Some(pr) = presets::preset(&name) else {
            continue;
        };
        let description = bslip::words::preset_description(pr.name)
            .map(|m| words::tr(&m))
            .unwrap_or_default();
        let title = words::ta(
            "preset-title",
            Args::new()
                .num("alpha", Number::compact(pr.alpha_deg))
                .num(
                    "k",
                    Number::compact(quantity::STIFFNESS.shown(pr.stiffness)),
                )
                .num("energy", Number::compact(pr.energy))
                .str("description", description),
        );
        let _ = b.set_attribute("title", &title);
    }
    for o in dom::all("#push-size option") {
        let v: f64 = o
            .get_attribute("value")
            .and_then(|v| v.parse().ok())
            .unwrap_or(0.0);
        let mm = words::ta(
            "push-option",
            Args::new().num("mm", Number::signed(v * 1000.0, 0)),
        );
        o.set_text_content(Some(&mm));
    }
    for o in dom::all("#speed option") {
        let v: f64 = o
            .get_attribute("value")
            .and_then(|v| v.parse().ok())
            .unwrap_or(1.0);
        let x = words::ta("speed-option", Args::new().num("speed", Number::compact(v)));
        o.set_text_content(Some(&x));
    }
    sync_playing(app);
}
