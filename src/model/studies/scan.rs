//! Parameter-domain scans: the paper's figure 4.
//!
//! Over a grid of α0 × k (× Es), each cell gets the class of its most stable
//! stable fixed point — none, walking with n vertical-force peaks (symmetric
//! or not), running — with the same semantics as the single-point analysis
//! ([`super::report::fixed_point_reports`] + [`super::report::most_stable`], peaks and
//! symmetry from [`GaitSummary`]).
//!
//! Every cell gets the full search of the single-point analysis
//! ([`find_walking`], [`find_running`]; about 2 ms a cell), so wherever that
//! finds a stable fixed point the scan's answer is exactly
//! `bslip fixed-points`'. Where it finds none, **continuation** may add one:
//! Newton ([`polish_walking`], [`polish_running`]) from the stable fixed
//! points of neighbouring cells, each verified by Newton and the exact
//! Jacobian — the few cells on the domains' edges that no seed reaches.
//! (Earlier versions skipped the search where every seed's iteration failed;
//! that was unsound, since Newton from a seed can reach a stable fixed point
//! whose basin holds no seed.)
//!
//! Along a line of cells ([`scan_line`]: constant Es and k, α0 ascending)
//! continuation runs forward, then backward into the cells the forward pass
//! left empty. A grid's lines run in two [`line_phases`]: lines at even k
//! indices, then the odd ones with guesses from the lines on either side
//! ([`line_hints`]); [`refine`] finally continues across lines (a flood fill
//! over each 2-D slice). [`scan_grid`] does all of it sequentially.
//! [`ScanMethod::FullSearch`] skips continuation (the reference). The tests
//! and `docs/reproduction.md` compare both methods cell by cell.
//!
//! Pure: no I/O, no clock, no threads. Callers parallelise over the lines of
//! a phase (the CLI with rayon, the page with Web Workers: a worker can take
//! `grid.line(i)` and its `line_hints` and return `scan_line`'s cells).

use super::analysis::GaitSummary;
use super::report::analyse_fixed_point;
use crate::model::maps::fixed_points::{polish_running, polish_walking, FixedPoint, SearchConfig};
use crate::model::maps::gait::Gait;
use crate::model::maps::gait::GaitChoice;
use crate::model::maps::search::{find_running, find_walking};
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::{ParamName, ParamSpec, Params};
use serde::{Deserialize, Serialize};
use std::fmt;

/// Samples over the stance with which a cell's gait is analysed: the same as
/// [`super::report::fixed_point_reports`], so that peaks and symmetry agree.
pub const ANALYSIS_SAMPLES: usize = 201;

/// Most values on one axis.
pub const MAX_AXIS_VALUES: usize = 100_000;

/// Most cells in one grid: a scan this size finishes in minutes on two
/// cores. Measured on the 816 J slice of figure 4b (8181 cells, release
/// build): about 2.3 ms of CPU per cell (the full search at every cell) and
/// about 0.3 kB of memory per cell (the CLI holds the cells, not their CSV or
/// JSON text). At 250 000 cells that is about 5 minutes on two cores and
/// 80 MB; the former cap of 4 000 000 meant over an hour and, with the JSON
/// built in memory at 3.2 kB per cell, 13 GB.
pub const MAX_CELLS: usize = 250_000;

/// One axis of a scan: the values `from, from + step, …` up to `to`
/// (inclusive, to within 1e-9 of a step).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    /// First value.
    pub from: f64,
    /// Last value (reached if `to − from` is a multiple of `step`).
    pub to: f64,
    /// Spacing (> 0).
    pub step: f64,
}

/// What is wrong with an axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum AxisProblem {
    /// Not of the form `FROM:TO:STEP` (or a single number).
    Syntax,
    /// A bound or the step is not a finite number.
    NotFinite,
    /// The step is zero or negative.
    StepNotPositive,
    /// `to` is below `from`.
    Reversed,
    /// A value lies outside the parameter's allowed range.
    OutOfRange,
    /// More than [`MAX_AXIS_VALUES`] values.
    TooManyValues,
}

