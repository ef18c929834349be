//! The embedding protocol's inbound messages (`bslip::embed::message`):
//! what is understood, what is refused, and what is clamped with a notice.

use bslip::embed::message::{depth, not_json, parse_text, Command, Parsed, MAX_BYTES, MAX_DEPTH};
use bslip::embed::Value;
use serde_json::json;

fn command(text: &str) -> (Command, Vec<String>) {
    match parse_text(text) {
        Parsed::Command(c) => (c.command, c.notices.iter().map(|n| n.to_string()).collect()),
        other => panic!("{text}: {other:?}"),
    }
}

fn rejected(text: &str) -> String {
    match parse_text(text) {
        Parsed::Rejected(r) => r.message,
        other => panic!("{text}: expected a rejection, got {other:?}"),
    }
}

#[test]
fn set_gives_the_url_pairs_in_order() {
    let (c, n) = command(
        r#"{"type":"bslip:set","params":{"alpha":69.5,"k":"14000","gait":"walking","y":0.97}}"#,
    );
    let pairs = |v: &[(&str, &str)]| {
        v.iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect::<Vec<_>>()
    };
    assert_eq!(
        c,
        Command::Set(pairs(&[
            ("alpha", "69.5"),
            ("k", "14000"),
            ("gait", "walking"),
            ("y", "0.97")
        ]))
    );
    assert!(n.is_empty());
    // A huge number stays short for the URL parser's clamp notice.
    let (c, _) = command(r#"{"type":"bslip:set","params":{"energy":1e308}}"#);
    assert_eq!(c, Command::Set(pairs(&[("energy", "1e+308")])));
}

#[test]
fn set_ignores_unknown_keys_and_odd_values_with_notices() {
    let (c, n) =
        command(r#"{"type":"bslip:set","params":{"alpha":{"x":1},"mass":3,"k":[1],"energy":800}}"#);
    assert_eq!(c, Command::Set(vec![("energy".into(), "800".into())]));
    assert_eq!(n.len(), 3, "{n:?}");
    assert!(
        n.iter()
            .any(|m| m.contains("params.mass") && m.contains("alpha, k, energy")),
        "{n:?}"
    );
    assert!(
        n.iter()
            .any(|m| m.contains("params.alpha: expected a number")),
        "{n:?}"
    );
    let long = "9".repeat(100);
    let (c, n) = command(&json!({"type": "bslip:set", "params": {"alpha": long}}).to_string());
    assert_eq!(c, Command::Set(vec![]));
    assert_eq!(n.len(), 1);
    assert!(
        rejected(r#"{"type":"bslip:set","params":5}"#).starts_with("params: expected an object")
    );
    assert!(rejected(r#"{"type":"bslip:set"}"#).starts_with("params:"));
}

#[test]
fn every_command_type_is_understood() {
    for (text, want) in [
        (r#"{"type":"bslip:play"}"#, Command::Play),
        (r#"{"type":"bslip:pause"}"#, Command::Pause),
        (r#"{"type":"bslip:reset"}"#, Command::Reset),
        (r#"{"type":"bslip:get","id":7}"#, Command::Get),
        (
            r#"{"type":"bslip:step"}"#,
            Command::Step { until_apex: false },
        ),
        (
            r#"{"type":"bslip:step","until":"apex"}"#,
            Command::Step { until_apex: true },
        ),
        (
            r#"{"type":"bslip:preset","name":"C"}"#,
            Command::Preset("C".into()),
        ),
        (
            r#"{"type":"bslip:theme","name":"projector"}"#,
            Command::Theme("projector".into()),
        ),
        (
            r#"{"type":"bslip:push","height":-0.005}"#,
            Command::Push(-0.005),
        ),
        (
            r#"{"type":"bslip:panels","list":["stage","plots"]}"#,
            Command::Panels(vec!["stage".into(), "plots".into()]),
        ),
        (
            r#"{"type":"bslip:panels","list":"stage, map"}"#,
            Command::Panels(vec!["stage".into(), "map".into()]),
        ),
    ] {
        assert_eq!(command(text).0, want, "{text}");
    }
}

#[test]
fn the_push_is_clamped_with_a_notice_and_must_be_a_number() {
    let (c, n) = command(r#"{"type":"bslip:push","height":3}"#);
    assert_eq!(c, Command::Push(0.05));
    assert_eq!(
        n,
        vec!["push height = 3 is outside -0.05–0.05 m: using 0.05".to_string()]
    );
    assert!(rejected(r#"{"type":"bslip:push","height":"1; alert(1)"}"#)
        .starts_with("height: expected a number"));
    assert!(rejected(r#"{"type":"bslip:push"}"#).starts_with("height:"));
}

#[test]
fn unknown_types_and_bad_fields_are_rejected_naming_them() {
    let m = rejected(r#"{"type":"bslip:explode","id":"a"}"#);
    assert!(
        m.starts_with("unknown type bslip:explode: expected bslip:set"),
        "{m}"
    );
    match parse_text(r#"{"type":"bslip:explode","id":"a"}"#) {
        Parsed::Rejected(r) => {
            assert_eq!(r.id, Some(Value::from("a")), "the id is echoed");
            assert_eq!(r.about.as_deref(), Some("bslip:explode"));
        }
        other => panic!("{other:?}"),
    }
    assert!(rejected(r#"{"type":"bslip:step","until":"forever"}"#).starts_with("until:"));
    assert!(rejected(r#"{"type":"bslip:preset","name":3}"#).starts_with("name: expected a string"));
    assert!(rejected(r#"{"type":"bslip:panels","list":[]}"#).starts_with("list:"));
    assert!(rejected(r#"{"type":"bslip:panels","list":[1]}"#).starts_with("list:"));
    assert!(rejected(r#"{"type":"bslip:get","id":{"a":1}}"#).starts_with("id:"));
    assert!(rejected(r#"{"type":"bslip:get","version":2}"#).starts_with("version:"));
    let huge = json!({"type": "bslip:set", "params": {"alpha": "x".repeat(MAX_BYTES)}}).to_string();
    assert!(rejected(&huge).starts_with("message too large"));
}

#[test]
fn other_messages_are_not_ours() {
    for text in [
        "\"hello\"",
        "42",
        "null",
        "not json",
        r#"{"type":"reveal:slidechanged"}"#,
        r#"{"kind":"bslip:set"}"#,
        r#"{"type":5}"#,
    ] {
        assert_eq!(parse_text(text), Parsed::NotOurs, "{text}");
    }
}

#[test]
fn bslips_own_outbound_messages_are_not_commands() {
    // A page that hears its own reports (or two embeds that hear each
    // other) must not answer them: a reply to a reply never ends.
    for ty in bslip::embed::message::OUTBOUND {
        let text = json!({"type": format!("bslip:{ty}"), "message": "x"}).to_string();
        assert_eq!(parse_text(&text), Parsed::NotOurs, "{text}");
    }
    // Still an unknown inbound type is refused.
    assert!(rejected(r#"{"type":"bslip:errors"}"#).contains("errors"));
}

/// `inner` wrapped in `levels` objects `{"a": …}`.
fn nested(levels: usize, inner: &str) -> String {
    format!("{}{inner}{}", "{\"a\":".repeat(levels), "}".repeat(levels))
}

#[test]
fn a_message_nested_too_deep_is_answered_naming_the_limit() {
    // serde_json stops reading at 128 levels: such a message was taken for
    // someone else's and got no reply. The type and id are read alone.
    for (levels, id) in [(200, r#""deep""#), (126, "7"), (1300, "[1]")] {
        let text = format!(
            r#"{{"type":"bslip:set","id":{id},"params":{}}}"#,
            nested(levels, "1")
        );
        assert!(text.len() <= MAX_BYTES, "{levels}");
        assert_eq!(depth(&text), levels + 1);
        let Parsed::Rejected(r) = parse_text(&text) else {
            panic!("{levels}: {:?}", parse_text(&text));
        };
        assert_eq!(r.about.as_deref(), Some("bslip:set"));
        assert_eq!(
            r.message,
            format!(
                "message nested {} levels deep: at most {MAX_DEPTH} levels of objects and arrays",
                levels + 1
            )
        );
        let want = bslip::embed::value::read(id).filter(|v| !v.is_array());
        assert_eq!(r.id, want, "{levels}");
    }
    // Deep arrays too; and the type after the deep part.
    let text = format!(
        r#"{{"list":{}{}, "type":"bslip:panels"}}"#,
        "[".repeat(300),
        "]".repeat(300)
    );
    assert!(rejected(&text).starts_with("message nested 301 levels deep"));
    // At the limit a message is read as always (its odd value ignored with a notice).
    let text = format!(
        r#"{{"type":"bslip:set","params":{{"energy":800,"alpha":{}}}}}"#,
        nested(MAX_DEPTH - 2, "1")
    );
    assert_eq!(depth(&text), MAX_DEPTH);
    let (c, n) = command(&text);
    assert_eq!(c, Command::Set(vec![("energy".into(), "800".into())]));
    assert_eq!(n.len(), 1, "{n:?}");
    // Someone else's deep message, or bslip's own outbound, stays unanswered.
    for ty in ["reveal:x", "bslip:error", "bslip:state"] {
        let text = format!(r#"{{"type":"{ty}","a":{}}}"#, nested(300, "1"));
        assert_eq!(parse_text(&text), Parsed::NotOurs, "{ty}");
    }
    let text = format!(r#"{{"type":{}}}"#, nested(300, "1"));
    assert_eq!(parse_text(&text), Parsed::NotOurs);
}

#[test]
fn depth_counts_brackets_outside_strings() {
    for (text, want) in [
        ("1", 0),
        ("\"{[\"", 0),
        ("{}", 1),
        ("[[],[[]]]", 3),
        (r#"{"a":"\"{{{","b":[{}]}"#, 3),
        (r#"{"a":"\\","b":{}}"#, 2),
    ] {
        assert_eq!(depth(text), want, "{text}");
    }
}

#[test]
fn a_message_that_is_no_json_is_answered_if_ours() {
    // The page's listener could not write the data as JSON (a cycle): only
    // its type was read.
    let Parsed::Rejected(r) = not_json(Some("bslip:set")) else {
        panic!("ours");
    };
    assert_eq!(r.about.as_deref(), Some("bslip:set"));
    assert!(
        r.message.contains("cannot be written as JSON"),
        "{}",
        r.message
    );
    for ty in [None, Some("reveal:x"), Some("bslip:error")] {
        assert_eq!(not_json(ty), Parsed::NotOurs, "{ty:?}");
    }
}
