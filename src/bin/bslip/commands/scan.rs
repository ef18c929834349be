//! `bslip scan`: the parameter-domain scan over α0 × k (× Es), lines in
//! parallel (rayon), with a progress line on stderr when it is a terminal
//! ([`Progress`]; the figures also write lines into a file or pipe).

use crate::args::{echo, named, param_line_with, BodyArgs};
use crate::cli::Failure;
use crate::numbers::fixed;
use bslip::model::maps::gait::GaitChoice;
use bslip::model::plant::params::{Body, Compact, ParamName, Params};
use bslip::model::studies::scan::{
    line_hints, line_phases, refine_grid, scan_line, Axis, AxisProblem, Cell, ScanError, ScanGrid,
    ScanMethod, ScanSettings, MAX_CELLS,
};
use clap::{Args, ValueEnum};
use rayon::prelude::*;
use serde::Serialize;
use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Arguments of `bslip scan`.
#[derive(Args, Debug, Clone)]
pub struct ScanArgs {
    /// System energy Es (J): one value or FROM:TO:STEP for the 3-D domain.
    #[arg(long, value_name = "J|FROM:TO:STEP", allow_hyphen_values = true, value_parser = axis(ParamName::Energy))]
    pub energy: Axis,
    /// Angle of attack α0 (deg): FROM:TO:STEP or one value.
    #[arg(long, value_name = "FROM:TO:STEP", allow_hyphen_values = true, value_parser = axis(ParamName::Alpha0))]
    pub alpha: Axis,
    /// Leg stiffness k (N/m): FROM:TO:STEP or one value.
    #[arg(long, value_name = "FROM:TO:STEP", allow_hyphen_values = true, value_parser = axis(ParamName::Stiffness))]
    pub k: Axis,
    #[command(flatten)]
    pub body: BodyArgs,
    /// Which gaits to look for.
    #[arg(long, default_value_t = GaitChoice::Walking, value_parser = named(GaitChoice::ALL, GaitChoice::as_str))]
    pub gait: GaitChoice,
    /// `continuation`: the paper's search at every cell, then continuation
    /// from the neighbours where it finds no stable gait (each find verified
    /// by Newton and the exact Jacobian); `full`: the search alone.
    #[arg(long, value_enum, default_value_t = MethodArg::Continuation)]
    pub method: MethodArg,
    /// CSV output (the default).
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
}

/// Scan method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    Continuation,
    Full,
}

/// A value parser for an axis (`FROM:TO:STEP` or one value) of the
/// parameter `name`: the model's parser, whose typed error
/// [`scan_error_line`] puts in flag syntax.
pub fn axis(name: ParamName) -> impl Fn(&str) -> Result<Axis, ScanError> + Clone {
    move |s: &str| Axis::parse(name, s)
}

/// The line of a rejected axis, naming its flag (`flag` of its parameter):
/// `invalid --alpha 60:95:1: every value must lie in 0 < alpha < 90 deg`;
/// where the problem is not the range, the allowed values follow. Other
/// scan errors: [`grid`] words them (they need the whole grid).
pub fn scan_error_line(e: &ScanError, flag: &dyn Fn(ParamName) -> String) -> String {
    match e {
        ScanError::Axis {
            axis,
            text,
            problem,
        } => {
            let shown = if text.is_empty() {
                "''".into()
            } else {
                echo(text)
            };
            let mut line = format!(
                "invalid {} {shown}: {}",
                flag(*axis),
                problem.describe(*axis)
            );
            if *problem != AxisProblem::OutOfRange {
                line.push_str(&format!(
                    "; allowed: FROM:TO:STEP or one value, {}",
                    axis.allowed()
                ));
            }
            line
        }
        other => other.to_string(),
    }
}

/// An axis as a user would type it, with compact numbers.
pub fn axis_text(a: &Axis) -> String {
    if a.from == a.to {
        Compact(a.from).to_string()
    } else {
        format!("{}:{}:{}", Compact(a.from), Compact(a.to), Compact(a.step))
    }
}

