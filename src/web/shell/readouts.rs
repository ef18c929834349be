//! The text readouts: gait, phase, speed, step length, the fixed point, its
//! eigenvalues and stability; k̂ and Ês; the live region.

use super::dom;
use crate::state::app::App;
use crate::state::protocol::FixedPointData;
use crate::state::run::{status_text, Origin};
use crate::state::words::{fixed, t, ta, tr};
use bslip::i18n::{Args, Number};
use bslip::model::maps::fixed_points::{FixedPoint, FoundBy, SearchConfig};
use bslip::model::maps::monitor::GaitStatus;
use bslip::model::studies::report::nearest_to_stable;

/// The eigenvalues, each one unbreakable (no-break spaces), so that a
/// narrow readout wraps between them, never inside a number.
fn fmt_eig(fp: &FixedPoint) -> String {
    fp.eigenvalues
        .iter()
        .map(|l| {
            if l.im.abs() < 1e-12 {
                fixed(l.re, 4)
            } else {
                ta(
                    "eigen-complex",
                    Args::new()
                        .num("re", Number::fixed(l.re, 4))
                        .str("sign", if l.im < 0.0 { "−" } else { "+" })
                        .num("im", Number::fixed(l.im.abs(), 4)),
                )
            }
        })
        .collect::<Vec<_>>()
        .join(&t("eigen-separator"))
}

