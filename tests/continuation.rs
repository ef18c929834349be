//! One-parameter continuation (`model::studies::continuation`) checked by
//! independent means: every located change against the fixed point's own
//! eigenvalues from the fixed-point search's Newton and exact Jacobian
//! (`maps::fixed_points`), and against the stability found on either side;
//! the branch against `find_walking` at the same parameters; the
//! period-two gait by iterating the map itself.

mod common;

use bslip::model::maps::fixed_points::find_walking;
use bslip::model::maps::fixed_points::{
    polish_running, polish_walking, walking_fixed_point, FixedPoint, FoundBy, SearchConfig,
};
use bslip::model::maps::gait::Gait;
use bslip::model::maps::linalg::Complex;
use bslip::model::maps::param::Param;
use bslip::model::maps::return_map::{running_map, walking_map};
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::Params;
use bslip::model::studies::continuation::{
    period_two_branch, sentence, Branch, BranchStop, Change, ChangeKind, Continuation,
    ContinuationConfig, ContinuationError, Orbit, Period, Start,
};

fn branch(p: &Params, gait: Gait, state: [f64; 2], param: Param, to: f64) -> Branch {
    let start = Start {
        params: *p,
        gait,
        period: Period::One,
        state,
        param,
        to,
    };
    Continuation::new(&start, &ContinuationConfig::default())
        .unwrap_or_else(|e| panic!("{e}"))
        .run()
}

/// The branches whose changes are checked: A in k and α (both ways), B's
/// asymmetric gait in α, C in k, spring–mass running in α and k, and the
/// stable 4-peak gait at 72°, 15 kN/m, 780 J in k.
fn branches() -> Vec<(String, Branch)> {
    let cfg = SolverConfig::default();
    let mut out = Vec::new();
    let walking =
        |name: &str, p: Params, cases: &[(Param, f64)], out: &mut Vec<(String, Branch)>| {
            let fp = common::stable_walking(&p, &cfg);
            for (param, to) in cases {
                let b = branch(&p, Gait::Walking, [fp.dx.unwrap(), fp.y], *param, *to);
                out.push((format!("{name} {param} to {to}"), b));
            }
        };
    walking(
        "A",
        common::a(),
        &[
            (Param::Stiffness, 30_000.0),
            (Param::Stiffness, 5000.0),
            (Param::Alpha0, 75.0),
            (Param::Alpha0, 60.0),
        ],
        &mut out,
    );
    walking(
        "B",
        common::b(),
        &[(Param::Alpha0, 76.0), (Param::Alpha0, 68.0)],
        &mut out,
    );
    walking(
        "C",
        common::c(),
        &[(Param::Stiffness, 30_000.0), (Param::Stiffness, 15_000.0)],
        &mut out,
    );
    walking(
        "72/15000/780",
        Params::paper(72.0, 15_000.0, 780.0).unwrap(),
        &[(Param::Stiffness, 20_000.0), (Param::Stiffness, 10_000.0)],
        &mut out,
    );
    let r = common::running();
    let fp = common::stable_running(&r, &cfg);
    for (param, to) in [
        (Param::Alpha0, 75.0),
        (Param::Alpha0, 60.0),
        (Param::Stiffness, 10_000.0),
    ] {
        let b = branch(&r, Gait::Running, [0.0, fp.y], param, to);
        out.push((format!("running {param} to {to}"), b));
    }
    out
}

/// The parameters of a change, moved by `delta` (scaled units: 1e-4 is
/// 1e-4° of α0, 0.1 N/m of k, 1e-3 J of Es).
fn moved(c: &Change, delta: f64) -> Params {
    let p = Params::new(c.params).unwrap();
    let unit = bslip::model::studies::continuation::scale(c.param, &c.params.body());
    c.param.with(&p, c.value + delta * unit).unwrap()
}

/// The fixed point near `s` at `p` by the search's Newton (`polish_*`).
fn polish(p: &Params, gait: Gait, s: [f64; 2]) -> Option<FixedPoint> {
    let (cfg, opts) = (SolverConfig::default(), SearchConfig::default());
    match gait {
        Gait::Walking => polish_walking(p, &cfg, &opts, s),
        Gait::Running => polish_running(p, &cfg, &opts, s[1]),
    }
}

fn nearest(eig: &[Complex], target: Complex) -> Complex {
    *eig.iter()
        .min_by(|a, b| {
            let d = |l: &Complex| (l.re - target.re).hypot(l.im - target.im);
            d(a).total_cmp(&d(b))
        })
        .unwrap()
}