/// The grid of a scan or a figure with the body `body`, or the usage error
/// of the model's [`ScanError`] in flag syntax: an axis, the parameters at a
/// corner of the grid (k̂ and Ês are monotonic in k and Es, so the corners
/// bound every cell), or more than [`MAX_CELLS`] cells. `energy_flag` is the
/// flag of the Es axis (`--energy`, `--walking-energy`…).
pub fn grid(
    alpha: Axis,
    k: Axis,
    energy: Axis,
    energy_flag: &str,
    body: Body,
) -> Result<ScanGrid, String> {
    let flag = |n: ParamName| match n {
        ParamName::Energy => energy_flag.to_string(),
        _ => format!("--{}", n.as_str()),
    };
    ScanGrid::with_body(alpha, k, energy, body).map_err(|e| match e {
        ScanError::TooManyCells { cells } => format!(
            "invalid grid --alpha {} --k {} {energy_flag} {}: {cells} cells; allowed are at most {MAX_CELLS} cells per scan",
            axis_text(&alpha),
            axis_text(&k),
            axis_text(&energy)
        ),
        ScanError::Params(err) => {
            // The corner it was found at, for the values of the flags.
            let ends = |a: &Axis| [a.value(0), a.value(a.len() - 1)];
            let corner = ends(&k)
                .into_iter()
                .flat_map(|kk| ends(&energy).map(|e| body.spec(alpha.value(0), kk, e)))
                .find(|spec| Params::new(*spec).err() == Some(err))
                .unwrap_or_else(|| body.spec(alpha.from, k.from, energy.from));
            param_line_with(&err, &corner, &flag)
        }
        axis => scan_error_line(&axis, &flag),
    })
}

/// The JSON of `bslip scan --json`.
#[derive(Serialize)]
struct ScanJson<'a> {
    grid: GridJson,
    gait: GaitChoice,
    method: ScanMethod,
    cells: &'a [Cell],
}

#[derive(Serialize)]
struct GridJson {
    alpha: Axis,
    k: Axis,
    energy: Axis,
}

/// Runs `scan`, writing the CSV rows or the JSON to `out` as it goes.
pub fn run(args: &ScanArgs, out: &mut dyn Write) -> Result<(), Failure> {
    let grid = grid(
        args.alpha,
        args.k,
        args.energy,
        "--energy",
        args.body.body(),
    )
    .map_err(Failure::Usage)?;
    let mut settings = ScanSettings::new(args.gait);
    settings.method = match args.method {
        MethodArg::Continuation => ScanMethod::Continuation,
        MethodArg::Full => ScanMethod::FullSearch,
    };
    let progress = match std::io::stderr().is_terminal() {
        true => Progress::Terminal,
        false => Progress::Quiet,
    };
    let cells = scan(&grid, &settings, progress);
    if args.json {
        let doc = ScanJson {
            grid: GridJson {
                alpha: grid.alpha(),
                k: grid.k(),
                energy: grid.energy(),
            },
            gait: settings.gait,
            method: settings.method,
            cells: &cells,
        };
        serde_json::to_writer(&mut *out, &doc).map_err(std::io::Error::from)?;
        writeln!(out)?;
    } else {
        write_csv(out, &cells)?;
    }
    Ok(())
}

/// How a scan reports its progress on stderr.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Progress {
    /// Nothing (`bslip scan` into a file or pipe).
    Quiet,
    /// One line rewritten in place (a terminal).
    Terminal,
    /// A line at most every [`LINE_EVERY`] and one at the end (the figures
    /// into a file or pipe: a log shows that a long scan is alive).
    Lines,
}

/// Most time between two progress lines of [`Progress::Lines`].
pub const LINE_EVERY: Duration = Duration::from_secs(5);

/// When a progress line is due: the first at once, then one per
/// [`LINE_EVERY`].
#[derive(Debug)]
pub struct Ticker {
    last: Option<Instant>,
    every: Duration,
}

impl Ticker {
    /// A ticker of lines `every` apart.
    pub fn new(every: Duration) -> Ticker {
        Ticker { last: None, every }
    }

