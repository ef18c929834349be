//! The page's words in six languages (src/i18n, www/locales): every
//! catalogue parses; every message id exists in every language with the
//! same placeables and attributes; markup matches; the stability sentences
//! and the model's vocabulary exist in every language and are built from
//! the model's typed values (at A, B, C and an unstable fixed point);
//! numbers and plural categories follow CLDR (the table that
//! tools/i18n/check-intl.mjs checks against Intl); language negotiation;
//! the parser's errors name the line; index.html's text is in the English
//! catalogue.

// Native: the tests read the catalogues from disk and draw SVG.
#![cfg(not(target_arch = "wasm32"))]

use bslip::i18n::markup;
use bslip::i18n::{
    negotiate, Args, Catalogue, Cldr, FormatProblem, Lang, Localizer, Msg, Number, NumberFormat,
    Plural, PluralRules, Problem, Source,
};
use bslip::model::maps::failure::{FailureKind, StepFailure};
use bslip::model::maps::fixed_points::find_walking;
use bslip::model::maps::fixed_points::{FixedPoint, SearchConfig};
use bslip::model::maps::gait::Gait;
use bslip::model::maps::linalg::Complex;
use bslip::model::maps::monitor::GaitStatus;
use bslip::model::plant::apex::ApexError;
use bslip::model::plant::dynamics::Leg;
use bslip::model::plant::events::Phase;
use bslip::model::plant::hybrid::{SimError, SolverConfig};
use bslip::model::plant::integrator::IntegratorError;
use bslip::model::studies::presets;
use bslip::model::studies::scan::CellClass;
use bslip::model::studies::stability::{describe, describe_eigenvalue, StabilityWords};
use bslip::words::{self, Motion, StabilityKind};
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn source(lang: Lang) -> String {
    let path = root().join(format!("www/locales/{}.ftl", lang.tag()));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn catalogue(lang: Lang) -> Catalogue {
    Catalogue::parse(lang, &source(lang))
        .unwrap_or_else(|e| panic!("www/locales/{}.ftl {e}", lang.tag()))
}

fn all() -> BTreeMap<Lang, Catalogue> {
    Lang::ALL.iter().map(|&l| (l, catalogue(l))).collect()
}

/// A localizer without English behind it: a gap shows as an error.
fn strict(cat: &Catalogue) -> Localizer<'_> {
    Localizer {
        main: cat,
        fallback: None,
        numbers: &Cldr,
        plurals: &Cldr,
    }
}

fn text(cat: &Catalogue, m: &Msg) -> String {
    strict(cat)
        .format(m.id, &m.args)
        .unwrap_or_else(|e| panic!("{}: {e}", cat.lang.tag()))
}

