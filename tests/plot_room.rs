//! Every figure drawn into areas too small for its axes: it must neither
//! panic nor fail, from a single pixel up to the size where it fits. The
//! page draws the stance pattern into any canvas it is given, at any theme
//! scale (a hidden canvas is 50 × 50 device pixels), and `bslip figure
//! --size` allows 100 × 100. Tests run with overflow checks on, so plotters'
//! arithmetic on an area of negative size panics here (in the page's
//! release build it wrapped and hung the page). Native only: the SVG
//! backend is a native dependency.
#![cfg(not(target_arch = "wasm32"))]

use bslip::model::maps::fixed_points::find_walking;
use bslip::model::maps::fixed_points::SearchConfig;
use bslip::model::maps::gait::{Gait, GaitChoice};
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::studies::basin::{basin, BasinGrid, BasinSettings};
use bslip::model::studies::presets;
use bslip::model::studies::report::analyse_fixed_point;
use bslip::model::studies::scan::{scan_grid, speed_summary, Axis, ScanGrid, ScanSettings};
use bslip::plot::basin::{draw_basin, BasinView};
use bslip::plot::{
    draw_domain_map, draw_energy_domains, draw_speed_panel, draw_stance_pattern,
    draw_stance_patterns, has_room, DomainMap, PatternStyle, StanceAxes,
};
use plotters::prelude::*;

/// Widths and heights tried: every size up to 60 px, then coarser.
fn sizes() -> Vec<u32> {
    (1..=60).chain((64..=200).step_by(8)).collect()
}

/// Draws with `draw` into an SVG of every (w, h) of `sizes`, w and h
/// varied one at a time and together; `what` names the figure.
fn each_size(what: &str, draw: impl Fn(&DrawingArea<SVGBackend, plotters::coord::Shift>) -> bool) {
    let s = sizes();
    let dims = s
        .iter()
        .map(|&v| (v, v))
        .chain(s.iter().map(|&v| (v, 400)))
        .chain(s.iter().map(|&v| (400, v)));
    for (w, h) in dims {
        let mut out = String::new();
        let root = SVGBackend::with_string(&mut out, (w, h)).into_drawing_area();
        assert!(draw(&root), "{what} at {w} × {h} px returned an error");
        root.present().unwrap();
    }
}

#[test]
fn has_room_measures_signed_extents() {
    let mut out = String::new();
    let root = SVGBackend::with_string(&mut out, (100, 40)).into_drawing_area();
    assert!(has_room(&root, 100, 40));
    assert!(!has_room(&root, 101, 40));
    assert!(!has_room(&root, 100, 41));
    // A title taller than the area leaves an area of negative height,
    // which dim_in_pixel would report as about 4e9 px.
    let rest = root.titled("title", ("sans-serif", 60)).unwrap();
    assert!(!has_room(&rest, 0, 0));
}

#[test]
fn the_stance_pattern_draws_in_any_area_at_any_scale() {
    let p = presets::A.params();
    let cfg = SolverConfig::default();
    let fps = find_walking(&p, &cfg, &SearchConfig::default()).fixed_points;
    let fp = fps.iter().find(|f| f.stable).expect("A has a stable point");
    let a = analyse_fixed_point(&p, &cfg, fp, 101).expect("A's gait is analysed");
    let axes = StanceAxes::fit(&[&a.pattern]);
    // The page's scales: default theme at 1 and 2 device pixels per CSS
    // pixel, the projector theme at both.
    for scale in [1.0, 1.4, 2.0, 2.8] {
        let style = PatternStyle {
            scale,
            ..PatternStyle::default()
        };
        each_size(&format!("the stance pattern at scale {scale}"), |area| {
            draw_stance_pattern(area, &a.pattern, "A", &axes, &style).is_ok()
        });
    }
    each_size("figure 3", |area| {
        draw_stance_patterns(area, &[("A", &a.pattern), ("A again", &a.pattern)]).is_ok()
    });
}

#[test]
fn the_domain_maps_draw_in_any_area() {
    let g = ScanGrid::new(
        Axis {
            from: 68.0,
            to: 70.0,
            step: 1.0,
        },
        Axis {
            from: 14_000.0,
            to: 16_000.0,
            step: 1000.0,
        },
        Axis::single(816.0),
    )
    .unwrap();
    let cells = scan_grid(&g, &ScanSettings::new(GaitChoice::Walking));
    let speeds = speed_summary(&cells);
    let map = DomainMap::fit(&cells, "Es = 816 J");
    each_size("figure 4b", |area| {
        draw_domain_map(area, &cells, &map).is_ok()
    });
    each_size("the speed panel", |area| {
        draw_speed_panel(area, &speeds).is_ok()
    });
    each_size("figure 4a", |area| {
        draw_energy_domains(area, &[(816.0, &cells), (816.0, &cells)], &speeds, 2).is_ok()
    });
}

#[test]
fn the_basin_draws_in_any_area() {
    let p = presets::A.params();
    let grid = BasinGrid::new(
        Gait::Walking,
        Axis {
            from: -0.02,
            to: 0.02,
            step: 0.02,
        },
        Axis {
            from: 0.96,
            to: 1.0,
            step: 0.02,
        },
    )
    .unwrap();
    let b = basin(&p, &grid, &BasinSettings::default()).unwrap();
    let fixed_points =
        find_walking(&p, &SolverConfig::default(), &SearchConfig::default()).fixed_points;
    for title in ["", "basin of attraction, A"] {
        let view = BasinView {
            basin: &b,
            fixed_points: &fixed_points,
            steps: 30,
            title,
        };
        each_size("the basin", |area| draw_basin(area, &view).is_ok());
    }
}
