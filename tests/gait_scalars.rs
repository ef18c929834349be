//! Every scalar a gait reports (`studies::analysis::GaitSummary`, as the
//! CLI, the scan and the page show it) by a second method: the animation's
//! `plant::simulation::Simulation`, run from the same apex and sampled every
//! [`H`] seconds (its own run, samples and events), read by definitions of
//! this file's own:
//!
//! - step time: touchdown to touchdown (the COM's motion repeats then);
//! - step length: foot to foot of consecutive touchdowns; also the COM's
//!   travel over a step;
//! - speed: the time average of vx over a step;
//! - double support: the time both feet are on the ground in a step;
//! - duty factor: the time the right foot is on the ground in a stride (two
//!   steps), over the stride;
//! - peaks: maxima of one leg's Fy where its derivative, computed from the
//!   state in closed form, turns from rising to falling; peak ratio: the
//!   first over the last;
//! - symmetry: Fy(t) = Fy(stance − t);
//! - vertical excursion: max y − min y over a step;
//! - recovery: Cavagna's, of ½ m vx² and the vertical energy taken from the
//!   energy balance Es − elastic − ½ m vx² (never from y and vy), over a step
//!   that starts and ends at the touchdowns' exact states.
//!
//! Cavagna's recovery itself is checked on closed forms of synthetic energy
//! series; the invariants: duty factor × 2 × step time = stance time, and
//! for walking stance = step + double support.

mod common;

use bslip::model::maps::fixed_points::{find_running, find_walking};
use bslip::model::maps::fixed_points::{FixedPoint, SearchConfig};
use bslip::model::maps::gait::Gait;
use bslip::model::plant::apex::WalkingApex;
use bslip::model::plant::dynamics::{energies, leg_length, Leg, State};
use bslip::model::plant::events::EventKind;
use bslip::model::plant::hybrid::{EventRecord, SolverConfig};
use bslip::model::plant::params::Params;
use bslip::model::plant::simulation::{Sample, Simulation};
use bslip::model::studies::analysis::{cavagna_recovery, Analysis, PEAK_PROMINENCE, STEP_SAMPLES};
use bslip::model::studies::report::{analyse_fixed_point, SUMMARY_SAMPLES};
use std::f64::consts::{PI, TAU};

/// The sampling interval of the second method (s).
const H: f64 = 2e-5;

/// The scalars of a gait measured on a `Simulation`.
#[derive(Debug)]
struct Measured {
    step_time: f64,
    step_length: f64,
    com_travel: f64,
    speed: f64,
    double_support: f64,
    duty_factor: f64,
    stance_time: f64,
    /// Each peak's value (body weights) and curvature (per s²).
    peaks: Vec<(f64, f64)>,
    asymmetry: f64,
    /// max y − min y (m), and ÿ at the max and at the min (m/s²).
    excursion: (f64, f64, f64),
    recovery: f64,
}

/// The run of the animation from the fixed point `fp` until its third
/// touchdown: the samples every [`H`] and the events.
fn run(p: &Params, fp: &FixedPoint) -> (Vec<Sample>, Vec<EventRecord>) {
    let cfg = SolverConfig::default();
    let mut sim = match fp.gait {
        Gait::Walking => Simulation::walking(
            p,
            &cfg,
            WalkingApex {
                dx: fp.dx.unwrap(),
                y: fp.y,
            },
        ),
        Gait::Running => Simulation::running(p, &cfg, fp.y),
    }
    .unwrap();
    let (mut samples, mut events) = (Vec::new(), Vec::new());
    let touchdowns = |e: &[EventRecord]| {
        e.iter()
            .filter(|e| matches!(e.kind, EventKind::Touchdown(_)))
            .count()
    };
    while touchdowns(&events) < 3 {
        events.extend(sim.advance(0.05, H, &mut samples).unwrap());
        assert!(sim.time() < 20.0 && !sim.ended(), "a periodic gait");
    }
    (samples, events)
}

