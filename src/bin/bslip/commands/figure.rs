//! `bslip figure 3|4a|4b|basin --out FILE.svg`: the paper's figures and a
//! basin of attraction, drawn by `bslip::plot` into plotters' SVG backend.

use crate::failure::Failure;
use crate::output::apex::ApexFlags;
use crate::output::branch::{points, PointJson};
use crate::output::fixed_points::symmetry;
use crate::runners::gaits::most_stable;
use crate::runners::progress::Progress;
use crate::runners::scan::scan;
use crate::runners::{basin, boundaries, branch};
use crate::usage::allowed::TO_ALLOWED;
use crate::usage::flags::{BasinGridArgs, BodyArgs, StartArgs};
use crate::usage::parse::{axis, named, number};
use crate::usage::requests::{
    axis_text, basin_request, boundaries_config, newton_start, scan_grid,
};
use bslip::format::Compact;
use bslip::model::maps::fixed_points::find_walking;
use bslip::model::maps::fixed_points::SearchConfig;
use bslip::model::maps::gait::{Gait, GaitChoice};
use bslip::model::maps::param::Param;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::ParamName;
use bslip::model::studies::presets::{A, FIGURE_3};
use bslip::model::studies::scan::{speed_summary, Axis, Cell, ScanGrid, ScanSettings};
use bslip::plot::basin::{draw_basin, BasinView};
use bslip::plot::bifurcation::{draw_bifurcation, BifurcationPlot, BranchLine, ChangeMark};
use bslip::plot::boundaries::draw_domain_map_with_curves;
use bslip::plot::{draw_domain_map, draw_energy_domains, draw_stance_patterns, DomainMap};
use clap::{Args, ValueEnum};
use plotters::prelude::*;
use std::io::IsTerminal;
use std::path::PathBuf;

/// Samples over the stance of each pattern of figure 3.
const PATTERN_SAMPLES: usize = 401;

/// Which figure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Which {
    /// Stance patterns of the examples A, B, C.
    #[value(name = "3")]
    Fig3,
    /// Domains of stable walking and running over Es, with the average speed.
    #[value(name = "4a")]
    Fig4a,
    /// The α0 × k slice at 816 J, by class, with A, B, C marked.
    #[value(name = "4b")]
    Fig4b,
    /// The basin of attraction of walking at one parameter set (preset A by default).
    #[value(name = "basin")]
    Basin,
    /// A branch of gaits against --vary (y* or speed), its changes marked
    /// (preset A in k by default).
    #[value(name = "bifurcation")]
    Bifurcation,
}

/// What a bifurcation diagram plots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Show {
    /// The apex height y*.
    Y,
    /// The average speed.
    Speed,
    /// |λ|max.
    Lambda,
}

/// Arguments of `bslip figure`.
#[derive(Args, Debug, Clone)]
pub struct FigureArgs {
    /// Which figure: 3, 4a, 4b, basin or bifurcation.
    #[arg(value_enum)]
    pub which: Which,
    /// The SVG file to write.
    #[arg(long, value_name = "FILE.svg")]
    pub out: PathBuf,
    /// α0 axis of the maps (4a, 4b) [default: 4b 60:80:0.25, 4a 55:85:0.5]; basin, bifurcation: one value [default: A's 69].
    #[arg(long, value_name = "FROM:TO:STEP", allow_hyphen_values = true, value_parser = axis(ParamName::Alpha0))]
    pub alpha: Option<Axis>,
    /// k axis of the maps (4a, 4b) [default: 4b 5000:30000:250, 4a 5000:60000:1000]; basin, bifurcation: one value [default: A's 14000].
    #[arg(long, value_name = "FROM:TO:STEP", allow_hyphen_values = true, value_parser = axis(ParamName::Stiffness))]
    pub k: Option<Axis>,
    /// Es of the slice (4b), of the basin and of the bifurcation diagram's start [default: 816].
    #[arg(long, value_name = "J", allow_hyphen_values = true, value_parser = axis(ParamName::Energy))]
    pub energy: Option<Axis>,
    /// Es of the walking slices of 4a.
    #[arg(long, value_name = "FROM:TO:STEP", default_value = "780:860:20", allow_hyphen_values = true, value_parser = axis(ParamName::Energy))]
    pub walking_energy: Axis,
    /// Es of the running slices of 4a.
    #[arg(long, value_name = "FROM:TO:STEP", default_value = "1200:2400:400", allow_hyphen_values = true, value_parser = axis(ParamName::Energy))]
    pub running_energy: Axis,
    /// Width and height of the SVG (px).
    #[arg(long, value_name = "W:H", allow_hyphen_values = true, value_parser = size)]
    pub size: Option<(u32, u32)>,
    #[command(flatten)]
    pub body: BodyArgs,
    #[command(flatten)]
    pub basin: BasinGridArgs,
    #[command(flatten)]
    pub start: StartArgs,
    /// 4b: draw the boundary curves of `bslip boundaries` over the cells.
    #[arg(long)]
    pub boundaries: bool,
    /// bifurcation: the parameter varied [default: k].
    #[arg(long, value_parser = named(Param::ALL, Param::as_str))]
    pub vary: Option<Param>,
    /// bifurcation: the value to continue to [default: 5000 and 30000 for k, 60 and 80 for alpha, 780 and 880 for energy: both ways].
    #[arg(long, value_name = "VALUE", allow_hyphen_values = true, value_parser = number(TO_ALLOWED))]
    pub to: Option<f64>,
    /// bifurcation: the gait.
    #[arg(long, default_value_t = Gait::Walking, value_parser = named(Gait::BOTH, Gait::as_str))]
    pub gait: Gait,
    /// bifurcation: what to plot.
    #[arg(long, value_enum, default_value_t = Show::Y)]
    pub show: Show,
}

