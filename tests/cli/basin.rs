//! `bslip basin` and `bslip figure basin`: each cell's outcome is what
//! iterating `bslip step` by hand gives (the same rule: arrived within the
//! radius of a stable fixed point, failed at the first failing step,
//! wandering after N); the shapes of CSV, JSON and the summary; the usage
//! errors; the figure.

use crate::{arg, assert_usage_error, at, bslip, bslip_within, json_of, set, stdout_of, QUICK};
use bslip::model::maps::failure::FailureKind;
use bslip::model::studies::basin::{MAX_BASIN_CELLS, MAX_STEPS};
use bslip::model::studies::presets::{A, C, RUNNING};
use serde_json::Value;
use std::collections::BTreeMap;

/// A small walking grid at C that crosses the basin, its failures (took
/// off, fell), the corners that are no apex state, and, with N = 6, cells
/// still on their way.
const C_GRID: [&str; 6] = [
    "--dx",
    "-0.15:0.15:0.05",
    "--y",
    "0.973:0.997:0.006",
    "--steps",
    "6",
];

/// One CSV row of `bslip basin --csv`.
#[derive(Clone, Debug, PartialEq)]
struct Row {
    dx: Option<f64>,
    y: f64,
    outcome: String,
    target: Option<usize>,
    steps: Option<u32>,
    failure: String,
}

fn rows_of(csv: &str) -> Vec<Row> {
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("dx,y,outcome,target,steps,failure"));
    lines
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            assert_eq!(c.len(), 6, "{l}");
            Row {
                dx: (!c[0].is_empty()).then(|| c[0].parse().expect("dx")),
                y: c[1].parse().expect("y"),
                outcome: c[2].to_string(),
                target: (!c[3].is_empty()).then(|| c[3].parse().expect("target")),
                steps: (!c[4].is_empty()).then(|| c[4].parse().expect("steps")),
                failure: c[5].to_string(),
            }
        })
        .collect()
}

