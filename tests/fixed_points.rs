//! Fixed points: the literature classes, convergence under tightened
//! tolerances, iteration against Newton, symmetry and dimensionless scaling.

mod common;

use bslip::model::maps::fixed_points::find_walking;
use bslip::model::maps::fixed_points::SearchConfig;
use bslip::model::maps::gait::Gait;
use bslip::model::maps::return_map::walking_map;
use bslip::model::maps::step::walking_step;
use bslip::model::plant::apex::WalkingApex;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::{ParamSpec, Params};
use bslip::model::studies::analysis::analyse;

fn apex_of(fp: &bslip::model::maps::fixed_points::FixedPoint) -> WalkingApex {
    WalkingApex {
        dx: fp.dx.unwrap(),
        y: fp.y,
    }
}

#[test]
fn literature_sets_land_in_their_classes() {
    let cfg = SolverConfig::default();
    // A: symmetric, double-peak vertical GRF.
    let fa = common::stable_walking(&common::a(), &cfg);
    let aa = analyse(&common::a(), &cfg, apex_of(&fa), 401)
        .unwrap()
        .summary;
    assert!(aa.symmetric && aa.peaks == 2, "A: {aa:?}");
    assert!((aa.peak_ratio - 1.0).abs() < 1e-6);
    // B: asymmetric, first peak higher, marginally stable.
    let fb = common::stable_walking(&common::b(), &cfg);
    let ab = analyse(&common::b(), &cfg, apex_of(&fb), 401)
        .unwrap()
        .summary;
    assert!(
        !ab.symmetric && ab.peaks == 2 && ab.peak_ratio > 1.1,
        "B: {ab:?}"
    );
    assert!(
        fb.max_abs_eigenvalue > 0.95 && fb.max_abs_eigenvalue < 1.0,
        "B: {fb:?}"
    );
    // C: symmetric and flat: a much smaller COM excursion and lower force peaks than A.
    let fc = common::stable_walking(&common::c(), &cfg);
    let pc = analyse(&common::c(), &cfg, apex_of(&fc), 401).unwrap();
    let pa = analyse(&common::a(), &cfg, apex_of(&fa), 401).unwrap();
    assert!(pc.summary.symmetric);
    assert!(
        pc.summary.vertical_excursion < 0.5 * aa.vertical_excursion,
        "C: {:?}",
        pc.summary
    );
    let peak = |v: &[f64]| v.iter().cloned().fold(f64::MIN, f64::max);
    assert!(peak(&pc.pattern.fy) < peak(&pa.pattern.fy) - 0.1);
    // All three walk at about the paper's 1.2 m/s.
    for s in [aa, ab, pc.summary] {
        assert!((1.0..1.3).contains(&s.speed), "{s:?}");
    }
}

#[test]
fn fixed_point_converges_as_tolerance_tightens() {
    // Without the step cap the tolerance alone sets the steps: the fixed
    // point and its |λ| converge to the 1e-14 reference as it tightens.
    let p = common::a();
    let uncapped = SolverConfig {
        max_step: 1.0,
        ..SolverConfig::default()
    };
    let at = |cfg: SolverConfig| common::stable_walking(&p, &cfg);
    let reference = at(uncapped.with_tol(1e-14));
    let distance = |f: &bslip::model::maps::fixed_points::FixedPoint| {
        (f.y - reference.y).abs() + (f.dx.unwrap() - reference.dx.unwrap()).abs()
    };
    let mut last = f64::INFINITY;
    for tol in [1e-9, 1e-10, 1e-12] {
        let f = at(uncapped.with_tol(tol));
        let err = distance(&f);
        assert!(err < last, "tol {tol}: {err:e}");
        last = err;
        let dl = (f.max_abs_eigenvalue - reference.max_abs_eigenvalue).abs();
        assert!(dl < 1e3 * tol, "tol {tol}: |λ| moved by {dl:e}");
    }
    assert!(last < 1e-11, "{last:e}");
    // The production settings (tolerance 1e-12, steps capped) agree with it too.
    let product = at(SolverConfig::default());
    assert!(distance(&product) < 1e-11, "{:e}", distance(&product));
    let dl = (product.max_abs_eigenvalue - reference.max_abs_eigenvalue).abs();
    assert!(dl < 1e-9, "{dl:e}");
}

