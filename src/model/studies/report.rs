//! Serializable summaries that the CLI prints and the page shows: the
//! parameters with their dimensionless groups, and each fixed point with the
//! analysis of its gait.

use super::analysis::{analyse, analyse_running, Analysis, GaitSummary};
use crate::model::maps::fixed_points::{FixedPoint, SearchConfig};
use crate::model::maps::gait::{Gait, GaitChoice};
use crate::model::maps::search::{find_running, find_walking};
use crate::model::plant::apex::WalkingApex;
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::Params;
use serde::{Deserialize, Serialize};

/// The parameters as reported.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParamsReport {
    /// α0 (deg).
    pub alpha_deg: f64,
    /// k (N/m).
    pub k: f64,
    /// Es (J).
    pub energy: f64,
    /// m (kg).
    pub mass: f64,
    /// l0 (m).
    pub leg_length: f64,
    /// g (m/s²).
    pub gravity: f64,
    /// k̂ = k l0 / (m g).
    pub k_hat: f64,
    /// Ês = Es / (m g l0).
    pub energy_hat: f64,
}

impl ParamsReport {
    /// The report of `p`.
    pub fn of(p: &Params) -> ParamsReport {
        ParamsReport {
            alpha_deg: p.alpha0_deg(),
            k: p.stiffness(),
            energy: p.energy(),
            mass: p.mass(),
            leg_length: p.leg_length(),
            gravity: p.gravity(),
            k_hat: p.k_hat(),
            energy_hat: p.energy_hat(),
        }
    }
}

/// A fixed point with the scalars of its gait.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FixedPointReport {
    /// The fixed point and its stability.
    #[serde(flatten)]
    pub fixed_point: FixedPoint,
    /// The gait's scalars (absent if the analysis failed).
    #[serde(flatten)]
    pub summary: Option<GaitSummary>,
}

/// Analyses the gait of a fixed point with `samples` points over the stance.
pub fn analyse_fixed_point(
    p: &Params,
    cfg: &SolverConfig,
    fp: &FixedPoint,
    samples: usize,
) -> Option<Analysis> {
    match fp.gait {
        Gait::Walking => analyse(
            p,
            cfg,
            WalkingApex {
                dx: fp.dx.unwrap_or(0.0),
                y: fp.y,
            },
            samples,
        )
        .ok(),
        Gait::Running => analyse_running(p, cfg, fp.y, samples).ok(),
    }
}

/// Every fixed point of the chosen gaits, each with its gait's scalars.
pub fn fixed_point_reports(
    p: &Params,
    cfg: &SolverConfig,
    opts: &SearchConfig,
    gait: GaitChoice,
) -> Vec<FixedPointReport> {
    let mut fps = Vec::new();
    if gait != GaitChoice::Running {
        fps.extend(find_walking(p, cfg, opts).fixed_points);
    }
    if gait != GaitChoice::Walking {
        fps.extend(find_running(p, cfg, opts).fixed_points);
    }
    fps.into_iter()
        .map(|fp| {
            let summary = analyse_fixed_point(p, cfg, &fp, 201).map(|a| a.summary);
            FixedPointReport {
                fixed_point: fp,
                summary,
            }
        })
        .collect()
}

/// The stable fixed point to show: the one with the smallest max |λ|.
pub fn most_stable(reports: &[FixedPointReport]) -> Option<&FixedPointReport> {
    reports
        .iter()
        .filter(|r| r.fixed_point.stable)
        .min_by(|a, b| {
            a.fixed_point
                .max_abs_eigenvalue
                .total_cmp(&b.fixed_point.max_abs_eigenvalue)
        })
}
