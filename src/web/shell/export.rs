//! Downloads: the plotted data as CSV, the stage and plots as one PNG.

use super::dom;
use crate::state::app::App;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlAnchorElement, HtmlCanvasElement};

/// The CSV header: names with units.
pub const CSV_HEADER: &str = "time_s,x_m,y_m,vx_m_per_s,vy_m_per_s,fx_left_bw,fy_left_bw,fx_right_bw,fy_right_bw,fy_sum_bw,dy_m,ek_x_J,ep_J,elastic_J,phase";

/// The plot window's samples as CSV.
pub fn csv(app: &App) -> String {
    let mut out = String::from(CSV_HEADER);
    out.push('\n');
    let Some(p) = app.params else {
        return out;
    };
    let bw = p.body_weight();
    for s in &app.history {
        let e = &s.energies;
        out.push_str(&format!(
            "{:.5},{:.6},{:.6},{:.6},{:.6},{:.5},{:.5},{:.5},{:.5},{:.5},{:.6},{:.4},{:.4},{:.4},{}\n",
            s.time,
            s.state.pos.x,
            s.state.pos.y,
            s.state.vel.x,
            s.state.vel.y,
            s.grf[0].x / bw,
            s.grf[0].y / bw,
            s.grf[1].x / bw,
            s.grf[1].y / bw,
            (s.grf[0].y + s.grf[1].y) / bw,
            s.state.pos.y - p.touchdown_height(),
            e.kinetic_x,
            e.potential,
            e.elastic[0] + e.elastic[1],
            s.contacts.phase().name()
        ));
    }
    out
}

/// Offers `href` as a download called `name`.
pub fn download(href: &str, name: &str) {
    let doc = dom::document();
    if let Ok(a) = doc.create_element("a") {
        if let Ok(a) = a.dyn_into::<HtmlAnchorElement>() {
            a.set_href(href);
            a.set_download(name);
            if let Some(body) = doc.body() {
                let _ = body.append_child(&a);
                a.click();
                let _ = body.remove_child(&a);
            }
        }
    }
}

/// Offers `text` as a file download.
pub fn download_text(text: &str, name: &str, mime: &str) {
    let parts = js_sys::Array::of1(&wasm_bindgen::JsValue::from_str(text));
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type(mime);
    if let Ok(blob) = web_sys::Blob::new_with_str_sequence_and_options(&parts, &opts) {
        if let Ok(url) = web_sys::Url::create_object_url_with_blob(&blob) {
            download(&url, name);
            let _ = web_sys::Url::revoke_object_url(&url);
        }
    }
}

/// The canvases stacked into one PNG data URL.
pub fn png(canvases: &[&HtmlCanvasElement], background: &str) -> Option<String> {
    let doc = dom::document();
    let out: HtmlCanvasElement = doc.create_element("canvas").ok()?.dyn_into().ok()?;
    let w = canvases.iter().map(|c| c.width()).max()?;
    let h: u32 = canvases.iter().map(|c| c.height()).sum();
    out.set_width(w);
    out.set_height(h);
    let ctx: CanvasRenderingContext2d = out.get_context("2d").ok()??.dyn_into().ok()?;
    ctx.set_fill_style_str(background);
    ctx.fill_rect(0.0, 0.0, w as f64, h as f64);
    let mut y = 0.0;
    for c in canvases {
        ctx.draw_image_with_html_canvas_element(c, 0.0, y).ok()?;
        y += c.height() as f64;
    }
    out.to_data_url_with_type("image/png").ok()
}