fn size(s: &str) -> Result<(u32, u32), String> {
    let bad = || "expected W:H; allowed range is 100 <= W, H <= 10000 px".to_string();
    let (w, h) = s.split_once(':').ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if !(100..=10_000).contains(&w) || !(100..=10_000).contains(&h) {
        return Err(bad());
    }
    Ok((w, h))
}

/// Draws the figure and writes it; returns a one-line note for stdout. Bad
/// arguments are a usage error (exit 2); computing, drawing or writing
/// failed, [`Failure::Nothing`] (exit 1).
pub fn run(args: &FigureArgs) -> Result<String, Failure> {
    type Draw = fn(&FigureArgs, (u32, u32)) -> Result<String, Failure>;
    let (default_size, svg): ((u32, u32), Draw) = match args.which {
        Which::Fig3 => ((1200, 900), figure3),
        Which::Fig4a => ((1500, 1000), figure4a),
        Which::Fig4b => ((900, 700), figure4b),
        Which::Basin => ((1100, 760), figure_basin),
        Which::Bifurcation => ((1000, 640), figure_bifurcation),
    };
    if args.which != Which::Basin && args.start.start_y.is_some() {
        return Err(Failure::Usage(
            "--start-dx/--start-y are a Newton start for a basin's attractors: `figure basin` only"
                .into(),
        ));
    }
    let dims = args.size.unwrap_or(default_size);
    let text = svg(args, dims)?;
    std::fs::write(&args.out, text)
        .map_err(|e| Failure::Nothing(format!("cannot write {}: {e}", args.out.display())))?;
    Ok(format!("wrote {}\n", args.out.display()))
}

fn draw_err<E: std::fmt::Display>(e: E) -> Failure {
    Failure::Nothing(format!("drawing failed: {e}"))
}

fn figure3(args: &FigureArgs, dims: (u32, u32)) -> Result<String, Failure> {
    let mut columns = Vec::new();
    for ex in FIGURE_3 {
        let p = args.body.params(ex.alpha_deg, ex.stiffness, ex.energy)?;
        let (_, a) = most_stable(&p, Gait::Walking, PATTERN_SAMPLES)
            .map_err(|e| Failure::Nothing(format!("{}: {e}", ex.name)))?;
        let title = format!(
            "{}: α0 = {}°, k = {} kN/m, {:.2} m/s, {} peaks, {}",
            ex.name,
            ex.alpha_deg,
            ex.stiffness / 1000.0,
            a.summary.speed,
            a.summary.peaks,
            symmetry(a.summary.symmetric)
        );
        columns.push((title, a.pattern));
    }
    let refs: Vec<(&str, &_)> = columns.iter().map(|(t, p)| (t.as_str(), p)).collect();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, dims).into_drawing_area();
        draw_stance_patterns(&root, &refs).map_err(draw_err)?;
        root.present().map_err(draw_err)?;
    }
    Ok(out)
}

fn grid(
    args: &FigureArgs,
    alpha: Axis,
    k: Axis,
    energy: Axis,
    energy_flag: &str,
) -> Result<ScanGrid, Failure> {
    scan_grid(alpha, k, energy, energy_flag, args.body.body()).map_err(Failure::Usage)
}

