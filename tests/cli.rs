//! The real `bslip` binary: commands, output shapes, errors and exit codes.

#![cfg(not(target_arch = "wasm32"))]

use bslip::model::maps::step::{running_step, walking_step};
use bslip::model::plant::apex::WalkingApex;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::{ParamSpec, Params};
use bslip::model::studies::scan::MAX_CELLS;
use std::io::Read;
use std::process::{Command, Output, Stdio};
use std::thread;
use std::time::{Duration, Instant};

/// How long a command that must fail at once (a usage error) may take
/// before the test kills it and fails: not a performance bar, a hang guard.
const QUICK: Duration = Duration::from_secs(5);
/// The same guard for the commands that compute (each takes well under a second).
const SLOW: Duration = Duration::from_secs(120);

/// Runs the binary; kills it and fails the test if it has not returned
/// within `limit`.
fn bslip_within(args: &[&str], limit: Duration) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_bslip"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("bslip runs");
    let drain = |mut r: Box<dyn Read + Send>| {
        thread::spawn(move || {
            let mut v = Vec::new();
            r.read_to_end(&mut v).map(|_| v)
        })
    };
    let stdout = drain(Box::new(child.stdout.take().expect("piped")));
    let stderr = drain(Box::new(child.stderr.take().expect("piped")));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("bslip {args:?} did not return within {limit:?}: killed");
        }
        thread::sleep(Duration::from_millis(5));
    };
    Output {
        status,
        stdout: stdout.join().expect("reader").expect("stdout"),
        stderr: stderr.join().expect("reader").expect("stderr"),
    }
}

fn bslip(args: &[&str]) -> Output {
    bslip_within(args, SLOW)
}

const A: [&str; 6] = ["--alpha", "69", "--k", "14000", "--energy", "816"];

fn with(base: &[&str], extra: &[&str]) -> Vec<String> {
    base.iter().chain(extra).map(|s| s.to_string()).collect()
}

fn run(args: Vec<String>) -> Output {
    let refs: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
    bslip(&refs)
}

/// `base` with each `--flag value` pair of `extra` replacing the flag's
/// value in `base`, or appended.
fn set<'a>(base: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = base.to_vec();
    for pair in extra.chunks(2) {
        match v.iter().position(|x| *x == pair[0]) {
            Some(i) if pair.len() == 2 => v[i + 1] = pair[1],
            _ => v.extend(pair),
        }
    }
    v
}

/// Asserts a usage error: exit 2, nothing on stdout, one line on stderr that
/// contains every needle and no number longer than 25 characters. Returns the line.
fn assert_usage_error(out: &Output, args: &[&str], needles: &[&str]) -> String {
    let err = String::from_utf8(out.stderr.clone()).expect("utf-8");
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.stdout.is_empty(), "{args:?}: stdout not empty");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
    for needle in needles {
        assert!(err.contains(needle), "{args:?}: {err} lacks {needle:?}");
    }
    let is_num = |c: char| c.is_ascii_digit() || ".eE+-".contains(c);
    for token in err.split(|c: char| !is_num(c)) {
        if token.chars().any(|c| c.is_ascii_digit()) {
            assert!(token.len() <= 25, "{args:?}: number {token} in {err}");
        }
    }
    err
}

#[test]
fn fixed_points_json_has_the_documented_shape() {
    let out = run(with(&["fixed-points"], &[&A[..], &["--json"]].concat()));
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["params"]["alpha_deg"], 69.0);
    assert!((v["params"]["k_hat"].as_f64().unwrap() - 14000.0 / (80.0 * 9.81)).abs() < 1e-9);
    let fps = v["fixed_points"].as_array().unwrap();
    assert!(!fps.is_empty());
    let stable: Vec<_> = fps.iter().filter(|f| f["stable"] == true).collect();
    assert_eq!(stable.len(), 1);
    let f = stable[0];
    for key in [
        "gait",
        "dx",
        "y",
        "eigenvalues",
        "max_abs_eigenvalue",
        "stable",
        "speed",
        "step_length",
        "step_time",
        "double_support_time",
        "peaks",
        "symmetric",
        "recovery_percent",
    ] {
        assert!(f.get(key).is_some(), "missing {key}");
    }
    assert_eq!(f["gait"], "walking");
    assert_eq!(f["peaks"], 2);
    assert_eq!(f["symmetric"], true);
    let eig = f["eigenvalues"].as_array().unwrap();
    assert_eq!(eig.len(), 2);
    let modulus = eig
        .iter()
        .map(|l| l[0].as_f64().unwrap().hypot(l[1].as_f64().unwrap()))
        .fold(0.0, f64::max);
    assert!((modulus - f["max_abs_eigenvalue"].as_f64().unwrap()).abs() < 1e-12);
    // speed = step length / step time
    let speed = f["step_length"].as_f64().unwrap() / f["step_time"].as_f64().unwrap();
    assert!((speed - f["speed"].as_f64().unwrap()).abs() < 1e-12);
}

