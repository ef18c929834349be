//! The parser and the dispatch: the commands and their arguments, and the
//! one line on stderr and the exit code that an error becomes
//! ([`Failure::report`]), here at the boundary. Each command lives in its
//! own file (`commands/`); only this file knows them all.

use crate::commands::basin::{self, BasinArgs};
use crate::commands::boundaries::{self, BoundariesArgs};
use crate::commands::continuation::{self, ContinueArgs};
use crate::commands::figure::{self, FigureArgs};
use crate::commands::fixed_points::{self, FixedPointsArgs};
use crate::commands::pattern::{self, PatternArgs};
use crate::commands::scan::{self, ScanArgs};
use crate::commands::step::{self, StepArgs};
use crate::failure::{Failure, SUCCESS, USAGE};
use crate::usage::refusal::{usage_line, value_line};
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
    /// Draw one of the paper's figures (3, 4a, 4b), a basin or a bifurcation diagram as SVG.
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
                    SUCCESS
                }
                _ => {
                    let line = value_line(&Cli::command(), &args);
                    eprintln!("error: {}", line.unwrap_or_else(|| usage_line(&e)));
                    USAGE
                }
            };
        }
    };
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let result = execute(cli.command, &mut out).and_then(|()| out.flush().map_err(Failure::from));
    match result {
        Ok(()) => SUCCESS,
        Err(failure) => {
            let (line, code) = failure.report();
            eprintln!("{line}");
            code
        }
    }
}

fn execute(cmd: Command, out: &mut dyn std::io::Write) -> Result<(), Failure> {
    let text = match cmd {
        Command::FixedPoints(args) => fixed_points::run(&args)?,
        Command::Step(args) => step::run(&args)?,
        Command::Pattern(args) => pattern::run(&args)?,
        Command::Scan(args) => return scan::run(&args, out),
        Command::Basin(args) => return basin::run(&args, out),
        Command::Figure(args) => figure::run(&args)?,
        Command::Continue(args) => continuation::run(&args)?,
        Command::Boundaries(args) => return boundaries::run(&args, out),
    };
    out.write_all(text.as_bytes())?;
    Ok(())
}
