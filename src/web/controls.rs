//! DOM wiring: sliders and number boxes, presets, playback, sharing,
//! embedding, export, theme, help and keyboard.

use super::app::Ui;
use super::config::{self, GaitPref, Range, StartMode};
use super::url::{self, ShareState, UrlState};
use super::{dom, export, text, Shared};
use wasm_bindgen::JsCast;
use web_sys::{
    Element, Event, HtmlElement, HtmlInputElement, HtmlSelectElement, HtmlTextAreaElement,
    KeyboardEvent,
};

/// The URL's state and notices.
pub fn read_url() -> (UrlState, Vec<String>) {
    let search = dom::window().location().search().unwrap_or_default();
    let mut pairs = Vec::new();
    if let Ok(params) = web_sys::UrlSearchParams::new_with_str(&search) {
        if let Ok(Some(iter)) = js_sys::try_iter(&params) {
            for entry in iter.flatten() {
                let arr = js_sys::Array::from(&entry);
                let k = arr.get(0).as_string().unwrap_or_default();
                let v = arr.get(1).as_string().unwrap_or_default();
                pairs.push((k, v));
            }
        }
    }
    url::parse(pairs)
}

/// The first choices: preset A, then the URL's preset, then its explicit values.
pub fn initial_ui(u: &UrlState) -> Ui {
    let base = u.preset.unwrap_or(config::PRESETS[0]);
    Ui {
        alpha: u.alpha.unwrap_or(base.alpha),
        k_kn: u.k.map(|k| k / 1000.0).unwrap_or(base.k_kn),
        energy: u.energy.unwrap_or(base.energy),
        gait: u.gait.unwrap_or(base.gait),
        start: u.start.unwrap_or(StartMode::FixedPoint),
        apex_y: u.apex_y.unwrap_or(0.97),
        speed: u.speed.unwrap_or(1.0),
        push: 0.005,
    }
}

/// Theme, embed view and panel visibility from the URL.
pub fn apply_view(u: &UrlState) {
    let Some(body) = dom::document().body() else {
        return;
    };
    let cl = body.class_list();
    if u.embed {
        let _ = cl.add_1("embed");
    }
    if u.projector {
        let _ = cl.add_1("projector");
        dom::set_attr("theme", "aria-pressed", "true");
    }
    if let Some(list) = &u.panels {
        for e in dom::all("[data-panel]") {
            let name = e.get_attribute("data-panel").unwrap_or_default();
            let show = list.iter().any(|p| *p == name);
            let _ = e.class_list().toggle_with_force("hidden-panel", !show);
            if show && u.embed {
                let _ = cl.add_1(&format!("show-{name}"));
            }
        }
    }
}

fn input(id: &str) -> HtmlInputElement {
    dom::by_id(id)
}

fn fmt(v: f64, step: f64) -> String {
    let digits = if step >= 1.0 {
        0
    } else {
        (-step.log10()).ceil() as usize
    };
    format!("{v:.digits$}")
}

/// Puts `ui` into the inputs.
pub fn sync_inputs(ui: &Ui) {
    for (id, v, r) in [
        ("alpha", ui.alpha, config::ALPHA),
        ("k", ui.k_kn, config::K_KN),
        ("energy", ui.energy, config::ENERGY),
        ("apex-y", ui.apex_y, config::APEX_Y),
    ] {
        let text = fmt(v, r.step);
        input(id).set_value(&text);
        input(&format!("{id}-num")).set_value(&text);
    }
    dom::by_id::<HtmlSelectElement>("gait").set_value(ui.gait.as_str());
    let speed = config::SPEEDS
        .iter()
        .find(|s| (**s - ui.speed).abs() < 1e-9)
        .copied()
        .unwrap_or(1.0);
    dom::by_id::<HtmlSelectElement>("speed").set_value(&format!("{speed}"));
    for e in dom::all("input[name=start]") {
        if let Ok(r) = e.dyn_into::<HtmlInputElement>() {
            r.set_checked(r.value() == ui.start.as_str());
        }
    }
}