#[test]
fn running_fixed_points_have_no_dx_and_one_eigenvalue() {
    let out = bslip(&[
        "fixed-points",
        "--alpha",
        "68",
        "--k",
        "20000",
        "--energy",
        "1785",
        "--gait",
        "running",
        "--json",
    ]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let f = &v["fixed_points"][0];
    assert_eq!(f["gait"], "running");
    assert!(f["dx"].is_null());
    assert_eq!(f["eigenvalues"].as_array().unwrap().len(), 1);
}

#[test]
fn no_fixed_point_is_an_empty_list_and_success() {
    let out = bslip(&[
        "fixed-points",
        "--alpha",
        "60",
        "--k",
        "3000",
        "--energy",
        "816",
        "--json",
    ]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["fixed_points"].as_array().unwrap().len(), 0);
}

#[test]
fn bad_arguments_give_one_line_naming_the_range_and_exit_2() {
    let cases: [(&[&str], &str); 7] = [
        (
            &[
                "fixed-points",
                "--alpha",
                "95",
                "--k",
                "14000",
                "--energy",
                "816",
            ],
            "0 < alpha < 90 deg",
        ),
        (
            &[
                "fixed-points",
                "--alpha",
                "abc",
                "--k",
                "14000",
                "--energy",
                "816",
            ],
            "0 < alpha < 90 deg",
        ),
        (
            &[
                "fixed-points",
                "--alpha",
                "69",
                "--k",
                "-5",
                "--energy",
                "816",
            ],
            "k > 0 N/m",
        ),
        (
            &[
                "fixed-points",
                "--alpha",
                "69",
                "--k",
                "14000",
                "--energy",
                "nan",
            ],
            "energy > 0 J",
        ),
        (
            &[
                "fixed-points",
                "--alpha",
                "69",
                "--k",
                "14000",
                "--energy",
                "816",
                "--mass",
                "0",
            ],
            "1e-6 <= mass <= 1e6 kg",
        ),
        (
            &[
                "step", "--alpha", "69", "--k", "14000", "--energy", "816", "--dx", "0.5", "--y",
                "0.99",
            ],
            "exceeds l0",
        ),
        (
            &[
                "step", "--alpha", "69", "--k", "14000", "--energy", "816", "--dx", "0", "--y",
                "0.5",
            ],
            "y_TD",
        ),
    ];
    for (args, needle) in cases {
        assert_usage_error(&bslip_within(args, QUICK), args, &[needle]);
    }
    // A missing argument is a usage error too.
    let args = ["fixed-points", "--alpha", "69"];
    assert_usage_error(&bslip_within(&args, QUICK), &args, &["--k", "--energy"]);
}

#[test]
fn step_reports_the_next_apex_or_the_failure() {
    let out = run(with(
        &["step"],
        &[&A[..], &["--dx", "0", "--y", "0.97", "--json"]].concat(),
    ));
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["ok"], true);
    let events: Vec<&str> = v["step"]["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["event"].as_str().unwrap())
        .collect();
    assert_eq!(events, ["touchdown right", "takeoff left", "apex"]);
    let out = run(with(
        &["step"],
        &[&A[..], &["--dx", "0", "--y", "0.999", "--json"]].concat(),
    ));
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["ok"], false);
    assert_eq!(v["step"]["failure"], "took_off");
    let text = run(with(
        &["step"],
        &[&A[..], &["--dx", "0", "--y", "0.97"]].concat(),
    ));
    assert!(String::from_utf8(text.stdout)
        .unwrap()
        .contains("next apex"));
}

