//! Analysis of a walking fixed point: the stance-phase pattern of the paper's
//! figure 3 and the gait's scalars.
//!
//! The stance analysed is that of the right leg: from its touchdown in step
//! i to its takeoff in step i+1, starting from the fixed point's apex in left
//! single support. Time is in % of that stance.

use crate::model::maps::step::STEP_TIME_LIMIT;
use crate::model::plant::apex::{running_start, walking_start, ApexError, WalkingApex};
use crate::model::plant::dynamics::{leg_force, leg_length, Leg, State};
use crate::model::plant::events::{Contacts, EventKind};
use crate::model::plant::hybrid::{SimError, SolverConfig};
use crate::model::plant::params::Params;
use crate::model::plant::trajectory::Trajectory;
use glam::DVec2;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Samples over one stance, at `samples` evenly spaced instants.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StancePattern {
    /// Time in % of stance (0 = touchdown, 100 = takeoff).
    pub percent: Vec<f64>,
    /// Time since touchdown (s).
    pub time: Vec<f64>,
    /// Horizontal ground reaction force of the leg, in body weights.
    pub fx: Vec<f64>,
    /// Vertical ground reaction force of the leg, in body weights.
    pub fy: Vec<f64>,
    /// COM height relative to the landing height y_TD (m).
    pub dy: Vec<f64>,
    /// Change of forward kinetic energy ½ m vx² since touchdown (J).
    pub d_ek_x: Vec<f64>,
    /// Change of gravitational potential energy m g y since touchdown (J).
    pub d_ep: Vec<f64>,
    /// Δy of the inverted pendulum at the same instants: the height of a rigid
    /// leg of length l0 on the same foot at the COM's horizontal position,
    /// relative to the same landing height.
    pub pendulum_dy: Vec<f64>,
    /// Double-support intervals in % of stance (walking: at the start and at the end).
    pub double_support: Vec<(f64, f64)>,
    /// Stance duration (s).
    pub stance_time: f64,
}

impl StancePattern {
    /// True when sample `i` lies in a double support.
    pub fn in_double_support(&self, i: usize) -> bool {
        let pc = self.percent[i];
        self.double_support
            .iter()
            .any(|(s, e)| pc >= *s && pc <= *e)
    }
}

/// Scalars of a walking gait.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GaitSummary {
    /// Average speed: step length / step time (m/s).
    pub speed: f64,
    /// Distance between consecutive foot points (m).
    pub step_length: f64,
    /// Apex-to-apex duration (s).
    pub step_time: f64,
    /// Duration of one double support (s).
    pub double_support_time: f64,
    /// Stance time / stride time (stride = two steps).
    pub duty_factor: f64,
    /// Number of peaks of one leg's vertical GRF.
    pub peaks: usize,
    /// Whether the stance pattern is symmetric with respect to midstance
    /// ([`symmetric`]).
    pub symmetric: bool,
    /// Cavagna's percentage recovery (Wf + Wv − Wext)/(Wf + Wv) × 100 over a step.
    pub recovery_percent: f64,
    /// max y − min y of the COM over a step (m).
    pub vertical_excursion: f64,
    /// Ratio of the first to the last vertical GRF peak (1 when symmetric).
    pub peak_ratio: f64,
}

/// The analysis of a walking fixed point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Analysis {
    /// The stance pattern.
    pub pattern: StancePattern,
    /// The scalars.
    pub summary: GaitSummary,
}