#[test]
fn iteration_and_newton_agree_and_the_rate_is_the_eigenvalue() {
    let cfg = SolverConfig::default();
    for p in [common::c(), common::a()] {
        let fp = common::stable_walking(&p, &cfg);
        let star = [fp.dx.unwrap(), fp.y];
        // Start the paper's iteration a few mm away and let it run.
        let mut s = [star[0] + 0.005, star[1] + 0.003];
        let mut dist = Vec::new();
        for _ in 0..1500 {
            s = walking_map(&p, &cfg, s).unwrap();
            dist.push(((s[0] - star[0]).powi(2) + (s[1] - star[1]).powi(2)).sqrt());
            if dist.last().unwrap() < &1e-10 {
                break;
            }
        }
        assert!(
            *dist.last().unwrap() < 1e-9,
            "iteration ends {:e} from Newton's point",
            dist.last().unwrap()
        );
        // The mean contraction per step over a stretch of the approach is max |λ|.
        let (i, j) = (dist.len() / 4, dist.len() * 3 / 4);
        let rate = (dist[j] / dist[i]).powf(1.0 / (j - i) as f64);
        assert!(
            (rate - fp.max_abs_eigenvalue).abs() < 0.02,
            "rate {rate} vs |λ| {}",
            fp.max_abs_eigenvalue
        );
    }
}

#[test]
fn unstable_fixed_points_are_fixed_and_repel() {
    let p = common::a();
    let cfg = SolverConfig::default();
    let search = find_walking(&p, &cfg, &SearchConfig::default());
    let saddle = search
        .fixed_points
        .iter()
        .find(|f| !f.stable)
        .expect("A has an unstable fixed point too");
    let star = [saddle.dx.unwrap(), saddle.y];
    let image = walking_map(&p, &cfg, star).unwrap();
    assert!((image[0] - star[0]).abs() + (image[1] - star[1]).abs() < 1e-9);
    let mut s = [star[0] + 1e-6, star[1]];
    for _ in 0..25 {
        match walking_map(&p, &cfg, s) {
            Ok(v) => s = v,
            Err(_) => break,
        }
    }
    let d = ((s[0] - star[0]).powi(2) + (s[1] - star[1]).powi(2)).sqrt();
    assert!(d > 1e-4, "a perturbation of 1e-6 grew only to {d:e}");
    // Distinct points only.
    for (i, f) in search.fixed_points.iter().enumerate() {
        for g in &search.fixed_points[i + 1..] {
            let d = (f.dx.unwrap() - g.dx.unwrap()).abs() + (f.y - g.y).abs();
            assert!(d > 1e-7);
        }
    }
}

#[test]
fn symmetric_fixed_points_have_time_symmetric_stance() {
    let cfg = SolverConfig::default();
    for p in [common::a(), common::c()] {
        let fp = common::stable_walking(&p, &cfg);
        assert!(fp.dx.unwrap().abs() < 1e-8);
        let pat = analyse(&p, &cfg, apex_of(&fp), 201).unwrap().pattern;
        let n = pat.fy.len();
        for i in 0..n {
            let j = n - 1 - i;
            assert!((pat.fy[i] - pat.fy[j]).abs() < 1e-7, "Fy at {i}");
            assert!((pat.fx[i] + pat.fx[j]).abs() < 1e-7, "Fx at {i}");
            assert!((pat.dy[i] - pat.dy[j]).abs() < 1e-8, "dy at {i}");
            assert!((pat.d_ek_x[i] - pat.d_ek_x[j]).abs() < 1e-6, "Ekx at {i}");
        }
        let ds = &pat.double_support;
        assert!((ds[0].1 - (100.0 - ds[1].0)).abs() < 1e-6);
    }
}

