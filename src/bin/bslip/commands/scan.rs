//! `bslip scan`: the parameter-domain scan over α0 × k (× Es), lines in
//! parallel (rayon), with a progress line on stderr when it is a terminal
//! ([`Progress`]; the figures also write lines into a file or pipe).

use crate::failure::Failure;
use crate::output::numbers::fixed;
use crate::runners::progress::Progress;
use crate::runners::scan::scan;
use crate::usage::flags::BodyArgs;
use crate::usage::parse::{axis, named};
use crate::usage::requests::scan_grid;
use bslip::format::Compact;
use bslip::model::maps::gait::GaitChoice;
use bslip::model::plant::params::ParamName;
use bslip::model::studies::scan::{Axis, Cell, ScanMethod, ScanSettings};
use clap::{Args, ValueEnum};
use serde::Serialize;
use std::io::{IsTerminal, Write};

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
    let grid = scan_grid(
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
