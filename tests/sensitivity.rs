//! The exact parameter derivatives ∂R/∂p (`model::maps::sensitivity`,
//! docs/parameter-jacobian.md) against an independent method: Ridders'
//! extrapolation of central differences in the parameter, on the map
//! itself at a tighter tolerance. At the fixed points of A, B and C, off
//! them, at a running gait and at the multi-peak gaits of 780 J.

mod common;

use bslip::model::maps::fixed_points::{find_running, find_walking};
use bslip::model::maps::fixed_points::{polish_walking, SearchConfig};
use bslip::model::maps::param::Param;
use bslip::model::maps::return_map::{
    running_map, running_map_derivative, walking_map, walking_map_jacobian,
};
use bslip::model::maps::sensitivity::{running_sensitivity, walking_sensitivity};
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::Params;
use common::ridders::ridders_best;

/// The tighter solver of the differences (their noise is tol / h).
fn reference_solver() -> SolverConfig {
    SolverConfig::default().with_tol(1e-14)
}

/// The step unit of the differences in `param`: 1° of α0, the value itself
/// for k and Es (relative steps 1e-4 … 1e-7).
fn unit(p: &Params, param: Param) -> f64 {
    match param {
        Param::Alpha0 => 1.0,
        _ => param.value(p),
    }
}

/// ∂R/∂p of the walking map at `s` by Ridders, with the error estimate.
fn ridders_walking(p: &Params, s: [f64; 2], param: Param) -> ([f64; 2], f64) {
    let u = unit(p, param);
    let cfg = reference_solver();
    let f = |h: f64| {
        let q = param.with(p, param.value(p) + h * u).ok()?;
        walking_map(&q, &cfg, s).ok()
    };
    let (d, err) = ridders_best(&f);
    ([d[0] / u, d[1] / u], err[0].max(err[1]) / u)
}

/// Checks every parameter's exact derivative at `s` against Ridders':
/// each component to 1e-6 of the largest (relative), and the state
/// Jacobian of the same pass equals `walking_map_jacobian`'s.
fn check_walking(p: &Params, s: [f64; 2], what: &str) {
    let exact = walking_sensitivity(p, &SolverConfig::default(), s, &Param::ALL).unwrap();
    let (value, jac) = walking_map_jacobian(p, &SolverConfig::default(), s).unwrap();
    assert_eq!(exact.value, value, "{what}");
    assert_eq!(
        exact.jacobian, jac,
        "{what}: the state columns are unchanged"
    );
    for (param, dp) in Param::ALL.iter().zip(&exact.dp) {
        let (rid, err) = ridders_walking(p, s, *param);
        let scale = dp[0].abs().max(dp[1].abs());
        assert!(scale > 0.0, "{what}: ∂R/∂{param} = 0");
        assert!(
            err < 5e-7 * scale,
            "{what}: Ridders' error estimate {err:e} for {param} (scale {scale:e})"
        );
        for c in 0..2 {
            let rel = (dp[c] - rid[c]).abs() / scale;
            eprintln!("{what}: ∂R{c}/∂{param}: relative difference {rel:.1e}");
            assert!(
                rel < 1e-6,
                "{what}: ∂R{c}/∂{param} exact {} vs Ridders {} (error {err:e})",
                dp[c],
                rid[c]
            );
        }
    }
}

#[test]
fn walking_parameter_derivatives_equal_extrapolated_differences_at_a_b_and_c() {
    let cfg = SolverConfig::default();
    let mut checked = 0;
    for (name, p) in [("A", common::a()), ("B", common::b()), ("C", common::c())] {
        for fp in find_walking(&p, &cfg, &SearchConfig::default()).fixed_points {
            check_walking(&p, [fp.dx.unwrap(), fp.y], name);
            checked += 1;
        }
    }
    // A has 2 fixed points, B 3, C 2 (symmetric and not, stable and not).
    assert!(checked >= 7, "{checked}");
}

#[test]
fn walking_parameter_derivatives_equal_extrapolated_differences_off_the_fixed_points() {
    for (p, y) in [(common::a(), 0.9708), (common::c(), 0.9768)] {
        for (dx, dy) in [(0.01, -0.002), (-0.015, 0.003), (0.02, 0.004)] {
            check_walking(&p, [dx, y + dy], "off the fixed point");
        }
    }
}

