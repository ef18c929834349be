//! The real `bslip` binary: commands, output shapes, errors and exit codes.

#![cfg(not(target_arch = "wasm32"))]

use bslip::model::maps::gait::{Gait, GaitChoice};
use bslip::model::maps::step::{running_step, walking_step};
use bslip::model::plant::apex::WalkingApex;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::Compact;
use bslip::model::studies::presets::{Preset, A, B, C, RUNNING};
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

/// A successful command's stdout.
fn stdout_of(args: &[&str]) -> String {
    let out = bslip(args);
    assert!(out.status.success(), "{args:?}: {out:?}");
    String::from_utf8(out.stdout).expect("utf-8")
}

/// A successful command's stdout as JSON.
fn json_of(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&stdout_of(args)).expect("JSON")
}

/// `text` as an argument that lives as long as the test.
fn arg(text: String) -> &'static str {
    Box::leak(text.into_boxed_str())
}

/// `command`, the preset's `--alpha --k --energy` (numbers as a user types
/// them, from `model::studies::presets`), then `extra`.
fn at(command: &[&'static str], p: &Preset, extra: &[&'static str]) -> Vec<&'static str> {
    let num = |v: f64| arg(Compact(v).to_string());
    let point = [
        "--alpha",
        num(p.alpha_deg),
        "--k",
        num(p.stiffness),
        "--energy",
        num(p.energy),
    ];
    [command, &point, extra].concat()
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

/// [`assert_usage_error`], and the line is exactly `line`.
fn assert_usage_line(args: &[&str], line: &str) {
    let got = assert_usage_error(&bslip_within(args, QUICK), args, &[]);
    assert_eq!(got.trim_end(), format!("error: {line}"), "{args:?}");
}

