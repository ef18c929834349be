//! Small helpers over web-sys.

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, Element, EventTarget, Window};

/// The page's window.
pub fn window() -> Window {
    web_sys::window().expect("a window")
}

/// The page's document.
pub fn document() -> Document {
    window().document().expect("a document")
}

/// The element with `id`, cast to `T`. The ids are the page's own (index.html).
pub fn by_id<T: JsCast>(id: &str) -> T {
    document()
        .get_element_by_id(id)
        .unwrap_or_else(|| panic!("index.html has no #{id}"))
        .dyn_into::<T>()
        .unwrap_or_else(|_| panic!("#{id} has an unexpected element type"))
}

/// Sets the text of `#id` (as text, never as HTML).
pub fn set_text(id: &str, text: &str) {
    if let Some(e) = document().get_element_by_id(id) {
        if e.text_content().as_deref() != Some(text) {
            e.set_text_content(Some(text));
        }
    }
}

/// Sets an attribute of `#id`.
pub fn set_attr(id: &str, name: &str, value: &str) {
    if let Some(e) = document().get_element_by_id(id) {
        if e.get_attribute(name).as_deref() != Some(value) {
            let _ = e.set_attribute(name, value);
        }
    }
}

/// Attaches `f` to `event` on `target` for the page's lifetime.
pub fn on<E, F>(target: &EventTarget, event: &str, f: F)
where
    E: wasm_bindgen::convert::FromWasmAbi + 'static,
    F: FnMut(E) + 'static,
{
    let c = Closure::<dyn FnMut(E)>::new(f);
    let _ = target.add_event_listener_with_callback(event, c.as_ref().unchecked_ref());
    c.forget();
}

/// Every element matching `selector`.
pub fn all(selector: &str) -> Vec<Element> {
    let mut out = Vec::new();
    if let Ok(list) = document().query_selector_all(selector) {
        for i in 0..list.length() {
            if let Some(n) = list.item(i).and_then(|n| n.dyn_into::<Element>().ok()) {
                out.push(n);
            }
        }
    }
    out
}

/// Device pixel ratio (at least 1).
pub fn dpr() -> f64 {
    window().device_pixel_ratio().max(1.0)
}

/// Where the pointer event `e` is on `canvas`, in device pixels from its
/// top left corner.
pub fn canvas_pixel(canvas: &web_sys::HtmlCanvasElement, e: &web_sys::MouseEvent) -> (f64, f64) {
    let rect = canvas.get_bounding_client_rect();
    let dpr = dpr();
    (
        (e.client_x() as f64 - rect.left()) * dpr,
        (e.client_y() as f64 - rect.top()) * dpr,
    )
}

/// The 2D context of `canvas`.
pub fn context_2d(canvas: &web_sys::HtmlCanvasElement) -> web_sys::CanvasRenderingContext2d {
    canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
        .expect("a 2d canvas context")
}

/// Makes the canvas's pixel size match its CSS size times the device pixel
/// ratio; whether the canvas is displayed at all (a hidden one has no CSS
/// size, keeps at least 50 × 50 pixels and is not worth drawing).
pub fn fit_canvas(canvas: &web_sys::HtmlCanvasElement) -> bool {
    let dpr = dpr();
    let w = (canvas.client_width() as f64 * dpr).round().max(50.0) as u32;
    let h = (canvas.client_height() as f64 * dpr).round().max(50.0) as u32;
    if canvas.width() != w {
        canvas.set_width(w);
    }
    if canvas.height() != h {
        canvas.set_height(h);
    }
    canvas.client_width() > 0 && canvas.client_height() > 0
}

/// Whether `e`'s box is in view (`bslip::schedule::in_view`: a third of
/// it shows, or it fills the viewport).
pub fn in_view(e: &web_sys::Element) -> bool {
    let r = e.get_bounding_client_rect();
    let h = window()
        .inner_height()
        .ok()
        .and_then(|v| v.as_f64())
        .unwrap_or(f64::NAN);
    bslip::schedule::in_view(r.top(), r.bottom(), h)
}

/// The query pairs of the page's own URL, each key once with its last
/// value (`bslip::embed::url::last_wins`, as `www/bslip-lesson.js` reads them).
pub fn query_pairs() -> Vec<(String, String)> {
    let search = window().location().search().unwrap_or_default();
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
    bslip::embed::url::last_wins(pairs)
}

/// The page's clock (ms since the navigation started; 0 without one).
pub fn now() -> f64 {
    window().performance().map(|p| p.now()).unwrap_or(0.0)
}

/// The browser's preferred languages (`navigator.languages`, in order).
pub fn languages() -> Vec<String> {
    let nav = window().navigator();
    let mut out: Vec<String> = nav
        .languages()
        .iter()
        .filter_map(|v| v.as_string())
        .collect();
    if out.is_empty() {
        out.extend(nav.language());
    }
    out
}
