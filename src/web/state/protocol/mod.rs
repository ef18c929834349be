//! The page ↔ worker protocol: the messages between the page and its Web
//! Workers ([`Request`], [`Response`]), as flat lists of numbers
//! ([`pack`]; a `Float64Array` on the way).
//!
//! Each message starts with its tag: a request 1 (analyse), 3 (basin
//! cells), 4 (branch) or 5 (the curve map's work); a response 11 (ready),
//! 12 (worker failed), 13 (working), 14 (analysis), 15 (basin), 17
//! (branch) or 18 (the curve map's answer); then its
//! fields in order (`branch.rs` packs the branch's, `map.rs` the curve
//! map's). The basin's job and answer are lists of numbers of their own
//! inside ([`basin`]).

pub mod basin;
mod branch;
mod map;
pub mod pack;

pub use branch::{BranchData, BranchJob};

use bslip::model::maps::fixed_points::FixedPoint;
use bslip::model::maps::gait::Gait;
use bslip::model::plant::params::ParamSpec;
use bslip::model::studies::analysis::{Analysis, GaitSummary};
use bslip::model::studies::report::{FixedPointReport, HasFixedPoint, ParamsReport};
use bslip::model::studies::scan::{Guess, ScanGrid};
use bslip::schedule::curves::{MapAnswer, MapWork};
use pack::{Pack, Reader};

/// A fixed point with its gait's scalars (the CLI's `FixedPointReport`, unflattened).
#[derive(Clone, Debug, PartialEq)]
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

/// A request to the worker.
#[derive(Clone, Debug, PartialEq)]
pub enum Request {
    /// Every fixed point of both gaits and the analysis of the most stable
    /// of each; where the search finds no stable gait, Newton from `starts`
    /// (`model::studies::scan::fixed_points_at`).
    Analyse {
        /// Request number; the reply carries it back.
        id: u32,
        /// The parameters.
        spec: ParamSpec,
        /// Newton starts: the stable gaits of the parameters before.
        starts: Guess,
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
    /// ([`basin::BasinJob`]).
    Basin {
        /// The hand-out's number; the reply carries it back.
        id: u32,
        /// The parameters.
        spec: ParamSpec,
        /// The grid, N, the radius, the graph's points and the cells
        /// ([`basin::BasinJob::pack`]).
        job: Vec<f64>,
    },
    /// Work of the map from curves (`bslip::schedule::MapRequest`).
    Map {
        /// The hand-out's number; the reply carries it back.
        id: u32,
        /// The fine grid (it fixes the boundaries' setting).
        grid: ScanGrid,
        /// What to compute.
        work: MapWork,
    },
}

/// The worker's analysis of one parameter set.
#[derive(Clone, Debug, PartialEq)]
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
#[derive(Clone, Debug, PartialEq)]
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
    /// The answer to [`Request::Map`].
    Map {
        /// The request's number.
        id: u32,
        /// One result per item of the work.
        answer: MapAnswer,
        /// Time the worker spent (ms).
        elapsed_ms: f64,
    },
}

/// Which request a reply answers, unique among the requests one worker
/// holds: the map's and the basin's schedulers number their hand-outs
/// independently, so the same id may be both a map's and a basin's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Asked {
    /// The kind: 0 analysis, 2 basin cells, 3 a branch, 4 the
    /// curve map's work.
    pub kind: u8,
    /// The request's id.
    pub id: u32,
}

impl Asked {
    /// What the worker answers to `req`.
    pub fn of(req: &Request) -> Asked {
        match req {
            Request::Analyse { id, .. } => Asked { kind: 0, id: *id },
            Request::Basin { id, .. } => Asked { kind: 2, id: *id },
            Request::Branch { id, .. } => Asked { kind: 3, id: *id },
            Request::Map { id, .. } => Asked { kind: 4, id: *id },
        }
    }

    /// The request `r` answers (None for `Ready`, a heartbeat, a failure).
    pub fn answered_by(r: &Response) -> Option<Asked> {
        match r {
            Response::Analysis { id, .. } => Some(Asked { kind: 0, id: *id }),
            Response::Basin { id, .. } => Some(Asked { kind: 2, id: *id }),
            Response::Branch { id, .. } => Some(Asked { kind: 3, id: *id }),
            Response::Map { id, .. } => Some(Asked { kind: 4, id: *id }),
            Response::Ready | Response::Working { .. } | Response::WorkerFailed { .. } => None,
        }
    }

    /// As one number (for the deadlines, `bslip::schedule::Watch`).
    pub fn token(self) -> u64 {
        (self.kind as u64) << 32 | self.id as u64
    }
}

