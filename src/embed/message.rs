//! The host's messages to bslip (`docs/embedding.md`): a JSON object with
//! a `type` that starts with `bslip:`, parsed into a typed [`Command`].
//!
//! Everything here is untrusted input. A value is only ever a number or a
//! short string handed on for validation (the parameters go through the
//! page's URL parser, with its ranges, clamping and notices); nothing is
//! evaluated, and a message that is not understood is an [`Rejected`] with
//! a sentence naming the field and what is allowed.

pub use super::value::compact;
use super::value::{self, Map, Value};

/// The protocol's version, sent in `bslip:ready` and accepted in `version`.
pub const VERSION: u64 = 1;

/// The keys of `bslip:set`'s `params`, as in the page's URL.
pub const SET_KEYS: [&str; 8] = [
    "alpha", "k", "energy", "gait", "start", "y", "speed", "lang",
];

/// The largest push (m) either way: a push moves the next apex by at most this.
pub const MAX_PUSH: f64 = 0.05;

/// The longest string value accepted (characters).
pub const MAX_TEXT: usize = 64;

/// The longest message accepted (bytes of its JSON).
pub const MAX_BYTES: usize = 8192;

/// The deepest nesting of objects and arrays accepted (a command's own is
/// at most 2: the message, its `params` or `list`).
pub const MAX_DEPTH: usize = 16;

/// What the host asks.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// `bslip:set`: the parameters as the URL's query pairs, in order.
    Set(Vec<(String, String)>),
    /// `bslip:preset` `{name}`.
    Preset(String),
    /// `bslip:play`.
    Play,
    /// `bslip:pause`.
    Pause,
    /// `bslip:reset`.
    Reset,
    /// `bslip:step` `{until: "event" | "apex"}`.
    Step {
        /// To the next apex (else to the next event).
        until_apex: bool,
    },
    /// `bslip:push` `{height}` (m), within ±[`MAX_PUSH`].
    Push(f64),
    /// `bslip:panels` `{list}`: panel names, as in `panels=`.
    Panels(Vec<String>),
    /// `bslip:theme` `{name}`: `projector` or `default`.
    Theme(String),
    /// `bslip:get`: answered by `bslip:state`.
    Get,
}

/// A message understood: its command, the `id` to echo in the reply, and
/// notices about parts that were ignored or clamped.
#[derive(Clone, Debug, PartialEq)]
pub struct Inbound {
    /// The host's `id` (a short string or a number), echoed in replies.
    pub id: Option<Value>,
    /// What to do.
    pub command: Command,
    /// Parts ignored or clamped.
    pub notices: Vec<HostNotice>,
}

/// A part of a message that was ignored or clamped (its English words by
/// `Display`; the page says it in its own language).
#[derive(Clone, Debug, PartialEq)]
pub enum HostNotice {
    /// A key of `params` that is not one of `allowed`.
    UnknownParam {
        /// The key (at most a few dozen characters of it).
        key: String,
        /// The keys allowed, listed.
        allowed: String,
    },
    /// A value of `params` that is neither a number nor a short string.
    ParamType {
        /// Its key.
        key: String,
    },
    /// A push height outside `allowed`, clamped to `using`.
    PushOutside {
        /// The height asked for (m).
        value: String,
        /// The range (m).
        allowed: String,
        /// The height used (m).
        using: String,
    },
}

impl std::fmt::Display for HostNotice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            HostNotice::UnknownParam { key, allowed } => {
                write!(f, "ignored params.{key}: expected one of {allowed}")
            }
            HostNotice::ParamType { key } => {
                write!(
                    f,
                    "ignored params.{key}: expected a number or a short string"
                )
            }
            HostNotice::PushOutside {
                value,
                allowed,
                using,
            } => write!(
                f,
                "push height = {value} is outside {allowed}: using {using}"
            ),
        }
    }
}

/// A `bslip:` message that cannot be carried out.
#[derive(Clone, Debug, PartialEq)]
pub struct Rejected {
    /// The host's `id`, if it was valid.
    pub id: Option<Value>,
    /// The message's `type`, if it was a string.
    pub about: Option<String>,
    /// Why, naming the field and what is allowed.
    pub message: String,
}

/// The types bslip sends (docs/embedding.md): never commands.
pub const OUTBOUND: [&str; 8] = [
    "ready",
    "state",
    "fixed-point",
    "apex",
    "gait",
    "resize",
    "error",
    "escape",
];

/// The outcome of reading one message.
#[derive(Clone, Debug, PartialEq)]
pub enum Parsed {
    /// Not a message to bslip: no `type` starting with `bslip:` (someone
    /// else's), or one of bslip's own outbound types ([`OUTBOUND`]: a reply
    /// or report, e.g. the page's own `bslip:error` seen by its own
    /// listener). Ignored without a reply, so no two listeners answer each
    /// other's errors forever.
    NotOurs,
    /// A command to carry out.
    Command(Inbound),
    /// A bslip message that cannot be carried out: answered by `bslip:error`.
    Rejected(Rejected),
}

