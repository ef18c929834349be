//! The parameter-domain scan: agreement with the single-point analysis,
//! continuation against the full search, axis validation, and the CLI's
//! `scan` and `figure` output.

use bslip::model::maps::fixed_points::{polish_walking, SearchConfig};
use bslip::model::maps::gait::GaitChoice;
use bslip::model::maps::return_map::walking_map;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::{ParamName, Params};
use bslip::model::studies::report::{best, fixed_point_reports};
use bslip::model::studies::scan::{
    scan_cell, scan_grid, scan_line, Axis, AxisProblem, Cell, CellClass, CellSource, Guess,
    ScanError, ScanGrid, ScanMethod, ScanSettings,
};
use std::path::PathBuf;
use std::process::{Command, Output};

fn axis(from: f64, to: f64, step: f64) -> Axis {
    Axis { from, to, step }
}

/// The class the single-point analysis gives `p`: most stable stable fixed point's.
fn single_point(p: &Params, gait: GaitChoice) -> (CellClass, Option<(Option<f64>, f64, f64)>) {
    let reports = fixed_point_reports(p, &SolverConfig::default(), &SearchConfig::default(), gait);
    match best(&reports) {
        None => (CellClass::None, None),
        Some(r) => {
            let fp = &r.fixed_point;
            let s = r.summary.expect("a stable gait is analysable");
            let class = match fp.gait {
                bslip::model::maps::gait::Gait::Walking => CellClass::Walking {
                    peaks: s.peaks,
                    symmetric: s.symmetric,
                },
                bslip::model::maps::gait::Gait::Running => CellClass::Running,
            };
            (class, Some((fp.dx, fp.y, fp.max_abs_eigenvalue)))
        }
    }
}

fn assert_same_point(cell: &Cell, expected: (Option<f64>, f64, f64), what: &str) {
    let (dx, y, lam) = expected;
    assert!((cell.y.unwrap() - y).abs() < 1e-7, "{what}: {cell:?}");
    if let Some(dx) = dx {
        assert!((cell.dx.unwrap() - dx).abs() < 1e-7, "{what}: {cell:?}");
    }
    assert!(
        (cell.max_abs_eigenvalue.unwrap() - lam).abs() < 1e-4,
        "{what}: {cell:?}"
    );
}

#[test]
fn scan_class_at_the_literature_cells_equals_the_single_point_analysis() {
    // (name, α0, k, Es, gait): A, B, C at 816 J and spring–mass running.
    let cases = [
        ("A", 69.0, 14_000.0, 816.0, GaitChoice::Walking),
        ("B", 73.0, 14_000.0, 816.0, GaitChoice::Walking),
        ("C", 76.5, 20_000.0, 816.0, GaitChoice::Walking),
        ("running", 68.0, 20_000.0, 1785.0, GaitChoice::Running),
        ("A, both gaits", 69.0, 14_000.0, 816.0, GaitChoice::Both),
    ];
    for (name, alpha, k, energy, gait) in cases {
        let p = Params::paper(alpha, k, energy).unwrap();
        let (class, point) = single_point(&p, gait);
        assert_ne!(class, CellClass::None, "{name} has a stable gait");
        let settings = ScanSettings::new(gait);
        // Alone: the search.
        let alone = scan_cell(&p, &settings, &Guess::default());
        assert_eq!(alone.class, class, "{name} alone");
        assert_same_point(&alone, point.unwrap(), name);
        assert_eq!(alone.found_by, CellSource::Search, "{name}");
        // In a line, with continuation from its left neighbours: the same
        // answer, and it is the search's (continuation found nothing better).
        let line: Vec<Params> = [-0.5, -0.25, 0.0]
            .iter()
            .map(|d| Params::paper(alpha + d, k, energy).unwrap())
            .collect();
        let cells = scan_line(&line, &[], &settings);
        let cell = &cells[2];
        assert_eq!(cell.class, class, "{name} in a line");
        assert_same_point(cell, point.unwrap(), name);
        assert_eq!(cell.found_by, CellSource::Search, "{name}");
        assert!(cell.stable && cell.speed.is_some() && cell.peaks.is_some());
    }
}