/// The first event of `kind` after `t`.
fn next(events: &[EventRecord], kind: EventKind, t: f64) -> &EventRecord {
    events
        .iter()
        .find(|e| e.kind == kind && e.time > t)
        .unwrap_or_else(|| panic!("{kind:?} after {t}"))
}

/// Fy of the leg on `foot` at `s` (body weights) and its time derivative,
/// in closed form: Fy = k (l0/l − 1) y, with dl/dt = (d · v)/l.
fn fy_and_rate(p: &Params, s: &State, foot: f64) -> (f64, f64) {
    let (dx, y) = (s.pos.x - foot, s.pos.y);
    let l = leg_length(s.pos, foot);
    let dl = (dx * s.vel.x + y * s.vel.y) / l;
    let c = p.stiffness() / p.body_weight();
    let r = p.leg_length() / l;
    (
        c * (r - 1.0) * y,
        c * ((r - 1.0) * s.vel.y - r / l * dl * y),
    )
}

/// The maxima of one stance's Fy found where its closed-form rate turns from
/// positive to negative, each standing at least [`PEAK_PROMINENCE`] above
/// both its neighbouring minima (the stance's ends count as minima): each
/// maximum's value and its curvature d²Fy/dt² (from the rate, per second²).
fn maxima(fy: &[(f64, f64)]) -> Vec<(f64, f64)> {
    // The extrema in order, alternating: minimum, maximum, …, minimum.
    let mut ext = vec![(fy[0].0, 0.0)];
    for w in fy.windows(2) {
        let ((f0, r0), (f1, r1)) = (w[0], w[1]);
        let turn = if r0 > 0.0 && r1 <= 0.0 {
            Some(true)
        } else if r0 < 0.0 && r1 >= 0.0 {
            Some(false)
        } else {
            None
        };
        if let Some(is_max) = turn {
            let v = (if is_max { f0.max(f1) } else { f0.min(f1) }, (r1 - r0) / H);
            // A maximum goes at an odd place, a minimum at an even one.
            if (ext.len() % 2 == 1) == is_max {
                ext.push(v);
            } else {
                let last = ext.last_mut().unwrap();
                if (v.0 > last.0) == is_max {
                    *last = v;
                }
            }
        }
    }
    let end = (fy[fy.len() - 1].0, 0.0);
    if ext.len() % 2 == 1 {
        let last = ext.last_mut().unwrap();
        if end.0 < last.0 {
            *last = end;
        }
    } else {
        ext.push(end);
    }
    // While a maximum stands less than the prominence above the higher of
    // its neighbouring minima, remove the least prominent one with that
    // minimum (the list stays minimum, maximum, …, minimum).
    loop {
        let weakest = (1..ext.len())
            .step_by(2)
            .map(|i| (i, ext[i].0 - ext[i - 1].0.max(ext[i + 1].0)))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        match weakest {
            Some((i, d)) if d < PEAK_PROMINENCE => {
                let higher = if ext[i - 1].0 > ext[i + 1].0 {
                    i - 1
                } else {
                    i + 1
                };
                ext.drain(i.min(higher)..=i.max(higher));
            }
            _ => break,
        }
    }
    ext.iter().skip(1).step_by(2).copied().collect()
}

/// `v` at time `t` by linear interpolation of samples `H` apart starting at `t0`.
fn at(v: &[f64], t0: f64, t: f64) -> f64 {
    let x = ((t - t0) / H).clamp(0.0, (v.len() - 1) as f64);
    let i = (x.floor() as usize).min(v.len() - 2);
    v[i] + (x - i as f64) * (v[i + 1] - v[i])
}

