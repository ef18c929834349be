//! bslip's messages to the host page (`docs/embedding.md`), as JSON built
//! from the page's state: `bslip:state`, `bslip:fixed-point`, `bslip:apex`,
//! `bslip:gait`, `bslip:error`. The numbers are the model's, unrounded.

use super::super::app::App;
use super::super::config;
use super::super::run::status_text;
use crate::embed::message::VERSION;
use crate::model::maps::monitor::GaitStatus;
use crate::model::plant::events::Phase;
use crate::model::plant::hybrid::EventRecord;
use serde_json::{json, Map, Value};

/// A message of `kind` (`bslip:` added) with `fields`, the protocol's
/// version and, for a reply, the host's `id`.
pub fn message(kind: &str, fields: Value, id: Option<&Value>) -> Value {
    let mut m = match fields {
        Value::Object(m) => m,
        _ => Map::new(),
    };
    m.insert("type".into(), Value::String(format!("bslip:{kind}")));
    m.insert("version".into(), json!(VERSION));
    if let Some(id) = id {
        m.insert("id".into(), id.clone());
    }
    Value::Object(m)
}

/// The choices that `bslip:set` sets, in its units.
fn params(app: &App) -> Value {
    let c = &app.choices;
    json!({
        "alpha": c.alpha_deg, "k": c.stiffness, "energy": c.energy,
        "gait": c.gait.as_str(), "start": c.start.as_str(), "y": c.apex_y, "speed": c.speed,
    })
}

/// The stable fixed point of the shown gait (as `bslip fixed-points --json`
/// gives its `best`), or null.
pub fn fixed_point(app: &App) -> Value {
    match app.stable_fixed_point() {
        Some(fp) => json!({
            "gait": fp.gait.as_str(), "dx": fp.dx, "y": fp.y,
            "eigenvalues": fp.eigenvalues.iter().map(|l| [l.re, l.im]).collect::<Vec<_>>(),
            "max_abs_eigenvalue": fp.max_abs_eigenvalue, "stable": fp.stable,
        }),
        None => Value::Null,
    }
}

/// The `bslip:fixed-point` message: the parameters and their stable fixed
/// point (null when there is none, or while the search is running).
pub fn fixed_point_message(app: &App) -> Value {
    message(
        "fixed-point",
        json!({"params": params(app), "searching": app.analysis.is_none() && app.params.is_some(),
               "fixed_point": fixed_point(app)}),
        None,
    )
}

/// The gait as a short key (`pending`, `none`, `starting`, `walking`,
/// `running`, or the failure's code: `fell`, `took_off`, …) and a sentence.
pub fn gait_status(app: &App) -> (&'static str, String, Option<u32>) {
    match app.run.as_ref() {
        _ if app.pending_fixed_point() => ("pending", "waiting for the fixed point".into(), None),
        None => ("none", "no valid start".into(), None),
        Some(run) => {
            let st = run.tracker.status();
            let (key, steps) = match &st {
                GaitStatus::Starting => ("starting", 0),
                GaitStatus::Walking { steps } => ("walking", *steps),
                GaitStatus::Running { steps } => ("running", *steps),
                GaitStatus::Failed { failure, steps } => (failure.code(), *steps),
            };
            (key, status_text(&st), Some(steps))
        }
    }
}

/// The `bslip:gait` message.
pub fn gait_message(app: &App) -> Value {
    let (status, reason, steps) = gait_status(app);
    message(
        "gait",
        json!({"status": status, "reason": reason, "steps": steps}),
        None,
    )
}

/// The `bslip:apex` message of the apex `e`: time (s), Δx = x_COM − x_foot
/// of the stance leg (null in flight) and height y (m).
pub fn apex_message(e: &EventRecord) -> Value {
    let dx = match e.contacts.phase() {
        Phase::Single(l) => e.contacts.foot(l).map(|f| e.state.pos.x - f),
        _ => None,
    };
    message(
        "apex",
        json!({"t": e.time, "dx": dx, "y": e.state.pos.y}),
        None,
    )
}

/// The `bslip:state` reply.
pub fn state_message(app: &App, id: Option<&Value>) -> Value {
    let (status, reason, steps) = gait_status(app);
    let c = &app.choices;
    let panels: Option<Vec<&str>> = c.panels.map(|p| {
        config::PANELS
            .iter()
            .copied()
            .filter(|n| p.contains(n))
            .collect()
    });
    message(
        "state",
        json!({
            "params": params(app),
            "playing": app.is_playing(),
            "time": app.run.as_ref().map(|r| r.sim.time()),
            "gait_status": {"status": status, "reason": reason, "steps": steps},
            "searching": app.analysis.is_none() && app.params.is_some(),
            "fixed_point": fixed_point(app),
            "panels": panels,
            "theme": if c.projector { "projector" } else { "default" },
        }),
        id,
    )
}

/// The `bslip:error` reply: what was wrong (`message`), every notice, and
/// the `type` it was about.
pub fn error_message(
    message_text: &str,
    notices: &[String],
    about: Option<&str>,
    id: Option<&Value>,
) -> Value {
    message(
        "error",
        json!({"message": message_text, "notices": notices, "about": about}),
        id,
    )
}
