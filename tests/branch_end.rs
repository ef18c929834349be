//! Where a branch ends at a grazing (`model::studies::continuation`,
//! `docs/continuation.md`: the end of the branch), checked by independent
//! means: the step at the located end simulated directly (`maps::step`)
//! and its margin measured by sampling the trajectory, the end a fixed
//! point of the whole map (`maps::return_map`), and the plain fixed-point
//! Newton (`maps::fixed_points`) reaching the branch 1e-7 (relative) before
//! the end and not 1e-7 past it, where the branch's extension fails.

mod common;

use bslip::model::maps::fixed_points::{polish_walking, SearchConfig};
use bslip::model::maps::gait::Gait;
use bslip::model::maps::param::Param;
use bslip::model::maps::return_map::walking_map;
use bslip::model::maps::step::{walking_step, walking_step_observed, StepObserver};
use bslip::model::plant::apex::WalkingApex;
use bslip::model::plant::dynamics::Leg;
use bslip::model::plant::events::Phase;
use bslip::model::plant::hybrid::{Piece, SolverConfig};
use bslip::model::plant::params::Params;
use bslip::model::studies::continuation::{
    Change, ChangeKind, Continuation, ContinuationConfig, EndCause, Period, Start,
};

/// The branch end of A's branch (69°, 14 kN/m, 816 J) in `param` towards
/// `to`, and the branch's point before it (parameter value, state).
fn end_of_a(param: Param, to: f64) -> (Change, (f64, [f64; 2])) {
    let p = common::a();
    let fp = common::stable_walking(&p, &SolverConfig::default());
    let start = Start {
        params: p,
        gait: Gait::Walking,
        period: Period::One,
        state: [fp.dx.unwrap(), fp.y],
        param,
        to,
    };
    let b = Continuation::new(&start, &ContinuationConfig::default())
        .unwrap()
        .run();
    let n = b.points.len();
    let prev = &b.points[n - 2];
    let c = b
        .changes
        .into_iter()
        .find(|c| matches!(c.kind, ChangeKind::BranchEnd { .. }))
        .unwrap_or_else(|| panic!("{param} to {to}: a branch end"));
    (c, (prev.value, [prev.dx.unwrap(), prev.y]))
}

/// The state of the branch at `q`, interpolated between the end `c` and
/// the point `prev` before it: Newton's first guess (near a grazing the
/// fixed point's basin is narrow: from the end's state 1e-7 away in k it
/// falls past the grazing).
fn guess(c: &Change, prev: (f64, [f64; 2]), q: f64) -> [f64; 2] {
    let w = (q - c.value) / (prev.0 - c.value);
    let end = [c.dx.unwrap(), c.y];
    [
        end[0] + w * (prev.1[0] - end[0]),
        end[1] + w * (prev.1[1] - end[1]),
    ]
}

/// The parameters of `c` with its parameter moved by `rel` of its value
/// towards where the branch came from (`rel` > 0: before the end).
fn before(c: &Change, rel: f64) -> Params {
    let p = Params::new(c.params).unwrap();
    c.param
        .with(&p, c.value * (1.0 - c.direction * rel))
        .unwrap()
}

/// vy (m/s) sampled in the right leg's single support, the step's last.
struct Samples(Vec<f64>);

impl StepObserver for Samples {
    fn piece(&mut self, piece: &Piece) {
        if piece.contacts.phase() != Phase::Single(Leg::Right) {
            return;
        }
        let d = piece.dense();
        for i in 0..=400 {
            let t = piece.t_start + (piece.t_end - piece.t_start) * f64::from(i) / 400.0;
            self.0.push(d.eval(t)[3]);
        }
    }
}