/// The second method: the scalars of the gait through `fp`, read off the
/// animation's run.
fn measure(p: &Params, fp: &FixedPoint) -> Measured {
    let (samples, events) = run(p, fp);
    let tds: Vec<&EventRecord> = events
        .iter()
        .filter(|e| matches!(e.kind, EventKind::Touchdown(_)))
        .collect();
    // The right leg lands first, then the left, then the right again.
    assert_eq!(tds[0].kind, EventKind::Touchdown(Leg::Right));
    assert_eq!(tds[1].kind, EventKind::Touchdown(Leg::Left));
    let (t0, t1, t2) = (tds[0].time, tds[1].time, tds[2].time);
    let step = t1 - t0;
    assert!(
        ((t2 - t1) - step).abs() < 1e-9,
        "periodic: {step} then {}",
        t2 - t1
    );
    let foot = |e: &EventRecord, leg| e.contacts.foot(leg).unwrap();
    let to_right = next(&events, EventKind::Takeoff(Leg::Right), t0);
    let in_step: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.time > t0 && s.time < t1)
        .collect();
    let in_stride = samples.iter().filter(|s| s.time >= t0 && s.time < t2);
    let on = |s: &Sample, leg: Leg| s.contacts.feet[leg.index()].is_some();
    // Speed: the mean of vx over the step.
    let speed = in_step.iter().map(|s| s.state.vel.x).sum::<f64>() / in_step.len() as f64;
    let double_support = in_step
        .iter()
        .filter(|s| on(s, Leg::Left) && on(s, Leg::Right))
        .count() as f64
        * H;
    let duty_factor = in_stride.filter(|s| on(s, Leg::Right)).count() as f64 * H / (t2 - t0);
    // The right leg's stance: Fy and its rate.
    let right = foot(tds[0], Leg::Right);
    let stance: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.time > t0 && s.time < to_right.time)
        .collect();
    let fy: Vec<(f64, f64)> = std::iter::once(tds[0].state)
        .chain(stance.iter().map(|s| s.state))
        .chain(std::iter::once(to_right.state))
        .map(|s| fy_and_rate(p, &s, right))
        .collect();
    let peaks = maxima(&fy);
    // Symmetry: Fy against Fy reversed in time, on the samples alone.
    let sampled: Vec<f64> = stance
        .iter()
        .map(|s| s.grf[Leg::Right.index()].y / p.body_weight())
        .collect();
    let ts = stance[0].time;
    let duration = to_right.time - t0;
    let asymmetry = stance
        .iter()
        .zip(&sampled)
        .filter(|(s, _)| s.time - t0 > 2.0 * H && to_right.time - s.time > 2.0 * H)
        .map(|(s, f)| (f - at(&sampled, ts, t0 + to_right.time - s.time)).abs())
        .fold(0.0_f64, f64::max);
    // The highest and lowest COM, with the vertical acceleration there.
    let accel = |s: &Sample| (s.grf[0].y + s.grf[1].y) / p.mass() - p.gravity();
    let by_y = |a: &&&Sample, b: &&&Sample| a.state.pos.y.total_cmp(&b.state.pos.y);
    let (top, bottom) = (
        in_step.iter().max_by(by_y).unwrap(),
        in_step.iter().min_by(by_y).unwrap(),
    );
    let excursion = (
        top.state.pos.y - bottom.state.pos.y,
        accel(top),
        accel(bottom),
    );
    // Recovery over the step from touchdown to touchdown, their exact states
    // at the ends; the vertical energy from the balance of energies.
    let energy = |feet: &[Option<f64>; 2], s: &State| {
        let e = energies(p, feet, s);
        (
            e.kinetic_x,
            p.energy() - e.elastic[0] - e.elastic[1] - e.kinetic_x,
        )
    };
    let series: Vec<(f64, f64)> = std::iter::once(energy(&tds[0].contacts.feet, &tds[0].state))
        .chain(in_step.iter().map(|s| energy(&s.contacts.feet, &s.state)))
        .chain(std::iter::once(energy(
            &tds[1].contacts.feet,
            &tds[1].state,
        )))
        .collect();
    let (ef, ev): (Vec<f64>, Vec<f64>) = series.into_iter().unzip();
    Measured {
        step_time: step,
        step_length: foot(tds[1], Leg::Left) - right,
        com_travel: tds[1].state.pos.x - tds[0].state.pos.x,
        speed,
        double_support,
        duty_factor,
        stance_time: duration,
        peaks,
        asymmetry,
        excursion,
        recovery: cavagna_recovery(&ef, &ev),
    }
}

