use bslip::model::hybrid::SolverConfig;
use bslip::model::params::Params;
use bslip::model::step::{walking_step, WalkingApex};
fn main() {
    let p = Params::paper(69.0, 14000.0, 816.0).unwrap();
    let cfg = SolverConfig::default();
    let mut acc = 0.0;
    for _ in 0..100000 {
        acc += walking_step(
            &p,
            &cfg,
            WalkingApex {
                dx: 0.0,
                y: 0.9708346674,
            },
        )
        .unwrap()
        .apex
        .y;
    }
    println!("{acc}");
}