/// A rejected scan: the axis and its range, or the grid's size.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum ScanError {
    /// An axis is invalid.
    Axis {
        /// The axis (`alpha`, `k` or `energy`).
        axis: ParamName,
        /// The axis as given.
        text: String,
        /// What is wrong.
        problem: AxisProblem,
    },
    /// The grid has more than [`MAX_CELLS`] cells.
    TooManyCells {
        /// Cells asked for.
        cells: usize,
    },
    /// The body parameters (m, l0, g) are invalid.
    Params(crate::model::plant::params::ParamError),
}

impl fmt::Display for ScanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScanError::Axis {
                axis,
                text,
                problem,
            } => {
                let name = axis.as_str();
                write!(f, "invalid --{name} {text}: ")?;
                match problem {
                    AxisProblem::Syntax => {
                        write!(f, "expected FROM:TO:STEP or a single value")
                    }
                    AxisProblem::NotFinite => write!(f, "FROM, TO and STEP must be finite numbers"),
                    AxisProblem::StepNotPositive => write!(f, "STEP must be > 0"),
                    AxisProblem::Reversed => write!(f, "TO must be >= FROM"),
                    AxisProblem::OutOfRange => {
                        write!(f, "every value must lie in {}", axis.allowed())
                    }
                    AxisProblem::TooManyValues => {
                        write!(f, "at most {MAX_AXIS_VALUES} values per axis")
                    }
                }
            }
            ScanError::TooManyCells { cells } => write!(
                f,
                "the grid has {cells} cells: at most {MAX_CELLS} are allowed"
            ),
            ScanError::Params(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ScanError {}

impl Axis {
    /// One value.
    pub fn single(value: f64) -> Axis {
        Axis {
            from: value,
            to: value,
            step: 1.0,
        }
    }

    /// Parses `FROM:TO:STEP` or a single number for the axis `name`, and validates it.
    pub fn parse(name: ParamName, text: &str) -> Result<Axis, ScanError> {
        let err = |problem| ScanError::Axis {
            axis: name,
            text: text.to_string(),
            problem,
        };
        let parts: Vec<&str> = text.split(':').map(str::trim).collect();
        let num = |s: &str| s.parse::<f64>().map_err(|_| err(AxisProblem::Syntax));
        let axis = match parts.as_slice() {
            [v] => Axis::single(num(v)?),
            [a, b, c] => Axis {
                from: num(a)?,
                to: num(b)?,
                step: num(c)?,
            },
            _ => return Err(err(AxisProblem::Syntax)),
        };
        axis.check(name, text)?;
        Ok(axis)
    }

    /// Checks the axis as the values of the parameter `name`.
    pub fn validate(&self, name: ParamName) -> Result<(), ScanError> {
        self.check(name, &self.to_string())
    }

    /// [`Axis::validate`], naming the axis as the user wrote it (`text`).
    fn check(&self, name: ParamName, text: &str) -> Result<(), ScanError> {
        let err = |problem| ScanError::Axis {
            axis: name,
            text: text.to_string(),
            problem,
        };
        if !(self.from.is_finite() && self.to.is_finite() && self.step.is_finite()) {
            return Err(err(AxisProblem::NotFinite));
        }
        if self.step <= 0.0 {
            return Err(err(AxisProblem::StepNotPositive));
        }
        if self.to < self.from {
            return Err(err(AxisProblem::Reversed));
        }
        if (self.to - self.from) / self.step >= MAX_AXIS_VALUES as f64 {
            return Err(err(AxisProblem::TooManyValues));
        }
        let last = self.value(self.len() - 1);
        let in_range = |v: f64| match name {
            ParamName::Alpha0 => v > 0.0 && v < 90.0,
            _ => v > 0.0,
        };
        if !in_range(self.value(0)) || !in_range(last) {
            return Err(err(AxisProblem::OutOfRange));
        }
        Ok(())
    }

    /// Number of values.
    pub fn len(&self) -> usize {
        ((self.to - self.from) / self.step + 1e-9).floor() as usize + 1
    }

    /// Always false: an axis has at least one value.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The `i`-th value, `from + i · step` (not accumulated), rounded to 13
    /// significant digits: the number a user would type for it (60.3, not
    /// 60.300000000000004), so that a cell and the single-point analysis at
    /// its printed parameters agree exactly.
    pub fn value(&self, i: usize) -> f64 {
        let v = self.from + i as f64 * self.step;
        format!("{v:.12e}").parse().unwrap_or(v)
    }

    /// All values.
    pub fn values(&self) -> Vec<f64> {
        (0..self.len()).map(|i| self.value(i)).collect()
    }
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.from == self.to {
            write!(f, "{}", self.from)
        } else {
            write!(f, "{}:{}:{}", self.from, self.to, self.step)
        }
    }
}

