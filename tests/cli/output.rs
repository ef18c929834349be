//! What the commands print: the shapes of JSON, CSV and text, `best`, the
//! step's result, zero without a sign, printed numbers accepted back.

use crate::{arg, at, bslip, json_of, set, stdout_of, NO_FIXED_POINT};
use bslip::model::maps::gait::GaitChoice;
use bslip::model::maps::step::{running_step, walking_step};
use bslip::model::plant::apex::WalkingApex;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::studies::presets::{A, B, C, RUNNING};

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
        "eigenvectors",
        "max_abs_eigenvalue",
        "stable",
        "speed",
        "step_length",
        "step_time",
        "double_support_time",
        "peaks",
        "symmetric",
        "recovery_percent",
        "stability",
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
fn fixed_points_say_their_stability_in_words() {
    // Text: the words under each fixed point; JSON: the same words and
    // numbers (`model::studies::stability::describe`) per fixed point.
    let text = stdout_of(&at(&["fixed-points"], &A, &[]));
    let lines: Vec<&str> = text.lines().collect();
    let under = |n: &str| {
        let i = lines.iter().position(|l| l.starts_with(n)).unwrap();
        lines[i + 1]
    };
    assert_eq!(
        under("#1 walking STABLE"),
        "   a disturbance shrinks to half in 31.2 steps and turns 35° per step"
    );
    assert_eq!(
        under("#2 walking unstable"),
        "   unstable: a 1 mm error grows ×1.43 per step"
    );
    let v = json_of(&at(&["fixed-points"], &A, &["--json"]));
    for (i, f) in v["fixed_points"].as_array().unwrap().iter().enumerate() {
        let s = &f["stability"];
        assert_eq!(
            format!("   {}", s["sentence"].as_str().unwrap()),
            under(&format!("#{} ", i + 1))
        );
        let lambda = f["max_abs_eigenvalue"].as_f64().unwrap();
        assert_eq!(s["factor"].as_f64(), Some(lambda));
        match (s["halving_steps"].as_f64(), s["doubling_steps"].as_f64()) {
            (Some(h), None) => assert!((lambda.powf(h) - 0.5).abs() < 1e-9, "{s}"),
            (None, Some(d)) => assert!((lambda.powf(d) - 2.0).abs() < 1e-9, "{s}"),
            other => panic!("{other:?}"),
        }
        // A complex pair turns by arg λ per step; A's unstable point has a real pair.
        let eig = &f["eigenvalues"][0];
        let arg = eig[1]
            .as_f64()
            .unwrap()
            .atan2(eig[0].as_f64().unwrap())
            .abs();
        match s["turn_deg"].as_f64() {
            Some(t) => assert!((t - arg.to_degrees()).abs() < 1e-9 && i == 0, "{s}"),
            None => assert!(eig[1] == 0.0 && i == 1, "{s}"),
        }
        assert_eq!(f["eigenvectors"].as_array().unwrap().len(), 2);
    }
}

