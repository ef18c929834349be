//! The requests: flags turned into the model's grids and settings (a
//! scan's grid, a basin's grid and rule, the window of the boundaries, a
//! Newton start), or the usage error naming the flags.

use crate::failure::Failure;
use crate::output::apex::{apex_line, ApexFlags, ApexOut};
use crate::usage::allowed::DX_ALLOWED;
use crate::usage::flags::{BasinGridArgs, BodyArgs};
use crate::usage::lines::{basin_error_line, param_line_with, scan_error_line};
use bslip::format::Compact;
use bslip::model::maps::gait::Gait;
use bslip::model::plant::apex::{running_start, walking_start, WalkingApex};
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::{Body, ParamName, Params};
use bslip::model::studies::basin::{
    check_settings, BasinError, BasinGrid, BasinSettings, MAX_BASIN_CELLS,
};
use bslip::model::studies::continuation::{BoundariesConfig, Window};
use bslip::model::studies::scan::{Axis, Guess, ScanError, ScanGrid, MAX_CELLS};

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
pub fn scan_grid(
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

/// Values per axis of the default grid (`BasinGrid::default_for`).
pub const DEFAULT_VALUES: usize = 101;

/// The grid and the settings of `args` for `gait` at `p`, or the usage
/// error: `--dx` with running, a grid over [`MAX_BASIN_CELLS`] cells (with
/// its flags and the cap), N or the radius (the model's `check_settings`).
pub fn basin_request(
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

/// The configuration of `args`, its parameters checked at the window's
/// corners (k̂ and Ês grow with k and Es: the corners bound them).
pub fn boundaries_config(
    energy: f64,
    alpha: (f64, f64),
    k: (f64, f64),
    stride: u32,
    body: &BodyArgs,
) -> Result<BoundariesConfig, Failure> {
    for kk in [k.0, k.1] {
        for a in [alpha.0, alpha.1] {
            body.params(a, kk, energy)?;
        }
    }
    let mut cfg = if stride >= 8 {
        let mut c = BoundariesConfig::figure_4b(energy);
        c.stride = (stride as usize, stride as usize);
        c
    } else {
        BoundariesConfig::thorough(energy, stride as usize)
    };
    cfg.window = Window { alpha, k };
    cfg.body = body.body();
    Ok(cfg)
}

/// The Newton start of `flags` (`dx`, `y`: the values given) for `gait` at
/// `p`, used where the search finds no stable fixed point
/// (`model::studies::scan::cell_fixed_points`): none without `y`; refused
/// with the range it breaks where it is no apex of the gait.
pub fn newton_start(
    p: &Params,
    gait: Gait,
    dx: Option<f64>,
    y: Option<f64>,
    flags: ApexFlags,
) -> Result<Guess, Failure> {
    let mut guess = Guess::default();
    let Some(y) = y else {
        return Ok(guess);
    };
    let (fdx, fy) = (flags.dx, flags.y);
    let refuse = |e| Failure::Usage(apex_line(&e, ApexOut { dx, y }, flags));
    match (gait, dx) {
        (Gait::Walking, None) => {
            return Err(Failure::Usage(format!(
                "missing {fdx}: a walking start needs it with {fy} ({DX_ALLOWED})"
            )))
        }
        (Gait::Walking, Some(dx)) => {
            walking_start(p, WalkingApex { dx, y }).map_err(refuse)?;
            guess.walking.push([dx, y]);
        }
        (Gait::Running, Some(_)) => {
            return Err(Failure::Usage(format!(
                "invalid {fdx}: allowed with --gait walking only (a running apex has no dx)"
            )))
        }
        (Gait::Running, None) => {
            running_start(p, y).map_err(refuse)?;
            guess.running.push(y);
        }
    }
    Ok(guess)
}