/// Scans `grid` both ways and checks the default against the full search
/// cell by cell: where the full search finds a stable fixed point, the
/// default gives the same class and fixed point, unless continuation found
/// a more stable one the seeds miss; where it finds none, the default gives
/// none or such an extra. Every extra is re-verified: Newton from it stays
/// put, the map returns it, and the iteration from 1e-6 m away contracts
/// at the rate |λ|.
/// Returns (stable cells of the full search, extras).
fn default_equals_full(grid: &ScanGrid) -> (usize, usize) {
    let fast = scan_grid(grid, &ScanSettings::new(GaitChoice::Walking));
    let full = scan_grid(
        grid,
        &ScanSettings {
            method: ScanMethod::FullSearch,
            ..ScanSettings::new(GaitChoice::Walking)
        },
    );
    assert_eq!(fast.len(), grid.cells());
    assert!(full.iter().all(|c| c.found_by == CellSource::Search));
    let cfg = SolverConfig::default();
    let (mut stable, mut added) = (0, 0);
    for (f, r) in fast.iter().zip(&full) {
        assert_eq!((f.alpha_deg, f.k, f.energy), (r.alpha_deg, r.k, r.energy));
        stable += r.stable as usize;
        if f.found_by == CellSource::Search {
            assert_eq!(f.class, r.class, "{f:?} vs {r:?}");
            if r.stable {
                let expected = (r.dx, r.y.unwrap(), r.max_abs_eigenvalue.unwrap());
                assert_same_point(f, expected, "cell");
            }
            continue;
        }
        // An extra: stable, more stable than anything the search found here.
        added += 1;
        assert!(f.stable, "{f:?}");
        if r.stable {
            assert!(
                f.max_abs_eigenvalue < r.max_abs_eigenvalue,
                "{f:?} vs {r:?}"
            );
        }
        let p = Params::paper(f.alpha_deg, f.k, f.energy).unwrap();
        let s = [f.dx.unwrap(), f.y.unwrap()];
        let again = polish_walking(&p, &cfg, &SearchConfig::default(), s).unwrap();
        assert!(again.stable && (again.y - s[1]).abs() < 1e-8, "{f:?}");
        let image = walking_map(&p, &cfg, s).unwrap();
        assert!((image[0] - s[0]).hypot(image[1] - s[1]) < 1e-9, "{f:?}");
        // The iteration from 1e-6 m away contracts at the rate |λ|.
        // (Over the middle half of the approach, above the map's noise.)
        let mut v = [s[0], s[1] + 1e-6];
        let mut dist = Vec::new();
        while dist.len() < 2000 && dist.last().is_none_or(|d| *d > 1e-10) {
            v = walking_map(&p, &cfg, v).unwrap();
            dist.push((v[0] - s[0]).hypot(v[1] - s[1]));
        }
        // The envelope (maxima over 10 steps) smooths a complex pair's turning.
        let (i, j) = (dist.len() / 4, dist.len() * 3 / 4);
        assert!(*dist.last().unwrap() < 1e-10 && j > i + 10, "{f:?}");
        let envelope = |k: usize| {
            dist[k..(k + 10).min(dist.len())]
                .iter()
                .cloned()
                .fold(0.0, f64::max)
        };
        let rate = (envelope(j) / envelope(i)).powf(1.0 / (j - i) as f64);
        let lambda = f.max_abs_eigenvalue.unwrap();
        assert!((rate - lambda).abs() < 0.02, "{f:?}: rate {rate}");
    }
    (stable, added)
}

fn coarse_slice(energy: f64) -> ScanGrid {
    ScanGrid::new(
        axis(60.0, 80.0, 1.25),
        axis(5_000.0, 30_000.0, 2_500.0),
        Axis::single(energy),
    )
    .unwrap()
}

#[test]
fn the_default_scan_equals_the_full_search_at_816_j() {
    let (stable, added) = default_equals_full(&coarse_slice(816.0));
    assert!(
        stable >= 10,
        "the slice crosses the walking domain: {stable}"
    );
    assert!(added * 5 <= stable, "{added} added to {stable}");
}

#[test]
fn the_default_scan_equals_the_full_search_at_780_j() {
    // Multi-peak walking: the part of figure 4 the old screen got wrong.
    let (stable, _) = default_equals_full(&coarse_slice(780.0));
    assert!(stable >= 5, "{stable}");
}

#[test]
fn the_default_scan_equals_the_full_search_at_800_j() {
    let (stable, _) = default_equals_full(&coarse_slice(800.0));
    assert!(stable >= 5, "{stable}");
}

#[test]
fn the_default_scan_equals_the_full_search_at_850_j() {
    let (stable, _) = default_equals_full(&coarse_slice(850.0));
    assert!(stable >= 5, "{stable}");
}

#[test]
fn the_default_scan_finds_stable_walking_at_72_deg_15_kn_780_j() {
    // The old screen called this cell none (issue #7); the full search and
    // `bslip fixed-points` find stable 4-peak walking.
    let p = Params::paper(72.0, 15_000.0, 780.0).unwrap();
    let (class, point) = single_point(&p, GaitChoice::Walking);
    assert_eq!(
        class,
        CellClass::Walking {
            peaks: 4,
            symmetric: false
        }
    );
    let cell = scan_cell(
        &p,
        &ScanSettings::new(GaitChoice::Walking),
        &Guess::default(),
    );
    assert_eq!(cell.class, class);
    assert_same_point(&cell, point.unwrap(), "72/15000/780");
}