/// A validated grid α0 (deg) × k (N/m) × Es (J), with the body parameters
/// (m, l0, g) of `body`. Deserializing validates it too (e.g. in a worker).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawGrid")]
pub struct ScanGrid {
    alpha: Axis,
    k: Axis,
    energy: Axis,
    body: ParamSpec,
}

/// A grid as it arrives from outside, before validation.
#[derive(Deserialize)]
struct RawGrid {
    alpha: Axis,
    k: Axis,
    energy: Axis,
    body: ParamSpec,
}

impl TryFrom<RawGrid> for ScanGrid {
    type Error = ScanError;
    fn try_from(r: RawGrid) -> Result<ScanGrid, ScanError> {
        ScanGrid::with_body(r.alpha, r.k, r.energy, r.body)
    }
}

impl ScanGrid {
    /// A grid with the paper's m, l0 and g.
    pub fn new(alpha: Axis, k: Axis, energy: Axis) -> Result<ScanGrid, ScanError> {
        ScanGrid::with_body(alpha, k, energy, ParamSpec::new(60.0, 1.0, 1.0))
    }

    /// A grid with the m, l0 and g of `body` (its α0, k and Es are ignored).
    pub fn with_body(
        alpha: Axis,
        k: Axis,
        energy: Axis,
        body: ParamSpec,
    ) -> Result<ScanGrid, ScanError> {
        alpha.validate(ParamName::Alpha0)?;
        k.validate(ParamName::Stiffness)?;
        energy.validate(ParamName::Energy)?;
        let probe = ParamSpec {
            alpha0_deg: alpha.from,
            stiffness: k.from,
            energy: energy.from,
            ..body
        };
        Params::new(probe).map_err(ScanError::Params)?;
        let cells = alpha
            .len()
            .saturating_mul(k.len())
            .saturating_mul(energy.len());
        if cells > MAX_CELLS {
            return Err(ScanError::TooManyCells { cells });
        }
        Ok(ScanGrid {
            alpha,
            k,
            energy,
            body: probe,
        })
    }

    /// The α0 axis (deg).
    pub fn alpha(&self) -> Axis {
        self.alpha
    }
    /// The k axis (N/m).
    pub fn k(&self) -> Axis {
        self.k
    }
    /// The Es axis (J).
    pub fn energy(&self) -> Axis {
        self.energy
    }
    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.alpha.len() * self.k.len() * self.energy.len()
    }
    /// Number of lines (one per (Es, k)); each line runs over α0.
    pub fn lines(&self) -> usize {
        self.k.len() * self.energy.len()
    }

    /// The parameters of one cell.
    pub fn params(&self, alpha_index: usize, k_index: usize, energy_index: usize) -> Params {
        Params::new(ParamSpec {
            alpha0_deg: self.alpha.value(alpha_index),
            stiffness: self.k.value(k_index),
            energy: self.energy.value(energy_index),
            ..self.body
        })
        .expect("a validated grid's cells are valid")
    }

    /// The cells of line `line` (= energy_index · k.len() + k_index), in
    /// order of α0. Lines are numbered energy-major, then by k. Panics if
    /// `line >= self.lines()`, like an index out of bounds.
    pub fn line(&self, line: usize) -> Vec<Params> {
        let (e, k) = (line / self.k.len(), line % self.k.len());
        (0..self.alpha.len())
            .map(|a| self.params(a, k, e))
            .collect()
    }
}

/// How a scan decides a cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ScanMethod {
    /// The full search at every cell, and continuation from the neighbours'
    /// stable fixed points where it finds none (module docs).
    Continuation,
    /// The full search at every cell only: exactly the single-point analysis.
    FullSearch,
}

