//! Exact derivatives of the apex return maps (appendix b, d): the
//! variational equations carried along the step, a saltation matrix at each
//! touchdown and takeoff, and the projection onto the apex section.
//!
//! The derivation is in `docs/jacobian.md`. In short, with the extended
//! state z = (x, y, vx, vy, x_fL, x_fR) (the feet are states with zero
//! derivative, set by the touchdown resets) and W = ∂z/∂u for the map's
//! inputs u:
//!
//! - **Start.** Walking u = (Δx, y): z0 = (Δx, y, vx(Δx, y), 0, 0, ·) with
//!   vx from Es (appendix b), so ∂vx/∂Δx = (k/m)(l0 − l)(Δx/l)/vx and
//!   ∂vx/∂y = ((k/m)(l0 − l)(y/l) − g)/vx, l = sqrt(Δx² + y²). Running
//!   u = y: ∂vx/∂y = −g/vx.
//! - **Flow.** W' = A(z) W: the velocity rows copy, and each stance leg with
//!   d = (x − x_f, y), l = |d| adds M (W_x − W_f, W_y) to the acceleration
//!   rows, M = (k/m)[(l0/l − 1) I − (l0/l³) d dᵀ] (appendix a).
//! - **Events.** At a guard g = 0 with reset R, W⁺ = DR W + (f⁺ − DR f⁻)
//!   (∇g·W)/(∇g·f⁻). Touchdown of leg i (g = y − l0 sin α0): R sets
//!   x_fi = x + l0 cos α0, so W_fi⁺ = W_x − vx W_y/vy; the mechanical rows
//!   gain (f⁺ − f⁻)(W_y/vy), which is zero up to rounding because the new
//!   leg lands at its rest length. Takeoff of leg i (g = |d|² − l0²): the
//!   mechanical rows gain (f⁺ − f⁻)(∇g·W)/(∇g·f⁻), again zero up to
//!   rounding. Apex and turn-back marks change nothing.
//! - **Section.** At the final apex (h = vy = 0), W_sec = W − f W_vy/f_vy.
//!   Outputs: Δx' = x − x_f(new stance leg), y'.
//!
//! **Parameters** (α0, k, Es; `docs/parameter-jacobian.md`) are carried
//! as further columns W_p = ∂z/∂p with their own sources: the start's
//! ∂vx/∂k and ∂vx/∂Es, the forcing ∂f/∂k of the flow, and at touchdown
//! the guard's ∂g/∂α0 = −l0 cos α0 and the reset's ∂x_f/∂α0 = −l0 sin α0
//! ([`super::sensitivity`]).
//!
//! The flow's variational equations are integrated with the same
//! Runge–Kutta tableau and the same steps as the trajectory
//! ([`crate::model::plant::integrator::fixed_step`]), so the result is the derivative of
//! the computed map, without a difference step.

use super::failure::StepFailure;
use super::linalg::Mat2;
use super::param::Param;
use super::step::{
    running_step_observed, walking_step_observed, RunningStep, StepObserver, WalkingStep,
};
use crate::model::plant::apex::{running_start, walking_start, WalkingApex};
use crate::model::plant::dynamics::{derivative, Feet, Leg};
use crate::model::plant::events::{Contacts, EventKind};
use crate::model::plant::hybrid::{EventRecord, Piece, SolverConfig};
use crate::model::plant::integrator::fixed_step::rk_step;
use crate::model::plant::integrator::{Method, Vec4};
use crate::model::plant::params::Params;

/// The derivative of the extended state with respect to one input: an
/// apex coordinate, or a parameter (`param`), whose column has sources of
/// its own in the flow and at touchdown.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Column {
    /// ∂(x, y, vx, vy)/∂u.
    pub(super) z: Vec4,
    /// ∂(x_fL, x_fR)/∂u.
    pub(super) feet: [f64; 2],
    /// The parameter this column differentiates by (`None`: a start coordinate).
    pub(super) param: Option<Param>,
}

impl Column {
    /// The column of a start coordinate: ∂z0/∂u = `z`, the foot fixed.
    pub(super) fn start(z: Vec4) -> Column {
        Column {
            z,
            feet: [0.0; 2],
            param: None,
        }
    }
}

/// The variational equations of `C` columns, followed piece by piece and
/// event by event; `M` = 4 + 4 C is the augmented state's length,
/// `[x, y, vx, vy, W_0 (4), …, W_{C−1} (4)]`.
pub(super) struct Tangent<const C: usize, const M: usize> {
    params: Params,
    method: Method,
    pub(super) cols: [Column; C],
    /// The contacts of the last piece (before the next event).
    contacts: Contacts,
}

impl<const C: usize, const M: usize> Tangent<C, M> {
    pub(super) fn new(
        params: Params,
        method: Method,
        contacts: Contacts,
        cols: [Column; C],
    ) -> Tangent<C, M> {
        const { assert!(M == 4 + 4 * C) };
        Tangent {
            params,
            method,
            cols,
            contacts,
        }
    }

