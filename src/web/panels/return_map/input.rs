//! The return map's inputs and texts: a click (or tap) on the section
//! restarts the walker from that apex state (the cell's, as the basin
//! computed it); the arrows move a cursor (Shift: one cell; else four),
//! Enter starts there, + and − zoom; the buttons zoom, choose N, switch
//! the ghost, export CSV and PNG. Below the canvas: progress and the
//! cursor's cell, the legend of the outcomes present, and each fixed point
//! with its stability in words (`model::studies::stability::describe`,
//! the CLI's sentences).

use super::draw::frame;
use super::state::{view, whole_section, ReturnMap};
use crate::page::Shared;
use crate::shell::{dom, export};
use crate::state::action::Action;
use crate::state::choices::Choice;
use bslip::model::maps::gait::Gait;
use web_sys::{Element, Event, HtmlCanvasElement, HtmlSelectElement, KeyboardEvent, MouseEvent};

/// The cell (Δx index, y index) at canvas pixel (x, y).
fn cell_at(rm: &ReturnMap, gait: Gait, x: f64, y: f64) -> Option<(usize, usize)> {
    let g = rm.grid()?;
    let f = frame(rm, rm.canvas.width() as f64, rm.canvas.height() as f64)?;
    let (a, b) = f.at(x, y)?;
    let near = |axis: &bslip::model::studies::scan::Axis, v: f64| {
        let i = ((v - axis.from) / axis.step).round();
        i.clamp(0.0, (axis.len() - 1) as f64) as usize
    };
    Some(match gait {
        Gait::Walking => (near(&g.dx, a), near(&g.y, b)),
        Gait::Running => (0, near(&g.y, a)),
    })
}

/// Starts the walker at cell (i, j).
fn start_at(page: &Shared, i: usize, j: usize) {
    let mut p = page.borrow_mut();
    let Some(s) = p.returnmap.grid().map(|g| g.state(i, j)) else {
        return;
    };
    p.act([Action::StartAt(s)]);
}

/// Zooms the view by `factor` (< 1: in) about the cursor, else the stable
/// fixed point, else the view's centre; `None`: the whole section.
fn zoom(page: &Shared, factor: Option<f64>) {
    let mut p = page.borrow_mut();
    let Some(params) = p.app.params else {
        return;
    };
    let c = p.app.choices;
    let Some(factor) = factor else {
        p.returnmap.cursor = None;
        p.act([Action::Choose(Choice::Section(None))]);
        return;
    };
    let v = view(&c, &params);
    let whole = whole_section(&params, c.gait);
    let centre = p
        .returnmap
        .cursor
        .and_then(|(i, j)| p.returnmap.grid().map(|g| g.state(i, j)))
        .or_else(|| {
            p.app
                .stable_fixed_point()
                .map(|f| [f.dx.unwrap_or(0.0), f.y])
        })
        .unwrap_or([(v[0] + v[1]) / 2.0, (v[2] + v[3]) / 2.0]);
    let half = |lo: f64, hi: f64, whole: f64| ((hi - lo) / 2.0 * factor).min(2.0 * whole).max(1e-6);
    let (hx, hy) = (
        half(v[0], v[1], whole[1] - whole[0]),
        half(v[2], v[3], whole[3] - whole[2]),
    );
    let mut next = [
        centre[0] - hx,
        centre[0] + hx,
        centre[1] - hy,
        centre[1] + hy,
    ];
    if c.gait == Gait::Running {
        next[2] = (centre[1] - hy).max(1e-3);
        next[3] = next[2] + 2.0 * hy;
        next[0] = v[0];
        next[1] = v[1];
    }
    p.returnmap.cursor = None;
    p.act([Action::Choose(Choice::Section(Some(next)))]);
}

