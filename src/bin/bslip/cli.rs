//! The parser and the dispatch: the commands and their arguments, and the
//! one line on stderr and the exit code that an error becomes, here at the
//! boundary. Each command lives in its own file.

use crate::args::{usage_line, value_line};
use crate::basin_cmd::BasinArgs;
use crate::boundaries_cmd::BoundariesArgs;
use crate::continue_cmd::ContinueArgs;
use crate::figure::FigureArgs;
use crate::fixed_points_cmd::FixedPointsArgs;
use crate::pattern_cmd::PatternArgs;
use crate::scan_cmd::ScanArgs;
use crate::step_cmd::StepArgs;
use clap::{CommandFactory, Parser, Subcommand};
use std::ffi::OsString;
use std::io::Write as _;

/// The bipedal spring–mass model of walking and running (Geyer, Seyfarth & Blickhan 2006).
#[derive(Parser, Debug)]
#[command(name = "bslip", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Every distinct fixed point of the apex return map, with stability and gait scalars.
    FixedPoints(FixedPointsArgs),
    /// One step from an apex state: the next apex and its events, or the failure.
    Step(StepArgs),
    /// The stance-phase pattern (paper's figure 3) of the most stable fixed point.
    Pattern(PatternArgs),
    /// Scan α0 × k (× Es) for stable walking and running: one CSV/JSON row per cell.
    Scan(ScanArgs),
    /// The basin of attraction: where each apex state of a grid goes within N steps.
    Basin(BasinArgs),
    /// Draw one of the paper's figures (3, 4a, 4b) or a basin as SVG.
    Figure(FigureArgs),
    /// Follow a fixed point as α0, k or Es moves: the branch and its changes.
    Continue(ContinueArgs),
    /// Every stability and existence boundary in an α0 × k window, as typed curves.
    Boundaries(BoundariesArgs),
}

/// Runs the CLI on `args` and returns the exit code.
pub fn run<I: IntoIterator<Item = OsString>>(args: I) -> i32 {
    let args: Vec<OsString> = args.into_iter().collect();
    let cli = match Cli::try_parse_from(&args) {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            return match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    print!("{e}");
                    0
                }
                _ => {
                    let line = value_line(&Cli::command(), &args);
                    eprintln!("error: {}", line.unwrap_or_else(|| usage_line(&e)));
                    2
                }
            };
        }
    };
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let result = execute(cli.command, &mut out).and_then(|()| out.flush().map_err(Failure::from));
    match result {
        Ok(()) => 0,
        Err(Failure::Usage(msg)) => {
            eprintln!("error: {msg}");
            2
        }
        Err(Failure::Nothing(msg)) => {
            eprintln!("{msg}");
            1
        }
    }
}

/// Why a command did not succeed.
pub enum Failure {
    /// Bad arguments: exit code 2.
    Usage(String),
    /// Nothing to show, or the output could not be computed or written: exit code 1.
    Nothing(String),
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Self {
        Failure::Nothing(format!("error: cannot write the output: {e}"))
    }
}

fn execute(cmd: Command, out: &mut dyn std::io::Write) -> Result<(), Failure> {
    let text = match cmd {
        Command::FixedPoints(args) => crate::fixed_points_cmd::run(&args)?,
        Command::Step(args) => crate::step_cmd::run(&args)?,
        Command::Pattern(args) => crate::pattern_cmd::run(&args)?,
        Command::Scan(args) => return crate::scan_cmd::run(&args, out),
        Command::Basin(args) => return crate::basin_cmd::run(&args, out),
        Command::Figure(args) => crate::figure::run(&args)?,
        Command::Continue(args) => crate::continue_cmd::run(&args)?,
        Command::Boundaries(args) => return crate::boundaries_cmd::run(&args, out),
    };
    out.write_all(text.as_bytes())?;
    Ok(())
}