#[test]
fn dimensionless_scaling_gives_the_same_fixed_point() {
    let cfg = SolverConfig::default();
    let base = common::a();
    let fb = common::stable_walking(&base, &cfg);
    let sb = walking_step(&base, &cfg, apex_of(&fb)).unwrap();
    for (m, l0, g) in [(60.0, 0.9, 9.81), (100.0, 1.3, 3.71), (1.0, 0.5, 24.8)] {
        let spec = ParamSpec {
            alpha0_deg: base.alpha0_deg(),
            stiffness: base.k_hat() * m * g / l0,
            energy: base.energy_hat() * m * g * l0,
            mass: m,
            leg_length: l0,
            gravity: g,
        };
        let p = Params::new(spec).unwrap();
        let f = common::stable_walking(&p, &cfg);
        assert_eq!(f.gait, Gait::Walking);
        assert!(
            (f.y / l0 - fb.y).abs() < 1e-8,
            "y*/l0 {} vs {}",
            f.y / l0,
            fb.y
        );
        assert!((f.dx.unwrap() / l0 - fb.dx.unwrap()).abs() < 1e-8);
        for (a, b) in f.eigenvalues.iter().zip(&fb.eigenvalues) {
            assert!(
                (a.re - b.re).abs() < 1e-5 && (a.im - b.im).abs() < 1e-5,
                "{a:?} vs {b:?}"
            );
        }
        // Time scales with sqrt(l0 / g).
        let s = walking_step(&p, &cfg, apex_of(&f)).unwrap();
        let ratio = s.duration() / sb.duration();
        assert!((ratio - (l0 / g / (1.0 / 9.81)).sqrt()).abs() < 1e-7);
    }
}

#[test]
fn running_literature_set_runs_stably_at_about_5_m_per_s() {
    let p = common::running();
    let cfg = SolverConfig::default();
    let fp = common::stable_running(&p, &cfg);
    assert_eq!(fp.gait, Gait::Running);
    assert!(fp.dx.is_none() && fp.eigenvalues.len() == 1);
    let a = bslip::model::studies::analysis::analyse_running(&p, &cfg, fp.y, 201).unwrap();
    assert_eq!(a.summary.peaks, 1);
    assert!(a.summary.symmetric);
    assert!((4.5..5.5).contains(&a.summary.speed), "{:?}", a.summary);
    assert!(a.pattern.double_support.is_empty());
}

#[test]
fn parameters_without_walking_give_an_empty_list() {
    let cfg = SolverConfig::default();
    // Very compliant legs at a flat angle: the walker cannot hold itself up.
    let p = Params::paper(60.0, 3_000.0, 816.0).unwrap();
    let s = find_walking(&p, &cfg, &SearchConfig::default());
    assert!(s.fixed_points.is_empty());
    assert_eq!(s.seed_outcomes.len(), 50);
}

/// The walking map's eigenvalue moduli at `s` from its Jacobian by Ridders'
/// differences (an independent check of the reported eigenvalues).
fn ridders_moduli(p: &Params, s: [f64; 2]) -> [f64; 2] {
    use bslip::model::maps::linalg::eigenvalues2;
    let cfg = SolverConfig::default();
    let mut jac = [[0.0; 2]; 2];
    for col in 0..2 {
        let f = |h: f64| {
            let mut v = s;
            v[col] += h;
            walking_map(p, &cfg, v).ok()
        };
        let (d, _) = common::ridders::ridders_best(&f);
        for row in 0..2 {
            jac[row][col] = d[row];
        }
    }
    let e = eigenvalues2(&jac);
    [e[0].abs(), e[1].abs()]
}

