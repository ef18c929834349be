//! `bslip basin`: the basin of attraction of the apex return map at one
//! parameter set (`model::studies::basin`, appendix b): where every cell of
//! a grid of apex states goes within N steps — the stable fixed point it
//! arrives at, the failure, or wandering — rows in parallel (rayon), with a
//! progress line on stderr when it is a terminal; a summary, CSV or JSON.
//! `figure basin` draws the same basin (`crate::figure`).

use crate::args::{echo, integer, named, positive, ParamArgs};
use crate::cli::Failure;
use crate::fixed_points_cmd::{fixed_point_lines, header, FixedPointJson};
use bslip::model::maps::failure::FailureKind;
use bslip::model::maps::gait::Gait;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::{Compact, Params};
use bslip::model::studies::basin::{
    attractors, basin_row, check_settings, Basin, BasinError, BasinGrid, BasinSettings, Outcome,
    MAX_BASIN_CELLS, MAX_STEPS,
};
use bslip::model::studies::report::{
    analyse_fixed_point, FixedPointReport, ParamsReport, SUMMARY_SAMPLES,
};
use bslip::model::studies::scan::{Axis, AxisProblem};
use clap::Args;
use rayon::prelude::*;
use serde::{Serialize, Serializer};
use std::fmt::Write as _;
use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Values per axis of the default grid (`BasinGrid::default_for`).
pub const DEFAULT_VALUES: usize = 101;

/// The allowed Δx axis, in words.
pub const DX_AXIS_ALLOWED: &str = "FROM:TO:STEP or one value, finite numbers of metres";
/// The allowed y axis, in words.
pub const Y_AXIS_ALLOWED: &str = "FROM:TO:STEP or one value, every y > 0 m";
/// The allowed radius, in words.
pub const RADIUS_ALLOWED: &str = "radius > 0 (units of l0)";

/// The grid and the rule of a basin: shared by `basin` and `figure basin`.
#[derive(Args, Debug, Clone, Copy)]
pub struct BasinGridArgs {
    /// Basin: Δx axis (m), FROM:TO:STEP or one value [default: ±l0 cos α0 in 101 values]; walking only.
    #[arg(long, value_name = "FROM:TO:STEP", allow_hyphen_values = true, value_parser = coordinate("dx"))]
    pub dx: Option<Axis>,
    /// Basin: apex height axis y (m), FROM:TO:STEP or one value [default: y_TD to l0 (running: to Es/(m g)) in 101 values].
    #[arg(long, value_name = "FROM:TO:STEP", allow_hyphen_values = true, value_parser = coordinate("y"))]
    pub y: Option<Axis>,
    /// Basin: N, the most steps of the map per cell.
    #[arg(long, value_name = "N", default_value_t = BasinSettings::default().steps, allow_hyphen_values = true, value_parser = integer("steps", 1, MAX_STEPS))]
    pub steps: u32,
    /// Basin: distance to a stable fixed point that counts as arrived (units of l0).
    #[arg(long, value_name = "R", default_value_t = BasinSettings::default().radius, allow_hyphen_values = true, value_parser = positive(RADIUS_ALLOWED))]
    pub radius: f64,
}

/// Arguments of `bslip basin`.
#[derive(Args, Debug, Clone, Copy)]
pub struct BasinArgs {
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    grid: BasinGridArgs,
    /// Walking (apex states Δx × y) or running (apex heights y).
    #[arg(long, default_value_t = Gait::Walking, value_parser = named(Gait::BOTH, Gait::as_str))]
    gait: Gait,
    /// One CSV row per cell.
    #[arg(long, conflicts_with = "json")]
    csv: bool,
    /// JSON: parameters, grid, settings, attractors and cells.
    #[arg(long)]
    json: bool,
}

/// A value parser for the axis of the apex coordinate `coordinate` (`dx`
/// or `y`): `FROM:TO:STEP` or one value, a list of values by the model's
/// rules (`Axis::shape_problem`), y above the ground. Its error is the
/// model's [`BasinError`], which [`basin_error_line`] words.
pub fn coordinate(coordinate: &'static str) -> impl Fn(&str) -> Result<Axis, BasinError> + Clone {
    move |text: &str| {
        let err = |problem| BasinError::Axis {
            coordinate,
            problem,
        };
        let numbers: Result<Vec<f64>, _> = text.split(':').map(|s| s.trim().parse()).collect();
        let axis = match numbers.map_err(|_| err(AxisProblem::Syntax))?[..] {
            [v] => Axis::single(v),
            [from, to, step] => Axis { from, to, step },
            _ => return Err(err(AxisProblem::Syntax)),
        };
        if let Some(problem) = axis.shape_problem() {
            return Err(err(problem));
        }
        if coordinate == "y" && axis.from <= 0.0 {
            return Err(err(AxisProblem::OutOfRange));
        }
        Ok(axis)
    }
}

