//! One branch of fixed points followed as a parameter moves (the
//! continuation), from the most stable fixed point or a given state.

use crate::failure::Failure;
use crate::output::apex::ApexFlags;
use crate::output::numbers::given;
use crate::usage::allowed::TO_ALLOWED;
use crate::usage::lines::param_line_with;
use crate::usage::requests::newton_start;
use bslip::format::Compact;
use bslip::model::maps::fixed_points::{find_running, find_walking};
use bslip::model::maps::fixed_points::{FixedPoint, SearchConfig};
use bslip::model::maps::gait::Gait;
use bslip::model::maps::param::Param;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::Params;
use bslip::model::studies::continuation::{
    Branch, Continuation, ContinuationConfig, Period, Start,
};
use bslip::model::studies::report::nearest_to_stable;

/// The most stable fixed point of `gait` at `p` (the closest to stability
/// where none is stable).
pub fn starting_point(p: &Params, gait: Gait) -> Option<FixedPoint> {
    let (cfg, opts) = (SolverConfig::default(), SearchConfig::default());
    let fps = match gait {
        Gait::Walking => find_walking(p, &cfg, &opts).fixed_points,
        Gait::Running => find_running(p, &cfg, &opts).fixed_points,
    };
    nearest_to_stable(&fps).cloned()
}

/// The branch of `args`: the start checked (`--to`; `--dx`/`--y` as
/// `fixed-points` checks them: an apex of the gait, `--dx` with `--y` for
/// walking), the start state found, the branch followed to its end.
pub fn follow(
    p: &Params,
    gait: Gait,
    vary: Param,
    to: f64,
    (dx, y): (Option<f64>, Option<f64>),
) -> Result<Branch, Failure> {
    if dx.is_some() && y.is_none() {
        return Err(Failure::Usage(
            "missing --y: a start state needs it with --dx".into(),
        ));
    }
    let guess = newton_start(p, gait, dx, y, ApexFlags::PLAIN)?;
    let start = guess
        .walking
        .first()
        .copied()
        .or_else(|| guess.running.first().map(|&y| [0.0, y]));
    let spec = vary.set(p.spec(), to);
    Params::new(spec).map_err(|e| {
        Failure::Usage(param_line_with(&e, &spec, &|n| {
            if n == vary.name() {
                "--to".to_string()
            } else {
                format!("--{}", n.as_str())
            }
        }))
    })?;
    if to == vary.value(p) {
        return Err(Failure::Usage(format!(
            "invalid --to {}: allowed is {TO_ALLOWED} ({} = {} at the start)",
            Compact(to),
            vary.as_str(),
            Compact(vary.value(p))
        )));
    }
    let state = match start {
        Some(s) => s,
        None => {
            let fp = starting_point(p, gait).ok_or_else(|| {
                Failure::Nothing(format!(
                    "no {gait} fixed point at {} to start from",
                    given(p)
                ))
            })?;
            [fp.dx.unwrap_or(0.0), fp.y]
        }
    };
    let start = Start {
        params: *p,
        gait,
        period: Period::One,
        state,
        param: vary,
        to,
    };
    let c = Continuation::new(&start, &ContinuationConfig::default())
        .map_err(|e| Failure::Nothing(format!("cannot continue: {e}")))?;
    Ok(c.run())
}
