//! The real `bslip` binary: commands, output shapes, errors and exit codes
//! (`output`: what the commands print; `errors`: the one-line usage errors;
//! `basin`: the basin command and its figure).
//! Here: running the binary, arguments from `model::studies::presets`, and
//! the usage-error assertions.

#![cfg(not(target_arch = "wasm32"))]

mod basin;
mod continuation;
mod errors;
mod output;

use bslip::format::Compact;
use bslip::model::studies::presets::Preset;
use std::io::Read;
use std::process::{Command, Output, Stdio};
use std::thread;
use std::time::{Duration, Instant};

/// How long a command that must fail at once (a usage error) may take
/// before the test kills it and fails: not a performance bar, a hang guard.
pub const QUICK: Duration = Duration::from_secs(5);
/// The same guard for the commands that compute (each takes well under a second).
pub const SLOW: Duration = Duration::from_secs(120);

/// Runs the binary; kills it and fails the test if it has not returned
/// within `limit`.
pub fn bslip_within(args: &[&str], limit: Duration) -> Output {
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

/// `--alpha --k --energy` where there is no fixed point at all (walking or running).
pub const NO_FIXED_POINT: [&str; 6] = ["--alpha", "60", "--k", "3000", "--energy", "816"];
/// Near B's Neimark–Sacker curve at 816 J: the search finds no stable gait,
/// Newton from [`NEAR_NS_START`] finds B.
pub const NEAR_NS: [&str; 6] = ["--alpha", "67.75", "--k", "6750", "--energy", "816"];
/// A walking Newton start near B at [`NEAR_NS`] (Δx, y).
pub const NEAR_NS_START: (&str, &str) = ("0.12", "0.986");

pub fn bslip(args: &[&str]) -> Output {
    bslip_within(args, SLOW)
}

/// A successful command's stdout.
pub fn stdout_of(args: &[&str]) -> String {
    let out = bslip(args);
    assert!(out.status.success(), "{args:?}: {out:?}");
    String::from_utf8(out.stdout).expect("utf-8")
}

/// A successful command's stdout as JSON.
pub fn json_of(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&stdout_of(args)).expect("JSON")
}

/// `text` as an argument that lives as long as the test.
pub fn arg(text: String) -> &'static str {
    Box::leak(text.into_boxed_str())
}

/// A folder of this test process for `name`'s output files
/// (`bslip-{name}-{pid}` in the system's temporary folder), created.
pub fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("bslip-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `command`, the preset's `--alpha --k --energy` (numbers as a user types
/// them, from `model::studies::presets`), then `extra`.
pub fn at(command: &[&'static str], p: &Preset, extra: &[&'static str]) -> Vec<&'static str> {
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
pub fn set<'a>(base: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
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
pub fn assert_usage_error(out: &Output, args: &[&str], needles: &[&str]) -> String {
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
pub fn assert_usage_line(args: &[&str], line: &str) {
    let got = assert_usage_error(&bslip_within(args, QUICK), args, &[]);
    assert_eq!(got.trim_end(), format!("error: {line}"), "{args:?}");
}
