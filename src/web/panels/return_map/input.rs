//! The return map's inputs and texts: a click (or tap) on the section
//! restarts the walker from that apex state (the cell's, as the basin
//! computed it); the arrows move a cursor (Shift: one cell; else four),
//! Enter starts there, + and − zoom; the buttons zoom, choose N, switch
//! the ghost, export CSV and PNG. Below the canvas: progress and the
//! cursor's cell, the legend of the outcomes present, and each fixed point
//! with its stability in words (`model::studies::stability::describe`,
//! the CLI's sentences).

use super::draw::{fixed_points, frame};
use super::{view, whole_section, Present, ReturnMap};
use crate::page::Shared;
use crate::shell::{dom, export};
use crate::state::action::Action;
use crate::state::app::App;
use crate::state::choices::Choice;
use crate::state::config::BASIN_STEPS;
use crate::state::words;
use bslip::i18n::{Args, Number};
use bslip::model::maps::failure::FailureKind;
use bslip::model::maps::gait::Gait;
use bslip::model::studies::basin::Outcome;
use bslip::model::studies::stability::describe;
use bslip::plot::basin::{failure_color, outcome_color, WANDERING};
use plotters::style::RGBColor;
use wasm_bindgen::JsCast;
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

/// Shows the choices of the panel in its inputs.
pub fn sync(c: &crate::state::choices::Choices) {
    let Some(sel) = dom::document()
        .get_element_by_id("rm-steps")
        .and_then(|e| e.dyn_into::<HtmlSelectElement>().ok())
    else {
        return;
    };
    let want = c.basin_steps.to_string();
    if !BASIN_STEPS.contains(&c.basin_steps) {
        // A value from the URL that the list does not offer: add it.
        if let Ok(o) = dom::document().create_element("option") {
            o.set_text_content(Some(&want));
            let _ = o.set_attribute("value", &want);
            let _ = sel.append_child(&o);
        }
    }
    if sel.value() != want {
        sel.set_value(&want);
    }
    dom::set_attr(
        "ghost",
        "aria-pressed",
        if c.ghost { "true" } else { "false" },
    );
}

/// The words for an outcome.
fn outcome_words(o: &Outcome, number: impl Fn(usize) -> String) -> String {
    match *o {
        Outcome::Converged { target, steps } => words::ta(
            "returnmap-arrives",
            Args::new()
                .str("target", number(target))
                .num("steps", Number::int(steps as f64)),
        ),
        Outcome::Failed { failure, step } => words::ta(
            "returnmap-fails-at",
            Args::new()
                .str("failure", words::tr(&bslip::words::failure_kind(failure)))
                .num("step", Number::int(step as f64 + 1.0)),
        ),
        Outcome::Wandering => words::t("returnmap-wanders"),
    }
}

fn css(c: RGBColor) -> String {
    format!("background:rgb({},{},{})", c.0, c.1, c.2)
}

/// A legend entry: swatches and a text.
fn entry(list: &Element, colors: &[RGBColor], words: &str) {
    let doc = dom::document();
    let Ok(li) = doc.create_element("li") else {
        return;
    };
    for c in colors {
        if let Ok(s) = doc.create_element("span") {
            s.set_class_name("sw");
            let _ = s.set_attribute("style", &css(*c));
            let _ = li.append_child(&s);
        }
    }
    if let Ok(t) = doc.create_element("span") {
        t.set_text_content(Some(words));
        let _ = li.append_child(&t);
    }
    let _ = list.append_child(&li);
}

