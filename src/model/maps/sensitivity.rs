//! Exact parameter derivatives ∂R/∂p of the apex return maps (walking
//! R(Δx, y), running R(y)) for p ∈ {α0, k, Es}, beside the state Jacobian,
//! from the same variational equations ([`super::variational`];
//! `docs/parameter-jacobian.md` has the derivation).
//!
//! A parameter is one more column W_p = ∂z/∂p of the tangent, with its own
//! sources:
//!
//! - **Start** (appendix b, d): vx² = 2 Es/m − (k/m)(l0 − l)² − 2 g y at a
//!   walking apex, so ∂vx/∂Es = 1/(m vx) and ∂vx/∂k = −(l0 − l)²/(2 m vx);
//!   at a running apex (flight) ∂vx/∂Es = 1/(m vx) and ∂vx/∂k = 0. α0 does
//!   not enter the start.
//! - **Flow** (appendix a): W_p' = A W_p + ∂f/∂p, where only k enters the
//!   field: ∂a/∂k = Σ_stance (1/m)(l0/l − 1) d.
//! - **Touchdown** (paper §2: y_TD = l0 sin α0, foot at x_TD + l0 cos α0):
//!   the guard g = y − l0 sin α0 moves with α0, so the event time shifts by
//!   δt = −(∂g/∂α0 + ∇g·W)/(∇g·f) with ∂g/∂α0 = −l0 cos α0, and the reset
//!   places the foot with ∂x_f/∂α0 = −l0 sin α0.
//! - **Output**: Δx' = x − x_f of the new stance leg, y', on the apex
//!   section, as for the state columns.
//!
//! Derivatives are per unit of [`Param`]: per degree of α0, per N/m of k,
//! per J of Es.

use super::failure::StepFailure;
use super::linalg::Mat2;
use super::param::Param;
use super::step::{RunningStep, WalkingStep};
use super::variational::{
    running_column, running_tangent, walking_columns, walking_output, walking_tangent, Column,
};
use crate::model::plant::apex::{running_start, walking_start, WalkingApex};
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::Params;

/// Parameters carried in one pass of the variational equations (more are
/// computed in further passes).
pub const PARAMS_PER_PASS: usize = 2;

/// The walking map at an apex state with its exact derivatives.
#[derive(Clone, Debug, PartialEq)]
pub struct WalkingSensitivity {
    /// The step from the apex.
    pub step: WalkingStep,
    /// R(s) = (Δx', y').
    pub value: [f64; 2],
    /// ∂R/∂s (rows Δx', y'; columns Δx, y).
    pub jacobian: Mat2,
    /// ∂R/∂p = (∂Δx'/∂p, ∂y'/∂p) for each parameter asked for, in order,
    /// per unit of the parameter.
    pub dp: Vec<[f64; 2]>,
}

/// The running map at an apex height with its exact derivatives.
#[derive(Clone, Debug, PartialEq)]
pub struct RunningSensitivity {
    /// The step from the apex.
    pub step: RunningStep,
    /// R(y).
    pub value: f64,
    /// dR/dy.
    pub derivative: f64,
    /// ∂R/∂p for each parameter asked for, in order, per unit of the parameter.
    pub dp: Vec<f64>,
}

/// The factor from a derivative per the parameter's internal unit (α0 in
/// radians) to one per its unit of [`Param`] (α0 in degrees).
fn per_unit(param: Param) -> f64 {
    match param {
        Param::Alpha0 => std::f64::consts::PI / 180.0,
        Param::Stiffness | Param::Energy => 1.0,
    }
}

/// The start column of `param` at a walking apex with leg length `l` and
/// forward speed `vx`: only vx depends on it.
fn walking_param_column(p: &Params, l: f64, vx: f64, param: Param) -> Column {
    let dvx = match param {
        Param::Alpha0 => 0.0,
        Param::Stiffness => -(p.leg_length() - l).powi(2) / (2.0 * p.mass() * vx),
        Param::Energy => 1.0 / (p.mass() * vx),
    };
    Column {
        param: Some(param),
        ..Column::start([0.0, 0.0, dvx, 0.0])
    }
}