#[test]
fn every_located_change_meets_its_condition_on_the_fixed_points_own_eigenvalues() {
    let cfg = SolverConfig::default();
    let mut checked = std::collections::BTreeMap::new();
    for (name, b) in branches() {
        for c in &b.changes {
            let what = format!("{name}: {} at {}", c.kind.code(), c.value);
            if matches!(c.kind, ChangeKind::BranchEnd { .. }) {
                continue; // tests/branch_end.rs
            }
            let p = Params::new(c.params).unwrap();
            let s = [c.dx.unwrap_or(0.0), c.y];
            // The fixed point there, by the search's own means: Newton where
            // J − I is regular; where it is singular (an eigenvalue at +1)
            // Newton converges slowly, so the exact Jacobian at the located
            // state, which must be a fixed point to 1e-9.
            let fp = match c.kind {
                ChangeKind::NeimarkSacker { .. } | ChangeKind::PeriodDoubling => {
                    let fp =
                        polish(&p, c.gait, s).unwrap_or_else(|| panic!("{what}: no fixed point"));
                    let d = (fp.dx.unwrap_or(0.0) - s[0]).hypot(fp.y - s[1]);
                    assert!(d < 1e-8, "{what}: Newton lands {d:e} away");
                    fp
                }
                ChangeKind::Fold | ChangeKind::Pitchfork if c.gait == Gait::Walking => {
                    let r = walking_map(&p, &cfg, s).unwrap();
                    let res = (r[0] - s[0]).hypot(r[1] - s[1]);
                    assert!(res < 1e-9, "{what}: residual {res:e}");
                    walking_fixed_point(&p, &cfg, s, res, FoundBy::NewtonFromGuess).unwrap()
                }
                ChangeKind::Fold | ChangeKind::Pitchfork => {
                    let r = running_map(&p, &cfg, s[1]).unwrap();
                    assert!((r - s[1]).abs() < 1e-9, "{what}");
                    polish(&p, c.gait, s).unwrap_or_else(|| panic!("{what}"))
                }
                ChangeKind::BranchEnd { .. } => continue,
            };
            let (target, bar) = match c.kind {
                ChangeKind::PeriodDoubling => (Complex { re: -1.0, im: 0.0 }, 1e-7),
                _ => (Complex { re: 1.0, im: 0.0 }, 1e-7),
            };
            match c.kind {
                ChangeKind::NeimarkSacker { angle_deg } => {
                    for l in &fp.eigenvalues {
                        assert!(l.im != 0.0, "{what}: a real pair {:?}", fp.eigenvalues);
                        assert!((l.abs() - 1.0).abs() < bar, "{what}: |λ| = {}", l.abs());
                    }
                    let turn = fp.eigenvalues[0]
                        .im
                        .atan2(fp.eigenvalues[0].re)
                        .abs()
                        .to_degrees();
                    assert!(
                        (turn - angle_deg).abs() < 1e-5,
                        "{what}: angle {turn} vs {angle_deg}"
                    );
                }
                _ => {
                    let l = nearest(&fp.eigenvalues, target);
                    assert!(
                        l.im == 0.0 && (l.re - target.re).abs() < bar,
                        "{what}: λ = {l:?} ({:?})",
                        fp.eigenvalues
                    );
                }
            }
            // Either side: stable on one and not on the other, as the change says.
            let delta = 1e-4;
            let side = |sign: f64| {
                let q = moved(c, sign * c.direction * delta);
                let starts = [s, [s[0] + 1e-5, s[1]], [s[0] - 1e-5, s[1]]];
                let fps: Vec<FixedPoint> = starts
                    .iter()
                    .filter_map(|st| polish(&q, c.gait, *st))
                    .collect();
                // The branch's own fixed point: the symmetric one on a
                // symmetric branch, else the nearest one.
                fps.into_iter()
                    .filter(|f| !c.symmetric || f.dx.unwrap_or(0.0).abs() < 1e-6)
                    .min_by(|a, b| {
                        let d = |f: &FixedPoint| (f.dx.unwrap_or(0.0) - s[0]).hypot(f.y - s[1]);
                        d(a).total_cmp(&d(b))
                    })
            };
            match c.kind {
                ChangeKind::Fold => {
                    let before = side(-1.0);
                    assert!(before.is_some(), "{what}: no fixed point before the fold");
                    assert!(
                        side(1.0).is_none_or(|f| {
                            (f.dx.unwrap_or(0.0) - s[0]).hypot(f.y - s[1]) > 1e-4
                        }),
                        "{what}: a fixed point past the fold"
                    );
                }
                ChangeKind::Pitchfork if !c.symmetric => {
                    // Relocated on the symmetric branch: the crossing's
                    // other branch is checked from the symmetric side.
                }
                _ => {
                    let (before, after) = (
                        side(-1.0).unwrap_or_else(|| panic!("{what}: none before")),
                        side(1.0).unwrap_or_else(|| panic!("{what}: none after")),
                    );
                    assert_eq!(before.stable, c.stable_before, "{what}: before {before:?}");
                    assert_eq!(after.stable, c.stable_after, "{what}: after {after:?}");
                    // The eigenvalue crosses: on either side of −1 for a
                    // period doubling, of the unit circle for the complex
                    // pair (also where both sides are unstable, so that
                    // the stability alone does not tell).
                    let across = |f: &FixedPoint| match c.kind {
                        ChangeKind::PeriodDoubling => {
                            let l = nearest(&f.eigenvalues, target);
                            (l.im == 0.0).then_some(l.re + 1.0)
                        }
                        ChangeKind::NeimarkSacker { .. } => f
                            .eigenvalues
                            .iter()
                            .find(|l| l.im != 0.0)
                            .map(|l| l.abs() - 1.0),
                        _ => Some(0.0),
                    };
                    if matches!(
                        c.kind,
                        ChangeKind::PeriodDoubling | ChangeKind::NeimarkSacker { .. }
                    ) {
                        let (b, a) = (across(&before), across(&after));
                        assert!(
                            b.zip(a).is_some_and(|(b, a)| b * a < 0.0),
                            "{what}: not across: {:?} before, {:?} after",
                            before.eigenvalues,
                            after.eigenvalues
                        );
                    }
                }
            }
            if c.stable_before == c.stable_after {
                *checked.entry("unstable on both sides").or_insert(0) += 1;
            }
            *checked.entry(c.kind.code()).or_insert(0) += 1;
        }
    }
    eprintln!("changes checked: {checked:?}");
    for kind in [
        "neimark_sacker",
        "pitchfork",
        "period_doubling",
        "fold",
        "unstable on both sides",
    ] {
        assert!(
            checked.get(kind).copied().unwrap_or(0) >= 1,
            "no {kind}: {checked:?}"
        );
    }
}

