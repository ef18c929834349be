//! The boundary curves over the map: each curve of the map
//! (`bslip::schedule::CurveFill::curves`) a polyline in its kind's colour
//! (`bslip::plot::boundaries::curve_style`, as `bslip figure 4b
//! --boundaries`) and its kind's line style ([`dash`]), and a legend entry
//! per kind present.

use super::legend::Legend;
use super::panel::{curve_name, DomainsPanel};
use crate::shell::dom;
use crate::shell::theme::Palette;
use bslip::model::studies::continuation::Curve;
use bslip::plot::boundaries::curve_style;
use wasm_bindgen::JsValue;

/// The curve kinds in the legend's order (`ChangeKind::code`).
pub const KINDS: [&str; 5] = [
    "fold",
    "period_doubling",
    "neimark_sacker",
    "pitchfork",
    "branch_end",
];

/// A kind's line style: dash and gap lengths (CSS px), solid if empty.
pub fn dash(kind: &str) -> &'static [f64] {
    match kind {
        "fold" => &[],
        "period_doubling" => &[9.0, 4.0],
        "neimark_sacker" => &[2.0, 3.0],
        "pitchfork" => &[10.0, 3.0, 2.0, 3.0],
        _ => &[4.0, 6.0],
    }
}

fn set_dash(c: &web_sys::CanvasRenderingContext2d, kind: &str, dpr: f64) {
    let a = js_sys::Array::new();
    for d in dash(kind) {
        a.push(&JsValue::from(d * dpr));
    }
    let _ = c.set_line_dash(&a);
}

fn rgb(kind: &str) -> String {
    let col = curve_style(kind).0;
    format!("rgb({},{},{})", col.0, col.1, col.2)
}

impl DomainsPanel {
    /// Draws the curves through `to_px` ((α0, k) to canvas pixels).
    pub(super) fn draw_curves(&self, to_px: impl Fn(f64, f64) -> (f64, f64)) {
        let c = &self.ctx;
        let dpr = dom::dpr();
        c.set_line_width(2.0 * dpr);
        for curve in self.scan.curves() {
            let kind = curve.kind.code();
            set_dash(c, kind, dpr);
            c.set_stroke_style_str(&rgb(kind));
            c.begin_path();
            for (n, p) in curve.points.iter().enumerate() {
                let (x, y) = to_px(p.alpha_deg, p.k);
                if n == 0 {
                    c.move_to(x, y);
                } else {
                    c.line_to(x, y);
                }
            }
            c.stroke();
        }
        let _ = c.set_line_dash(&js_sys::Array::new());
    }

    /// The curve kinds present, one curve of each (for its name).
    pub(super) fn curve_kinds(&self) -> Vec<&Curve> {
        let curves = self.scan.curves();
        KINDS
            .iter()
            .filter_map(|k| curves.iter().find(|c| c.kind.code() == *k))
            .collect()
    }

    /// The curves' legend in `legend` from `y` down, an entry per kind
    /// present while they fit; returns the y below it.
    pub(super) fn curves_legend(&self, pal: &Palette, legend: &Legend, mut y: f64) -> f64 {
        let c = &self.ctx;
        let dpr = dom::dpr();
        let x = legend.x;
        for curve in self.curve_kinds() {
            let Some((lines, tall)) = legend.entry(c, &curve_name(curve, true), y) else {
                break;
            };
            let kind = curve.kind.code();
            set_dash(c, kind, dpr);
            c.set_stroke_style_str(&rgb(kind));
            c.set_line_width(2.0 * dpr);
            c.begin_path();
            c.move_to(x, y + 7.0 * dpr);
            c.line_to(x + 14.0 * dpr, y + 7.0 * dpr);
            c.stroke();
            let _ = c.set_line_dash(&js_sys::Array::new());
            c.set_fill_style_str(pal.ink);
            legend.words(c, &lines, y);
            y += tall;
        }
        y
    }
}