/// Settings of a scan.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScanSettings {
    /// Which gaits.
    pub gait: GaitChoice,
    /// With or without continuation.
    pub method: ScanMethod,
    /// The integrator of every fixed point, search and analysis.
    pub solver: SolverConfig,
    /// The search.
    pub search: SearchConfig,
}

impl ScanSettings {
    /// Default solver and search, continuation.
    pub fn new(gait: GaitChoice) -> ScanSettings {
        ScanSettings {
            gait,
            method: ScanMethod::Continuation,
            solver: SolverConfig::default(),
            search: SearchConfig::default(),
        }
    }
}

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

/// One gait's answer at a cell.
#[derive(Clone, Debug, PartialEq)]
struct Found {
    fp: FixedPoint,
    summary: Option<GaitSummary>,
    source: CellSource,
}

/// One gait's outcome: found, or not (and how that was decided).
type Outcome = Result<Found, CellSource>;

/// The more stable of `fps` (smallest max |λ|, the first of equals), as
/// [`super::report::most_stable`] chooses.
fn most_stable_of(fps: impl IntoIterator<Item = FixedPoint>) -> Option<FixedPoint> {
    fps.into_iter().filter(|f| f.stable).reduce(|a, b| {
        if b.max_abs_eigenvalue < a.max_abs_eigenvalue {
            b
        } else {
            a
        }
    })
}

fn found(p: &Params, s: &ScanSettings, fp: FixedPoint, source: CellSource) -> Found {
    let summary = analyse_fixed_point(p, &s.solver, &fp, ANALYSIS_SAMPLES).map(|a| a.summary);
    Found {
        fp,
        summary,
        source,
    }
}

/// Newton from each guess of `gait`: the stable fixed points it verifies.
fn continue_gait(p: &Params, s: &ScanSettings, gait: Gait, guess: &Guess) -> Vec<FixedPoint> {
    let (cfg, opts) = (&s.solver, &s.search);
    let fps: Vec<FixedPoint> = match gait {
        Gait::Walking => guess
            .walking
            .iter()
            .filter_map(|g| polish_walking(p, cfg, opts, *g))
            .collect(),
        Gait::Running => guess
            .running
            .iter()
            .filter_map(|g| polish_running(p, cfg, opts, *g))
            .collect(),
    };
    fps.into_iter().filter(|f| f.stable).collect()
}

/// The full search for one gait: every fixed point it finds.
fn search_gait(p: &Params, s: &ScanSettings, gait: Gait) -> Vec<FixedPoint> {
    match gait {
        Gait::Walking => find_walking(p, &s.solver, &s.search).fixed_points,
        Gait::Running => find_running(p, &s.solver, &s.search).fixed_points,
    }
}

/// One gait at one cell: the full search's most stable fixed point; where
/// it finds none, with [`ScanMethod::Continuation`], the most stable that
/// Newton verifies from the neighbours' (`guess`).
fn gait_outcome(p: &Params, s: &ScanSettings, gait: Gait, guess: &Guess) -> Outcome {
    if let Some(fp) = most_stable_of(search_gait(p, s, gait)) {
        return Ok(found(p, s, fp, CellSource::Search));
    }
    match s.method {
        ScanMethod::Continuation => most_stable_of(continue_gait(p, s, gait, guess))
            .map(|fp| found(p, s, fp, CellSource::Continuation))
            .ok_or(CellSource::Search),
        ScanMethod::FullSearch => Err(CellSource::Search),
    }
}

/// A cell's two gaits (`None`: not scanned).
#[derive(Clone, Debug)]
struct Parts {
    walking: Option<Outcome>,
    running: Option<Outcome>,
}

fn gaits(choice: GaitChoice) -> (bool, bool) {
    (choice != GaitChoice::Running, choice != GaitChoice::Walking)
}