#[test]
fn the_branch_of_a_in_k_passes_the_fixed_points_that_the_search_finds() {
    let cfg = SolverConfig::default();
    let a = common::a();
    let fp = common::stable_walking(&a, &cfg);
    let mut compared = 0;
    for to in [30_000.0, 5000.0] {
        let b = branch(&a, Gait::Walking, [0.0, fp.y], Param::Stiffness, to);
        assert_eq!(b.orbit, Orbit::SymmetricWalking);
        for pt in b.points.iter().step_by(3) {
            let p = Param::Stiffness.with(&a, pt.value).unwrap();
            let found = find_walking(&p, &cfg, &SearchConfig::default()).fixed_points;
            let near = found.iter().min_by(|x, y| {
                let d = |f: &FixedPoint| (f.dx.unwrap() - pt.dx.unwrap()).hypot(f.y - pt.y);
                d(x).total_cmp(&d(y))
            });
            // The search finds every branch point that attracts or is
            // not far from it (|λ|max < 1.5); it must be the same point.
            if pt.max_abs_eigenvalue < 1.5 {
                let f = near.unwrap_or_else(|| panic!("k = {}: the search finds none", pt.value));
                let d = (f.dx.unwrap() - pt.dx.unwrap()).hypot(f.y - pt.y);
                assert!(d < 1e-9, "k = {}: {d:e} from the search's {f:?}", pt.value);
                assert!((f.max_abs_eigenvalue - pt.max_abs_eigenvalue).abs() < 1e-7);
                assert_eq!(f.stable, pt.stable);
                compared += 1;
            }
        }
    }
    assert!(compared >= 10, "{compared}");
}

