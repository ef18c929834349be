//! Basins of attraction (`model::studies::basin`), checked by invariants and
//! against iterating the map by hand: a cell at the stable fixed point
//! arrives in 0 steps; a cell's outcome is what the map does to it; the
//! steps to arrive follow log |λ|; outcomes away from the basin's boundary
//! do not change when the solver's tolerance is tightened.

mod common;

use bslip::model::maps::failure::FailureKind;
use bslip::model::maps::gait::Gait;
use bslip::model::maps::return_map::{running_map, walking_map};
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::studies::basin::{
    attractors, basin, outcome, BasinError, BasinGrid, BasinSettings, Outcome,
};
use bslip::model::studies::presets;
use bslip::model::studies::scan::Axis;

fn axis(from: f64, to: f64, step: f64) -> Axis {
    Axis { from, to, step }
}

#[test]
fn a_cell_at_the_stable_fixed_point_arrives_in_no_steps() {
    let settings = BasinSettings::default();
    for pre in [presets::A, presets::B, presets::C] {
        let p = pre.params();
        let att = attractors(&p, &settings.solver, Gait::Walking);
        assert_eq!(att.len(), 1, "{}", pre.name);
        let s = [att[0].dx.unwrap(), att[0].y];
        assert_eq!(
            outcome(&p, Gait::Walking, &att, &settings, s),
            Outcome::Converged {
                target: 0,
                steps: 0
            }
        );
    }
    let p = presets::RUNNING.params();
    let att = attractors(&p, &settings.solver, Gait::Running);
    let s = [0.0, att[0].y];
    assert_eq!(
        outcome(&p, Gait::Running, &att, &settings, s),
        Outcome::Converged {
            target: 0,
            steps: 0
        }
    );
}

/// The outcome of `start` by iterating the map by hand.
fn by_hand(
    gait: Gait,
    p: &bslip::model::plant::params::Params,
    star: [f64; 2],
    radius: f64,
    n: u32,
    start: [f64; 2],
) -> Outcome {
    let cfg = SolverConfig::default();
    // The map's own verdict on the start: no apex state, no cell of a basin.
    let first = match gait {
        Gait::Walking => walking_map(p, &cfg, start),
        Gait::Running => running_map(p, &cfg, start[1]).map(|y| [0.0, y]),
    };
    if let Err(e) = first {
        if e.kind() == FailureKind::InvalidApex {
            return Outcome::Failed {
                failure: e.kind(),
                step: 0,
            };
        }
    }
    let mut s = start;
    for step in 0..=n {
        let d = match gait {
            Gait::Walking => (s[0] - star[0]).hypot(s[1] - star[1]),
            Gait::Running => (s[1] - star[1]).abs(),
        };
        if d <= radius {
            return Outcome::Converged {
                target: 0,
                steps: step,
            };
        }
        if step == n {
            return Outcome::Wandering;
        }
        let next = match gait {
            Gait::Walking => walking_map(p, &cfg, s),
            Gait::Running => running_map(p, &cfg, s[1]).map(|y| [0.0, y]),
        };
        match next {
            Ok(v) => s = v,
            Err(e) => {
                return Outcome::Failed {
                    failure: e.kind(),
                    step,
                }
            }
        }
    }
    unreachable!()
}

#[test]
fn a_cells_outcome_is_what_iterating_the_map_gives() {
    let settings = BasinSettings::default();
    let p = presets::B.params();
    let att = attractors(&p, &settings.solver, Gait::Walking);
    let star = [att[0].dx.unwrap(), att[0].y];
    let grid = BasinGrid::default_for(&p, Gait::Walking, 21);
    let b = basin(&p, &grid, &settings).unwrap();
    let mut kinds = std::collections::BTreeSet::new();
    for j in 0..grid.y.len() {
        for i in 0..grid.dx.len() {
            let s = grid.state(i, j);
            let want = by_hand(Gait::Walking, &p, star, settings.radius, settings.steps, s);
            let got = b.outcomes[j * grid.dx.len() + i];
            assert_eq!(got, want, "cell ({i}, {j}) at {s:?}");
            kinds.insert(match got {
                Outcome::Converged { .. } => "converged",
                Outcome::Failed {
                    failure: FailureKind::InvalidApex,
                    ..
                } => "invalid",
                Outcome::Failed { .. } => "failed",
                Outcome::Wandering => "wandering",
            });
        }
    }
    // The grid crosses the basin, its failures and the invalid corners.
    assert!(
        kinds.contains("converged") && kinds.contains("failed") && kinds.contains("invalid"),
        "{kinds:?}"
    );
    // Running: a band of heights.
    let p = presets::RUNNING.params();
    let grid = BasinGrid::default_for(&p, Gait::Running, 15);
    let b = basin(&p, &grid, &settings).unwrap();
    let star = [0.0, b.attractors[0].y];
    for j in 0..grid.y.len() {
        let s = grid.state(0, j);
        let want = by_hand(Gait::Running, &p, star, settings.radius, settings.steps, s);
        assert_eq!(b.outcomes[j], want, "running y = {}", s[1]);
    }
}