fn cell_of(p: &Params, parts: &Parts) -> Cell {
    let w = parts.walking.as_ref().and_then(|o| o.as_ref().ok());
    let r = parts.running.as_ref().and_then(|o| o.as_ref().ok());
    let shape = |f: &Found| match f.summary {
        Some(s) => (s.peaks, s.symmetric),
        // Not analysable (not seen for a stable fixed point): no peak count.
        None => (0, f.fp.dx.is_some_and(|d| d.abs() < 1e-6 * p.leg_length())),
    };
    let class = match (w, r) {
        (Some(w), Some(_)) => {
            let (peaks, symmetric) = shape(w);
            CellClass::WalkingAndRunning { peaks, symmetric }
        }
        (Some(w), None) => {
            let (peaks, symmetric) = shape(w);
            CellClass::Walking { peaks, symmetric }
        }
        (None, Some(_)) => CellClass::Running,
        (None, None) => CellClass::None,
    };
    let shown = w.or(r);
    // A `none` cell is the full search's answer.
    let source = shown.map_or(CellSource::Search, |f| f.source);
    Cell {
        alpha_deg: p.alpha0_deg(),
        k: p.stiffness(),
        energy: p.energy(),
        class,
        peaks: shown.map(|f| shape(f).0),
        symmetric: shown.map(|f| shape(f).1),
        stable: shown.is_some(),
        dx: shown.and_then(|f| f.fp.dx),
        y: shown.map(|f| f.fp.y),
        max_abs_eigenvalue: shown.map(|f| f.fp.max_abs_eigenvalue),
        speed: shown.and_then(|f| f.summary.map(|s| s.speed)),
        vertical_excursion: shown.and_then(|f| f.summary.map(|s| s.vertical_excursion)),
        found_by: source,
        running_y: r.map(|f| f.fp.y),
    }
}

fn parts_at(p: &Params, s: &ScanSettings, guess: &Guess) -> Parts {
    let (walk, run) = gaits(s.gait);
    Parts {
        walking: walk.then(|| gait_outcome(p, s, Gait::Walking, guess)),
        running: run.then(|| gait_outcome(p, s, Gait::Running, guess)),
    }
}

/// One cell, continuing from `guess` (the stable fixed points of adjacent
/// cells; empty for none).
pub fn scan_cell(p: &Params, settings: &ScanSettings, guess: &Guess) -> Cell {
    cell_of(p, &parts_at(p, settings, guess))
}

/// Fills the gaits that `parts` lacks by continuation from `guess`; true if
/// anything was found.
fn continue_missing(p: &Params, s: &ScanSettings, parts: &mut Parts, guess: &Guess) -> bool {
    let mut changed = false;
    for (slot, gait, any) in [
        (&mut parts.walking, Gait::Walking, !guess.walking.is_empty()),
        (&mut parts.running, Gait::Running, !guess.running.is_empty()),
    ] {
        if let (Some(Err(_)), true) = (&slot, any) {
            if let Some(fp) = most_stable_of(continue_gait(p, s, gait, guess)) {
                *slot = Some(Ok(found(p, s, fp, CellSource::Continuation)));
                changed = true;
            }
        }
    }
    changed
}

fn guess_of(parts: &Parts) -> Guess {
    let mut g = Guess::default();
    if let Some(Ok(f)) = &parts.walking {
        g.walking.push([f.fp.dx.unwrap_or(0.0), f.fp.y]);
    }
    if let Some(Ok(f)) = &parts.running {
        g.running.push(f.fp.y);
    }
    g
}

/// A line of cells (normally one of [`ScanGrid::line`]: constant Es and k,
/// α0 ascending), computed in order with continuation from each cell to the
/// next, then backward into the cells left empty. `hints[i]`, if given,
/// adds guesses for cell `i` (e.g. from a coarser scan or the previous line).
pub fn scan_line(points: &[Params], hints: &[Guess], settings: &ScanSettings) -> Vec<Cell> {
    let mut parts: Vec<Parts> = Vec::with_capacity(points.len());
    let fullsearch = settings.method == ScanMethod::FullSearch;
    for (i, p) in points.iter().enumerate() {
        let mut guess = if fullsearch {
            Guess::default()
        } else {
            parts.last().map(guess_of).unwrap_or_default()
        };
        if let Some(h) = hints.get(i) {
            guess.walking.extend(&h.walking);
            guess.running.extend(&h.running);
        }
        parts.push(parts_at(p, settings, &guess));
    }
    if !fullsearch {
        for i in (0..points.len().saturating_sub(1)).rev() {
            let guess = guess_of(&parts[i + 1]);
            if !guess.is_empty() {
                continue_missing(&points[i], settings, &mut parts[i], &guess);
            }
        }
    }
    points
        .iter()
        .zip(&parts)
        .map(|(p, q)| cell_of(p, q))
        .collect()
}

