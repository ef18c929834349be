//! bslip's messages to the host page (`docs/embedding.md`), built from the
//! page's state as plain JS objects: `bslip:state`, `bslip:fixed-point`,
//! `bslip:apex`, `bslip:gait`, `bslip:error` (and `ready`, `resize`,
//! `escape`). The numbers are the model's, unrounded. (Objects are set
//! field by field rather than through serde: far less code in the wasm.)

use crate::state::app::App;
use crate::state::run::status_text_en;
use bslip::embed::message::VERSION;
use bslip::embed::Value;
use bslip::model::maps::monitor::GaitStatus;
use bslip::model::plant::events::Phase;
use bslip::model::plant::hybrid::EventRecord;
use js_sys::{Array, Object, Reflect};
use wasm_bindgen::JsValue;

/// A JS object under construction.
pub struct Obj(Object);

impl Obj {
    /// An empty object.
    fn new() -> Obj {
        Obj(Object::new())
    }

    /// A message of `kind` (`bslip:` added) with the protocol's version.
    pub fn message(kind: &str) -> Obj {
        Obj::new()
            .str("type", &["bslip:", kind].concat())
            .num("version", VERSION as f64)
    }

    /// Sets `key` to `v`.
    pub fn set(self, key: &str, v: &JsValue) -> Obj {
        let _ = Reflect::set(&self.0, &JsValue::from_str(key), v);
        self
    }

    /// Sets `key` to the number `v`.
    pub fn num(self, key: &str, v: f64) -> Obj {
        self.set(key, &JsValue::from_f64(v))
    }

    /// Sets `key` to `v` or null.
    pub fn opt(self, key: &str, v: Option<f64>) -> Obj {
        self.set(key, &v.map_or(JsValue::NULL, JsValue::from_f64))
    }

    /// Sets `key` to the string `v`.
    pub fn str(self, key: &str, v: &str) -> Obj {
        self.set(key, &JsValue::from_str(v))
    }

    /// Sets `key` to the boolean `v`.
    pub fn bool(self, key: &str, v: bool) -> Obj {
        self.set(key, &JsValue::from_bool(v))
    }

    /// Sets `id` to the host's id (a string or a number), if any.
    pub fn id(self, id: Option<&Value>) -> Obj {
        match id {
            Some(Value::String(s)) => self.str("id", s),
            Some(Value::Number(n)) => self.opt("id", n.as_f64()),
            _ => self,
        }
    }

    /// The object.
    pub fn done(self) -> JsValue {
        self.0.into()
    }
}

fn strings<'a>(items: impl IntoIterator<Item = &'a str>) -> JsValue {
    items
        .into_iter()
        .map(JsValue::from_str)
        .collect::<Array>()
        .into()
}

/// The choices that `bslip:set` sets, in its units.
fn params(app: &App) -> JsValue {
    let c = &app.choices;
    Obj::new()
        .num("alpha", c.alpha_deg)
        .num("k", c.stiffness)
        .num("energy", c.energy)
        .str("gait", c.gait.as_str())
        .str("start", c.start.as_str())
        .num("y", c.apex_y)
        .num("speed", c.speed)
        .done()
}

/// The stable fixed point of the shown gait (as `bslip fixed-points --json`
/// gives its `best`), or null.
fn fixed_point(app: &App) -> JsValue {
    let Some(fp) = app.stable_fixed_point() else {
        return JsValue::NULL;
    };
    let eig: Array = fp
        .eigenvalues
        .iter()
        .map(|l| JsValue::from(Array::of2(&l.re.into(), &l.im.into())))
        .collect();
    Obj::new()
        .str("gait", fp.gait.as_str())
        .opt("dx", fp.dx)
        .num("y", fp.y)
        .set("eigenvalues", &eig)
        .num("max_abs_eigenvalue", fp.max_abs_eigenvalue)
        .bool("stable", fp.stable)
        .done()
}

fn searching(app: &App) -> bool {
    app.analysis.is_none() && app.params.is_some()
}

/// The `bslip:fixed-point` message: the parameters and their stable fixed
/// point (null when there is none, or while the search is running).
pub fn fixed_point_message(app: &App) -> JsValue {
    Obj::message("fixed-point")
        .set("params", &params(app))
        .bool("searching", searching(app))
        .set("fixed_point", &fixed_point(app))
        .done()
}

/// The gait as a short key (`pending`, `none`, `starting`, `walking`,
/// `running`, or the failure's code: `fell`, `took_off`, …), a sentence
/// and the steps completed.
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
            (key, status_text_en(&st), Some(steps))
        }
    }
}

fn gait_fields(o: Obj, app: &App) -> Obj {
    let (status, reason, steps) = gait_status(app);
    o.str("status", status)
        .str("reason", &reason)
        .opt("steps", steps.map(f64::from))
}

/// The `bslip:gait` message.
pub fn gait_message(app: &App) -> JsValue {
    gait_fields(Obj::message("gait"), app).done()
}

/// The `bslip:apex` message of the apex `e`: time (s), Δx = x_COM − x_foot
/// of the stance leg (null in flight) and height y (m).
pub fn apex_message(e: &EventRecord) -> JsValue {
    let dx = match e.contacts.phase() {
        Phase::Single(l) => e.contacts.foot(l).map(|f| e.state.pos.x - f),
        _ => None,
    };
    Obj::message("apex")
        .num("t", e.time)
        .opt("dx", dx)
        .num("y", e.state.pos.y)
        .done()
}

/// The `bslip:state` reply.
pub fn state_message(app: &App, id: Option<&Value>) -> JsValue {
    let c = &app.choices;
    let panels = c.panels.map_or(JsValue::NULL, |p| {
        strings(
            crate::state::choices::PANELS
                .iter()
                .copied()
                .filter(|n| p.contains(n)),
        )
    });
    Obj::message("state")
        .id(id)
        .set("params", &params(app))
        .bool("playing", app.is_playing())
        .opt("time", app.run.as_ref().map(|r| r.sim.time()))
        .set("gait_status", &gait_fields(Obj::new(), app).done())
        .bool("searching", searching(app))
        .set("fixed_point", &fixed_point(app))
        .set("panels", &panels)
        .str("theme", if c.projector { "projector" } else { "default" })
        .done()
}

/// The `bslip:error` reply: what was wrong (`message`), every notice, and
/// the `type` it was about.
pub fn error_message(
    message: &str,
    notices: &[String],
    about: Option<&str>,
    id: Option<&Value>,
) -> JsValue {
    Obj::message("error")
        .id(id)
        .str("message", message)
        .set("notices", &strings(notices.iter().map(String::as_str)))
        .set("about", &about.map_or(JsValue::NULL, JsValue::from_str))
        .done()
}