#[test]
fn a_start_that_is_no_apex_state_fails_even_within_the_radius() {
    // The step map refuses an apex below y_TD (or with a stance leg longer
    // than l0); a basin cell there fails as not an apex state at step 0,
    // even where the arrival radius covers it. C: the cells at
    // Δx = 0 (y_TD = 0.97237 m, the fixed point at 0.97687 m, radius
    // 0.01 m); A, B and running: a radius wide enough to reach below y_TD.
    let cfg = SolverConfig::default();
    let cases: [(presets::Preset, Gait, f64); 4] = [
        (presets::C, Gait::Walking, 1e-2),
        (presets::A, Gait::Walking, 0.2),
        (presets::B, Gait::Walking, 0.2),
        (presets::RUNNING, Gait::Running, 0.5),
    ];
    for (pre, gait, radius) in cases {
        let p = pre.params();
        let settings = BasinSettings {
            radius,
            ..BasinSettings::default()
        };
        let att = attractors(&p, &cfg, gait);
        assert_eq!(att.len(), 1, "{}", pre.name);
        let y_td = p.touchdown_height();
        let mut below = 0;
        for k in 0..9 {
            let y = y_td + (k as f64 - 4.0) * 1e-4;
            let dxs: &[f64] = match gait {
                Gait::Walking => &[0.0, 1e-3, -1e-3],
                Gait::Running => &[0.0],
            };
            for &dx in dxs {
                let s = [dx, y];
                let star = [att[0].dx.unwrap_or(0.0), att[0].y];
                let within = match gait {
                    Gait::Walking => (s[0] - star[0]).hypot(s[1] - star[1]),
                    Gait::Running => (s[1] - star[1]).abs(),
                } <= radius;
                assert!(within, "{}: {s:?} within the radius", pre.name);
                let got = outcome(&p, gait, &att, &settings, s);
                let refused = match gait {
                    Gait::Walking => walking_map(&p, &cfg, s).err(),
                    Gait::Running => running_map(&p, &cfg, s[1]).err(),
                }
                .is_some_and(|e| e.kind() == FailureKind::InvalidApex);
                if y < y_td {
                    below += 1;
                    assert!(refused, "{}: the map refuses {s:?}", pre.name);
                }
                let want = if refused {
                    Outcome::Failed {
                        failure: FailureKind::InvalidApex,
                        step: 0,
                    }
                } else {
                    Outcome::Converged {
                        target: 0,
                        steps: 0,
                    }
                };
                assert_eq!(got, want, "{}: {s:?} (y_TD = {y_td})", pre.name);
            }
        }
        assert!(below > 0, "{}: cells below y_TD", pre.name);
    }
}

#[test]
fn the_steps_to_arrive_follow_the_eigenvalue() {
    // From distance d, a disturbance needs about ln(r/d)/ln|λ| steps to come
    // within r: ten times farther costs ln 10/−ln|λ| more steps (C: |λ| 0.84,
    // about 13 steps), to within the turn of a complex pair.
    let p = presets::C.params();
    let settings = BasinSettings {
        radius: 1e-5,
        steps: 500,
        ..BasinSettings::default()
    };
    let att = attractors(&p, &settings.solver, Gait::Walking);
    let star = [att[0].dx.unwrap(), att[0].y];
    let lambda = att[0].max_abs_eigenvalue;
    let steps_from =
        |d: f64| match outcome(&p, Gait::Walking, &att, &settings, [star[0], star[1] + d]) {
            Outcome::Converged { steps, .. } => steps as f64,
            other => panic!("{other:?}"),
        };
    let (near, far) = (steps_from(1e-4), steps_from(1e-3));
    let expected = 10f64.ln() / -lambda.ln();
    assert!(
        ((far - near) - expected).abs() < 3.0,
        "{near} → {far}: {} vs {expected}",
        far - near
    );
}