/// Continuation across lines: in a slice of `cells` (row-major, `width`
/// cells per line, `points` the matching parameters), tries every cell that
/// lacks a gait from each 4-neighbour that has it, spreading from every
/// newly found cell, until nothing changes. Cells found by [`scan_line`]
/// are tried only from their neighbours in the other lines (their own line
/// has been tried). Returns the number of cells that changed.
pub fn refine(
    points: &[Params],
    cells: &mut [Cell],
    width: usize,
    settings: &ScanSettings,
) -> usize {
    if settings.method == ScanMethod::FullSearch || width == 0 || cells.len() != points.len() {
        return 0;
    }
    let (walk, run) = gaits(settings.gait);
    let n = cells.len();
    let lacks = |c: &Cell, g: &Guess| {
        (walk && !c.has_walking() && !g.walking.is_empty())
            || (run && !c.has_running() && !g.running.is_empty())
    };
    // (cell, whether its own line's neighbours are still to be tried).
    let mut queue: std::collections::VecDeque<(usize, bool)> = (0..n)
        .filter(|&i| cells[i].stable)
        .map(|i| (i, false))
        .collect();
    let mut changed = vec![false; n];
    while let Some((i, horizontal)) = queue.pop_front() {
        let guess = Guess::of(&cells[i]);
        let (row, col) = (i / width, i % width);
        let mut neighbours = Vec::with_capacity(4);
        if row > 0 {
            neighbours.push(i - width);
        }
        if i + width < n {
            neighbours.push(i + width);
        }
        if horizontal {
            if col > 0 {
                neighbours.push(i - 1);
            }
            if col + 1 < width && i + 1 < n {
                neighbours.push(i + 1);
            }
        }
        for j in neighbours {
            if !lacks(&cells[j], &guess) {
                continue;
            }
            let mut parts = parts_from_cell(&cells[j], settings.gait);
            if continue_missing(&points[j], settings, &mut parts, &guess) {
                // Keep what the cell had; add what continuation found.
                cells[j] = merge(&points[j], &cells[j], &parts);
                changed[j] = true;
                queue.push_back((j, true));
            }
        }
    }
    changed.iter().filter(|c| **c).count()
}

/// The outcomes a cell records, as far as continuation needs them: which
/// gaits are missing. (Found gaits are kept in the cell itself.)
fn parts_from_cell(c: &Cell, choice: GaitChoice) -> Parts {
    let (walk, run) = gaits(choice);
    let missing = || Err(c.found_by);
    Parts {
        walking: (walk && !c.has_walking()).then(missing),
        running: (run && !c.has_running()).then(missing),
    }
}

/// `old` with the gaits that continuation found in `parts`.
fn merge(p: &Params, old: &Cell, parts: &Parts) -> Cell {
    let new = cell_of(p, parts);
    if !old.stable {
        return new;
    }
    // One gait was there already: the cell becomes walking-and-running,
    // showing the walking fixed point.
    let (w, r) = if old.has_walking() {
        (old, &new)
    } else {
        (&new, old)
    };
    let (peaks, symmetric) = (w.peaks.unwrap_or(0), w.symmetric.unwrap_or(false));
    Cell {
        class: CellClass::WalkingAndRunning { peaks, symmetric },
        running_y: r.running_y,
        ..*w
    }
}

/// The lines of `grid` in two phases: first those at even k indices, then
/// the odd ones, which continue from the lines on either side
/// ([`line_hints`]). The lines of one phase are independent (parallel).
pub fn line_phases(grid: &ScanGrid) -> [Vec<usize>; 2] {
    let nk = grid.k().len();
    let (even, odd) = (0..grid.lines()).partition(|l| (l % nk).is_multiple_of(2));
    [even, odd]
}