/// Scans `grid` with progress on stderr: on a terminal one line in place,
/// else a line first (`what`), every few seconds and at the end (figure 4a
/// takes minutes).
fn run_scan(grid: &ScanGrid, gait: GaitChoice, what: &str) -> Vec<Cell> {
    let progress = match std::io::stderr().is_terminal() {
        true => Progress::Terminal,
        false => {
            eprintln!(
                "{what}: {} {gait} cells ({} values of α0 × {} of k × {} of Es)",
                grid.cells(),
                grid.alpha().len(),
                grid.k().len(),
                grid.energy().len()
            );
            Progress::Lines
        }
    };
    scan(grid, &ScanSettings::new(gait), progress)
}

/// The one value of the axis of `name` given as `given`, or `default`; an
/// axis of more than one value is a usage error (`what`: why one).
fn one_value(
    given: Option<Axis>,
    name: ParamName,
    what: &str,
    default: f64,
) -> Result<f64, Failure> {
    let axis = given.unwrap_or(Axis::single(default));
    if axis.len() != 1 {
        return Err(Failure::Usage(format!(
            "invalid --{} {}: {what}; allowed is one value, {}",
            name.as_str(),
            axis_text(&axis),
            name.allowed()
        )));
    }
    Ok(axis.from)
}

fn figure4b(args: &FigureArgs, dims: (u32, u32)) -> Result<String, Failure> {
    let energy = Axis::single(one_value(
        args.energy,
        ParamName::Energy,
        "figure 4b is one slice",
        FIGURE_3[0].energy,
    )?);
    let g = grid(
        args,
        args.alpha.unwrap_or(Axis {
            from: 60.0,
            to: 80.0,
            step: 0.25,
        }),
        args.k.unwrap_or(Axis {
            from: 5000.0,
            to: 30_000.0,
            step: 250.0,
        }),
        energy,
        "--energy",
    )?;
    // Both checked before either is computed.
    let boundaries = if args.boundaries {
        let a = g.alpha();
        let k = g.k();
        Some(boundaries_config(
            energy.from,
            (a.from, a.value(a.len() - 1)),
            (k.from, k.value(k.len() - 1)),
            8,
            &args.body,
        )?)
    } else {
        None
    };
    let cells = run_scan(&g, GaitChoice::Walking, "figure 4b");
    let curves = match boundaries {
        Some(cfg) => boundaries::compute(&cfg, std::io::stderr().is_terminal())?.curves,
        None => Vec::new(),
    };
    let speed = speed_summary(&cells)
        .first()
        .map(|s| format!(", average speed {:.2} m/s", s.mean))
        .unwrap_or_default();
    let mut map = DomainMap::fit(
        &cells,
        &format!("stable walking at Es = {} J{speed}", energy.from),
    );
    map.marks = FIGURE_3
        .iter()
        .filter(|ex| ex.energy == energy.from)
        .map(|ex| (ex.name.to_string(), ex.alpha_deg, ex.stiffness))
        .collect();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, dims).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        if args.boundaries {
            draw_domain_map_with_curves(&root, &cells, &map, &curves).map_err(draw_err)?;
        } else {
            draw_domain_map(&root, &cells, &map).map_err(draw_err)?;
        }
        root.present().map_err(draw_err)?;
    }
    Ok(out)
}

fn figure4a(args: &FigureArgs, dims: (u32, u32)) -> Result<String, Failure> {
    let alpha = args.alpha.unwrap_or(Axis {
        from: 55.0,
        to: 85.0,
        step: 0.5,
    });
    let k = args.k.unwrap_or(Axis {
        from: 5000.0,
        to: 60_000.0,
        step: 1000.0,
    });
    // Both grids are checked before either is scanned.
    let grids = [
        (
            grid(args, alpha, k, args.walking_energy, "--walking-energy")?,
            GaitChoice::Walking,
        ),
        (
            grid(args, alpha, k, args.running_energy, "--running-energy")?,
            GaitChoice::Running,
        ),
    ];
    let mut all: Vec<Cell> = Vec::new();
    for (g, gait) in &grids {
        all.extend(run_scan(g, *gait, "figure 4a"));
    }
    let speeds = speed_summary(&all);
    let mut energies: Vec<f64> = all.iter().map(|c| c.energy).collect();
    energies.dedup();
    let slices: Vec<(f64, Vec<Cell>)> = energies
        .iter()
        .map(|e| (*e, all.iter().filter(|c| c.energy == *e).copied().collect()))
        .collect();
    let refs: Vec<(f64, &[Cell])> = slices.iter().map(|(e, c)| (*e, c.as_slice())).collect();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, dims).into_drawing_area();
        draw_energy_domains(&root, &refs, &speeds, 4).map_err(draw_err)?;
        root.present().map_err(draw_err)?;
    }
    Ok(out)
}

