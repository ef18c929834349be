//! wasm-bindgen tests of what needs a browser: the page's reading of its
//! own URL and of the machine (`navigator`), and the test hooks the e2e
//! tests rely on. Run in Chromium, Firefox and WebKit by scripts/test.sh
//! (`cargo test --target wasm32-unknown-unknown -p bslip-web --test web`);
//! the page's pure logic is tested natively (tests/page/state.rs).
#![cfg(target_arch = "wasm32")]

use bslip_web::shell::dom;
use bslip_web::workers::{self, spawn};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// Sets the page's query string (the path stays).
fn set_query(q: &str) {
    let w = dom::window();
    let path = w.location().pathname().unwrap();
    w.history()
        .unwrap()
        .replace_state_with_url(&JsValue::NULL, "", Some(&format!("{path}?{q}")))
        .unwrap();
}

#[wasm_bindgen_test]
fn the_pages_own_query_is_read_decoded_and_a_repeated_key_counts_last() {
    set_query("alpha=70&k=1%2E5e4&alpha=71&gait=running&note=a%26b");
    let pairs = dom::query_pairs();
    let get = |k: &str| {
        pairs
            .iter()
            .filter(|(key, _)| key == k)
            .map(|(_, v)| v.as_str())
            .collect::<Vec<_>>()
    };
    assert_eq!(get("alpha"), ["71"], "{pairs:?}");
    assert_eq!(get("k"), ["1.5e4"]);
    assert_eq!(get("note"), ["a&b"]);
    assert_eq!(get("gait"), ["running"]);
    set_query("");
    assert!(dom::query_pairs().is_empty());
}

#[wasm_bindgen_test]
fn the_pool_follows_the_machines_cores_and_the_test_hook() {
    let w = dom::window();
    let cores = w.navigator().hardware_concurrency();
    assert!(cores >= 1.0);
    assert_eq!(workers::pool_size_here(), workers::pool_size(Some(cores)));
    let hook = JsValue::from_str("bslipTestPoolSize");
    js_sys::Reflect::set(&w, &hook, &JsValue::from_f64(1.0)).unwrap();
    assert_eq!(workers::pool_size_here(), 1);
    // Out of range: the machine's own.
    js_sys::Reflect::set(&w, &hook, &JsValue::from_f64(99.0)).unwrap();
    assert_eq!(workers::pool_size_here(), workers::pool_size(Some(cores)));
    js_sys::Reflect::delete_property(&w.into(), &hook).unwrap();
}

#[wasm_bindgen_test]
fn the_deadline_scale_hook_is_read_and_bad_values_are_ignored() {
    let w = dom::window();
    let hook = JsValue::from_str("bslipTestDeadlineScale");
    assert_eq!(spawn::deadline_scale(), 1.0);
    for (v, want) in [(0.25, 0.25), (-1.0, 1.0), (f64::NAN, 1.0), (0.0, 1.0)] {
        js_sys::Reflect::set(&w, &hook, &JsValue::from_f64(v)).unwrap();
        assert_eq!(spawn::deadline_scale(), want, "{v}");
    }
    js_sys::Reflect::delete_property(&w.into(), &hook).unwrap();
}

/// A fresh canvas of `w` × `h` in the page.
fn canvas(w: u32, h: u32) -> web_sys::HtmlCanvasElement {
    use wasm_bindgen::JsCast;
    let c: web_sys::HtmlCanvasElement = dom::document()
        .create_element("canvas")
        .unwrap()
        .dyn_into()
        .unwrap();
    c.set_width(w);
    c.set_height(h);
    dom::document().body().unwrap().append_child(&c).unwrap();
    c
}

fn pixels(c: &web_sys::HtmlCanvasElement) -> Vec<u8> {
    dom::context_2d(c)
        .get_image_data(0.0, 0.0, c.width() as f64, c.height() as f64)
        .unwrap()
        .data()
        .0
}

/// The page's plotters backend (bslip_web::panels::canvas) measures and
/// draws as plotters-canvas does: text sizes remembered per font and
/// text, paths stroked thinned to the same pixels.
#[wasm_bindgen_test]
fn the_panels_backend_measures_and_draws_as_plotters_canvas() {
    use bslip_web::panels::canvas::Canvas;
    use plotters::prelude::*;
    use plotters_canvas::CanvasBackend;
    let (a, b) = (canvas(300, 120), canvas(300, 120));
    let ours = Canvas::on(&a).unwrap();
    let theirs = CanvasBackend::with_canvas_object(b.clone()).unwrap();
    for (px, text) in [
        (11.0, "W"),
        (24.0, "W"),
        (11.0, "0.5"),
        (12.0, "ΔEk,x"),
        (24.0, "0.5"),
    ] {
        let style = bslip::plot::font(px).color(&BLACK);
        let want = theirs.estimate_text_size(text, &style).unwrap();
        for _ in 0..2 {
            assert_eq!(
                ours.estimate_text_size(text, &style).unwrap(),
                want,
                "{px} px {text}"
            );
        }
    }
    let path: Vec<(i32, i32)> = (0..600)
        .map(|i| {
            let x = i as f64 * 0.5;
            (
                x.round() as i32,
                (60.0 + 40.0 * (x / 30.0).sin()).round() as i32,
            )
        })
        .collect();
    let (mut ours, mut theirs) = (ours, theirs);
    for width in [1, 2, 3] {
        let style = RGBColor(200, 30, 30).stroke_width(width);
        ours.draw_path(path.iter().copied(), &style).unwrap();
        theirs.draw_path(path.iter().copied(), &style).unwrap();
    }
    // The same polyline in whole pixels: the engines' antialiasing of
    // the joins left out differs by a few levels on a few pixels.
    let (pa, pb) = (pixels(&a), pixels(&b));
    let differing = pa.iter().zip(&pb).filter(|(p, q)| p != q).count();
    let most = pa
        .iter()
        .zip(&pb)
        .map(|(p, q)| p.abs_diff(*q))
        .max()
        .unwrap_or(0);
    assert!(pa.iter().any(|&v| v > 0), "something drawn");
    assert!(
        most <= 16 && differing * 100 <= pa.len(),
        "paths: {differing} bytes differ, by up to {most}"
    );
    // Texts, with the font and colour set once: the same pixels.
    let (c, d) = (canvas(300, 120), canvas(300, 120));
    let (mut ours, mut theirs) = (
        Canvas::on(&c).unwrap(),
        CanvasBackend::with_canvas_object(d.clone()).unwrap(),
    );
    for (i, (px, text)) in [
        (12.0, "t = 1.5 s"),
        (12.0, "0.5"),
        (16.0, "ΔEk,x"),
        (12.0, "1.0"),
    ]
    .into_iter()
    .enumerate()
    {
        let style = bslip::plot::font(px).color(&BLUE);
        let at = (10, 10 + 25 * i as i32);
        ours.draw_text(text, &style, at).unwrap();
        theirs.draw_text(text, &style, at).unwrap();
    }
    let (pc, pd) = (pixels(&c), pixels(&d));
    assert!(
        pc.iter().any(|&v| v > 0) && pc == pd,
        "texts: the same pixels"
    );
}