#[test]
fn the_asymmetric_gait_of_a_becomes_b_through_the_symmetric_one_and_has_no_mirror() {
    // A's unstable asymmetric gait (Δx* < 0) followed in α0 reaches B's
    // stable one (Δx* > 0): it crosses Δx = 0 at the branch point where it
    // and the symmetric gait exchange stability (a transcritical crossing,
    // not a mirror pair: the map has no x → −x symmetry).
    let cfg = SolverConfig::default();
    let a = common::a();
    let asym = find_walking(&a, &cfg, &SearchConfig::default())
        .fixed_points
        .into_iter()
        .find(|f| f.dx.unwrap() < -1e-3)
        .unwrap();
    let b = branch(
        &a,
        Gait::Walking,
        [asym.dx.unwrap(), asym.y],
        Param::Alpha0,
        73.0,
    );
    assert_eq!(
        (b.orbit, b.stop),
        (Orbit::Walking, Some(BranchStop::Reached))
    );
    let crossing: Vec<&Change> = b
        .changes
        .iter()
        .filter(|c| c.kind == ChangeKind::Pitchfork)
        .collect();
    assert_eq!(crossing.len(), 1, "{:?}", b.changes);
    let c = crossing[0];
    assert!(!c.stable_before && c.stable_after && c.dx == Some(0.0));
    let last = b.points.last().unwrap();
    assert!((last.value - 73.0).abs() < 1e-12);
    let bfp = common::stable_walking(&common::b(), &cfg);
    let d = (last.dx.unwrap() - bfp.dx.unwrap()).hypot(last.y - bfp.y);
    assert!(d < 1e-9, "{d:e}");
    // Δx* changes sign once, at the crossing.
    let signs: Vec<bool> = b.points.iter().map(|p| p.dx.unwrap() > 0.0).collect();
    assert_eq!(signs.windows(2).filter(|w| w[0] != w[1]).count(), 1);
    // The symmetric branch meets it at the same α0.
    let sym = branch(&a, Gait::Walking, [0.0, 0.9708], Param::Alpha0, 73.0);
    let cs = sym
        .changes
        .iter()
        .find(|c| c.kind == ChangeKind::Pitchfork)
        .unwrap();
    assert!(cs.symmetric && cs.stable_before && !cs.stable_after);
    assert!(
        (cs.value - c.value).abs() < 1e-9,
        "{} vs {}",
        cs.value,
        c.value
    );
    // No mirror: (−Δx*, y*) of B is not a fixed point, and Newton from it
    // finds none there.
    let mirror = [-bfp.dx.unwrap(), bfp.y];
    let r = walking_map(&common::b(), &cfg, mirror).unwrap();
    assert!((r[0] - mirror[0]).hypot(r[1] - mirror[1]) > 1e-3);
    let found = polish(&common::b(), Gait::Walking, mirror);
    assert!(found.is_none_or(|f| (f.dx.unwrap() - mirror[0]).hypot(f.y - mirror[1]) > 1e-3));
    // The λ = +1 eigenvector at the crossing: mostly along Δx (the
    // antisymmetric direction), though not exactly.
    let v = cs.eigenvector.unwrap();
    let (vx, vy) = (v[0].re.abs(), v[1].re.abs());
    assert!(vx > 0.95 && vy > 1e-3, "{v:?}");
}

#[test]
fn the_sentences_are_built_from_the_typed_values() {
    let cfg = SolverConfig::default();
    let a = common::a();
    let fp = common::stable_walking(&a, &cfg);
    let b = branch(&a, Gait::Walking, [0.0, fp.y], Param::Stiffness, 30_000.0);
    let ns = b
        .changes
        .iter()
        .find(|c| matches!(c.kind, ChangeKind::NeimarkSacker { .. }))
        .unwrap();
    let ChangeKind::NeimarkSacker { angle_deg } = ns.kind else {
        unreachable!()
    };
    let text = sentence(ns);
    assert!(ns.stable_before && !ns.stable_after && ns.direction > 0.0);
    assert!(
        text.starts_with(&format!(
            "at k = {:.2} kN/m the complex pair of eigenvalues leaves the unit circle",
            ns.value / 1000.0
        )),
        "{text}"
    );
    assert!(
        text.contains(&format!("spiral of {angle_deg:.0}° per step")),
        "{text}"
    );
    for c in &b.changes {
        assert!(!sentence(c).is_empty());
    }
}

