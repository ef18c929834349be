//! The page ↔ worker protocol: the messages between the page and its Web
//! Workers, as JSON strings ([`Request`], [`Response`]).
//!
//! The messages avoid serde's internally tagged enums and `flatten` (the
//! CLI's JSON uses them): those need buffered deserialization, which costs
//! tens of kilobytes of wasm. Cells travel as [`CellData`], the basin's
//! jobs and answers as flat lists of numbers ([`basin`]).

pub mod basin;

use bslip::model::maps::fixed_points::FixedPoint;
use bslip::model::maps::gait::{Gait, GaitChoice};
use bslip::model::maps::param::Param;
use bslip::model::plant::params::ParamSpec;
use bslip::model::studies::analysis::{Analysis, GaitSummary};
use bslip::model::studies::continuation::Change;
use bslip::model::studies::report::{FixedPointReport, HasFixedPoint, ParamsReport};
use bslip::model::studies::scan::{Cell, CellClass, CellSource, Guess, ScanGrid};
use serde::{Deserialize, Serialize};

/// A fixed point with its gait's scalars (the CLI's `FixedPointReport`, unflattened).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FixedPointData {
    /// The fixed point and its stability.
    pub fixed_point: FixedPoint,
    /// The gait's scalars.
    pub summary: Option<GaitSummary>,
}

/// (By reference: the readouts choose among the fixed points of one gait
/// without copying them.)
impl HasFixedPoint for &FixedPointData {
    fn fixed_point(&self) -> &FixedPoint {
        &self.fixed_point
    }
}

impl From<FixedPointReport> for FixedPointData {
    fn from(r: FixedPointReport) -> Self {
        FixedPointData {
            fixed_point: r.fixed_point,
            summary: r.summary,
        }
    }
}

/// A map cell as it travels: the class as a code and the numbers the page uses.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CellData {
    /// α0 (deg), k (N/m), Es (J).
    pub at: [f64; 3],
    /// 0 none, 1 walking, 2 running, 3 walking and running.
    pub class: u8,
    /// Peaks of the vertical GRF.
    pub peaks: u8,
    /// Symmetric gait.
    pub symmetric: bool,
    /// Δx*, y*, max |λ|, speed, running y*.
    pub values: [Option<f64>; 5],
}

impl From<&Cell> for CellData {
    fn from(c: &Cell) -> Self {
        let (class, peaks, symmetric) = match c.class {
            CellClass::None => (0, 0, false),
            CellClass::Walking { peaks, symmetric } => (1, peaks.min(255) as u8, symmetric),
            CellClass::Running => (2, 1, true),
            CellClass::WalkingAndRunning { peaks, symmetric } => {
                (3, peaks.min(255) as u8, symmetric)
            }
        };
        CellData {
            at: [c.alpha_deg, c.k, c.energy],
            class,
            peaks,
            symmetric,
            values: [c.dx, c.y, c.max_abs_eigenvalue, c.speed, c.running_y],
        }
    }
}

impl From<&CellData> for Cell {
    fn from(d: &CellData) -> Self {
        let peaks = d.peaks as usize;
        let symmetric = d.symmetric;
        let class = match d.class {
            1 => CellClass::Walking { peaks, symmetric },
            2 => CellClass::Running,
            3 => CellClass::WalkingAndRunning { peaks, symmetric },
            _ => CellClass::None,
        };
        let some = d.class != 0;
        Cell {
            alpha_deg: d.at[0],
            k: d.at[1],
            energy: d.at[2],
            class,
            peaks: some.then_some(peaks),
            symmetric: some.then_some(symmetric),
            stable: some,
            dx: d.values[0],
            y: d.values[1],
            max_abs_eigenvalue: d.values[2],
            speed: d.values[3],
            vertical_excursion: None,
            found_by: CellSource::Continuation,
            running_y: d.values[4],
        }
    }
}

/// A request to the worker.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Request {
    /// Every fixed point of both gaits and the analysis of the most stable of each.
    Analyse {
        /// Request number; the reply carries it back.
        id: u32,
        /// The parameters.
        spec: ParamSpec,
    },
    /// Some cells of a map slice (`schedule::CellsRequest`).
    ScanCells {
        /// The hand-out's number (`schedule::Ticket::id`); the reply carries it back.
        id: u32,
        /// The grid (one Es).
        grid: ScanGrid,
        /// The cells: k index · α0 count + α0 index.
        cells: Vec<usize>,
        /// Fixed points of neighbouring cells to continue from, per cell.
        hints: Vec<Guess>,
        /// Gaits to classify.
        gait: GaitChoice,
    },
    /// The branch of fixed points through the current parameters
    /// (`model::studies::continuation`).
    Branch {
        /// Request number; the reply carries it back.
        id: u32,
        /// What to follow.
        job: BranchJob,
    },
    /// The basin outcomes of some cells (`model::studies::basin::outcome`),
    /// and for running the graph of the map: the job packed as numbers
    /// (`super::returnmap::wire`; serde for its own types would cost the
    /// page tens of kilobytes of wasm).
    Basin {
        /// The hand-out's number; the reply carries it back.
        id: u32,
        /// The parameters.
        spec: ParamSpec,
        /// The grid, N, the radius, the graph's points and the cells
        /// ([`basin::BasinJob::pack`]).
        job: Vec<f64>,
    },
}

/// What the branches panel asks: the branch of fixed points of `gait`
/// through `spec` as `vary` moves over `range`, from the fixed point at
/// `state` (or, without one, the most stable the search finds).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BranchJob {
    /// The parameters (the start).
    pub spec: ParamSpec,
    /// The gait.
    pub gait: Gait,
    /// The parameter varied.
    pub vary: Param,
    /// Its range: the branch is followed both ways to these ends (or to
    /// where it ends).
    pub range: [f64; 2],
    /// The fixed point to start from ([Δx, y]; running [0, y]).
    pub state: Option<[f64; 2]>,
}