/// Reads the message `text` (JSON, as `JSON.stringify` gives it).
pub fn parse_text(text: &str) -> Parsed {
    if text.len() > MAX_BYTES {
        // Too large to be ours; say so only if it claims to be.
        if text.contains("\"bslip:") {
            return Parsed::Rejected(Rejected {
                id: None,
                about: None,
                message: format!("message too large: at most {MAX_BYTES} bytes"),
            });
        }
        return Parsed::NotOurs;
    }
    let depth = depth(text);
    if depth > MAX_DEPTH {
        // Too deep to read as a whole (a reader would stop at some depth,
        // as serde_json does at 128 levels); its type and id are read alone,
        // the rest checked and skipped.
        let head = value::read_nested(text, 1);
        let field = |key| head.as_ref().and_then(|h| h.get(key));
        return match field("type").and_then(Value::as_str) {
            Some(ty) if ours(ty).is_some() => Parsed::Rejected(Rejected {
                id: field("id").and_then(valid_id),
                about: Some(short(ty)),
                message: format!(
                    "message nested {depth} levels deep: at most {MAX_DEPTH} levels of objects and arrays"
                ),
            }),
            _ => Parsed::NotOurs,
        };
    }
    match value::read(text) {
        Some(v) => parse(&v),
        None => Parsed::NotOurs,
    }
}

/// A message that cannot be written as JSON (a cycle; too deep for the
/// browser's `JSON.stringify`), of which only the `type` could be read:
/// ours is answered, someone else's ignored.
pub fn not_json(ty: Option<&str>) -> Parsed {
    match ty {
        Some(ty) if ours(ty).is_some() => Parsed::Rejected(Rejected {
            id: None,
            about: Some(short(ty)),
            message: "message is not plain data: it cannot be written as JSON (a cycle, or nested too deep)".into(),
        }),
        _ => Parsed::NotOurs,
    }
}

