//! The embedding messages' JSON reader (`bslip::embed::value`) against an
//! independent one, serde_json (the CLI's, natively): the same value for
//! every text both accept, and both refuse the same texts.

use bslip::embed::value::{compact, read, read_nested, Map, Value};

/// serde_json's value as ours (objects in the order written: the native
/// serde_json keeps it, `preserve_order`).
fn ours(v: &serde_json::Value) -> Value {
    use serde_json::Value as J;
    match v {
        J::Null => Value::Null,
        J::Bool(b) => Value::Bool(*b),
        J::Number(n) => Value::from(n.as_f64().unwrap()),
        J::String(s) => Value::from(s.as_str()),
        J::Array(a) => Value::Array(a.iter().map(ours).collect()),
        J::Object(o) => {
            let mut m = Map::new();
            for (k, v) in o {
                m.insert(k.clone(), ours(v));
            }
            Value::Object(m)
        }
    }
}

const TEXTS: [&str; 44] = [
    "null",
    " true ",
    "false",
    "0",
    "-0",
    "12",
    "-3.25e-2",
    "1E+3",
    "1e308",
    "4.9e-324",
    "9007199254740993",
    r#""""#,
    r#""a\"b\\c\/d\b\f\n\r\t""#,
    r#""\u00e9\u20AC""#,
    r#""\ud83d\ude00 smile""#,
    "\"é — ü\"",
    "[]",
    "{}",
    "[1,[2,[3,{}]],\"x\"]",
    r#"{"type":"bslip:set","params":{"alpha":69.5,"k":"14000"},"id":7}"#,
    r#"{ "b" : 1 , "a" : [ ] }"#,
    r#"{"a":1,"b":2,"a":3}"#,
    // Refused by both:
    "",
    "nul",
    "truex",
    "01",
    "1.",
    ".5",
    "-",
    "+1",
    "1e",
    "1e400",
    "-1e400",
    "0x10",
    r#""\ud800""#,
    r#""\udc00\ud800""#,
    r#""\x""#,
    "\"a\tb\"",
    r#""abc"#,
    "[1,]",
    r#"{"a":1,}"#,
    r#"{"a" 1}"#,
    "[1] 2",
    "{1:2}",
];

#[test]
fn the_reader_agrees_with_serde_json() {
    let mut accepted = 0;
    for text in TEXTS {
        let want = serde_json::from_str::<serde_json::Value>(text).ok();
        assert_eq!(read(text), want.as_ref().map(ours), "{text:?}");
        accepted += usize::from(want.is_some());
    }
    // The table holds both kinds.
    assert_eq!(accepted, 22);
}

#[test]
fn read_nested_skips_deep_contents_and_still_checks_them() {
    let deep = format!(
        r#"{{"type":"bslip:set","params":{}1{},"id":"q"}}"#,
        "[{\"a\":".repeat(2000),
        "}]".repeat(2000)
    );
    let v = read_nested(&deep, 1).expect("read");
    assert_eq!(v.get("type").and_then(Value::as_str), Some("bslip:set"));
    assert_eq!(v.get("id").and_then(Value::as_str), Some("q"));
    assert!(v.get("params").unwrap().is_null(), "skipped");
    // The shallow parts read as a whole reading gives them.
    for text in TEXTS {
        let (whole, head) = (read(text), read_nested(text, 1));
        assert_eq!(whole.is_some(), head.is_some(), "{text}");
        if let (Some(Value::Object(w)), Some(Value::Object(h))) = (&whole, &head) {
            for (k, v) in w {
                let want = if v.is_object() || v.is_array() {
                    &Value::Null
                } else {
                    v
                };
                assert_eq!(h.get(k), Some(want), "{text}: {k}");
            }
        }
    }
    // Broken JSON deep inside is refused as serde_json refuses it.
    for broken in [
        deep.replacen("\"a\":", "\"a\" ", 1500),
        deep.replacen(":1}", ":1,}", 1),
        deep.replacen("]", "}", 1),
        deep.replace(r#","id":"q"}"#, r#","id":"q""#),
    ] {
        assert!(read_nested(&broken, 1).is_none(), "{}", &broken[..40]);
    }
}

#[test]
fn numbers_are_written_compactly_and_read_back() {
    for (v, want) in [
        (14000.0, "14000"),
        (69.5, "69.5"),
        (0.0, "0"),
        (-0.05, "-0.05"),
        (1e308, "1e+308"),
        (-2.5e20, "-2.5e+20"),
        (1e-7, "1e-7"),
    ] {
        assert_eq!(compact(v), want);
    }
    let mut x = 1.234_567_890_123_456_7e-300;
    while x < 1e300 {
        for v in [x, -x, x / 3.0] {
            let s = compact(v);
            assert_eq!(s.parse::<f64>(), Ok(v), "{s}");
            assert!(s.len() <= 24, "{s}");
        }
        x *= 1234.5;
    }
}