/// The stable fixed points of `fixed-points --json` at `base`: (dx, y).
fn stable_points(base: &[&'static str]) -> Vec<(Option<f64>, f64)> {
    let v = json_of(&[&["fixed-points"][..], base, &["--json"]].concat());
    v["fixed_points"]
        .as_array()
        .expect("list")
        .iter()
        .filter(|f| f["stable"] == true)
        .map(|f| (f["dx"].as_f64(), f["y"].as_f64().expect("y")))
        .collect()
}

/// The outcome of the apex `start` found by iterating `bslip step --json`
/// at `base` by hand: arrived when within `radius` (l0 = 1 m) of one of
/// `stable` (its index, the steps taken), failed at the first failing step
/// (an apex that `step` refuses, exit 2, is no apex state), wandering after `n`.
fn by_hand(
    base: &[&'static str],
    stable: &[(Option<f64>, f64)],
    radius: f64,
    n: u32,
    start: (Option<f64>, f64),
) -> Row {
    let (mut dx, mut y) = start;
    let row = |outcome: &str, target, steps, failure: &str| Row {
        dx: start.0,
        y: start.1,
        outcome: outcome.into(),
        target,
        steps,
        failure: failure.into(),
    };
    let step_args = |dx: Option<f64>, y: f64| {
        let mut args = [&["step"][..], base, &["--json", "--y", arg(y.to_string())]].concat();
        if let Some(d) = dx {
            args.extend(["--dx", arg(d.to_string())]);
        }
        args
    };
    // A start that `step` refuses is no apex state, wherever it lies.
    if bslip(&step_args(dx, y)).status.code() == Some(2) {
        return row("failed", None, Some(0), "invalid_apex");
    }
    for step in 0..=n {
        let near = stable
            .iter()
            .position(|&(sx, sy)| (dx.unwrap_or(0.0) - sx.unwrap_or(0.0)).hypot(y - sy) <= radius);
        if let Some(target) = near {
            return row("converged", Some(target), Some(step), "");
        }
        if step == n {
            return row("wandering", None, None, "");
        }
        let args = step_args(dx, y);
        let out = bslip(&args);
        if out.status.code() == Some(2) {
            return row("failed", None, Some(step), "invalid_apex");
        }
        assert!(out.status.success(), "{args:?}: {out:?}");
        let v: Value = serde_json::from_slice(&out.stdout).expect("JSON");
        if v["ok"] == false {
            let code = v["step"]["failure"].as_str().expect("failure");
            return row("failed", None, Some(step), code);
        }
        let next = &v["step"]["next_apex"];
        (dx, y) = (next["dx"].as_f64(), next["y"].as_f64().expect("y"));
    }
    unreachable!()
}

#[test]
fn each_cell_is_what_iterating_step_by_hand_gives() {
    // Walking at C: every cell of a 7 × 5 grid.
    let base = at(&[], &C, &[]);
    let stable = stable_points(&base);
    assert_eq!(stable.len(), 1);
    let rows = rows_of(&stdout_of(
        &[&["basin"][..], &base, &C_GRID, &["--csv"]].concat(),
    ));
    assert_eq!(rows.len(), 35);
    let mut seen = BTreeMap::new();
    for r in &rows {
        let want = by_hand(&base, &stable, 0.01, 6, (r.dx, r.y));
        assert_eq!(*r, want);
        *seen
            .entry(format!("{} {}", r.outcome, r.failure))
            .or_insert(0) += 1;
    }
    // The grid crosses every kind of outcome.
    for kind in [
        "converged ",
        "wandering ",
        "failed fell",
        "failed took_off",
        "failed invalid_apex",
    ] {
        assert!(seen.contains_key(kind), "{kind}: {seen:?}");
    }
    // Running: a few heights (no dx), another radius and N.
    let base = at(&[], &RUNNING, &["--gait", "running"]);
    let stable = stable_points(&base);
    let extra = ["--y", "0.93:1.53:0.15", "--steps", "3", "--radius", "0.002"];
    let rows = rows_of(&stdout_of(
        &[&["basin"][..], &base, &extra, &["--csv"]].concat(),
    ));
    assert_eq!(rows.len(), 5);
    let mut outcomes: Vec<&str> = Vec::new();
    for r in &rows {
        assert_eq!(r.dx, None);
        assert_eq!(*r, by_hand(&base, &stable, 0.002, 3, (None, r.y)));
        outcomes.push(&r.outcome);
    }
    assert!(
        outcomes.contains(&"converged") && outcomes.contains(&"failed"),
        "{outcomes:?}"
    );
}

#[test]
fn a_cell_below_y_td_within_the_radius_is_no_apex_state() {
    // C: y_TD = l0 sin 76.5° = 0.97237 m and the stable fixed point at
    // y = 0.97687 m, so the radius 0.01 reaches below y_TD: those cells are
    // what `step` says of them (refused), the one above arrives at once.
    let base = at(&[], &C, &[]);
    let stable = stable_points(&base);
    let extra = ["--dx", "0", "--y", "0.9720:0.9724:0.0001", "--csv"];
    let rows = rows_of(&stdout_of(&[&["basin"][..], &base, &extra].concat()));
    assert_eq!(rows.len(), 5);
    let y_td = C.params().touchdown_height();
    for r in &rows {
        assert_eq!(*r, by_hand(&base, &stable, 0.01, 30, (r.dx, r.y)));
        let (outcome, failure) = if r.y < y_td {
            ("failed", "invalid_apex")
        } else {
            ("converged", "")
        };
        assert_eq!(
            (r.outcome.as_str(), r.failure.as_str()),
            (outcome, failure),
            "{r:?}"
        );
        assert_eq!(r.steps, Some(0), "{r:?}");
    }
    assert_eq!(rows.iter().filter(|r| r.outcome == "failed").count(), 4);
}

/// `bslip basin` at C on [`C_GRID`] with `format`.
fn c_basin(format: &[&'static str]) -> Vec<&'static str> {
    at(&["basin"], &C, &[&C_GRID[..], format].concat())
}

#[test]
fn csv_json_and_summary_describe_the_same_cells() {
    let rows = rows_of(&stdout_of(&c_basin(&["--csv"])));
    // Row order: y, then Δx.
    let (dx0, y0) = (-0.15, 0.973);
    for (n, r) in rows.iter().enumerate() {
        let (i, j) = (n % 7, n / 7);
        assert!(
            (r.dx.unwrap() - (dx0 + 0.05 * i as f64)).abs() < 1e-12,
            "{r:?}"
        );
        assert!((r.y - (y0 + 0.006 * j as f64)).abs() < 1e-12, "{r:?}");
        match r.outcome.as_str() {
            "converged" => assert!(r.target.is_some() && r.steps.is_some() && r.failure.is_empty()),
            "failed" => {
                assert!(r.target.is_none() && r.steps.is_some());
                assert!(
                    FailureKind::ALL.iter().any(|k| k.code() == r.failure),
                    "{r:?}"
                );
            }
            "wandering" => assert!(r.target.is_none() && r.steps.is_none() && r.failure.is_empty()),
            other => panic!("outcome {other}"),
        }
    }
    let v = json_of(&c_basin(&["--json"]));
    for key in ["params", "grid", "settings", "attractors", "cells"] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["params"]["alpha_deg"], C.alpha_deg);
    assert_eq!(v["grid"]["gait"], "walking");
    assert_eq!(
        (v["grid"]["columns"].as_u64(), v["grid"]["rows"].as_u64()),
        (Some(7), Some(5))
    );
    assert_eq!(v["grid"]["dx"]["step"], 0.05);
    assert_eq!(v["grid"]["y"]["from"], 0.973);
    assert_eq!(
        (
            v["settings"]["steps"].as_u64(),
            v["settings"]["radius"].as_f64()
        ),
        (Some(6), Some(0.01))
    );
    // The attractors as fixed-points --json gives them, with the words.
    let attractors = v["attractors"].as_array().unwrap();
    let fps = json_of(&at(&["fixed-points"], &C, &["--json"]));
    let best = &fps["fixed_points"][fps["best"].as_u64().unwrap() as usize];
    assert_eq!(attractors.len(), 1);
    assert_eq!(&attractors[0], best);
    for key in ["eigenvalues", "eigenvectors", "stability", "speed", "peaks"] {
        assert!(attractors[0].get(key).is_some(), "missing {key}");
    }
    // The cells: the CSV's, in its order, the very same numbers.
    let cells = v["cells"].as_array().unwrap();
    assert_eq!(cells.len(), rows.len());
    for (c, r) in cells.iter().zip(&rows) {
        assert_eq!(c["dx"].as_f64().map(f64::to_bits), r.dx.map(f64::to_bits));
        assert_eq!(c["y"].as_f64().unwrap().to_bits(), r.y.to_bits());
        assert_eq!(c["outcome"], r.outcome.as_str());
        assert_eq!(c["target"].as_u64().map(|t| t as usize), r.target);
        let steps = match r.outcome.as_str() {
            "failed" => c["step"].as_u64(),
            _ => c["steps"].as_u64(),
        };
        assert_eq!(steps.map(|s| s as u32), r.steps, "{c}");
        assert_eq!(c["failure"].as_str().unwrap_or(""), r.failure);
    }
    // The summary: the attractor with its words, then the counts of the CSV.
    let text = stdout_of(&c_basin(&[]));
    let words = attractors[0]["stability"]["sentence"].as_str().unwrap();
    assert!(text.contains("target 0: walking STABLE"), "{text}");
    assert!(text.contains(&format!("\n   {words}\n")), "{text}");
    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    for r in &rows {
        let key = match r.outcome.as_str() {
            "converged" => format!("converged to target {}", r.target.unwrap()),
            "failed" => {
                let kind = FailureKind::ALL
                    .iter()
                    .find(|k| k.code() == r.failure)
                    .unwrap();
                format!("failed: {} ({})", kind.label(), kind.code())
            }
            _ => "wandering (6 steps)".to_string(),
        };
        *counts.entry(key).or_default() += 1;
    }
    for (what, n) in &counts {
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with(what.as_str()))
            .unwrap_or_else(|| panic!("no line {what}: {text}"));
        assert!(line.contains(&format!(" {n} cells")), "{line}: {n}");
    }
    let listed = text.lines().filter(|l| l.contains(" cells ")).count();
    assert_eq!(listed, counts.len(), "{text}");
}

#[test]
fn the_default_grid_is_the_region_of_apex_states() {
    // Walking: 101 × 101, y from y_TD to l0, Δx within ±l0 cos α0.
    let v = json_of(&at(&["basin"], &A, &["--steps", "1", "--json"]));
    let (g, alpha) = (&v["grid"], A.alpha_deg.to_radians());
    assert_eq!(
        (g["columns"].as_u64(), g["rows"].as_u64()),
        (Some(101), Some(101))
    );
    let close = |a: &Value, b: f64| (a.as_f64().unwrap() - b).abs() < 1e-12;
    assert!(
        close(&g["y"]["from"], alpha.sin()) && close(&g["y"]["to"], 1.0),
        "{g}"
    );
    assert!(
        close(&g["dx"]["from"], -alpha.cos()) && close(&g["dx"]["to"], alpha.cos()),
        "{g}"
    );
    assert_eq!(v["cells"].as_array().unwrap().len(), 101 * 101);
    // Running: y from y_TD to Es/(m g), no Δx.
    let v = json_of(&at(
        &["basin"],
        &RUNNING,
        &["--gait", "running", "--steps", "1", "--json"],
    ));
    let g = &v["grid"];
    assert!(
        g["dx"].is_null() && g["columns"] == 1 && g["rows"] == 101,
        "{g}"
    );
    assert!(close(&g["y"]["to"], RUNNING.energy / (80.0 * 9.81)), "{g}");
    assert!(v["cells"][0].get("dx").is_none());
}

#[test]
fn bad_basin_arguments_are_one_line_naming_the_flag_and_range() {
    let basin = |extra: &[&'static str]| set(&at(&["basin"], &A, &[]), extra);
    let cap = arg(format!("at most {MAX_BASIN_CELLS} cells per basin"));
    let steps = arg(format!("1 <= steps <= {MAX_STEPS}"));
    let dx_allowed = "FROM:TO:STEP or one value, finite numbers of metres";
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            basin(&["--dx", "0.3:-0.3:0.01"]),
            vec!["invalid --dx 0.3:-0.3:0.01: to must be >= from", dx_allowed],
        ),
        (
            basin(&["--dx", "abc"]),
            vec!["invalid --dx abc", dx_allowed],
        ),
        (
            basin(&["--dx", "-inf:0:0.1"]),
            vec!["--dx -inf:0:0.1", "finite"],
        ),
        (
            basin(&["--dx", "1:2:3:4"]),
            vec!["--dx 1:2:3:4", dx_allowed],
        ),
        (
            basin(&["--y", "0.9:1:0"]),
            vec!["--y 0.9:1:0", "step must be > 0"],
        ),
        (
            basin(&["--y", "0:1:0.01"]),
            vec!["invalid --y 0:1:0.01: every value must lie in y > 0 m"],
        ),
        (basin(&["--y", "-1.5e-9"]), vec!["--y -1.5e-9", "y > 0 m"]),
        (
            basin(&["--y", "0.94:1:1e-7"]),
            vec!["--y 0.94:1:1e-7", "at most 100000 values per axis"],
        ),
        (
            // 1201 × 1201 cells: each axis is fine alone.
            basin(&["--dx", "-0.3:0.3:0.0005", "--y", "0.94:1:0.00005"]),
            vec![
                "--dx -0.3:0.3:0.0005 (1201 values)",
                "--y 0.94:1:5e-5 (1201 values)",
                "1442401 cells",
                cap,
            ],
        ),
        (
            basin(&["--y", "0.94:1:0.000001"]),
            vec![
                "default --dx (101 values)",
                "--y 0.94:1:1e-6",
                "6060101 cells",
                cap,
            ],
        ),
        (basin(&["--steps", "0"]), vec!["--steps '0'", steps]),
        (basin(&["--steps", "10001"]), vec!["--steps '10001'", steps]),
        (basin(&["--steps", "-3"]), vec!["--steps '-3'", steps]),
        (
            basin(&["--radius", "-1"]),
            vec!["--radius '-1'", "0 < radius <= 0.1 (units of l0)"],
        ),
        // A radius of the whole section counted cells whose first step
        // fails as arrived.
        (
            basin(&["--radius", "1e308"]),
            vec!["--radius '1e308'", "0 < radius <= 0.1"],
        ),
        (
            basin(&["--radius", "nan"]),
            vec!["--radius 'nan'", "0 < radius"],
        ),
        (
            basin(&["--radius", "0"]),
            vec!["--radius '0'", "0 < radius <= 0.1"],
        ),
        (
            basin(&["--gait", "hopping"]),
            vec!["invalid --gait 'hopping': not a gait; allowed values are walking, running"],
        ),
        (
            basin(&["--gait", "running", "--dx", "0"]),
            vec!["--dx", "walking only"],
        ),
        (
            basin(&["--csv", "--json"]),
            vec!["--csv cannot be used with --json"],
        ),
        (
            basin(&["--alpha", "95"]),
            vec!["--alpha 95", "0 < alpha < 90 deg"],
        ),
        (
            vec!["basin", "--alpha", "69"],
            vec!["--k", "k > 0 N/m", "--energy"],
        ),
    ];
    for (args, needles) in &cases {
        assert_usage_error(&bslip_within(args, QUICK), args, needles);
    }
    // Negative numbers are values of the axes, not options.
    let rows = rows_of(&stdout_of(&basin(&[
        "--dx",
        "-0.3:-0.1:0.1",
        "--y",
        "0.97",
        "--steps",
        "1",
        "--csv",
    ])));
    let dx: Vec<f64> = rows.iter().map(|r| r.dx.unwrap()).collect();
    assert_eq!(dx, [-0.3, -0.2, -0.1]);
}

#[test]
fn figure_basin_writes_an_svg_of_the_basin() {
    let dir = crate::scratch("basin");
    let file = dir.join("basin.svg");
    let path = arg(file.display().to_string());
    let base = ["figure", "basin", "--out", path];
    let out = stdout_of(&[&base[..], &C_GRID].concat());
    assert_eq!(out, format!("wrote {path}\n"));
    let svg = std::fs::read_to_string(&file).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    std::fs::remove_file(&file).unwrap();
    // Preset A by default: its two fixed points with |λ|max, the stable
    // one's turn per step, the legend of the outcomes present, the words.
    let grid = [
        "--steps",
        "3",
        "--dx",
        "-0.1:0.1:0.02",
        "--y",
        "0.94:1:0.006",
    ];
    stdout_of(&[&base[..], &grid].concat());
    let svg = std::fs::read_to_string(&file).unwrap();
    for needle in [
        "basin of attraction, A: α0 = 69°, k = 14 kN/m, Es = 816 J",
        "#1 |λ|max 0.978, turns 35°/step",
        "#2 |λ|max 1.431",
        "within N = 3 steps",
        "arrives at #1",
        "fails: takes off",
        "a disturbance shrinks to half in 31.2 steps and turns 35° per step",
        "unstable: a 1 mm error grows ×1.43 per step",
    ] {
        assert!(svg.contains(needle), "{needle}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
    // A basin is at one parameter set.
    let args = set(&base, &["--alpha", "60:70:1"]);
    assert_usage_error(
        &bslip_within(&args, QUICK),
        &args,
        &["--alpha 60:70:1", "one value"],
    );
    let args = [&base[..], &["--steps", "0"]].concat();
    assert_usage_error(&bslip_within(&args, QUICK), &args, &["--steps"]);
    assert!(!file.exists());
}

/// `--start-dx/--start-y` near B's Neimark–Sacker curve (67.75°,
/// 6.75 kN/m, 816 J), where the search finds no stable gait: the basin's
/// attractor is the stable gait Newton finds from the start, the same as
/// `fixed-points --dx --y` finds, and a cell on it arrives there at once;
/// without the start there is no attractor and nothing arrives.
#[test]
fn a_basin_from_a_start_has_the_attractor_the_search_misses() {
    let cell = ["--dx", "0.131788151", "--y", "0.985536898", "--json"];
    let base = [&crate::NEAR_NS[..], &cell[..]].concat();
    let plain = json_of(&[&["basin"][..], &base[..]].concat());
    assert_eq!(
        plain["attractors"].as_array().map(Vec::len),
        Some(0),
        "{plain}"
    );
    assert_ne!(plain["cells"][0]["outcome"], "converged", "{plain}");
    let (dx, y) = crate::NEAR_NS_START;
    let start = ["--start-dx", dx, "--start-y", y];
    let with = json_of(&[&["basin"][..], &base[..], &start[..]].concat());
    let attractors = with["attractors"].as_array().unwrap();
    assert_eq!(attractors.len(), 1, "{with}");
    assert_eq!(attractors[0]["found_by"], "newton_from_guess");
    let fp = json_of(
        &[
            &["fixed-points"][..],
            &crate::NEAR_NS[..],
            &["--dx", dx, "--y", y, "--json"],
        ]
        .concat(),
    );
    let stable = fp["fixed_points"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["stable"] == true)
        .cloned()
        .unwrap();
    assert_eq!(attractors[0]["dx"], stable["dx"]);
    assert_eq!(attractors[0]["y"], stable["y"]);
    assert_eq!(with["cells"][0]["outcome"], "converged", "{with}");
}

/// `figure basin --start-dx/--start-y` near B's Neimark–Sacker curve draws
/// the attractor the start finds (the search finds none there), numbered
/// and with the cells that arrive at it, as `bslip basin` counts them; the
/// other figures refuse the start.
#[test]
fn figure_basin_from_a_start_draws_its_attractor() {
    let dir = crate::scratch("basin-start");
    let file = dir.join("basin.svg");
    let path = arg(file.display().to_string());
    let grid = [
        "--dx",
        "0.11:0.15:0.01",
        "--y",
        "0.984:0.988:0.001",
        "--steps",
        "60",
    ];
    let base = [
        &["figure", "basin", "--out", path][..],
        &crate::NEAR_NS[..],
        &grid[..],
    ]
    .concat();
    stdout_of(&base);
    let plain = std::fs::read_to_string(&file).unwrap();
    assert!(
        !plain.contains("arrives at #"),
        "no attractor without the start"
    );
    let (dx, y) = crate::NEAR_NS_START;
    let start = ["--start-dx", dx, "--start-y", y];
    stdout_of(&[&base[..], &start[..]].concat());
    let with = std::fs::read_to_string(&file).unwrap();
    let counted = json_of(
        &[
            &["basin"][..],
            &crate::NEAR_NS[..],
            &grid[..],
            &start[..],
            &["--json"][..],
        ]
        .concat(),
    );
    let attractors = counted["attractors"].as_array().unwrap();
    assert_eq!(attractors.len(), 1, "{counted}");
    let cells = counted["cells"].as_array().unwrap();
    let arrived = cells.iter().filter(|c| c["outcome"] == "converged").count();
    assert!(arrived > 0, "{counted}");
    assert!(with.contains("arrives at #"), "its cells in the legend");
    assert!(
        with.contains(&format!(
            "|λ|max {:.3}",
            attractors[0]["max_abs_eigenvalue"].as_f64().unwrap()
        )),
        "its |λ|max as `basin` gives it"
    );
    std::fs::remove_dir_all(&dir).unwrap();
    let args = [
        "figure",
        "4b",
        "--out",
        "x.svg",
        "--start-dx",
        dx,
        "--start-y",
        y,
    ];
    assert_usage_error(
        &bslip_within(&args, QUICK),
        &args,
        &["--start-dx", "figure basin"],
    );
}
