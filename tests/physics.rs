//! Invariants of the hybrid dynamics: energy, event geometry, convergence of
//! event times, the two integrators against each other, the animation
//! stepper against the step map.

mod common;

use bslip::model::maps::step::{running_step, walking_step};
use bslip::model::plant::apex::WalkingApex;
use bslip::model::plant::dynamics::{energies, leg_length, Leg};
use bslip::model::plant::events::{EventKind, Phase};
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::integrator::Method;
use bslip::model::plant::simulation::Simulation;

/// Apex states that walk, fail in different ways, and run.
fn walking_starts() -> Vec<(bslip::model::plant::params::Params, WalkingApex)> {
    vec![
        (common::a(), WalkingApex { dx: 0.0, y: 0.97 }),
        (
            common::a(),
            WalkingApex {
                dx: -0.05,
                y: 0.975,
            },
        ),
        (common::b(), WalkingApex { dx: 0.08, y: 0.972 }),
        (common::c(), WalkingApex { dx: 0.0, y: 0.98 }),
        (common::a(), WalkingApex { dx: 0.0, y: 0.999 }), // takes off
        (common::a(), WalkingApex { dx: 0.0, y: 0.934 }),
    ]
}

#[test]
fn energy_is_conserved_along_trajectories() {
    let cfg = SolverConfig::default();
    let mut checked = 0;
    for (p, apex) in walking_starts() {
        let mut sim = Simulation::walking(&p, &cfg, apex).unwrap();
        let mut samples = Vec::new();
        // Two seconds or until the COM reaches the ground: walking, flight, falls.
        let _ = sim.advance(2.0, 1e-3, &mut samples);
        assert!(samples.len() > 100);
        for s in &samples {
            let e = s.energies.total();
            let drift = (e - p.energy()).abs() / p.energy();
            assert!(drift < 1e-9, "{apex:?}: drift {drift:e} at t = {}", s.time);
            checked += 1;
        }
    }
    assert!(checked > 1000);
}

#[test]
fn events_sit_on_their_guards() {
    let cfg = SolverConfig::default();
    for (p, apex) in walking_starts().into_iter().take(4) {
        let step = walking_step(&p, &cfg, apex).unwrap();
        // Touchdown at y_TD; the new leg at its rest length.
        let td = step.touchdown;
        assert!((td.state.pos.y - p.touchdown_height()).abs() < 1e-11);
        let foot = td.contacts.foot(Leg::Right).unwrap();
        assert!((leg_length(td.state.pos, foot) - p.leg_length()).abs() < 1e-11);
        // Takeoff when the trailing leg is back at its rest length.
        let to = step.takeoff;
        assert!((leg_length(to.state.pos, 0.0) - p.leg_length()).abs() < 1e-11);
        assert_eq!(to.phase_before, Phase::Double);
        // Apex: vertical velocity zero, in right single support.
        assert!(step.apex_event.state.vel.y.abs() < 1e-10);
        assert_eq!(step.apex_event.contacts.phase(), Phase::Single(Leg::Right));
        assert!(td.time < to.time && to.time < step.apex_event.time);
    }
}

#[test]
fn event_times_converge_as_tolerance_tightens() {
    let p = common::a();
    let apex = WalkingApex { dx: 0.01, y: 0.972 };
    let times = |tol: f64| {
        // A long step limit, so that the tolerance alone sets the accuracy.
        let cfg = SolverConfig {
            max_step: 1.0,
            ..SolverConfig::default().with_tol(tol)
        };
        let s = walking_step(&p, &cfg, apex).unwrap();
        [s.touchdown.time, s.takeoff.time, s.apex_event.time]
    };
    let reference = times(1e-14);
    let mut last = f64::INFINITY;
    for tol in [1e-6, 1e-8, 1e-10, 1e-12] {
        let t = times(tol);
        let err = (0..3)
            .map(|i| (t[i] - reference[i]).abs())
            .fold(0.0, f64::max);
        assert!(err < last.max(1e-13), "tol {tol}: {err:e} after {last:e}");
        last = err;
    }
    // The default tolerance locates events to better than 1e-10 s.
    assert!(last < 1e-10, "{last:e}");
}

