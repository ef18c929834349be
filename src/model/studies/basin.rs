//! Basins of attraction at fixed parameters: where a walker (or runner)
//! that starts at an apex state goes within N steps of the return map
//! (appendix b: a stable fixed point attracts the apex states around it).
//!
//! A cell of the apex section — (Δx, y) for walking, y for running — is
//! iterated with the map until it comes within [`BasinSettings::radius`] of
//! a stable fixed point ([`Outcome::Converged`], with the steps it took),
//! a step fails ([`Outcome::Failed`], with the failure's kind and the step),
//! or N steps pass ([`Outcome::Wandering`]). A cell that is no apex state
//! (below y_TD, a stance leg longer than l0, too little energy) fails as
//! [`FailureKind::InvalidApex`] at step 0, as the step map refuses it, even
//! where the radius reaches it. Cells are independent: a
//! caller may compute any subset in any order (coarse first, refined where
//! neighbours differ) and in parallel.

use super::scan::{cell_fixed_points, Axis, AxisProblem, Guess, ScanSettings};
use crate::model::maps::failure::FailureKind;
use crate::model::maps::fixed_points::FixedPoint;
use crate::model::maps::gait::Gait;
use crate::model::maps::return_map::{running_map, walking_map};
use crate::model::plant::apex::{running_start, walking_start, WalkingApex};
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::Params;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Most steps a basin may iterate.
pub const MAX_STEPS: u32 = 10_000;

/// Most cells in one basin grid (a few seconds on two cores at N = 30).
pub const MAX_BASIN_CELLS: usize = 1_000_000;

/// How a basin is computed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BasinSettings {
    /// N: the most steps of the map per cell.
    pub steps: u32,
    /// Distance (units of l0) to a stable fixed point that counts as arrived.
    pub radius: f64,
    /// The integrator.
    pub solver: SolverConfig,
}

impl Default for BasinSettings {
    fn default() -> Self {
        BasinSettings {
            steps: 30,
            radius: 1e-2,
            solver: SolverConfig::default(),
        }
    }
}

/// Where one apex state goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "outcome")]
pub enum Outcome {
    /// Within the radius of stable fixed point `target` (an index into
    /// [`Basin::attractors`]) after `steps` steps (0: it starts there).
    Converged {
        /// The fixed point reached.
        target: usize,
        /// Steps taken.
        steps: u32,
    },
    /// Step `step` (0 is the first) failed.
    Failed {
        /// How.
        failure: FailureKind,
        /// Which step.
        step: u32,
    },
    /// N steps, neither arrived nor failed.
    Wandering,
}

/// A rejected basin request.
#[derive(Clone, Debug, PartialEq)]
pub enum BasinError {
    /// An axis is not a list of values.
    Axis {
        /// `dx` or `y`.
        coordinate: &'static str,
        /// What is wrong.
        problem: AxisProblem,
    },
    /// More than [`MAX_BASIN_CELLS`] cells.
    TooManyCells {
        /// Cells asked for.
        cells: usize,
    },
    /// N outside 1..=[`MAX_STEPS`].
    Steps {
        /// N asked for.
        steps: u32,
    },
    /// The radius is not a positive number.
    Radius {
        /// The radius asked for.
        radius: f64,
    },
}

impl fmt::Display for BasinError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BasinError::Axis {
                coordinate,
                problem,
            } => write!(f, "invalid {coordinate} axis: {}", problem.words()),
            BasinError::TooManyCells { cells } => write!(
                f,
                "the basin grid has {cells} cells: at most {MAX_BASIN_CELLS} are allowed"
            ),
            BasinError::Steps { steps } => {
                write!(f, "invalid steps {steps}: allowed are 1 to {MAX_STEPS}")
            }
            BasinError::Radius { radius } => {
                write!(f, "invalid radius {radius}: it must be a number > 0")
            }
        }
    }
}

impl std::error::Error for BasinError {}

/// The apex states of a basin: Δx × y (walking) or y alone (running).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BasinGrid {
    /// Walking or running.
    pub gait: Gait,
    /// The Δx axis (m; walking only, a single 0 for running).
    pub dx: Axis,
    /// The y axis (m).
    pub y: Axis,
}

impl BasinGrid {
    /// Checks the axes and the size.
    pub fn new(gait: Gait, dx: Axis, y: Axis) -> Result<BasinGrid, BasinError> {
        for (coordinate, a) in [("dx", &dx), ("y", &y)] {
            if let Some(problem) = a.shape_problem() {
                return Err(BasinError::Axis {
                    coordinate,
                    problem,
                });
            }
        }
        let dx = match gait {
            Gait::Walking => dx,
            Gait::Running => Axis::single(0.0),
        };
        let cells = dx.len().saturating_mul(y.len());
        if cells > MAX_BASIN_CELLS {
            return Err(BasinError::TooManyCells { cells });
        }
        Ok(BasinGrid { gait, dx, y })
    }