/// A branch as the page draws it: its points in order of the varied
/// parameter along the branch, and its changes, typed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BranchData {
    /// The parameter varied.
    pub vary: Param,
    /// Each point: the parameter's value, Δx* (NaN for running), y*,
    /// |λ|max, 1 if stable else 0.
    pub points: Vec<[f64; 5]>,
    /// The changes located along it, in the order met.
    pub changes: Vec<Change>,
    /// Time the worker spent (ms).
    pub elapsed_ms: f64,
}

/// The worker's analysis of one parameter set.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AnalyseResult {
    /// The parameters with k̂ and Ês.
    pub params: ParamsReport,
    /// All fixed points, walking first.
    pub fixed_points: Vec<FixedPointData>,
    /// Index into `fixed_points` of the most stable stable walking point.
    pub walking: Option<usize>,
    /// Index into `fixed_points` of the most stable stable running point.
    pub running: Option<usize>,
    /// Stance analysis of `walking`.
    pub walking_analysis: Option<Analysis>,
    /// Stance analysis of `running`.
    pub running_analysis: Option<Analysis>,
    /// Time the worker spent (ms).
    pub elapsed_ms: f64,
}

impl AnalyseResult {
    /// Index into `fixed_points` of the most stable stable point of `gait`.
    pub fn stable_index(&self, gait: Gait) -> Option<usize> {
        match gait {
            Gait::Walking => self.walking,
            Gait::Running => self.running,
        }
    }

    /// The stance analysis of the most stable stable point of `gait`.
    pub fn analysis(&self, gait: Gait) -> Option<&Analysis> {
        match gait {
            Gait::Walking => self.walking_analysis.as_ref(),
            Gait::Running => self.running_analysis.as_ref(),
        }
    }
}

/// A reply from the worker.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Response {
    /// The worker has loaded and waits for requests.
    Ready,
    /// The worker could not start or crashed (made by the page from the
    /// worker's `error` event, never sent).
    WorkerFailed {
        /// What the browser said.
        reason: String,
    },
    /// A heartbeat: the worker is computing request `id` (sent at most
    /// every `worker::HEARTBEAT_MS` while it computes a batch of cells).
    Working {
        /// The request's number.
        id: u32,
    },
    /// The answer to [`Request::Analyse`], or why there is none.
    Analysis {
        /// The request's number.
        id: u32,
        /// The result, or the parameter error's message.
        result: Result<Box<AnalyseResult>, String>,
    },
    /// The answer to [`Request::Branch`], or why there is none.
    Branch {
        /// The request's number.
        id: u32,
        /// The branch, or why it cannot be followed.
        result: Result<Box<BranchData>, String>,
    },
    /// The answer to [`Request::Basin`] ([`basin::BasinData::pack`]), or
    /// why there is none.
    Basin {
        /// The request's number.
        id: u32,
        /// The outcomes packed as numbers, or the parameter error's message.
        result: Result<Vec<f64>, String>,
    },
    /// The answer to [`Request::ScanCells`].
    ScanCells {
        /// The request's number.
        id: u32,
        /// The cells computed (those of the request inside the grid).
        cells: Vec<usize>,
        /// Their results, in the same order.
        results: Vec<CellData>,
        /// Time the worker spent (ms).
        elapsed_ms: f64,
    },
}

/// Which request a reply answers, unique among the requests one worker
/// holds: the map's and the basin's schedulers number their hand-outs
/// independently, so the same id may be both a map's and a basin's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Asked {
    /// The kind: 0 analysis, 1 map cells, 2 basin cells, 3 a branch.
    pub kind: u8,
    /// The request's id.
    pub id: u32,
}

impl Asked {
    /// What the worker answers to `req`.
    pub fn of(req: &Request) -> Asked {
        match req {
            Request::Analyse { id, .. } => Asked { kind: 0, id: *id },
            Request::ScanCells { id, .. } => Asked { kind: 1, id: *id },
            Request::Basin { id, .. } => Asked { kind: 2, id: *id },
            Request::Branch { id, .. } => Asked { kind: 3, id: *id },
        }
    }

    /// The request `r` answers (None for `Ready`, a heartbeat, a failure).
    pub fn answered_by(r: &Response) -> Option<Asked> {
        match r {
            Response::Analysis { id, .. } => Some(Asked { kind: 0, id: *id }),
            Response::ScanCells { id, .. } => Some(Asked { kind: 1, id: *id }),
            Response::Basin { id, .. } => Some(Asked { kind: 2, id: *id }),
            Response::Branch { id, .. } => Some(Asked { kind: 3, id: *id }),
            Response::Ready | Response::Working { .. } | Response::WorkerFailed { .. } => None,
        }
    }

    /// As one number (for the deadlines, `bslip::schedule::Watch`).
    pub fn token(self) -> u64 {
        (self.kind as u64) << 32 | self.id as u64
    }
}

/// A message as it travels: JSON text.
pub fn encode<T: Serialize>(msg: &T) -> String {
    // Plain data (no maps with non-string keys): serializing cannot fail.
    serde_json::to_string(msg).unwrap_or_default()
}

/// The page's reading of a worker's message; None for anything else.
pub fn decode_response(text: &str) -> Option<Response> {
    serde_json::from_str(text).ok()
}

/// The worker's reading of a page's message; None for anything else.
pub fn decode_request(text: &str) -> Option<Request> {
    serde_json::from_str(text).ok()
}
