//! The branches panel: the current gait's branch of fixed points as the
//! parameter of the slider last moved goes over that slider's range
//! (`model::studies::continuation`, computed by the branches worker),
//! y* or |λ|max against it, stable solid and unstable dashed, each change
//! marked and said in words below (the model's typed changes,
//! `continuation::sentence`), the current point ringed. A click on the
//! plot moves the slider there (`branches_input.rs`).

use super::canvas::Canvas;
use super::panel::{Panel, View};
use crate::shell::dom;
use crate::shell::theme::{rgb, Palette};
use crate::state::app::{param_value, App, BranchOf};
use crate::state::choices::BranchAxis;
use crate::state::protocol::BranchData;
use crate::state::quantity;
use crate::state::redraw::{Key, Print};
use crate::state::words;
use bslip::i18n::Args;
use bslip::model::studies::continuation::{Change, ChangeKind};
use bslip::plot::bifurcation::{
    draw_bifurcation_styled, BifurcationPlot, BifurcationStyle, BranchLine, ChangeMark, PlotFrame,
};
use bslip::plot::Ticks;
use plotters::prelude::*;
use web_sys::HtmlCanvasElement;

/// The branches panel.
pub struct BranchesPanel {
    canvas: HtmlCanvasElement,
    /// Where the plot lay when last drawn (a click's parameter value).
    frame: Option<PlotFrame>,
    /// Why there is no branch, if the worker said so.
    pub problem: Option<String>,
    /// What the list of changes below shows (the branch it is of).
    listed: Option<(Option<BranchOf>, usize)>,
}

/// A change's short mark on the plot, in the page's language (NS, PD,
/// fold, BP, end in English).
fn mark(c: &Change) -> String {
    match c.kind {
        ChangeKind::NeimarkSacker { .. } => words::t("branches-mark-neimark-sacker"),
        ChangeKind::PeriodDoubling => words::t("branches-mark-period-doubling"),
        ChangeKind::Fold => words::t("branches-mark-fold"),
        ChangeKind::Pitchfork => words::t("branches-mark-pitchfork"),
        ChangeKind::BranchEnd { .. } => words::t("branches-mark-end"),
    }
}

/// The quantity plotted of a point [value, Δx, y, |λ|max, stable].
fn quantity_of(axis: BranchAxis, p: &[f64; 5]) -> f64 {
    match axis {
        BranchAxis::Height => p[2],
        BranchAxis::MaxAbsEigenvalue => p[3],
    }
}

/// The diagram of `b` in the choices' units (k in kN/m).
fn plot_of(app: &App, b: &BranchData) -> BifurcationPlot {
    let c = &app.choices;
    let q = quantity::of_param(b.vary);
    let axis = c.branch_axis;
    let line = BranchLine {
        points: b
            .points
            .iter()
            .map(|p| (q.shown(p[0]), quantity_of(axis, p), p[4] > 0.5))
            .collect(),
        label: String::new(),
    };
    let marks = b
        .changes
        .iter()
        .map(|ch| ChangeMark {
            x: q.shown(ch.value),
            y: match axis {
                BranchAxis::Height => ch.y,
                BranchAxis::MaxAbsEigenvalue => ch.max_abs_eigenvalue,
            },
            label: mark(ch),
        })
        .collect();
    BifurcationPlot {
        title: words::ta(
            "branches-plot-title",
            Args::new()
                .str("gait", c.gait.as_str())
                .str("param", b.vary.symbol()),
        ),
        x_label: format!("{} [{}]", b.vary.symbol(), q.shown_unit),
        y_label: match axis {
            BranchAxis::Height => "y* [m]".into(),
            BranchAxis::MaxAbsEigenvalue => "|λ|max".into(),
        },
        lines: vec![line],
        marks,
        keys: [words::t("readout-stable"), words::t("readout-unstable")],
    }
}

/// The current point: the slider's value and, of the branch's points at
/// that value, the one nearest the shown fixed point (else the first).
fn current(app: &App, b: &BranchData) -> Option<(f64, f64)> {
    let c = &app.choices;
    let q = quantity::of_param(b.vary);
    let v = param_value(c, b.vary);
    let shown_y = app.stable_fixed_point().map(|f| f.y);
    let mut best: Option<(f64, f64)> = None;
    for w in b.points.windows(2) {
        let (a, z) = (&w[0], &w[1]);
        if (a[0] - v) * (z[0] - v) > 0.0 || a[0] == z[0] {
            continue;
        }
        let t = (v - a[0]) / (z[0] - a[0]);
        let y = a[2] + t * (z[2] - a[2]);
        let quantity = quantity_of(c.branch_axis, a)
            + t * (quantity_of(c.branch_axis, z) - quantity_of(c.branch_axis, a));
        let d = shown_y.map_or(0.0, |s| (s - y).abs());
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, quantity));
        }
    }
    best.map(|(_, quantity)| (q.shown(v), quantity))
}