/// The line of a rejected basin axis or setting, naming its flag; `text` is
/// the value as given (for an axis).
pub fn basin_error_line(e: &BasinError, text: &str) -> String {
    match e {
        BasinError::Axis {
            coordinate,
            problem,
        } => {
            let (allowed, range) = match *coordinate {
                "y" => (Y_AXIS_ALLOWED, "y > 0 m"),
                _ => (DX_AXIS_ALLOWED, "finite numbers of metres"),
            };
            let shown = if text.is_empty() {
                "''".into()
            } else {
                echo(text)
            };
            match problem {
                AxisProblem::OutOfRange => {
                    format!("invalid --{coordinate} {shown}: every value must lie in {range}")
                }
                AxisProblem::TooManyValues => format!(
                    "invalid --{coordinate} {shown}: too many values; allowed: at most {} values per axis, {MAX_BASIN_CELLS} cells per basin",
                    bslip::model::studies::scan::MAX_AXIS_VALUES
                ),
                other => format!("invalid --{coordinate} {shown}: {}; allowed: {allowed}", other.words()),
            }
        }
        BasinError::Steps { steps } => {
            format!("invalid --steps {steps}: allowed range is 1 <= steps <= {MAX_STEPS}")
        }
        BasinError::Radius { radius } => format!(
            "invalid --radius {}: allowed range is {RADIUS_ALLOWED}",
            Compact(*radius)
        ),
        BasinError::TooManyCells { cells } => {
            format!("invalid grid: {cells} cells; allowed are at most {MAX_BASIN_CELLS} cells per basin")
        }
    }
}

/// An axis as a user would type it, with compact numbers.
fn axis_text(a: &Axis) -> String {
    crate::scan_cmd::axis_text(a)
}

/// The grid and the settings of `args` for `gait` at `p`, or the usage
/// error: `--dx` with running, a grid over [`MAX_BASIN_CELLS`] cells (with
/// its flags and the cap), N or the radius (the model's `check_settings`).
pub fn request(
    p: &Params,
    gait: Gait,
    args: &BasinGridArgs,
) -> Result<(BasinGrid, BasinSettings), Failure> {
    if gait == Gait::Running && args.dx.is_some() {
        return Err(Failure::Usage(
            "invalid --dx: it applies to walking only (a running apex is in flight); allowed with --gait walking".into(),
        ));
    }
    let default = BasinGrid::default_for(p, gait, DEFAULT_VALUES);
    let (dx, y) = (args.dx.unwrap_or(default.dx), args.y.unwrap_or(default.y));
    let grid = BasinGrid::new(gait, dx, y).map_err(|e| {
        Failure::Usage(match e.clone() {
            BasinError::TooManyCells { cells } => {
                let flag = |name: &str, given: Option<Axis>, a: &Axis| match given {
                    Some(g) => format!("--{name} {} ({} values)", axis_text(&g), a.len()),
                    None => format!("default --{name} ({} values)", a.len()),
                };
                format!(
                    "invalid grid: {} × {} = {cells} cells; allowed are at most {MAX_BASIN_CELLS} cells per basin",
                    flag("dx", args.dx, &dx),
                    flag("y", args.y, &y)
                )
            }
            BasinError::Axis { coordinate, .. } => {
                let axis = if coordinate == "dx" { &dx } else { &y };
                basin_error_line(&e, &axis_text(axis))
            }
            other => basin_error_line(&other, ""),
        })
    })?;
    let settings = BasinSettings {
        steps: args.steps,
        radius: args.radius,
        solver: SolverConfig::default(),
    };
    check_settings(&settings).map_err(|e| Failure::Usage(basin_error_line(&e, "")))?;
    Ok((grid, settings))
}

/// The basin of `grid` at `p`: the model's attractors, then the rows in
/// parallel (each row as `model::studies::basin::basin_row` computes it), a
/// progress line on stderr if `progress`.
pub fn compute(p: &Params, grid: &BasinGrid, settings: &BasinSettings, progress: bool) -> Basin {
    let attractors = attractors(p, &settings.solver, grid.gait);
    let rows = grid.y.len();
    let done = AtomicUsize::new(0);
    let outcomes: Vec<Vec<Outcome>> = (0..rows)
        .into_par_iter()
        .map(|j| {
            let row = basin_row(p, grid, &attractors, settings, j);
            let n = done.fetch_add(1, Ordering::Relaxed) + 1;
            if progress {
                eprint!(
                    "\rbasin: {n}/{rows} rows ({:.0} %)",
                    100.0 * n as f64 / rows as f64
                );
            }
            row
        })
        .collect();
    if progress {
        eprintln!("\rbasin: {} cells                    ", grid.cells());
    }
    Basin {
        grid: *grid,
        attractors,
        outcomes: outcomes.concat(),
    }
}