    /// The region where apex states of `gait` exist at `p`, in about `n`
    /// values per axis: y from y_TD to l0 (walking) or to Es/(m g) (running),
    /// Δx within ±l0 cos α0 (a leg no longer than l0 at y_TD).
    pub fn default_for(p: &Params, gait: Gait, n: usize) -> BasinGrid {
        let n = n.max(2);
        let lo = p.touchdown_height();
        let hi = match gait {
            Gait::Walking => p.leg_length(),
            Gait::Running => (p.energy() / p.body_weight()).max(lo * (1.0 + 1e-9)),
        };
        let axis = |from: f64, to: f64| Axis {
            from,
            to,
            step: (to - from) / (n - 1) as f64,
        };
        let reach = p.touchdown_offset();
        BasinGrid {
            gait,
            dx: match gait {
                Gait::Walking => axis(-reach, reach),
                Gait::Running => Axis::single(0.0),
            },
            y: axis(lo, hi),
        }
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.dx.len() * self.y.len()
    }

    /// The apex state of cell `(i, j)`: Δx index `i`, y index `j`.
    pub fn state(&self, i: usize, j: usize) -> [f64; 2] {
        [self.dx.value(i), self.y.value(j)]
    }
}

/// A basin: the stable fixed points that attract, and every cell's outcome.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Basin {
    /// The grid.
    pub grid: BasinGrid,
    /// The stable fixed points, indexed by [`Outcome::Converged::target`].
    pub attractors: Vec<FixedPoint>,
    /// The outcome of cell (i, j) at `j * dx.len() + i` (rows of constant y).
    pub outcomes: Vec<Outcome>,
}

/// The stable fixed points of `gait` at `p`: the attractors of its basin.
pub fn attractors(p: &Params, cfg: &SolverConfig, gait: Gait) -> Vec<FixedPoint> {
    attractors_from(p, cfg, gait, &Guess::default())
}

/// [`attractors`], with the stable fixed points Newton verifies from
/// `starts` where the search finds none (`scan::cell_fixed_points`: the
/// page's basin has the attractors its readouts show).
pub fn attractors_from(
    p: &Params,
    cfg: &SolverConfig,
    gait: Gait,
    starts: &Guess,
) -> Vec<FixedPoint> {
    let settings = ScanSettings {
        solver: *cfg,
        ..ScanSettings::new(gait.into())
    };
    cell_fixed_points(p, &settings, starts)
        .into_iter()
        .filter(|f| f.stable)
        .collect()
}

/// Where the apex state `start` ([Δx, y]; running: [0, y]) of `gait` goes.
pub fn outcome(
    p: &Params,
    gait: Gait,
    attractors: &[FixedPoint],
    settings: &BasinSettings,
    start: [f64; 2],
) -> Outcome {
    let radius = settings.radius * p.leg_length();
    let at = |s: [f64; 2]| {
        attractors.iter().position(|f| {
            let d = match gait {
                Gait::Walking => (s[0] - f.dx.unwrap_or(0.0)).hypot(s[1] - f.y),
                Gait::Running => (s[1] - f.y).abs(),
            };
            d <= radius
        })
    };
    // A start that is no apex state fails as such before the radius is
    // asked (a cell below y_TD may lie within it): the step map's own rule.
    let valid = match gait {
        Gait::Walking => walking_start(
            p,
            WalkingApex {
                dx: start[0],
                y: start[1],
            },
        ),
        Gait::Running => running_start(p, start[1]),
    };
    if valid.is_err() {
        return Outcome::Failed {
            failure: FailureKind::InvalidApex,
            step: 0,
        };
    }
    let mut s = start;
    for step in 0..=settings.steps {
        if let Some(target) = at(s) {
            return Outcome::Converged {
                target,
                steps: step,
            };
        }
        if step == settings.steps {
            break;
        }
        let next = match gait {
            Gait::Walking => walking_map(p, &settings.solver, s),
            Gait::Running => running_map(p, &settings.solver, s[1]).map(|y| [0.0, y]),
        };
        match next {
            Ok(v) => s = v,
            Err(e) => {
                return Outcome::Failed {
                    failure: e.kind(),
                    step,
                }
            }
        }
    }
    Outcome::Wandering
}

/// The outcomes of row `j` (constant y) of `grid`.
pub fn basin_row(
    p: &Params,
    grid: &BasinGrid,
    attractors: &[FixedPoint],
    settings: &BasinSettings,
    j: usize,
) -> Vec<Outcome> {
    (0..grid.dx.len())
        .map(|i| outcome(p, grid.gait, attractors, settings, grid.state(i, j)))
        .collect()
}

/// Checks N and the radius.
pub fn check_settings(settings: &BasinSettings) -> Result<(), BasinError> {
    if settings.steps == 0 || settings.steps > MAX_STEPS {
        return Err(BasinError::Steps {
            steps: settings.steps,
        });
    }
    if !(settings.radius.is_finite() && settings.radius > 0.0) {
        return Err(BasinError::Radius {
            radius: settings.radius,
        });
    }
    Ok(())
}

/// The whole basin, sequentially (the CLI runs the rows in parallel).
pub fn basin(p: &Params, grid: &BasinGrid, settings: &BasinSettings) -> Result<Basin, BasinError> {
    check_settings(settings)?;
    let attractors = attractors(p, &settings.solver, grid.gait);
    let outcomes = (0..grid.y.len())
        .flat_map(|j| basin_row(p, grid, &attractors, settings, j))
        .collect();
    Ok(Basin {
        grid: *grid,
        attractors,
        outcomes,
    })
}
