//! The lines below the return map (progress and cursor, the legend, the
//! fixed points' words) and the panel's inputs made to show the choices.

use super::draw::fixed_points;
use super::state::{Present, ReturnMap};
use crate::shell::dom;
use crate::state::app::App;
use crate::state::choices::Choices;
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
use web_sys::{Element, HtmlSelectElement};

/// Shows the choices of the panel in its inputs.
pub fn sync(c: &Choices) {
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
            } else if f.held() {
                words::ta("returnmap-progress-waiting", args.num("cells", int(all)))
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