#[test]
fn a_period_two_gait_returns_to_itself_after_two_steps_and_not_after_one() {
    let cfg = ContinuationConfig::default();
    let r = common::running();
    let fp = common::stable_running(&r, &cfg.solver);
    let b = branch(&r, Gait::Running, [0.0, fp.y], Param::Alpha0, 75.0);
    let pd = b
        .changes
        .iter()
        .find(|c| c.kind == ChangeKind::PeriodDoubling)
        .unwrap();
    let two = period_two_branch(pd, (60.0, 75.0), &cfg).unwrap().run();
    assert_eq!((two.period, two.orbit), (Period::Two, Orbit::Running));
    assert!(two.points.len() >= 3, "{:?}", two.stop);
    for pt in &two.points {
        let p = Param::Alpha0.with(&r, pt.value).unwrap();
        let once = running_map(&p, &cfg.solver, pt.y).unwrap();
        let twice = running_map(&p, &cfg.solver, once).unwrap();
        assert!(
            (twice - pt.y).abs() < 1e-9,
            "{}: {:e}",
            pt.value,
            twice - pt.y
        );
        assert!(
            (once - pt.y).abs() > 1e-4,
            "{}: a period-one point",
            pt.value
        );
        // The second step starts where the first ends.
        assert!((pt.second.unwrap()[1] - once).abs() < 1e-12);
        // Its eigenvalue is that of R∘R: the product of R's at both steps.
        let d = |y: f64| {
            bslip::model::maps::return_map::running_map_derivative(&p, &cfg.solver, y)
                .unwrap()
                .1
        };
        let l = d(pt.y) * d(once);
        assert!((pt.eigenvalues[0].re - l).abs() < 1e-9 * l.abs().max(1.0));
    }
    // Walking: the period doubling of A's branch in k gives a walking
    // period-two gait alternating two different steps.
    let a = common::a();
    let wb = branch(&a, Gait::Walking, [0.0, 0.9708], Param::Stiffness, 30_000.0);
    let wpd = wb
        .changes
        .iter()
        .find(|c| c.kind == ChangeKind::PeriodDoubling)
        .unwrap();
    let w2 = period_two_branch(wpd, (14_000.0, 30_000.0), &cfg)
        .unwrap()
        .run();
    assert!(
        w2.points.len() >= 5,
        "{} walking period-two points",
        w2.points.len()
    );
    for pt in w2.points.iter().take(5) {
        let p = Param::Stiffness.with(&a, pt.value).unwrap();
        let s = [pt.dx.unwrap(), pt.y];
        let once = walking_map(&p, &cfg.solver, s).unwrap();
        let twice = walking_map(&p, &cfg.solver, once).unwrap();
        assert!((twice[0] - s[0]).hypot(twice[1] - s[1]) < 1e-9);
        assert!((once[0] - s[0]).hypot(once[1] - s[1]) > 1e-4);
        assert_eq!(pt.second, Some(once));
        // Its eigenvalues are those of D(R∘R) = J(R(s)) J(s), the two
        // steps' Jacobians multiplied here; its stability is theirs.
        let jac = |s| {
            bslip::model::maps::return_map::walking_map_jacobian(&p, &cfg.solver, s)
                .unwrap()
                .1
        };
        let (j1, j2) = (jac(s), jac(once));
        let mut m = [[0.0; 2]; 2];
        for (i, row) in m.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = j2[i][0] * j1[0][j] + j2[i][1] * j1[1][j];
            }
        }
        let mut want: Vec<f64> = bslip::model::maps::linalg::eigenvalues2(&m)
            .iter()
            .map(|l| l.abs())
            .collect();
        let mut got: Vec<f64> = pt.eigenvalues.iter().map(|l| l.abs()).collect();
        want.sort_by(f64::total_cmp);
        got.sort_by(f64::total_cmp);
        for (g, w) in got.iter().zip(&want) {
            assert!(
                (g - w).abs() < 1e-7 * w.max(1.0),
                "{}: |λ| {got:?} against {want:?}",
                pt.value
            );
        }
        assert_eq!(pt.stable, want[1] < 1.0, "{}: stable", pt.value);
    }
}

#[test]
fn a_branch_that_cannot_start_is_a_typed_error_never_the_input_state() {
    let a = common::a();
    let start = |state: [f64; 2], to: f64| Start {
        params: a,
        gait: Gait::Walking,
        period: Period::One,
        state,
        param: Param::Stiffness,
        to,
    };
    let cfg = ContinuationConfig::default();
    // An apex the step fails from (takes off), one that is no apex, a
    // target out of range, an empty range.
    assert!(matches!(
        Continuation::new(&start([0.0, 0.999], 20_000.0), &cfg),
        Err(ContinuationError::Step { .. }) | Err(ContinuationError::NoFixedPoint)
    ));
    assert!(matches!(
        Continuation::new(&start([0.5, 0.95], 20_000.0), &cfg),
        Err(ContinuationError::Step { .. })
    ));
    assert!(matches!(
        Continuation::new(&start([0.0, 0.9708], -1.0), &cfg),
        Err(ContinuationError::Params { .. })
    ));
    assert_eq!(
        Continuation::new(&start([0.0, 0.9708], 14_000.0), &cfg).err(),
        Some(ContinuationError::EmptyRange)
    );
    // A branch's first point is the fixed point, not the start state.
    let c = Continuation::new(&start([0.001, 0.97], 15_000.0), &cfg).unwrap();
    let first = &c.branch().points[0];
    assert!(first.residual < 1e-10 && (first.y - 0.97).abs() > 1e-4);
}