/// The progress and cursor line, the legend and the fixed points' words.
pub fn show_info(rm: &mut ReturnMap, app: &App) {
    let fps = fixed_points(app);
    // `#n` of attractor `i`: the fixed point at its apex state.
    let number = |i: usize| {
        rm.attractors
            .get(i)
            .and_then(|a| {
                fps.iter().position(|f| {
                    (f.dx.unwrap_or(0.0) - a[0]).abs() < 1e-7 && (f.y - a[1]).abs() < 1e-7
                })
            })
            .map_or_else(
                || {
                    words::ta(
                        "returnmap-attractor",
                        Args::new().num("number", Number::int(i as f64 + 1.0)),
                    )
                },
                |k| {
                    words::ta(
                        "returnmap-fixed-point",
                        Args::new().num("number", Number::int(k as f64 + 1.0)),
                    )
                },
            )
    };
    let n = app.choices.basin_steps;
    let progress = match (&rm.problem, rm.grid()) {
        (Some(p), _) => p.clone(),
        (None, Some(g)) => {
            let f = rm.fill();
            let all = g.cells();
            let at = |t: Option<f64>| Number::fixed(t.unwrap_or(0.0) / 1000.0, 2);
            let int = |v: usize| Number::int(v as f64);
            let args = Args::new()
                .num("steps", Number::int(n))
                .num("columns", int(g.dx.len()))
                .num("rows", int(g.y.len()))
                .num("computed", int(f.computed()));
            if f.is_checked() {
                words::ta(
                    "returnmap-progress-checked",
                    args.num("full", at(rm.times.full_ms))
                        .num("all", at(rm.times.checked_ms)),
                )
            } else if f.is_complete() {
                words::ta(
                    "returnmap-progress-checking",
                    args.num("full", at(rm.times.full_ms))
                        .str("held", if f.check_held() { "yes" } else { "no" }),
                )
            } else {
                words::ta(
                    "returnmap-progress-computing",
                    args.num("cells", int(all)).num("spacing", int(f.spacing())),
                )
            }
        }
        (None, None) => String::new(),
    };
    let cursor = rm.cursor.and_then(|(i, j)| {
        let g = rm.grid()?;
        let s = g.state(i, j);
        let what = rm.fill().outcome(i, j).map_or_else(
            || words::t("returnmap-not-computed"),
            |o| outcome_words(&o, number),
        );
        let args = Args::new()
            .num("dx", Number::fixed(s[0], 4))
            .num("y", Number::fixed(s[1], 4))
            .str("what", what);
        Some(match app.choices.gait {
            Gait::Walking => words::ta("returnmap-cursor-walking", args),
            Gait::Running => words::ta("returnmap-cursor-running", args),
        })
    });
    dom::set_text(
        "rm-info",
        &words::ta(
            "returnmap-info",
            Args::new().str("progress", progress).str(
                "cursor",
                cursor.unwrap_or_else(|| words::t("returnmap-hint")),
            ),
        ),
    );
    // The legend, when the outcomes present change.
    let key = (rm.present, n, rm.attractors.len(), fps.len());
    if rm.legend_key != Some(key) {
        rm.legend_key = Some(key);
        let list: Element = dom::by_id("rm-legend");
        list.set_text_content(None);
        let Present {
            targets,
            failures,
            wandering,
        } = rm.present;
        for i in 0..rm.attractors.len().min(16) {
            if targets & (1 << i) != 0 {
                let shades: Vec<RGBColor> = [0, n / 2, n]
                    .iter()
                    .map(|s| {
                        outcome_color(
                            &Outcome::Converged {
                                target: i,
                                steps: *s,
                            },
                            n,
                        )
                    })
                    .collect();
                entry(
                    &list,
                    &shades,
                    &words::ta(
                        "returnmap-legend-arrives",
                        Args::new()
                            .str("target", number(i))
                            .num("steps", Number::int(n)),
                    ),
                );
            }
        }
        for (k, kind) in FailureKind::ALL.iter().enumerate() {
            if failures & (1 << k) != 0 {
                entry(
                    &list,
                    &[failure_color(*kind)],
                    &words::ta(
                        "returnmap-legend-fails",
                        Args::new().str("failure", words::tr(&bslip::words::failure_kind(*kind))),
                    ),
                );
            }
        }
        if wandering {
            entry(
                &list,
                &[WANDERING],
                &words::ta(
                    "returnmap-legend-wanders",
                    Args::new().num("steps", Number::int(n)),
                ),
            );
        }
    }
    // The fixed points with their stability in words.
    let pkey = (
        app.choices.spec(),
        app.choices.gait,
        fps.len(),
        app.analysis.is_some(),
    );
    if rm.points_key != Some(pkey) {
        rm.points_key = Some(pkey);
        let list: Element = dom::by_id("rm-points");
        list.set_text_content(None);
        for (k, fp) in fps.iter().enumerate() {
            let y = Number::fixed(fp.y, 4);
            let at = match fp.dx {
                Some(dx) => words::ta(
                    "readout-fp-walking",
                    Args::new().num("dx", Number::signed(dx, 4)).num("y", y),
                ),
                None => words::ta("readout-fp-running", Args::new().num("y", y)),
            };
            let described = describe(fp);
            let line = words::ta(
                "returnmap-point",
                Args::new()
                    .num("number", Number::int(k as f64 + 1.0))
                    .str("stable", if fp.stable { "yes" } else { "no" })
                    .str("at", at)
                    .num("lambda", Number::fixed(fp.max_abs_eigenvalue, 3))
                    .str("words", words::tr(&bslip::words::stability(&described))),
            );
            let words = described.sentence;
            if let Ok(li) = dom::document().create_element("li") {
                li.set_text_content(Some(&line));
                let _ = li.set_attribute("data-words", &words);
                let _ = li.set_attribute("data-stable", if fp.stable { "true" } else { "false" });
                let _ = list.append_child(&li);
            }
        }
    }
}
