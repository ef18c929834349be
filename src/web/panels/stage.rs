//! The animated stage: ground, the COM mass, both legs as springs that
//! visibly compress, the feet, the swing leg at α0 dashed, the COM trail and
//! a camera that follows.

use super::label;
use super::panel::{Panel, Tick, View};
use crate::shell::dom;
use crate::shell::theme::Palette;
use crate::state::app::sample_key;
use crate::state::redraw::{Key, Print};
use crate::state::words;
use bslip::i18n::{Args, Number};
use bslip::model::plant::dynamics::Leg;
use bslip::model::plant::params::Params;
use bslip::model::plant::simulation::Sample;
use wasm_bindgen::JsValue;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// A point of the COM trail (m).
type Point = (f64, f64);

/// The stage canvas and its drawing context.
pub struct Stage {
    canvas: HtmlCanvasElement,
    ctx: CanvasRenderingContext2d,
    camera_x: Option<f64>,
    /// The Full screen button over the stage's top right corner.
    fullscreen: Option<web_sys::Element>,
}

/// Metres to pixels on a `w` × `h` canvas in the theme `pal`: 1.45 leg
/// lengths of height fill it, or the theme's span of leg lengths its width.
fn scale_of(w: f64, h: f64, l0: f64, pal: &Palette) -> f64 {
    (h / (1.45 * l0)).min(w / (pal.stage_span * l0))
}

impl Stage {
    /// The stage on `#stage`.
    pub fn attach() -> Stage {
        let canvas: HtmlCanvasElement = dom::by_id("stage");
        let ctx = dom::context_2d(&canvas);
        Stage {
            canvas,
            ctx,
            camera_x: None,
            fullscreen: dom::document().get_element_by_id("fullscreen"),
        }
    }

    /// Forgets the camera position (after a restart).
    pub fn recenter(&mut self) {
        self.camera_x = None;
    }

    fn button_shown(&self) -> bool {
        self.fullscreen
            .as_ref()
            .is_some_and(|b| !b.has_attribute("hidden"))
    }
}