#[test]
fn a_close_pair_of_period_doublings_is_found_whatever_the_step_sizes() {
    // From A at α0 = 69.2° down in α0 an eigenvalue comes in through −1
    // near 61.52° and goes out again near 61.38°: two changes 0.15° apart,
    // closer than the largest steps. Whatever the initial and largest step,
    // both are found at the same values (to 1e-7°). Checked by a second
    // method, the fixed point polished by Newton at each located value:
    // an eigenvalue there is −1 within 1e-7, and between the two the
    // eigenvalue nearest −1 lies inside the unit circle, outside them
    // beyond −1. (On the symmetric problem the second was 4e-5° off, on
    // where ∂R_Δx/∂y is 2e-8: on_full.rs.)
    let solver = SolverConfig::default();
    let p = Params::new(bslip::model::plant::params::ParamSpec::new(
        69.2, 14_000.0, 816.0,
    ))
    .unwrap();
    let fp = find_walking(&p, &solver, &SearchConfig::default())
        .fixed_points
        .into_iter()
        .filter(|f| f.stable)
        .min_by(|a, b| a.max_abs_eigenvalue.total_cmp(&b.max_abs_eigenvalue))
        .expect("a stable gait at 69.2°");
    let mut seen: Vec<Vec<f64>> = Vec::new();
    let mut state = [0.0; 2];
    for (initial, max) in [
        (0.05, 0.25),
        (0.013, 0.25),
        (0.11, 0.25),
        (0.2, 0.2),
        (0.03, 0.15),
        (0.07, 0.22),
    ] {
        let cfg = ContinuationConfig {
            initial_step: initial,
            max_step: max,
            ..ContinuationConfig::default()
        };
        let start = Start {
            params: p,
            gait: Gait::Walking,
            period: Period::One,
            state: [fp.dx.unwrap_or(0.0), fp.y],
            param: Param::Alpha0,
            to: 55.0,
        };
        let b = Continuation::new(&start, &cfg).unwrap().run();
        let pd: Vec<f64> = b
            .changes
            .iter()
            .filter(|c| c.kind == ChangeKind::PeriodDoubling)
            .map(|c| c.value)
            .collect();
        assert_eq!(
            pd.len(),
            2,
            "steps {initial}/{max}: period doublings at {pd:?}; stop {:?}; changes {:?}",
            b.stop,
            b.changes
                .iter()
                .map(|c| (c.kind, c.value))
                .collect::<Vec<_>>()
        );
        let c = b
            .changes
            .iter()
            .find(|c| c.kind == ChangeKind::PeriodDoubling)
            .unwrap();
        state = [c.dx.unwrap_or(0.0), c.y];
        seen.push(pd);
    }
    for pd in &seen[1..] {
        assert!((pd[0] - seen[0][0]).abs() < 1e-7, "{seen:?}");
        assert!((pd[1] - seen[0][1]).abs() < 1e-7, "{seen:?}");
    }
    // The eigenvalue nearest −1 of the fixed point polished at `alpha`.
    let nearest = |alpha: f64| -> f64 {
        let q = Params::new(bslip::model::plant::params::ParamSpec::new(
            alpha, 14_000.0, 816.0,
        ))
        .unwrap();
        let f = polish(&q, Gait::Walking, state).expect("Newton from the change's state");
        f.eigenvalues
            .iter()
            .filter(|l| l.im == 0.0)
            .map(|l| l.re)
            .min_by(|a, b| (a + 1.0).abs().total_cmp(&(b + 1.0).abs()))
            .expect("a real eigenvalue")
    };
    for &v in &seen[0] {
        let l = nearest(v);
        assert!((l + 1.0).abs() < 1e-7, "at {v}°, λ = {l}");
    }
    let (lo, hi) = (seen[0][1], seen[0][0]);
    let inside = nearest(0.5 * (lo + hi));
    assert!(inside > -1.0, "between the two, λ = {inside}");
    for v in [lo - 0.05, hi + 0.05] {
        let l = nearest(v);
        assert!(l < -1.0, "outside the two, at {v}°, λ = {l}");
    }
}

