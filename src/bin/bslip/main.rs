//! `bslip`: the command line of the bipedal spring–mass model.
//!
//! Exit codes: 0 success (also when no fixed point exists: an empty list),
//! 1 nothing to show (`pattern` without a stable fixed point), 2 bad arguments.

#[cfg(not(target_arch = "wasm32"))]
mod args;
#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(not(target_arch = "wasm32"))]
mod figure;
#[cfg(not(target_arch = "wasm32"))]
mod scan_cmd;

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    std::process::exit(cli::run(std::env::args_os()));
}

#[cfg(target_arch = "wasm32")]
fn main() {}
