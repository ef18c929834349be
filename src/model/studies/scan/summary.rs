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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::studies::scan::cell::{CellClass, CellSource};

    fn cell(energy: f64, class: CellClass, stable: bool, speed: Option<f64>) -> Cell {
        Cell {
            alpha_deg: 69.0,
            k: 14_000.0,
            energy,
            class,
            peaks: None,
            symmetric: None,
            stable,
            dx: None,
            y: None,
            max_abs_eigenvalue: None,
            speed,
            vertical_excursion: None,
            found_by: CellSource::Search,
            running_y: None,
        }
    }

    #[test]
    fn the_average_speed_is_of_the_stable_cells_of_each_gait_and_energy() {
        let w = CellClass::Walking {
            peaks: 2,
            symmetric: true,
        };
        let both = CellClass::WalkingAndRunning {
            peaks: 2,
            symmetric: true,
        };
        let cells = [
            cell(820.0, CellClass::Running, true, Some(5.0)),
            cell(800.0, w, true, Some(1.0)),
            cell(800.0, w, true, Some(1.5)),
            cell(800.0, both, true, Some(2.6)), // counts as walking
            cell(800.0, w, false, Some(9.0)),   // unstable: not counted
            cell(800.0, CellClass::None, false, None),
            cell(800.0, CellClass::Running, true, Some(3.0)),
            cell(800.0, CellClass::Running, true, Some(4.0)),
        ];
        let s = speed_summary(&cells);
        let rows: Vec<(f64, &str, usize, f64, f64, f64)> = s
            .iter()
            .map(|s| (s.energy, s.gait_name(), s.cells, s.mean, s.min, s.max))
            .collect();
        // By hand: (1 + 1.5 + 2.6)/3 = 1.7; (3 + 4)/2 = 3.5.
        let want = [
            (800.0, "walking", 3, 1.7, 1.0, 2.6),
            (800.0, "running", 2, 3.5, 3.0, 4.0),
            (820.0, "running", 1, 5.0, 5.0, 5.0),
        ];
        assert_eq!(rows.len(), want.len(), "{rows:?}");
        for (r, w) in rows.iter().zip(want) {
            assert_eq!((r.0, r.1, r.2), (w.0, w.1, w.2), "{rows:?}");
            for (a, b) in [(r.3, w.3), (r.4, w.4), (r.5, w.5)] {
                assert!((a - b).abs() < 1e-12, "{rows:?}");
            }
        }
        assert!(speed_summary(&[]).is_empty());
    }
}
