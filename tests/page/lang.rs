//! The page's language, natively (issue 21): which language a page starts
//! in (lang=, the browser's list, English), `lang=` as a choice and in
//! share links, the screen's numbers in the language while links keep a
//! decimal point, and a branch's changes from their typed values (English
//! word for word as the CLI's sentence; every language without a gap).

use bslip::i18n::{Catalogue, Lang};
use bslip::model::maps::failure::StepFailure;
use bslip::model::maps::gait::Gait;
use bslip::model::maps::linalg::Complex;
use bslip::model::maps::param::Param;
use bslip::model::plant::apex::ApexError;
use bslip::model::plant::hybrid::SimError;
use bslip::model::plant::params::{ParamError, ParamName, ParamSpec};
use bslip::model::studies::continuation::{sentence, Change, ChangeKind, EndCause, Period};
use bslip_web::state::choices::{Choice, Choices, StartMode};
use bslip_web::state::{text, url, words};

fn pairs(q: &[(&str, &str)]) -> Vec<(String, String)> {
    q.iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn catalogue(lang: Lang) -> Catalogue {
    let path = format!(
        "{}/../../www/locales/{}.ftl",
        env!("CARGO_MANIFEST_DIR"),
        lang.tag()
    );
    Catalogue::parse(lang, &std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn the_page_starts_in_the_links_language_else_the_browsers_else_english() {
    use Lang::*;
    // (the link's pairs, navigator.languages, the language)
    type Row = (
        &'static [(&'static str, &'static str)],
        &'static [&'static str],
        Lang,
    );
    let table: &[Row] = &[
        (&[("lang", "de")], &["fr-FR", "en"], De),
        (&[("lang", "de-AT")], &[], De),
        (&[("lang", "pt")], &[], PtBr),
        (&[("lang", "pt-PT")], &["de"], PtBr),
        (&[("lang", "zh")], &[], ZhHans),
        (&[("lang", "zh-CN")], &[], ZhHans),
        (&[("lang", "ZH-hans-SG")], &[], ZhHans),
        (&[("lang", "en")], &["de"], En),
        // The last lang= counts.
        (&[("lang", "fr"), ("lang", "es")], &[], Es),
        // Not a language the page speaks: the browser's, else English.
        (&[("lang", "ja")], &["ja", "es-MX", "de"], Es),
        (&[("lang", "zh-TW")], &["zh-Hant", "fr-CA"], Fr),
        (&[("lang", "")], &["de-CH"], De),
        (&[("lang", "<b>")], &[], En),
        (&[], &["pt-BR"], PtBr),
        (&[], &["en-GB", "de"], En),
        (&[], &["ja-JP", "ko"], En),
        (&[], &[], En),
        (&[("alpha", "70")], &["fr"], Fr),
    ];
    for (q, nav, want) in table {
        assert_eq!(
            url::initial_lang(&pairs(q), nav),
            *want,
            "lang= {q:?}, navigator {nav:?}"
        );
    }
}

#[test]
fn lang_in_a_link_is_a_choice_a_bad_one_a_notice_and_share_links_carry_it() {
    let (changes, notices) = url::parse(pairs(&[("lang", "de-AT"), ("alpha", "70")]));
    assert!(changes.contains(&Choice::Lang(Lang::De)), "{changes:?}");
    assert!(notices.is_empty(), "{notices:?}");
    let (changes, notices) = url::parse(pairs(&[("lang", "xx-1")]));
    assert!(!changes.iter().any(|c| matches!(c, Choice::Lang(_))));
    assert_eq!(
        notices,
        ["ignored lang: expected en, de, es, fr, pt-BR, zh-Hans"]
    );
    let c = Choices::default().with([Choice::Lang(Lang::PtBr), Choice::Alpha(68.5)]);
    let q = url::query(&c, &[]);
    assert!(q.contains("lang=pt-BR") && q.contains("alpha=68.5"), "{q}");
    // English is the default: no lang= needed.
    assert!(!url::query(&Choices::default(), &[]).contains("lang="));
    // The link read back gives the same choices.
    let back = Choices::default().with(url::parse(url_pairs(&q)).0);
    assert_eq!(back, c);
}

fn url_pairs(q: &str) -> Vec<(String, String)> {
    q.split('&')
        .filter_map(|kv| kv.split_once('='))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

#[test]
fn screen_numbers_follow_the_language_links_and_exports_keep_a_point() {
    // English first (each test thread starts in English).
    assert_eq!(words::fixed(0.97083, 4), "0.9708");
    for (lang, comma) in [
        (Lang::De, true),
        (Lang::Es, true),
        (Lang::Fr, true),
        (Lang::PtBr, true),
        (Lang::ZhHans, false),
    ] {
        words::install(Some(catalogue(lang)));
        assert_eq!(words::lang(), lang);
        let fp = words::ta(
            "readout-fp-walking",
            bslip::i18n::Args::new()
                .num("dx", bslip::i18n::Number::signed(-0.0123, 4))
                .num("y", bslip::i18n::Number::fixed(0.97083, 4)),
        );
        let y = if comma { "0,9708" } else { "0.9708" };
        assert!(fp.contains(&format!("y* = {y} m")), "{lang:?}: {fp}");
        assert_eq!(
            words::signed(-0.0123, 4),
            format!("−0{}0123", if comma { ',' } else { '.' })
        );
        // Links, CSV and JSON numbers: text::, never the language's.
        assert_eq!(text::fixed(0.97083, 4), "0.9708");
        assert_eq!(text::num(816.5), "816.5");
        let c = Choices::default().with([
            Choice::Alpha(68.25),
            Choice::Start(StartMode::Apex),
            Choice::ApexY(0.955),
            Choice::Lang(lang),
        ]);
        let q = url::query(&c, &[]);
        assert!(
            q.contains("alpha=68.25&k=14000&energy=816") && q.contains("y=0.955"),
            "{lang:?}: {q}"
        );
        assert!(!q.contains(','), "{lang:?}: a comma in the link {q}");
    }
    words::install(None);
    assert_eq!(words::lang(), Lang::En);
    assert_eq!(words::fixed(0.97083, 4), "0.9708");
}

/// One change of each kind and every end, with numbers that differ.
fn changes() -> Vec<Change> {
    let mut x = 1.0;
    let mut n = || {
        x += 1.0;
        x * 1.125 - 0.0625
    };
    let mut failures = vec![
        StepFailure::InvalidApex(ApexError::NotFinite),
        StepFailure::InvalidApex(ApexError::LegTooLong {
            length: n(),
            l0: n(),
        }),
        StepFailure::InvalidApex(ApexError::BelowTouchdown { y: n(), y_td: n() }),
        StepFailure::InvalidApex(ApexError::EnergyTooLow {
            energy: n(),
            needed: n(),
        }),
        StepFailure::TurnedBack { time: n() },
        StepFailure::TookOff { time: n() },
        StepFailure::Fell { time: n(), y: n() },
        StepFailure::LeadingLegLifted { time: n() },
        StepFailure::DoubleSupport { time: n() },
        StepFailure::NoApex { limit: n() },
        StepFailure::Numerical(SimError::Ended),
    ];
    let mut kinds = vec![
        ChangeKind::Fold,
        ChangeKind::PeriodDoubling,
        ChangeKind::NeimarkSacker { angle_deg: 37.4 },
        ChangeKind::Pitchfork,
        ChangeKind::BranchEnd {
            cause: EndCause::NotSmooth,
        },
        ChangeKind::BranchEnd {
            cause: EndCause::Params {
                error: ParamError {
                    name: ParamName::EnergyHat,
                    value: n(),
                },
            },
        },
    ];
    kinds.extend(failures.drain(..).map(|failure| ChangeKind::BranchEnd {
        cause: EndCause::Step { failure },
    }));
    let mut out = Vec::new();
    // Each kind with every stability pair, gait, period, side and symmetry.
    for (i, kind) in kinds.into_iter().enumerate() {
        for j in 0..8 {
            let param = Param::ALL[(i + j) % 3];
            let v = n();
            // α0 (deg) and k (N/m, shown in kN/m) to two decimals, Es to one.
            let value = match param {
                Param::Alpha0 => 60.0 + v / 8.0,
                Param::Stiffness => 10_000.0 + 25.0 * v,
                Param::Energy => 700.0 + v,
            };
            out.push(Change {
                kind,
                gait: if (i + j) % 2 == 0 {
                    Gait::Walking
                } else {
                    Gait::Running
                },
                period: if j % 3 == 0 { Period::Two } else { Period::One },
                param,
                value,
                params: ParamSpec::new(69.0, 14_000.0, 816.0),
                dx: None,
                y: 0.97,
                eigenvalues: vec![Complex { re: 0.5, im: 0.1 }],
                eigenvector: None,
                max_abs_eigenvalue: 0.51,
                symmetric: j % 2 == 0,
                stable_before: j & 1 == 1,
                stable_after: j & 2 == 2,
                direction: if j & 4 == 4 { -1.0 } else { 1.0 },
            });
        }
    }
    out
}

#[test]
fn a_branchs_changes_are_built_from_their_typed_values_in_every_language() {
    let changes = changes();
    assert!(changes.len() > 100);
    // English: the CLI's sentence, word for word.
    words::install(None);
    for c in &changes {
        let m = bslip::words::change(c, words::tr);
        assert_eq!(words::tr(&m), sentence(c), "{:?}", c.kind);
    }
    // Every other language: no gap, no English sentence, the numbers in
    // its own format, and different changes in different words.
    for lang in &Lang::ALL[1..] {
        words::install(Some(catalogue(*lang)));
        let mut seen = std::collections::BTreeSet::new();
        for c in &changes {
            let t = words::tr(&bslip::words::change(c, words::tr));
            assert!(!t.contains('['), "{lang:?}: a message missing in {t}");
            assert_ne!(t, sentence(c), "{lang:?}: the English sentence");
            let value = match c.param {
                Param::Alpha0 => words::fixed(c.value, 2),
                Param::Stiffness => words::fixed(c.value / 1000.0, 2),
                Param::Energy => words::fixed(c.value, 1),
            };
            assert!(t.contains(&value), "{lang:?}: {value} not in {t}");
            seen.insert(t);
        }
        assert_eq!(
            seen.len(),
            changes.len(),
            "{lang:?}: two changes in the same words"
        );
        words::install(None);
    }
}

/// Every kind of notice a bad link gets, one query each (key, value).
const BAD_LINK: &[(&str, &str)] = &[
    ("alpha", "abc"),
    ("alpha", "120"),
    ("speed", "3"),
    ("autoplay", "maybe"),
    ("basin_n", "2.5"),
    ("basin_n", "100000"),
    ("preset", "Z"),
    ("layout", "wide"),
    ("theme", "dark"),
    ("start", "nope"),
    ("gait", "flying"),
    ("panels", "stage,nothing"),
    ("vary", "mass"),
    ("branch", "z"),
    ("section", "1,2"),
    ("lang", "xx"),
];

#[test]
fn a_bad_links_notices_are_in_the_language_on_screen_and_name_the_key() {
    let long = "9".repeat(300);
    let mut queries: Vec<(&str, &str)> = BAD_LINK.to_vec();
    queries.push(("energy", long.as_str()));
    let english: Vec<Vec<String>> = queries.iter().map(|q| url::parse(pairs(&[*q])).1).collect();
    for lang in [Lang::De, Lang::Es, Lang::Fr, Lang::PtBr, Lang::ZhHans] {
        words::install(Some(catalogue(lang)));
        for (q, en) in queries.iter().zip(&english) {
            let (_, shown) = url::parse(pairs(&[*q]));
            assert_eq!(shown.len(), 1, "{lang:?} {q:?}: {shown:?}");
            assert_eq!(en.len(), 1, "English {q:?}: {en:?}");
            // Translated (not the English words), and naming the key
            // (the URL's own word, the same in every language) unless the
            // notice is about a name the link did not know.
            assert_ne!(shown[0], en[0], "{lang:?} {q:?} left in English");
            assert!(
                shown[0].contains(&q.0[..q.0.len().min(20)]),
                "{lang:?} {q:?}: {}",
                shown[0]
            );
        }
        // The announcement of a push waiting for the next apex, too.
        let push = bslip_web::state::action::push_announcement(0.01);
        assert!(
            push.contains("10") && !push.contains("next apex"),
            "{lang:?}: {push}"
        );
        words::install(None);
    }
}
