//! The exact return-map derivatives (variational equations, `model::variational`)
//! against an independent method: Ridders' extrapolation of central
//! differences with its own error estimate, on the map itself at a tighter
//! tolerance. And the regression cases of issue #7, each checked by the
//! exact Jacobian, by the differences and by iterating the map.

mod common;

use common::ridders::ridders_best;

use bslip::model::maps::fixed_points::{find_running, find_walking};
use bslip::model::maps::fixed_points::{polish_walking, FixedPoint, SearchConfig};
use bslip::model::maps::linalg::{eigenvalues2, Complex, Mat2};
use bslip::model::maps::return_map::{
    running_map, running_map_derivative, walking_map, walking_map_jacobian,
};
use bslip::model::plant::apex::WalkingApex;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::Params;
use bslip::model::studies::analysis::analyse;

/// The walking map's Jacobian by Ridders' method, columns Δx and y, with
/// the largest error estimate.
fn ridders_jacobian(p: &Params, cfg: &SolverConfig, s: [f64; 2]) -> (Mat2, f64) {
    let mut jac = [[0.0; 2]; 2];
    let mut worst: f64 = 0.0;
    for col in 0..2 {
        let f = |h: f64| {
            let mut v = s;
            v[col] += h;
            walking_map(p, cfg, v).ok()
        };
        let (d, err) = ridders_best(&f);
        for row in 0..2 {
            jac[row][col] = d[row];
            worst = worst.max(err[row]);
        }
    }
    (jac, worst)
}

/// The tighter solver of the differences (their noise is tol / h).
fn reference_solver() -> SolverConfig {
    SolverConfig::default().with_tol(1e-14)
}

/// The largest distance between the eigenvalues of two 2×2 matrices, paired
/// the closer way.
fn eigen_distance(a: &Mat2, b: &Mat2) -> f64 {
    let (ea, eb) = (eigenvalues2(a), eigenvalues2(b));
    let d = |x: Complex, y: Complex| (x.re - y.re).hypot(x.im - y.im);
    let straight = d(ea[0], eb[0]).max(d(ea[1], eb[1]));
    let crossed = d(ea[0], eb[1]).max(d(ea[1], eb[0]));
    straight.min(crossed)
}

/// The condition number of the eigenvalue `l` of `m`: ‖x‖ ‖y‖ / |yᵀ x| for
/// its right and left eigenvectors x, y (how much an error in `m` moves `l`).
fn eigen_condition(m: &Mat2, l: Complex) -> f64 {
    type C = (f64, f64);
    let mul = |a: C, b: C| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let norm =
        |v: [C; 2]| (v[0].0.powi(2) + v[0].1.powi(2) + v[1].0.powi(2) + v[1].1.powi(2)).sqrt();
    let (a, b, c) = (m[0][0], m[0][1], m[1][0]);
    let la = (l.re - a, l.im);
    // (J − λ) x = 0 with x = (b, λ − a); (Jᵀ − λ) y = 0 with y = (c, λ − a).
    let x = [(b, 0.0), la];
    let y = [(c, 0.0), la];
    let ytx = {
        let (p, q) = (mul(y[0], x[0]), mul(y[1], x[1]));
        (p.0 + q.0, p.1 + q.1)
    };
    norm(x) * norm(y) / ytx.0.hypot(ytx.1)
}

