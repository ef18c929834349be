//! The real `bslip` binary: commands, output shapes, errors and exit codes.

#![cfg(not(target_arch = "wasm32"))]

use std::process::{Command, Output};

fn bslip(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bslip"))
        .args(args)
        .output()
        .expect("bslip runs")
}

const A: [&str; 6] = ["--alpha", "69", "--k", "14000", "--energy", "816"];

fn with(base: &[&str], extra: &[&str]) -> Vec<String> {
    base.iter().chain(extra).map(|s| s.to_string()).collect()
}

fn run(args: Vec<String>) -> Output {
    let refs: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
    bslip(&refs)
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
            "mass > 0 kg",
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
        let out = bslip(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(out.stdout.is_empty());
    }
    // A missing argument is a usage error too.
    let out = bslip(&["fixed-points", "--alpha", "69"]);
    assert_eq!(out.status.code(), Some(2));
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