#[test]
fn a_symmetric_branch_is_the_same_whichever_of_its_points_it_starts_from() {
    // A's branch (69°, 14 kN/m, 816 J) in α0 and in k, followed both ways
    // over the page's slider range from starts along it. Two faults were
    // seen this way: from 69.1° down in α0 a step near the period doubling
    // at 61.38° landed on the symmetric period-two gait that crosses there
    // (R_Δx(0, y) = 0 holds on it too) and the branch stopped as "symmetry
    // lost"; from 12.5, 22 and 25 kN/m up in k, past the fold at 25.78
    // kN/m, a corrector converged back onto the branch before the fold
    // (the two lie 5e-4 m apart there) and the branch went back over its
    // own changes; from 830 J down in Es a step past the branch's end at
    // 780.35 J converged onto a 4-peak gait 3 cm higher, and from 816 J
    // the two period doublings 0.7 J apart at 783.1 and 783.8 J were
    // missed. Every start must give the same changes, and every point
    // of every branch must be a fixed point of the whole map (checked by
    // the map itself, not by the continuation's residual).
    let solver = SolverConfig::default();
    let spec = |param: Param, v: f64| match param {
        Param::Alpha0 => bslip::model::plant::params::ParamSpec::new(v, 14_000.0, 816.0),
        Param::Stiffness => bslip::model::plant::params::ParamSpec::new(69.0, v, 816.0),
        Param::Energy => bslip::model::plant::params::ParamSpec::new(69.0, 14_000.0, v),
    };
    let cases: [(Param, [f64; 2], &[f64]); 3] = [
        (
            Param::Alpha0,
            [45.0, 89.0],
            &[68.8, 69.0, 69.05, 69.1, 69.15, 69.2, 69.5, 70.0],
        ),
        (
            Param::Stiffness,
            [2_000.0, 60_000.0],
            &[12_500.0, 13_000.0, 14_000.0, 17_000.0, 22_000.0, 25_000.0],
        ),
        (
            Param::Energy,
            [500.0, 3000.0],
            &[790.0, 805.0, 812.0, 816.0, 820.0, 830.0],
        ),
    ];
    for (param, range, starts) in cases {
        let mut first: Option<Vec<(&'static str, f64)>> = None;
        for &v in starts {
            let p = Params::new(spec(param, v)).unwrap();
            // The symmetric gait (stable or not) with the smallest max |λ|.
            let fp = find_walking(&p, &solver, &SearchConfig::default())
                .fixed_points
                .into_iter()
                .filter(|f| f.dx.is_some_and(|dx| dx.abs() < 1e-6))
                .min_by(|a, b| a.max_abs_eigenvalue.total_cmp(&b.max_abs_eigenvalue))
                .unwrap_or_else(|| panic!("{param} = {v}: a symmetric gait"));
            let mut changes = Vec::new();
            for to in range {
                let b = branch(&p, Gait::Walking, [fp.dx.unwrap(), fp.y], param, to);
                assert_eq!(b.stop, Some(BranchStop::Ended), "{param} from {v} to {to}");
                for pt in &b.points {
                    let q = Params::new(spec(param, pt.value)).unwrap();
                    let s = [pt.dx.unwrap(), pt.y];
                    let r = walking_map(&q, &solver, s).unwrap();
                    let off = (r[0] - s[0]).abs().max((r[1] - s[1]).abs());
                    assert!(
                        off < 1e-8,
                        "{param} from {v}: at {}, |R(s) − s| = {off:e}",
                        pt.value
                    );
                }
                let mut half: Vec<(&'static str, f64)> =
                    b.changes.iter().map(|c| (c.kind.code(), c.value)).collect();
                if to < v {
                    half.reverse();
                }
                changes.extend(half);
            }
            let Some(want) = &first else {
                first = Some(changes);
                continue;
            };
            fn kinds<'a>(c: &[(&'a str, f64)]) -> Vec<&'a str> {
                c.iter().map(|(k, _)| *k).collect()
            }
            assert_eq!(kinds(&changes), kinds(want), "{param} from {v}");
            for ((kind, got), (_, w)) in changes.iter().zip(want) {
                // Changes are regular zeros; a branch's end is the zero of
                // its margin (docs/continuation.md), here the leg at rest
                // length at the apex (7.40 kN/m, 75.33°, 838.0 J), the
                // apex guard grazing after the takeoff (25.77 kN/m, past
                // the fold, and 60.04°, where |λ| exceeds 500 and 4000)
                // and the apex flattening (780.35 J). Bisected along the
                // last tangent on whether corrections converge, the last
                // three depended on the start by up to 2e-5 relative.
                assert!(
                    (got - w).abs() < 1e-9 * w.abs(),
                    "{param} from {v}: {kind} at {got} against {w}"
                );
            }
        }
    }
}

