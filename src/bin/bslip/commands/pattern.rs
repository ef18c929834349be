//! `bslip pattern`: the stance-phase pattern (the paper's figure 3) of the
//! most stable fixed point ([`best`]): one leg from touchdown to takeoff, as
//! a table or CSV.

use crate::failure::Failure;
use crate::output::fixed_points::symmetry;
use crate::output::numbers::{fixed, given, signed};
use crate::runners::gaits::most_stable;
use crate::usage::flags::ParamArgs;
use crate::usage::parse::{integer, named};
use bslip::model::maps::gait::Gait;
use bslip::model::plant::params::Params;
use bslip::model::studies::analysis::{Analysis, StancePattern};
use bslip::model::studies::report::FixedPointReport;
use clap::Args;
use std::fmt::Write as _;

/// Arguments of `bslip pattern`.
#[derive(Args, Debug, Clone, Copy)]
pub struct PatternArgs {
    #[command(flatten)]
    params: ParamArgs,
    /// Which gait's fixed points to consider.
    #[arg(long, default_value_t = Gait::Walking, value_parser = named(Gait::BOTH, Gait::as_str))]
    gait: Gait,
    /// Number of samples over the stance.
    #[arg(long, default_value_t = 101, allow_hyphen_values = true, value_parser = integer("samples", 2, 100_000))]
    samples: u32,
    /// Print CSV instead of a table.
    #[arg(long)]
    csv: bool,
}

/// Runs `pattern`.
pub fn run(args: &PatternArgs) -> Result<String, Failure> {
    let p = args.params.params()?;
    let (r, a) = most_stable(&p, args.gait, args.samples as usize).map_err(Failure::Nothing)?;
    Ok(if args.csv { csv(&a) } else { table(&p, &r, &a) })
}

/// The CSV columns of `bslip pattern --csv`.
const CSV_HEADER: &str =
    "percent_stance,time_s,fx_bw,fy_bw,dy_m,d_ek_x_J,d_ep_J,pendulum_dy_m,double_support";

/// Decimals of the numeric CSV columns.
const CSV_DECIMALS: [usize; 8] = [6, 9, 9, 9, 9, 9, 9, 9];

/// Sample `i` of the pattern: the numeric CSV columns, in their order.
fn sample(pat: &StancePattern, i: usize) -> [f64; 8] {
    [
        pat.percent[i],
        pat.time[i],
        pat.fx[i],
        pat.fy[i],
        pat.dy[i],
        pat.d_ek_x[i],
        pat.d_ep[i],
        pat.pendulum_dy[i],
    ]
}

fn csv(a: &Analysis) -> String {
    let pat = &a.pattern;
    let mut out = String::from(CSV_HEADER);
    out.push('\n');
    for i in 0..pat.percent.len() {
        let mut columns: Vec<String> = sample(pat, i)
            .iter()
            .zip(CSV_DECIMALS)
            .map(|(v, decimals)| fixed(*v, decimals))
            .collect();
        columns.push(u8::from(pat.in_double_support(i)).to_string());
        let _ = writeln!(out, "{}", columns.join(","));
    }
    out
}

fn table(p: &Params, r: &FixedPointReport, a: &Analysis) -> String {
    let mut out = String::new();
    // The gait's scalars as `fixed-points` gives them (SUMMARY_SAMPLES over
    // the stance), whatever --samples: counted on 2 samples A had no peak.
    let s = r.summary.as_ref().unwrap_or(&a.summary);
    let fp = &r.fixed_point;
    let _ = writeln!(
        out,
        "stable {} fixed point at {}: y* = {} m{}",
        fp.gait,
        given(p),
        fixed(fp.y, 6),
        fp.dx
            .map(|d| format!(", dx* = {} m", signed(d, 6)))
            .unwrap_or_default()
    );
    let _ = writeln!(
        out,
        "stance {} s, {} vertical GRF peak(s), {}, recovery {} %, COM excursion {} m",
        fixed(a.pattern.stance_time, 4),
        s.peaks,
        symmetry(s.symmetric),
        fixed(s.recovery_percent, 1),
        fixed(s.vertical_excursion, 4)
    );
    let _ = writeln!(
        out,
        "{:>8} {:>8} {:>8} {:>9} {:>9} {:>9} {:>9}  DS",
        "%stance", "Fx[bw]", "Fy[bw]", "dy[m]", "dEkx[J]", "dEp[J]", "IPdy[m]"
    );
    let pat = &a.pattern;
    let stride = (pat.percent.len() / 20).max(1);
    for i in (0..pat.percent.len()).step_by(stride) {
        let [percent, _, fx, fy, dy, d_ek_x, d_ep, pendulum_dy] = sample(pat, i);
        let _ = writeln!(
            out,
            "{:>8} {:>8} {:>8} {:>9} {:>9} {:>9} {:>9}  {}",
            fixed(percent, 1),
            signed(fx, 3),
            fixed(fy, 3),
            signed(dy, 4),
            signed(d_ek_x, 2),
            signed(d_ep, 2),
            signed(pendulum_dy, 4),
            if pat.in_double_support(i) { "*" } else { "" }
        );
    }
    out
}