#[test]
fn every_catalogue_parses_and_the_folder_has_exactly_the_six() {
    let files: BTreeSet<String> = std::fs::read_dir(root().join("www/locales"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let want: BTreeSet<String> = Lang::ALL
        .iter()
        .map(|l| format!("{}.ftl", l.tag()))
        .collect();
    assert_eq!(files, want);
    let cats = all();
    assert!(cats[&Lang::En].messages.len() > 200);
    // The built-in English is the file.
    assert_eq!(bslip::i18n::english().unwrap(), cats[&Lang::En]);
}

#[test]
fn every_id_exists_in_every_language_with_the_same_placeables_and_attributes() {
    let cats = all();
    let en = &cats[&Lang::En];
    let ids: BTreeSet<&str> = en.ids().collect();
    let mut problems = Vec::new();
    for (lang, cat) in &cats {
        let theirs: BTreeSet<&str> = cat.ids().collect();
        for id in ids.difference(&theirs) {
            problems.push(format!("{}: missing {id}", lang.tag()));
        }
        for id in theirs.difference(&ids) {
            problems.push(format!("{}: {id} is not in English", lang.tag()));
        }
        for id in ids.intersection(&theirs) {
            if cat.variables(id) != en.variables(id) {
                problems.push(format!(
                    "{}: {id} has the variables {:?}, English {:?}",
                    lang.tag(),
                    cat.variables(id),
                    en.variables(id)
                ));
            }
            if cat.attribute_names(id) != en.attribute_names(id) {
                problems.push(format!("{}: {id}'s attributes differ", lang.tag()));
            }
            let has_value = |c: &Catalogue| c.messages[*id].value.is_some();
            if has_value(cat) != has_value(en) {
                problems.push(format!(
                    "{}: {id}: a value where English has none, or none where it has one",
                    lang.tag()
                ));
            }
        }
        let terms: BTreeSet<&String> = cat.terms.keys().collect();
        let en_terms: BTreeSet<&String> = en.terms.keys().collect();
        if terms != en_terms {
            problems.push(format!(
                "{}: terms {terms:?}, English {en_terms:?}",
                lang.tag()
            ));
        }
    }
    assert!(problems.is_empty(), "{problems:#?}");
}

#[test]
fn every_message_formats_in_every_language_from_arguments_of_its_variables() {
    // Every message with every variable given (numbers as 2, strings as
    // "x"): no error, no unknown reference.
    for (lang, cat) in all() {
        for id in cat.ids() {
            let mut args = Args::new();
            for v in cat.variables(id).unwrap() {
                let name: &'static str = Box::leak(v.into_boxed_str());
                args = args.num(name, Number::int(2));
            }
            let l = strict(&cat);
            let e = &cat.messages[id];
            if e.value.is_some() {
                l.format(id, &args)
                    .unwrap_or_else(|e| panic!("{}: {e}", lang.tag()));
            }
            for (a, _) in &e.attributes {
                l.format_attr(id, Some(a), &args)
                    .unwrap_or_else(|e| panic!("{}: {e}", lang.tag()));
            }
        }
    }
}

#[test]
fn rich_messages_carry_the_same_elements_and_only_they_carry_markup() {
    let cats = all();
    let elements = |s: &str| -> Vec<&'static str> {
        let mut v: Vec<&'static str> = markup::parse(s)
            .unwrap_or_else(|e| panic!("{s}: {e}"))
            .iter()
            .filter_map(|s| match s {
                markup::Span::Element(e, _) => Some(*e),
                markup::Span::Text(_) => None,
            })
            .collect();
        v.sort();
        v
    };
    let args = |cat: &Catalogue, id: &str| {
        let mut a = Args::new();
        for v in cat.variables(id).unwrap() {
            a = a.num(Box::leak(v.into_boxed_str()), Number::int(2));
        }
        a
    };
    let en = &cats[&Lang::En];
    let mut rich = 0;
    for id in en.ids() {
        let english = strict(en).format(id, &args(en, id));
        if !id.ends_with("-rich") {
            if let Ok(t) = english {
                assert!(
                    !markup::ELEMENTS
                        .iter()
                        .any(|e| t.contains(&format!("<{e}>"))),
                    "{id} has markup but its id does not end in -rich"
                );
            }
            continue;
        }
        rich += 1;
        let want = elements(&english.unwrap());
        assert!(!want.is_empty(), "{id}: -rich without markup");
        for (lang, cat) in &cats {
            let t = strict(cat).format(id, &args(cat, id)).unwrap();
            assert_eq!(elements(&t), want, "{}: {id}", lang.tag());
        }
    }
    assert!(rich >= 4);
}

#[test]
fn markup_is_parsed_into_elements_and_refused_beyond_them() {
    use markup::Span::{Element as E, Text as T};
    assert_eq!(
        markup::parse("<kbd>Space</kbd> play, α<sub>0</sub> &lt;3").unwrap(),
        vec![
            E("kbd", "Space".into()),
            T(" play, α".into()),
            E("sub", "0".into()),
            T(" <3".into())
        ]
    );
    for bad in [
        "<script>x</script>",
        "<kbd class=\"x\">a</kbd>",
        "<kbd>a",
        "<i><b>x</b></i>",
        "a < b",
        "a > b",
    ] {
        assert!(markup::parse(bad).is_err(), "{bad}");
    }
}

/// The fixed points of the paper's preset `p` (walking).
fn walking_fixed_points(p: &presets::Preset) -> Vec<FixedPoint> {
    find_walking(
        &p.params(),
        &SolverConfig::default(),
        &SearchConfig::default(),
    )
    .fixed_points
}

/// What a stability sentence must show of `w` in `lang`: its kind's
/// number and the turn, formatted in the language.
fn expected_numbers(w: &StabilityWords, lang: Lang) -> Vec<String> {
    let f = |n: Number| Cldr.format(lang, &n);
    let mut out = Vec::new();
    match StabilityKind::of(w) {
        StabilityKind::Shrinks => out.push(f(Number::fixed(w.halving_steps.unwrap(), 1))),
        StabilityKind::Grows => out.push(f(Number::fixed(w.factor, 2))),
        StabilityKind::Vanishes | StabilityKind::Neutral => {}
    }
    if let Some(t) = w.turn_deg {
        out.push(f(Number::fixed(t, 0)));
    }
    out
}

#[test]
fn stability_sentences_at_a_b_c_and_an_unstable_point_are_built_from_the_typed_values() {
    let cats = all();
    let mut points: Vec<(String, FixedPoint)> = Vec::new();
    for p in presets::FIGURE_3 {
        let fps = walking_fixed_points(&p);
        let stable = fps.iter().find(|f| f.stable).expect("a stable fixed point");
        points.push((format!("{} stable", p.name), stable.clone()));
        if p.name == "A" {
            let saddle = fps
                .iter()
                .find(|f| !f.stable)
                .expect("A's unstable fixed point");
            points.push(("A unstable".into(), saddle.clone()));
        }
    }
    let mut kinds = BTreeSet::new();
    for (name, fp) in &points {
        let w = describe(fp);
        let kind = StabilityKind::of(&w);
        kinds.insert(format!("{kind:?}"));
        let msg = words::stability(&w);
        assert_eq!(msg.id, kind.id());
        // English is the model's (and the CLI's) sentence.
        assert_eq!(text(&cats[&Lang::En], &msg), w.sentence, "{name}");
        let mut seen = BTreeSet::new();
        for (lang, cat) in &cats {
            let s = text(cat, &msg);
            for n in expected_numbers(&w, *lang) {
                assert!(s.contains(&n), "{name} {}: {s:?} lacks {n}", lang.tag());
            }
            // The other kinds' sentences differ from this one.
            for other in StabilityKind::ALL.iter().filter(|k| **k != kind) {
                let o = text(cat, &Msg::new(other.id(), msg.args.clone()));
                assert_ne!(o, s, "{}: {other:?} reads as {kind:?}", lang.tag());
            }
            seen.insert(s);
        }
        assert_eq!(
            seen.len(),
            Lang::ALL.len(),
            "{name}: two languages alike: {seen:?}"
        );
    }
    // A, B, C shrink; the saddle grows.
    assert!(
        kinds.contains("Shrinks") && kinds.contains("Grows"),
        "{kinds:?}"
    );
}

#[test]
fn every_stability_kind_and_motion_has_its_own_sentence_in_every_language() {
    let cases = [
        (Complex { re: 0.0, im: 0.0 }, StabilityKind::Vanishes),
        (Complex { re: 0.8, im: 0.5 }, StabilityKind::Shrinks),
        (Complex { re: -0.5, im: 0.0 }, StabilityKind::Shrinks),
        (Complex { re: 0.7, im: 0.0 }, StabilityKind::Shrinks),
        (Complex { re: 1.2, im: 0.4 }, StabilityKind::Grows),
        (Complex { re: -1.3, im: 0.0 }, StabilityKind::Grows),
        (Complex { re: 1.21, im: 0.0 }, StabilityKind::Grows),
        (Complex { re: 0.6, im: 0.8 }, StabilityKind::Neutral),
        (Complex { re: -1.0, im: 0.0 }, StabilityKind::Neutral),
        (Complex { re: 1.0, im: 0.0 }, StabilityKind::Neutral),
    ];
    let cats = all();
    for (lang, cat) in &cats {
        let mut sentences = BTreeSet::new();
        for (l, kind) in cases {
            let w = describe_eigenvalue(l);
            assert_eq!(StabilityKind::of(&w), kind, "{l:?}");
            let msg = words::stability(&w);
            let s = text(cat, &msg);
            for n in expected_numbers(&w, *lang) {
                assert!(s.contains(&n), "{}: {s:?} lacks {n}", lang.tag());
            }
            // Each motion reads differently from the others.
            for m in ["turns", "flips", "none"]
                .iter()
                .filter(|m| **m != Motion::of(&w).key())
            {
                let other = Msg::new(msg.id, msg.args.clone().str("motion", *m));
                assert_ne!(
                    text(cat, &other),
                    s,
                    "{}: {m} reads as {:?}",
                    lang.tag(),
                    Motion::of(&w)
                );
            }
            if *lang == Lang::En {
                assert_eq!(s, w.sentence);
            }
            sentences.insert(s);
        }
        assert_eq!(
            sentences.len(),
            cases.len(),
            "{}: {sentences:#?}",
            lang.tag()
        );
    }
}

#[test]
fn the_models_vocabulary_has_its_own_words_in_every_language() {
    let cats = all();
    let t = 0.3819;
    let failures = [
        StepFailure::InvalidApex(ApexError::NotFinite),
        StepFailure::TurnedBack { time: t },
        StepFailure::TookOff { time: t },
        StepFailure::Fell { time: t, y: 0.5 },
        StepFailure::LeadingLegLifted { time: t },
        StepFailure::DoubleSupport { time: t },
        StepFailure::NoApex { limit: 12.5 },
        StepFailure::Numerical(SimError::Ended),
    ];
    let apex = [
        ApexError::NotFinite,
        ApexError::BelowGround { y: -0.1 },
        ApexError::LegTooLong {
            length: 1.2,
            l0: 1.0,
        },
        ApexError::BelowTouchdown {
            y: 0.9,
            y_td: 0.933581,
        },
        ApexError::EnergyTooLow {
            energy: 500.0,
            needed: 780.25,
        },
    ];
    let sim = [
        SimError::Integrator(IntegratorError::NonFinite { t }),
        SimError::Integrator(IntegratorError::StepTooSmall { t }),
        SimError::WorkLimit { t },
        SimError::Ended,
    ];
    let phases = [Phase::Flight, Phase::Single(Leg::Left), Phase::Double];
    let classes = [
        CellClass::None,
        CellClass::Walking {
            peaks: 1,
            symmetric: true,
        },
        CellClass::Walking {
            peaks: 2,
            symmetric: true,
        },
        CellClass::Walking {
            peaks: 2,
            symmetric: false,
        },
        CellClass::Running,
        CellClass::WalkingAndRunning {
            peaks: 2,
            symmetric: true,
        },
    ];
    for (lang, cat) in &cats {
        let distinct = |what: &str, msgs: Vec<Msg>| {
            let texts: BTreeSet<String> = msgs.iter().map(|m| text(cat, m)).collect();
            assert_eq!(texts.len(), msgs.len(), "{} {what}: {texts:#?}", lang.tag());
        };
        distinct(
            "failure kinds",
            FailureKind::ALL
                .iter()
                .map(|k| words::failure_kind(*k))
                .collect(),
        );
        distinct(
            "step failures",
            failures.iter().map(words::step_failure).collect(),
        );
        distinct("apex errors", apex.iter().map(words::apex_error).collect());
        distinct("sim errors", sim.iter().map(words::sim_error).collect());
        distinct("phases", phases.iter().map(|p| words::phase(*p)).collect());
        distinct(
            "gaits",
            Gait::BOTH.iter().map(|g| words::gait(*g)).collect(),
        );
        distinct(
            "classes",
            classes
                .iter()
                .map(|c| words::cell_class(c, false, 8))
                .collect(),
        );
        distinct(
            "presets",
            presets::PRESETS
                .iter()
                .map(|p| words::preset_description(p.name).unwrap())
                .collect(),
        );
        // The gait as it happens: the failure's kind decides the word, its
        // reason is the step failure's own message.
        let format = |m: &Msg| text(cat, m);
        let statuses: Vec<Msg> = [
            GaitStatus::Starting,
            GaitStatus::Walking { steps: 3 },
            GaitStatus::Running { steps: 3 },
        ]
        .iter()
        .chain(
            failures
                .iter()
                .map(|f| GaitStatus::Failed {
                    failure: *f,
                    steps: 3,
                })
                .collect::<Vec<_>>()
                .iter(),
        )
        .map(|s| words::gait_status(s, format))
        .collect();
        distinct("gait status", statuses);
        let fell = words::gait_status(
            &GaitStatus::Failed {
                failure: failures[3],
                steps: 4,
            },
            format,
        );
        let s = text(cat, &fell);
        assert!(
            s.contains(&text(cat, &words::step_failure(&failures[3]))),
            "{s}"
        );
        assert!(s.contains(&Cldr.format(*lang, &Number::fixed(t, 4))), "{s}");
        // The numbers in the language's own format.
        let below = text(cat, &words::apex_error(&apex[3]));
        assert!(
            below.contains(&Cldr.format(*lang, &Number::fixed(0.933581, 4))),
            "{below}"
        );
    }
    // The page's English is the model's (failure labels) and today's words.
    let en = &cats[&Lang::En];
    for k in FailureKind::ALL {
        assert_eq!(text(en, &words::failure_kind(k)), k.label());
    }
    for p in phases {
        assert_eq!(text(en, &words::phase(p)), p.name());
    }
    for c in &classes[..5] {
        assert_eq!(
            text(en, &words::cell_class(c, false, 8)),
            bslip::plot::class_label(c)
        );
    }
    let many = CellClass::Walking {
        peaks: 9,
        symmetric: false,
    };
    assert_eq!(
        text(en, &words::cell_class(&many, true, 8)),
        bslip::plot::legend_label(&many)
    );
    for p in presets::PRESETS {
        assert_eq!(
            text(en, &words::preset_description(p.name).unwrap()),
            p.description
        );
    }
}

/// One case of tests/i18n/numbers.json (from Intl: tools/i18n/check-intl.mjs).
fn table() -> Vec<(Lang, String, f64, String)> {
    let raw = std::fs::read_to_string(root().join("tests/i18n/numbers.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&raw).unwrap();
    v["cases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            let lang = Lang::ALL
                .into_iter()
                .find(|l| l.tag() == c[0].as_str().unwrap())
                .unwrap();
            let value = match &c[2] {
                serde_json::Value::String(s) => match s.as_str() {
                    "NaN" => f64::NAN,
                    "Infinity" => f64::INFINITY,
                    "-Infinity" => f64::NEG_INFINITY,
                    "-0" => -0.0,
                    _ => panic!("{s}"),
                },
                n => n.as_f64().unwrap(),
            };
            (
                lang,
                c[1].as_str().unwrap().to_string(),
                value,
                c[3].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

fn number_of(style: &str, v: f64) -> Number {
    let style = style.trim_start_matches("plural-");
    let (kind, d) = style.split_once(':').unwrap_or((style, "0"));
    let d: u8 = d.parse().unwrap();
    match kind {
        "fixed" => Number::fixed(v, d),
        "signed" => Number::signed(v, d),
        "compact" => Number::compact(v),
        _ => panic!("{style}"),
    }
}

#[test]
fn numbers_and_plural_categories_follow_cldr_as_intl_does() {
    let cases = table();
    assert!(cases.len() > 1000);
    let mut wrong = Vec::new();
    for (lang, style, v, want) in &cases {
        let n = number_of(style, *v);
        let got = if style.starts_with("plural-") {
            Cldr.plural(*lang, &n).key().to_string()
        } else {
            bslip::i18n::number::apply_sign(&n, Cldr.format(*lang, &n))
        };
        if &got != want {
            wrong.push(format!(
                "{} {style} {v}: {got:?}, Intl {want:?}",
                lang.tag()
            ));
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {}: {wrong:#?}",
        wrong.len(),
        cases.len()
    );
    // The decimal comma where the issue says, the point elsewhere.
    for lang in Lang::ALL {
        let s = Cldr.format(lang, &Number::fixed(0.97083, 4));
        let comma = matches!(lang, Lang::De | Lang::Es | Lang::Fr | Lang::PtBr);
        assert_eq!(s, if comma { "0,9708" } else { "0.9708" }, "{}", lang.tag());
    }
    for p in Plural::ALL {
        assert_eq!(Plural::from_key(p.key()), Some(p));
    }
}

#[test]
fn a_select_takes_the_plural_category_of_the_number_as_shown() {
    let src = "m = { $n ->\n    [0] none\n    [one] one thing\n    [many] a million things\n   *[other] { $n } things\n}\n";
    let cases = [
        (Lang::En, Number::int(1), "one thing"),
        (Lang::En, Number::fixed(1.0, 1), "1.0 things"),
        (Lang::En, Number::int(0), "none"),
        (Lang::Fr, Number::fixed(1.5, 1), "one thing"),
        (Lang::Fr, Number::int(1_000_000), "a million things"),
        (Lang::Es, Number::fixed(1.0, 1), "one thing"),
        (Lang::De, Number::int(2), "2 things"),
        (Lang::ZhHans, Number::int(1), "1 things"),
        (Lang::PtBr, Number::fixed(0.5, 1), "one thing"),
    ];
    for (lang, n, want) in cases {
        let cat = Catalogue::parse(lang, src).unwrap();
        let got = strict(&cat).format("m", &Args::new().num("n", n)).unwrap();
        assert_eq!(got, want, "{} {n:?}", lang.tag());
    }
    // On a string: its name, else the default.
    let cat = Catalogue::parse(Lang::En, "m = { $g ->\n  [walking] W\n *[other] O\n}\n").unwrap();
    let f = |g: &str| strict(&cat).format("m", &Args::new().str("g", g)).unwrap();
    assert_eq!((f("walking").as_str(), f("hopping").as_str()), ("W", "O"));
}

#[test]
fn the_syntax_subset_parses_as_fluent_does() {
    let src = "\
# comment
## group
-brand = bslip
hello = Hello { $name } from { -brand }!
    .title = The { hello.alt } one
    .alt = alt
multi =
    First line
      indented more

    after a blank line
esc = { \"{\" }\\u{ \"\\u00A0\" }{ 5 } \"quoted\"
";
    let cat = Catalogue::parse(Lang::En, src).unwrap_or_else(|e| panic!("{e}"));
    let l = strict(&cat);
    let a = Args::new().str("name", "Ana");
    assert_eq!(l.format("hello", &a).unwrap(), "Hello Ana from bslip!");
    assert_eq!(
        l.format_attr("hello", Some("title"), &a).unwrap(),
        "The alt one"
    );
    assert_eq!(
        l.format("multi", &a).unwrap(),
        "First line\n  indented more\n\nafter a blank line"
    );
    assert_eq!(l.format("esc", &a).unwrap(), "{\\u\u{a0}5 \"quoted\"");
    // Typed failures, not the id as text.
    assert_eq!(
        l.format("hello", &Args::new()).unwrap_err().problem,
        FormatProblem::MissingArgument("name".into())
    );
    assert_eq!(
        l.format("nope", &a).unwrap_err().problem,
        FormatProblem::UnknownMessage
    );
    assert_eq!(
        l.format_attr("hello", Some("x"), &a).unwrap_err().problem,
        FormatProblem::UnknownAttribute("x".into())
    );
    let cycle = Catalogue::parse(Lang::En, "a = { b }\nb = { a }\n").unwrap();
    assert_eq!(
        strict(&cycle)
            .format("a", &Args::new())
            .unwrap_err()
            .problem,
        FormatProblem::TooDeep
    );
    // English behind another language: a message it lacks comes from English.
    let de = Catalogue::parse(Lang::De, "hello = Hallo { $name }\n").unwrap();
    let with = Localizer {
        main: &de,
        fallback: Some(&cat),
        numbers: &Cldr,
        plurals: &Cldr,
    };
    assert_eq!(with.format("hello", &a).unwrap(), "Hallo Ana");
    assert_eq!(
        with.format("multi", &a).unwrap(),
        l.format("multi", &a).unwrap()
    );
    assert_eq!(with.text(&Msg::plain("nope")), "[nope]");
}

/// A broken file, the line of its error and what the error must be.
type SyntaxCase = (&'static str, usize, fn(&Problem) -> bool);

#[test]
fn what_the_subset_does_not_support_is_refused_with_its_line() {
    let cases: [SyntaxCase; 16] = [
        ("a = x\nb = { NUMBER($n) }\n", 2, |p| {
            matches!(p, Problem::Unsupported(_))
        }),
        ("a = x\n\nb = { -t(x: 1) }\n-t = y\n", 3, |p| {
            matches!(p, Problem::Unsupported(_))
        }),
        ("a = { b -> *[x] y }\n", 1, |p| {
            matches!(p, Problem::Unsupported(_))
        }),
        ("  b = y\n", 1, |p| matches!(p, Problem::NotAnEntry)),
        ("a = x\n   \n   stray\n", 1, |_| true), // a continuation line: part of a
        ("a = x\n!b = y\n", 2, |p| matches!(p, Problem::NotAnEntry)),
        ("#bad\n", 1, |p| matches!(p, Problem::BadComment)),
        ("a x\n", 1, |p| matches!(p, Problem::ExpectedEquals)),
        ("a =\n", 1, |p| matches!(p, Problem::EmptyPattern)),
        (
            "a = x\nb = y\na = z\n",
            3,
            |p| matches!(p, Problem::Duplicate(id, 1) if id == "a"),
        ),
        ("a = x }\n", 1, |p| matches!(p, Problem::UnbalancedBrace)),
        ("a = x\nb = { $n\n", 2, |p| {
            matches!(p, Problem::UnclosedPlaceable)
        }),
        ("a = { \"x }\n", 1, |p| matches!(p, Problem::UnclosedString)),
        ("a = { \"\\q\" }\n", 1, |p| matches!(p, Problem::BadEscape)),
        ("a = { $n ->\n  [one] x\n  [other] y\n}\n", 4, |p| {
            matches!(p, Problem::DefaultVariant)
        }),
        ("a = { $n ->\n *[one] x\n *[other] y\n}\n", 3, |p| {
            matches!(p, Problem::DefaultVariant)
        }),
    ];
    for (src, line, want) in cases {
        match Catalogue::parse(Lang::En, src) {
            Err(e) => {
                assert!(want(&e.problem), "{src:?}: {e}");
                if src != "a = x\n   \n   stray\n" {
                    assert_eq!(e.line, line, "{src:?}: {e}");
                }
                // The message names the place.
                assert!(e
                    .to_string()
                    .starts_with(&format!("line {}, column", e.line)));
            }
            Ok(c) => {
                // Only the stray continuation is valid Fluent: part of a.
                assert_eq!(src, "a = x\n   \n   stray\n", "{src:?} parsed: {c:?}");
                let l = strict(&c);
                assert_eq!(l.format("a", &Args::new()).unwrap(), "x\n\nstray");
            }
        }
    }
}

/// lang=, navigator.languages, and the language, its source, the ignored lang=.
type LangCase = (
    Option<&'static str>,
    &'static [&'static str],
    Lang,
    Source,
    Option<&'static str>,
);

#[test]
fn the_language_is_the_links_then_the_browsers_then_english() {
    let cases: [LangCase; 15] = [
        (None, &["zh-Hant", "de"], Lang::De, Source::Browser, None),
        (Some("de"), &["fr"], Lang::De, Source::Url, None),
        (Some("PT"), &[], Lang::PtBr, Source::Url, None),
        (Some("zh-CN"), &[], Lang::ZhHans, Source::Url, None),
        (Some("zh"), &[], Lang::ZhHans, Source::Url, None),
        (Some("pt_BR"), &[], Lang::PtBr, Source::Url, None),
        (
            Some("xx"),
            &["es-MX", "en"],
            Lang::Es,
            Source::Browser,
            Some("xx"),
        ),
        (Some(""), &["fr-CA"], Lang::Fr, Source::Browser, None),
        (None, &["zh-TW", "pt-PT"], Lang::PtBr, Source::Browser, None),
        (None, &["zh-Hant-HK", "ja"], Lang::En, Source::Default, None),
        (None, &["zh-Hans-SG"], Lang::ZhHans, Source::Browser, None),
        (None, &["de-AT", "en"], Lang::De, Source::Browser, None),
        (None, &[], Lang::En, Source::Default, None),
        (
            Some("de<script>"),
            &[],
            Lang::En,
            Source::Default,
            Some("de<script>"),
        ),
        (None, &["en-GB", "de"], Lang::En, Source::Browser, None),
    ];
    for (url, browser, lang, source, ignored) in cases {
        let c = negotiate(url, browser);
        assert_eq!(
            (c.lang, c.source, c.ignored.as_deref()),
            (lang, source, ignored),
            "{url:?} {browser:?}"
        );
    }
    for l in Lang::ALL {
        assert_eq!(Lang::from_tag(l.tag()), Some(l));
    }
}

/// The text nodes and the title, aria-label and content attributes of
/// index.html, entities decoded.
fn page_texts() -> (Vec<String>, Vec<String>) {
    let html = std::fs::read_to_string(root().join("index.html")).unwrap();
    let decode = |s: &str| {
        s.replace("&amp;", "&")
            .replace("&lt;", "<")
            .replace("&gt;", ">")
    };
    let body = html.split("<head>").nth(1).unwrap();
    let mut texts = Vec::new();
    let mut attrs = Vec::new();
    let mut rest = body;
    while let Some(open) = rest.find('<') {
        let t = rest[..open]
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ");
        if !t.is_empty() {
            texts.push(decode(&t));
        }
        let close = rest[open..].find('>').unwrap() + open;
        let tag = &rest[open..close];
        for a in ["title", "aria-label", "content"] {
            // A meta's content is text only for the description.
            if a == "content" && !tag.contains("name=\"description\"") {
                continue;
            }
            let key = format!(" {a}=\"");
            if let Some(i) = tag.find(&key) {
                let v = &tag[i + key.len()..];
                attrs.push(decode(&v[..v.find('"').unwrap()]));
            }
        }
        rest = &rest[close + 1..];
    }
    (texts, attrs)
}

#[test]
fn every_word_of_index_html_is_in_the_english_catalogue() {
    let en = catalogue(Lang::En);
    let l = strict(&en);
    let mut values: Vec<String> = Vec::new();
    // The plain text of the -rich messages, which index.html splits by its markup.
    let mut rich: Vec<String> = Vec::new();
    for (id, e) in &en.messages {
        let mut args = Args::new();
        for v in en.variables(id).unwrap() {
            // The footer's numbers as index.html has them.
            let n = match v.as_str() {
                "mass" => 80.0,
                "leg" => 1.0,
                "gravity" => 9.81,
                _ => 2.0,
            };
            args = args.num(Box::leak(v.into_boxed_str()), Number::compact(n));
        }
        if e.value.is_some() {
            let t = l.format(id, &args).unwrap();
            match markup::parse(&t) {
                Ok(spans) if id.ends_with("-rich") => rich.push(markup::plain(&spans)),
                _ => values.push(t),
            }
        }
        for (a, _) in &e.attributes {
            values.push(l.format_attr(id, Some(a), &args).unwrap());
        }
    }
    let (texts, attrs) = page_texts();
    let words = |s: &str| {
        s.split(|c: char| !c.is_ascii_alphabetic())
            .any(|w| w.len() >= 3)
    };
    let mut missing = Vec::new();
    for t in texts.iter().filter(|t| words(t)) {
        // A symbol after the words ("Angle of attack α", "Leg stiffness k")
        // stays in the markup.
        let words_only = t
            .rsplit_once(' ')
            .filter(|(_, last)| last.chars().count() <= 2)
            .map_or(t.as_str(), |(w, _)| w);
        let whole = values.iter().any(|v| v == t || v == words_only);
        if !whole && !rich.iter().any(|v| v.contains(t.as_str())) {
            missing.push(t.clone());
        }
    }
    for a in attrs.iter().filter(|a| words(a)) {
        if !values.iter().any(|v| v == a) {
            missing.push(a.clone());
        }
    }
    assert!(
        texts.len() > 50 && attrs.len() > 30,
        "{} {}",
        texts.len(),
        attrs.len()
    );
    assert!(
        missing.is_empty(),
        "index.html's text without an English message: {missing:#?}"
    );
}

#[test]
fn every_other_language_carries_the_review_mark() {
    // Written by bslip's developers: each file says whether a native
    // speaker has reviewed it (docs/translating.md).
    for lang in Lang::ALL.into_iter().filter(|l| *l != Lang::En) {
        let head: String = source(lang).lines().take(5).collect::<Vec<_>>().join("\n");
        assert!(
            head.contains("### Review-status: wanted")
                || head.contains("### Review-status: reviewed by "),
            "{}: no review mark in its first lines",
            lang.tag()
        );
    }
}

// The fuzzing (proptest).
mod fuzz {
    use super::*;

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(2000))]
        /// Any file is read or refused with a place, never a panic; what is
        /// read formats or fails with a typed error, never a panic.
        #[test]
        fn any_file_is_read_or_refused_without_a_panic(src in "((-?[a-z]{1,2} = |    |   \\*|  \\.[a-z] = )?([a-z$.*={}\\[\\]\"\\\\ #-]|é|-> |[0-9]){0,14}(\n|\r\n)){0,6}") {
            match Catalogue::parse(Lang::De, &src) {
                Ok(cat) => {
                    let l = strict(&cat);
                    let args = Args::new().num("a", Number::fixed(1.5, 1)).str("b", "x");
                    for id in cat.ids() {
                        let _ = l.format(id, &args);
                    }
                }
                Err(e) => {
                    let lines = src.split('\n').count();
                    proptest::prop_assert!(e.line >= 1 && e.line <= lines, "{e} in {src:?}");
                    proptest::prop_assert!(!e.to_string().is_empty());
                }
            }
        }
    }
}

#[test]
fn the_stance_pattern_draws_the_languages_words_and_english_is_the_catalogues() {
    use bslip::model::studies::report::analyse_fixed_point;
    use bslip::plot::{
        draw_stance_pattern_labelled, PatternLabels, PatternStyle, StanceAxes, StanceX,
    };
    use plotters::prelude::*;
    let labels = |cat: &Catalogue| {
        let f = |id: &str| strict(cat).format(id, &Args::new()).unwrap();
        [
            f("pattern-axis-time"),
            f("pattern-axis-stance"),
            f("pattern-axis-grf"),
            f("pattern-axis-dy"),
            f("pattern-axis-energy"),
            f("pattern-pendulum"),
            f("pattern-pendulum-short"),
        ]
    };
    let e = PatternLabels::ENGLISH;
    let english = [
        e.time,
        e.stance,
        e.grf,
        e.dy,
        e.energy,
        e.pendulum,
        e.pendulum_short,
    ]
    .map(String::from);
    assert_eq!(labels(&catalogue(Lang::En)), english);
    // Drawn in German: its words on the canvas, not the English ones.
    let p = presets::A.params();
    let cfg = SolverConfig::default();
    let fps = walking_fixed_points(&presets::A);
    let fp = fps.iter().find(|f| f.stable).unwrap();
    let a = analyse_fixed_point(&p, &cfg, fp, 101).unwrap();
    let de = labels(&catalogue(Lang::De));
    for x in [StanceX::Time, StanceX::Percent] {
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (500, 600)).into_drawing_area();
            let l = PatternLabels {
                time: &de[0],
                stance: &de[1],
                grf: &de[2],
                dy: &de[3],
                energy: &de[4],
                pendulum: &de[5],
                pendulum_short: &de[6],
            };
            let style = PatternStyle {
                x,
                ..PatternStyle::default()
            };
            draw_stance_pattern_labelled(
                &root,
                &a.pattern,
                "A",
                &StanceAxes::fit(&[&a.pattern]),
                &style,
                &l,
            )
            .unwrap();
            root.present().unwrap();
        }
        let x_word = if x == StanceX::Time { &de[0] } else { &de[1] };
        for w in [x_word, &de[2], &de[3], &de[4], &de[5]] {
            assert!(svg.contains(w.as_str()), "{x:?}: {w} not drawn");
        }
        // (Symbol-only labels such as "Δy (m)" are the same in both.)
        for w in english.iter().filter(|w| !de.contains(w)) {
            assert!(!svg.contains(w.as_str()), "{x:?}: English {w} drawn");
        }
    }
}

/// Every `.rs` file under `dir`.
fn rust_sources(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The message ids named by a literal as the first argument of a call
/// that looks a message up (`t("…")`, `ta("…", …)`, `attr("…", …)`,
/// `Msg::new("…", …)`, `Msg::plain("…")`).
fn ids_asked_for(code: &str) -> Vec<String> {
    const CALLS: [&str; 5] = ["t(\"", "ta(\"", "attr(\"", "Msg::new(\"", "Msg::plain(\""];
    let mut ids = Vec::new();
    for call in CALLS {
        let mut rest = code;
        while let Some(at) = rest.find(call) {
            let before = rest[..at].chars().next_back();
            let after = &rest[at + call.len()..];
            rest = after;
            // `t(` must be the whole name, not the end of `set_text(` or `split(`.
            let bare = !call.contains("::");
            if bare && before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
                continue;
            }
            let Some(end) = after.find('"') else { break };
            ids.push(after[..end].to_string());
        }
    }
    ids
}

#[test]
fn every_message_the_page_asks_for_by_name_is_in_the_english_catalogue() {
    let en = catalogue(Lang::En);
    let known: BTreeSet<&String> = en.messages.keys().collect();
    let mut files = Vec::new();
    rust_sources(&root().join("src/web"), &mut files);
    files.push(root().join("src/words.rs"));
    let mut asked = 0;
    let mut missing = Vec::new();
    for file in &files {
        let code = std::fs::read_to_string(file).unwrap();
        for id in ids_asked_for(&code) {
            asked += 1;
            if !known.contains(&id) {
                missing.push(format!(
                    "{}: {id}",
                    file.strip_prefix(root()).unwrap().display()
                ));
            }
        }
    }
    // The scan must see the page's lookups at all (82 today).
    assert!(asked > 60, "only {asked} lookups found: the scan is broken");
    assert!(
        missing.is_empty(),
        "ids not in www/locales/en.ftl:\n{}",
        missing.join("\n")
    );
}

/// Messages of the catalogue that no code names yet: each is a gap in the
/// page's words (English written by the code instead), to be struck when
/// the code asks for it.
const NOT_YET_ASKED_FOR: &[&str] = &[];

#[test]
fn every_message_of_the_english_catalogue_is_asked_for_by_the_page() {
    let en = catalogue(Lang::En);
    let mut files = Vec::new();
    rust_sources(&root().join("src"), &mut files);
    files.push(root().join("index.html"));
    for entry in std::fs::read_dir(root().join("www")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "js") {
            files.push(path);
        }
    }
    let code: String = files
        .iter()
        .map(|f| std::fs::read_to_string(f).unwrap())
        .collect();
    // Named anywhere (a literal id, or a longer literal it is part of,
    // as ids built from a prefix and a typed value's name are).
    let unasked: Vec<&String> = en
        .messages
        .keys()
        .filter(|id| !code.contains(id.as_str()))
        .collect();
    let new: Vec<&&String> = unasked
        .iter()
        .filter(|id| !NOT_YET_ASKED_FOR.contains(&id.as_str()))
        .collect();
    assert!(new.is_empty(), "messages no code asks for: {new:?}");
    let gone: Vec<&&str> = NOT_YET_ASKED_FOR
        .iter()
        .filter(|id| !unasked.iter().any(|u| u == *id))
        .collect();
    assert!(
        gone.is_empty(),
        "asked for now (strike them from NOT_YET_ASKED_FOR): {gone:?}"
    );
}