#[test]
fn every_stable_cell_is_analysed_and_lower_energies_have_more_peaks() {
    // Toward lower energies the walking domains have more force peaks
    // (paper §4): the most peaks at 780 J exceed those at 816 J.
    let most_peaks = |energy: f64| {
        let grid = ScanGrid::new(
            axis(64.0, 76.0, 1.0),
            axis(12_000.0, 24_000.0, 4_000.0),
            Axis::single(energy),
        )
        .unwrap();
        let cells = scan_grid(&grid, &ScanSettings::new(GaitChoice::Walking));
        let stable: Vec<&Cell> = cells.iter().filter(|c| c.stable).collect();
        assert!(!stable.is_empty(), "{energy} J");
        for c in &stable {
            assert!(c.peaks.unwrap() >= 1 && c.speed.is_some(), "{c:?}");
            match c.class {
                CellClass::Walking { peaks, symmetric } => {
                    assert_eq!(Some(peaks), c.peaks);
                    assert_eq!(Some(symmetric), c.symmetric);
                }
                other => panic!("walking scan gave {other:?}"),
            }
        }
        for c in cells.iter().filter(|c| !c.stable) {
            assert!(c.dx.is_none() && c.y.is_none() && c.peaks.is_none() && c.speed.is_none());
        }
        stable.iter().map(|c| c.peaks.unwrap()).max().unwrap()
    };
    let (low, high) = (most_peaks(780.0), most_peaks(816.0));
    assert!(high >= 2, "{high}");
    assert!(low > high, "780 J: {low} peaks, 816 J: {high}");
}

#[test]
fn axes_count_their_values_and_print_them_as_typed() {
    let cases = [
        (axis(60.0, 80.0, 0.25), 81, 80.0),
        (axis(5_000.0, 30_000.0, 250.0), 101, 30_000.0),
        (axis(1.0, 2.0, 0.3), 4, 1.9),
        (Axis::single(816.0), 1, 816.0),
    ];
    for (a, n, last) in cases {
        assert_eq!(a.len(), n, "{a}");
        assert_eq!(a.value(n - 1), last, "{a}");
        assert_eq!(a.values().len(), n);
    }
    assert_eq!(axis(60.0, 61.0, 0.1).value(3), 60.3);
}

#[test]
fn bad_axes_are_typed_errors_naming_the_axis_and_range() {
    use AxisProblem::*;
    let cases = [
        (ParamName::Alpha0, "60:95:1", OutOfRange),
        (ParamName::Alpha0, "0:10:1", OutOfRange),
        (ParamName::Alpha0, "60:80", Syntax),
        (ParamName::Stiffness, "5000:1000:250", Reversed),
        (ParamName::Stiffness, "1000:2000:0", StepNotPositive),
        (ParamName::Stiffness, "1000:2000:-5", StepNotPositive),
        (ParamName::Stiffness, "-1000:2000:5", OutOfRange),
        (ParamName::Stiffness, "1:inf:1", NotFinite),
        (ParamName::Energy, "abc", Syntax),
        (ParamName::Energy, "nan", NotFinite),
        (ParamName::Energy, "1:10000000:1", TooManyValues),
    ];
    for (name, text, problem) in cases {
        let err = Axis::parse(name, text).unwrap_err();
        match &err {
            ScanError::Axis {
                axis, problem: p, ..
            } => {
                assert_eq!((*axis, *p), (name, problem), "{text}");
            }
            other => panic!("{text}: {other:?}"),
        }
        // Named in the model's terms; the CLI adds its flag syntax.
        let msg = err.to_string();
        assert!(msg.contains(&format!("{} axis", name.as_str())), "{msg}");
        assert!(!msg.contains("--"), "{msg}");
        assert!(msg.contains(text.trim()), "{msg}");
        if problem == OutOfRange {
            assert!(msg.contains(name.allowed()), "{msg}");
        }
    }
    let too_many = ScanGrid::new(
        axis(1.0, 89.0, 0.01),
        axis(1.0, 100_000.0, 10.0),
        Axis::single(816.0),
    );
    assert!(matches!(too_many, Err(ScanError::TooManyCells { .. })));
}

fn bslip(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bslip"))
        .args(args)
        .output()
        .expect("bslip runs")
}

const COLUMNS: [&str; 11] = [
    "alpha_deg",
    "k",
    "energy",
    "class",
    "peaks",
    "symmetric",
    "stable",
    "dx",
    "y",
    "max_abs_eigenvalue",
    "speed",
];

