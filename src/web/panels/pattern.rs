//! The stance pattern of the current fixed point, as in the paper's
//! figure 3 (`bslip::plot::draw_stance_pattern`, as `bslip figure 3`
//! draws a column).

use super::canvas::Canvas;
use super::panel::{Panel, View};
use crate::shell::dom;
use crate::shell::theme::{rgb, Palette};
use crate::state::app::App;
use crate::state::redraw::{Key, Print};
use crate::state::words;
use bslip::i18n::{Args, Number};
use bslip::model::studies::analysis::StancePattern;
use bslip::plot::Ticks;
use bslip::plot::{
    draw_stance_pattern_labelled, PatternColors, PatternLabels, PatternStyle, StanceAxes, StanceX,
};
use plotters::prelude::*;
use web_sys::HtmlCanvasElement;

type Fail = Box<dyn std::error::Error>;

/// The stance-pattern canvas.
pub struct PatternPlot {
    canvas: HtmlCanvasElement,
}

/// Figure 3's style in the theme `pal`, at the device's pixel ratio, over
/// % of stance.
fn pattern_style(pal: &Palette) -> PatternStyle {
    PatternStyle {
        colors: PatternColors {
            background: rgb(pal.background),
            ink: rgb(pal.ink),
            fx: rgb(pal.left),
            fy: rgb(pal.right),
            dy: rgb(pal.ink),
            pendulum: rgb(pal.muted),
            kinetic: rgb(pal.series3),
            potential: rgb(pal.series4),
            double_support: rgb(pal.shade),
            grid: Some(rgb(pal.shade)),
        },
        scale: dom::dpr() * pal.scale,
        x: StanceX::Percent,
        ticks: Ticks::In(words::lang()),
    }
}

impl PatternPlot {
    /// On `#pattern`.
    pub fn attach() -> PatternPlot {
        PatternPlot {
            canvas: dom::by_id("pattern"),
        }
    }

    /// Draws `pattern` under `title` (only the title when there is none).
    fn draw_pattern(
        &self,
        pattern: Option<&StancePattern>,
        title: &str,
        pal: &Palette,
    ) -> Result<(), Fail> {
        let backend = Canvas::on(&self.canvas).ok_or("no canvas context")?;
        let root = backend.into_drawing_area();
        root.fill(&rgb(pal.background))?;
        let style = pattern_style(pal);
        match pattern {
            Some(p) => {
                let w = [
                    "pattern-axis-time",
                    "pattern-axis-stance",
                    "pattern-axis-grf",
                    "pattern-axis-dy",
                    "pattern-axis-energy",
                    "pattern-pendulum",
                    "pattern-pendulum-short",
                ]
                .map(words::t);
                let labels = PatternLabels {
                    time: &w[0],
                    stance: &w[1],
                    grf: &w[2],
                    dy: &w[3],
                    energy: &w[4],
                    pendulum: &w[5],
                    pendulum_short: &w[6],
                };
                let axes = StanceAxes::fit(&[p]);
                draw_stance_pattern_labelled(&root, p, title, &axes, &style, &labels)?
            }
            None => {
                root.titled(title, style.font(16.0))?;
            }
        }
        root.present()?;
        Ok(())
    }
}

/// The pattern shown and its title: the stable fixed point's of the gait
/// shown, else why there is none.
fn pattern_view(app: &App) -> (Option<&StancePattern>, String) {
    let gait = app.choices.gait;
    let Some(a) = app.analysis.as_ref() else {
        return (None, words::t("pattern-title-searching"));
    };
    match a.analysis(gait) {
        Some(an) => (
            Some(&an.pattern),
            words::ta(
                "pattern-title",
                Args::new().num("time", Number::fixed(an.pattern.stance_time, 3)),
            ),
        ),
        None => (
            None,
            words::ta("pattern-title-none", Args::new().str("gait", gait.as_str())),
        ),
    }
}

impl Panel for PatternPlot {
    fn name(&self) -> &'static str {
        "pattern"
    }

    fn canvas(&self) -> &HtmlCanvasElement {
        &self.canvas
    }

    /// The title and the pattern's stance time and samples identify it
    /// (a new analysis of the same parameters draws the same).
    fn key(&self, view: &View<'_>) -> Key {
        let (pattern, title) = pattern_view(view.app);
        let mut k = Print::default().s(&title);
        if let Some(p) = pattern {
            k = k.f(p.stance_time).u(p.fy.len() as u64).fs(&p.fy).fs(&p.dy);
        }
        Key::at_once(k)
    }

    fn draw(&mut self, view: &View<'_>) -> Result<(), String> {
        let (pattern, title) = pattern_view(view.app);
        self.draw_pattern(pattern, &title, view.pal)
            .map_err(|e| e.to_string())
    }
}
