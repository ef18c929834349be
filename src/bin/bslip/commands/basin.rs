//! `bslip basin`: the basin of attraction of the apex return map at one
//! parameter set (`model::studies::basin`, appendix b): where every cell of
//! a grid of apex states goes within N steps — the stable fixed point it
//! arrives at, the failure, or wandering — rows in parallel (rayon), with a
//! progress line on stderr when it is a terminal; a summary, CSV or JSON.
//! `--start-dx/--start-y` is a Newton start for the attractors where the
//! search finds no stable fixed point (as the page's basin starts from its
//! readouts' gait: `model::studies::basin::attractors_from`).
//! `figure basin` draws the same basin (`commands/figure.rs`).

use crate::failure::Failure;
use crate::output::apex::ApexFlags;
use crate::output::fixed_points::{fixed_point_lines, header, FixedPointJson};
use crate::output::numbers::short;
use crate::runners::basin::compute;
use crate::usage::flags::{BasinGridArgs, ParamArgs, StartArgs};
use crate::usage::parse::named;
use crate::usage::requests::{basin_request, newton_start};
use bslip::format::Compact;
use bslip::model::maps::failure::FailureKind;
use bslip::model::maps::gait::Gait;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::Params;
use bslip::model::studies::basin::{Basin, BasinSettings, Outcome};
use bslip::model::studies::report::{
    analyse_fixed_point, FixedPointReport, ParamsReport, SUMMARY_SAMPLES,
};
use bslip::model::studies::scan::Axis;
use clap::Args;
use serde::{Serialize, Serializer};
use std::fmt::Write as _;
use std::io::{IsTerminal, Write};

/// Arguments of `bslip basin`.
#[derive(Args, Debug, Clone, Copy)]
pub struct BasinArgs {
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    grid: BasinGridArgs,
    #[command(flatten)]
    start: StartArgs,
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

/// Runs `basin`, writing the summary, the CSV rows or the JSON to `out`.
pub fn run(args: &BasinArgs, out: &mut dyn Write) -> Result<(), Failure> {
    let p = args.params.params()?;
    let (grid, settings) = basin_request(&p, args.gait, &args.grid)?;
    let (dx, y) = (args.start.start_dx, args.start.start_y);
    let starts = newton_start(&p, args.gait, dx, y, ApexFlags::START)?;
    let basin = compute(
        &p,
        &grid,
        &settings,
        &starts,
        std::io::stderr().is_terminal(),
    );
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