#[test]
fn scan_cli_writes_one_csv_row_per_cell() {
    let out = bslip(&[
        "scan",
        "--energy",
        "816",
        "--alpha",
        "68:70:1",
        "--k",
        "12000:14000:2000",
        "--csv",
    ]);
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), COLUMNS.join(","));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 3 * 2);
    let mut seen = Vec::new();
    for r in &rows {
        assert_eq!(r.len(), COLUMNS.len(), "{r:?}");
        let (alpha, k): (f64, f64) = (r[0].parse().unwrap(), r[1].parse().unwrap());
        assert_eq!(r[2], "816");
        seen.push((alpha, k));
        let p = Params::paper(alpha, k, 816.0).unwrap();
        let (class, _) = single_point(&p, GaitChoice::Walking);
        assert_eq!(r[3], class_name(&class), "{r:?}");
        assert_eq!(r[6] == "true", class != CellClass::None);
        for col in [4, 5, 7, 8, 9, 10] {
            assert_eq!(r[col].is_empty(), r[6] == "false", "{r:?}");
        }
    }
    // A is in the grid, and stable.
    assert!(rows
        .iter()
        .any(|r| r[0] == "69" && r[1] == "14000" && r[6] == "true"));
    seen.sort_by(|a, b| a.partial_cmp(b).unwrap());
    seen.dedup();
    assert_eq!(seen.len(), 6);

    let out = bslip(&[
        "scan", "--energy", "816", "--alpha", "69", "--k", "14000", "--json",
    ]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let cells = v["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 1);
    for key in COLUMNS {
        assert!(cells[0].get(key).is_some(), "missing {key}");
    }
    assert_eq!(cells[0]["class"]["kind"], "walking");
    assert_eq!(cells[0]["class"]["peaks"], cells[0]["peaks"]);
}

fn class_name(c: &CellClass) -> &'static str {
    c.name()
}

#[test]
fn scan_cli_rejects_bad_axes_with_exit_2_and_one_line() {
    let cases = [
        (
            ["--energy", "816", "--alpha", "60:95:1", "--k", "1000"],
            "--alpha",
        ),
        (["--energy", "816", "--alpha", "60", "--k", "9:1:1"], "--k"),
        (
            ["--energy", "0:10:1", "--alpha", "60", "--k", "1000"],
            "--energy",
        ),
    ];
    for (args, name) in cases {
        let mut all = vec!["scan"];
        all.extend(args);
        let out = bslip(&all);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(name), "{err}");
        assert!(out.stdout.is_empty());
    }
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bslip-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn figure_cli_writes_svg_files() {
    let dir = temp_dir("figures");
    let path = |f: &str| dir.join(f).to_string_lossy().into_owned();
    let runs: [(&str, Vec<String>); 3] = [
        ("fig3.svg", vec!["3".into()]),
        (
            "fig4b.svg",
            ["4b", "--alpha", "67:75:2", "--k", "12000:16000:2000"]
                .map(String::from)
                .to_vec(),
        ),
        (
            "fig4a.svg",
            [
                "4a",
                "--alpha",
                "66:72:3",
                "--k",
                "14000:20000:6000",
                "--walking-energy",
                "800:820:20",
                "--running-energy",
                "1785",
            ]
            .map(String::from)
            .to_vec(),
        ),
    ];
    for (file, args) in runs {
        let out_path = path(file);
        let mut all: Vec<&str> = vec!["figure"];
        all.extend(args.iter().map(|s| s.as_str()));
        all.extend(["--out", out_path.as_str()]);
        let out = bslip(&all);
        assert!(out.status.success(), "{file}: {out:?}");
        let svg = std::fs::read_to_string(&out_path).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{file}"
        );
        assert!(svg.contains("<text"), "{file} has labels");
    }
    let fig3 = std::fs::read_to_string(path("fig3.svg")).unwrap();
    for label in ["A:", "B:", "C:", "Fy", "inverted pendulum", "ΔEp"] {
        assert!(fig3.contains(label), "figure 3 lacks {label}");
    }
    let fig4b = std::fs::read_to_string(path("fig4b.svg")).unwrap();
    assert!(fig4b.contains("<rect") && fig4b.contains("\nA\n</text>"));
    // A bad figure name and an unwritable path.
    assert_eq!(
        bslip(&["figure", "5", "--out", &path("x.svg")])
            .status
            .code(),
        Some(2)
    );
    let nowhere = dir.join("missing-dir").join("f.svg");
    let out = bslip(&["figure", "3", "--out", nowhere.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    std::fs::remove_dir_all(&dir).ok();
}
