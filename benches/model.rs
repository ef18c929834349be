//! Benchmarks of the simulation core (issue #2 bars: one walking step ≤ 20 µs,
//! the whole fixed-point search at A ≤ 5 ms).
//! (Native only: on wasm32 this is an empty program.)

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use bslip::model::maps::fixed_points::find_walking;
    use bslip::model::maps::fixed_points::SearchConfig;
    use bslip::model::maps::step::walking_step;
    use bslip::model::maps::variational::walking_step_jacobian;
    use bslip::model::plant::apex::WalkingApex;
    use bslip::model::plant::hybrid::SolverConfig;
    use bslip::model::studies::presets::A;
    use bslip::model::studies::report::best;
    use criterion::{black_box, criterion_group, Criterion};

    /// The most stable walking fixed point of example A (the paper's figure
    /// 3A, `model::studies::presets::A`) as an apex.
    fn apex_at_a() -> WalkingApex {
        let search = find_walking(
            &A.params(),
            &SolverConfig::default(),
            &SearchConfig::default(),
        );
        let fp = best(&search.fixed_points).expect("A has a stable fixed point");
        WalkingApex {
            dx: fp.dx.unwrap_or(0.0),
            y: fp.y,
        }
    }

    fn walking_step_at_a(c: &mut Criterion) {
        let (p, cfg, apex) = (A.params(), SolverConfig::default(), apex_at_a());
        c.bench_function("walking_step_A", |b| {
            b.iter(|| walking_step(black_box(&p), &cfg, black_box(apex)))
        });
    }

    fn walking_step_with_jacobian_at_a(c: &mut Criterion) {
        let (p, cfg, apex) = (A.params(), SolverConfig::default(), apex_at_a());
        c.bench_function("walking_step_with_exact_jacobian_A", |b| {
            b.iter(|| walking_step_jacobian(black_box(&p), &cfg, black_box(apex)))
        });
    }

    fn search_at_a(c: &mut Criterion) {
        let p = A.params();
        let cfg = SolverConfig::default();
        let opts = SearchConfig::default();
        c.bench_function("fixed_point_search_A", |b| {
            b.iter(|| find_walking(black_box(&p), &cfg, &opts))
        });
    }

    criterion_group! {
        name = benches;
        config = Criterion::default().sample_size(30);
        targets = walking_step_at_a, walking_step_with_jacobian_at_a, search_at_a
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