/// Checks the exact Jacobian of the product at `s` against Ridders'. Entries
/// agree to 1e-7 of the largest; eigenvalues to 1e-7 (relative to |λ| where
/// it exceeds 1), or, where the eigenvalues are ill-conditioned, to 1e-5 and
/// with the exact eigenvalues converged under a tighter tolerance.
/// Returns the exact Jacobian and whether the 1e-7 bar itself was met.
fn check_walking(p: &Params, s: [f64; 2], what: &str) -> (Mat2, bool) {
    let (_, exact) = walking_map_jacobian(p, &SolverConfig::default(), s).unwrap();
    let (ridders, err) = ridders_jacobian(p, &reference_solver(), s);
    let scale = exact.iter().flatten().fold(1.0f64, |m, v| m.max(v.abs()));
    assert!(
        err < 1e-6 * scale,
        "{what}: Ridders' error estimate {err:e}"
    );
    for r in 0..2 {
        for c in 0..2 {
            let diff = (exact[r][c] - ridders[r][c]).abs();
            assert!(
                diff < 1e-7 * scale,
                "{what}: J[{r}][{c}] exact {} vs Ridders {} (error estimate {err:e})",
                exact[r][c],
                ridders[r][c]
            );
        }
    }
    let de = eigen_distance(&exact, &ridders);
    let lead = eigenvalues2(&exact)[0];
    let bar = 1e-7 * lead.abs().max(1.0);
    let kappa = eigenvalues2(&exact)
        .iter()
        .map(|l| eigen_condition(&exact, *l))
        .fold(1.0f64, f64::max);
    if de < bar {
        return (exact, true);
    }
    // Where the eigenvalues are ill-conditioned (a condition number of
    // hundreds: entries of about 280 around eigenvalues of about 1), the
    // differences' noise times the condition number exceeds 1e-7; the
    // exact eigenvalues must then still agree with the differences to what
    // that allows, and converge as the tolerance tightens.
    assert!(
        kappa > 50.0 && de < 1e-5 * lead.abs().max(1.0),
        "{what}: eigenvalues differ by {de:e} (condition {kappa:.1}, Ridders error {err:e})"
    );
    let (_, tight) = walking_map_jacobian(p, &reference_solver(), s).unwrap();
    let drift = eigen_distance(&exact, &tight);
    assert!(
        drift < 1e-8 * lead.abs().max(1.0),
        "{what}: the exact eigenvalues move by {drift:e} from tolerance 1e-12 to 1e-14"
    );
    (exact, false)
}

fn apex(fp: &FixedPoint) -> [f64; 2] {
    [fp.dx.unwrap(), fp.y]
}

#[test]
fn exact_jacobian_equals_extrapolated_differences_at_a_b_and_c() {
    let cfg = SolverConfig::default();
    for (name, p) in [("A", common::a()), ("B", common::b()), ("C", common::c())] {
        let fps = find_walking(&p, &cfg, &SearchConfig::default()).fixed_points;
        // A stable gait at each, and another (an unstable one) besides.
        assert!(
            fps.len() >= 2 && fps.iter().any(|f| f.stable),
            "{name}: {} fixed points",
            fps.len()
        );
        for fp in fps {
            let (jac, strict) = check_walking(&p, apex(&fp), name);
            assert!(strict, "{name}: the 1e-7 bar");
            // The reported eigenvalues are those of this Jacobian.
            let e = eigenvalues2(&jac);
            assert!((e[0].abs().max(e[1].abs()) - fp.max_abs_eigenvalue).abs() < 1e-12);
        }
    }
}

#[test]
fn exact_jacobian_equals_extrapolated_differences_off_the_fixed_points() {
    // The map's derivative anywhere, not only at fixed points: a few apex
    // states around A and C, ahead of and behind the foot.
    for (p, y) in [(common::a(), 0.9708), (common::c(), 0.9768)] {
        for (dx, dy) in [(0.0, 0.0), (0.01, -0.002), (-0.015, 0.003), (0.02, 0.004)] {
            let (_, strict) = check_walking(&p, [dx, y + dy], "off the fixed point");
            assert!(strict);
        }
    }
}

#[test]
fn exact_jacobian_equals_extrapolated_differences_at_multi_peak_fixed_points() {
    // Multi-peak walking at 780 J, where the map is strongly curved and a
    // difference step of 1e-4 m was off by up to 0.3 in |λ| (issue #7).
    let cfg = SolverConfig::default();
    let cells = [
        (72.0, 32_000.0),
        (74.0, 43_000.0),
        (72.0, 15_000.0),
        (70.0, 20_000.0),
        (75.0, 25_000.0),
        (68.0, 10_000.0),
    ];
    let (mut checked, mut strict) = (0, 0);
    for (alpha, k) in cells {
        let p = Params::paper(alpha, k, 780.0).unwrap();
        for fp in find_walking(&p, &cfg, &SearchConfig::default()).fixed_points {
            let s = apex(&fp);
            let peaks = analyse(&p, &cfg, WalkingApex { dx: s[0], y: s[1] }, 201)
                .map(|a| a.summary.peaks)
                .unwrap_or(0);
            if peaks >= 3 {
                let what = format!("{alpha} deg, {k} N/m, {peaks} peaks");
                strict += check_walking(&p, s, &what).1 as usize;
                checked += 1;
            }
        }
    }
    assert!(checked >= 10, "only {checked} multi-peak fixed points");
    // At least ten meet the 1e-7 bar itself (the others are ill-conditioned).
    eprintln!("multi-peak: {strict} of {checked} within 1e-7");
    assert!(strict >= 10, "{strict} of {checked} within 1e-7");
}