impl Panel for Stage {
    fn name(&self) -> &'static str {
        "stage"
    }

    fn canvas(&self) -> &HtmlCanvasElement {
        &self.canvas
    }

    /// The clock and phase as attributes (for tests and assistive tools),
    /// and the camera, which follows the COM smoothly.
    fn update(&mut self, tick: &mut Tick<'_>) {
        let (Some(run), Some(p)) = (tick.app.run.as_ref(), tick.app.params) else {
            return;
        };
        dom::set_attr("stage", "data-time", &format!("{:.4}", run.sim.time()));
        dom::set_attr("stage", "data-phase", run.sim.phase().name());
        let (w, h) = (self.canvas.width() as f64, self.canvas.height() as f64);
        let l0 = p.leg_length();
        let scale = scale_of(w, h, l0, tick.pal);
        let target = run.sim.sample().state.pos.x;
        // It settles on the COM once within a hundredth of a pixel (so a
        // paused stage stops being redrawn).
        self.camera_x = Some(match self.camera_x {
            Some(x) if (target - x).abs() * scale < 0.01 => target,
            Some(x) if (target - x).abs() < 2.0 * l0 => x + 0.25 * (target - x),
            _ => target,
        });
    }

    fn key(&self, view: &View<'_>) -> Key {
        let app = view.app;
        let mut k = Print::default()
            .b(app.pending_fixed_point())
            .b(self.button_shown());
        if let (Some(run), Some(p)) = (app.run.as_ref(), app.params) {
            let trail = |p: Option<&Point>| p.map_or([f64::NAN; 2], |p| [p.0, p.1]);
            k = k
                .fs(&[p.alpha0_deg(), p.stiffness(), p.energy()])
                .fs(&sample_key(&run.sim.sample()))
                .opt(self.camera_x)
                .u(app.trail.len() as u64)
                .fs(&trail(app.trail.front()))
                .fs(&trail(app.trail.back()));
            if let Some(g) = &app.ghost {
                k = k.fs(&sample_key(&g.sample()));
            }
        } else {
            k = k.b(app.run.is_some()).b(app.params.is_some());
        }
        Key::at_once(k)
    }

    /// The ground, the trail, the ghost, the walker, the clock and phase.
    fn draw(&mut self, view: &View<'_>) -> Result<(), String> {
        let (app, pal) = (view.app, view.pal);
        let (w, h) = (self.canvas.width() as f64, self.canvas.height() as f64);
        let c = &self.ctx;
        // Marks, lines and text in the theme's size.
        let dpr = dom::dpr() * pal.scale;
        let (Some(run), Some(p)) = (app.run.as_ref(), app.params) else {
            c.set_fill_style_str(pal.background);
            c.fill_rect(0.0, 0.0, w, h);
            if app.run.is_some() {
                return Ok(());
            }
            c.set_fill_style_str(pal.ink);
            label::set_font(c, 16.0 * dpr);
            // The sentence, or where it is too wide its first words.
            let full = words::t(if app.pending_fixed_point() {
                "stage-searching"
            } else {
                "stage-no-start"
            });
            let msg = [full.as_str(), label::first_clause(&full)];
            if let Some(text) = label::fitting(c, &msg, w - 24.0 * dpr) {
                let _ = c.fill_text(text, 12.0 * dpr, 30.0 * dpr);
            }
            return Ok(());
        };
        let s = run.sim.sample();
        let scale = scale_of(w, h, p.leg_length(), pal);
        let ground = h - 0.12 * h;
        let cam = self.camera_x.unwrap_or(s.state.pos.x);
        let ghost = app.ghost.as_ref().map(|g| g.sample());
        let button = self.button_shown();
        c.set_fill_style_str(pal.background);
        c.fill_rect(0.0, 0.0, w, h);
        let sx = |x: f64| w * 0.5 + (x - cam) * scale;
        let sy = |y: f64| ground - y * scale;

        // Ground with distance ticks every 0.5 m, so the motion reads.
        c.set_stroke_style_str(pal.ink);
        c.set_line_width(2.0 * dpr);
        c.begin_path();
        c.move_to(0.0, ground);
        c.line_to(w, ground);
        c.stroke();
        c.set_fill_style_str(pal.muted);
        label::set_font(c, 12.0 * dpr);
        let left = cam - w * 0.5 / scale;
        let first = (left / 0.5).floor() as i64;
        for i in first..first + (w / scale / 0.5) as i64 + 2 {
            let x = i as f64 * 0.5;
            c.begin_path();
            c.move_to(sx(x), ground);
            c.line_to(sx(x), ground + 8.0 * dpr);
            c.stroke();
            // Every metre, labelled where the label lies on the canvas.
            let text = words::ta(
                "stage-ground-mark",
                Args::new().num("metres", Number::int(i as f64 / 2.0)),
            );
            let at = sx(x) + 3.0 * dpr;
            if i % 2 == 0 && at >= 0.0 && at + label::width(c, &text) <= w {
                let _ = c.fill_text(&text, at, ground + 20.0 * dpr);
            }
        }

        // Trail of the COM.
        c.set_stroke_style_str(pal.trail);
        c.set_line_width(1.5 * dpr);
        c.begin_path();
        let mut started = false;
        for &(x, y) in app.trail.iter() {
            if x < left - 1.0 {
                continue;
            }
            if started {
                c.line_to(sx(x), sy(y));
            } else {
                c.move_to(sx(x), sy(y));
                started = true;
            }
        }
        c.stroke();

        // The ghost on the fixed point's orbit, faint, behind the walker.
        if let Some(g) = &ghost {
            c.set_global_alpha(0.3);
            body(c, g, &p, pal, &sx, &sy, scale);
            c.set_global_alpha(1.0);
        }
        dom::set_attr(
            "stage",
            "data-ghost",
            if ghost.is_some() { "on" } else { "off" },
        );
        if let Some(g) = &ghost {
            dom::set_attr("stage", "data-ghost-x", &format!("{:.4}", g.state.pos.x));
        }
        body(c, &s, &p, pal, &sx, &sy, scale);

        // Clock and phase in a corner.
        c.set_fill_style_str(pal.ink);
        label::set_font(c, 15.0 * dpr);
        let caption = if app.pending_fixed_point() {
            words::t("stage-caption-searching")
        } else {
            words::tr(&bslip::words::phase(s.contacts.phase()))
        };
        let caption = caption.as_str();
        let clock = words::ta(
            "stage-clock",
            Args::new().num("time", Number::fixed(s.time, 2)),
        );
        let line = format!("{clock}   {caption}");
        // On a narrow stage the phase goes below the clock, clear of the
        // Full screen button in the top right corner (about 9 em of the
        // page's font: 17 px, the theme's scale).
        let reserve = if button { 9.0 * 17.0 * dpr } else { 0.0 };
        // Measured in the font the canvas has.
        let fits = 10.0 * dpr + label::width(c, &line) + reserve <= w;
        if fits {
            let _ = c.fill_text(&line, 10.0 * dpr, 22.0 * dpr);
        } else {
            let _ = c.fill_text(&clock, 10.0 * dpr, 22.0 * dpr);
            if let Some(text) =
                label::fitting(c, &[caption, label::first_clause(caption)], w - 20.0 * dpr)
            {
                let _ = c.fill_text(text, 10.0 * dpr, 42.0 * dpr);
            }
        }
        Ok(())
    }
}

