//! `bslip continue`, `bslip boundaries` and their figures: the JSON fields
//! the issue lists, the numbers against the other commands, and the
//! one-line usage errors naming the flag and its range.

use crate::{assert_usage_error, at, bslip, bslip_within, json_of, set, stdout_of, QUICK};
use bslip::model::studies::presets::{A, RUNNING};

const KINDS: [&str; 5] = [
    "fold",
    "period_doubling",
    "neimark_sacker",
    "pitchfork",
    "branch_end",
];

#[test]
fn continue_json_has_the_documented_fields_and_starts_at_the_most_stable_fixed_point() {
    let v = json_of(&at(
        &["continue"],
        &A,
        &["--vary", "k", "--to", "30000", "--json"],
    ));
    assert_eq!(v["vary"], "k");
    let branch = v["branch"].as_array().unwrap();
    assert!(branch.len() > 10);
    for p in branch {
        for key in [
            "value",
            "dx",
            "y",
            "eigenvalues",
            "max_abs_eigenvalue",
            "stable",
            "speed",
            "peaks",
            "symmetric",
        ] {
            assert!(p.get(key).is_some(), "branch point lacks {key}: {p}");
        }
    }
    // The first point is `fixed-points`' best, to every digit printed there.
    let fp = json_of(&at(&["fixed-points"], &A, &["--json"]));
    let best = &fp["fixed_points"][fp["best"].as_u64().unwrap() as usize];
    assert!((branch[0]["y"].as_f64().unwrap() - best["y"].as_f64().unwrap()).abs() < 1e-10);
    assert_eq!(branch[0]["value"], 14000.0);
    let changes = v["changes"].as_array().unwrap();
    assert!(!changes.is_empty());
    for c in changes {
        for key in ["kind", "value", "dx", "y", "eigenvalues", "sentence"] {
            assert!(c.get(key).is_some(), "change lacks {key}: {c}");
        }
        assert!(KINDS.contains(&c["kind"].as_str().unwrap()), "{c}");
    }
    // A loses stability first by a Neimark–Sacker point: its numbers are
    // those of the sentence.
    let ns = &changes[0];
    assert_eq!(ns["kind"], "neimark_sacker");
    let k = ns["value"].as_f64().unwrap();
    assert!(k > 14_000.0 && k < 15_000.0, "{k}");
    let sentence = ns["sentence"].as_str().unwrap();
    assert!(
        sentence.contains(&format!("k = {:.2} kN/m", k / 1000.0)),
        "{sentence}"
    );
    let eig = ns["eigenvalues"].as_array().unwrap();
    let modulus = eig[0][0]
        .as_f64()
        .unwrap()
        .hypot(eig[0][1].as_f64().unwrap());
    assert!((modulus - 1.0).abs() < 1e-7, "{modulus}");
    // The branch's stability changes where the change is.
    let before = branch.iter().filter(|p| p["value"].as_f64().unwrap() < k);
    assert!(before.clone().all(|p| p["stable"] == true));
}

#[test]
fn continue_prints_a_table_and_csv_and_follows_running() {
    let text = stdout_of(&at(&["continue"], &A, &["--vary", "alpha", "--to", "72"]));
    assert!(
        text.contains("changes:") && text.contains("pitchfork at alpha = 70.56"),
        "{text}"
    );
    let csv = stdout_of(&at(
        &["continue"],
        &A,
        &["--vary", "alpha", "--to", "72", "--csv"],
    ));
    let mut lines = csv.lines();
    assert_eq!(lines.next().unwrap(), bslip_csv_header());
    assert!(
        csv.lines().any(|l| l.starts_with("pitchfork,70.56")),
        "{csv}"
    );
    let v = json_of(&at(
        &["continue"],
        &RUNNING,
        &[
            "--gait", "running", "--vary", "alpha", "--to", "72", "--json",
        ],
    ));
    let kinds: Vec<&str> = v["changes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["kind"].as_str().unwrap())
        .collect();
    assert!(kinds.contains(&"period_doubling"), "{kinds:?}");
    assert!(v["branch"][0].get("dx").is_none());
}

fn bslip_csv_header() -> &'static str {
    "row,value,dx,y,max_abs_eigenvalue,stable,eig1_re,eig1_im,eig2_re,eig2_im,speed,peaks,symmetric,sentence"
}

#[test]
fn boundaries_json_has_the_documented_fields_and_holds_the_change_continue_finds() {
    // A small window around A: its Neimark–Sacker point in k lies on a curve.
    let v = json_of(&[
        "boundaries",
        "--energy",
        "816",
        "--alpha",
        "66:72",
        "--k",
        "10000:18000",
        "--json",
    ]);
    assert_eq!(v["energy"], 816.0);
    let curves = v["curves"].as_array().unwrap();
    assert!(!curves.is_empty());
    for c in curves {
        assert!(KINDS.contains(&c["kind"].as_str().unwrap()), "{c}");
        for p in c["points"].as_array().unwrap() {
            assert!(p["alpha_deg"].is_f64() && p["k"].is_f64(), "{p}");
        }
    }
    let ns = json_of(&at(
        &["continue"],
        &A,
        &["--vary", "k", "--to", "20000", "--json"],
    ));
    let k = ns["changes"][0]["value"].as_f64().unwrap();
    let on = curves
        .iter()
        .filter(|c| c["kind"] == "neimark_sacker")
        .any(|c| {
            c["points"].as_array().unwrap().windows(2).any(|w| {
                let (a0, k0) = (
                    w[0]["alpha_deg"].as_f64().unwrap(),
                    w[0]["k"].as_f64().unwrap(),
                );
                let (a1, k1) = (
                    w[1]["alpha_deg"].as_f64().unwrap(),
                    w[1]["k"].as_f64().unwrap(),
                );
                // Where the segment passes α0 = 69°: its k there.
                (a0 - 69.0) * (a1 - 69.0) <= 0.0 && a0 != a1 && {
                    let kk = k0 + (k1 - k0) * (69.0 - a0) / (a1 - a0);
                    (kk - k).abs() < 5.0
                }
            })
        });
    assert!(
        on,
        "no neimark_sacker curve through 69°/{k} N/m: {curves:?}"
    );
    let text = stdout_of(&[
        "boundaries",
        "--energy",
        "816",
        "--alpha",
        "66:72",
        "--k",
        "10000:18000",
    ]);
    assert!(text.contains("neimark_sacker"), "{text}");
}