#[test]
fn exact_running_derivative_equals_extrapolated_differences() {
    let cases = [
        (common::running(), None),
        // The fixed point just above touchdown height (issue #7).
        (
            Params::paper(67.067, 19_038.2, 2188.33).unwrap(),
            Some(0.927),
        ),
    ];
    for (p, near) in cases {
        let fps = find_running(&p, &SolverConfig::default(), &SearchConfig::default()).fixed_points;
        assert!(!fps.is_empty());
        if let Some(y) = near {
            assert!(
                fps.iter().any(|f| (f.y - y).abs() < 1e-3),
                "no running fixed point near {y}: {fps:?}"
            );
        }
        for fp in fps {
            let (_, exact) = running_map_derivative(&p, &SolverConfig::default(), fp.y).unwrap();
            let f = |h: f64| {
                running_map(&p, &reference_solver(), fp.y + h)
                    .ok()
                    .map(|v| [v])
            };
            let (d, err) = ridders_best(&f);
            assert!(
                (exact - d[0]).abs() < 1e-7 * exact.abs().max(1.0),
                "y* = {}: exact {exact} vs Ridders {} ({:e})",
                fp.y,
                d[0],
                err[0]
            );
            assert!((fp.max_abs_eigenvalue - exact.abs()).abs() < 1e-12);
        }
    }
}

/// The distance of `s` from `star` after `n` steps of the walking map, or
/// `None` if a step failed.
fn distance_after(p: &Params, star: [f64; 2], mut s: [f64; 2], n: usize) -> Option<f64> {
    for _ in 0..n {
        s = walking_map(p, &SolverConfig::default(), s).ok()?;
    }
    Some((s[0] - star[0]).hypot(s[1] - star[1]))
}

#[test]
fn regression_72_deg_32_kn_780_j_six_peaks_is_unstable() {
    // Reported stable (|λ|max 0.9941) with the 1e-4 m difference step; an
    // independent model and small steps give 1.327 (issue #7).
    let p = Params::paper(72.0, 32_000.0, 780.0).unwrap();
    let cfg = SolverConfig::default();
    let fp = polish_walking(&p, &cfg, &SearchConfig::default(), [-0.171473, 0.976405])
        .expect("a fixed point at (-0.171473, 0.976405)");
    let fp = &fp;
    assert!((fp.dx.unwrap() + 0.171473).abs() < 1e-6 && (fp.y - 0.976405).abs() < 1e-6);
    assert!(!fp.stable, "{fp:?}");
    // Wherever the search finds it, it says the same.
    for f in find_walking(&p, &cfg, &SearchConfig::default()).fixed_points {
        if (f.dx.unwrap() - fp.dx.unwrap()).hypot(f.y - fp.y) < 1e-7 {
            assert!(!f.stable && (f.max_abs_eigenvalue - fp.max_abs_eigenvalue).abs() < 1e-9);
        }
    }
    let (jac, _) = check_walking(&p, apex(fp), "72/32000/780");
    let e = eigenvalues2(&jac);
    assert!(e[0].abs() > 1.3 && e[0].abs() < 1.35, "{e:?}");
    // Iteration: a 1e-7 m push along the unstable eigenvector grows by
    // about |λ| per step.
    let l = e[0].re;
    let v = [jac[0][1], l - jac[0][0]];
    let n = v[0].hypot(v[1]);
    let eps = 1e-7;
    let star = apex(fp);
    let start = [star[0] + eps * v[0] / n, star[1] + eps * v[1] / n];
    let d10 = distance_after(&p, star, start, 10).unwrap();
    let rate = (d10 / eps).powf(0.1);
    assert!(
        (rate - l.abs()).abs() < 0.02,
        "growth {rate} per step vs |λ| {}",
        l.abs()
    );
}

#[test]
fn regression_74_deg_43_kn_780_j_is_stable() {
    // The opposite mistake: 1.072 reported, about 0.79 true (issue #7).
    let p = Params::paper(74.0, 43_000.0, 780.0).unwrap();
    let fps = find_walking(&p, &SolverConfig::default(), &SearchConfig::default()).fixed_points;
    let stable: Vec<&FixedPoint> = fps.iter().filter(|f| f.stable).collect();
    assert!(!stable.is_empty());
    let best = stable
        .iter()
        .min_by(|a, b| a.max_abs_eigenvalue.total_cmp(&b.max_abs_eigenvalue))
        .unwrap();
    assert!((best.max_abs_eigenvalue - 0.79).abs() < 0.01, "{best:?}");
    check_walking(&p, apex(best), "74/43000/780");
    // Iteration from 0.01 mm away comes back (the basin is narrow).
    let star = apex(best);
    let d0 = 1e-5;
    let d = distance_after(&p, star, [star[0] + d0, star[1]], 60).unwrap();
    assert!(d < d0 * best.max_abs_eigenvalue.powi(30), "{d:e}");
}