/// Wires the canvas and the panel's buttons.
pub fn wire(page: &Shared) {
    let canvas: HtmlCanvasElement = dom::by_id("returnmap");
    let pixel = {
        let canvas = canvas.clone();
        move |e: &MouseEvent| dom::canvas_pixel(&canvas, e)
    };
    {
        let page = page.clone();
        dom::on(&canvas, "click", move |e: MouseEvent| {
            let (x, y) = pixel(&e);
            let cell = {
                let p = page.borrow();
                cell_at(&p.returnmap, p.app.choices.gait, x, y)
            };
            if let Some((i, j)) = cell {
                page.borrow_mut().returnmap.cursor = Some((i, j));
                start_at(&page, i, j);
            }
        });
    }
    {
        let page = page.clone();
        dom::on(&canvas, "keydown", move |e: KeyboardEvent| {
            let big = if e.shift_key() { 1 } else { 4 };
            let (di, dj): (i64, i64) = match e.key().as_str() {
                "ArrowLeft" => (-big, 0),
                "ArrowRight" => (big, 0),
                "ArrowUp" => (0, big),
                "ArrowDown" => (0, -big),
                "+" | "=" => {
                    e.prevent_default();
                    e.stop_propagation();
                    zoom(&page, Some(0.5));
                    return;
                }
                "-" => {
                    e.prevent_default();
                    e.stop_propagation();
                    zoom(&page, Some(2.0));
                    return;
                }
                "Enter" => {
                    e.prevent_default();
                    e.stop_propagation();
                    let cur = page.borrow().returnmap.cursor;
                    if let Some((i, j)) = cur {
                        start_at(&page, i, j);
                    }
                    return;
                }
                _ => return,
            };
            e.prevent_default();
            e.stop_propagation();
            let mut p = page.borrow_mut();
            let gait = p.app.choices.gait;
            let fp = p
                .app
                .stable_fixed_point()
                .map(|f| [f.dx.unwrap_or(0.0), f.y]);
            let Some(g) = p.returnmap.grid().copied() else {
                return;
            };
            let (cols, rows) = (g.dx.len() as i64, g.y.len() as i64);
            let start = p.returnmap.cursor.unwrap_or_else(|| {
                // From the stable fixed point's cell, else the centre.
                let near = |a: &bslip::model::studies::scan::Axis, v: f64| {
                    (((v - a.from) / a.step)
                        .round()
                        .clamp(0.0, (a.len() - 1) as f64)) as usize
                };
                match fp {
                    Some(s) => (near(&g.dx, s[0]), near(&g.y, s[1])),
                    None => (g.dx.len() / 2, g.y.len() / 2),
                }
            });
            let (di, dj) = match gait {
                Gait::Walking => (di, dj),
                // The cobweb's x axis is y_i.
                Gait::Running => (0, di + dj),
            };
            let i = (start.0 as i64 + di).clamp(0, cols - 1) as usize;
            let j = (start.1 as i64 + dj).clamp(0, rows - 1) as usize;
            p.returnmap.cursor = Some((i, j));
        });
    }
    let button = |id: &str, f: fn(&Shared)| {
        let page = page.clone();
        let b: Element = dom::by_id(id);
        dom::on(&b, "click", move |_: Event| f(&page));
    };
    button("rm-zoom-in", |p| zoom(p, Some(0.5)));
    button("rm-zoom-out", |p| zoom(p, Some(2.0)));
    button("rm-whole", |p| zoom(p, None));
    button("ghost", |page| {
        let mut p = page.borrow_mut();
        let on = !p.app.choices.ghost;
        p.act([Action::Choose(Choice::Ghost(on))]);
    });
    button("rm-csv", |page| {
        let p = page.borrow();
        if let Some(text) = super::csv::basin_csv(&p.returnmap) {
            export::download_text(&text, "bslip-basin.csv", "text/csv");
        }
    });
    button("rm-png", |page| {
        let p = page.borrow();
        if let Some(url) = export::png(&[p.returnmap.canvas()], p.palette().background) {
            export::download(&url, "bslip-returnmap.png");
        }
    });
    let sel: HtmlSelectElement = dom::by_id("rm-steps");
    let s = sel.clone();
    let page = page.clone();
    dom::on(&sel, "change", move |_: Event| {
        if let Ok(n) = s.value().parse::<u32>() {
            page.borrow_mut()
                .act([Action::Choose(Choice::BasinSteps(n))]);
        }
    });
}
