//! Serializable summaries that the CLI prints and the page shows: the
//! parameters with their dimensionless groups, and each fixed point with the
//! analysis of its gait.

use super::analysis::{analyse, analyse_running, Analysis, GaitSummary};
use crate::model::maps::fixed_points::{find_running, find_walking};
use crate::model::maps::fixed_points::{FixedPoint, SearchConfig};
use crate::model::maps::gait::{Gait, GaitChoice};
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
    fps.into_iter().map(|fp| report_of(p, cfg, fp)).collect()
}

/// `fp` with its gait's scalars ([`SUMMARY_SAMPLES`]; none where the gait
/// cannot be analysed).
pub fn report_of(p: &Params, cfg: &SolverConfig, fp: FixedPoint) -> FixedPointReport {
    let summary = analyse_fixed_point(p, cfg, &fp, SUMMARY_SAMPLES).map(|a| a.summary);
    FixedPointReport {
        fixed_point: fp,
        summary,
    }
}

/// Samples over the stance with which a fixed point's gait is summarised
/// (peaks, symmetry, speed): one number for the CLI, the scan and the page,
/// so that their peak counts agree.
pub const SUMMARY_SAMPLES: usize = 201;

/// Anything that carries a fixed point.
pub trait HasFixedPoint {
    /// The fixed point.
    fn fixed_point(&self) -> &FixedPoint;
}

impl HasFixedPoint for FixedPoint {
    fn fixed_point(&self) -> &FixedPoint {
        self
    }
}

impl HasFixedPoint for FixedPointReport {
    fn fixed_point(&self) -> &FixedPoint {
        &self.fixed_point
    }
}

/// The one with the smallest max |λ| among `items` (the first of equals).
fn smallest<'a, T: HasFixedPoint>(items: impl IntoIterator<Item = &'a T>) -> Option<&'a T> {
    items.into_iter().reduce(|a, b| {
        if b.fixed_point().max_abs_eigenvalue < a.fixed_point().max_abs_eigenvalue {
            b
        } else {
            a
        }
    })
}

/// The stable fixed point to show: the stable one with the smallest max |λ|
/// (the first of equals), or `None` when none is stable.
pub fn best<T: HasFixedPoint>(items: &[T]) -> Option<&T> {
    smallest(items.iter().filter(|i| i.fixed_point().stable))
}

/// [`best`] among those of `gait`.
pub fn best_of_gait<T: HasFixedPoint>(items: &[T], gait: Gait) -> Option<&T> {
    smallest(
        items
            .iter()
            .filter(|i| i.fixed_point().stable && i.fixed_point().gait == gait),
    )
}

/// The index in `items` of [`best`].
pub fn best_index<T: HasFixedPoint>(items: &[T]) -> Option<usize> {
    let b = best(items)?;
    items.iter().position(|i| std::ptr::eq(i, b))
}

/// The fixed point to describe when none is stable: the one closest to
/// stability (smallest max |λ|). [`best`] where there is a stable one.
pub fn nearest_to_stable<T: HasFixedPoint>(items: &[T]) -> Option<&T> {
    best(items).or_else(|| smallest(items))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::maps::fixed_points::FoundBy;

    fn fp(gait: Gait, lambda: f64) -> FixedPoint {
        FixedPoint {
            gait,
            dx: Some(0.0),
            y: 0.97,
            eigenvalues: Vec::new(),
            eigenvectors: Vec::new(),
            max_abs_eigenvalue: lambda,
            stable: lambda < 1.0,
            residual: 0.0,
            found_by: FoundBy::NewtonFromSeed,
            seeds: Vec::new(),
        }
    }

    #[test]
    fn best_is_the_stable_one_with_the_smallest_modulus() {
        use Gait::*;
        let fps = [
            fp(Walking, 1.3),
            fp(Walking, 0.9),
            fp(Running, 0.5),
            fp(Walking, 0.8),
            fp(Walking, 0.8),
        ];
        assert_eq!(best_index(&fps), Some(2));
        assert_eq!(
            best_of_gait(&fps, Walking).map(|f| f.max_abs_eigenvalue),
            Some(0.8)
        );
        // The first of equals.
        assert!(std::ptr::eq(best_of_gait(&fps, Walking).unwrap(), &fps[3]));
        let unstable = [fp(Walking, 1.3), fp(Walking, 1.1)];
        assert_eq!(best(&unstable), None);
        assert_eq!(
            nearest_to_stable(&unstable).map(|f| f.max_abs_eigenvalue),
            Some(1.1)
        );
        assert_eq!(best::<FixedPoint>(&[]), None);
    }
}