impl BranchesPanel {
    /// The varied parameter's value (in the units shown) at canvas pixel
    /// column `x`, where the plot lay when last drawn.
    pub fn value_at(&self, x: f64) -> Option<f64> {
        self.frame.and_then(|f| f.value_at(x))
    }

    /// The words changed: the changes' list is written again.
    pub fn forget_words(&mut self) {
        self.listed = None;
    }

    /// On `#branches`.
    pub fn attach() -> BranchesPanel {
        BranchesPanel {
            canvas: dom::by_id("branches"),
            frame: None,
            problem: None,
            listed: None,
        }
    }

    /// The changes in words under the plot (rewritten only when the
    /// branch changed).
    fn list(&mut self, app: &App) {
        let key = (
            app.branch_of,
            app.branch.as_ref().map_or(0, |b| b.changes.len()),
        );
        if self.listed == Some(key) {
            return;
        }
        self.listed = Some(key);
        let doc = dom::document();
        let Some(ul) = doc.get_element_by_id("branch-changes") else {
            return;
        };
        ul.set_text_content(None);
        // Each change's line carries its kind and value (locale-neutral,
        // every digit) for tests and tools; the words are for the class.
        let lines: Vec<(String, Option<&Change>)> = match (&app.branch, &self.problem) {
            (Some(b), _) if b.changes.is_empty() => {
                vec![(words::t("branches-no-change"), None)]
            }
            (Some(b), _) => b
                .changes
                .iter()
                .map(|c| (words::tr(&bslip::words::change(c, words::tr)), Some(c)))
                .collect(),
            (None, Some(p)) => vec![(
                words::ta("branches-none", Args::new().str("reason", p.as_str())),
                None,
            )],
            (None, None) => Vec::new(),
        };
        for (line, change) in lines {
            if let Ok(li) = doc.create_element("li") {
                li.set_text_content(Some(&line));
                if let Some(c) = change {
                    let _ = li.set_attribute("data-kind", c.kind.code());
                    let _ = li.set_attribute("data-value", &format!("{}", c.value));
                }
                let _ = ul.append_child(&li);
            }
        }
    }
}

impl Panel for BranchesPanel {
    fn name(&self) -> &'static str {
        "branches"
    }

    fn canvas(&self) -> &HtmlCanvasElement {
        &self.canvas
    }

    fn key(&self, view: &View<'_>) -> Key {
        let app = view.app;
        let c = &app.choices;
        let mut k = Print::default()
            .s(c.branch_axis.as_str())
            .s(c.vary.as_str())
            .s(c.gait.as_str())
            .fs(&[c.alpha_deg, c.stiffness, c.energy])
            .opt(app.stable_fixed_point().map(|f| f.y))
            .b(self.problem.is_some());
        if let Some(b) = &app.branch {
            k = k.u(b.points.len() as u64).u(b.changes.len() as u64);
            if let (Some(first), Some(last)) = (b.points.first(), b.points.last()) {
                k = k.fs(first).fs(last);
            }
        }
        Key::at_once(k)
    }

    fn draw(&mut self, view: &View<'_>) -> Result<(), String> {
        let (app, pal) = (view.app, view.pal);
        self.list(app);
        dom::set_attr(
            "branches",
            "data-state",
            match (&app.branch, &self.problem) {
                (Some(_), _) => "ready",
                (None, Some(_)) => "none",
                (None, None) => "computing",
            },
        );
        if let Some(b) = &app.branch {
            dom::set_attr("branches", "data-vary", b.vary.as_str());
            // The worker's time for it (the e2e report, issue 19's bar).
            dom::set_attr(
                "branches",
                "data-elapsed-ms",
                &format!("{:.1}", b.elapsed_ms),
            );
        }
        let backend = Canvas::on(&self.canvas).ok_or("no canvas context")?;
        let root = backend.into_drawing_area();
        let style = style_of(pal);
        let Some(b) = &app.branch else {
            self.frame = None;
            root.fill(&style.background).map_err(|e| e.to_string())?;
            let msg = words::t(match &self.problem {
                Some(_) => "branches-none-here",
                None => "branches-following",
            });
            let f = bslip::plot::font(16.0 * style.scale).color(&style.ink);
            root.draw(&Text::new(
                msg.as_str(),
                ((12.0 * style.scale) as i32, (12.0 * style.scale) as i32),
                f,
            ))
            .map_err(|e| e.to_string())?;
            return root.present().map_err(|e| e.to_string());
        };
        let plot = plot_of(app, b);
        self.frame = draw_bifurcation_styled(&root, &plot, &style, current(app, b))
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())
    }
}

/// The diagram's style in the theme `pal` at the device's pixel ratio.
fn style_of(pal: &Palette) -> BifurcationStyle {
    BifurcationStyle {
        background: rgb(pal.background),
        ink: rgb(pal.ink),
        lines: [
            rgb(pal.left),
            rgb(pal.right),
            rgb(pal.series3),
            rgb(pal.series4),
        ],
        scale: dom::dpr() * pal.scale,
        ticks: Ticks::In(words::lang()),
    }
}
