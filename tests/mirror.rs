//! The symmetric multi-peak gaits whose apex is off midstance (Δx* ≠ 0),
//! and the branch point where they cross their asymmetric neighbours
//! (`model::studies::continuation`, `mirror_offset`, `Orbit::MirrorWalking`),
//! checked by independent means: the mirror offset σ against the stance
//! pattern's own symmetry test (`studies::analysis`), the located branch
//! point against the map itself and the fixed point's exact Jacobian, and
//! its curve against both, and against the cells of the 780 J scan on
//! either side of it.

use bslip::model::maps::fixed_points::find_walking;
use bslip::model::maps::fixed_points::{walking_fixed_point, FoundBy, SearchConfig};
use bslip::model::maps::gait::Gait;
use bslip::model::maps::param::Param;
use bslip::model::maps::return_map::walking_map;
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::Params;
use bslip::model::studies::continuation::{
    mirror_offset, trace_curve, Branch, Change, ChangeKind, Continuation, ContinuationConfig,
    Period, Start, Window,
};
use bslip::model::studies::report::{analyse_fixed_point, SUMMARY_SAMPLES};

const ENERGY: f64 = 780.0;

#[test]
fn the_mirror_offset_vanishes_exactly_for_the_gaits_whose_pattern_is_symmetric() {
    // Every fixed point at cells of 780 J with 1 to 6 force peaks: σ = 0
    // (to the fixed point's own accuracy) where the stance pattern is
    // mirror-symmetric about midstance, and far from 0 where it is not.
    let cfg = SolverConfig::default();
    let mut seen = std::collections::BTreeSet::new();
    for (a, k) in [
        (71.25, 24_000.0),
        (71.5, 24_000.0),
        (69.0, 16_250.0),
        (69.25, 16_250.0),
        (72.25, 29_750.0),
    ] {
        let p = Params::paper(a, k, ENERGY).unwrap();
        for fp in find_walking(&p, &cfg, &SearchConfig::default()).fixed_points {
            let s = [fp.dx.unwrap(), fp.y];
            let sigma = mirror_offset(&p, &cfg, s).unwrap();
            let summary = analyse_fixed_point(&p, &cfg, &fp, SUMMARY_SAMPLES)
                .unwrap()
                .summary;
            let what = format!("{a}°/{k} N/m Δx* {:.4}: σ {sigma:e}", s[0]);
            if summary.symmetric {
                assert!(sigma.abs() < 1e-8, "{what}, symmetric");
            } else {
                assert!(sigma.abs() > 1e-4, "{what}, asymmetric");
            }
            seen.insert((summary.peaks, summary.symmetric, s[0].abs() > 1e-3));
        }
    }
    // Among them: symmetric gaits off midstance, and asymmetric ones.
    assert!(seen.iter().any(|(_, sym, off)| *sym && *off), "{seen:?}");
    assert!(seen.iter().any(|(_, sym, _)| !*sym), "{seen:?}");
}

fn follow(a: f64, k: f64, s: [f64; 2], to: f64) -> Branch {
    let start = Start {
        params: Params::paper(a, k, ENERGY).unwrap(),
        gait: Gait::Walking,
        period: Period::One,
        state: s,
        param: Param::Alpha0,
        to,
    };
    Continuation::new(&start, &ContinuationConfig::default())
        .unwrap()
        .run()
}

/// The fixed point of `peaks` force peaks and the given symmetry at a cell.
fn gait(a: f64, k: f64, peaks: usize, symmetric: bool) -> [f64; 2] {
    let cfg = SolverConfig::default();
    let p = Params::paper(a, k, ENERGY).unwrap();
    let fp = find_walking(&p, &cfg, &SearchConfig::default())
        .fixed_points
        .into_iter()
        .find(|fp| {
            analyse_fixed_point(&p, &cfg, fp, SUMMARY_SAMPLES)
                .is_some_and(|a| a.summary.peaks == peaks && a.summary.symmetric == symmetric)
        })
        .unwrap_or_else(|| panic!("{a}°/{k} N/m: no {peaks}-peak gait, symmetric {symmetric}"));
    [fp.dx.unwrap(), fp.y]
}

fn the_pitchfork(b: &Branch) -> Change {
    let found: Vec<&Change> = b
        .changes
        .iter()
        .filter(|c| c.kind == ChangeKind::Pitchfork)
        .collect();
    assert_eq!(found.len(), 1, "{:?}", b.changes);
    found[0].clone()
}