#[test]
fn fixed_points_json_best_is_the_stable_point_with_the_smallest_max_abs_eigenvalue() {
    // B: its stable fixed point is the third of three; A: the first of two;
    // running; 71 deg, 16 kN/m: two fixed points, none stable;
    // NO_FIXED_POINT: none at all.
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
    let fp = [&["fixed-points"][..], &NO_FIXED_POINT].concat();
    let v = json_of(&[&fp[..], &["--json"]].concat());
    assert_eq!(v["fixed_points"].as_array().unwrap().len(), 0);
    assert!(v["best"].is_null());
    let text = stdout_of(&fp);
    assert!(text.ends_with("no fixed point found\n"), "{text}");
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
        at(&["basin"], &C, &["--steps", "2"]),
        at(&["basin"], &C, &["--steps", "2", "--csv"]),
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
        let out = bslip(&[&["pattern"][..], &NO_FIXED_POINT, &["--gait", gait]].concat());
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

/// The documented examples of text output, in the README and the CLI's
/// reference `docs/cli.md` (a `$ bslip …` line without a redirect or
/// comment, then the lines it prints up to the block's end or a line
/// `...`, which elides the rest; one example per block).
fn readme_examples() -> Vec<(Vec<&'static str>, Vec<&'static str>)> {
    let docs = [
        include_str!("../../README.md"),
        include_str!("../../docs/cli.md"),
    ];
    let mut examples = Vec::new();
    let mut lines = docs.iter().flat_map(|d| d.lines());
    while let Some(line) = lines.next() {
        let Some(command) = line.strip_prefix("$ bslip ") else {
            continue;
        };
        if command.contains(['>', '#', '|']) {
            continue;
        }
        let printed = lines
            .by_ref()
            .take_while(|l| !l.starts_with("```"))
            .take_while(|l| l.trim() != "...")
            .collect();
        examples.push((command.split_whitespace().collect(), printed));
    }
    examples
}

#[test]
fn the_readmes_examples_are_what_the_commands_print() {
    // The basin summary's counts were stale once (the takeoffs, leading
    // legs and invalid cells of A had moved since the grazing-takeoff fix).
    let examples = readme_examples();
    let commands: Vec<&str> = examples.iter().map(|(c, _)| c[0]).collect();
    // Every command that prints text has a checked example.
    for command in [
        "fixed-points",
        "step",
        "pattern",
        "scan",
        "basin",
        "continue",
        "boundaries",
    ] {
        assert!(
            commands.contains(&command),
            "no example of {command}: {commands:?}"
        );
    }
    for (args, printed) in examples {
        assert!(!printed.is_empty(), "{args:?} shows no output");
        let out = stdout_of(&args);
        let got: Vec<&str> = out.lines().collect();
        assert!(got.len() >= printed.len(), "{args:?}: {out}");
        for (n, (want, got)) in printed.iter().zip(&got).enumerate() {
            assert_eq!(got, want, "{args:?}: documented line {n} of the output");
        }
    }
}

#[test]
fn figure_4a_reports_progress_into_a_pipe() {
    // Figure 4a takes minutes; with stderr not a terminal (here a pipe) it
    // said nothing until it was done. Now a line per scan first, lines while
    // it runs and one at the end of each scan, with the cells of each.
    let dir = crate::scratch("4a");
    let file = dir.join("4a.svg");
    let path = arg(file.display().to_string());
    let args = [
        "figure",
        "4a",
        "--out",
        path,
        "--alpha",
        "66:70:1",
        "--k",
        "12000:20000:2000",
        "--walking-energy",
        "800:816:16",
        "--running-energy",
        "1800",
    ];
    let out = bslip(&args);
    assert!(out.status.success(), "{out:?}");
    std::fs::remove_file(&file).unwrap();
    let err = String::from_utf8(out.stderr).unwrap();
    let lines: Vec<&str> = err.lines().collect();
    assert!(
        !err.contains('\r'),
        "no terminal rewrites into a pipe: {err:?}"
    );
    let starts: Vec<&&str> = lines
        .iter()
        .filter(|l| l.starts_with("figure 4a: "))
        .collect();
    assert_eq!(
        starts,
        [
            &"figure 4a: 50 walking cells (5 values of α0 × 5 of k × 2 of Es)",
            &"figure 4a: 25 running cells (5 values of α0 × 5 of k × 1 of Es)"
        ],
        "{err}"
    );
    for cells in [50, 25] {
        let end = format!("scan: {cells} cells, ");
        assert!(lines.iter().any(|l| l.starts_with(&end)), "{end}: {err}");
    }
    assert!(
        lines.iter().any(|l| l.contains(" lines (")),
        "a line while it runs: {err}"
    );
}

/// `--dx/--y` near B's Neimark–Sacker curve: the stable gait the search
/// misses, found from the start, marked so in the JSON and the table, and
/// the library's `fixed_points_at` to every digit; a start where the search
/// finds a stable gait changes nothing.
#[test]
fn fixed_points_from_a_start_add_the_stable_gait_the_search_misses() {
    use bslip::model::plant::params::Params;
    use bslip::model::studies::scan::{fixed_points_at, Guess, ScanSettings};
    let base = [&["fixed-points"][..], &crate::NEAR_NS[..]].concat();
    let (dx, y) = crate::NEAR_NS_START;
    let start = ["--dx", dx, "--y", y];
    let plain = json_of(&[&base[..], &["--json"]].concat());
    let with = json_of(&[&base[..], &start[..], &["--json"]].concat());
    let stable = |v: &serde_json::Value| {
        v["fixed_points"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|f| f["stable"] == true)
            .cloned()
            .collect::<Vec<_>>()
    };
    assert!(
        stable(&plain).is_empty(),
        "the search alone finds no stable gait"
    );
    let found = stable(&with);
    assert_eq!(found.len(), 1, "{with}");
    assert_eq!(found[0]["found_by"], "newton_from_guess");
    assert_eq!(
        with["best"], 1,
        "the stable gait is the best, after the unstable one"
    );
    let p = Params::paper(67.75, 6750.0, 816.0).unwrap();
    let guess = Guess {
        walking: vec![[0.12, 0.986]],
        running: Vec::new(),
    };
    let lib = fixed_points_at(&p, &ScanSettings::new(GaitChoice::Walking), &guess);
    let fp = lib.iter().find(|r| r.fixed_point.stable).unwrap();
    assert_eq!(found[0]["y"].as_f64(), Some(fp.fixed_point.y));
    assert_eq!(found[0]["dx"].as_f64(), fp.fixed_point.dx);
    let table = stdout_of(&[&base[..], &start[..]].concat());
    assert!(table.contains("found by Newton from --dx/--y"), "{table}");
    // At A the search finds the stable gait: the start adds nothing.
    assert_eq!(
        json_of(&at(&["fixed-points"], &A, &["--json"])),
        json_of(&at(
            &["fixed-points"],
            &A,
            &[&start[..], &["--json"]].concat()
        ))
    );
}

/// `pattern`'s line of the gait's scalars does not depend on `--samples`
/// (the pattern's rows do), and its peaks are those `fixed-points` reports
/// for the same gait. Counted on the two samples at the stance's ends,
/// A had 0 peaks; on 3 or 4 samples, 1.
#[test]
fn pattern_scalars_do_not_depend_on_the_samples() {
    let fp = json_of(&at(&["fixed-points"], &A, &["--json"]));
    let best = &fp["fixed_points"][fp["best"].as_u64().unwrap() as usize];
    let peaks = best["peaks"].as_u64().unwrap();
    assert_eq!(peaks, 2, "A's peaks by fixed-points");
    let line = |n: &'static str| {
        let text = stdout_of(&at(&["pattern"], &A, &["--samples", n]));
        text.lines().nth(1).unwrap().to_string()
    };
    let lines: Vec<String> = ["2", "3", "4", "101", "1000"]
        .into_iter()
        .map(line)
        .collect();
    assert!(
        lines[0].contains(&format!("{peaks} vertical GRF peak(s)")),
        "{}",
        lines[0]
    );
    assert!(lines.iter().all(|l| *l == lines[0]), "{lines:#?}");
}