    /// Whether a line is due at `now` (and if so, it counts as printed).
    pub fn due(&mut self, now: Instant) -> bool {
        let due = self
            .last
            .is_none_or(|t| now.duration_since(t) >= self.every);
        if due {
            self.last = Some(now);
        }
        due
    }
}

/// Scans `grid`: the lines of each phase in parallel, then continuation
/// across lines (as [`bslip::model::studies::scan::scan_grid`] does sequentially).
pub fn scan(grid: &ScanGrid, settings: &ScanSettings, progress: Progress) -> Vec<Cell> {
    let total = grid.lines();
    let done = AtomicUsize::new(0);
    let ticker = Mutex::new(Ticker::new(LINE_EVERY));
    let mut lines: Vec<Option<Vec<Cell>>> = vec![None; total];
    for phase in line_phases(grid) {
        let scanned: Vec<(usize, Vec<Cell>)> = phase
            .into_par_iter()
            .map(|line| {
                let hints = line_hints(grid, line, &lines);
                let cells = scan_line(&grid.line(line), &hints, settings);
                let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                let pct = 100.0 * n as f64 / total as f64;
                match progress {
                    Progress::Quiet => {}
                    Progress::Terminal => eprint!("\rscan: {n}/{total} lines ({pct:.0} %)"),
                    Progress::Lines => {
                        let due = ticker.lock().is_ok_and(|mut t| t.due(Instant::now()));
                        if due {
                            eprintln!("scan: {n}/{total} lines ({pct:.0} %)");
                        }
                    }
                }
                (line, cells)
            })
            .collect();
        for (line, cells) in scanned {
            lines[line] = Some(cells);
        }
    }
    let mut cells: Vec<Cell> = lines.into_iter().flatten().flatten().collect();
    match progress {
        Progress::Quiet => {}
        Progress::Terminal => eprint!("\rscan: continuing across lines…          "),
        Progress::Lines => eprintln!("scan: {total}/{total} lines; continuing across lines"),
    }
    refine_grid(grid, &mut cells, settings);
    let stable = cells.iter().filter(|c| c.stable).count();
    let line = format!(
        "scan: {} cells, {stable} with a stable fixed point",
        cells.len()
    );
    match progress {
        Progress::Quiet => {}
        Progress::Terminal => eprintln!("\r{line}"),
        Progress::Lines => eprintln!("{line}"),
    }
    cells
}

/// The CSV columns of `bslip scan`.
pub const CSV_HEADER: &str =
    "alpha_deg,k,energy,class,peaks,symmetric,stable,dx,y,max_abs_eigenvalue,speed";

/// Writes the cells as CSV, row by row (empty fields where a `none` cell
/// has no value).
pub fn write_csv(out: &mut dyn Write, cells: &[Cell]) -> std::io::Result<()> {
    writeln!(out, "{CSV_HEADER}")?;
    let num = |v: Option<f64>, decimals| v.map(|x| fixed(x, decimals)).unwrap_or_default();
    for c in cells {
        writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{}",
            Compact(c.alpha_deg),
            Compact(c.k),
            Compact(c.energy),
            c.class.name(),
            c.peaks.map(|p| p.to_string()).unwrap_or_default(),
            c.symmetric.map(|s| s.to_string()).unwrap_or_default(),
            c.stable,
            num(c.dx, 9),
            num(c.y, 9),
            num(c.max_abs_eigenvalue, 6),
            num(c.speed, 6),
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_progress_line_is_due_at_once_then_every_interval() {
        let t0 = Instant::now();
        let mut t = Ticker::new(LINE_EVERY);
        let at = |s: f64| t0 + Duration::from_secs_f64(s);
        let due: Vec<bool> = [0.0, 0.1, 4.9, 5.0, 5.1, 9.9, 10.0, 30.0]
            .iter()
            .map(|&s| t.due(at(s)))
            .collect();
        assert_eq!(due, [true, false, false, true, false, false, true, true]);
    }
}