/// Whether the polyline `pts` crosses the segment from `p` to `q` (α0 in
/// degrees, k in kN/m).
fn crosses(pts: &[(f64, f64)], p: (f64, f64), q: (f64, f64)) -> bool {
    let side = |u: (f64, f64), v: (f64, f64), r: (f64, f64)| {
        (v.0 - u.0) * (r.1 - u.1) - (v.1 - u.1) * (r.0 - u.0) > 0.0
    };
    pts.windows(2)
        .any(|w| side(p, q, w[0]) != side(p, q, w[1]) && side(w[0], w[1], p) != side(w[0], w[1], q))
}

#[test]
fn the_four_peak_gaits_exchange_stability_off_midstance_and_the_curve_of_it_separates_the_scan() {
    // At 780 J, 24 kN/m the scan's cell at 71.25° is the symmetric 4-peak
    // gait (stable, Δx* ≈ −0.15 m), at 71.5° the asymmetric one.
    let cfg = SolverConfig::default();
    let (k, lo, hi) = (24_000.0, 71.25, 71.5);
    let sym = follow(lo, k, gait(lo, k, 4, true), hi);
    let asym = follow(hi, k, gait(hi, k, 4, false), lo);
    let (cs, ca) = (the_pitchfork(&sym), the_pitchfork(&asym));
    // Both branches meet at one crossing, where stability passes from one
    // to the other: the same α0 from either side.
    assert!(cs.stable_before && !cs.stable_after, "{cs:?}");
    assert!(ca.stable_before && !ca.stable_after, "{ca:?}");
    assert!(
        (cs.value - ca.value).abs() < 1e-7,
        "{} vs {}",
        cs.value,
        ca.value
    );
    for c in [&cs, &ca] {
        let p = Params::new(c.params).unwrap();
        let s = [c.dx.unwrap(), c.y];
        assert!(s[0] < -0.1, "off midstance: {s:?}");
        // A fixed point of the map itself, with σ = 0 and an eigenvalue
        // at +1 of its exact Jacobian, and its pattern symmetric.
        let r = walking_map(&p, &cfg, s).unwrap();
        let res = (r[0] - s[0]).hypot(r[1] - s[1]);
        assert!(res < 1e-9, "residual {res:e}");
        assert!(mirror_offset(&p, &cfg, s).unwrap().abs() < 1e-9);
        let fp = walking_fixed_point(&p, &cfg, s, res, FoundBy::NewtonFromGuess).unwrap();
        let l = fp
            .eigenvalues
            .iter()
            .map(|l| (l.re - 1.0).hypot(l.im))
            .fold(f64::INFINITY, f64::min);
        assert!(l < 1e-7, "{:?}", fp.eigenvalues);
        let summary = analyse_fixed_point(&p, &cfg, &fp, SUMMARY_SAMPLES).unwrap();
        assert!(summary.summary.symmetric && summary.summary.peaks == 4);
    }
    // Its curve in (α0, k): every point such a crossing, and it lies
    // between the cells of the scan that differ by it along 24–27.75 kN/m.
    let window = Window {
        alpha: (69.0, 75.0),
        k: (20_000.0, 30_000.0),
    };
    let curve = trace_curve(&cs, &window, &ContinuationConfig::default()).unwrap();
    assert!(curve.symmetric && curve.points.len() > 10);
    for q in &curve.points {
        let p = Params::paper(q.alpha_deg, q.k, ENERGY).unwrap();
        let s = [q.dx.unwrap(), q.y];
        let r = walking_map(&p, &cfg, s).unwrap();
        assert!((r[0] - s[0]).hypot(r[1] - s[1]) < 1e-8, "{q:?}");
        assert!(mirror_offset(&p, &cfg, s).unwrap().abs() < 1e-8, "{q:?}");
        let l = q
            .eigenvalues
            .iter()
            .map(|l| (l.re - 1.0).hypot(l.im))
            .fold(f64::INFINITY, f64::min);
        assert!(l < 1e-6, "{q:?}");
    }
    let pts: Vec<(f64, f64)> = curve
        .points
        .iter()
        .map(|q| (q.alpha_deg, q.k / 1000.0))
        .collect();
    for (p, q) in [
        ((71.25, 24.0), (71.5, 24.0)),
        ((71.75, 25.5), (72.0, 25.5)),
        ((72.0, 27.0), (72.25, 27.0)),
        ((72.25, 27.75), (72.5, 27.75)),
    ] {
        assert!(crosses(&pts, p, q), "{p:?}–{q:?}: {pts:?}");
    }
}
