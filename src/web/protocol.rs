//! Messages between the page and its Web Worker, as JSON strings.

use crate::model::analysis::Analysis;
use crate::model::params::ParamSpec;
use crate::model::report::{FixedPointReport, ParamsReport};
use serde::{Deserialize, Serialize};

/// A request to the worker.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Request {
    /// Every fixed point of both gaits and the analysis of the most stable of each.
    Analyse {
        /// Request number; the reply carries it back.
        id: u32,
        /// The parameters.
        spec: ParamSpec,
    },
}

/// The worker's analysis of one parameter set.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AnalyseResult {
    /// The parameters with k̂ and Ês.
    pub params: ParamsReport,
    /// All fixed points, walking first.
    pub fixed_points: Vec<FixedPointReport>,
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

/// A reply from the worker.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Response {
    /// The worker has loaded and waits for requests.
    Ready,
    /// The worker could not start or crashed (made by the page, never sent).
    WorkerFailed,
    /// The answer to [`Request::Analyse`], or why there is none.
    Analysis {
        /// The request's number.
        id: u32,
        /// The result, or the parameter error's message.
        result: Result<Box<AnalyseResult>, String>,
    },
}