    /// The right-hand side of state and variational equations under `feet`
    /// (appendix a for the state; each leg's length is computed once for
    /// both).
    fn rhs(&self, feet: &Feet, y: &[f64; M]) -> [f64; M] {
        let p = &self.params;
        let k_per_m = p.stiffness() / p.mass();
        let l0 = p.leg_length();
        let mut out = [0.0; M];
        out[0] = y[2];
        out[1] = y[3];
        out[3] = -p.gravity();
        // Per stance leg: d = (x − x_f, y), the force factor c = (k/m)(l0/l − 1)
        // and q = (k/m) l0/l³, so that M = c I − q d dᵀ.
        let mut legs = [(0.0, 0.0, 0.0, 0.0); 2];
        for (leg, foot) in legs.iter_mut().zip(feet) {
            if let Some(f) = foot {
                let (dx, dy) = (y[0] - f, y[1]);
                let inv = 1.0 / (dx * dx + dy * dy).sqrt();
                let c = k_per_m * (l0 * inv - 1.0);
                out[2] += c * dx;
                out[3] += c * dy;
                *leg = (dx, dy, c, k_per_m * l0 * inv * inv * inv);
            }
        }
        for (j, col) in self.cols.iter().enumerate() {
            let w = &y[4 + 4 * j..8 + 4 * j];
            let (mut ax, mut ay) = (0.0, 0.0);
            for (i, (leg, foot)) in legs.iter().zip(feet).enumerate() {
                if foot.is_some() {
                    let (dx, dy, c, q) = *leg;
                    let (ux, uy) = (w[0] - col.feet[i], w[1]);
                    let ddu = q * (dx * ux + dy * uy);
                    ax += c * ux - ddu * dx;
                    ay += c * uy - ddu * dy;
                }
            }
            if col.param == Some(Param::Stiffness) {
                // The forcing ∂a/∂k = Σ (1/m)(l0/l − 1) d: each leg's force
                // per unit stiffness.
                for (leg, foot) in legs.iter().zip(feet) {
                    if foot.is_some() {
                        let (dx, dy, c, _) = *leg;
                        ax += c * dx / p.stiffness();
                        ay += c * dy / p.stiffness();
                    }
                }
            }
            out[4 + 4 * j] = w[2];
            out[5 + 4 * j] = w[3];
            out[6 + 4 * j] = ax;
            out[7 + 4 * j] = ay;
        }
        out
    }

    /// The derivative of the 4-state's vector field under `feet`, as the
    /// extended field (the feet do not move).
    fn field(&self, feet: &Feet, s: &Vec4) -> Vec4 {
        derivative(&self.params, feet, s)
    }

    /// W on the apex section through `e` (vy = 0): W − f W_vy / f_vy.
    pub(super) fn on_section(&self, e: &EventRecord) -> [Column; C] {
        let s = e.state.to_array();
        let f = self.field(&e.contacts.feet, &s);
        let mut cols = self.cols;
        for col in &mut cols {
            let r = col.z[3] / f[3];
            for (z, fi) in col.z.iter_mut().zip(f) {
                *z -= fi * r;
            }
        }
        cols
    }
}

impl<const C: usize, const M: usize> StepObserver for Tangent<C, M> {
    fn piece(&mut self, piece: &Piece) {
        // The piece is one integrator step, or its part before an event.
        let span = &piece.span;
        let h = if piece.t_end == span.t1() {
            span.h
        } else {
            piece.t_end - piece.t_start
        };
        self.contacts = piece.contacts;
        if h <= 0.0 {
            return;
        }
        let mut y0 = [0.0; M];
        y0[..4].copy_from_slice(&span.y0);
        for (j, col) in self.cols.iter().enumerate() {
            y0[4 + 4 * j..8 + 4 * j].copy_from_slice(&col.z);
        }
        let feet = piece.contacts.feet;
        let y1 = rk_step(self.method, &|y: &[f64; M]| self.rhs(&feet, y), &y0, h);
        for (j, col) in self.cols.iter_mut().enumerate() {
            col.z.copy_from_slice(&y1[4 + 4 * j..8 + 4 * j]);
        }
    }