#[test]
fn walking_parameter_derivatives_equal_extrapolated_differences_at_multi_peak_gaits() {
    // The 6-peak fixed point at 72°, 32 kN/m, 780 J (|λ| 1.327, NOTES) and
    // the multi-peak fixed points the search finds in two more cells.
    let cfg = SolverConfig::default();
    let p = Params::paper(72.0, 32_000.0, 780.0).unwrap();
    let six = polish_walking(&p, &cfg, &SearchConfig::default(), [-0.171473, 0.976405]).unwrap();
    check_walking(&p, [six.dx.unwrap(), six.y], "72/32000/780 six peaks");
    let mut checked = 1;
    for (alpha, k) in [(72.0, 15_000.0), (74.0, 43_000.0)] {
        let p = Params::paper(alpha, k, 780.0).unwrap();
        for fp in find_walking(&p, &cfg, &SearchConfig::default()).fixed_points {
            check_walking(&p, [fp.dx.unwrap(), fp.y], &format!("{alpha}/{k}/780"));
            checked += 1;
        }
    }
    assert!(checked >= 4, "{checked}");
}

#[test]
fn running_parameter_derivatives_equal_extrapolated_differences() {
    let cfg = SolverConfig::default();
    let p = common::running();
    let fps = find_running(&p, &cfg, &SearchConfig::default()).fixed_points;
    assert!(fps.len() >= 2, "{fps:?}");
    let mut states: Vec<f64> = fps.iter().map(|f| f.y).collect();
    states.push(fps[0].y + 0.01);
    for y in states {
        let exact = running_sensitivity(&p, &cfg, y, &Param::ALL).unwrap();
        let (value, d) = running_map_derivative(&p, &cfg, y).unwrap();
        assert_eq!((exact.value, exact.derivative), (value, d));
        for (param, dp) in Param::ALL.iter().zip(&exact.dp) {
            let u = unit(&p, *param);
            let f = |h: f64| {
                let q = param.with(&p, param.value(&p) + h * u).ok()?;
                running_map(&q, &reference_solver(), y).ok().map(|v| [v])
            };
            let (rid, err) = ridders_best(&f);
            let rid = rid[0] / u;
            let scale = dp.abs().max(1e-12);
            assert!(
                (dp - rid).abs() < 1e-6 * scale,
                "running y {y}: ∂R/∂{param} exact {dp} vs Ridders {rid} (error {:e})",
                err[0] / u
            );
        }
    }
}

#[test]
fn one_parameter_at_a_time_equals_all_at_once() {
    // The passes (state with up to two parameters, then two at a time) give
    // the same columns in any grouping and order.
    let p = common::a();
    let cfg = SolverConfig::default();
    let s = [0.004, 0.9712];
    let all = walking_sensitivity(&p, &cfg, s, &Param::ALL).unwrap();
    let reversed = [Param::Energy, Param::Stiffness, Param::Alpha0];
    let rev = walking_sensitivity(&p, &cfg, s, &reversed).unwrap();
    for (i, param) in Param::ALL.iter().enumerate() {
        let one = walking_sensitivity(&p, &cfg, s, &[*param]).unwrap();
        assert_eq!(one.jacobian, all.jacobian);
        for c in 0..2 {
            assert!((one.dp[0][c] - all.dp[i][c]).abs() <= 1e-14 * all.dp[i][c].abs().max(1.0));
            assert!((rev.dp[2 - i][c] - all.dp[i][c]).abs() <= 1e-14 * all.dp[i][c].abs().max(1.0));
        }
    }
    let none = walking_sensitivity(&p, &cfg, s, &[]).unwrap();
    assert!(none.dp.is_empty() && none.jacobian == all.jacobian);
    let y = 0.95;
    let r = common::running();
    let run_all = running_sensitivity(&r, &cfg, y, &Param::ALL).unwrap();
    let run_rev = running_sensitivity(&r, &cfg, y, &reversed).unwrap();
    for i in 0..3 {
        let d = (run_rev.dp[2 - i] - run_all.dp[i]).abs();
        assert!(d <= 1e-14 * run_all.dp[i].abs().max(1e-9), "{i}: {d:e}");
    }
    // Running: α0 enters only through the touchdown (the flight has no leg).
    assert!(run_all.dp[0] != 0.0 && run_all.dp[1] != 0.0 && run_all.dp[2] != 0.0);
}