/// Asserts |got − want| ≤ tol.
fn near(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: reported {got}, measured {want} (tolerance {tol:e})"
    );
}

/// Every fixed point of the walking examples A, B, C, of a multi-peak
/// walking slice (72°, 32 kN/m, 780 J: 4 to 7 peaks, symmetric and not)
/// and of running, stable or not, with the analysis the reports show.
fn cases() -> Vec<(String, Params, FixedPoint, Analysis)> {
    let cfg = SolverConfig::default();
    let search = SearchConfig::default();
    let multi = Params::paper(72.0, 32_000.0, 780.0).unwrap();
    let mut out = Vec::new();
    for (name, p, gait) in [
        ("A", common::a(), Gait::Walking),
        ("B", common::b(), Gait::Walking),
        ("C", common::c(), Gait::Walking),
        ("72°/32 kN/m/780 J", multi, Gait::Walking),
        ("running", common::running(), Gait::Running),
    ] {
        let fps = match gait {
            Gait::Walking => find_walking(&p, &cfg, &search).fixed_points,
            Gait::Running => find_running(&p, &cfg, &search).fixed_points,
        };
        assert!(!fps.is_empty(), "{name}");
        for (i, fp) in fps.into_iter().enumerate() {
            let a = analyse_fixed_point(&p, &cfg, &fp, SUMMARY_SAMPLES)
                .unwrap_or_else(|| panic!("{name} #{}", i + 1));
            out.push((format!("{name} #{}", i + 1), p, fp, a));
        }
    }
    out
}

#[test]
fn every_gait_scalar_agrees_with_the_animations_run() {
    let mut seen = (0, 0, 0);
    for (name, p, fp, a) in cases() {
        let s = a.summary;
        let m = measure(&p, &fp);
        let what = |field: &str| format!("{name}: {field}");
        near(&what("step time (s)"), s.step_time, m.step_time, 1e-9);
        near(&what("step length (m)"), s.step_length, m.step_length, 1e-9);
        near(&what("COM travel (m)"), s.step_length, m.com_travel, 1e-8);
        near(&what("speed (m/s)"), s.speed, m.speed, 1e-4 * m.speed);
        near(
            &what("double support (s)"),
            s.double_support_time,
            m.double_support,
            2.0 * H,
        );
        near(
            &what("duty factor"),
            s.duty_factor,
            m.duty_factor,
            2.0 * H / (2.0 * m.step_time),
        );
        near(
            &what("stance time (s)"),
            a.pattern.stance_time,
            m.stance_time,
            1e-9,
        );
        assert_eq!(s.peaks, m.peaks.len(), "{name}: GRF peaks");
        // The reported ratio is read off the pattern's samples, δ apart: a
        // peak's sample lies below it by at most ½ |Fy''| (δ/2)².
        let ((first, c_first), (last, c_last)) = (m.peaks[0], m.peaks[m.peaks.len() - 1]);
        let delta = m.stance_time / (SUMMARY_SAMPLES - 1) as f64;
        let low = |c: f64, f: f64| 0.5 * c.abs() * (0.5 * delta).powi(2) / f;
        let ratio = first / last;
        let tol = ratio * (low(c_first, first) + low(c_last, last)) + 1e-6;
        near(&what("peak ratio"), s.peak_ratio, ratio, tol);
        // Symmetric exactly when Fy reads the same backwards (B and the
        // asymmetric multi-peak gaits differ by 0.1 body weights and more).
        let mirrored = m.asymmetry < 1e-5;
        assert_eq!(
            s.symmetric, mirrored,
            "{name}: symmetric (asymmetry {:e} bw)",
            m.asymmetry
        );
        assert!(
            mirrored || m.asymmetry > 1e-3,
            "{name}: clearly one or the other"
        );
        // The reported excursion is read off STEP_SAMPLES intervals of the
        // step, δ apart: each extreme is missed by at most ½ |ÿ| (δ/2)².
        let (excursion, a_top, a_bottom) = m.excursion;
        let delta = m.step_time / STEP_SAMPLES as f64;
        let tol = 0.5 * (a_top.abs() + a_bottom.abs()) * (0.5 * delta).powi(2) + 1e-9;
        near(
            &what("vertical excursion (m)"),
            s.vertical_excursion,
            excursion,
            tol,
        );
        near(&what("recovery (%)"), s.recovery_percent, m.recovery, 2e-3);
        // Invariants among them.
        near(
            &what("duty × 2 × step time = stance"),
            s.duty_factor * 2.0 * s.step_time,
            a.pattern.stance_time,
            1e-12,
        );
        near(
            &what("speed × step time = step length"),
            s.speed * s.step_time,
            s.step_length,
            1e-12,
        );
        match fp.gait {
            Gait::Walking => {
                // Stance = one step and one double support; so the duty
                // factor is ½ + double support / stride.
                near(
                    &what("stance = step + double support"),
                    a.pattern.stance_time,
                    s.step_time + s.double_support_time,
                    1e-9,
                );
                seen.0 += 1;
            }
            Gait::Running => {
                assert!(
                    s.double_support_time == 0.0 && s.duty_factor < 0.5,
                    "{name}"
                );
                seen.1 += 1;
            }
        }
        if s.peaks > 2 {
            seen.2 += 1;
        }
    }
    assert!(seen.0 >= 8 && seen.1 >= 2 && seen.2 >= 3, "cases: {seen:?}");
}