/// The basin of walking at `--alpha`, `--k`, `--energy` (each one value;
/// preset A's where not given) over `--dx` × `--y` (by default the region
/// of apex states, 101 × 101), with every fixed point of `find_walking` and
/// the basin's attractors (`--start-dx/--start-y`: a Newton start for
/// them where the search finds no stable fixed point, as `bslip basin`).
fn figure_basin(args: &FigureArgs, dims: (u32, u32)) -> Result<String, Failure> {
    let one = "a basin is at one parameter set";
    let alpha = one_value(args.alpha, ParamName::Alpha0, one, A.alpha_deg)?;
    let k = one_value(args.k, ParamName::Stiffness, one, A.stiffness)?;
    let energy = one_value(args.energy, ParamName::Energy, one, A.energy)?;
    let p = args.body.params(alpha, k, energy)?;
    let (grid, settings) = basin_request(&p, Gait::Walking, &args.basin)?;
    let (dx, y) = (args.start.start_dx, args.start.start_y);
    let starts = newton_start(&p, Gait::Walking, dx, y, ApexFlags::START)?;
    let basin = basin::compute(
        &p,
        &grid,
        &settings,
        &starts,
        std::io::stderr().is_terminal(),
    );
    let mut fixed_points =
        find_walking(&p, &SolverConfig::default(), &SearchConfig::default()).fixed_points;
    // An attractor found from the start only is drawn and numbered too (the
    // search's own attractors are its fixed points, to the bit).
    for a in &basin.attractors {
        if !fixed_points.iter().any(|f| f.dx == a.dx && f.y == a.y) {
            fixed_points.push(a.clone());
        }
    }
    let name = FIGURE_3
        .iter()
        .find(|ex| (ex.alpha_deg, ex.stiffness, ex.energy) == (alpha, k, energy))
        .map(|ex| format!("{}: ", ex.name))
        .unwrap_or_default();
    let title = format!(
        "basin of attraction, {name}α0 = {}°, k = {} kN/m, Es = {} J (radius {} l0)",
        Compact(alpha),
        Compact(k / 1000.0),
        Compact(energy),
        Compact(settings.radius)
    );
    let view = BasinView {
        basin: &basin,
        fixed_points: &fixed_points,
        steps: settings.steps,
        title: &title,
    };
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, dims).into_drawing_area();
        draw_basin(&root, &view).map_err(draw_err)?;
        root.present().map_err(draw_err)?;
    }
    Ok(out)
}

/// A change's short label in a bifurcation diagram.
fn change_label(c: &bslip::model::studies::continuation::Change) -> String {
    use bslip::model::studies::continuation::ChangeKind as K;
    match c.kind {
        K::Fold => "fold".into(),
        K::PeriodDoubling => "PD".into(),
        K::NeimarkSacker { angle_deg } => format!("NS {angle_deg:.0}°"),
        K::Pitchfork => "BP".into(),
        K::BranchEnd { cause } => format!("end: {}", cause.code()),
    }
}

/// The default targets of a bifurcation diagram from `v`: figure 4b's
/// range of `vary` (60–80°, 5–30 kN/m, 780–880 J), one each way; where `v`
/// lies beyond an end, that way's target is as far again past `v` as half
/// the range (within α0's 1–89°, above half of `v` for k and Es).
pub fn both_ways(vary: Param, v: f64) -> Vec<f64> {
    let (lo, hi) = match vary {
        Param::Alpha0 => (60.0, 80.0),
        Param::Stiffness => (5000.0, 30_000.0),
        Param::Energy => (780.0, 880.0),
    };
    let half = 0.5 * (hi - lo);
    let (floor, ceiling) = match vary {
        Param::Alpha0 => (1.0, 89.0),
        _ => (0.5 * v, f64::INFINITY),
    };
    let down = if v > lo { lo } else { (v - half).max(floor) };
    let up = if v < hi { hi } else { (v + half).min(ceiling) };
    vec![down, up]
}

