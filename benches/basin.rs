//! Benchmark of the basin of attraction (issue #9): the default 101 × 101
//! grid at example A (α0 = 69°, k = 14 kN/m, Es = 816 J; N = 30 steps,
//! radius 0.01 l0), sequentially (`model::studies::basin::basin`). The CLI
//! runs the rows in parallel; `bslip basin --alpha 69 --k 14000 --energy 816
//! --csv` is timed with /usr/bin/time (README, `docs/basins.md`).
//! (Native only: on wasm32 this is an empty program.)

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use bslip::model::maps::gait::Gait;
    use bslip::model::studies::basin::{basin, BasinGrid, BasinSettings};
    use bslip::model::studies::presets::A;
    use criterion::{black_box, criterion_group, Criterion};

    /// The 101 × 101 basin at A.
    fn basin_at_a(c: &mut Criterion) {
        let p = A.params();
        let grid = BasinGrid::default_for(&p, Gait::Walking, 101);
        assert_eq!(grid.cells(), 101 * 101);
        let settings = BasinSettings::default();
        c.bench_function("basin_101x101_A", |b| {
            b.iter(|| basin(black_box(&p), &grid, &settings).expect("valid settings"))
        });
    }

    criterion_group! {
        name = benches;
        config = Criterion::default().sample_size(10);
        targets = basin_at_a
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