#[test]
fn cavagna_recovery_of_closed_forms() {
    // Over one period of ef = a sin t and ev = b sin(t + φ), Wf = 2a,
    // Wv = 2b and Wext = 2c with c = |a e^{i0} + b e^{iφ}|: recovery
    // (a + b − c)/(a + b). φ = π: a pendulum's exchange (100 % when a = b);
    // φ = 0: a bounce, both rising together (0 %).
    let n = 20_000;
    let series = |a: f64, b: f64, phi: f64, base: f64| -> (Vec<f64>, Vec<f64>) {
        (0..=n)
            .map(|i| {
                let t = TAU * i as f64 / n as f64;
                (base + a * t.sin(), 800.0 + b * (t + phi).sin())
            })
            .unzip()
    };
    let cases = [
        (30.0, 30.0, PI),
        (30.0, 10.0, PI),
        (10.0, 45.0, PI),
        (30.0, 30.0, 0.0),
        (30.0, 20.0, PI / 2.0),
        (25.0, 40.0, 2.0),
        (40.0, 5.0, -1.0),
    ];
    for (a, b, phi) in cases {
        let c = (a * a + b * b + 2.0 * a * b * f64::cos(phi)).sqrt();
        let want = 100.0 * (a + b - c) / (a + b);
        for base in [50.0, 400.0] {
            let (ef, ev) = series(a, b, phi, base);
            let got = cavagna_recovery(&ef, &ev);
            assert!(
                (got - want).abs() < 1e-4,
                "a {a}, b {b}, φ {phi}: {got} vs {want}"
            );
            // The roles of the two series are symmetric.
            assert!((cavagna_recovery(&ev, &ef) - got).abs() < 1e-9);
        }
    }
    // A pure exchange of any shape (ef + ev constant) recovers everything.
    let ef: Vec<f64> = (0..=n)
        .map(|i| {
            let t = TAU * i as f64 / n as f64;
            100.0 + 30.0 * t.sin() + 8.0 * (3.0 * t).cos()
        })
        .collect();
    let ev: Vec<f64> = ef.iter().map(|f| 900.0 - f).collect();
    assert!((cavagna_recovery(&ef, &ev) - 100.0).abs() < 1e-9);
    // A pure bounce: the forward energy constant, nothing is recovered.
    let flat = vec![100.0; n + 1];
    assert!(cavagna_recovery(&flat, &ev).abs() < 1e-9);
    assert!(cavagna_recovery(&ef, &flat).abs() < 1e-9);
    // No motion at all: 0, not NaN.
    assert_eq!(cavagna_recovery(&flat, &flat), 0.0);
}

