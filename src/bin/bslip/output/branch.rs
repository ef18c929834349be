//! A branch's points as printed, with the gait's scalars.

use bslip::model::maps::linalg::Complex;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::studies::analysis::GaitSummary;
use bslip::model::studies::continuation::{point_summary, Branch};
use serde::Serialize;

/// A branch point as printed, with the gait's scalars.
#[derive(Serialize)]
pub struct PointJson {
    /// The varied parameter's value.
    pub value: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dx: Option<f64>,
    pub y: f64,
    pub eigenvalues: Vec<Complex>,
    pub max_abs_eigenvalue: f64,
    pub stable: bool,
    pub speed: Option<f64>,
    pub peaks: Option<usize>,
    pub symmetric: Option<bool>,
    /// Period two: the apex after the first step.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub second: Option<[f64; 2]>,
}

/// The points of `branch` with their gait's scalars.
pub fn points(branch: &Branch) -> Vec<PointJson> {
    let solver = SolverConfig::default();
    branch
        .points
        .iter()
        .map(|pt| {
            let s: Option<GaitSummary> = point_summary(branch, pt, &solver);
            PointJson {
                value: pt.value,
                dx: pt.dx,
                y: pt.y,
                eigenvalues: pt.eigenvalues.clone(),
                max_abs_eigenvalue: pt.max_abs_eigenvalue,
                stable: pt.stable,
                speed: s.map(|s| s.speed),
                peaks: s.map(|s| s.peaks),
                symmetric: s.map(|s| s.symmetric),
                second: pt.second,
            }
        })
        .collect()
}
