//! The return map panel behind the page's one panel interface, and its
//! test hooks (the canvas's data attributes).

use super::state::ReturnMap;
use super::{draw, info};
use crate::panels::panel::{Panel, Tick, View};
use crate::shell::dom;
use crate::state::app::App;
use crate::state::protocol::basin as wire;
use crate::state::redraw::Key;
use bslip::model::maps::gait::Gait;
use bslip::model::studies::scan::Axis;
use web_sys::HtmlCanvasElement;

impl ReturnMap {
    /// Publishes the test hooks (data attributes of the canvas).
    fn hooks(&self, app: &App) {
        let id = "returnmap";
        let mode = match app.choices.gait {
            Gait::Walking => "section",
            Gait::Running => "cobweb",
        };
        dom::set_attr(id, "data-mode", mode);
        dom::set_attr(id, "data-apexes", &app.section.len().to_string());
        let pair = |p: Option<&[f64; 2]>| p.map_or(String::new(), |p| format!("{},{}", p[0], p[1]));
        dom::set_attr(id, "data-first", &pair(app.section.front()));
        dom::set_attr(id, "data-last", &pair(app.section.back()));
        dom::set_attr(id, "data-computed", &self.fill.computed().to_string());
        dom::set_attr(id, "data-fill", &self.fills.to_string());
        dom::set_attr(id, "data-spacing", &self.fill.spacing().to_string());
        let flag = |b: bool| if b { "true" } else { "false" };
        dom::set_attr(id, "data-complete", flag(self.fill.is_complete()));
        dom::set_attr(id, "data-checked", flag(self.fill.is_checked()));
        if let Some(g) = self.fill.grid() {
            dom::set_attr(id, "data-cells", &format!("{}x{}", g.dx.len(), g.y.len()));
        }
        dom::set_attr(id, "data-graph", &self.graph.len().to_string());
        let attractors: Vec<String> = self
            .attractors
            .iter()
            .map(|a| format!("{},{}", a[0], a[1]))
            .collect();
        dom::set_attr(id, "data-attractors", &attractors.join(";"));
        // The last apexes, "Δx,y;Δx,y;…" in full precision.
        let skip = app.section.len().saturating_sub(60);
        let trail: Vec<String> = app
            .section
            .iter()
            .skip(skip)
            .map(|p| format!("{},{}", p[0], p[1]))
            .collect();
        dom::set_attr(id, "data-trail", &trail.join(";"));
        if let Some(g) = self.fill.grid() {
            let a = |x: &Axis| format!("{}:{}:{}", x.from, x.to, x.step);
            dom::set_attr(id, "data-grid", &format!("{},{}", a(&g.dx), a(&g.y)));
            let (w, h) = (self.canvas.width() as f64, self.canvas.height() as f64);
            if let Some(f) = draw::frame(self, w, h) {
                dom::set_attr(
                    id,
                    "data-frame",
                    &format!(
                        "{},{},{},{},{},{},{},{}",
                        f.left, f.top, f.width, f.height, f.x.0, f.x.1, f.y.0, f.y.1
                    ),
                );
            }
        }
        let cursor = self.cursor.and_then(|(i, j)| {
            let s = self.fill.grid()?.state(i, j);
            let o = self
                .fill
                .outcome(i, j)
                .map_or(String::new(), |o| wire::outcome_text(&o));
            Some((format!("{},{}", s[0], s[1]), o))
        });
        dom::set_attr(
            id,
            "data-cursor",
            &cursor.as_ref().map_or(String::new(), |c| c.0.clone()),
        );
        dom::set_attr(id, "data-outcome", &cursor.map_or(String::new(), |c| c.1));
    }
}

impl Panel for ReturnMap {
    fn name(&self) -> &'static str {
        "returnmap"
    }

    fn canvas(&self) -> &HtmlCanvasElement {
        &self.canvas
    }

    fn update(&mut self, tick: &mut Tick<'_>) {
        self.update(tick.app, tick.shown, tick.now, tick.pool, tick.busy);
    }

    /// The run's apexes, the cursor, the fixed points, the basin's level at
    /// once; new cells of a filling basin a little later (`draw::key`).
    fn key(&self, view: &View<'_>) -> Key {
        draw::key(self, view.app)
    }

    fn draw(&mut self, view: &View<'_>) -> Result<(), String> {
        let app = view.app;
        if let Some(img) = self.image.as_mut() {
            img.flush();
        }
        self.hooks(app);
        draw::draw(self, app, view.pal);
        // The texts below change with the level, the cursor, the run, not
        // with each batch of a filling basin.
        let level = (
            self.fill.spacing(),
            self.fill.is_complete(),
            self.fill.is_checked(),
        );
        let filling =
            (!self.fill.is_complete() && self.fill.has_first_picture()) || self.fill.is_checking();
        if !filling || self.info_level != Some(level) {
            self.info_level = Some(level);
            info::show_info(self, app);
        }
        Ok(())
    }
}
