//! `bslip`: the command line of the bipedal spring–mass model.
//!
//! Exit codes: 0 success (also when no fixed point exists: an empty list),
//! 1 nothing to show (`pattern` without a stable fixed point) or the output
//! could not be written, 2 bad arguments.
//!
//! `cli` parses and dispatches; each command has its file (`fixed_points_cmd`,
//! `step_cmd`, `pattern_cmd`, `scan_cmd`, `basin_cmd`, `continue_cmd`,
//! `boundaries_cmd`, `figure`); `args` holds what they
//! share (value parsers, the body and model flags, the usage line) and
//! `numbers` how they write numbers.

#[cfg(not(target_arch = "wasm32"))]
mod args;
#[cfg(not(target_arch = "wasm32"))]
mod basin_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod boundaries_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(not(target_arch = "wasm32"))]
mod continue_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod figure;
#[cfg(not(target_arch = "wasm32"))]
mod fixed_points_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod numbers;
#[cfg(not(target_arch = "wasm32"))]
mod pattern_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod scan_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod step_cmd;

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    std::process::exit(cli::run(std::env::args_os()));
}

#[cfg(target_arch = "wasm32")]
fn main() {}