/// Shows the play state on the play button: pressed only while a valid
/// run plays.
pub fn sync_playing(app: &super::app::App) {
    let on = app.is_playing();
    dom::set_text("play", if on { "Pause" } else { "Play" });
    dom::set_attr("play", "aria-pressed", if on { "true" } else { "false" });
}

#[derive(Clone, Copy)]
enum Param {
    Alpha,
    K,
    Energy,
    ApexY,
}

fn set_param(page: &Shared, which: Param, v: f64) {
    page.borrow_mut().change(|app| {
        let mut ui = app.ui;
        match which {
            Param::Alpha => ui.alpha = v,
            Param::K => ui.k_kn = v,
            Param::Energy => ui.energy = v,
            Param::ApexY => ui.apex_y = v,
        }
        app.set_ui(ui);
    });
}

fn set_ui(page: &Shared, f: impl FnOnce(&mut Ui)) {
    let mut p = page.borrow_mut();
    p.change(|app| {
        let mut ui = app.ui;
        f(&mut ui);
        app.set_ui(ui);
    });
    sync_inputs(&p.app.ui);
}

fn wire_param(
    page: &Shared,
    id: &'static str,
    which: Param,
    range: Range,
    label: &'static str,
    unit: &'static str,
) {
    let slider = input(id);
    let number = input(&format!("{id}-num"));
    {
        let page = page.clone();
        let number = number.clone();
        let s = slider.clone();
        dom::on(&slider, "input", move |_: Event| {
            let Ok(v) = s.value().parse::<f64>() else {
                return;
            };
            number.set_value(&fmt(v, range.step));
            set_param(&page, which, v);
        });
    }
    {
        let page = page.clone();
        let n = number.clone();
        dom::on(&number, "change", move |_: Event| {
            let raw = n.value();
            let current = slider.value();
            match raw.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => {
                    let c = range.clamp(v);
                    if c != v {
                        page.borrow_mut().app.notice(format!(
                            "{label} = {} is outside {}–{} {unit}: using {}",
                            text::num(v),
                            text::num(range.min),
                            text::num(range.max),
                            text::num(c)
                        ));
                    }
                    let text = fmt(c, range.step);
                    n.set_value(&text);
                    slider.set_value(&text);
                    set_param(&page, which, c);
                }
                _ => {
                    page.borrow_mut().app.notice(format!(
                        "{label}: not a number (allowed {}–{} {unit}); kept {current}",
                        text::num(range.min),
                        text::num(range.max)
                    ));
                    n.set_value(&current);
                }
            }
        });
    }
}

/// Calls `f` with the new value of the select `#id`.
fn on_select(page: &Shared, id: &str, f: impl Fn(&Shared, &str) + 'static) {
    let page = page.clone();
    let sel: HtmlSelectElement = dom::by_id(id);
    let s = sel.clone();
    dom::on(&sel, "change", move |_: Event| f(&page, &s.value()));
}

fn button(page: &Shared, id: &str, f: impl Fn(&Shared) + 'static) {
    let page = page.clone();
    let b: Element = dom::by_id(id);
    dom::on(&b, "click", move |_: Event| f(&page));
}

fn toggle_play(page: &Shared) {
    let mut p = page.borrow_mut();
    p.app.toggle_play();
    p.resume_clock();
}

fn step(page: &Shared, until_apex: bool) {
    page.borrow_mut().app.step_to_event(until_apex);
}

fn reset(page: &Shared) {
    let mut p = page.borrow_mut();
    p.app.restart();
    p.stage.recenter();
    p.resume_clock();
}

fn push(page: &Shared) {
    let mut p = page.borrow_mut();
    let dy = p.app.ui.push;
    p.app.push_pending = Some(dy);
    p.app.announce = Some(format!(
        "push of {} mm at the next apex",
        text::signed(dy * 1000.0, 0)
    ));
    p.app.dirty = true;
}

fn share_state(page: &Shared) -> ShareState {
    let p = page.borrow();
    let ui = p.app.ui;
    ShareState {
        alpha: ui.alpha,
        k: ui.k_kn * 1000.0,
        energy: ui.energy,
        gait: ui.gait,
        start: ui.start,
        apex_y: ui.apex_y,
        speed: ui.speed,
        autoplay: p.app.playing,
        projector: p.projector,
    }
}

