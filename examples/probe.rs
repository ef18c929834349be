use bslip::model::fixed_points::{find_running, find_walking, SearchConfig};
use bslip::model::hybrid::SolverConfig;
use bslip::model::params::Params;
use std::time::Instant;
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (a, k, e): (f64, f64, f64) = (
        args[0].parse().unwrap(),
        args[1].parse().unwrap(),
        args[2].parse().unwrap(),
    );
    let tol = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(1e-12);
    let running = args.get(4).is_some();
    let p = Params::paper(a, k, e).unwrap();
    let cfg = SolverConfig::default().with_tol(tol);
    let t = Instant::now();
    let s = if running {
        find_running(&p, &cfg, &SearchConfig::default())
    } else {
        find_walking(&p, &cfg, &SearchConfig::default())
    };
    let el = t.elapsed();
    for f in &s.fixed_points {
        println!(
            "{:?} dx={:?} y={:.10} eig={:?} max={:.6} stable={} res={:.1e} by={:?} seeds={:?}",
            f.gait,
            f.dx,
            f.y,
            f.eigenvalues,
            f.max_abs_eigenvalue,
            f.stable,
            f.residual,
            f.found_by,
            f.seeds
        );
    }
    for (j, o) in s.seed_outcomes.iter().enumerate() {
        println!("  seed {j} {:.4} {:?}", s.seed_heights[j], o);
    }
    println!("evals {} time {:?}", s.evaluations, el);
}
