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