#[test]
fn outcomes_away_from_the_boundary_do_not_change_with_a_tighter_tolerance() {
    let p = presets::C.params();
    let grid = BasinGrid::default_for(&p, Gait::Walking, 17);
    let loose = basin(&p, &grid, &BasinSettings::default()).unwrap();
    let tight = basin(
        &p,
        &grid,
        &BasinSettings {
            solver: SolverConfig::default().with_tol(1e-14),
            ..BasinSettings::default()
        },
    )
    .unwrap();
    // A cell's fate: the fixed point it arrives at, the kind of failure, or
    // wandering. (When a step fails can jump where an orbit grazes a
    // takeoff, a leg that reaches its rest length in single support or just
    // does not; the fate stays.) Away from the boundary, where the four
    // neighbours share the fate, it does not change, and an arriving cell
    // arrives after as many steps.
    let fate = |o: &Outcome| match o {
        Outcome::Converged { target, .. } => format!("arrives at {target}"),
        Outcome::Failed { failure, .. } => format!("fails: {failure:?}"),
        Outcome::Wandering => "wanders".to_string(),
    };
    let (w, h) = (grid.dx.len(), grid.y.len());
    let mut interior = 0;
    for j in 1..h - 1 {
        for i in 1..w - 1 {
            let (a, b) = (loose.outcomes[j * w + i], tight.outcomes[j * w + i]);
            let neighbours = [(i - 1, j), (i + 1, j), (i, j - 1), (i, j + 1)];
            if neighbours
                .iter()
                .all(|&(x, y)| fate(&loose.outcomes[y * w + x]) == fate(&a))
            {
                interior += 1;
                assert_eq!(fate(&a), fate(&b), "cell ({i}, {j})");
                if let Outcome::Converged { .. } = a {
                    assert_eq!(a, b, "cell ({i}, {j})");
                }
            }
        }
    }
    assert!(interior > 20, "{interior}");
}

#[test]
fn bad_grids_and_settings_are_typed_errors() {
    let p = presets::A.params();
    assert!(matches!(
        BasinGrid::new(Gait::Walking, axis(0.0, -1.0, 0.1), axis(0.9, 1.0, 0.01)),
        Err(BasinError::Axis {
            coordinate: "dx",
            ..
        })
    ));
    assert!(matches!(
        BasinGrid::new(Gait::Walking, axis(0.0, 1.0, 1e-7), axis(0.9, 1.0, 1e-7)),
        Err(BasinError::TooManyCells { .. }) | Err(BasinError::Axis { .. })
    ));
    let grid = BasinGrid::default_for(&p, Gait::Walking, 3);
    for bad in [
        BasinSettings {
            steps: 0,
            ..BasinSettings::default()
        },
        BasinSettings {
            radius: f64::NAN,
            ..BasinSettings::default()
        },
        BasinSettings {
            radius: -1.0,
            ..BasinSettings::default()
        },
    ] {
        let e = basin(&p, &grid, &bad).unwrap_err();
        assert!(
            !e.to_string().is_empty() && e.to_string().starts_with("invalid"),
            "{e}"
        );
    }
}

#[test]
fn a_good_step_always_ends_where_the_next_can_start() {
    // Every walking step that succeeds ends at an apex state (stance leg no
    // longer than l0), so a cell can fail as "not an apex state" only at
    // its start, never after good steps: a step that ended with a longer
    // leg would have missed a takeoff in single support. (129 × 129 cells:
    // with the turning-guard screen of plant::hybrid disabled, this finds
    // such cells; 49 × 49 does not.)
    let settings = BasinSettings::default();
    let mut later = Vec::new();
    let mut failures = 0;
    for pre in [presets::A, presets::B, presets::C] {
        let p = pre.params();
        let grid = BasinGrid::default_for(&p, Gait::Walking, 129);
        let b = basin(&p, &grid, &settings).unwrap();
        for (n, o) in b.outcomes.iter().enumerate() {
            if let Outcome::Failed { failure, step } = *o {
                failures += 1;
                if failure == FailureKind::InvalidApex && step > 0 {
                    later.push((pre.name, n, step));
                }
            }
        }
    }
    assert!(failures > 1000, "the grids reach failures: {failures}");
    assert!(
        later.is_empty(),
        "not an apex state after good steps: {later:?}"
    );
}
