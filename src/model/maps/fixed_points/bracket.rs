//! The running bracket search: every sign change of `R(y) − y` over the
//! running map's domain, each solved inside its bracket (appendix d; a 1-D
//! map has no other place for a fixed point to hide).

use super::config::SearchConfig;
use crate::model::maps::failure::StepFailure;
use crate::model::maps::newton::{MapPoint, NewtonConfig, NewtonOutcome};
use crate::model::plant::params::Params;

/// Deepest subdivision of one grid interval of the bracket search.
const BRACKET_DEPTH: usize = 40;

/// The residual `R(y) − y` and its derivative at one height, or the failure.
type Sample = Option<(f64, f64)>;

/// Every sign change of `g(y) = R(y) − y` over the running map's domain
/// (y_TD, Es/(m g)), each with Newton's result from inside it.
///
/// `g` and `g'` are sampled on `opts.bracket_intervals` equal intervals from
/// y_TD + 1e-9 l0; an interval is halved again (to depth `BRACKET_DEPTH`, 40)
/// while one end's step fails and the other's does not (the domain ends
/// inside: a root can sit next to it, as just above y_TD), and while the
/// cubic through both ends' values and slopes comes closer to zero than a
/// quarter of the ends' smaller |g| with the slopes turning (two roots may
/// hide between the ends).
pub fn bracket_running<M>(
    p: &Params,
    opts: &SearchConfig,
    map_d: &M,
    newton_cfg: &NewtonConfig,
) -> Vec<(f64, NewtonOutcome<f64>)>
where
    M: Fn(f64) -> Result<(f64, f64), StepFailure>,
{
    let lo = p.touchdown_height() + 1e-9 * p.leg_length();
    let hi = p.energy() / p.body_weight();
    if hi.is_nan() || hi <= lo || opts.bracket_intervals == 0 {
        return Vec::new();
    }
    let sample = |y: f64| -> Sample { map_d(y).ok().map(|(r, d)| (r - y, d - 1.0)) };
    let n = opts.bracket_intervals;
    // The last point stays below Es/(m g), where vx = 0.
    let ys: Vec<f64> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .map(|y| y.min(hi - 1e-9 * p.leg_length()))
        .collect();
    let gs: Vec<Sample> = ys.iter().map(|&y| sample(y)).collect();
    let mut brackets = Vec::new();
    let mut stack: Vec<(f64, Sample, f64, Sample, usize)> = ys
        .windows(2)
        .zip(gs.windows(2))
        .map(|(y, g)| (y[0], g[0], y[1], g[1], 0))
        .collect();
    while let Some((a, ga, b, gb, depth)) = stack.pop() {
        let split = match (ga, gb) {
            (Some((va, _)), Some((vb, _))) if (va <= 0.0) != (vb <= 0.0) => {
                brackets.push((a, va, b, vb));
                false
            }
            (Some((va, da)), Some((vb, db))) => may_hide_two_roots(a, va, da, b, vb, db),
            (Some(_), None) | (None, Some(_)) => true,
            (None, None) => false,
        };
        if split && depth < BRACKET_DEPTH {
            let m = 0.5 * (a + b);
            let gm = sample(m);
            stack.push((a, ga, m, gm, depth + 1));
            stack.push((m, gm, b, gb, depth + 1));
        }
    }
    brackets.sort_by(|x, y| x.0.total_cmp(&y.0));
    brackets
        .into_iter()
        .map(|(a, va, b, vb)| root_in_bracket(map_d, (a, va), (b, vb), newton_cfg))
        .collect()
}

