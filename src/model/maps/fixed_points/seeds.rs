//! The seeds of the search: the paper's apex heights (appendix c).

use crate::model::plant::params::Params;

/// The walking seed heights: `n` evenly from l0 sin α0 to l0 (appendix c).
pub fn walking_seeds(p: &Params, n: usize) -> Vec<f64> {
    let lo = p.touchdown_height();
    let hi = p.leg_length();
    (0..n)
        .map(|j| {
            if n == 1 {
                lo
            } else {
                lo + (hi - lo) * j as f64 / (n - 1) as f64
            }
        })
        .collect()
}

/// The running seeds: `n` heights evenly from y_TD up to (not including)
/// Es/(m g), where the forward speed would vanish.
pub fn running_seeds(p: &Params, n: usize) -> Vec<f64> {
    let lo = p.touchdown_height();
    let hi = p.energy() / p.body_weight();
    if hi <= lo {
        return Vec::new();
    }
    (0..n)
        .map(|j| lo + (hi - lo) * j as f64 / n as f64)
        .collect()
}