/// Why an apex state could not be analysed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum AnalysisError {
    /// The apex is not a valid start.
    InvalidApex(ApexError),
    /// The motion did not go through the gait's cycle of events
    /// (walking: touchdown, takeoff, apex, touchdown, takeoff; running:
    /// touchdown, takeoff, apex).
    NotACycle,
    /// The simulation failed.
    Simulation(SimError),
}

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnalysisError::InvalidApex(e) => write!(f, "{e}"),
            AnalysisError::NotACycle => {
                write!(f, "the apex state does not lead through a full gait cycle")
            }
            AnalysisError::Simulation(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for AnalysisError {}

/// Intervals of the series over a step from which the vertical excursion and
/// the recovery are computed (the step's states at `STEP_SAMPLES + 1` instants).
pub const STEP_SAMPLES: usize = 2000;

/// Relative prominence (in body weights) a local maximum of Fy needs to count as a peak.
pub const PEAK_PROMINENCE: f64 = 1e-3;

/// Analyses the walking gait through `apex` (normally a fixed point) with
/// `samples` (≥ 2) points over the stance.
pub fn analyse(
    p: &Params,
    cfg: &SolverConfig,
    apex: WalkingApex,
    samples: usize,
) -> Result<Analysis, AnalysisError> {
    let start = walking_start(p, apex).map_err(AnalysisError::InvalidApex)?;
    // apex → TD right → TO left → apex → TD left → TO right.
    let mut tr = record(p, cfg, start, Contacts::single(Leg::Left, 0.0), 8)?;
    if tr.find(EventKind::Takeoff(Leg::Right), 0.0).is_none() {
        // Multi-peak gaits mark an apex at every local maximum of y on the
        // way: record again with room for them.
        tr = record(p, cfg, start, Contacts::single(Leg::Left, 0.0), 64)?;
    }
    let td_r = tr.find(EventKind::Touchdown(Leg::Right), 0.0);
    let to_l = td_r.and_then(|e| tr.find(EventKind::Takeoff(Leg::Left), e.time));
    let apex2 = to_l.and_then(|e| tr.find(EventKind::Apex, e.time));
    let td_l = apex2.and_then(|e| tr.find(EventKind::Touchdown(Leg::Left), e.time));
    let to_r = td_l.and_then(|e| tr.find(EventKind::Takeoff(Leg::Right), e.time));
    let (Some(td_r), Some(to_l), Some(apex2), Some(td_l), Some(to_r)) =
        (td_r, to_l, apex2, td_l, to_r)
    else {
        return Err(AnalysisError::NotACycle);
    };
    // The cycle must not pass through flight or a fall on the way.
    if interrupted(&tr, to_r.time, &[to_l.time, to_r.time]) {
        return Err(AnalysisError::NotACycle);
    }
    let foot = td_r
        .contacts
        .foot(Leg::Right)
        .ok_or(AnalysisError::NotACycle)?;
    let stance = (td_r.time, to_r.time);
    let ds = vec![(td_r.time, to_l.time), (td_l.time, to_r.time)];
    let mut a = stance_analysis(p, &tr, foot, stance, ds, apex2.time, foot, samples);
    a.summary.symmetric = symmetric(&a.pattern);
    Ok(a)
}

/// Analyses the running gait through the flight apex at height `y`.
pub fn analyse_running(
    p: &Params,
    cfg: &SolverConfig,
    y: f64,
    samples: usize,
) -> Result<Analysis, AnalysisError> {
    let start = running_start(p, y).map_err(AnalysisError::InvalidApex)?;
    let tr = record(p, cfg, start, Contacts::flight(Leg::Right), 4)?;
    let td = tr.find(EventKind::Touchdown(Leg::Right), 0.0);
    let to = td.and_then(|e| tr.find(EventKind::Takeoff(Leg::Right), e.time));
    let apex2 = to.and_then(|e| tr.find(EventKind::Apex, e.time));
    let (Some(td), Some(to), Some(apex2)) = (td, to, apex2) else {
        return Err(AnalysisError::NotACycle);
    };
    if interrupted(&tr, apex2.time, &[to.time]) {
        return Err(AnalysisError::NotACycle);
    }
    let foot = td
        .contacts
        .foot(Leg::Right)
        .ok_or(AnalysisError::NotACycle)?;
    let length = apex2.state.pos.x;
    let mut a = stance_analysis(
        p,
        &tr,
        foot,
        (td.time, to.time),
        Vec::new(),
        apex2.time,
        length,
        samples,
    );
    a.summary.symmetric = symmetric(&a.pattern);
    Ok(a)
}

/// Pattern mismatch (body weights) below which a gait is symmetric.
pub const SYMMETRY_TOL: f64 = 1e-6;

/// Whether the stance pattern is symmetric with respect to midstance (the
/// paper's sense, §3 on figure 3): Fy(t) = Fy(T − t) and Fx(t) = −Fx(T − t)
/// at the mirrored samples, within [`SYMMETRY_TOL`]. For a walking gait with
/// one apex in single support that is Δx* = 0 (A and C; B is not); a
/// multi-peak gait with an even number of apexes in single support is
/// symmetric with Δx* ≠ 0 (the section's apex is not at midstance).
pub fn symmetric(pattern: &StancePattern) -> bool {
    let (fx, fy) = (&pattern.fx, &pattern.fy);
    let mirrored = |f: &[f64], sign: f64| {
        f.iter()
            .zip(f.iter().rev())
            .all(|(u, v)| (u - sign * v).abs() < SYMMETRY_TOL)
    };
    mirrored(fy, 1.0) && mirrored(fx, -1.0)
}

fn record(
    p: &Params,
    cfg: &SolverConfig,
    start: State,
    contacts: Contacts,
    events: usize,
) -> Result<Trajectory, AnalysisError> {
    Trajectory::record(
        p,
        cfg,
        start,
        contacts,
        Some(EventKind::Apex),
        events,
        2.0 * STEP_TIME_LIMIT * p.time_scale(),
    )
    .map_err(AnalysisError::Simulation)
}

/// True if a takeoff other than `expected`, a turn back or a fall happens up to `until`.
fn interrupted(tr: &Trajectory, until: f64, expected: &[f64]) -> bool {
    tr.events.iter().any(|e| {
        e.time <= until
            && match e.kind {
                EventKind::TurnBack | EventKind::Ground => true,
                EventKind::Takeoff(_) => !expected.contains(&e.time),
                _ => false,
            }
    })
}

/// The stance pattern of the leg with foot `foot` over `stance` = (touchdown,
/// takeoff) and the scalars of the step `[0, step_time]` of length `step_length`.
#[allow(clippy::too_many_arguments)]
fn stance_analysis(
    p: &Params,
    tr: &Trajectory,
    foot: f64,
    stance: (f64, f64),
    double_support: Vec<(f64, f64)>,
    step_time: f64,
    step_length: f64,
    samples: usize,
) -> Analysis {
    let samples = samples.max(2);
    let (t0, t1) = stance;
    let duration = t1 - t0;
    let bw = p.body_weight();
    let m = p.mass();
    let state_at = |t: f64| tr.at(t).map(|(s, _)| s);
    let td = state_at(t0).unwrap_or(State {
        pos: DVec2::ZERO,
        vel: DVec2::ZERO,
    });
    let y_land = td.pos.y;
    let ekx0 = 0.5 * m * td.vel.x * td.vel.x;
    let mut pat = StancePattern {
        percent: Vec::with_capacity(samples),
        time: Vec::with_capacity(samples),
        fx: Vec::with_capacity(samples),
        fy: Vec::with_capacity(samples),
        dy: Vec::with_capacity(samples),
        d_ek_x: Vec::with_capacity(samples),
        d_ep: Vec::with_capacity(samples),
        pendulum_dy: Vec::with_capacity(samples),
        double_support: double_support
            .iter()
            .map(|(a, b)| (100.0 * (a - t0) / duration, 100.0 * (b - t0) / duration))
            .collect(),
        stance_time: duration,
    };
    for i in 0..samples {
        let frac = i as f64 / (samples - 1) as f64;
        let t = t0 + frac * duration;
        let s = state_at(t).unwrap_or(td);
        // The leg is in stance all along; at its two ends its length is l0.
        let f = if leg_length(s.pos, foot) < p.leg_length() {
            leg_force(p, s.pos, foot)
        } else {
            DVec2::ZERO
        };
        pat.percent.push(100.0 * frac);
        pat.time.push(t - t0);
        pat.fx.push(f.x / bw);
        pat.fy.push(f.y / bw);
        pat.dy.push(s.pos.y - y_land);
        pat.d_ek_x.push(0.5 * m * s.vel.x * s.vel.x - ekx0);
        pat.d_ep.push(bw * (s.pos.y - y_land));
        let reach = p.leg_length().powi(2) - (s.pos.x - foot).powi(2);
        pat.pendulum_dy.push(reach.max(0.0).sqrt() - y_land);
    }
    // Scalars over one step, sampled finely.
    let n = STEP_SAMPLES;
    let series: Vec<State> = (0..=n)
        .filter_map(|i| state_at(step_time * i as f64 / n as f64))
        .collect();
    let (peaks, peak_ratio) = count_peaks(&pat.fy, PEAK_PROMINENCE);
    let ys = series.iter().map(|s| s.pos.y);
    let excursion = ys.clone().fold(f64::MIN, f64::max) - ys.fold(f64::MAX, f64::min);
    let ds_time = double_support.first().map(|(a, b)| b - a).unwrap_or(0.0);
    let summary = GaitSummary {
        speed: step_length / step_time,
        step_length,
        step_time,
        double_support_time: ds_time,
        duty_factor: duration / (2.0 * step_time),
        peaks,
        symmetric: false,
        recovery_percent: recovery_percent(p, &series),
        vertical_excursion: excursion,
        peak_ratio,
    };
    Analysis {
        pattern: pat,
        summary,
    }
}

/// Counts the local maxima of `f` that stand at least `prominence` above the
/// lowest value between them and the neighbouring higher ground on each side.
/// Returns the count and the ratio of the first to the last peak.
pub fn count_peaks(f: &[f64], prominence: f64) -> (usize, f64) {
    let mut peaks = Vec::new();
    let n = f.len();
    let mut i = 1;
    while i + 1 < n {
        if f[i] > f[i - 1] {
            // Walk over a plateau.
            let mut j = i;
            while j + 1 < n && f[j + 1] == f[i] {
                j += 1;
            }
            if j + 1 < n && f[j + 1] < f[i] {
                let left_min = f[..i]
                    .iter()
                    .rev()
                    .take_while(|v| **v <= f[i])
                    .fold(f[i], |a, v| a.min(*v));
                let right_min = f[j + 1..]
                    .iter()
                    .take_while(|v| **v <= f[i])
                    .fold(f[i], |a, v| a.min(*v));
                if f[i] - left_min.max(right_min) >= prominence {
                    peaks.push(f[i]);
                }
            }
            i = j + 1;
        } else {
            i += 1;
        }
    }
    let ratio = match (peaks.first(), peaks.last()) {
        (Some(a), Some(b)) if *b != 0.0 => a / b,
        _ => 1.0,
    };
    (peaks.len(), ratio)
}

/// Cavagna's percentage recovery over a periodic series of COM states:
/// [`cavagna_recovery`] of the forward kinetic energy ½ m vx² and the
/// vertical energy m g y + ½ m vy² (potential and vertical kinetic).
pub fn recovery_percent(p: &Params, series: &[State]) -> f64 {
    let m = p.mass();
    let ef: Vec<f64> = series.iter().map(|s| 0.5 * m * s.vel.x * s.vel.x).collect();
    let ev: Vec<f64> = series
        .iter()
        .map(|s| 0.5 * m * s.vel.y * s.vel.y + p.body_weight() * s.pos.y)
        .collect();
    cavagna_recovery(&ef, &ev)
}

/// Cavagna's percentage recovery `(Wf + Wv − Wext) / (Wf + Wv) × 100` of a
/// forward energy series `ef` and a vertical one `ev` (J, sampled at the same
/// instants over one period): Wf, Wv and Wext sum the positive increments of
/// `ef`, of `ev` and of their sum `ef + ev`. 100 % when the two exchange
/// exactly (their sum constant), 0 % when they rise and fall together or
/// one of them is constant; 0 for series without increments. Extra samples of
/// the longer series are not used.
pub fn cavagna_recovery(ef: &[f64], ev: &[f64]) -> f64 {
    let (mut wf, mut wv, mut wext) = (0.0, 0.0, 0.0);
    for (f, v) in ef.windows(2).zip(ev.windows(2)) {
        let df = f[1] - f[0];
        let dv = v[1] - v[0];
        wf += df.max(0.0);
        wv += dv.max(0.0);
        wext += (df + dv).max(0.0);
    }
    if wf + wv > 0.0 {
        100.0 * (wf + wv - wext) / (wf + wv)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peaks_with_prominence() {
        let pi = std::f64::consts::PI;
        // u − 0.8 u³ with u = sin(πx): an M with its dip at midstance.
        let m_shape: Vec<f64> = (0..=100)
            .map(|i| {
                let u = (pi * i as f64 / 100.0).sin();
                u - 0.8 * u * u * u
            })
            .collect();
        let (n, ratio) = count_peaks(&m_shape, 1e-3);
        assert_eq!(n, 2);
        assert!((ratio - 1.0).abs() < 1e-12);
        let three: Vec<f64> = (0..=300)
            .map(|i| {
                let x = i as f64 / 300.0;
                (pi * x).sin() * (1.0 + 0.3 * (3.0 * pi * x).sin().abs())
            })
            .collect();
        assert_eq!(count_peaks(&three, 1e-3).0, 3);
        let single: Vec<f64> = (0..=100)
            .map(|i| (i as f64 / 100.0 * std::f64::consts::PI).sin())
            .collect();
        assert_eq!(count_peaks(&single, 1e-3).0, 1);
        // A ripple below the prominence does not count.
        let rippled: Vec<f64> = single
            .iter()
            .enumerate()
            .map(|(i, v)| v + if i == 50 { -1e-5 } else { 0.0 })
            .collect();
        assert_eq!(count_peaks(&rippled, 1e-3).0, 1);
        let flat = vec![0.0; 10];
        assert_eq!(count_peaks(&flat, 1e-3).0, 0);
    }

    #[test]
    fn recovery_of_pure_exchange_and_of_in_phase_motion() {
        let p = Params::paper(69.0, 14_000.0, 816.0).unwrap();
        // Ideal pendulum-like exchange: Ek,x and Ep out of phase, total constant.
        let e_tot = 800.0;
        let m = p.mass();
        let series: Vec<State> = (0..=400)
            .map(|i| {
                let ph = i as f64 / 400.0 * std::f64::consts::TAU;
                let y = 1.0 + 0.02 * ph.sin();
                let ekx = e_tot - p.body_weight() * y;
                State {
                    pos: DVec2::new(0.0, y),
                    vel: DVec2::new((2.0 * ekx / m).sqrt(), 0.0),
                }
            })
            .collect();
        assert!((recovery_percent(&p, &series) - 100.0).abs() < 1e-6);
        // In phase: both rise and fall together, nothing is exchanged.
        let series: Vec<State> = (0..=400)
            .map(|i| {
                let ph = i as f64 / 400.0 * std::f64::consts::TAU;
                State {
                    pos: DVec2::new(0.0, 1.0 + 0.02 * ph.sin()),
                    vel: DVec2::new(1.2 + 0.1 * ph.sin(), 0.0),
                }
            })
            .collect();
        assert!(recovery_percent(&p, &series).abs() < 1e-9);
    }
}