/// Runs `basin`, writing the summary, the CSV rows or the JSON to `out`.
pub fn run(args: &BasinArgs, out: &mut dyn Write) -> Result<(), Failure> {
    let p = args.params.params()?;
    let (grid, settings) = request(&p, args.gait, &args.grid)?;
    let basin = compute(&p, &grid, &settings, std::io::stderr().is_terminal());
    if args.json {
        write_json(out, &p, &basin, &settings)?;
    } else if args.csv {
        write_csv(out, &basin)?;
    } else {
        out.write_all(summary(&p, &basin, &settings).as_bytes())?;
    }
    Ok(())
}

/// The cells of `basin` in row order (y, then Δx): Δx (walking only), y, outcome.
fn cells(basin: &Basin) -> impl Iterator<Item = (Option<f64>, f64, &Outcome)> {
    let g = &basin.grid;
    let columns = g.dx.len();
    basin.outcomes.iter().enumerate().map(move |(n, o)| {
        let [dx, y] = g.state(n % columns, n / columns);
        let dx = (g.gait == Gait::Walking).then_some(dx + 0.0);
        (dx, y + 0.0, o)
    })
}

/// The CSV columns of `bslip basin --csv`.
pub const CSV_HEADER: &str = "dx,y,outcome,target,steps,failure";

/// The outcome's name: `converged`, `failed` or `wandering`.
fn outcome_name(o: &Outcome) -> &'static str {
    match o {
        Outcome::Converged { .. } => "converged",
        Outcome::Failed { .. } => "failed",
        Outcome::Wandering => "wandering",
    }
}

/// Writes one CSV row per cell: the apex state as given to the map (numbers
/// that parse back to the same `f64`; Δx empty for running), the outcome,
/// the attractor's index, the steps taken or the failing step, the failure.
fn write_csv(out: &mut dyn Write, basin: &Basin) -> std::io::Result<()> {
    writeln!(out, "{CSV_HEADER}")?;
    for (dx, y, o) in cells(basin) {
        let dx = dx.map(|v| Compact(v).to_string()).unwrap_or_default();
        let (target, steps, failure) = match *o {
            Outcome::Converged { target, steps } => (target.to_string(), steps.to_string(), ""),
            Outcome::Failed { failure, step } => (String::new(), step.to_string(), failure.code()),
            Outcome::Wandering => (String::new(), String::new(), ""),
        };
        writeln!(
            out,
            "{dx},{},{},{target},{steps},{failure}",
            Compact(y),
            outcome_name(o)
        )?;
    }
    Ok(())
}

/// The JSON of `bslip basin --json`.
#[derive(Serialize)]
struct BasinJson<'a> {
    params: ParamsReport,
    grid: GridJson,
    settings: SettingsJson,
    attractors: Vec<FixedPointJson<'a>>,
    cells: CellsJson<'a>,
}

#[derive(Serialize)]
struct GridJson {
    gait: Gait,
    /// `null` for running.
    dx: Option<Axis>,
    y: Axis,
    columns: usize,
    rows: usize,
}

#[derive(Serialize)]
struct SettingsJson {
    steps: u32,
    radius: f64,
}

#[derive(Serialize)]
struct CellJson<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    dx: Option<f64>,
    y: f64,
    #[serde(flatten)]
    outcome: &'a Outcome,
}

/// The cells, serialised as they are iterated (not collected first).
struct CellsJson<'a>(&'a Basin);

impl Serialize for CellsJson<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(cells(self.0).map(|(dx, y, outcome)| CellJson { dx, y, outcome }))
    }
}

/// The attractors of `basin` as `fixed-points --json` gives them (with the
/// scalars of their gaits).
fn attractor_reports(p: &Params, basin: &Basin) -> Vec<FixedPointReport> {
    let cfg = SolverConfig::default();
    basin
        .attractors
        .iter()
        .map(|fp| FixedPointReport {
            fixed_point: fp.clone(),
            summary: analyse_fixed_point(p, &cfg, fp, SUMMARY_SAMPLES).map(|a| a.summary),
        })
        .collect()
}

