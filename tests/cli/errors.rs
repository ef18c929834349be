//! Usage errors: one line on stderr naming the flag, its value and range,
//! exit code 2, at once — for bad, hostile and overflowing arguments, axes,
//! apex states and gait names.

use crate::{
    assert_usage_error, assert_usage_line, at, bslip, bslip_within, json_of, set, stdout_of, QUICK,
};
use bslip::model::maps::gait::{Gait, GaitChoice};
use bslip::model::studies::presets::{A, RUNNING};
use bslip::model::studies::scan::MAX_CELLS;

#[test]
fn bad_arguments_give_one_line_naming_the_range_and_exit_2() {
    let fp = at(&["fixed-points"], &A, &[]);
    let step = at(&["step"], &A, &[]);
    let basin = at(&["basin"], &A, &["--dx", "0", "--y", "0.97"]);
    let cases: [(Vec<&str>, &str); 14] = [
        (set(&fp, &["--dx", "0.5", "--y", "0.99"]), "exceeds l0"),
        (set(&fp, &["--dx", "0", "--y", "0.5"]), "y_TD"),
        (set(&fp, &["--y", "0.97"]), "missing --dx"),
        (
            set(&fp, &["--gait", "running", "--dx", "0", "--y", "0.97"]),
            "invalid --dx",
        ),
        (set(&fp, &["--alpha", "95"]), "0 < alpha < 90 deg"),
        (set(&fp, &["--alpha", "abc"]), "0 < alpha < 90 deg"),
        (set(&fp, &["--k", "-5"]), "k > 0 N/m"),
        (set(&fp, &["--energy", "nan"]), "energy > 0 J"),
        (set(&fp, &["--mass", "0"]), "1e-6 <= mass <= 1e6 kg"),
        (set(&step, &["--dx", "0.5", "--y", "0.99"]), "exceeds l0"),
        (set(&step, &["--dx", "0", "--y", "0.5"]), "y_TD"),
        (
            set(&basin, &["--start-dx", "0", "--start-y", "0.5"]),
            "invalid --start-y 0.5: allowed range is y >= y_TD",
        ),
        (set(&basin, &["--start-y", "0.97"]), "missing --start-dx"),
        (set(&basin, &["--start-dx", "0.1"]), "--start-y"),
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
        ("basin", "walking, running"),
    ] {
        let help = stdout_of(&[command, "--help"]);
        assert!(
            help.contains(&format!("[possible values: {names}]")),
            "{command} --help: {help}"
        );
        // A word with a hyphen is a value too (clap took `-inf` for `-i`).
        for word in ["hopping", "-inf", "-walking"] {
            let args = [command, "--gait", word];
            assert_usage_error(
                &bslip_within(&args, QUICK),
                &args,
                &[&format!(
                    "invalid --gait '{word}': not a gait; allowed values are {names}"
                )],
            );
        }
    }
    let args = at(&["scan"], &A, &["--method", "-x"]);
    assert_usage_error(
        &bslip_within(&args, QUICK),
        &args,
        &["invalid --method '-x': not a method; allowed values are continuation, full"],
    );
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
fn a_flag_without_its_value_is_named() {
    // The value parsers take hyphen values (negative numbers), so clap took
    // the next flag for the missing value and reported the number after it
    // ("unexpected value '14000'"), or an empty value at the end.
    let fp = [
        "fixed-points",
        "--alpha",
        "69",
        "--k",
        "14000",
        "--energy",
        "816",
    ];
    let cases: [(Vec<&str>, &str); 8] = [
        (
            vec!["fixed-points", "--alpha", "--k", "14000", "--energy", "816"],
            "--alpha needs a value, but the flag '--k' follows it; allowed range is 0 < alpha < 90 deg",
        ),
        (
            vec!["fixed-points", "--k", "14000", "--alpha", "--energy", "816"],
            "--alpha needs a value, but the flag '--energy' follows it; allowed range is 0 < alpha < 90 deg",
        ),
        (
            vec!["fixed-points", "--alpha", "69", "--k", "14000", "--energy"],
            "--energy needs a value; allowed range is energy > 0 J",
        ),
        (
            [&fp[..], &["--mass", "--json"]].concat(),
            "--mass needs a value, but the flag '--json' follows it; allowed range is 1e-6 <= mass <= 1e6 kg",
        ),
        (
            [&fp[..], &["--gait", "--json"]].concat(),
            "--gait needs a value, but the flag '--json' follows it; allowed values are walking, running",
        ),
        (
            at(&["step"], &A, &["--y", "--dx", "0"]),
            "--y needs a value, but the flag '--dx' follows it",
        ),
        (
            at(&["basin"], &A, &["--steps", "--csv"]),
            "--steps needs a value, but the flag '--csv' follows it; usage: --steps <N> (bslip basin --help)",
        ),
        (
            vec!["scan", "--energy", "816", "--alpha", "--k", "14000"],
            "--alpha needs a value, but the flag '--k' follows it",
        ),
    ];
    for (args, needle) in cases {
        assert_usage_error(&bslip_within(&args, QUICK), &args, &[needle]);
    }
    // A value that is no flag of the command is the flag's value, refused
    // by its parser; a negative number is a value.
    let args = [
        "fixed-points",
        "--alpha",
        "--foo",
        "--k",
        "14000",
        "--energy",
        "816",
    ];
    assert_usage_error(
        &bslip_within(&args, QUICK),
        &args,
        &["invalid --alpha '--foo': not a number"],
    );
    let out = bslip(&at(&["step"], &A, &["--dx", "-0.01", "--y", "0.97"]));
    assert!(out.status.success(), "{out:?}");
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

#[test]
fn parameters_that_used_to_hang_or_print_nan_are_quick_usage_errors() {
    // sqrt(l0/g) overflowed to infinity (the step time limit with it) and the
    // commands never returned; m = 1e-308 printed k^ = inf.
    let bodies: [(&[&str], &[&str]); 8] = [
        // A derived value in six significant digits (docs/cli.md), the
        // inputs as given: it printed 9.938837920489295e-7 and
        // 0.00031622776601683794.
        (
            &["--energy", "7.8e-4"],
            &["energy_hat = Es/(m g l0) = 9.93884e-7 from --energy 0.00078"],
        ),
        (
            &["--gravity", "1e7"],
            &["time_scale = sqrt(l0/g) = 0.000316228 from --leg-length 1, --gravity 1e7"],
        ),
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
            &["basin"],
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
            // `--alpha=`, then A's --k and --energy.
            [&["fixed-points", "--alpha="][..], &at(&[], &A, &[])[2..]].concat(),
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
    let commands: [(Vec<&str>, Vec<&str>); 6] = [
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
            // (--dx -1.5e-9 is a valid axis: one value.)
            [&["basin"][..], &point].concat(),
            [
                &["--alpha", "--k", "--energy", "--y", "--steps", "--radius"][..],
                &body,
            ]
            .concat(),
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
    let args = set(
        &[&["basin", "--y", "0.97", "--steps", "1"][..], &point].concat(),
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
