//! Benchmarks of the parameter-domain scan (issue #4 bar: the 81 × 101 slice
//! α0 60°–80° by 0.25°, k 5–30 kN/m by 250 N/m at 816 J in ≤ 10 s on two
//! cores; that full slice is timed with the CLI, see docs/reproduction.md).
//! Here: one line of that slice through A and B, and a small slice around
//! the examples, sequentially.
//! (Native only: on wasm32 this is an empty program.)

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use bslip::model::maps::gait::GaitChoice;
    use bslip::model::studies::presets::{A, B, FIGURE_3};
    use bslip::model::studies::scan::{
        scan_cell, scan_grid, scan_line, Axis, Guess, ScanGrid, ScanSettings,
    };
    use criterion::{black_box, criterion_group, Criterion};

    fn axis(from: f64, to: f64, step: f64) -> Axis {
        Axis { from, to, step }
    }

    /// One line of the slice: k = 14 kN/m (A and B), α0 60°–80° by 0.25°.
    fn line_through_a_and_b(c: &mut Criterion) {
        assert_eq!((A.stiffness, A.energy), (B.stiffness, B.energy));
        let grid = ScanGrid::new(
            axis(60.0, 80.0, 0.25),
            Axis::single(A.stiffness),
            Axis::single(A.energy),
        )
        .expect("valid grid");
        let settings = ScanSettings::new(GaitChoice::Walking);
        let points = grid.line(0);
        c.bench_function("scan_line_81_cells_k14000_816J", |b| {
            b.iter(|| scan_line(black_box(&points), &[], &settings))
        });
    }

    /// A 17 × 11 slice around A, B and C (α0 66°–78° by 0.75°, k 10–30 kN/m by 2 kN/m).
    fn small_slice(c: &mut Criterion) {
        let (alpha, k) = (axis(66.0, 78.0, 0.75), axis(10_000.0, 30_000.0, 2_000.0));
        let inside = |a: &Axis, v: f64| (a.from..=a.to).contains(&v);
        assert!(FIGURE_3.iter().all(|p| inside(&alpha, p.alpha_deg)
            && inside(&k, p.stiffness)
            && p.energy == A.energy));
        let grid = ScanGrid::new(alpha, k, Axis::single(A.energy)).expect("valid grid");
        let settings = ScanSettings::new(GaitChoice::Walking);
        c.bench_function("scan_slice_17x11_816J", |b| {
            b.iter(|| scan_grid(black_box(&grid), &settings))
        });
    }

    /// The cells of the page's `window.bslipBench().cellsMs`
    /// (src/web/bench.rs): α0 = 69°, k 5–30 kN/m by 2.5 kN/m at 816 J, each
    /// `scan_cell` for both gaits without hints.
    fn cells_line(c: &mut Criterion) {
        let grid = ScanGrid::new(
            Axis::single(69.0),
            axis(5000.0, 30_000.0, 2500.0),
            Axis::single(816.0),
        )
        .expect("valid grid");
        let settings = ScanSettings::new(GaitChoice::Both);
        c.bench_function("scan_cells_11_alpha69_816J_both", |b| {
            b.iter(|| {
                for i in 0..grid.k().len() {
                    black_box(scan_cell(
                        &grid.params(0, i, 0),
                        &settings,
                        &Guess::default(),
                    ));
                }
            })
        });
    }

    criterion_group! {
        name = benches;
        config = Criterion::default().sample_size(10);
        targets = line_through_a_and_b, small_slice, cells_line
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
