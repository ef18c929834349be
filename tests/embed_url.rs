//! The URL as an embedding host writes it (`bslip::embed::url`): a repeated
//! key counts once, with its last value; `origin=` compares as browsers
//! compare origins (scheme and host without regard to case).

use bslip::embed::url::{last_wins, origin, same_origin};

/// Query pairs.
type Pairs = &'static [(&'static str, &'static str)];

#[test]
fn a_repeated_key_counts_once_with_its_last_value() {
    let cases: [(Pairs, Pairs); 5] = [
        (&[], &[]),
        (&[("alpha", "60")], &[("alpha", "60")]),
        (
            &[("alpha", "60"), ("k", "9000"), ("alpha", "70")],
            &[("k", "9000"), ("alpha", "70")],
        ),
        // An ignored last value: the earlier ones do not count either.
        (
            &[
                ("preset", "A"),
                ("preset", "zz"),
                ("scene", "2"),
                ("scene", "4"),
            ],
            &[("preset", "zz"), ("scene", "4")],
        ),
        (
            &[
                ("origin", "http://a"),
                ("x", ""),
                ("origin", "http://b"),
                ("x", "1"),
            ],
            &[("origin", "http://b"), ("x", "1")],
        ),
    ];
    for (given, want) in cases {
        let got = last_wins(given.to_vec());
        assert_eq!(got, want.to_vec(), "{given:?}");
        // Invariants: every key once; each with the value it had last.
        for (k, v) in &got {
            assert_eq!(got.iter().filter(|(x, _)| x == k).count(), 1);
            assert_eq!(
                given.iter().rev().find(|(x, _)| x == k).map(|p| p.1),
                Some(*v)
            );
        }
        assert_eq!(last_wins(got.clone()), got, "idempotent");
    }
}

#[test]
fn origins_compare_without_regard_to_case_in_scheme_and_host() {
    let cases: [(&str, Option<&str>); 11] = [
        ("HTTP://127.0.0.1:8000", Some("http://127.0.0.1:8000")),
        (
            "https://Course.Example.ORG/",
            Some("https://course.example.org"),
        ),
        ("  https://a.org//  ", Some("https://a.org")),
        ("https://a.org:443", Some("https://a.org")),
        ("http://a.org:80", Some("http://a.org")),
        ("http://a.org:8080", Some("http://a.org:8080")),
        ("https://a.org:80", Some("https://a.org:80")),
        // A path is kept (the value names no origin, so matches none).
        ("https://A.org/Course", Some("https://a.org/Course")),
        ("null", Some("null")),
        ("*", None),
        ("", None),
    ];
    for (raw, want) in cases {
        assert_eq!(origin(raw).as_deref(), want, "{raw:?}");
    }
    let same = [
        ("HTTP://127.0.0.1:8000", "http://127.0.0.1:8000"),
        ("https://EXAMPLE.org", "https://example.org"),
        ("https://example.org:443/", "https://example.org"),
        ("null", "null"),
    ];
    let differ = [
        ("http://example.org", "https://example.org"),
        ("http://example.org:8080", "http://example.org"),
        ("http://example.org", "http://example.org.evil.net"),
        ("https://a.org/Course", "https://a.org"),
        ("*", "http://a.org"),
        ("", ""),
    ];
    for (a, b) in same {
        assert!(same_origin(a, b) && same_origin(b, a), "{a} = {b}");
    }
    for (a, b) in differ {
        assert!(!same_origin(a, b) && !same_origin(b, a), "{a} ≠ {b}");
    }
}