#[test]
fn recovery_counts_the_vertical_kinetic_energy() {
    // A COM that trades forward kinetic energy against vertical kinetic
    // energy alone, at one height: the exchange is total (100 %). Without
    // ½ m vy² in the vertical energy it would be a bounce of the forward
    // energy alone (0 %).
    let p = common::a();
    let m = p.mass();
    let e = 60.0;
    let series: Vec<State> = (0..=4000)
        .map(|i| {
            let t = TAU * i as f64 / 4000.0;
            let ey = e * (0.5 + 0.5 * t.sin());
            State {
                pos: glam::DVec2::new(0.0, 1.0),
                vel: glam::DVec2::new((2.0 * (e - ey + 10.0) / m).sqrt(), (2.0 * ey / m).sqrt()),
            }
        })
        .collect();
    let r = bslip::model::studies::analysis::recovery_percent(&p, &series);
    assert!((r - 100.0).abs() < 1e-9, "{r}");
}

/// The stance pattern's series (figure 3) by invariants of a periodic
/// gait, at every fixed point of `cases` (stable and not): each leg's
/// vertical impulse over its stance is one body weight times the step
/// time, and its horizontal impulse is zero (the momentum returns after
/// each step; the legs take turns); ΔEp = m g Δy; the spring leg is never
/// longer than l0, so the COM lies at or below the inverted pendulum on the
/// same foot, and on it at touchdown and takeoff (the leg at rest length).
#[test]
fn the_stance_patterns_series_meet_a_periodic_gaits_invariants() {
    let cfg = SolverConfig::default();
    let mut checked = 0;
    for (name, p, fp, a) in cases() {
        let fine = analyse_fixed_point(&p, &cfg, &fp, 4001).unwrap_or_else(|| panic!("{name}"));
        let pat = &fine.pattern;
        let t = &pat.time;
        let trapezoid = |f: &[f64]| -> f64 {
            (1..t.len())
                .map(|i| 0.5 * (f[i] + f[i - 1]) * (t[i] - t[i - 1]))
                .sum()
        };
        let step = a.summary.step_time;
        let fy = trapezoid(&pat.fy);
        assert!(
            (fy - step).abs() < 1e-5 * step,
            "{name}: ∫Fy dt = {fy} bw·s, step time {step} s"
        );
        let abs_fx: Vec<f64> = pat.fx.iter().map(|v| v.abs()).collect();
        let fx = trapezoid(&pat.fx);
        assert!(
            fx.abs() < 1e-5 * trapezoid(&abs_fx),
            "{name}: ∫Fx dt = {fx} bw·s"
        );
        let mg = p.mass() * p.gravity();
        for i in 0..t.len() {
            let (dy, pend) = (pat.dy[i], pat.pendulum_dy[i]);
            assert!(
                (pat.d_ep[i] - mg * dy).abs() < 1e-9 * mg,
                "{name}: ΔEp at {}",
                pat.percent[i]
            );
            assert!(
                dy <= pend + 1e-12,
                "{name}: the COM above the pendulum at {} %",
                pat.percent[i]
            );
        }
        for i in [0, t.len() - 1] {
            let (dy, pend) = (pat.dy[i], pat.pendulum_dy[i]);
            assert!(
                (dy - pend).abs() < 1e-9,
                "{name}: at {} % Δy {dy} against the pendulum's {pend}",
                pat.percent[i]
            );
        }
        checked += 1;
    }
    assert!(checked >= 8, "{checked} gaits");
}