#[test]
fn continue_and_boundaries_refuse_bad_input_in_one_line() {
    let base = at(&["continue"], &A, &["--vary", "k", "--to", "20000"]);
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            set(&base, &["--vary", "mass"]),
            vec![
                "--vary",
                "not a parameter to vary; allowed values are alpha, k, energy",
            ],
        ),
        (
            set(&base, &["--vary", "alpha", "--to", "95"]),
            vec!["invalid --to 95", "0 < alpha < 90 deg"],
        ),
        (
            set(&base, &["--to", "-3"]),
            vec!["invalid --to -3", "k > 0 N/m"],
        ),
        (
            set(&base, &["--to", "14000"]),
            vec!["invalid --to 14000", "other than the start"],
        ),
        (set(&base, &["--to", "nan"]), vec!["--to", "not a"]),
        (
            set(&base, &["--gait", "running", "--dx", "0.1", "--y", "0.95"]),
            vec!["--dx", "walking"],
        ),
        (set(&base, &["--dx", "0.1"]), vec!["--y"]),
        // A start state is checked as `fixed-points` checks it (it was
        // exit 1 with the model's own sentence, and --y alone took dx = 0).
        (
            set(&base, &["--dx", "0", "--y", "0.5"]),
            vec!["invalid --y 0.5", "y >= y_TD", "0.933581 m"],
        ),
        (
            set(&base, &["--dx", "0.2", "--y", "0.98"]),
            vec!["invalid --dx 0.2 --y 0.98", "dx^2 + y^2 <= l0^2"],
        ),
        (set(&base, &["--y", "0.9731"]), vec!["missing --dx"]),
        (
            vec![
                "continue", "--alpha", "69", "--k", "14000", "--energy", "816", "--to", "2",
            ],
            vec!["--vary"],
        ),
        // figure bifurcation: the same start's checks, and a --to at the
        // start refused (it drew an empty figure).
        (
            vec![
                "figure",
                "bifurcation",
                "--out",
                "/dev/null",
                "--to",
                "14000",
            ],
            vec!["invalid --to 14000", "other than the start"],
        ),
        (
            vec![
                "figure",
                "bifurcation",
                "--out",
                "/dev/null",
                "--dx",
                "0",
                "--y",
                "0.5",
            ],
            vec!["invalid --y 0.5", "y >= y_TD"],
        ),
        (
            vec!["boundaries", "--energy", "816", "--alpha", "80:60"],
            vec!["--alpha", "FROM must be below TO"],
        ),
        (
            vec!["boundaries", "--energy", "816", "--alpha", "60:80:1"],
            vec!["--alpha", "two values, FROM:TO, and no step"],
        ),
        (
            vec!["boundaries", "--energy", "816", "--alpha", "60:95"],
            vec!["--alpha", "0 < alpha < 90 deg"],
        ),
        (
            vec!["boundaries", "--energy", "816", "--k", "0:5000"],
            vec!["--k", "k > 0 N/m"],
        ),
        (
            vec!["boundaries", "--energy", "816", "--k", "5000"],
            vec!["--k", "FROM:TO"],
        ),
        (
            vec!["boundaries", "--energy", "-1"],
            vec!["--energy", "energy > 0 J"],
        ),
        (
            vec!["boundaries", "--energy", "816", "--mass", "1e-9"],
            vec!["--mass"],
        ),
    ];
    for (args, needles) in cases {
        assert_usage_error(&bslip_within(&args, QUICK), &args, &needles);
    }
    // Nothing to start from: exit 1 with a line, not a usage error.
    let out = bslip(&[
        "continue", "--alpha", "60", "--k", "3000", "--energy", "816", "--vary", "k", "--to",
        "4000",
    ]);
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("no walking fixed point"));
}

#[test]
fn the_figures_are_drawn() {
    let dir = crate::scratch("cont");
    let bif = dir.join("bif.svg");
    let out = stdout_of(&[
        "figure",
        "bifurcation",
        "--vary",
        "alpha",
        "--to",
        "72",
        "--out",
        bif.to_str().unwrap(),
    ]);
    assert!(out.starts_with("wrote "));
    let svg = std::fs::read_to_string(&bif).unwrap();
    assert!(
        svg.contains("BP") && svg.contains("angle of attack"),
        "labels"
    );
    let map = dir.join("map.svg");
    stdout_of(&[
        "figure",
        "4b",
        "--boundaries",
        "--alpha",
        "68:70:0.5",
        "--k",
        "13000:15000:500",
        "--out",
        map.to_str().unwrap(),
    ]);
    let svg = std::fs::read_to_string(&map).unwrap();
    assert!(svg.contains("Neimark"), "the curves' legend");
    std::fs::remove_dir_all(&dir).ok();
}
