//! Speed summaries per energy and gait (the paper's figure 4a).

use super::cell::Cell;
use crate::model::maps::gait::Gait;
use serde::Serialize;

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