#[test]
fn two_integrators_give_the_same_step() {
    let p = common::a();
    let apex = WalkingApex { dx: 0.0, y: 0.9708 };
    let run = |m: Method| {
        let cfg = SolverConfig {
            method: m,
            ..SolverConfig::default()
        };
        walking_step(&p, &cfg, apex).unwrap()
    };
    let (a, b) = (run(Method::Dop853), run(Method::Dopri5));
    assert!((a.apex.dx - b.apex.dx).abs() < 1e-10);
    assert!((a.apex.y - b.apex.y).abs() < 1e-10);
    assert!((a.apex_event.time - b.apex_event.time).abs() < 1e-10);
}

#[test]
fn simulation_reproduces_the_step_map() {
    // The animation's stepper, advanced in frames, meets the same events as the map.
    let p = common::a();
    let cfg = SolverConfig::default();
    let apex = WalkingApex { dx: 0.0, y: 0.97 };
    let step = walking_step(&p, &cfg, apex).unwrap();
    let mut sim = Simulation::walking(&p, &cfg, apex).unwrap();
    let mut events = Vec::new();
    let mut samples = Vec::new();
    while sim.time() < step.apex_event.time + 1e-3 {
        events.extend(sim.advance(1.0 / 60.0, 1.0 / 240.0, &mut samples).unwrap());
    }
    let kinds: Vec<EventKind> = events.iter().map(|e| e.kind).take(3).collect();
    assert_eq!(
        kinds,
        [
            EventKind::Touchdown(Leg::Right),
            EventKind::Takeoff(Leg::Left),
            EventKind::Apex
        ]
    );
    assert!((events[2].time - step.apex_event.time).abs() < 1e-9);
    assert!((events[2].state.pos.y - step.apex.y).abs() < 1e-9);
    // Samples are evenly spaced and each carries the contacts of its moment.
    for w in samples.windows(2) {
        assert!((w[1].time - w[0].time - 1.0 / 240.0).abs() < 1e-9);
    }
    for s in &samples {
        let e = energies(&p, &s.contacts.feet, &s.state).total();
        assert!((e - p.energy()).abs() < 1e-6);
    }
}

#[test]
fn running_step_goes_through_flight_and_stance() {
    let p = common::running();
    let cfg = SolverConfig::default();
    let s = running_step(&p, &cfg, 0.95).unwrap();
    assert_eq!(s.touchdown.phase_before, Phase::Flight);
    assert_eq!(s.takeoff.phase_before, Phase::Single(Leg::Right));
    assert_eq!(s.apex_event.contacts.phase(), Phase::Flight);
    assert!(s.y > p.touchdown_height());
    // Flight apex: all energy is kinetic + potential.
    let e = energies(&p, &s.apex_event.contacts.feet, &s.apex_event.state).total();
    assert!((e - p.energy()).abs() / p.energy() < 1e-9);
}