#[test]
fn pattern_csv_has_named_columns_with_units() {
    let out = run(with(
        &["pattern"],
        &[&A[..], &["--csv", "--samples", "51"]].concat(),
    ));
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "percent_stance,time_s,fx_bw,fy_bw,dy_m,d_ek_x_J,d_ep_J,pendulum_dy_m,double_support"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 51);
    assert_eq!(rows[0][0], 0.0);
    assert_eq!(rows[50][0], 100.0);
    // Double support at both ends of stance, single support in the middle.
    assert_eq!(rows[0][8], 1.0);
    assert_eq!(rows[25][8], 0.0);
    assert_eq!(rows[50][8], 1.0);
    // No stable gait: exit code 1 and a message.
    let out = bslip(&["pattern", "--alpha", "60", "--k", "3000", "--energy", "816"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("no stable walking fixed point"));
}

/// The `"key": number` tokens of a JSON text, as printed.
fn printed(text: &str, key: &str, value: f64) -> String {
    let token = serde_json::to_string(&value).unwrap();
    assert!(
        text.contains(&format!("\"{key}\": {token}")),
        "{key} = {token} is not printed as such"
    );
    token
}

#[test]
fn every_printed_fixed_point_is_accepted_back_by_step() {
    let cfg = SolverConfig::default();
    let sets: [(&str, &str, &str, &str); 4] = [
        ("69", "14000", "816", "walking"),   // A: dx 1.1e-10 and -0.054
        ("73", "14000", "816", "walking"),   // B: dx -7.8e-12
        ("76.5", "20000", "816", "walking"), // C
        ("68", "20000", "1785", "running"),  // running: y only
    ];
    let (mut negative, mut exponent, mut points) = (0, 0, 0);
    for (alpha, k, energy, gait) in sets {
        let base = [
            "--alpha", alpha, "--k", k, "--energy", energy, "--gait", gait,
        ];
        let out = run(with(&["fixed-points"], &[&base[..], &["--json"]].concat()));
        assert!(out.status.success(), "{out:?}");
        let text = String::from_utf8(out.stdout).unwrap();
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let p = Params::new(ParamSpec::new(
            alpha.parse().unwrap(),
            k.parse().unwrap(),
            energy.parse().unwrap(),
        ))
        .unwrap();
        for fp in v["fixed_points"].as_array().unwrap() {
            points += 1;
            let y = fp["y"].as_f64().unwrap();
            let residual = fp["residual"].as_f64().unwrap();
            let y_text = printed(&text, "y", y);
            let dx = fp["dx"].as_f64();
            let mut args = with(&["step"], &base);
            if let Some(dx) = dx {
                let dx_text = printed(&text, "dx", dx);
                negative += usize::from(dx_text.starts_with('-'));
                exponent += usize::from(dx_text.contains('e'));
                args.extend(["--dx".to_string(), dx_text]);
            }
            args.extend(["--y".to_string(), y_text, "--json".to_string()]);
            let out = run(args.clone());
            assert!(out.status.success(), "{args:?}: {out:?}");
            let s: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
            assert_eq!(s["ok"], true, "{args:?}");
            // The CLI parsed the printed numbers to the very same f64.
            assert_eq!(s["apex"]["y"].as_f64().unwrap().to_bits(), y.to_bits());
            let next_y = s["step"]["next_apex"]["y"].as_f64().unwrap();
            let (next, start, lib) = match dx {
                Some(dx) => {
                    assert_eq!(s["apex"]["dx"].as_f64().unwrap().to_bits(), dx.to_bits());
                    let next_dx = s["step"]["next_apex"]["dx"].as_f64().unwrap();
                    let lib = walking_step(&p, &cfg, WalkingApex { dx, y }).unwrap().apex;
                    ([next_dx, next_y], [dx, y], [lib.dx, lib.y])
                }
                None => {
                    let lib = running_step(&p, &cfg, y).unwrap().y;
                    ([0.0, next_y], [0.0, y], [0.0, lib])
                }
            };
            // Bit-identical to the step from the original numbers …
            assert_eq!(next.map(f64::to_bits), lib.map(f64::to_bits), "{args:?}");
            // … and a fixed point: the next apex is the input to within its residual.
            let moved = (next[0] - start[0]).hypot(next[1] - start[1]);
            assert!(
                moved <= residual * (1.0 + 1e-6) + 1e-15,
                "{args:?}: moved {moved:e}, residual {residual:e}"
            );
        }
    }
    assert!(points >= 6, "{points} fixed points");
    assert!(
        negative >= 2 && exponent >= 2,
        "{negative} negative, {exponent} in exponent form"
    );
    // The form of the issue: a negative number in exponent form.
    let args = with(
        &["step"],
        &[&A[..], &["--dx", "-1.5e-9", "--y", "0.97", "--json"]].concat(),
    );
    let out = run(args);
    assert!(out.status.success(), "{out:?}");
    let s: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        s["apex"]["dx"].as_f64().unwrap().to_bits(),
        (-1.5e-9f64).to_bits()
    );
    let lib = walking_step(
        &Params::paper(69.0, 14_000.0, 816.0).unwrap(),
        &cfg,
        WalkingApex {
            dx: -1.5e-9,
            y: 0.97,
        },
    )
    .unwrap();
    assert_eq!(
        s["step"]["next_apex"]["dx"].as_f64().unwrap().to_bits(),
        lib.apex.dx.to_bits()
    );
}

