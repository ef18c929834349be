//! Benchmarks of continuation (issue #19's bars, native): the branch of A
//! in k from 5 to 30 kN/m with its changes (bar ≤ 50 ms), and every
//! boundary at 816 J in 60–80° × 5–30 kN/m (bar ≤ 1 s) against the full
//! grid scan of the same slice (81 × 101 cells) in the same run. The
//! boundaries and the scan run their jobs on rayon's pool, as the CLI does.
//! (Native only: on wasm32 this is an empty program.)

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use bslip::model::maps::fixed_points::find_walking;
    use bslip::model::maps::fixed_points::SearchConfig;
    use bslip::model::maps::gait::{Gait, GaitChoice};
    use bslip::model::maps::param::Param;
    use bslip::model::plant::hybrid::SolverConfig;
    use bslip::model::studies::continuation::{
        coarse_cell, coarse_jobs, first_of_each, merge, segment_jobs, trace_seed, trace_segment,
        uncovered, BoundariesConfig, Change, Continuation, ContinuationConfig, Curve, Period,
        Start, MAX_ROUNDS,
    };
    use bslip::model::studies::presets::A;
    use bslip::model::studies::report::best;
    use bslip::model::studies::scan::{
        line_hints, line_phases, refine_grid, scan_line, Axis, Cell, ScanGrid, ScanSettings,
    };
    use criterion::{black_box, criterion_group, Criterion};
    use rayon::prelude::*;

    /// The branch of A's stable gait in k, both ways from 14 kN/m (to 5
    /// and to 30 kN/m), with every change located.
    fn branch_of_a(c: &mut Criterion) {
        let p = A.params();
        let fp = best(
            &find_walking(&p, &SolverConfig::default(), &SearchConfig::default()).fixed_points,
        )
        .cloned()
        .expect("A is stable");
        let cfg = ContinuationConfig::default();
        c.bench_function("continue_A_in_k_5_to_30_kN", |b| {
            b.iter(|| {
                let mut changes = 0;
                for to in [5000.0, 30_000.0] {
                    let start = Start {
                        params: p,
                        gait: Gait::Walking,
                        period: Period::One,
                        state: [fp.dx.unwrap(), fp.y],
                        param: Param::Stiffness,
                        to,
                    };
                    changes += Continuation::new(&start, &cfg).unwrap().run().changes.len();
                }
                black_box(changes)
            })
        });
    }

    /// Every boundary at 816 J (the CLI's jobs on rayon's pool).
    fn boundaries_816(c: &mut Criterion) {
        let cfg = BoundariesConfig::figure_4b(816.0);
        c.bench_function("boundaries_816J_60_80_deg_5_30_kN", |b| {
            b.iter(|| {
                let cells: Vec<_> = coarse_jobs(&cfg)
                    .unwrap()
                    .par_iter()
                    .map(|j| coarse_cell(j, &cfg))
                    .collect();
                let seeds: Vec<Change> = segment_jobs(&cells, &cfg)
                    .par_iter()
                    .flat_map_iter(|j| trace_segment(j, &cfg))
                    .collect();
                let (mut curves, mut tried): (Vec<Curve>, Vec<Change>) = (Vec::new(), Vec::new());
                for _ in 0..MAX_ROUNDS {
                    let todo = first_of_each(uncovered(&seeds, &curves, &tried));
                    if todo.is_empty() {
                        break;
                    }
                    curves.extend(
                        todo.par_iter()
                            .filter_map(|s| trace_seed(s, &cfg))
                            .collect::<Vec<_>>(),
                    );
                    tried.extend(todo);
                }
                black_box(merge(curves).len())
            })
        });
    }

    /// The full grid scan of the same slice (81 × 101 cells), each phase's
    /// lines on rayon's pool, as `bslip scan` does.
    fn scan_816(c: &mut Criterion) {
        let grid = ScanGrid::new(
            Axis {
                from: 60.0,
                to: 80.0,
                step: 0.25,
            },
            Axis {
                from: 5000.0,
                to: 30_000.0,
                step: 250.0,
            },
            Axis::single(816.0),
        )
        .unwrap();
        let settings = ScanSettings::new(GaitChoice::Walking);
        c.bench_function("scan_816J_81x101_parallel", |b| {
            b.iter(|| {
                let mut lines: Vec<Option<Vec<Cell>>> = vec![None; grid.lines()];
                for phase in line_phases(&grid) {
                    let done: Vec<(usize, Vec<Cell>)> = phase
                        .into_par_iter()
                        .map(|l| {
                            (
                                l,
                                scan_line(&grid.line(l), &line_hints(&grid, l, &lines), &settings),
                            )
                        })
                        .collect();
                    for (l, cells) in done {
                        lines[l] = Some(cells);
                    }
                }
                let mut cells: Vec<Cell> = lines.into_iter().flatten().flatten().collect();
                refine_grid(&grid, &mut cells, &settings);
                black_box(cells.len())
            })
        });
    }

    criterion_group! {
        name = branch;
        config = Criterion::default().sample_size(20);
        targets = branch_of_a
    }
    criterion_group! {
        name = slices;
        config = Criterion::default().sample_size(10);
        targets = boundaries_816, scan_816
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::branch, native::slices);

#[cfg(target_arch = "wasm32")]
fn main() {}
