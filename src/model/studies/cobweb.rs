//! The running return map as a graph, y_{i+1} = R(y_i), and the cobweb of
//! its iterates (appendix d: running reduces to this 1-D map; its fixed
//! points are where the graph meets the diagonal, stable where |R'| < 1).

use crate::model::maps::return_map::running_map;
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::Params;
use serde::{Deserialize, Serialize};

/// One point of the graph: the apex height and the next one, or `None`
/// where the step fails.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GraphPoint {
    /// y_i (m).
    pub y: f64,
    /// y_{i+1} = R(y_i) (m), or `None` where the step fails.
    pub next: Option<f64>,
}

/// R sampled at `n` heights evenly over the running map's domain, from
/// just above y_TD to just below Es/(m g) (where vx would vanish). Empty
/// when the domain is empty.
pub fn running_graph(p: &Params, cfg: &SolverConfig, n: usize) -> Vec<GraphPoint> {
    let lo = p.touchdown_height() + 1e-9 * p.leg_length();
    let hi = p.energy() / p.body_weight() - 1e-9 * p.leg_length();
    if hi.is_nan() || hi <= lo || n < 2 {
        return Vec::new();
    }
    (0..n)
        .map(|i| {
            let y = lo + (hi - lo) * i as f64 / (n - 1) as f64;
            GraphPoint {
                y,
                next: running_map(p, cfg, y).ok(),
            }
        })
        .collect()
}

/// The cobweb of the iterates `ys` (y0, y1, …): the staircase (y0, y0),
/// (y0, y1), (y1, y1), (y1, y2), … between the graph and the diagonal.
pub fn cobweb(ys: &[f64]) -> Vec<[f64; 2]> {
    let mut out = Vec::with_capacity(2 * ys.len());
    for (i, &y) in ys.iter().enumerate() {
        out.push([y, y]);
        if let Some(&next) = ys.get(i + 1) {
            out.push([y, next]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::studies::presets;

    #[test]
    fn the_graph_meets_the_diagonal_at_the_running_fixed_point() {
        let p = presets::RUNNING.params();
        let g = running_graph(&p, &SolverConfig::default(), 200);
        assert_eq!(g.len(), 200);
        // A sign change of R(y) − y between neighbours that both step.
        let crossings: Vec<f64> = g
            .windows(2)
            .filter_map(|w| match (w[0].next, w[1].next) {
                (Some(a), Some(b)) if (a - w[0].y) * (b - w[1].y) <= 0.0 => Some(w[0].y),
                _ => None,
            })
            .collect();
        // Each crossing brackets a fixed point the search finds (the
        // stable one and the unstable one), within the graph's spacing, and
        // each of those fixed points lies at a crossing.
        let fps = crate::model::maps::fixed_points::find_running(
            &p,
            &SolverConfig::default(),
            &crate::model::maps::fixed_points::SearchConfig::default(),
        )
        .fixed_points;
        assert!(fps.len() >= 2 && fps.iter().any(|f| f.stable), "{fps:?}");
        let spacing = g[1].y - g[0].y;
        let near = |a: f64, b: f64| (a - b).abs() <= spacing * (1.0 + 1e-9);
        for y in &crossings {
            assert!(
                fps.iter().any(|f| near(f.y, *y) || near(f.y, y + spacing)),
                "crossing at {y}: {fps:?}"
            );
        }
        for f in &fps {
            assert!(
                crossings
                    .iter()
                    .any(|y| near(f.y, *y) || near(f.y, y + spacing)),
                "{} at no crossing: {crossings:?}",
                f.y
            );
        }
        assert!(g.iter().all(|q| q.y > p.touchdown_height()));
    }

    #[test]
    fn the_cobweb_alternates_between_graph_and_diagonal() {
        let c = cobweb(&[1.0, 0.9, 0.95]);
        assert_eq!(
            c,
            vec![
                [1.0, 1.0],
                [1.0, 0.9],
                [0.9, 0.9],
                [0.9, 0.95],
                [0.95, 0.95]
            ]
        );
        assert!(cobweb(&[]).is_empty());
    }
}
