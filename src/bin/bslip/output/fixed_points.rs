//! A fixed point as text and JSON, and the first line of a table.

use crate::output::numbers::{fixed, four_digits, given, imaginary, signed};
use bslip::model::maps::fixed_points::FixedPoint;
use bslip::model::plant::params::Params;
use bslip::model::studies::report::FixedPointReport;
use bslip::model::studies::stability::{describe, StabilityWords};
use serde::Serialize;

/// A fixed point as JSON: the report (fixed point, eigenvalues and
/// eigenvectors, gait scalars) and its stability in words.
#[derive(Serialize)]
pub struct FixedPointJson<'a> {
    #[serde(flatten)]
    report: &'a FixedPointReport,
    stability: StabilityWords,
}

impl<'a> FixedPointJson<'a> {
    /// The JSON of `report`.
    pub fn of(report: &'a FixedPointReport) -> FixedPointJson<'a> {
        FixedPointJson {
            report,
            stability: describe(&report.fixed_point),
        }
    }
}

/// `symmetric` or `asymmetric`.
pub fn symmetry(symmetric: bool) -> &'static str {
    if symmetric {
        "symmetric"
    } else {
        "asymmetric"
    }
}

/// The first line of a table: α0, k, Es as given, with k̂ and Ês.
pub fn header(p: &Params) -> String {
    format!(
        "{}  (k^ = {}, Es^ = {})\n",
        given(p),
        four_digits(p.k_hat()),
        four_digits(p.energy_hat())
    )
}

/// A fixed point in two lines, after `label` (`#1`): its gait, stability,
/// apex state, |λ|max and eigenvalues; then its stability in words.
pub fn fixed_point_lines(label: &str, fp: &FixedPoint) -> String {
    let eig: Vec<String> = fp
        .eigenvalues
        .iter()
        .map(|l| {
            if l.im == 0.0 {
                fixed(l.re, 6)
            } else {
                format!("{}{}", fixed(l.re, 6), imaginary(l.im, 6))
            }
        })
        .collect();
    format!(
        "{label} {} {}  dx = {}  y = {} m  |lambda|max = {}  eigenvalues: {}\n   {}\n",
        fp.gait.as_str(),
        if fp.stable { "STABLE" } else { "unstable" },
        fp.dx
            .map(|d| format!("{} m", signed(d, 9)))
            .unwrap_or_else(|| "-".into()),
        fixed(fp.y, 9),
        fixed(fp.max_abs_eigenvalue, 6),
        eig.join(", "),
        describe(fp).sentence
    )
}
