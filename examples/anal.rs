use bslip::model::analysis::analyse;
use bslip::model::fixed_points::{find_walking, SearchConfig};
use bslip::model::hybrid::SolverConfig;
use bslip::model::params::Params;
use bslip::model::step::WalkingApex;
fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let p = Params::paper(args[0], args[1], args[2]).unwrap();
    let cfg = SolverConfig::default();
    for fp in find_walking(&p, &cfg, &SearchConfig::default()).fixed_points {
        let a = analyse(
            &p,
            &cfg,
            WalkingApex {
                dx: fp.dx.unwrap(),
                y: fp.y,
            },
            101,
        )
        .unwrap();
        println!(
            "fp {:?} {} stable={} |l|={:.4}\n  {:?}",
            fp.dx, fp.y, fp.stable, fp.max_abs_eigenvalue, a.summary
        );
        let pat = &a.pattern;
        println!(
            "  ds {:?} stance {:.4}",
            pat.double_support, pat.stance_time
        );
        for i in (0..101).step_by(10) {
            println!(
                "   {:5.1}% fx={:+.3} fy={:.3} dy={:+.4} dek={:+.2} dep={:+.2} ip={:?}",
                pat.percent[i],
                pat.fx[i],
                pat.fy[i],
                pat.dy[i],
                pat.d_ek_x[i],
                pat.d_ep[i],
                pat.pendulum_dy[i]
            );
        }
    }
}