fn base_url() -> String {
    let href = dom::window().location().href().unwrap_or_default();
    let end = href.find(['?', '#']).unwrap_or(href.len());
    href[..end].to_string()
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
    wire_param(page, "alpha", Param::Alpha, config::ALPHA, "alpha", "deg");
    wire_param(page, "k", Param::K, config::K_KN, "k", "kN/m");
    wire_param(page, "energy", Param::Energy, config::ENERGY, "energy", "J");
    wire_param(
        page,
        "apex-y",
        Param::ApexY,
        config::APEX_Y,
        "apex height",
        "m",
    );

    for b in dom::all("[data-preset]") {
        let page = page.clone();
        let name = b.get_attribute("data-preset").unwrap_or_default();
        dom::on(&b, "click", move |_: Event| {
            if let Some(pr) = config::preset(&name) {
                let mut p = page.borrow_mut();
                p.change(|app| app.apply_preset(&pr));
                p.resume_clock();
                sync_inputs(&p.app.ui);
            }
        });
    }
    for e in dom::all("input[name=start]") {
        let page = page.clone();
        let r: HtmlInputElement = e.clone().unchecked_into();
        dom::on(&e, "change", move |_: Event| {
            if let Some(m) = StartMode::parse(&r.value()) {
                set_ui(&page, |ui| ui.start = m);
            }
        });
    }
    on_select(page, "gait", |page, v| {
        if let Some(g) = GaitPref::parse(v) {
            set_ui(page, |ui| ui.gait = g);
        }
    });
    on_select(page, "speed", |page, v| {
        if let Ok(v) = v.parse::<f64>() {
            page.borrow_mut().app.ui.speed = v;
        }
    });
    on_select(page, "push-size", |page, v| {
        if let Ok(v) = v.parse::<f64>() {
            page.borrow_mut().app.ui.push = v;
        }
    });
    button(page, "play", toggle_play);
    button(page, "step-event", |p| step(p, false));
    button(page, "step-apex", |p| step(p, true));
    button(page, "reset", reset);
    button(page, "push", push);
    button(page, "share", |page| {
        let q = url::query(&share_state(page), &[]);
        show_share("Link to this state", &format!("{}?{q}", base_url()));
    });
    button(page, "embed", |page| {
        let q = url::query(&share_state(page), &[("embed", "1")]);
        let src = format!("{}?{q}", base_url())
            .replace('&', "&amp;")
            .replace('"', "&quot;");
        let snippet = format!(
            "<iframe src=\"{src}\" width=\"900\" height=\"600\" style=\"border:0\" title=\"bslip: bipedal spring-mass model\" loading=\"lazy\"></iframe>"
        );
        show_share("Embed code", &snippet);
    });
    button(page, "notice-close", |page| {
        page.borrow_mut().app.dismiss_notices()
    });
    button(page, "share-close", |_| {
        let _ = dom::by_id::<Element>("share-box").set_attribute("hidden", "");
    });
    button(page, "export-csv", |page| {
        let text = export::csv(&page.borrow().app);
        export::download_text(&text, "bslip-plots.csv", "text/csv");
    });
    button(page, "export-png", |page| {
        let p = page.borrow();
        let pal = p.palette();
        let pattern: web_sys::HtmlCanvasElement = dom::by_id("pattern");
        if let Some(url) = export::png(
            &[p.stage.canvas(), p.plots.canvas(), &pattern],
            pal.background,
        ) {
            export::download(&url, "bslip.png");
        }
    });
    button(page, "theme", |page| {
        let mut p = page.borrow_mut();
        p.projector = !p.projector;
        if let Some(body) = dom::document().body() {
            let _ = body
                .class_list()
                .toggle_with_force("projector", p.projector);
        }
        dom::set_attr(
            "theme",
            "aria-pressed",
            if p.projector { "true" } else { "false" },
        );
        p.pattern_dirty = true;
    });
    button(page, "help-toggle", |_| toggle_help());
    wire_map(page);

    // Keyboard: Space plays/pauses unless a control that uses Space has focus.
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
                toggle_play(&page);
            }
            "n" | "N" => step(&page, false),
            "a" | "A" => step(&page, true),
            "r" | "R" => reset(&page),
            "p" | "P" => push(&page),
            "?" => toggle_help(),
            _ => {}
        }
    });
}