/// The least local minimum of vy (m/s) with vy > 0 in the last single
/// support of the step from `s`: the least sample lower than both its
/// neighbours, refined by the parabola through the three.
fn least_rising_vy(p: &Params, s: [f64; 2]) -> f64 {
    let mut samples = Samples(Vec::new());
    let apex = WalkingApex { dx: s[0], y: s[1] };
    walking_step_observed(p, &SolverConfig::default(), apex, &mut samples).unwrap();
    let v = samples.0;
    (1..v.len() - 1)
        .filter(|&i| v[i] > 0.0 && v[i] < v[i - 1] && v[i] <= v[i + 1])
        .map(|i| {
            let curv = v[i - 1] - 2.0 * v[i] + v[i + 1];
            v[i] - (v[i + 1] - v[i - 1]).powi(2) / (8.0 * curv)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The fixed point near `s` at `p` by the search's own Newton.
fn newton_at(p: &Params, s: [f64; 2]) -> Option<[f64; 2]> {
    polish_walking(p, &SolverConfig::default(), &SearchConfig::default(), s)
        .map(|f| [f.dx.unwrap(), f.y])
}

fn off(p: &Params, s: [f64; 2]) -> f64 {
    let r = walking_map(p, &SolverConfig::default(), s).unwrap();
    (r[0] - s[0]).abs().max((r[1] - s[1]).abs())
}

/// Checks an end where the apex guard grazes: the least rising minimum of
/// vy vanishes there to what 1e-9 of the parameter moves it by, the end is
/// a fixed point, the branch 1e-7 before it is reached by Newton and just
/// inside, 1e-7 past it Newton finds nothing near, and the branch's
/// extension there (the state moved as from the point before) ends its
/// step at the spurious apex: within 1e-5 m above the touchdown height,
/// in the new stance leg's single support just after the takeoff.
fn check_graze(c: &Change, prev: (f64, [f64; 2])) {
    let name = format!("{} end at {}", c.param, c.value);
    let p = Params::new(c.params).unwrap();
    let end = [c.dx.unwrap(), c.y];
    assert!(
        off(&p, end) < 1e-9,
        "{name}: |R(s) − s| = {:e}",
        off(&p, end)
    );
    let m_end = least_rising_vy(&p, end);
    let pb = before(c, 1e-7);
    let q = c.param.value(&pb);
    let sb = newton_at(&pb, guess(c, prev, q))
        .unwrap_or_else(|| panic!("{name}: no fixed point 1e-7 before"));
    assert!(
        (sb[1] - end[1]).abs() < 1e-5 && off(&pb, sb) < 1e-9,
        "{name}: {sb:?}"
    );
    let m_before = least_rising_vy(&pb, sb);
    assert!(m_before > 0.0, "{name}: margin {m_before:e} before");
    // 1e-9 of the parameter moves the margin by a hundredth of what 1e-7 does.
    assert!(
        m_end.abs() <= 0.01 * (m_before - m_end),
        "{name}: margin {m_end:e} at the end, {m_before:e} 1e-7 before"
    );
    let pa = before(c, -1e-7);
    if let Some(s) = newton_at(&pa, end) {
        assert!((s[1] - end[1]).abs() > 1e-5, "{name}: {s:?} 1e-7 past");
    }
    let ext = [2.0 * end[0] - sb[0], 2.0 * end[1] - sb[1]];
    let step = walking_step(
        &pa,
        &SolverConfig::default(),
        WalkingApex {
            dx: ext[0],
            y: ext[1],
        },
    )
    .unwrap_or_else(|f| panic!("{name}: past the end {f:?}"));
    let above = step.apex.y - pa.touchdown_height();
    assert!(
        above > 0.0 && above < 1e-5,
        "{name}: apex {above:e} above y_TD"
    );
    assert!(
        step.apex_event.time - step.takeoff.time < 0.01,
        "{name}: {step:?}"
    );
}

#[test]
fn a_branch_that_ends_where_the_apex_guard_grazes_ends_where_the_least_rising_vy_vanishes() {
    // A in k (past the fold at 25.78 kN/m, k falling) and in α0 (60.04°):
    // vy's minimum just after the takeoff reaches 0, and past the end a
    // spurious apex just above the touchdown height ends the step there.
    for (param, to) in [(Param::Stiffness, 30_000.0), (Param::Alpha0, 45.0)] {
        let (c, prev) = end_of_a(param, to);
        assert_eq!(
            c.kind,
            ChangeKind::BranchEnd {
                cause: EndCause::NotSmooth
            },
            "{param}"
        );
        check_graze(&c, prev);
    }
}

#[test]
fn a_branch_that_ends_where_its_apex_flattens_ends_where_the_leg_holds_the_weight() {
    // A in Es: at the symmetric apex (Δx = 0, leg length y) the leg's force
    // k (l0 − y) reaches the weight m g, so ÿ = 0 there: y* = l0 − m g / k.
    let (c, _) = end_of_a(Param::Energy, 500.0);
    assert_eq!(c.dx, Some(0.0));
    let p = Params::new(c.params).unwrap();
    let flat = p.leg_length() - p.mass() * p.gravity() / p.stiffness();
    // y* moves by 4.6e-4 m per J along the branch: 1e-9 of Es is 3.6e-10 m.
    assert!((c.y - flat).abs() < 3.6e-10, "y* = {} against {flat}", c.y);
    assert_eq!(
        c.kind,
        ChangeKind::BranchEnd {
            cause: EndCause::NotSmooth
        }
    );
    // 1e-7 before the end Newton reaches the branch (from its state moved
    // along the branch, 4.6e-4 m per J: at the end itself the map is
    // singular), 1e-7 past it finds nothing near.
    let pb = before(&c, 1e-7);
    let dy = 4.6e-4 * (pb.energy() - c.value);
    let s = newton_at(&pb, [0.0, c.y + dy]).expect("a fixed point 1e-7 before the end");
    assert!(s[0].abs() < 1e-6 && (s[1] - c.y).abs() < 1e-6, "{s:?}");
    assert!(
        s[1] > flat,
        "the apex a highest point: y* = {} > {flat}",
        s[1]
    );
    let pa = before(&c, -1e-7);
    if let Some(s) = newton_at(&pa, [0.0, c.y]) {
        assert!((s[1] - c.y).abs() > 1e-5, "{s:?} 1e-7 past the end");
    }
    // The end's eigenvalues are the branch's there: the fixed points'
    // own (the exact Jacobian of `fixed_points`) 1e-7 and 2e-7 before the
    // end, extrapolated linearly to it (they move by about 0.2 per J; the
    // last point the corrector reached lies 1.7e-4 J before the end).
    let lambda = |rel: f64| {
        let p = before(&c, rel);
        let dy = 4.6e-4 * (p.energy() - c.value);
        let fp = polish_walking(
            &p,
            &SolverConfig::default(),
            &SearchConfig::default(),
            [0.0, c.y + dy],
        )
        .unwrap_or_else(|| panic!("a fixed point {rel} before the end"));
        fp.eigenvalues
    };
    let (l1, l2) = (lambda(1e-7), lambda(2e-7));
    for (i, got) in c.eigenvalues.iter().enumerate() {
        let want = (2.0 * l1[i].re - l2[i].re, 2.0 * l1[i].im - l2[i].im);
        let off = (got.re - want.0).hypot(got.im - want.1);
        assert!(
            off < 2e-6,
            "eigenvalue {i} at the end {got:?}, the branch's {want:?} ({off:e} apart)"
        );
    }
}
