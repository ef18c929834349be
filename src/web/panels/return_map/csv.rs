//! The basin grid as CSV: the columns of `bslip basin --csv` (dx, y,
//! outcome, target, steps, failure) and `computed`: 1 for a cell the
//! workers iterated, 0 for one inside a block whose corners agree, drawn
//! with the outcome of its nearest computed cell (`BasinFill::painted`).
//! Cells not reached yet are left out.

use super::state::ReturnMap;
use bslip::model::maps::gait::Gait;
use bslip::model::studies::basin::Outcome;

/// The CSV header.
pub const HEADER: &str = "dx,y,outcome,target,steps,failure,computed";

/// The basin's cells as CSV, rows of constant y, Δx growing; None without a basin.
pub fn basin_csv(rm: &ReturnMap) -> Option<String> {
    let g = rm.grid()?;
    let painted = rm.fill().painted();
    let cols = g.dx.len();
    let mut out = String::with_capacity(painted.len() * 40);
    out.push_str(HEADER);
    out.push('\n');
    for (n, cell) in painted.iter().enumerate() {
        let Some((o, computed)) = cell else {
            continue;
        };
        let s = g.state(n % cols, n / cols);
        let dx = match g.gait {
            Gait::Walking => format!("{}", s[0]),
            Gait::Running => String::new(),
        };
        let rest = match *o {
            Outcome::Converged { target, steps } => format!("converged,{target},{steps},"),
            Outcome::Failed { failure, step } => format!("failed,,{step},{}", failure.code()),
            Outcome::Wandering => "wandering,,,".to_string(),
        };
        out.push_str(&format!("{dx},{},{rest},{}\n", s[1], u8::from(*computed)));
    }
    Some(out)
}
