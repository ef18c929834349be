//! Property tests over random parameters and apex states: no panic, bounded
//! work, and a typed outcome that is consistent with its own definition.

#![cfg(not(target_arch = "wasm32"))]

use bslip::model::maps::failure::StepFailure;
use bslip::model::maps::fixed_points::SearchConfig;
use bslip::model::maps::fixed_points::{find_running, find_walking};
use bslip::model::maps::step::{running_step, walking_step, STEP_TIME_LIMIT};
use bslip::model::plant::apex::WalkingApex;
use bslip::model::plant::dynamics::leg_length;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::{ParamSpec, Params};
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

/// A failed step's code and text name what failed (the table of
/// `StepFailure::code` and its messages), and its time lies within the step.
fn check_failure(f: &StepFailure, p: &Params) -> Result<(), TestCaseError> {
    let limit = STEP_TIME_LIMIT * p.time_scale();
    let (code, words, time) = match *f {
        StepFailure::InvalidApex(_) => ("invalid_apex", "invalid", None),
        StepFailure::TurnedBack { time } => ("turned_back", "turned backward", Some(time)),
        StepFailure::TookOff { time } => ("took_off", "took off", Some(time)),
        StepFailure::Fell { time, .. } => ("fell", "fell", Some(time)),
        StepFailure::LeadingLegLifted { time } => ("leading_leg_lifted", "leading leg", Some(time)),
        StepFailure::DoubleSupport { time } => ("double_support", "second leg", Some(time)),
        StepFailure::NoApex { limit: l } => ("no_apex", "no apex", Some(l)),
        StepFailure::Numerical(_) => ("numerical", "", None),
    };
    prop_assert_eq!(f.code(), code);
    let text = f.to_string();
    prop_assert!(text.contains(words), "{:?}: {}", f, text);
    if let Some(t) = time {
        prop_assert!(
            t > 0.0 && t <= limit * (1.0 + 1e-12),
            "{:?}: t = {} beyond {}",
            f,
            t,
            limit
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, .. ProptestConfig::default() })]

    #[test]
    fn params_accept_exactly_the_valid_range(
        a in any_f64(), k in any_f64(), e in any_f64(), m in any_f64()
    ) {
        let spec = ParamSpec { alpha0_deg: a, stiffness: k, energy: e, mass: m, leg_length: 1.0, gravity: 9.81 };
        // The ranges as documented, written out independently of params.rs.
        let in_range = |v: f64, lo: f64, hi: f64| v.is_finite() && lo <= v && v <= hi;
        let inputs_valid = a.is_finite() && a > 0.0 && a < 90.0 && k.is_finite() && k > 0.0
            && e.is_finite() && e > 0.0 && in_range(m, 1e-6, 1e6);
        let valid = inputs_valid
            && in_range(k / (m * 9.81), 1e-6, 1e6)
            && in_range(e / (m * 9.81), 1e-6, 1e6);
        match Params::new(spec) {
            Ok(p) => {
                prop_assert!(valid);
                prop_assert!(p.k_hat().is_finite() && p.energy_hat().is_finite() && p.time_scale().is_finite());
            }
            Err(err) => {
                prop_assert!(!valid);
                // Inputs are checked before the quantities derived from them.
                prop_assert_eq!(err.name.is_derived(), inputs_valid, "{}", err);
                let text = err.to_string();
                prop_assert!(text.contains(err.name.allowed()), "{}", text);
                for input in err.name.inputs() {
                    prop_assert!(text.contains(input.as_str()), "{}", text);
                }
            }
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
                let foot = s.apex_event.contacts.foot(bslip::model::plant::dynamics::Leg::Right).unwrap();
                prop_assert!(leg_length(s.apex_event.state.pos, foot) <= p.leg_length() + 1e-9);
                prop_assert!(s.apex_event.time > 0.0);
                prop_assert!(s.touchdown.time < s.takeoff.time && s.takeoff.time < s.apex_event.time);
            }
            Err(StepFailure::Numerical(e)) => prop_assert!(false, "numerical failure {e}"),
            Err(f) => {
                // The start is rejected exactly when it is not a valid walking apex.
                let length = dx.hypot(y);
                let spring = 0.5 * p.stiffness() * (p.leg_length() - length).max(0.0).powi(2);
                let invalid = y < p.touchdown_height()
                    || length > p.leg_length()
                    || p.body_weight() * y + spring >= p.energy();
                prop_assert_eq!(matches!(f, StepFailure::InvalidApex(_)), invalid, "{:?}", f);
                check_failure(&f, &p)?;
            }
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
            Err(f) => {
                let invalid = y < p.touchdown_height() || p.body_weight() * y >= p.energy();
                prop_assert_eq!(matches!(f, StepFailure::InvalidApex(_)), invalid, "{:?}", f);
                check_failure(&f, &p)?;
            }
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
