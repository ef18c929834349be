//! Benchmarks of the simulation core (issue #2 bars: one walking step ≤ 20 µs,
//! the whole fixed-point search at A ≤ 5 ms).
//! (Native only: on wasm32 this is an empty program.)

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use bslip::model::maps::fixed_points::SearchConfig;
    use bslip::model::maps::search::find_walking;
    use bslip::model::maps::step::walking_step;
    use bslip::model::maps::variational::walking_step_jacobian;
    use bslip::model::plant::apex::WalkingApex;
    use bslip::model::plant::hybrid::SolverConfig;
    use bslip::model::plant::params::Params;
    use criterion::{black_box, criterion_group, Criterion};

    /// Example A of the paper's figure 3 (Geyer, Seyfarth & Blickhan 2006;
    /// parameters as in `docs/reproduction.md`): α0 = 69°, k = 14 kN/m, Es = 816 J.
    fn params_a() -> Params {
        Params::paper(69.0, 14_000.0, 816.0).expect("valid parameters")
    }

    fn walking_step_at_a(c: &mut Criterion) {
        let p = params_a();
        let cfg = SolverConfig::default();
        let fp = find_walking(&p, &cfg, &SearchConfig::default())
            .fixed_points
            .into_iter()
            .find(|f| f.stable)
            .expect("A has a stable fixed point");
        let apex = WalkingApex {
            dx: fp.dx.unwrap_or(0.0),
            y: fp.y,
        };
        c.bench_function("walking_step_A", |b| {
            b.iter(|| walking_step(black_box(&p), &cfg, black_box(apex)))
        });
    }

    fn walking_step_with_jacobian_at_a(c: &mut Criterion) {
        let p = params_a();
        let cfg = SolverConfig::default();
        let fp = find_walking(&p, &cfg, &SearchConfig::default())
            .fixed_points
            .into_iter()
            .find(|f| f.stable)
            .expect("A has a stable fixed point");
        let apex = WalkingApex {
            dx: fp.dx.unwrap_or(0.0),
            y: fp.y,
        };
        c.bench_function("walking_step_with_exact_jacobian_A", |b| {
            b.iter(|| walking_step_jacobian(black_box(&p), &cfg, black_box(apex)))
        });
    }

    fn search_at_a(c: &mut Criterion) {
        let p = params_a();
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