#[test]
fn parameters_that_used_to_hang_or_print_nan_are_quick_usage_errors() {
    // sqrt(l0/g) overflowed to infinity (the step time limit with it) and the
    // commands never returned; m = 1e-308 printed k^ = inf.
    let bodies: [(&[&str], &[&str]); 6] = [
        (
            &["--gravity", "5e-309"],
            &["--gravity 5e-309", "1e-3 <= sqrt(l0/g) <= 1e6 s"],
        ),
        (
            &["--leg-length", "1e10", "--gravity", "1e-300"],
            &["--leg-length 1e10", "1e-6 <= leg-length <= 1e6 m"],
        ),
        (
            &["--leg-length", "1e5", "--gravity", "1e-300"],
            &["--leg-length 1e5", "--gravity 1e-300", "sqrt(l0/g)"],
        ),
        (
            &["--mass", "1e-308"],
            &["--mass 1e-308", "1e-6 <= mass <= 1e6 kg"],
        ),
        (&["--gravity", "1e300"], &["--gravity 1e300", "sqrt(l0/g)"]),
        (
            &["--k", "1e300"],
            &["--k 1e300", "1e-6 <= k l0/(m g) <= 1e6"],
        ),
    ];
    let point = ["--alpha", "69", "--k", "14000", "--energy", "816"];
    for (body, needles) in bodies {
        for command in [
            &["fixed-points"][..],
            &["fixed-points", "--json"],
            &["step", "--dx", "0", "--y", "0.97"],
            &["pattern"],
            &["scan"],
        ] {
            let args = set(&[command, &point[..]].concat(), body);
            assert_usage_error(&bslip_within(&args, QUICK), &args, needles);
        }
    }
    // At the accepted extremes everything printed is a finite number.
    let out = bslip(&[
        "fixed-points",
        "--alpha",
        "69",
        "--k",
        "0.01",
        "--energy",
        "0.001",
        "--mass",
        "1e-6",
        "--json",
    ]);
    assert!(out.status.success(), "{out:?}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in ["k_hat", "energy_hat", "mass", "gravity"] {
        assert!(
            v["params"][key].as_f64().is_some_and(f64::is_finite),
            "{key}: {v}"
        );
    }
}

