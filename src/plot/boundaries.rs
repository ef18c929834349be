//! Boundary curves over figure 4b's cells: each curve of
//! `model::studies::continuation` drawn in its kind's colour and line
//! style, bold where it bounds a stable gait and faint where it does not,
//! with one legend entry per kind.

use super::domains::{draw_domain_map_with, DomainMap};
use super::layout::DrawResult;
use crate::model::studies::continuation::Curve;
use crate::model::studies::scan::Cell;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The colour and dash of a curve kind (its `ChangeKind::code`).
pub fn curve_style(kind: &str) -> (RGBColor, bool) {
    match kind {
        "fold" => (RGBColor(0, 0, 0), false),
        "pitchfork" => (RGBColor(30, 80, 200), false),
        "neimark_sacker" => (RGBColor(200, 30, 30), false),
        "period_doubling" => (RGBColor(20, 140, 40), true),
        _ => (RGBColor(110, 110, 110), true),
    }
}

/// A curve kind in the legend.
pub fn curve_label(kind: &str) -> &'static str {
    match kind {
        "fold" => "fold (λ = +1, gaits meet and vanish)",
        "pitchfork" => "branch point (symmetric ⇄ asymmetric)",
        "neimark_sacker" => "Neimark–Sacker (complex pair, |λ| = 1)",
        "period_doubling" => "period doubling (λ = −1)",
        _ => "end of a gait (a step stops existing)",
    }
}

/// Draws figure 4b's map of `cells` with `curves` over it.
pub fn draw_domain_map_with_curves<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    cells: &[Cell],
    map: &DomainMap,
    curves: &[Curve],
) -> DrawResult<DB> {
    let kn = |k: f64| k / 1000.0;
    let (a0, a1) = map.alpha_range;
    let (k0, k1) = (kn(map.k_range.0), kn(map.k_range.1));
    let inside = move |(a, k): (f64, f64)| a >= a0 && a <= a1 && k >= k0 && k <= k1;
    draw_domain_map_with(area, cells, map, &mut |chart| {
        let mut kinds: Vec<&'static str> = Vec::new();
        for c in curves {
            let code = c.kind.code();
            let (color, dashed) = curve_style(code);
            let pts: Vec<((f64, f64), bool)> = c
                .points
                .iter()
                .map(|p| ((p.alpha_deg, kn(p.k)), p.bounds_stability))
                .collect();
            for w in pts.windows(2) {
                let seg = vec![w[0].0, w[1].0];
                if !inside(w[0].0) && !inside(w[1].0) {
                    continue;
                }
                let bold = w[0].1 || w[1].1;
                let style = if bold {
                    color.stroke_width(2)
                } else {
                    color.mix(0.35).stroke_width(1)
                };
                if dashed {
                    chart.draw_series(DashedLineSeries::new(seg, 5, 3, style))?;
                } else {
                    chart.draw_series(LineSeries::new(seg, style))?;
                }
            }
            if !kinds.contains(&code) {
                kinds.push(code);
            }
        }
        for code in kinds {
            let (color, _) = curve_style(code);
            chart
                .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
                .label(curve_label(code))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 14, y)], color.stroke_width(2))
                });
        }
        Ok(())
    })
}
