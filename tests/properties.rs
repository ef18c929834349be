//! Property tests over random parameters and apex states: no panic, bounded
//! work, and a typed outcome that is consistent with its own definition.

#![cfg(not(target_arch = "wasm32"))]

use bslip::model::dynamics::leg_length;
use bslip::model::fixed_points::{find_running, find_walking, SearchConfig};
use bslip::model::hybrid::SolverConfig;
use bslip::model::params::{ParamSpec, Params};
use bslip::model::step::{running_step, walking_step, StepFailure, WalkingApex};
use proptest::prelude::*;

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e6..1e6f64,
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(90.0),
    ]
}

fn params() -> impl Strategy<Value = Params> {
    (30.0..89.5f64, 1_000.0..100_000.0f64, 100.0..5_000.0f64)
        .prop_map(|(a, k, e)| Params::paper(a, k, e).unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, .. ProptestConfig::default() })]

    #[test]
    fn params_accept_exactly_the_valid_range(
        a in any_f64(), k in any_f64(), e in any_f64(), m in any_f64()
    ) {
        let spec = ParamSpec { alpha0_deg: a, stiffness: k, energy: e, mass: m, leg_length: 1.0, gravity: 9.81 };
        let valid = a.is_finite() && a > 0.0 && a < 90.0 && k.is_finite() && k > 0.0
            && e.is_finite() && e > 0.0 && m.is_finite() && m > 0.0;
        match Params::new(spec) {
            Ok(p) => { prop_assert!(valid); prop_assert!(p.k_hat().is_finite() && p.energy_hat().is_finite()); }
            Err(err) => { prop_assert!(!valid); prop_assert!(err.to_string().contains(err.name.allowed())); }
        }
    }

    #[test]
    fn a_walking_step_ends_in_an_apex_or_a_typed_failure(
        p in params(), dx in -0.4..0.4f64, u in -0.1..1.1f64
    ) {
        // Mostly valid apex heights between y_TD and l0, some just outside.
        let y = p.touchdown_height() + u * (p.leg_length() - p.touchdown_height());
        let cfg = SolverConfig::default();
        match walking_step(&p, &cfg, WalkingApex { dx, y }) {
            Ok(s) => {
                // The next apex is a real apex in right single support, different from the input.
                prop_assert!(s.apex.dx.is_finite() && s.apex.y >= p.touchdown_height());
                prop_assert!(s.apex_event.state.vel.y.abs() < 1e-8);
                let foot = s.apex_event.contacts.foot(bslip::model::dynamics::Leg::Right).unwrap();
                prop_assert!(leg_length(s.apex_event.state.pos, foot) <= p.leg_length() + 1e-9);
                prop_assert!(s.apex_event.time > 0.0);
                prop_assert!(s.touchdown.time < s.takeoff.time && s.takeoff.time < s.apex_event.time);
            }
            Err(StepFailure::Numerical(e)) => prop_assert!(false, "numerical failure {e}"),
            Err(f) => prop_assert!(!f.to_string().is_empty()),
        }
    }

    #[test]
    fn a_running_step_ends_in_an_apex_or_a_typed_failure(p in params(), u in -0.1..1.1f64) {
        let top = p.energy() / p.body_weight();
        let y = p.touchdown_height() + u * (top - p.touchdown_height());
        let cfg = SolverConfig::default();
        match running_step(&p, &cfg, y) {
            Ok(s) => {
                prop_assert!(s.y >= p.touchdown_height() && s.y.is_finite());
                prop_assert!(s.apex_event.state.vel.y.abs() < 1e-8);
            }
            Err(StepFailure::Numerical(e)) => prop_assert!(false, "numerical failure {e}"),
            Err(_) => {}
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    #[test]
    fn searches_terminate_with_verified_fixed_points(p in params()) {
        let cfg = SolverConfig::default();
        let opts = SearchConfig::default();
        for search in [find_walking(&p, &cfg, &opts), find_running(&p, &cfg, &opts)] {
            // Bounded work: at most the iteration budget plus Newton per seed.
            prop_assert!(search.evaluations < 50 * 400);
            for fp in &search.fixed_points {
                prop_assert!(fp.residual < 1e-7, "residual {}", fp.residual);
                prop_assert!(fp.max_abs_eigenvalue.is_finite());
                prop_assert_eq!(fp.stable, fp.max_abs_eigenvalue < 1.0);
            }
        }
    }
}
