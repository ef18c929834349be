//! The branches panel's inputs: a click on the plot moves the varied
//! slider there; the select chooses y* or |λ|max.

use crate::page::Shared;
use crate::shell::dom;
use crate::state::action::Action;
use crate::state::choices::{BranchAxis, Choice};
use crate::state::quantity;
use web_sys::{HtmlCanvasElement, HtmlSelectElement, MouseEvent};

/// Wires the panel: a click on the plot moves the varied slider there;
/// the select chooses y* or |λ|max.
pub fn wire(page: &Shared) {
    let canvas: HtmlCanvasElement = dom::by_id("branches");
    {
        let page = page.clone();
        let c = canvas.clone();
        dom::on(&canvas, "click", move |e: MouseEvent| {
            let (x, _) = dom::canvas_pixel(&c, &e);
            let mut p = page.borrow_mut();
            let vary = p.app.choices.vary;
            let Some(v) = p.branch_panel.value_at(x) else {
                return;
            };
            let q = quantity::of_param(vary);
            let v = q.si(v).clamp(q.range.min, q.range.max);
            p.act([
                Action::Choose(q.choice(v)),
                Action::Choose(Choice::Vary(vary)),
            ]);
        });
    }
    let sel: HtmlSelectElement = dom::by_id("branch-axis");
    let s = sel.clone();
    let page = page.clone();
    dom::on(&sel, "change", move |_: web_sys::Event| {
        if let Ok(a) = s.value().parse::<BranchAxis>() {
            page.borrow_mut()
                .act([Action::Choose(Choice::BranchAxis(a))]);
        }
    });
}