#[test]
fn fixed_points_json_has_the_documented_shape() {
    let v = json_of(&at(&["fixed-points"], &A, &["--json"]));
    assert_eq!(v["params"]["alpha_deg"], A.alpha_deg);
    assert!((v["params"]["k_hat"].as_f64().unwrap() - A.stiffness / (80.0 * 9.81)).abs() < 1e-9);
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
fn fixed_points_json_best_is_the_stable_point_with_the_smallest_max_abs_eigenvalue() {
    // B: its stable fixed point is the third of three; A: the first of two;
    // running; 71 deg, 16 kN/m: two fixed points, none stable; C's α0 at 3
    // kN/m: none at all.
    let unstable_only = ["--alpha", "71", "--k", "16000", "--energy", "816"];
    let cases: [(Vec<&str>, Option<u64>); 5] = [
        (at(&["fixed-points"], &B, &["--json"]), Some(2)),
        (at(&["fixed-points"], &A, &["--json"]), Some(0)),
        (
            at(
                &["fixed-points"],
                &RUNNING,
                &["--gait", "running", "--json"],
            ),
            Some(0),
        ),
        (
            [&["fixed-points", "--json"][..], &unstable_only].concat(),
            None,
        ),
        (
            set(&at(&["fixed-points"], &C, &["--json"]), &["--k", "3000"]),
            None,
        ),
    ];
    for (args, expected) in cases {
        let v = json_of(&args);
        let fps = v["fixed_points"].as_array().unwrap();
        let lambda = |i: usize| fps[i]["max_abs_eigenvalue"].as_f64().unwrap();
        let stable: Vec<usize> = (0..fps.len())
            .filter(|&i| fps[i]["stable"] == true)
            .collect();
        assert_eq!(v["best"].as_u64(), expected, "{args:?}: {v}");
        match v["best"].as_u64() {
            Some(best) => {
                let best = best as usize;
                assert!(
                    stable.contains(&best),
                    "{args:?}: best {best} is not stable"
                );
                // No stable point has a smaller max |λ|, nor an equal one before it.
                for &i in &stable {
                    assert!(
                        lambda(i) > lambda(best) || (lambda(i) == lambda(best) && i >= best),
                        "{args:?}: #{i} is more stable than best #{best}"
                    );
                }
                assert!(fps.len() > 1 || best == 0);
            }
            None => {
                assert!(v["best"].is_null(), "{args:?}: {v}");
                assert!(stable.is_empty(), "{args:?}: stable points but no best");
            }
        }
    }
}

#[test]
fn running_fixed_points_have_no_dx_and_one_eigenvalue() {
    let v = json_of(&at(
        &["fixed-points"],
        &RUNNING,
        &["--gait", "running", "--json"],
    ));
    let f = &v["fixed_points"][0];
    assert_eq!(f["gait"], "running");
    assert!(f["dx"].is_null());
    assert_eq!(f["eigenvalues"].as_array().unwrap().len(), 1);
}

#[test]
fn no_fixed_point_is_an_empty_list_and_success() {
    let v = json_of(&[
        "fixed-points",
        "--alpha",
        "60",
        "--k",
        "3000",
        "--energy",
        "816",
        "--json",
    ]);
    assert_eq!(v["fixed_points"].as_array().unwrap().len(), 0);
    assert!(v["best"].is_null());
    let text = stdout_of(&[
        "fixed-points",
        "--alpha",
        "60",
        "--k",
        "3000",
        "--energy",
        "816",
    ]);
    assert!(text.ends_with("no fixed point found\n"), "{text}");
}

#[test]
fn bad_arguments_give_one_line_naming_the_range_and_exit_2() {
    let fp = at(&["fixed-points"], &A, &[]);
    let step = at(&["step"], &A, &[]);
    let cases: [(Vec<&str>, &str); 7] = [
        (set(&fp, &["--alpha", "95"]), "0 < alpha < 90 deg"),
        (set(&fp, &["--alpha", "abc"]), "0 < alpha < 90 deg"),
        (set(&fp, &["--k", "-5"]), "k > 0 N/m"),
        (set(&fp, &["--energy", "nan"]), "energy > 0 J"),
        (set(&fp, &["--mass", "0"]), "1e-6 <= mass <= 1e6 kg"),
        (set(&step, &["--dx", "0.5", "--y", "0.99"]), "exceeds l0"),
        (set(&step, &["--dx", "0", "--y", "0.5"]), "y_TD"),
    ];
    for (args, needle) in cases {
        assert_usage_error(&bslip_within(&args, QUICK), &args, &[needle]);
    }
    // A missing argument is a usage error too.
    let args = ["fixed-points", "--alpha", "69"];
    assert_usage_error(&bslip_within(&args, QUICK), &args, &["--k", "--energy"]);
}

#[test]
fn an_invalid_axis_is_one_line_naming_its_flag_in_the_models_terms() {
    // The model's ScanError, in flag syntax: the flag and the axis as given,
    // then the problem; no second "invalid alpha axis" inside.
    let scan = |extra: &[&'static str]| [&["scan", "--energy", "816"][..], extra].concat();
    assert_usage_line(
        &scan(&["--alpha", "60:95:1", "--k", "5000"]),
        "invalid --alpha 60:95:1: every value must lie in 0 < alpha < 90 deg",
    );
    assert_usage_line(
        &scan(&["--alpha", "60:80:-1", "--k", "5000"]),
        "invalid --alpha 60:80:-1: step must be > 0; allowed: FROM:TO:STEP or one value, 0 < alpha < 90 deg",
    );
    assert_usage_line(
        &scan(&["--alpha", "60", "--k", "1:2:3:4"]),
        "invalid --k 1:2:3:4: expected from:to:step or a single value; allowed: FROM:TO:STEP or one value, k > 0 N/m",
    );
    // An energy axis by the flag it was given with.
    assert_usage_line(
        &[
            "figure",
            "4a",
            "--out",
            "never-written.svg",
            "--walking-energy",
            "0:800:100",
        ],
        "invalid --walking-energy 0:800:100: every value must lie in energy > 0 J",
    );
}

#[test]
fn gait_flags_list_the_models_gait_names() {
    for (command, names) in [
        ("fixed-points", "walking, running"),
        ("step", "walking, running"),
        ("pattern", "walking, running"),
        ("scan", "walking, running, both"),
    ] {
        let help = stdout_of(&[command, "--help"]);
        assert!(
            help.contains(&format!("[possible values: {names}]")),
            "{command} --help: {help}"
        );
        let args = [command, "--gait", "hopping"];
        assert_usage_error(
            &bslip_within(&args, QUICK),
            &args,
            &[&format!(
                "invalid --gait 'hopping': allowed values are {names}"
            )],
        );
    }
    // The model's names, as printed back.
    let listed: Vec<&str> = GaitChoice::ALL.iter().map(|g| g.as_str()).collect();
    assert_eq!(listed.join(", "), "walking, running, both");
    for gait in Gait::BOTH {
        let preset = if gait == Gait::Walking { A } else { RUNNING };
        let text = stdout_of(&at(&["pattern"], &preset, &["--gait", gait.as_str()]));
        assert!(
            text.starts_with(&format!("stable {gait} fixed point at")),
            "{text}"
        );
        let text = stdout_of(&at(&["fixed-points"], &preset, &["--gait", gait.as_str()]));
        assert!(text.contains(&format!("#1 {gait} ")), "{text}");
    }
}

#[test]
fn step_reports_the_next_apex_or_the_failure() {
    let v = json_of(&at(&["step"], &A, &["--dx", "0", "--y", "0.97", "--json"]));
    assert_eq!(v["ok"], true);
    let events: Vec<&str> = v["step"]["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["event"].as_str().unwrap())
        .collect();
    assert_eq!(events, ["touchdown right", "takeoff left", "apex"]);
    for key in [
        "next_apex",
        "events",
        "right_foot_x",
        "step_time",
        "double_support_time",
    ] {
        assert!(v["step"].get(key).is_some(), "missing {key}: {v}");
    }
    let v = json_of(&at(
        &["step"],
        &RUNNING,
        &["--gait", "running", "--y", "0.94", "--json"],
    ));
    assert_eq!(v["ok"], true);
    assert!(v["apex"].get("dx").is_none() && v["step"]["next_apex"].get("dx").is_none());
    assert!(v["step"].get("right_foot_x").is_none() && v["step"]["step_time"].is_f64());
    // A physical failure is a result (exit 0), the same reason in JSON and text.
    let failing = at(&["step"], &A, &["--dx", "0", "--y", "0.999"]);
    let v = json_of(&[&failing[..], &["--json"]].concat());
    assert_eq!(v["ok"], false);
    assert_eq!(v["step"]["failure"], "took_off");
    assert_eq!(
        v["step"]["reason"],
        "took off in single support at t = 0.3819 s"
    );
    assert_eq!(
        stdout_of(&failing),
        "step failed (took_off): took off in single support at t = 0.3819 s\n"
    );
    let text = stdout_of(&at(&["step"], &A, &["--dx", "0", "--y", "0.97"]));
    assert!(text.contains("next apex"));
}

#[test]
fn an_apex_that_cannot_start_a_step_is_one_line_with_short_numbers() {
    // The user's numbers as given, the model's (leg length, y_TD, energy) in
    // six digits; y_TD rounded up, so that the printed bound is accepted.
    let step = at(&["step"], &A, &[]);
    assert_usage_line(
        &set(&step, &["--dx", "0.5", "--y", "0.99"]),
        "invalid --dx 0.5 --y 0.99: the stance leg sqrt(dx^2 + y^2) = 1.1091 m exceeds l0 = 1 m; allowed range is dx^2 + y^2 <= l0^2",
    );
    assert_usage_line(
        &set(&step, &["--dx", "0", "--y", "0.5"]),
        "invalid --y 0.5: allowed range is y >= y_TD = l0 sin(alpha) = 0.933581 m",
    );
    let out = bslip(&set(&step, &["--dx", "0", "--y", "0.933581"]));
    assert!(out.status.success(), "{out:?}");
    assert_usage_line(
        &at(&["step"], &RUNNING, &["--gait", "running", "--y", "5"]),
        "invalid --y 5: the potential and spring energy there, 3924 J, leave nothing of --energy 1785 J for the speed; allowed range is m g y + k (l0 - sqrt(dx^2 + y^2))^2 / 2 < energy",
    );
}

/// The numbers of `text` that are a zero with a sign (`-0.000`, `+0.0`).
fn signed_zeros(text: &str) -> Vec<&str> {
    text.split(|c: char| !(c.is_ascii_digit() || ".+-".contains(c)))
        .filter(|t| t.starts_with(['-', '+']) && t.parse::<f64>() == Ok(0.0))
        .collect()
}

#[test]
fn zero_is_printed_without_a_sign() {
    // Before: B and C printed `dx = -0.000000000 m` (symmetric fixed points
    // whose dx is -1e-11), running at 2000 J `recovery -0.0 %`, the pattern
    // `-0.0000` and `+0.000` at the ends of stance, the scan `-0.000000000`.
    let running_2000 = set(
        &at(&["fixed-points"], &RUNNING, &["--gait", "running"]),
        &["--energy", "2000"],
    );
    let outputs = [
        at(&["fixed-points"], &B, &[]),
        at(&["fixed-points"], &C, &[]),
        running_2000,
        at(&["pattern"], &A, &[]),
        at(&["pattern"], &B, &[]),
        at(&["pattern"], &A, &["--csv", "--samples", "51"]),
        at(
            &["pattern"],
            &RUNNING,
            &["--gait", "running", "--csv", "--samples", "21"],
        ),
        at(&["step"], &A, &["--dx", "0", "--y", "0.97"]),
        vec![
            "scan", "--energy", "816", "--alpha", "68:70:1", "--k", "14000",
        ],
    ];
    for args in outputs {
        let text = stdout_of(&args);
        assert_eq!(signed_zeros(&text), Vec::<&str>::new(), "{args:?}:\n{text}");
    }
    assert!(stdout_of(&at(&["fixed-points"], &C, &[])).contains("dx = 0.000000000 m"));
}

#[test]
fn pattern_csv_has_named_columns_with_units() {
    let text = stdout_of(&at(&["pattern"], &A, &["--csv", "--samples", "51"]));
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
    for (gait, message) in [
        (
            "walking",
            "no stable walking fixed point at alpha = 60 deg, k = 3000 N/m, energy = 816 J\n",
        ),
        (
            "running",
            "no stable running fixed point at alpha = 60 deg, k = 3000 N/m, energy = 816 J\n",
        ),
    ] {
        let out = bslip(&[
            "pattern", "--alpha", "60", "--k", "3000", "--energy", "816", "--gait", gait,
        ]);
        assert_eq!(out.status.code(), Some(1));
        assert!(out.stdout.is_empty());
        assert_eq!(String::from_utf8(out.stderr).unwrap(), message);
    }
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
    // A: dx 1.1e-10 and -0.054; B: dx -7.8e-12; C; running: y only.
    let (mut negative, mut exponent, mut points) = (0, 0, 0);
    for preset in [A, B, C, RUNNING] {
        let base = at(&[], &preset, &["--gait", preset.gait.as_str()]);
        let text = stdout_of(&[&["fixed-points"][..], &base, &["--json"]].concat());
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let p = preset.params();
        for fp in v["fixed_points"].as_array().unwrap() {
            points += 1;
            let y = fp["y"].as_f64().unwrap();
            let residual = fp["residual"].as_f64().unwrap();
            let y_text = printed(&text, "y", y);
            let dx = fp["dx"].as_f64();
            let mut args = [&["step"][..], &base].concat();
            if let Some(dx) = dx {
                let dx_text = printed(&text, "dx", dx);
                negative += usize::from(dx_text.starts_with('-'));
                exponent += usize::from(dx_text.contains('e'));
                args.extend(["--dx", arg(dx_text)]);
            }
            args.extend(["--y", arg(y_text), "--json"]);
            let s = json_of(&args);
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
    let s = json_of(&at(
        &["step"],
        &A,
        &["--dx", "-1.5e-9", "--y", "0.97", "--json"],
    ));
    assert_eq!(
        s["apex"]["dx"].as_f64().unwrap().to_bits(),
        (-1.5e-9f64).to_bits()
    );
    let lib = walking_step(
        &A.params(),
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
    let point = at(&[], &A, &[]);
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
    let v = json_of(&set(
        &at(&["fixed-points"], &A, &["--json"]),
        &["--k", "0.01", "--energy", "0.001", "--mass", "1e-6"],
    ));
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
    // fixed-points and step at A with `extra` flags replacing or adding to A's.
    let pt = |extra: &[&'static str]| set(&at(&["fixed-points"], &A, &[]), extra);
    let with_alpha = |a: &'static str| pt(&["--alpha", a]);
    let step = |extra: &[&'static str]| set(&at(&["step"], &A, &[]), extra);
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
            at(&["pattern"], &A, &["--samples", "-1"]),
            vec!["--samples", "2 <= samples <= 100000"],
        ),
        (
            at(&["pattern"], &A, &["--samples", "1e9"]),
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
    let point = at(&[], &A, &[]);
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