/// Near B's Neimark–Sacker curve at 816 J the search's 50 seeds miss the
/// stable asymmetric gait (its basin holds none of them). Newton from the
/// gait the search finds a little lower in α0 (`fixed_points_at`, the page's
/// start from the parameters before, `bslip fixed-points --dx --y`) finds
/// it; a fixed point and stable by the map itself: its residual, Ridders'
/// eigenvalues, and a disturbance that dies out when the map is iterated.
#[test]
fn a_start_finds_the_stable_gait_the_search_misses_near_a_neimark_sacker_curve() {
    use bslip::model::maps::fixed_points::FoundBy;
    use bslip::model::maps::gait::Gait;
    use bslip::model::maps::gait::GaitChoice;
    use bslip::model::studies::basin::attractors_from;
    use bslip::model::studies::scan::{
        fixed_points_at, scan_cell, CellSource, Guess, ScanMethod, ScanSettings,
    };
    let cfg = SolverConfig::default();
    let at = |alpha: f64, k: f64| Params::paper(alpha, k, 816.0).unwrap();
    let settings = ScanSettings::new(GaitChoice::Walking);
    // (α0 where the search finds B, α0 where it does not, k)
    for (from, to, k) in [
        (67.25, 67.75, 6750.0),
        (68.0, 68.5, 7000.0),
        (69.75, 70.0, 8000.0),
    ] {
        let start = common::stable_walking(&at(from, k), &cfg);
        let p = at(to, k);
        let search = find_walking(&p, &cfg, &SearchConfig::default()).fixed_points;
        assert!(
            search.iter().all(|f| !f.stable),
            "{to}°, {k} N/m: the search finds a stable gait"
        );
        let guess = Guess {
            walking: vec![[start.dx.unwrap(), start.y]],
            running: Vec::new(),
        };
        let reports = fixed_points_at(&p, &settings, &guess);
        assert_eq!(
            reports.len(),
            search.len() + 1,
            "{to}°: the search's points and one more"
        );
        let fp = reports
            .iter()
            .map(|r| &r.fixed_point)
            .find(|f| f.stable)
            .unwrap_or_else(|| panic!("{to}°, {k} N/m: no stable gait from the start"));
        assert_eq!(fp.found_by, FoundBy::NewtonFromGuess);
        let s = [fp.dx.unwrap(), fp.y];
        // A fixed point of the map at a tighter tolerance.
        let fine = SolverConfig::default().with_tol(1e-13);
        let r = walking_map(&p, &fine, s).unwrap();
        let residual = (r[0] - s[0]).hypot(r[1] - s[1]);
        assert!(residual < 1e-9, "{to}°: residual {residual:e}");
        // Its eigenvalues by Ridders' differences.
        let m = ridders_moduli(&p, s);
        let max = m[0].max(m[1]);
        assert!(max < 1.0, "{to}°: |λ| by differences {max}");
        assert!(
            (max - fp.max_abs_eigenvalue).abs() < 1e-5,
            "{to}°: |λ| {max} against {}",
            fp.max_abs_eigenvalue
        );
        // A disturbance of 1e-5 l0 shrinks under the map itself.
        let mut x = [s[0] + 1e-5, s[1] - 1e-5];
        let d0 = 1e-5 * 2f64.sqrt();
        for _ in 0..400 {
            x = walking_map(&p, &cfg, x).unwrap();
        }
        let d = (x[0] - s[0]).hypot(x[1] - s[1]);
        assert!(d < 0.5 * d0, "{to}°: after 400 steps {d:e} from {d0:e}");
        // Two starts that lead to it give it once.
        let twice = Guess {
            walking: vec![guess.walking[0], [s[0] + 1e-4, s[1] - 1e-4]],
            running: Vec::new(),
        };
        assert_eq!(
            fixed_points_at(&p, &settings, &twice).len(),
            reports.len(),
            "{to}°: two starts, one gait"
        );
        // A cell, the point and the basin's attractors follow one rule.
        let cell = scan_cell(&p, &settings, &twice);
        assert_eq!((cell.dx, cell.y), (fp.dx, Some(fp.y)), "{to}°: the cell");
        assert_eq!(cell.found_by, CellSource::Continuation);
        let attractors = attractors_from(&p, &cfg, Gait::Walking, &twice);
        assert_eq!(
            attractors,
            vec![fp.clone()],
            "{to}°: the basin's attractors"
        );
        // The full search alone ignores the start.
        let full = ScanSettings {
            method: ScanMethod::FullSearch,
            ..settings
        };
        assert!(fixed_points_at(&p, &full, &guess)
            .iter()
            .all(|r| !r.fixed_point.stable));
    }
    // Where the search finds a stable gait, a start changes nothing.
    let a = common::a();
    let far = Guess {
        walking: vec![[0.1, 0.985]],
        running: Vec::new(),
    };
    let with = fixed_points_at(&a, &settings, &far);
    let without = fixed_points_at(&a, &settings, &Guess::default());
    assert_eq!(with, without);
    assert!(with.iter().any(|r| r.fixed_point.stable));
}