/// The start column of `param` at a running apex (flight) with forward speed `vx`.
fn running_param_column(p: &Params, vx: f64, param: Param) -> Column {
    let dvx = match param {
        Param::Alpha0 | Param::Stiffness => 0.0,
        Param::Energy => 1.0 / (p.mass() * vx),
    };
    Column {
        param: Some(param),
        ..Column::start([0.0, 0.0, dvx, 0.0])
    }
}

/// The walking map at `s` = (Δx, y) with its Jacobian and its derivatives
/// by each of `params`.
pub fn walking_sensitivity(
    p: &Params,
    cfg: &SolverConfig,
    s: [f64; 2],
    params: &[Param],
) -> Result<WalkingSensitivity, StepFailure> {
    let apex = WalkingApex { dx: s[0], y: s[1] };
    let start = walking_start(p, apex).map_err(StepFailure::InvalidApex)?;
    let (vx, l) = (start.vel.x, apex.dx.hypot(apex.y));
    let [cx, cy] = walking_columns(p, apex, vx);
    let col = |param: Param| walking_param_column(p, l, vx, param);
    let mut first = params.chunks(PARAMS_PER_PASS);
    // The state columns and up to two parameters in one pass.
    let (step, sec): (WalkingStep, Vec<Column>) = match first.next() {
        None => {
            let (st, sec) = walking_tangent::<2, 12>(p, cfg, apex, [cx, cy])?;
            (st, sec.to_vec())
        }
        Some([a]) => {
            let (st, sec) = walking_tangent::<3, 16>(p, cfg, apex, [cx, cy, col(*a)])?;
            (st, sec.to_vec())
        }
        Some([a, b, ..]) => {
            let (st, sec) = walking_tangent::<4, 20>(p, cfg, apex, [cx, cy, col(*a), col(*b)])?;
            (st, sec.to_vec())
        }
        Some([]) => unreachable!("chunks are never empty"),
    };
    let mut outputs: Vec<[f64; 2]> = sec.iter().map(walking_output).collect();
    // Further parameters, two at a time, beside the state columns' pass.
    for chunk in first {
        let more = match chunk {
            [a] => walking_tangent::<1, 8>(p, cfg, apex, [col(*a)])?.1.to_vec(),
            [a, b, ..] => walking_tangent::<2, 12>(p, cfg, apex, [col(*a), col(*b)])?
                .1
                .to_vec(),
            [] => Vec::new(),
        };
        outputs.extend(more.iter().map(walking_output));
    }
    let jacobian = [
        [outputs[0][0], outputs[1][0]],
        [outputs[0][1], outputs[1][1]],
    ];
    let dp = params
        .iter()
        .zip(&outputs[2..])
        .map(|(param, o)| o.map(|v| v * per_unit(*param)))
        .collect();
    Ok(WalkingSensitivity {
        value: [step.apex.dx, step.apex.y],
        step,
        jacobian,
        dp,
    })
}

/// The running map at the flight apex height `y` with its derivative and
/// its derivatives by each of `params`.
pub fn running_sensitivity(
    p: &Params,
    cfg: &SolverConfig,
    y: f64,
    params: &[Param],
) -> Result<RunningSensitivity, StepFailure> {
    let vx = running_start(p, y).map_err(StepFailure::InvalidApex)?.vel.x;
    let cy = running_column(p, y)?;
    let col = |param: Param| running_param_column(p, vx, param);
    // The height column with the first parameter in one pass, then the
    // others two at a time (an unused column stays zero).
    let (head, tail) = params.split_at(params.len().min(1));
    let second = head.first().map_or(Column::default(), |a| col(*a));
    let (step, sec) = running_tangent::<2, 12>(p, cfg, y, [cy, second])?;
    let mut outputs: Vec<f64> = sec[..1 + head.len()].iter().map(|c| c.z[1]).collect();
    for chunk in tail.chunks(PARAMS_PER_PASS) {
        let pair = [
            col(chunk[0]),
            chunk.get(1).map_or(Column::default(), |b| col(*b)),
        ];
        let (_, sec) = running_tangent::<2, 12>(p, cfg, y, pair)?;
        outputs.extend(sec[..chunk.len()].iter().map(|c| c.z[1]));
    }
    let dp = params
        .iter()
        .zip(&outputs[1..])
        .map(|(param, v)| v * per_unit(*param))
        .collect();
    Ok(RunningSensitivity {
        value: step.y,
        derivative: outputs[0],
        step,
        dp,
    })
}
