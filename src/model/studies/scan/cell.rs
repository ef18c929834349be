//! A scanned cell: its class (the paper's figure 4 legend), how it was
//! decided, and the guesses it offers its neighbours.

use serde::{Deserialize, Serialize};

/// A cell's class: that of its most stable stable fixed point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum CellClass {
    /// No stable fixed point found.
    None,
    /// Stable walking with `peaks` vertical-force peaks per stance.
    Walking {
        /// Peaks of one leg's vertical GRF (0 if the gait could not be analysed).
        peaks: usize,
        /// Δx* = 0.
        symmetric: bool,
    },
    /// Stable running.
    Running,
    /// Both a stable walking and a stable running fixed point (with
    /// `--gait both`); `peaks` and `symmetric` are the walking gait's.
    WalkingAndRunning {
        /// Peaks of the walking gait's vertical GRF.
        peaks: usize,
        /// The walking fixed point is symmetric.
        symmetric: bool,
    },
}

impl CellClass {
    /// The class's name in CSV and JSON.
    pub fn name(&self) -> &'static str {
        match self {
            CellClass::None => "none",
            CellClass::Walking { .. } => "walking",
            CellClass::Running => "running",
            CellClass::WalkingAndRunning { .. } => "walking_and_running",
        }
    }
}

/// How a cell's answer was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CellSource {
    /// Newton from a neighbour's fixed point, where the cell's full search
    /// found no stable one.
    Continuation,
    /// The full search (as `bslip fixed-points`).
    Search,
}

/// One scanned cell. The fixed-point fields describe the reported fixed
/// point: the walking one if there is a stable walking fixed point, else the
/// running one; they are `None` in a `none` cell.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    /// α0 (deg).
    pub alpha_deg: f64,
    /// k (N/m).
    pub k: f64,
    /// Es (J).
    pub energy: f64,
    /// The class.
    pub class: CellClass,
    /// Vertical GRF peaks of the reported gait.
    pub peaks: Option<usize>,
    /// Whether the reported gait is symmetric.
    pub symmetric: Option<bool>,
    /// A stable fixed point exists (class is not `none`).
    pub stable: bool,
    /// Δx* (m), walking only.
    pub dx: Option<f64>,
    /// Apex height y* (m).
    pub y: Option<f64>,
    /// max |λ| of the reported fixed point.
    pub max_abs_eigenvalue: Option<f64>,
    /// Average speed (m/s).
    pub speed: Option<f64>,
    /// max y − min y of the COM over a step (m): the amplitude that tells
    /// C-like solutions from A- and B-like ones.
    pub vertical_excursion: Option<f64>,
    /// How the reported fixed point (or its absence) was found.
    pub found_by: CellSource,
    /// Apex height of the stable running fixed point, when there is one (also
    /// in `walking_and_running` cells, whose other fields are the walking
    /// gait's).
    pub running_y: Option<f64>,
}

/// Starting points for continuation: neighbours' stable fixed points.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Guess {
    /// Walking apex states `[Δx, y]`.
    pub walking: Vec<[f64; 2]>,
    /// Running apex heights.
    pub running: Vec<f64>,
}

impl Guess {
    /// The stable fixed points of `cell` as guesses.
    pub fn of(cell: &Cell) -> Guess {
        let mut g = Guess::default();
        g.add(cell);
        g
    }

    /// Adds the stable fixed points of `cell`.
    pub fn add(&mut self, cell: &Cell) {
        if let (true, Some(dx), Some(y)) = (cell.has_walking(), cell.dx, cell.y) {
            self.walking.push([dx, y]);
        }
        if let Some(y) = cell.running_y {
            self.running.push(y);
        }
    }

    /// No guess at all.
    pub fn is_empty(&self) -> bool {
        self.walking.is_empty() && self.running.is_empty()
    }
}

impl Cell {
    /// Whether the cell has a stable walking fixed point.
    pub fn has_walking(&self) -> bool {
        matches!(
            self.class,
            CellClass::Walking { .. } | CellClass::WalkingAndRunning { .. }
        )
    }
    /// Whether the cell has a stable running fixed point.
    pub fn has_running(&self) -> bool {
        matches!(
            self.class,
            CellClass::Running | CellClass::WalkingAndRunning { .. }
        )
    }
}