/// The bifurcation diagram of the gait at `--alpha --k --energy` (one
/// value each, preset A's by default) followed in `--vary` to `--to` (by
/// default both ways over figure 4b's range), y*, speed or |λ|max.
fn figure_bifurcation(args: &FigureArgs, dims: (u32, u32)) -> Result<String, Failure> {
    let one = "a branch starts at one parameter set";
    let alpha = one_value(args.alpha, ParamName::Alpha0, one, A.alpha_deg)?;
    let k = one_value(args.k, ParamName::Stiffness, one, A.stiffness)?;
    let energy = one_value(args.energy, ParamName::Energy, one, A.energy)?;
    let p = args.body.params(alpha, k, energy)?;
    let vary = args.vary.unwrap_or(Param::Stiffness);
    let targets = match args.to {
        Some(t) => vec![t],
        None => both_ways(vary, vary.value(&p)),
    };
    let start = (args.basin.dx.map(|a| a.from), args.basin.y.map(|a| a.from));
    let unit = match vary {
        Param::Stiffness => 1000.0,
        _ => 1.0,
    };
    let x_label = match vary {
        Param::Alpha0 => "angle of attack α0 (deg)",
        Param::Stiffness => "leg stiffness k (kN/m)",
        Param::Energy => "system energy Es (J)",
    };
    let y_label = match args.show {
        Show::Y => "apex height y* (m)",
        Show::Speed => "average speed (m/s)",
        Show::Lambda => "largest |λ|",
    };
    let mut lines = Vec::new();
    let mut marks = Vec::new();
    for to in targets {
        // A default target at the start is no way to go; a given one is
        // refused (`follow`).
        if to == vary.value(&p) && args.to.is_none() {
            continue;
        }
        let b = branch::follow(&p, args.gait, vary, to, start)?;
        let pts = points(&b);
        let q = |pt: &PointJson| match args.show {
            Show::Y => Some(pt.y),
            Show::Speed => pt.speed,
            Show::Lambda => Some(pt.max_abs_eigenvalue),
        };
        lines.push(BranchLine {
            points: pts
                .iter()
                .filter_map(|pt| q(pt).map(|v| (pt.value / unit, v, pt.stable)))
                .collect(),
            label: format!("{} to {} {}", vary.as_str(), Compact(to), vary.unit()),
        });
        for c in &b.changes {
            // The quantity at the change: y*, or the nearest point's.
            let v = match args.show {
                Show::Y => Some(c.y),
                Show::Lambda => Some(c.max_abs_eigenvalue),
                Show::Speed => pts
                    .iter()
                    .min_by(|a, b| {
                        (a.value - c.value)
                            .abs()
                            .total_cmp(&(b.value - c.value).abs())
                    })
                    .and_then(|pt| pt.speed),
            };
            if let Some(v) = v {
                marks.push(ChangeMark {
                    x: c.value / unit,
                    y: v,
                    label: change_label(c),
                });
            }
        }
    }
    let plot = BifurcationPlot {
        title: format!(
            "{} gait from α0 = {}°, k = {} kN/m, Es = {} J, followed in {}",
            args.gait.as_str(),
            Compact(alpha),
            Compact(k / 1000.0),
            Compact(energy),
            vary.symbol()
        ),
        x_label: x_label.into(),
        y_label: y_label.into(),
        lines,
        marks,
        keys: ["stable".into(), "unstable".into()],
    };
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, dims).into_drawing_area();
        draw_bifurcation(&root, &plot).map_err(draw_err)?;
        root.present().map_err(draw_err)?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bifurcation_diagram_goes_both_ways_from_its_start() {
        // (varied, start, targets): figure 4b's range, or past a start
        // beyond it (the running gait at 1600 J was drawn downwards only).
        let table = [
            (Param::Energy, 816.0, [780.0, 880.0]),
            (Param::Energy, 1600.0, [780.0, 1650.0]),
            (Param::Energy, 700.0, [650.0, 880.0]),
            (Param::Stiffness, 14_000.0, [5000.0, 30_000.0]),
            (Param::Stiffness, 40_000.0, [5000.0, 52_500.0]),
            (Param::Stiffness, 3000.0, [1500.0, 30_000.0]),
            (Param::Alpha0, 85.0, [60.0, 89.0]),
            (Param::Alpha0, 55.0, [45.0, 80.0]),
        ];
        for (vary, v, want) in table {
            let got = both_ways(vary, v);
            assert_eq!(got, want, "{vary:?} from {v}");
            assert!(got[0] < v && v < got[1], "{vary:?} from {v}: {got:?}");
        }
    }
}