#[test]
fn regression_72_deg_15_kn_780_j_has_stable_four_peak_walking() {
    // `bslip scan` said none here; the full search finds stable 4-peak
    // walking with |λ| about 0.981 (issue #7).
    let p = Params::paper(72.0, 15_000.0, 780.0).unwrap();
    let cfg = SolverConfig::default();
    let fp = common::stable_walking(&p, &cfg);
    assert!((fp.max_abs_eigenvalue - 0.981).abs() < 0.002, "{fp:?}");
    let s = apex(&fp);
    let peaks = analyse(&p, &cfg, WalkingApex { dx: s[0], y: s[1] }, 201)
        .unwrap()
        .summary
        .peaks;
    assert_eq!(peaks, 4);
    check_walking(&p, s, "72/15000/780");
    // The iteration converges back at the rate of |λ|.
    let d0 = 1e-4;
    let d = distance_after(&p, s, [s[0], s[1] + d0], 200).unwrap();
    let rate = (d / d0).powf(1.0 / 200.0);
    assert!(
        rate < 1.0 && (rate - fp.max_abs_eigenvalue).abs() < 0.01,
        "{rate}"
    );
}

#[test]
fn regression_running_fixed_point_just_above_touchdown() {
    // An unstable running fixed point at y ≈ 0.926946 m, between y_TD =
    // 0.92096 m and the first seed above it (issue #7).
    let p = Params::paper(67.067, 19_038.2, 2188.33).unwrap();
    let cfg = SolverConfig::default();
    let fps = find_running(&p, &cfg, &SearchConfig::default()).fixed_points;
    let fp = fps
        .iter()
        .find(|f| (f.y - 0.926946).abs() < 1e-5)
        .unwrap_or_else(|| panic!("{fps:?}"));
    assert!(!fp.stable);
    assert!(fp.y > p.touchdown_height());
    // A fixed point of the map itself.
    let r = running_map(&p, &cfg, fp.y).unwrap();
    assert!((r - fp.y).abs() < 1e-10);
    // A small offset grows by about |λ| per step.
    let eps = 1e-8;
    let mut y = fp.y + eps;
    for _ in 0..8 {
        y = running_map(&p, &cfg, y).unwrap();
    }
    let rate = ((y - fp.y).abs() / eps).powf(1.0 / 8.0);
    assert!((rate - fp.max_abs_eigenvalue).abs() < 0.02, "{rate}");
}

#[test]
fn a_push_along_a_real_eigenvector_comes_back_scaled_by_its_eigenvalue() {
    // R(s* + ε v) − s* ≈ λ ε v for each real eigenpair (λ, v) and small ε:
    // the reported eigenvectors are the map's own directions.
    let cfg = SolverConfig::default();
    let cases = [
        (common::a(), None),
        (
            Params::paper(72.0, 32_000.0, 780.0).unwrap(),
            Some([-0.171473, 0.976405]),
        ),
    ];
    let mut checked = 0;
    for (p, guess) in cases {
        let fps = match guess {
            Some(g) => vec![polish_walking(&p, &cfg, &SearchConfig::default(), g).unwrap()],
            None => find_walking(&p, &cfg, &SearchConfig::default()).fixed_points,
        };
        for fp in fps {
            let star = apex(&fp);
            for (l, v) in fp.eigenvalues.iter().zip(&fp.eigenvectors) {
                if l.im != 0.0 {
                    continue;
                }
                assert!(v.iter().all(|c| c.im == 0.0), "{v:?}");
                let eps = 1e-6;
                let s = [star[0] + eps * v[0].re, star[1] + eps * v[1].re];
                let r = walking_map(&p, &cfg, s).unwrap();
                for i in 0..2 {
                    let got = r[i] - star[i];
                    let want = l.re * eps * v[i].re;
                    assert!(
                        (got - want).abs() < 1e-3 * eps * l.re.abs().max(1.0),
                        "λ {}: component {i}: {got:e} vs {want:e}",
                        l.re
                    );
                }
                checked += 1;
            }
        }
    }
    assert!(checked >= 4, "{checked} real eigenpairs");
}