/// Bodies of the same dimensionless parameters (k̂ = k l0/(m g),
/// Ês = Es/(m g l0), α0) have the same branches. The continuation's units
/// are the body's (`problem::scale`): with units fixed in N/m and J, a body
/// of twice the mass took other steps along A's branch in k, stepped over
/// its grazing end onto another branch, reported a pitchfork where no
/// eigenvalue was near +1, and came back along its start.
///
/// Another mass integrates the same equations (k/m and Es/m are the
/// same): the same points, to rounding. Another g or l0 integrates them
/// in other units, with the integrator's tolerances absolute in SI: the
/// located changes agree to their location (1e-9 of the unit), a branch's
/// end to its extrapolation's accuracy (docs/continuation.md: A's end in
/// Es to about 1e-3 J), and the steps may differ near an end.
#[test]
fn bodies_of_the_same_dimensionless_parameters_have_the_same_branch() {
    let cfg = SolverConfig::default();
    let a = common::a();
    let fp = common::stable_walking(&a, &cfg);
    let base = a.spec();
    // (mass kg, l0 m, g m/s²)
    let bodies = [
        (160.0, 1.0, 9.81),
        (80.0, 1.0, 19.62),
        (80.0, 2.0, 9.81),
        (80.0, 0.25, 9.81),
        (80.0, 0.1, 9.81),
        (40.0, 0.5, 3.7),
    ];
    let mut checked = 0;
    for (param, to) in [
        (Param::Stiffness, 30_000.0),
        (Param::Energy, 700.0),
        (Param::Alpha0, 76.0),
    ] {
        let b0 = branch(&a, Gait::Walking, [fp.dx.unwrap(), fp.y], param, to);
        assert!(
            b0.changes.len() >= 2,
            "{param}: {} changes",
            b0.changes.len()
        );
        for (mass, l0, g) in bodies {
            let kscale = (mass * g / l0) / (base.mass * base.gravity / base.leg_length);
            let escale = (mass * g * l0) / (base.mass * base.gravity * base.leg_length);
            let spec = bslip::model::plant::params::ParamSpec {
                stiffness: base.stiffness * kscale,
                energy: base.energy * escale,
                mass,
                leg_length: l0,
                gravity: g,
                ..base
            };
            let p = Params::new(spec).unwrap();
            let (unit, to) = match param {
                Param::Stiffness => (kscale, to * kscale),
                Param::Energy => (escale, to * escale),
                Param::Alpha0 => (1.0, to),
            };
            let s = [fp.dx.unwrap() * l0, fp.y * l0];
            let b = branch(&p, Gait::Walking, s, param, to);
            let what = format!("{param} to {to}, m = {mass}, l0 = {l0}, g = {g}");
            let same = l0 == base.leg_length && g == base.gravity;
            if same {
                assert_eq!(b.points.len(), b0.points.len(), "{what}: points");
                for (q, q0) in b.points.iter().zip(&b0.points) {
                    let dv = (q.value / unit - q0.value).abs();
                    assert!(
                        dv < 1e-9 * q0.value.abs(),
                        "{what}: point at {} against {}",
                        q.value / unit,
                        q0.value
                    );
                }
            }
            assert_eq!(b.stop, b0.stop, "{what}: stop");
            let kinds = |b: &Branch| b.changes.iter().map(|c| c.kind.code()).collect::<Vec<_>>();
            assert_eq!(kinds(&b), kinds(&b0), "{what}: changes");
            for (c, c0) in b.changes.iter().zip(&b0.changes) {
                let end = matches!(c.kind, ChangeKind::BranchEnd { .. }) && !same;
                // (value relative, y* in l0, |λ|max relative); an end's
                // eigenvalues are extrapolated from its last points, where
                // the Jacobian grows without bound (docs/continuation.md).
                let (tv, ty, tl) = if end {
                    (5e-6, 1e-5, 1e-2)
                } else {
                    (1e-9, 1e-9, 1e-5)
                };
                let k = c.kind.code();
                let dv = (c.value / unit - c0.value).abs();
                assert!(
                    dv < tv * c0.value.abs(),
                    "{what}: {k} at {} against {}",
                    c.value / unit,
                    c0.value
                );
                let dy = (c.y / l0 - c0.y).abs();
                assert!(dy < ty, "{what}: {k} y* {} against {}", c.y / l0, c0.y);
                let (m, m0) = (c.max_abs_eigenvalue, c0.max_abs_eigenvalue);
                assert!(
                    (m - m0).abs() < tl * m0.max(1.0),
                    "{what}: {k} |λ|max {m} against {m0}"
                );
                checked += 1;
            }
        }
    }
    assert!(checked >= 40, "{checked} changes compared");
}

/// A branch that turns at a fold and comes back beside its start has not
/// closed: running at 68°, 20 kN/m from 1600 J down in Es meets its fold
/// at 1580.5 J and comes back up on the unstable gait, 0.1 m above the
/// start (within one step of it in the continuation's units). It leaves
/// the range at 1600 J, on the unstable fixed point the search finds
/// there; it used to stop as `Closed` one point short.
#[test]
fn a_branch_back_beside_its_start_past_a_fold_has_not_closed() {
    let cfg = SolverConfig::default();
    let p = Params::paper(68.0, 20_000.0, 1600.0).unwrap();
    let fps = bslip::model::maps::fixed_points::find_running(&p, &cfg, &SearchConfig::default())
        .fixed_points;
    let start = fps
        .iter()
        .find(|f| f.stable)
        .expect("a stable running gait at 1600 J");
    let other = fps
        .iter()
        .find(|f| !f.stable)
        .expect("an unstable running gait at 1600 J");
    let b = branch(&p, Gait::Running, [0.0, start.y], Param::Energy, 700.0);
    assert_eq!(b.stop, Some(BranchStop::LeftWindow), "stop");
    assert!(
        b.changes.iter().any(|c| c.kind == ChangeKind::Fold),
        "a fold: {:?}",
        b.changes
    );
    let last = b.points.last().unwrap();
    assert!(
        (last.value - 1600.0).abs() < 1e-9,
        "last point at {} J",
        last.value
    );
    assert!(
        (last.y - other.y).abs() < 1e-9,
        "last point y {} against the search's {}",
        last.y,
        other.y
    );
    assert!(
        (last.y - start.y).abs() > 0.05,
        "not the start: {} against {}",
        last.y,
        start.y
    );
}