/// The root of `g(y) = R(y) − y` inside `[a, b]`, where `g(a)` and `g(b)`
/// have opposite signs: Newton steps that stay inside the bracket, else
/// bisection, the bracket shrinking with every evaluation. Returns the last
/// point and how it ended.
fn root_in_bracket<M>(
    map_d: &M,
    (mut a, mut va): (f64, f64),
    (mut b, _): (f64, f64),
    cfg: &NewtonConfig,
) -> (f64, NewtonOutcome<f64>)
where
    M: Fn(f64) -> Result<(f64, f64), StepFailure>,
{
    let mut y = 0.5 * (a + b);
    for _ in 0..4 * cfg.iterations {
        let (r, d) = match map_d(y) {
            Ok(v) => v,
            Err(e) => return (y, NewtonOutcome::StartFailed(e)),
        };
        let g = r - y;
        if g.abs() < cfg.residual_tol || b - a < 1e-3 * cfg.residual_tol {
            let out = NewtonOutcome::Converged {
                s: y,
                residual: g.abs(),
                jacobian: d,
            };
            return (y, out);
        }
        if (g <= 0.0) == (va <= 0.0) {
            a = y;
            va = g;
        } else {
            b = y;
        }
        let newton = f64::newton_step(&d, g).map(|step| y + step);
        y = match newton {
            Some(next) if next > a && next < b => next,
            _ => 0.5 * (a + b),
        };
    }
    (y, NewtonOutcome::Stalled)
}

/// Whether the cubic Hermite interpolant of `g` on `[a, b]` (values and
/// slopes at both ends, same sign of `g`) turns and comes within a quarter
/// of the ends' smaller |g| of zero, or crosses it.
fn may_hide_two_roots(a: f64, va: f64, da: f64, b: f64, vb: f64, db: f64) -> bool {
    let h = b - a;
    // The slope towards zero at one end and away from it at the other.
    let turning = if va > 0.0 {
        da < 0.0 && db > 0.0
    } else {
        da > 0.0 && db < 0.0
    };
    if !turning {
        return false;
    }
    let floor = 0.25 * va.abs().min(vb.abs());
    (1..8).any(|i| {
        let s = i as f64 / 8.0;
        let h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
        let h10 = s * (1.0 - s) * (1.0 - s);
        let h01 = s * s * (3.0 - 2.0 * s);
        let h11 = s * s * (s - 1.0);
        let v = h00 * va + h * h10 * da + h01 * vb + h * h11 * db;
        v.abs() < floor || (v > 0.0) != (va > 0.0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bracket_search_finds_close_root_pairs_and_roots_at_the_domain_edge() {
        // A synthetic map on the running domain of p: R(y) − y is a cubic
        // with two roots 1e-3 apart inside one grid interval and a third
        // 1e-4 below the end of the domain, past which every step fails.
        let p = Params::paper(67.0, 20_000.0, 2000.0).unwrap();
        let lo = p.touchdown_height();
        let hi = p.energy() / p.body_weight();
        let grid = (hi - lo) / 100.0;
        let r1 = lo + 10.37 * grid;
        let r2 = r1 + 1e-3;
        let edge = lo + 30.5 * grid;
        let r3 = edge - 1e-4;
        let map_d = |y: f64| {
            if y > edge {
                return Err(StepFailure::NoApex { limit: 1.0 });
            }
            let g = (y - r1) * (y - r2) * (y - r3);
            let dg = (y - r2) * (y - r3) + (y - r1) * (y - r3) + (y - r1) * (y - r2);
            Ok((y + g, 1.0 + dg))
        };
        let cfg = NewtonConfig {
            iterations: 50,
            residual_tol: 1e-14,
            max_move: 0.1,
        };
        let found = bracket_running(&p, &SearchConfig::default(), &map_d, &cfg);
        let roots: Vec<f64> = found
            .iter()
            .map(|(y, out)| {
                assert!(matches!(out, NewtonOutcome::Converged { .. }), "{out:?}");
                *y
            })
            .collect();
        assert_eq!(roots.len(), 3, "{roots:?}");
        for (got, want) in roots.iter().zip([r1, r2, r3]) {
            assert!((got - want).abs() < 1e-9, "{got} vs {want}");
        }
    }
}