/// Guesses for each cell of line `line` from the stable fixed points of the
/// cells next to it in k (same Es and α0) on the lines already scanned
/// (`scanned[l]`: line `l`'s cells, if scanned).
pub fn line_hints(grid: &ScanGrid, line: usize, scanned: &[Option<Vec<Cell>>]) -> Vec<Guess> {
    let nk = grid.k().len();
    let k = line % nk;
    let mut hints = vec![Guess::default(); grid.alpha().len()];
    let neighbours = [k.checked_sub(1), (k + 1 < nk).then_some(k + 1)];
    for other in neighbours.into_iter().flatten() {
        if let Some(Some(cells)) = scanned.get(line - k + other) {
            for (h, c) in hints.iter_mut().zip(cells) {
                h.add(c);
            }
        }
    }
    hints
}

/// Scans a whole grid sequentially: the lines by [`scan_line`] in the two
/// [`line_phases`], then each Es slice by [`refine`]. Cells are in line
/// order (Es, then k, then α0). The CLI does the same with each phase's
/// lines in parallel.
pub fn scan_grid(grid: &ScanGrid, settings: &ScanSettings) -> Vec<Cell> {
    let mut lines: Vec<Option<Vec<Cell>>> = vec![None; grid.lines()];
    for phase in line_phases(grid) {
        for line in phase {
            let hints = line_hints(grid, line, &lines);
            lines[line] = Some(scan_line(&grid.line(line), &hints, settings));
        }
    }
    let mut cells: Vec<Cell> = lines.into_iter().flatten().flatten().collect();
    refine_grid(grid, &mut cells, settings);
    cells
}

/// [`refine`] on each Es slice of a grid's `cells` (in line order).
pub fn refine_grid(grid: &ScanGrid, cells: &mut [Cell], settings: &ScanSettings) -> usize {
    let width = grid.alpha().len();
    let per_slice = width * grid.k().len();
    let mut changed = 0;
    for (e, slice) in cells.chunks_mut(per_slice).enumerate() {
        let points: Vec<Params> = (0..grid.k().len())
            .flat_map(|k| (0..width).map(move |a| grid.params(a, k, e)))
            .collect();
        changed += refine(&points, slice, width, settings);
    }
    changed
}

/// The average speed of the stable solutions of one gait at one Es (the
/// paper's figure 4a: "the average speed of all solutions that belong to one
/// system energy").
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SpeedSummary {
    /// Es (J).
    pub energy: f64,
    /// Walking or running.
    pub gait: Gait,
    /// Number of cells averaged.
    pub cells: usize,
    /// Mean speed (m/s).
    pub mean: f64,
    /// Slowest (m/s).
    pub min: f64,
    /// Fastest (m/s).
    pub max: f64,
}

impl SpeedSummary {
    /// `walking` or `running`.
    pub fn gait_name(&self) -> &'static str {
        match self.gait {
            Gait::Walking => "walking",
            Gait::Running => "running",
        }
    }
}

