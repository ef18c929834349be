//! `bslip`: the command line of the bipedal spring–mass model.
//!
//! Exit codes: 0 success (also when no fixed point exists: an empty list),
//! 1 nothing to show (`pattern` without a stable fixed point) or the output
//! could not be written, 2 bad arguments (`failure`).
//!
//! `cli` parses and dispatches; each command has its file in `commands/`
//! (`fixed_points`, `step`, `pattern`, `scan`, `basin`, `figure`,
//! `continuation`, `boundaries`). What they share: `usage` (the allowed
//! values, the value parsers, the shared flags, the requests and the error
//! lines), `runners` (the studies on every core, with progress), `output`
//! (numbers, fixed points and branches as text and JSON) and `failure` (a
//! failure and its exit code). A command imports only these and the
//! library, never another command; the shared modules never import a
//! command (tests/house.rs).

#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(not(target_arch = "wasm32"))]
mod commands;
#[cfg(not(target_arch = "wasm32"))]
mod failure;
#[cfg(not(target_arch = "wasm32"))]
mod output;
#[cfg(not(target_arch = "wasm32"))]
mod runners;
#[cfg(not(target_arch = "wasm32"))]
mod usage;

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    std::process::exit(cli::run(std::env::args_os()));
}

#[cfg(target_arch = "wasm32")]
fn main() {}
