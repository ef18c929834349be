//! Guided scenes (`lesson=paper&scene=4`): the lesson file (fetched from
//! `lessons/<name>.json` beside the page, or a same-origin `.json` URL),
//! parsed by [`crate::lesson`], shown scene by scene. A scene's parameters
//! and panels go through the URL's parser ([`url::parse`]) like a link's;
//! its text is set as text, never as HTML. Next and Back (buttons,
//! PageDown/PageUp, `]`/`[`) move between scenes and keep the URL's
//! `scene=` current, so that one scene can be linked or embedded.

use super::{config, controls, dom, url, Shared};
use crate::lesson::{self, Lesson};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Event, HtmlButtonElement, KeyboardEvent};

/// The lesson shown and its scene (0-based).
struct Tour {
    lesson: Lesson,
    at: usize,
}

type SharedTour = Rc<RefCell<Option<Tour>>>;

fn param(key: &str) -> Option<String> {
    url::pairs()
        .into_iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v)
}

/// The lesson file's URL for `lesson=name`: a name (`paper`) is
/// `lessons/paper.json` beside the page; otherwise a `.json` URL of the
/// page's own origin.
fn resolve(name: &str) -> Result<String, String> {
    let name = name.trim();
    let plain = !name.is_empty()
        && name.len() <= 40
        && name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-');
    let href = dom::window().location().href().unwrap_or_default();
    let rel = if plain {
        format!("lessons/{name}.json")
    } else {
        name.to_string()
    };
    let u = web_sys::Url::new_with_base(&rel, &href)
        .map_err(|_| "lesson: not a file name or URL".to_string())?;
    let own = dom::window().location().origin().unwrap_or_default();
    if u.origin() != own || u.origin() == "null" {
        return Err("lesson: only lesson files from this page's own site are allowed".into());
    }
    if !u.pathname().ends_with(".json") {
        return Err("lesson: expected a lesson name (e.g. paper) or a .json file".into());
    }
    Ok(u.href())
}

/// Starts the lesson of the URL's `lesson=`, if any, at `scene=` (1-based).
#[inline(never)]
pub fn start(page: &Shared) {
    let Some(name) = param("lesson") else {
        return;
    };
    let short: String = name.chars().take(60).collect();
    let file = match resolve(&name) {
        Ok(f) => f,
        Err(e) => return page.borrow_mut().app.notice(e),
    };
    if dom::window().location().protocol().as_deref() == Ok("file:") {
        return page
            .borrow_mut()
            .app
            .notice("opened from disk: lessons need the page served over HTTP");
    }
    let wanted = param("scene");
    let tour: SharedTour = Rc::new(RefCell::new(None));
    wire(page, &tour);
    let (page, tour2) = (page.clone(), tour.clone());
    fetch_text(&file, move |res| {
        let lesson = res.and_then(|text| lesson::parse(&text));
        match lesson {
            Ok(l) => {
                let n = l.scenes.len();
                let at = match wanted.as_deref().map(str::trim) {
                    None => 0,
                    Some(s) => match s.parse::<usize>() {
                        Ok(i) if (1..=n).contains(&i) => i - 1,
                        _ => {
                            page.borrow_mut()
                                .app
                                .notice(format!("ignored scene: expected 1–{n}"));
                            0
                        }
                    },
                };
                *tour2.borrow_mut() = Some(Tour { lesson: l, at });
                show(&page, &tour2);
            }
            Err(e) => {
                page.borrow_mut().app.notice(format!("lesson {short}: {e}"));
                dom::set_attr("lesson", "data-error", &e);
            }
        }
    });
}

/// Fetches `file` as text and calls `done` with it or with the reason.
fn fetch_text(file: &str, done: impl FnOnce(Result<String, String>) + 'static) {
    let done = Rc::new(RefCell::new(Some(done)));
    let finish = move |r: Result<String, String>| {
        if let Some(f) = done.borrow_mut().take() {
            f(r)
        }
    };
    let finish = Rc::new(finish);
    let (f1, f2, f3) = (finish.clone(), finish.clone(), finish);
    // One-shot callbacks, alive until called (a few per lesson).
    let on_text = Closure::<dyn FnMut(JsValue)>::once(move |t: JsValue| {
        f1(t.as_string().ok_or_else(|| "not text".to_string()))
    });
    let on_response = Closure::<dyn FnMut(JsValue)>::once(move |r: JsValue| {
        let r: web_sys::Response = r.unchecked_into();
        if !r.ok() {
            return f2(Err(format!("cannot load the file (HTTP {})", r.status())));
        }
        match r.text() {
            Ok(p) => {
                let _ = p.then(&on_text);
                on_text.forget();
            }
            Err(_) => f2(Err("cannot read the file".into())),
        }
    });
    let on_fail = Closure::<dyn FnMut(JsValue)>::once(move |_: JsValue| {
        f3(Err("cannot load the file".into()))
    });
    let _ = dom::window()
        .fetch_with_str(file)
        .then2(&on_response, &on_fail);
    on_response.forget();
    on_fail.forget();
}