/// Hover, click and keyboard on the map.
fn wire_map(page: &Shared) {
    let canvas: web_sys::HtmlCanvasElement = dom::by_id("map");
    let pixel = {
        let canvas = canvas.clone();
        move |e: &web_sys::MouseEvent| {
            let rect = canvas.get_bounding_client_rect();
            let dpr = dom::dpr();
            (
                (e.client_x() as f64 - rect.left()) * dpr,
                (e.client_y() as f64 - rect.top()) * dpr,
            )
        }
    };
    let show = |page: &Shared| {
        let p = page.borrow();
        let text = match p.map.cursor {
            Some((a, k)) => p.map.describe(a, k),
            None => {
                "Hover over the map for a cell; click (or Enter) to move the sliders there.".into()
            }
        };
        dom::set_text("map-info", &text);
    };
    {
        let page = page.clone();
        let pixel = pixel.clone();
        dom::on(&canvas, "mousemove", move |e: web_sys::MouseEvent| {
            let (x, y) = pixel(&e);
            {
                let mut p = page.borrow_mut();
                let at = p.map.at_pixel(x, y);
                if at != p.map.cursor {
                    p.map.cursor = at;
                    p.map.dirty = true;
                }
            }
            show(&page);
        });
    }
    {
        let page = page.clone();
        dom::on(&canvas, "mouseleave", move |_: web_sys::MouseEvent| {
            let mut p = page.borrow_mut();
            p.map.cursor = None;
            p.map.dirty = true;
        });
    }
    let jump = |page: &Shared, (a, k): (f64, f64)| {
        set_ui(page, |ui| {
            ui.alpha = a;
            ui.k_kn = k / 1000.0;
        });
        page.borrow_mut().app.announce =
            Some(format!("moved to α0 {a:.2}°, k {:.2} kN/m", k / 1000.0));
    };
    {
        let page = page.clone();
        dom::on(&canvas, "click", move |e: web_sys::MouseEvent| {
            let (x, y) = pixel(&e);
            let at = page.borrow().map.at_pixel(x, y);
            if let Some(at) = at {
                jump(&page, at);
            }
        });
    }
    {
        let page = page.clone();
        let c2 = canvas.clone();
        dom::on(&canvas, "keydown", move |e: KeyboardEvent| {
            let (da, dk) = match e.key().as_str() {
                "ArrowLeft" => (-super::map::ALPHA.2, 0.0),
                "ArrowRight" => (super::map::ALPHA.2, 0.0),
                "ArrowUp" => (0.0, super::map::K.2),
                "ArrowDown" => (0.0, -super::map::K.2),
                "Enter" => {
                    let at = page.borrow().map.cursor;
                    if let Some(at) = at {
                        jump(&page, at);
                    }
                    e.prevent_default();
                    return;
                }
                _ => return,
            };
            e.prevent_default();
            e.stop_propagation();
            {
                let mut p = page.borrow_mut();
                let start = p
                    .map
                    .cursor
                    .unwrap_or((p.app.ui.alpha, p.app.ui.k_kn * 1000.0));
                let (a0, a1, _) = super::map::ALPHA;
                let (k0, k1, _) = super::map::K;
                p.map.cursor = Some(((start.0 + da).clamp(a0, a1), (start.1 + dk).clamp(k0, k1)));
                p.map.dirty = true;
            }
            show(&page);
            let _ = c2.focus();
        });
    }
}

fn toggle_help() {
    let help: HtmlElement = dom::by_id("help");
    let open = help.hidden();
    help.set_hidden(!open);
    dom::set_attr(
        "help-toggle",
        "aria-expanded",
        if open { "true" } else { "false" },
    );
}
