//! `bslip scan`: the parameter-domain scan over α0 × k (× Es), lines in
//! parallel (rayon), with a progress line on stderr when it is a terminal.

use bslip::model::params::{ParamName, ParamSpec};
use bslip::model::report::GaitChoice;
use bslip::model::scan::{
    line_hints, line_phases, refine_grid, scan_line, Axis, Cell, ScanGrid, ScanMethod, ScanSettings,
};
use clap::{Args, ValueEnum};
use rayon::prelude::*;
use serde_json::json;
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};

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
    #[arg(long, value_enum, default_value_t = ScanGait::Walking)]
    pub gait: ScanGait,
    /// `continuation` (fast) or `full`: the paper's search at every cell (the reference).
    #[arg(long, value_enum, default_value_t = MethodArg::Continuation)]
    pub method: MethodArg,
    /// CSV output (the default).
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
}

/// m, l0 and g (the paper's values by default).
#[derive(Args, Debug, Clone, Copy)]
pub struct BodyArgs {
    /// Body mass m (kg).
    #[arg(
        long,
        value_name = "KG",
        allow_negative_numbers = true,
        default_value_t = 80.0
    )]
    pub mass: f64,
    /// Leg rest length l0 (m).
    #[arg(
        long,
        value_name = "M",
        allow_negative_numbers = true,
        default_value_t = 1.0
    )]
    pub leg_length: f64,
    /// Gravitational acceleration g (m/s²).
    #[arg(
        long,
        value_name = "M_PER_S2",
        allow_negative_numbers = true,
        default_value_t = 9.81
    )]
    pub gravity: f64,
}

impl BodyArgs {
    fn spec(&self) -> ParamSpec {
        ParamSpec {
            mass: self.mass,
            leg_length: self.leg_length,
            gravity: self.gravity,
            ..ParamSpec::new(60.0, 1.0, 1.0)
        }
    }
}

/// Gaits of a scan.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ScanGait {
    Walking,
    Running,
    Both,
}

impl From<ScanGait> for GaitChoice {
    fn from(g: ScanGait) -> Self {
        match g {
            ScanGait::Walking => GaitChoice::Walking,
            ScanGait::Running => GaitChoice::Running,
            ScanGait::Both => GaitChoice::Both,
        }
    }
}

/// Scan method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    Continuation,
    Full,
}

fn axis(name: ParamName) -> impl Fn(&str) -> Result<Axis, String> + Clone {
    move |s: &str| Axis::parse(name, s).map_err(|e| e.to_string())
}

/// Runs `scan`: the CSV or JSON text, or a usage error.
pub fn run(args: &ScanArgs) -> Result<String, String> {
    let grid = ScanGrid::with_body(args.alpha, args.k, args.energy, args.body.spec())
        .map_err(|e| e.to_string())?;
    let mut settings = ScanSettings::new(args.gait.into());
    settings.method = match args.method {
        MethodArg::Continuation => ScanMethod::Continuation,
        MethodArg::Full => ScanMethod::FullSearch,
    };
    let cells = scan(&grid, &settings, std::io::stderr().is_terminal());
    Ok(if args.json {
        let v = json!({
            "grid": {"alpha": grid.alpha(), "k": grid.k(), "energy": grid.energy()},
            "gait": settings.gait,
            "method": settings.method,
            "cells": cells,
        });
        format!("{}\n", serde_json::to_string(&v).expect("serializable"))
    } else {
        csv(&cells)
    })
}

/// Scans `grid`: the lines of each phase in parallel, then continuation
/// across lines (as [`bslip::model::scan::scan_grid`] does sequentially).
pub fn scan(grid: &ScanGrid, settings: &ScanSettings, progress: bool) -> Vec<Cell> {
    let total = grid.lines();
    let done = AtomicUsize::new(0);
    let mut lines: Vec<Option<Vec<Cell>>> = vec![None; total];
    for phase in line_phases(grid) {
        let scanned: Vec<(usize, Vec<Cell>)> = phase
            .into_par_iter()
            .map(|line| {
                let hints = line_hints(grid, line, &lines);
                let cells = scan_line(&grid.line(line), &hints, settings);
                let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                if progress {
                    eprint!(
                        "\rscan: {n}/{total} lines ({:.0} %)",
                        100.0 * n as f64 / total as f64
                    );
                }
                (line, cells)
            })
            .collect();
        for (line, cells) in scanned {
            lines[line] = Some(cells);
        }
    }
    let mut cells: Vec<Cell> = lines.into_iter().flatten().flatten().collect();
    if progress {
        eprint!("\rscan: continuing across lines…          ");
    }
    refine_grid(grid, &mut cells, settings);
    if progress {
        let stable = cells.iter().filter(|c| c.stable).count();
        eprintln!(
            "\rscan: {} cells, {stable} with a stable fixed point",
            cells.len()
        );
    }
    cells
}

/// The CSV columns of `bslip scan`.
pub const CSV_HEADER: &str =
    "alpha_deg,k,energy,class,peaks,symmetric,stable,dx,y,max_abs_eigenvalue,speed";

/// The cells as CSV (empty fields where a `none` cell has no value).
pub fn csv(cells: &[Cell]) -> String {
    let mut out = String::with_capacity(80 * (cells.len() + 1));
    out.push_str(CSV_HEADER);
    out.push('\n');
    let num = |v: Option<f64>| v.map(|x| format!("{x:.9}")).unwrap_or_default();
    for c in cells {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{}",
            c.alpha_deg,
            c.k,
            c.energy,
            c.class.name(),
            c.peaks.map(|p| p.to_string()).unwrap_or_default(),
            c.symmetric.map(|s| s.to_string()).unwrap_or_default(),
            c.stable,
            num(c.dx),
            num(c.y),
            c.max_abs_eigenvalue
                .map(|x| format!("{x:.6}"))
                .unwrap_or_default(),
            c.speed.map(|x| format!("{x:.6}")).unwrap_or_default(),
        );
    }
    out
}
