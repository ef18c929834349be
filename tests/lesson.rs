//! Lesson files (`bslip::lesson`): the shipped paper lesson is valid, and
//! a broken file is refused with a message naming its line or field.

use bslip::lesson::{parse, MAX_SCENES};
use serde_json::json;

const PAPER: &str = include_str!("../www/lessons/paper.json");

#[test]
fn the_paper_lesson_has_six_scenes_citing_the_figures() {
    let l = parse(PAPER).unwrap();
    assert_eq!(l.scenes.len(), 6);
    for (i, s) in l.scenes.iter().enumerate() {
        assert!(
            (2..=4).contains(&s.text.len()),
            "scene {i}: {} sentences",
            s.text.len()
        );
        assert!(s.try_id.is_some() && s.question.ends_with('?'), "scene {i}");
        assert!(
            s.text
                .iter()
                .any(|p| p.contains("figure") || p.contains("appendix")),
            "scene {i} cites the paper"
        );
    }
    let preset = |i: usize| {
        l.scenes[i]
            .set
            .iter()
            .find(|(k, _)| k == "preset")
            .map(|(_, v)| v.as_str())
    };
    assert_eq!(
        [preset(1), preset(2), preset(5)],
        [Some("A"), Some("B"), Some("running")]
    );
    assert_eq!(l.scenes[4].panels.as_deref(), Some("controls,readouts,map"));
}

fn error(v: serde_json::Value) -> String {
    parse(&v.to_string()).unwrap_err()
}

fn scene() -> serde_json::Value {
    json!({"title": "t", "text": ["a."], "question": "q?"})
}

#[test]
fn broken_files_name_the_line_or_the_field() {
    let e = parse("{\n  \"lesson\": 1,\n  \"title\": \"x\"\n  \"scenes\": []\n}").unwrap_err();
    assert!(e.starts_with("not JSON: ") && e.contains("line 4"), "{e}");
    assert!(error(json!([1])).starts_with("the lesson file must be a JSON object"));
    assert!(
        error(json!({"lesson": 2, "title": "x", "scenes": [scene()]}))
            .starts_with("lesson: expected 1")
    );
    assert_eq!(
        error(json!({"lesson": 1, "scenes": [scene()]})),
        "title: missing"
    );
    assert!(error(json!({"lesson": 1, "title": "x", "scenes": []}))
        .starts_with("scenes: expected a list of 1 to"));
    let many: Vec<_> = (0..=MAX_SCENES).map(|_| scene()).collect();
    assert!(error(json!({"lesson": 1, "title": "x", "scenes": many})).starts_with("scenes:"));
    let with = |k: &str, v: serde_json::Value| {
        let mut s = scene();
        s[k] = v;
        error(json!({"lesson": 1, "title": "x", "scenes": [scene(), s]}))
    };
    assert_eq!(
        with("question", json!(3)),
        "scenes[1].question: expected a string"
    );
    assert!(with("text", json!([])).starts_with("scenes[1].text: expected a list"));
    assert!(with("text", json!(["ok", 5])).starts_with("scenes[1].text[1]: expected a sentence"));
    assert!(with("set", json!("alpha=70&mass=3"))
        .starts_with("scenes[1].set: unknown parameter \"mass\""));
    assert!(with("try", json!("<b>")).starts_with("scenes[1].try: expected an element id"));
    assert!(with("title", json!("  ")).starts_with("scenes[1].title: empty"));
    let ok = parse(&json!({"lesson": 1, "title": "x", "scenes": [{"title": "t", "set": "alpha=70&k=20000", "text": ["a"], "question": "q"}]}).to_string()).unwrap();
    assert_eq!(
        ok.scenes[0].set,
        vec![("alpha".into(), "70".into()), ("k".into(), "20000".into())]
    );
    assert_eq!(ok.scenes[0].panels, None);
}