/// Writes every readout from `app`.
pub fn update(app: &mut App) {
    if let Some(p) = app.params {
        dom::set_text("k-hat", &fixed(p.k_hat(), 2));
        dom::set_text("energy-hat", &fixed(p.energy_hat(), 3));
    } else {
        dom::set_text("k-hat", "–");
        dom::set_text("energy-hat", "–");
    }
    // The gait as the animation goes.
    match app.run.as_ref() {
        _ if app.pending_fixed_point() => {
            dom::set_text("gait-status", &t("readout-waiting"));
            dom::set_attr("gait-status", "data-status", "pending");
            dom::set_attr("gait-status", "data-failure", "");
            dom::set_text("phase", "–");
            dom::set_text("speed-out", "–");
            dom::set_text("step-length", "–");
        }
        Some(run) => {
            let st = run.tracker.status();
            let key = match st {
                GaitStatus::Starting => "starting",
                GaitStatus::Walking { .. } => "walking",
                GaitStatus::Running { .. } => "running",
                GaitStatus::Failed { .. } => "failed",
            };
            dom::set_text("gait-status", &status_text(&st));
            dom::set_attr("gait-status", "data-status", key);
            if let GaitStatus::Failed { failure, .. } = st {
                dom::set_attr("gait-status", "data-failure", failure.code());
            } else {
                dom::set_attr("gait-status", "data-failure", "");
            }
            dom::set_text("phase", &tr(&bslip::words::phase(run.sim.phase())));
            let show = |v: Option<f64>, id: &'static str, name: &'static str| {
                v.map_or("–".to_string(), |v| {
                    ta(id, Args::new().num(name, Number::fixed(v, 3)))
                })
            };
            let live = run.live();
            dom::set_text(
                "speed-out",
                &show(live.speed, "readout-speed-value", "speed"),
            );
            dom::set_text(
                "step-length",
                &show(live.step_length, "readout-length-value", "length"),
            );
        }
        None => {
            dom::set_text("gait-status", &t("readout-no-start"));
            dom::set_attr("gait-status", "data-status", "none");
            dom::set_attr("gait-status", "data-failure", "");
            dom::set_text("phase", "–");
            dom::set_text("speed-out", "–");
            dom::set_text("step-length", "–");
        }
    }
    // The fixed point of the shown gait.
    match (&app.analysis, app.params) {
        // Nothing of the last parameters' analysis stays on screen.
        (None, Some(_)) => {
            dom::set_text("fp", &t("readout-searching"));
            dom::set_attr("fp", "data-stable", "pending");
            dom::set_text("eigen", "–");
            dom::set_text("stability", "–");
            dom::set_text("stability-words", "–");
            dom::set_text("fp-note", "");
            if let Some(e) = dom::document().get_element_by_id("stability") {
                e.set_class_name("");
            }
        }
        (None, None) => {
            dom::set_text("fp", &t("readout-invalid-params"));
            dom::set_attr("fp", "data-stable", "none");
            dom::set_text("eigen", "–");
            dom::set_text("stability", "–");
            dom::set_text("stability-words", "–");
            dom::set_text("fp-note", "");
            if let Some(e) = dom::document().get_element_by_id("stability") {
                e.set_class_name("");
            }
        }
        (Some(a), _) => {
            let gait = app.choices.gait;
            let of_gait: Vec<&FixedPointData> = a
                .fixed_points
                .iter()
                .filter(|r| r.fixed_point.gait == gait)
                .collect();
            // The stable one the run starts from, else the nearest to stability.
            let shown = nearest_to_stable(&of_gait);
            let others = of_gait.len();
            match shown {
                Some(&&FixedPointData {
                    fixed_point: ref fp,
                    summary,
                }) => {
                    let y = Number::fixed(fp.y, 4);
                    let text = match fp.dx {
                        Some(dx) => ta(
                            "readout-fp-walking",
                            Args::new().num("dx", Number::signed(dx, 4)).num("y", y),
                        ),
                        None => ta("readout-fp-running", Args::new().num("y", y)),
                    };
                    dom::set_text("fp", &text);
                    dom::set_attr(
                        "fp",
                        "data-stable",
                        if fp.stable { "true" } else { "false" },
                    );
                    dom::set_text(
                        "eigen",
                        &ta(
                            "readout-eigenvalues-value",
                            Args::new()
                                .str("list", fmt_eig(fp))
                                .num("max", Number::fixed(fp.max_abs_eigenvalue, 4)),
                        ),
                    );
                    dom::set_text(
                        "stability",
                        &t(if fp.stable {
                            "readout-stable"
                        } else {
                            "readout-unstable"
                        }),
                    );
                    // The same eigenvalues in words, as the CLI prints them.
                    dom::set_text(
                        "stability-words",
                        &tr(&bslip::words::stability(
                            &bslip::model::studies::stability::describe(fp),
                        )),
                    );
                    let cls = if fp.stable { "stable" } else { "unstable" };
                    if let Some(e) = dom::document().get_element_by_id("stability") {
                        e.set_class_name(cls);
                    }
                    // Only a stable fixed point is a steady state the model
                    // settles into; an unstable one is a periodic gait that
                    // perturbations carry it away from.
                    let yes = |b: bool| if b { "yes" } else { "no" };
                    let kind = ta(
                        "readout-gait-kind",
                        Args::new().str("stable", yes(fp.stable)),
                    );
                    let mut note = match summary {
                        Some(s) => ta(
                            "readout-gait-summary",
                            Args::new()
                                .str("kind", kind)
                                .num("speed", Number::fixed(s.speed, 3))
                                .num("step", Number::fixed(s.step_length, 3))
                                .num("peaks", Number::int(s.peaks as f64))
                                .str("symmetric", yes(s.symmetric))
                                .num("recovery", Number::fixed(s.recovery_percent, 0)),
                        ),
                        None => kind,
                    };
                    if fp.found_by == FoundBy::NewtonFromGuess {
                        note.push(' ');
                        let seeds = SearchConfig::default().seeds as f64;
                        note.push_str(&ta(
                            "readout-found-from-start",
                            Args::new().num("seeds", Number::int(seeds)),
                        ));
                    }
                    if others > 1 {
                        note.push(' ');
                        note.push_str(&ta(
                            "readout-fixed-points-count",
                            Args::new()
                                .num("count", Number::int(others as f64))
                                .str("gait", gait.as_str()),
                        ));
                    }
                    dom::set_text("fp-note", &note);
                }
                None => {
                    dom::set_text(
                        "fp",
                        &ta(
                            "readout-no-fixed-point",
                            Args::new().str("gait", gait.as_str()),
                        ),
                    );
                    dom::set_attr("fp", "data-stable", "none");
                    dom::set_text("eigen", "–");
                    dom::set_text("stability", &t("readout-no-periodic-gait"));
                    dom::set_text("stability-words", "–");
                    if let Some(e) = dom::document().get_element_by_id("stability") {
                        e.set_class_name("unstable");
                    }
                    dom::set_text("fp-note", "");
                }
            }
        }
    }
    if let Some(run) = &app.run {
        if let Origin::Apex(Some(why)) = &run.origin {
            let current = dom::by_id::<web_sys::Element>("fp-note")
                .text_content()
                .unwrap_or_default();
            let add = ta(
                "readout-started-from-apex",
                Args::new().str("reason", why.as_str()),
            );
            if !current.contains(&add) {
                dom::set_text("fp-note", &format!("{current} {add}"));
            }
        }
    }
    if let Some(text) = app.announce.take() {
        dom::set_text("live", &text);
    }
}