/// Per Es and gait, the mean and range of the speeds of the cells whose
/// reported gait it is (`walking_and_running` cells count as walking), in
/// order of Es, walking first.
pub fn speed_summary(cells: &[Cell]) -> Vec<SpeedSummary> {
    let mut out: Vec<(SpeedSummary, f64)> = Vec::new();
    for c in cells {
        let (Some(v), true) = (c.speed, c.stable) else {
            continue;
        };
        let gait = if c.has_walking() {
            Gait::Walking
        } else {
            Gait::Running
        };
        match out
            .iter_mut()
            .find(|(s, _)| s.energy == c.energy && s.gait == gait)
        {
            Some((s, sum)) => {
                s.cells += 1;
                *sum += v;
                s.min = s.min.min(v);
                s.max = s.max.max(v);
            }
            None => out.push((
                SpeedSummary {
                    energy: c.energy,
                    gait,
                    cells: 1,
                    mean: v,
                    min: v,
                    max: v,
                },
                v,
            )),
        }
    }
    let mut out: Vec<SpeedSummary> = out
        .into_iter()
        .map(|(s, sum)| SpeedSummary {
            mean: sum / s.cells as f64,
            ..s
        })
        .collect();
    out.sort_by(|a, b| {
        a.energy
            .total_cmp(&b.energy)
            .then((a.gait == Gait::Running).cmp(&(b.gait == Gait::Running)))
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::maps::fixed_points::FoundBy;

    fn found(gait: Gait, dx: Option<f64>, y: f64, peaks: usize, speed: f64) -> Found {
        Found {
            fp: FixedPoint {
                gait,
                dx,
                y,
                eigenvalues: Vec::new(),
                max_abs_eigenvalue: 0.5,
                stable: true,
                residual: 0.0,
                found_by: FoundBy::NewtonFromGuess,
                seeds: Vec::new(),
            },
            summary: Some(GaitSummary {
                speed,
                step_length: 0.5,
                step_time: 0.5,
                double_support_time: 0.1,
                duty_factor: 0.6,
                peaks,
                symmetric: dx == Some(0.0),
                recovery_percent: 30.0,
                vertical_excursion: 0.05,
                peak_ratio: 1.0,
            }),
            source: CellSource::Search,
        }
    }

    #[test]
    fn grids_validate_when_deserialized() {
        let grid = ScanGrid::new(
            Axis {
                from: 60.0,
                to: 80.0,
                step: 0.25,
            },
            Axis::single(14_000.0),
            Axis::single(816.0),
        )
        .unwrap();
        let text = serde_json::to_string(&grid).unwrap();
        let back: ScanGrid = serde_json::from_str(&text).unwrap();
        assert_eq!(back, grid);
        let bad = text.replace("\"to\":80.0", "\"to\":95.0");
        assert_ne!(bad, text);
        let err = serde_json::from_str::<ScanGrid>(&bad).unwrap_err();
        assert!(err.to_string().contains("--alpha"), "{err}");
        let settings = ScanSettings::new(GaitChoice::Both);
        let s: ScanSettings =
            serde_json::from_str(&serde_json::to_string(&settings).unwrap()).unwrap();
        assert_eq!(s, settings);
    }

    #[test]
    fn both_gaits_show_the_walking_fixed_point_and_keep_the_running_one() {
        let p = Params::paper(70.0, 20_000.0, 1000.0).unwrap();
        let walk = found(Gait::Walking, Some(0.0), 0.97, 2, 1.2);
        let run = found(Gait::Running, None, 0.9, 1, 3.5);
        let both = cell_of(
            &p,
            &Parts {
                walking: Some(Ok(walk.clone())),
                running: Some(Ok(run.clone())),
            },
        );
        assert_eq!(
            both.class,
            CellClass::WalkingAndRunning {
                peaks: 2,
                symmetric: true
            }
        );
        assert_eq!(
            (both.dx, both.y, both.speed),
            (Some(0.0), Some(0.97), Some(1.2))
        );
        assert_eq!(both.running_y, Some(0.9));
        assert!(both.has_walking() && both.has_running());
        let g = Guess::of(&both);
        assert_eq!((g.walking, g.running), (vec![[0.0, 0.97]], vec![0.9]));
        // Running only: its own numbers; a walking part found later merges in.
        let parts = Parts {
            walking: Some(Err(CellSource::Search)),
            running: Some(Ok(run)),
        };
        let running = cell_of(&p, &parts);
        assert_eq!(running.class, CellClass::Running);
        assert_eq!(
            (running.dx, running.y, running.speed),
            (None, Some(0.9), Some(3.5))
        );
        let merged = merge(
            &p,
            &running,
            &Parts {
                walking: Some(Ok(walk)),
                running: None,
            },
        );
        assert_eq!(merged, both);
        // Nothing: `none`, the search's answer.
        let none = cell_of(
            &p,
            &Parts {
                walking: Some(Err(CellSource::Search)),
                running: Some(Err(CellSource::Search)),
            },
        );
        assert_eq!(
            (none.class, none.found_by),
            (CellClass::None, CellSource::Search)
        );
        assert!(!none.stable && none.y.is_none() && none.running_y.is_none());
    }
}