fn write_json(
    out: &mut dyn Write,
    p: &Params,
    basin: &Basin,
    settings: &BasinSettings,
) -> std::io::Result<()> {
    let g = &basin.grid;
    let reports = attractor_reports(p, basin);
    let doc = BasinJson {
        params: ParamsReport::of(p),
        grid: GridJson {
            gait: g.gait,
            dx: (g.gait == Gait::Walking).then_some(g.dx),
            y: g.y,
            columns: g.dx.len(),
            rows: g.y.len(),
        },
        settings: SettingsJson {
            steps: settings.steps,
            radius: settings.radius,
        },
        attractors: reports.iter().map(FixedPointJson::of).collect(),
        cells: CellsJson(basin),
    };
    serde_json::to_writer(&mut *out, &doc).map_err(std::io::Error::from)?;
    writeln!(out)
}

/// Cells per outcome: converged to each attractor (with their steps), each
/// failure kind present (in the legend's order), wandering.
pub struct Counts {
    /// Steps of the cells that arrived, per attractor.
    pub converged: Vec<Vec<u32>>,
    /// Cells per failure kind, for the kinds present.
    pub failed: Vec<(FailureKind, usize)>,
    /// Cells that wandered.
    pub wandering: usize,
}

impl Counts {
    /// The counts of `basin`.
    pub fn of(basin: &Basin) -> Counts {
        let mut converged = vec![Vec::new(); basin.attractors.len()];
        let mut failed: Vec<(FailureKind, usize)> =
            FailureKind::ALL.iter().map(|k| (*k, 0)).collect();
        let mut wandering = 0;
        for o in &basin.outcomes {
            match *o {
                Outcome::Converged { target, steps } => converged[target].push(steps),
                Outcome::Failed { failure, .. } => {
                    if let Some(entry) = failed.iter_mut().find(|(k, _)| *k == failure) {
                        entry.1 += 1;
                    }
                }
                Outcome::Wandering => wandering += 1,
            }
        }
        failed.retain(|(_, n)| *n > 0);
        Counts {
            converged,
            failed,
            wandering,
        }
    }
}

/// A coordinate's axis in the summary: `0.933581 to 1 m (101 values)`.
fn axis_words(a: &Axis) -> String {
    use crate::numbers::short;
    if a.len() == 1 {
        format!("{} m", short(a.from))
    } else {
        format!(
            "{} to {} m ({} values)",
            short(a.value(0)),
            short(a.value(a.len() - 1)),
            a.len()
        )
    }
}

/// The text summary: the parameters, the grid and the rule, each attractor
/// with |λ| and its stability in words, then the cells per outcome.
fn summary(p: &Params, basin: &Basin, settings: &BasinSettings) -> String {
    let g = &basin.grid;
    let total = basin.outcomes.len();
    let mut out = header(p);
    let coordinates = match g.gait {
        Gait::Walking => format!("dx {} × y {}", axis_words(&g.dx), axis_words(&g.y)),
        Gait::Running => format!("y {}", axis_words(&g.y)),
    };
    let _ = writeln!(
        out,
        "{} basin: {coordinates} = {total} cells; N = {} steps, radius {} l0",
        g.gait,
        settings.steps,
        Compact(settings.radius)
    );
    if basin.attractors.is_empty() {
        let _ = writeln!(out, "no stable {} fixed point: no cell can arrive", g.gait);
    }
    for (i, fp) in basin.attractors.iter().enumerate() {
        out.push_str(&fixed_point_lines(&format!("target {i}:"), fp));
    }
    let counts = Counts::of(basin);
    let _ = writeln!(out, "outcomes:");
    let share = |n: usize| 100.0 * n as f64 / total.max(1) as f64;
    let mut lines: Vec<(String, usize, String)> = Vec::new();
    for (i, steps) in counts.converged.iter().enumerate() {
        let more = match median_and_max(steps) {
            Some((median, max)) => format!("  (steps: median {median}, max {max})"),
            None => String::new(),
        };
        lines.push((format!("converged to target {i}"), steps.len(), more));
    }
    for (kind, n) in &counts.failed {
        let what = format!("failed: {} ({})", kind.label(), kind.code());
        lines.push((what, *n, String::new()));
    }
    let what = format!("wandering ({} steps)", settings.steps);
    lines.push((what, counts.wandering, String::new()));
    let width = lines.iter().map(|l| l.0.chars().count()).max().unwrap_or(0);
    for (what, n, more) in lines {
        let _ = writeln!(
            out,
            "  {what:<width$} {n:>7} cells {:>5.1} %{more}",
            share(n)
        );
    }
    out
}

/// The median (lower) and the largest of `steps`, or `None` if empty.
fn median_and_max(steps: &[u32]) -> Option<(u32, u32)> {
    let mut sorted = steps.to_vec();
    sorted.sort_unstable();
    Some((*sorted.get((sorted.len().max(1) - 1) / 2)?, *sorted.last()?))
}