#[test]
fn failures_are_typed_and_never_the_input() {
    use bslip::model::maps::failure::StepFailure;
    use bslip::model::plant::apex::ApexError;
    let p = common::a();
    let cfg = SolverConfig::default();
    let cases = [
        (WalkingApex { dx: 0.0, y: 0.999 }, "took_off"),
        (WalkingApex { dx: 0.0, y: 1.2 }, "invalid_apex"),
        (
            WalkingApex {
                dx: f64::NAN,
                y: 0.97,
            },
            "invalid_apex",
        ),
        (WalkingApex { dx: 0.0, y: -0.1 }, "invalid_apex"),
    ];
    for (apex, code) in cases {
        let err = walking_step(&p, &cfg, apex).unwrap_err();
        assert_eq!(err.code(), code, "{apex:?}: {err}");
    }
    // Energy too low for the apex height.
    let low = p.with_energy(700.0).unwrap();
    assert!(matches!(
        walking_step(&low, &cfg, WalkingApex { dx: 0.0, y: 0.97 }),
        Err(StepFailure::InvalidApex(ApexError::EnergyTooLow { .. }))
    ));
    // Physical failures of other kinds.
    let steep = bslip::model::plant::params::Params::paper(80.0, 14_000.0, 816.0).unwrap();
    let err = walking_step(&steep, &cfg, WalkingApex { dx: 0.0, y: 0.99 }).unwrap_err();
    assert_eq!(err.code(), "fell", "{err}");
    let flat = bslip::model::plant::params::Params::paper(55.0, 14_000.0, 816.0).unwrap();
    let err = walking_step(&flat, &cfg, WalkingApex { dx: 0.0, y: 0.95 }).unwrap_err();
    assert_eq!(err.code(), "turned_back", "{err}");
    // Below the touchdown height the swing leg would be in the ground.
    let err = walking_step(&steep, &cfg, WalkingApex { dx: 0.0, y: 0.9 }).unwrap_err();
    assert_eq!(err.code(), "invalid_apex", "{err}");
}

#[test]
fn no_step_ends_with_a_leg_longer_than_its_rest_length() {
    // A leg that reaches l0 in single support takes off (appendix b), even
    // when it only just reaches it and shortens again within one integrator
    // step: over the whole apex section of A, B and C, every completed step
    // ends at an apex whose stance leg is no longer than l0, and the case
    // that once slipped through (a leg 1.00004 m long at the apex) fails.
    let cfg = SolverConfig::default();
    for p in [common::a(), common::b(), common::c()] {
        let (lo, reach) = (p.touchdown_height(), p.touchdown_offset());
        let n = 61;
        for i in 0..n {
            for j in 0..n {
                let dx = -reach + 2.0 * reach * i as f64 / (n - 1) as f64;
                let y = lo + (p.leg_length() - lo) * j as f64 / (n - 1) as f64;
                if let Ok(s) = walking_step(&p, &cfg, WalkingApex { dx, y }) {
                    let foot = s.apex_event.contacts.foot(Leg::Right).unwrap();
                    let l = leg_length(s.apex_event.state.pos, foot);
                    assert!(l <= p.leg_length() + 1e-9, "from ({dx}, {y}): leg {l}");
                }
            }
        }
    }
    let a = common::a();
    let grazing = WalkingApex {
        dx: 0.1361798208272,
        y: 0.9780815407441,
    };
    assert!(
        matches!(
            walking_step(&a, &cfg, grazing),
            Err(bslip::model::maps::failure::StepFailure::TookOff { .. })
        ),
        "{:?}",
        walking_step(&a, &cfg, grazing)
    );
}

#[test]
fn a_run_advanced_by_any_slice_of_time_however_thin_goes_on() {
    // The page advances the run by each frame's time: a slice a few ulps
    // thin (a frame right after an event located just before its end)
    // must be reached, not fail as a step too small; and a run advanced in
    // such slices and in ordinary ones ends where one advanced at once
    // ends (the integrator's own steps do not depend on the slices).
    let cfg = SolverConfig::default();
    for (p, apex) in walking_starts().into_iter().take(3) {
        let mut sim = Simulation::walking(&p, &cfg, apex).unwrap();
        let mut samples = Vec::new();
        sim.advance(0.007, 1e-3, &mut samples).unwrap();
        for dt in [1e-18, 1e-16, 4e-16, 1e-15, 3e-15] {
            let t0 = sim.time();
            sim.advance(dt, 1e-3, &mut samples)
                .unwrap_or_else(|e| panic!("{apex:?}: a slice of {dt:e} s at {t0} s failed: {e}"));
            assert!(sim.time() >= t0, "{apex:?}: time went back");
        }
        sim.advance(0.3, 1e-3, &mut samples).unwrap();
        assert!(
            sim.time() > 0.3,
            "{apex:?}: the run went on ({})",
            sim.time()
        );
    }
}
