//! Hover, click and keyboard on the map: the cell under the pointer (or
//! the keyboard cursor, moved by the arrows) is described below the map; a
//! click, or Enter, moves the sliders there.

use super::panel::DomainPoint;
use crate::page::Shared;
use crate::shell::dom;
use crate::state::action::Action;
use crate::state::choices::Choice;
use crate::state::quantity::STIFFNESS;
use crate::state::words;
use bslip::i18n::{Args, Number};
use web_sys::{HtmlCanvasElement, KeyboardEvent, MouseEvent};

/// Writes the description of the cursor's cell (or the hint) below the map.
fn show(page: &Shared) {
    let p = page.borrow();
    let text = match p.map.cursor {
        Some(at) => p.map.describe(at),
        None => words::t("map-hint"),
    };
    dom::set_text("map-info", &text);
}

/// Moves the sliders to `at`.
fn jump(page: &Shared, at: DomainPoint) {
    let mut p = page.borrow_mut();
    p.act([
        Action::Choose(Choice::Alpha(at.alpha_deg)),
        Action::Choose(Choice::Stiffness(at.stiffness)),
    ]);
    p.app.announce = Some(words::ta(
        "announce-moved",
        Args::new()
            .num("alpha", Number::fixed(at.alpha_deg, 2))
            .num("k", Number::fixed(STIFFNESS.shown(at.stiffness), 2)),
    ));
}

/// Wires the map's canvas to the page.
pub fn wire(page: &Shared) {
    let canvas: HtmlCanvasElement = dom::by_id("map");
    let pixel = {
        let canvas = canvas.clone();
        move |e: &MouseEvent| dom::canvas_pixel(&canvas, e)
    };
    {
        let page = page.clone();
        let pixel = pixel.clone();
        dom::on(&canvas, "mousemove", move |e: MouseEvent| {
            let (x, y) = pixel(&e);
            {
                let mut p = page.borrow_mut();
                let at = p.map.at_pixel(x, y);
                p.map.cursor = at;
            }
            show(&page);
        });
    }
    {
        let page = page.clone();
        dom::on(&canvas, "mouseleave", move |_: MouseEvent| {
            let mut p = page.borrow_mut();
            p.map.cursor = None;
        });
    }
    {
        let page = page.clone();
        dom::on(&canvas, "click", move |e: MouseEvent| {
            let (x, y) = pixel(&e);
            let at = page.borrow().map.at_pixel(x, y);
            if let Some(at) = at {
                jump(&page, at);
            }
        });
    }
    let page = page.clone();
    let focus = canvas.clone();
    dom::on(&canvas, "keydown", move |e: KeyboardEvent| {
        let (dx, dy) = match e.key().as_str() {
            "ArrowLeft" => (-1.0, 0.0),
            "ArrowRight" => (1.0, 0.0),
            "ArrowUp" => (0.0, 1.0),
            "ArrowDown" => (0.0, -1.0),
            "Enter" => {
                let at = page.borrow().map.cursor;
                if let Some(at) = at {
                    jump(&page, at);
                }
                e.prevent_default();
                return;
            }
            _ => return,
        };
        e.prevent_default();
        e.stop_propagation();
        {
            let mut p = page.borrow_mut();
            let current = DomainPoint::of(&p.app.choices);
            p.map.step_cursor(current, dx, dy);
        }
        show(&page);
        let _ = focus.focus();
    });
}
