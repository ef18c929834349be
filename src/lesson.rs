//! Guided lessons: a sequence of scenes, as data (a JSON lesson file such
//! as `www/lessons/paper.json`), parsed and checked here. Pure (no DOM, no
//! physics), for native and wasm32; the page shows them (`web::lesson`).
//!
//! A scene sets the page's URL parameters (`set`, the same parser and
//! clamping as a link) and its panels, says two to four sentences, names
//! the control to try (an element id of the page) and asks one question.
//! A bad file is refused with a message naming the line (JSON syntax) or
//! the field (`scenes[3].question: …`).

use serde_json::{Map, Value};

/// The lesson file format's version (`"lesson": 1`).
pub const FORMAT: u64 = 1;

/// The URL parameters a scene may set (as in the page's URL).
pub const SET_KEYS: [&str; 10] = [
    "alpha", "k", "energy", "gait", "start", "y", "speed", "preset", "autoplay", "theme",
];

/// The most scenes in a lesson.
pub const MAX_SCENES: usize = 30;

/// The most sentences (paragraphs) of a scene's text.
pub const MAX_PARAGRAPHS: usize = 6;

/// The longest string (characters).
pub const MAX_TEXT: usize = 800;

/// A lesson: a title and its scenes.
#[derive(Clone, Debug, PartialEq)]
pub struct Lesson {
    /// Its title.
    pub title: String,
    /// Its scenes, in order (at least one).
    pub scenes: Vec<Scene>,
}

/// One scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Its title.
    pub title: String,
    /// URL parameters to apply, in order.
    pub set: Vec<(String, String)>,
    /// The panels to show (`panels=` names; None: all).
    pub panels: Option<String>,
    /// Its paragraphs.
    pub text: Vec<String>,
    /// The id of the control to try, if any.
    pub try_id: Option<String>,
    /// What to try, in words (the control's label).
    pub try_text: Option<String>,
    /// The question to the class.
    pub question: String,
}

/// Parses the lesson file `text`; the error names the line or the field.
pub fn parse(text: &str) -> Result<Lesson, String> {
    if text.len() > 200_000 {
        return Err("the lesson file is larger than 200 kB".into());
    }
    let v: Value = serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))?;
    let obj = v.as_object().ok_or(
        "the lesson file must be a JSON object {\"lesson\": 1, \"title\": …, \"scenes\": […]}",
    )?;
    match obj.get("lesson").and_then(Value::as_u64) {
        Some(FORMAT) => {}
        _ => {
            return Err(format!(
                "lesson: expected {FORMAT} (the file format's version)"
            ))
        }
    }
    let title = string(obj, "title", "title")?;
    let scenes = match obj.get("scenes") {
        Some(Value::Array(a)) if !a.is_empty() && a.len() <= MAX_SCENES => a,
        _ => {
            return Err(format!(
                "scenes: expected a list of 1 to {MAX_SCENES} scenes"
            ))
        }
    };
    let scenes = scenes
        .iter()
        .enumerate()
        .map(|(i, s)| scene(s, &format!("scenes[{i}]")))
        .collect::<Result<_, _>>()?;
    Ok(Lesson { title, scenes })
}

/// The string `obj[key]`, at most [`MAX_TEXT`] characters; `at` names it.
fn string(obj: &Map<String, Value>, key: &str, at: &str) -> Result<String, String> {
    match obj.get(key) {
        Some(Value::String(s)) if s.trim().is_empty() => Err(format!("{at}: empty")),
        Some(Value::String(s)) if s.chars().count() <= MAX_TEXT => Ok(s.clone()),
        Some(Value::String(_)) => Err(format!("{at}: longer than {MAX_TEXT} characters")),
        Some(_) => Err(format!("{at}: expected a string")),
        None => Err(format!("{at}: missing")),
    }
}

fn optional(obj: &Map<String, Value>, key: &str, at: &str) -> Result<Option<String>, String> {
    match obj.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(_) => string(obj, key, at).map(Some),
    }
}

fn scene(v: &Value, at: &str) -> Result<Scene, String> {
    let obj = v
        .as_object()
        .ok_or_else(|| format!("{at}: expected an object"))?;
    let title = string(obj, "title", &format!("{at}.title"))?;
    let set = match optional(obj, "set", &format!("{at}.set"))? {
        Some(q) => query(&q, &format!("{at}.set"))?,
        None => Vec::new(),
    };
    let panels = optional(obj, "panels", &format!("{at}.panels"))?;
    let text = match obj.get("text") {
        Some(Value::Array(a)) if !a.is_empty() && a.len() <= MAX_PARAGRAPHS => a
            .iter()
            .enumerate()
            .map(|(j, p)| match p {
                Value::String(s) if !s.trim().is_empty() && s.chars().count() <= MAX_TEXT => {
                    Ok(s.clone())
                }
                _ => Err(format!(
                    "{at}.text[{j}]: expected a sentence of at most {MAX_TEXT} characters"
                )),
            })
            .collect::<Result<_, _>>()?,
        _ => {
            return Err(format!(
                "{at}.text: expected a list of 1 to {MAX_PARAGRAPHS} paragraphs"
            ))
        }
    };
    let try_id = optional(obj, "try", &format!("{at}.try"))?;
    if let Some(id) = &try_id {
        let ok = id.len() <= 40
            && id
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-');
        if !ok {
            return Err(format!(
                "{at}.try: expected an element id (a-z, 0-9, -), e.g. \"push\""
            ));
        }
    }
    let try_text = optional(obj, "try_text", &format!("{at}.try_text"))?;
    let question = string(obj, "question", &format!("{at}.question"))?;
    Ok(Scene {
        title,
        set,
        panels,
        text,
        try_id,
        try_text,
        question,
    })
}

/// `a=1&b=x` as pairs (no percent-encoding: plain names and numbers).
fn query(q: &str, at: &str) -> Result<Vec<(String, String)>, String> {
    q.split('&')
        .filter(|p| !p.is_empty())
        .map(|p| {
            let (k, v) = p.split_once('=').unwrap_or((p, ""));
            if SET_KEYS.contains(&k) {
                Ok((k.to_string(), v.to_string()))
            } else {
                Err(format!(
                    "{at}: unknown parameter {:?} (allowed: {})",
                    k.chars().take(40).collect::<String>(),
                    SET_KEYS.join(", ")
                ))
            }
        })
        .collect()
}