/// The legs (stance legs as springs, swing legs dashed at α0), the feet
/// and the point mass of sample `s`, with `sx`, `sy` from metres to pixels.
fn body(
    c: &CanvasRenderingContext2d,
    s: &Sample,
    p: &Params,
    pal: &Palette,
    sx: &dyn Fn(f64) -> f64,
    sy: &dyn Fn(f64) -> f64,
    scale: f64,
) {
    let dpr = dom::dpr();
    let l0 = p.leg_length();
    let com = (sx(s.state.pos.x), sy(s.state.pos.y));
    for leg in Leg::BOTH {
        let color = match leg {
            Leg::Left => pal.left,
            Leg::Right => pal.right,
        };
        match s.contacts.foot(leg) {
            Some(f) => {
                let foot = (sx(f), sy(0.0));
                spring(c, foot, com, 0.05 * l0 * scale, color, 3.0 * dpr);
                c.set_fill_style_str(color);
                c.begin_path();
                let _ = c.arc(foot.0, foot.1, 5.0 * dpr, 0.0, std::f64::consts::TAU);
                c.fill();
            }
            None => {
                let tip = (
                    sx(s.state.pos.x + p.touchdown_offset()),
                    sy(s.state.pos.y - p.touchdown_height()),
                );
                let dash = js_sys::Array::of2(&JsValue::from(8.0 * dpr), &JsValue::from(6.0 * dpr));
                let _ = c.set_line_dash(&dash);
                c.set_stroke_style_str(color);
                c.set_line_width(2.5 * dpr);
                c.begin_path();
                c.move_to(com.0, com.1);
                c.line_to(tip.0, tip.1);
                c.stroke();
                let _ = c.set_line_dash(&js_sys::Array::new());
            }
        }
    }

    // The point mass.
    c.set_fill_style_str(pal.mass);
    c.begin_path();
    let _ = c.arc(
        com.0,
        com.1,
        (0.07 * l0 * scale).max(6.0 * dpr),
        0.0,
        std::f64::consts::TAU,
    );
    c.fill();
    c.set_stroke_style_str(pal.ink);
    c.set_line_width(1.5 * dpr);
    c.stroke();
}

/// A zigzag spring from `a` (foot) to `b` (COM) with a fixed number of coils,
/// so that compression shows as denser coils.
fn spring(
    c: &CanvasRenderingContext2d,
    a: (f64, f64),
    b: (f64, f64),
    width: f64,
    color: &str,
    line: f64,
) {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = dx.hypot(dy).max(1e-9);
    let (ux, uy) = (dx / len, dy / len);
    let (nx, ny) = (-uy, ux);
    let coils = 7;
    let lead = 0.18;
    c.set_stroke_style_str(color);
    c.set_line_width(line);
    c.begin_path();
    c.move_to(a.0, a.1);
    let p0 = lead * len;
    let p1 = (1.0 - lead) * len;
    c.line_to(a.0 + ux * p0, a.1 + uy * p0);
    let n = coils * 2;
    for i in 1..n {
        let t = p0 + (p1 - p0) * i as f64 / n as f64;
        let side = if i % 2 == 1 { 1.0 } else { -1.0 };
        c.line_to(
            a.0 + ux * t + nx * width * side,
            a.1 + uy * t + ny * width * side,
        );
    }
    c.line_to(a.0 + ux * p1, a.1 + uy * p1);
    c.line_to(b.0, b.1);
    c.stroke();
}