/// Shows the tour's current scene: its parameters, panels, text, the
/// control to try, and `scene=` in the URL.
#[inline(never)]
fn show(page: &Shared, tour: &SharedTour) {
    let t = tour.borrow();
    let Some(t) = t.as_ref() else {
        return;
    };
    let n = t.lesson.scenes.len();
    let s = &t.lesson.scenes[t.at];
    let panels = s.panels.clone().unwrap_or_else(|| config::PANELS.join(","));
    let mut pairs = s.set.clone();
    pairs.push(("panels".into(), panels));
    let (changes, notices) = url::parse(pairs); // Vec<(String, String)>, as the page's URL
    {
        let mut p = page.borrow_mut();
        for msg in notices {
            p.app.notice(format!("lesson scene {}: {msg}", t.at + 1));
        }
        p.choose(changes);
        p.resume_clock();
        controls::apply_view(&p.app.choices);
    }
    let doc = dom::document();
    if let Some(sec) = doc.get_element_by_id("lesson") {
        let _ = sec.remove_attribute("hidden");
        let _ = sec.set_attribute("data-scene", &(t.at + 1).to_string());
    }
    dom::set_text("lesson-title", &t.lesson.title);
    dom::set_text("lesson-count", &format!("scene {} of {n}", t.at + 1));
    dom::set_text("lesson-scene", &s.title);
    if let Some(body) = doc.get_element_by_id("lesson-text") {
        body.set_text_content(None);
        for para in &s.text {
            if let Ok(el) = doc.create_element("p") {
                el.set_text_content(Some(para));
                let _ = body.append_child(&el);
            }
        }
    }
    for e in dom::all(".lesson-highlight") {
        let _ = e.class_list().remove_1("lesson-highlight");
    }
    let target = s.try_id.as_deref().and_then(|id| doc.get_element_by_id(id));
    if let Some(e) = &target {
        let _ = e.class_list().add_1("lesson-highlight");
    }
    let try_text = s.try_text.clone().or_else(|| s.try_id.clone());
    dom::set_text("lesson-try", try_text.as_deref().unwrap_or("–"));
    dom::set_text("lesson-question", &s.question);
    for (id, off) in [("lesson-back", t.at == 0), ("lesson-next", t.at + 1 == n)] {
        if let Some(b) = doc
            .get_element_by_id(id)
            .and_then(|b| b.dyn_into::<HtmlButtonElement>().ok())
        {
            b.set_disabled(off);
        }
    }
    set_scene_in_url(t.at + 1);
}

/// `scene=n` in the address bar (no reload, no new history entry).
fn set_scene_in_url(n: usize) {
    let w = dom::window();
    let Ok(href) = w.location().href() else {
        return;
    };
    let Ok(u) = web_sys::Url::new(&href) else {
        return;
    };
    u.search_params().set("scene", &n.to_string());
    if let Ok(h) = w.history() {
        let _ = h.replace_state_with_url(&JsValue::NULL, "", Some(&u.href()));
    }
}

/// Moves `by` scenes (within the lesson).
fn go(page: &Shared, tour: &SharedTour, by: isize) {
    {
        let mut t = tour.borrow_mut();
        let Some(t) = t.as_mut() else {
            return;
        };
        let n = t.lesson.scenes.len() as isize;
        let to = (t.at as isize + by).clamp(0, n - 1) as usize;
        if to == t.at {
            return;
        }
        t.at = to;
    }
    show(page, tour);
}

/// Next and Back: the buttons and the keys.
fn wire(page: &Shared, tour: &SharedTour) {
    for (id, by) in [("lesson-back", -1), ("lesson-next", 1)] {
        if let Some(b) = dom::document().get_element_by_id(id) {
            let (page, tour) = (page.clone(), tour.clone());
            dom::on(&b, "click", move |_: Event| go(&page, &tour, by));
        }
    }
    let (page, tour) = (page.clone(), tour.clone());
    dom::on(&dom::document(), "keydown", move |e: KeyboardEvent| {
        if e.ctrl_key() || e.meta_key() || e.alt_key() {
            return;
        }
        let typing = dom::document().active_element().is_some_and(|a| {
            let tag = a.tag_name().to_ascii_lowercase();
            tag == "textarea"
                || (tag == "input" && a.get_attribute("type").as_deref() != Some("range"))
        });
        if typing {
            return;
        }
        let by = match e.key().as_str() {
            "PageDown" | "]" => 1,
            "PageUp" | "[" => -1,
            _ => return,
        };
        e.prevent_default();
        go(&page, &tour, by);
    });
}