/// A message's tag (its first number).
fn tag(r: &mut Reader) -> Option<usize> {
    r.whole(255.0)
}

impl Pack for FixedPointData {
    fn pack(&self, out: &mut Vec<f64>) {
        self.fixed_point.pack(out);
        self.summary.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(FixedPointData {
            fixed_point: Pack::unpack(r)?,
            summary: Pack::unpack(r)?,
        })
    }
}

impl Pack for AnalyseResult {
    fn pack(&self, out: &mut Vec<f64>) {
        self.params.pack(out);
        self.fixed_points.pack(out);
        self.walking.pack(out);
        self.running.pack(out);
        self.walking_analysis.pack(out);
        self.running_analysis.pack(out);
        self.elapsed_ms.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(AnalyseResult {
            params: Pack::unpack(r)?,
            fixed_points: Pack::unpack(r)?,
            walking: Pack::unpack(r)?,
            running: Pack::unpack(r)?,
            walking_analysis: Pack::unpack(r)?,
            running_analysis: Pack::unpack(r)?,
            elapsed_ms: Pack::unpack(r)?,
        })
    }
}

impl Pack for Request {
    fn pack(&self, out: &mut Vec<f64>) {
        match self {
            Request::Analyse { id, spec, starts } => {
                out.extend_from_slice(&[1.0, *id as f64]);
                spec.pack(out);
                starts.pack(out);
            }
            Request::Basin { id, spec, job } => {
                out.extend_from_slice(&[3.0, *id as f64]);
                spec.pack(out);
                job.pack(out);
            }
            Request::Branch { id, job } => {
                out.extend_from_slice(&[4.0, *id as f64]);
                job.pack(out);
            }
            Request::Map { id, grid, work } => {
                out.extend_from_slice(&[5.0, *id as f64]);
                grid.pack(out);
                work.pack(out);
            }
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        let kind = tag(r)?;
        let id = u32::unpack(r)?;
        match kind {
            1 => Some(Request::Analyse {
                id,
                spec: Pack::unpack(r)?,
                starts: Pack::unpack(r)?,
            }),
            3 => Some(Request::Basin {
                id,
                spec: Pack::unpack(r)?,
                job: Pack::unpack(r)?,
            }),
            4 => Some(Request::Branch {
                id,
                job: Pack::unpack(r)?,
            }),
            5 => Some(Request::Map {
                id,
                grid: Pack::unpack(r)?,
                work: Pack::unpack(r)?,
            }),
            _ => None,
        }
    }
}

impl Pack for Response {
    fn pack(&self, out: &mut Vec<f64>) {
        match self {
            Response::Ready => out.push(11.0),
            Response::WorkerFailed { reason } => {
                out.push(12.0);
                reason.pack(out);
            }
            Response::Working { id } => out.extend_from_slice(&[13.0, *id as f64]),
            Response::Analysis { id, result } => {
                out.extend_from_slice(&[14.0, *id as f64]);
                result.pack(out);
            }
            Response::Basin { id, result } => {
                out.extend_from_slice(&[15.0, *id as f64]);
                result.pack(out);
            }
            Response::Branch { id, result } => {
                out.extend_from_slice(&[17.0, *id as f64]);
                result.pack(out);
            }
            Response::Map {
                id,
                answer,
                elapsed_ms,
            } => {
                out.extend_from_slice(&[18.0, *id as f64]);
                answer.pack(out);
                elapsed_ms.pack(out);
            }
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        match tag(r)? {
            11 => Some(Response::Ready),
            12 => Some(Response::WorkerFailed {
                reason: Pack::unpack(r)?,
            }),
            13 => Some(Response::Working {
                id: Pack::unpack(r)?,
            }),
            14 => Some(Response::Analysis {
                id: Pack::unpack(r)?,
                result: Pack::unpack(r)?,
            }),
            15 => Some(Response::Basin {
                id: Pack::unpack(r)?,
                result: Pack::unpack(r)?,
            }),
            17 => Some(Response::Branch {
                id: Pack::unpack(r)?,
                result: Pack::unpack(r)?,
            }),
            18 => Some(Response::Map {
                id: Pack::unpack(r)?,
                answer: Pack::unpack(r)?,
                elapsed_ms: Pack::unpack(r)?,
            }),
            _ => None,
        }
    }
}

/// A message as it travels: numbers.
pub fn encode<T: Pack>(msg: &T) -> Vec<f64> {
    pack::write(msg)
}

/// The page's reading of a worker's message; None for anything else.
pub fn decode_response(words: &[f64]) -> Option<Response> {
    pack::read(words)
}

/// The worker's reading of a page's message; None for anything else.
pub fn decode_request(words: &[f64]) -> Option<Request> {
    pack::read(words)
}