/// The nesting depth of the objects and arrays of JSON `text` (brackets
/// outside strings; 0 for a number).
pub fn depth(text: &str) -> usize {
    let (mut depth, mut deepest) = (0usize, 0usize);
    let (mut in_string, mut escaped) = (false, false);
    for b in text.bytes() {
        if in_string {
            match b {
                _ if escaped => escaped = false,
                b'\\' => escaped = true,
                b'"' => in_string = false,
                _ => {}
            }
            continue;
        }
        match b {
            b'"' => in_string = true,
            b'{' | b'[' => {
                depth += 1;
                deepest = deepest.max(depth);
            }
            b'}' | b']' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    deepest
}

/// The command name of a `type` that is bslip's and not one of its own
/// outbound types.
fn ours(ty: &str) -> Option<&str> {
    ty.strip_prefix("bslip:")
        .filter(|name| !OUTBOUND.contains(name))
}

/// An `id` as the protocol accepts it: a number or a string of at most
/// [`MAX_TEXT`] characters.
fn valid_id(v: &Value) -> Option<Value> {
    match v {
        Value::String(s) if s.chars().count() <= MAX_TEXT => Some(v.clone()),
        Value::Number(n) if n.as_f64().is_some_and(f64::is_finite) => Some(v.clone()),
        _ => None,
    }
}

/// Reads the message `v`.
pub fn parse(v: &Value) -> Parsed {
    let Some(obj) = v.as_object() else {
        return Parsed::NotOurs;
    };
    let Some(ty) = obj.get("type").and_then(Value::as_str) else {
        return Parsed::NotOurs;
    };
    let Some(name) = ours(ty) else {
        return Parsed::NotOurs;
    };
    let about = Some(short(ty));
    let reject = |id: Option<Value>, message: String| {
        Parsed::Rejected(Rejected {
            id,
            about: about.clone(),
            message,
        })
    };
    let id = match obj.get("id") {
        None | Some(Value::Null) => None,
        Some(v) => match valid_id(v) {
            Some(id) => Some(id),
            None => {
                return reject(
                    None,
                    format!("id: expected a number or a string of at most {MAX_TEXT} characters"),
                )
            }
        },
    };
    match obj.get("version") {
        None => {}
        Some(Value::Number(n)) if n.as_u64() == Some(VERSION) => {}
        Some(_) => return reject(id, format!("version: this page speaks version {VERSION}")),
    }
    let mut notices = Vec::new();
    let command = match command(name, obj, &mut notices) {
        Ok(c) => c,
        Err(message) => return reject(id, message),
    };
    Parsed::Command(Inbound {
        id,
        command,
        notices,
    })
}

/// At most [`MAX_TEXT`] characters of `s`, for messages about it.
fn short(s: &str) -> String {
    s.chars().take(MAX_TEXT).collect()
}

/// The string field `key`, at most [`MAX_TEXT`] characters.
fn text(obj: &Map<String, Value>, key: &str, what: &str) -> Result<String, String> {
    match obj.get(key) {
        Some(Value::String(s)) if s.chars().count() <= MAX_TEXT => Ok(s.clone()),
        Some(Value::String(_)) => Err(format!("{key}: too long (at most {MAX_TEXT} characters)")),
        Some(_) => Err(format!("{key}: expected a string ({what})")),
        None => Err(format!("missing {key} ({what})")),
    }
}

fn command(
    name: &str,
    obj: &Map<String, Value>,
    notices: &mut Vec<HostNotice>,
) -> Result<Command, String> {
    Ok(match name {
        "set" => Command::Set(set_pairs(obj.get("params"), notices)?),
        "preset" => Command::Preset(text(obj, "name", "A, B, C or running")?),
        "play" => Command::Play,
        "pause" => Command::Pause,
        "reset" => Command::Reset,
        "get" => Command::Get,
        "step" => match obj.get("until") {
            None => Command::Step { until_apex: false },
            Some(Value::String(s)) if s == "event" => Command::Step { until_apex: false },
            Some(Value::String(s)) if s == "apex" => Command::Step { until_apex: true },
            Some(_) => return Err("until: expected \"event\" or \"apex\"".into()),
        },
        "push" => Command::Push(push_height(obj.get("height"), notices)?),
        "panels" => Command::Panels(panel_list(obj.get("list"))?),
        "theme" => Command::Theme(text(obj, "name", "projector or default")?),
        _ => {
            return Err(format!(
                "unknown type bslip:{}: expected bslip:set, preset, play, pause, reset, step, push, panels, theme or get",
                short(name)
            ))
        }
    })
}

/// `params` as query pairs: numbers written compactly, short strings as
/// they are; unknown keys and other values are ignored with a notice.
fn set_pairs(
    params: Option<&Value>,
    notices: &mut Vec<HostNotice>,
) -> Result<Vec<(String, String)>, String> {
    let allowed = SET_KEYS.join(", ");
    let Some(params) = params.and_then(Value::as_object) else {
        return Err(format!("params: expected an object with any of {allowed}"));
    };
    let mut pairs = Vec::new();
    for (key, v) in params {
        let Some(key) = SET_KEYS.iter().find(|k| **k == key) else {
            notices.push(HostNotice::UnknownParam {
                key: short(key),
                allowed: allowed.clone(),
            });
            continue;
        };
        match v {
            Value::Number(n) => pairs.push((key.to_string(), n.to_string())),
            Value::String(s) if s.chars().count() <= MAX_TEXT => {
                pairs.push((key.to_string(), s.clone()))
            }
            _ => notices.push(HostNotice::ParamType {
                key: key.to_string(),
            }),
        }
    }
    Ok(pairs)
}

/// The push height (m), clamped to ±[`MAX_PUSH`] with a notice.
fn push_height(v: Option<&Value>, notices: &mut Vec<HostNotice>) -> Result<f64, String> {
    let range = format!("{}–{} m", compact(-MAX_PUSH), compact(MAX_PUSH));
    // A number too large for a float (1e309) fails here as a string would.
    let h = v
        .and_then(Value::as_f64)
        .filter(|h| h.is_finite())
        .ok_or_else(|| format!("height: expected a number of metres ({range})"))?;
    if h.abs() > MAX_PUSH {
        let c = h.clamp(-MAX_PUSH, MAX_PUSH);
        notices.push(HostNotice::PushOutside {
            value: compact(h),
            allowed: range,
            using: compact(c),
        });
        return Ok(c);
    }
    Ok(h)
}

/// The panel names: an array of strings or one comma-separated string.
fn panel_list(v: Option<&Value>) -> Result<Vec<String>, String> {
    const WHAT: &str = "list: expected panel names, e.g. [\"stage\", \"plots\"]";
    let names: Vec<String> = match v {
        Some(Value::String(s)) if s.len() <= 4 * MAX_TEXT => {
            s.split(',').map(|x| x.trim().to_string()).collect()
        }
        Some(Value::Array(a)) if a.len() <= 16 => a
            .iter()
            .map(|x| {
                x.as_str()
                    .filter(|s| s.len() <= MAX_TEXT)
                    .map(str::to_string)
            })
            .collect::<Option<_>>()
            .ok_or(WHAT)?,
        _ => return Err(WHAT.into()),
    };
    let names: Vec<String> = names.into_iter().filter(|n| !n.is_empty()).collect();
    if names.is_empty() {
        return Err(WHAT.into());
    }
    Ok(names)
}