    fn event(&mut self, e: &EventRecord) {
        let before = self.contacts;
        let after = e.contacts;
        let s = e.state.to_array();
        let f_minus = self.field(&before.feet, &s);
        let f_plus = self.field(&after.feet, &s);
        let jump = |col: &mut Column, r: f64| {
            for ((z, fp), fm) in col.z.iter_mut().zip(f_plus).zip(f_minus) {
                *z += (fp - fm) * r;
            }
        };
        match e.kind {
            // g = y − l0 sin α0, ∇g·f⁻ = vy; the reset plants
            // x_f = x + l0 cos α0. For α0 the guard moves (∂g/∂α0 =
            // −l0 cos α0) and so does the reset (∂x_f/∂α0 = −l0 sin α0).
            EventKind::Touchdown(leg) => {
                let (a, l0) = (self.params.alpha0(), self.params.leg_length());
                for col in &mut self.cols {
                    let (g_p, reset_p) = match col.param {
                        Some(Param::Alpha0) => (-l0 * a.cos(), -l0 * a.sin()),
                        _ => (0.0, 0.0),
                    };
                    let r = (col.z[1] + g_p) / f_minus[1];
                    col.feet[leg.index()] = col.z[0] + reset_p - f_minus[0] * r;
                    jump(col, r);
                }
            }
            // g = (x − x_f)² + y² − l0²; the foot does not move (∂x_f/∂t = 0).
            EventKind::Takeoff(leg) => {
                let foot = before.foot(leg).unwrap_or(0.0);
                let dx = s[0] - foot;
                let g_dot = 2.0 * (dx * f_minus[0] + s[1] * f_minus[1]);
                for col in &mut self.cols {
                    let g_w = 2.0 * (dx * (col.z[0] - col.feet[leg.index()]) + s[1] * col.z[1]);
                    jump(col, g_w / g_dot);
                    col.feet[leg.index()] = 0.0;
                }
            }
            // Marks and the terminal event: identity reset, the same field.
            EventKind::Apex | EventKind::TurnBack | EventKind::Ground => {}
        }
        self.contacts = after;
    }
}

/// The start columns of a walking apex (Δx, y): ∂z0/∂Δx and ∂z0/∂y.
pub(super) fn walking_columns(p: &Params, apex: WalkingApex, vx: f64) -> [Column; 2] {
    let l = apex.dx.hypot(apex.y);
    let k_per_m = p.stiffness() / p.mass();
    let spring = k_per_m * (p.leg_length() - l);
    let dvx_ddx = spring * apex.dx / l / vx;
    let dvx_dy = (spring * apex.y / l - p.gravity()) / vx;
    [
        Column::start([1.0, 0.0, dvx_ddx, 0.0]),
        Column::start([0.0, 1.0, dvx_dy, 0.0]),
    ]
}

/// The walking step from `apex` with the tangent `cols` carried along:
/// the step and the columns on the final apex section.
pub(super) fn walking_tangent<const C: usize, const M: usize>(
    p: &Params,
    cfg: &SolverConfig,
    apex: WalkingApex,
    cols: [Column; C],
) -> Result<(WalkingStep, [Column; C]), StepFailure> {
    let mut tangent: Tangent<C, M> =
        Tangent::new(*p, cfg.method, Contacts::single(Leg::Left, 0.0), cols);
    let step = walking_step_observed(p, cfg, apex, &mut tangent)?;
    let sec = tangent.on_section(&step.apex_event);
    Ok((step, sec))
}

/// The running step from a flight apex at `y` with the tangent `cols`.
pub(super) fn running_tangent<const C: usize, const M: usize>(
    p: &Params,
    cfg: &SolverConfig,
    y: f64,
    cols: [Column; C],
) -> Result<(RunningStep, [Column; C]), StepFailure> {
    let mut tangent: Tangent<C, M> =
        Tangent::new(*p, cfg.method, Contacts::flight(Leg::Right), cols);
    let step = running_step_observed(p, cfg, y, &mut tangent)?;
    let sec = tangent.on_section(&step.apex_event);
    Ok((step, sec))
}

/// The walking outputs (Δx', y') of a column on the final apex section
/// (the new stance leg is the right one).
pub(super) fn walking_output(col: &Column) -> [f64; 2] {
    [col.z[0] - col.feet[Leg::Right.index()], col.z[1]]
}

/// One walking step from `apex` with the exact Jacobian of the walking
/// return map `R: (Δx, y) → (Δx, y)` there (rows Δx', y'; columns Δx, y).
pub fn walking_step_jacobian(
    p: &Params,
    cfg: &SolverConfig,
    apex: WalkingApex,
) -> Result<(WalkingStep, Mat2), StepFailure> {
    let start = walking_start(p, apex).map_err(StepFailure::InvalidApex)?;
    let cols = walking_columns(p, apex, start.vel.x);
    let (step, sec) = walking_tangent::<2, 12>(p, cfg, apex, cols)?;
    let mut jac = [[0.0; 2]; 2];
    for (c, col) in sec.iter().enumerate() {
        let [dx, y] = walking_output(col);
        jac[0][c] = dx;
        jac[1][c] = y;
    }
    Ok((step, jac))
}

/// One running step from a flight apex at height `y` with the exact
/// derivative dR/dy of the running return map there.
pub fn running_step_derivative(
    p: &Params,
    cfg: &SolverConfig,
    y: f64,
) -> Result<(RunningStep, f64), StepFailure> {
    let cols = [running_column(p, y)?, Column::default()];
    let (step, sec) = running_tangent::<2, 12>(p, cfg, y, cols)?;
    Ok((step, sec[0].z[1]))
}

/// The start column ∂z0/∂y of a running apex at `y` (vx = sqrt(2 Es/m − 2 g y)).
pub(super) fn running_column(p: &Params, y: f64) -> Result<Column, StepFailure> {
    let start = running_start(p, y).map_err(StepFailure::InvalidApex)?;
    Ok(Column::start([0.0, 1.0, -p.gravity() / start.vel.x, 0.0]))
}