#[test]
fn hostile_arguments_give_one_line_naming_the_flag_and_range() {
    let alpha = "0 < alpha < 90 deg";
    // fixed-points at A with `extra` flags replacing or adding to A's.
    let pt = |extra: &[&'static str]| {
        set(
            &[
                "fixed-points",
                "--alpha",
                "69",
                "--k",
                "14000",
                "--energy",
                "816",
            ],
            extra,
        )
    };
    let with_alpha = |a: &'static str| -> Vec<&'static str> {
        vec![
            "fixed-points",
            "--alpha",
            a,
            "--k",
            "14000",
            "--energy",
            "816",
        ]
    };
    let step = |extra: &[&'static str]| -> Vec<&'static str> {
        let mut v = vec!["step", "--alpha", "69", "--k", "14000", "--energy", "816"];
        v.extend(extra);
        v
    };
    let scan = |extra: &[&'static str]| -> Vec<&'static str> {
        let mut v = vec!["scan", "--energy", "816"];
        v.extend(extra);
        v
    };
    let cap = MAX_CELLS.to_string();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (with_alpha("-inf"), vec!["--alpha", alpha]),
        (with_alpha("inf"), vec!["--alpha", alpha]),
        (with_alpha("NaN"), vec!["--alpha", alpha]),
        (with_alpha(""), vec!["--alpha", alpha]),
        (with_alpha("1e309"), vec!["--alpha", alpha]),
        (with_alpha("1e308"), vec!["--alpha 1e308", alpha]),
        (with_alpha("-1"), vec!["--alpha -1", alpha]),
        (
            with_alpha("1234567890123456789012345678901234567890"),
            vec!["--alpha", alpha],
        ),
        (
            vec![
                "fixed-points",
                "--alpha=",
                "--k",
                "14000",
                "--energy",
                "816",
            ],
            vec!["--alpha", alpha],
        ),
        (pt(&["--k", "-1e308"]), vec!["--k", "k > 0 N/m"]),
        (pt(&["--energy", "nan"]), vec!["--energy", "energy > 0 J"]),
        (
            pt(&["--mass", "1e308"]),
            vec!["--mass 1e308", "mass <= 1e6 kg"],
        ),
        (pt(&["--gravity", "-inf"]), vec!["--gravity", "gravity > 0"]),
        (
            pt(&["--energy", "1e-300"]),
            vec!["--energy 1e-300", "1e-6 <= Es/(m g l0) <= 1e6"],
        ),
        (
            pt(&["--gait", "hopping"]),
            vec!["--gait", "walking, running"],
        ),
        (step(&["--dx", "0", "--y", "-1"]), vec!["--y", "y_TD"]),
        (
            step(&["--dx", "-inf", "--y", "0.97"]),
            vec!["--dx", "finite"],
        ),
        (step(&["--dx", "", "--y", "0.97"]), vec!["--dx", "finite"]),
        (
            step(&["--dx", "0.5", "--y", "0.99"]),
            vec!["--dx 0.5", "dx^2 + y^2 <= l0^2"],
        ),
        (step(&["--y", "0.97"]), vec!["--dx", "finite"]),
        (step(&["--dx", "0"]), vec!["--y", "y_TD"]),
        (
            step(&["--gait", "running", "--y", "5"]),
            vec!["--y 5", "--energy"],
        ),
        (
            vec![
                "pattern",
                "--alpha",
                "69",
                "--k",
                "14000",
                "--energy",
                "816",
                "--samples",
                "-1",
            ],
            vec!["--samples", "2 <= samples <= 100000"],
        ),
        (
            vec![
                "pattern",
                "--alpha",
                "69",
                "--k",
                "14000",
                "--energy",
                "816",
                "--samples",
                "1e9",
            ],
            vec!["--samples", "2 <= samples <= 100000"],
        ),
        (
            scan(&["--alpha", "-inf", "--k", "14000"]),
            vec!["--alpha", alpha],
        ),
        (
            scan(&["--alpha", "60:80:-1", "--k", "14000"]),
            vec!["--alpha", alpha],
        ),
        (
            scan(&["--alpha", "60", "--k", "1e309"]),
            vec!["--k", "k > 0 N/m"],
        ),
        (
            scan(&["--alpha", "60", "--k", "5000:1e12:1e11"]),
            vec!["--k", "1e-6 <= k l0/(m g) <= 1e6"],
        ),
        (
            scan(&["--alpha", "60", "--k", "5000", "--gravity", "5e-309"]),
            vec!["--gravity 5e-309", "sqrt(l0/g)"],
        ),
        (
            scan(&["--alpha", "60:80:0.01", "--k", "5000:30000:12.51"]),
            vec!["--alpha", "--k", &cap],
        ),
        (
            vec!["figure", "4b", "--out", "x.svg", "--size", "-1:5"],
            vec!["--size", "100 <= W, H <= 10000 px"],
        ),
        (
            vec!["figure", "4b", "--out", "x.svg", "--alpha", "-inf"],
            vec!["--alpha", alpha],
        ),
        (
            vec!["figure", "4a", "--out", "x.svg", "--running-energy", "1e9"],
            vec!["--running-energy 1e9", "1e-6 <= Es/(m g l0) <= 1e6"],
        ),
        (vec!["figure", "3"], vec!["--out"]),
        (
            vec!["fixed-points"],
            vec!["--alpha", alpha, "--k", "--energy"],
        ),
        (
            vec!["fixed-points", "--alpha", "69"],
            vec!["--k", "k > 0 N/m", "--energy"],
        ),
        (vec![], vec!["fixed-points", "step", "scan"]),
    ];
    for (args, needles) in &cases {
        let out = bslip_within(args, QUICK);
        assert_usage_error(&out, args, needles);
    }
}

#[test]
fn a_negative_number_in_exponent_form_reaches_every_numeric_flag() {
    // Before, clap took "-1.5e-9" for the short option -1 ("unexpected
    // argument '-1' found"). Now each flag's own parser or range check
    // answers, naming the flag; --dx accepts it.
    let body = ["--mass", "--leg-length", "--gravity"];
    let point = ["--alpha", "69", "--k", "14000", "--energy", "816"];
    let commands: [(Vec<&str>, Vec<&str>); 5] = [
        (
            [&["fixed-points"][..], &point].concat(),
            [&["--alpha", "--k", "--energy"][..], &body].concat(),
        ),
        (
            [&["step", "--dx", "0", "--y", "0.97"][..], &point].concat(),
            [&["--alpha", "--k", "--energy", "--y"][..], &body].concat(),
        ),
        (
            [&["pattern"][..], &point].concat(),
            [&["--alpha", "--samples"][..], &body].concat(),
        ),
        (
            [&["scan"][..], &point].concat(),
            [&["--alpha", "--k", "--energy"][..], &body].concat(),
        ),
        (
            vec!["figure", "4b", "--out", "never-written.svg"],
            [
                &[
                    "--alpha",
                    "--k",
                    "--energy",
                    "--walking-energy",
                    "--running-energy",
                    "--size",
                ][..],
                &body,
            ]
            .concat(),
        ),
    ];
    for (base, flags) in commands {
        for flag in flags {
            let args = set(&base, &[flag, "-1.5e-9"]);
            let out = bslip_within(&args, QUICK);
            let line = assert_usage_error(&out, &args, &[flag]);
            assert!(
                !line.contains("unexpected") && !line.contains("unknown"),
                "{line}"
            );
        }
    }
    let args = set(
        &[&["step", "--y", "0.97"][..], &point].concat(),
        &["--dx", "-1.5e-9"],
    );
    assert!(bslip(&args).status.success());
}

#[test]
fn a_scan_over_the_cell_cap_is_refused_naming_the_cap() {
    // 501 × 501 = 251001 cells, just over the cap; each axis is fine alone.
    let args = [
        "scan",
        "--energy",
        "816",
        "--alpha",
        "60:80:0.04",
        "--k",
        "5000:30000:50",
        "--json",
    ];
    const { assert!(MAX_CELLS < 251_001) };
    assert_usage_error(
        &bslip_within(&args, QUICK),
        &args,
        &["251001 cells", &format!("at most {MAX_CELLS} cells")],
    );
    // The grid: 2001 × 1999 cells.
    let args = [
        "scan",
        "--energy",
        "816",
        "--alpha",
        "60:80:0.01",
        "--k",
        "5000:30000:12.51",
    ];
    assert_usage_error(&bslip_within(&args, QUICK), &args, &["3999999 cells"]);
}
