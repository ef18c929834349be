//! wasm-bindgen tests of the glue between the page and the core, run in
//! headless Chromium (`scripts/test.sh`: `cargo test --target wasm32-unknown-unknown --test web`).
#![cfg(target_arch = "wasm32")]

use bslip::model::monitor::GaitStatus;
use bslip::model::params::ParamSpec;
use bslip::web::app::{App, Origin, Ui};
use bslip::web::config::{GaitPref, StartMode};
use bslip::web::protocol::{Request, Response};
use bslip::web::url::{self, ShareState};
use bslip::web::worker;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn ui_a() -> Ui {
    Ui {
        alpha: 69.0,
        k_kn: 14.0,
        energy: 816.0,
        gait: GaitPref::Walking,
        start: StartMode::FixedPoint,
        apex_y: 0.97,
        speed: 1.0,
        push: 0.005,
    }
}

#[wasm_bindgen_test]
fn share_links_round_trip() {
    let s = ShareState {
        alpha: 73.2,
        k: 14_500.0,
        energy: 900.0,
        gait: GaitPref::Running,
        start: StartMode::Apex,
        apex_y: 0.975,
        speed: 0.5,
        autoplay: true,
        projector: true,
    };
    let q = url::query(&s, &[("embed", "1")]);
    let pairs: Vec<(String, String)> = q
        .split('&')
        .map(|kv| {
            let (k, v) = kv.split_once('=').unwrap();
            (k.to_string(), v.to_string())
        })
        .collect();
    let (u, notices) = url::parse(pairs);
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(u.alpha, Some(73.2));
    assert_eq!(u.k, Some(14_500.0));
    assert_eq!(u.energy, Some(900.0));
    assert_eq!(u.apex_y, Some(0.975));
    assert_eq!(u.speed, Some(0.5));
    assert_eq!(u.autoplay, Some(true));
    assert_eq!(u.start, Some(StartMode::Apex));
    assert_eq!(u.gait, Some(GaitPref::Running));
    assert!(u.projector && u.embed);
}

#[wasm_bindgen_test]
fn hostile_and_out_of_range_queries_are_clamped_or_ignored() {
    let (u, notices) = url::parse([
        ("alpha", "120"),
        ("k", "<script>alert(1)</script>"),
        ("energy", "NaN"),
        ("speed", "7"),
        ("preset", "Z"),
        ("panels", "stage,<img src=x>,plots"),
        ("utm_source", "x"),
    ]);
    assert_eq!(u.alpha, Some(89.0));
    assert_eq!(u.k, None);
    assert_eq!(u.energy, None);
    assert_eq!(u.speed, Some(2.0));
    assert_eq!(u.preset, None);
    assert_eq!(u.panels, Some(vec!["stage", "plots"]));
    assert_eq!(notices.len(), 6, "{notices:?}");
    // Notices never echo hostile text.
    assert!(notices.iter().all(|n| !n.contains('<')));
    let (u, _) = url::parse([("k", "1e6"), ("y", "-3")]);
    assert_eq!(u.k, Some(60_000.0));
    assert_eq!(u.apex_y, Some(0.7));
}

#[wasm_bindgen_test]
fn worker_protocol_round_trips_through_json() {
    let req = Request::Analyse {
        id: 7,
        spec: ParamSpec::new(69.0, 14_000.0, 816.0),
    };
    let back: Request = serde_json::from_str(&serde_json::to_string(&req).unwrap()).unwrap();
    assert_eq!(back, req);
    let result = worker::analyse(ParamSpec::new(69.0, 14_000.0, 816.0), || 0.0).unwrap();
    let resp = Response::Analysis {
        id: 7,
        result: Ok(Box::new(result.clone())),
    };
    let text = serde_json::to_string(&resp).unwrap();
    let back: Response = serde_json::from_str(&text).unwrap();
    // The page's JSON parser may round the last bit of a float: compare the numbers.
    let (Response::Analysis { result: Ok(a), .. }, Response::Analysis { result: Ok(b), .. }) =
        (&back, &resp)
    else {
        panic!("{back:?}");
    };
    assert_eq!(a.fixed_points.len(), b.fixed_points.len());
    for (x, y) in a.fixed_points.iter().zip(&b.fixed_points) {
        let (x, y) = (&x.fixed_point, &y.fixed_point);
        assert_eq!(
            (x.gait, x.stable, x.seeds.clone()),
            (y.gait, y.stable, y.seeds.clone())
        );
        assert!(
            (x.y - y.y).abs() <= 1e-15
                && (x.max_abs_eigenvalue - y.max_abs_eigenvalue).abs() <= 1e-15
        );
    }
    assert_eq!(a.walking, b.walking);
    // The stable walking point of A in the browser is the core's (symmetric, |λ| < 1).
    let i = result.walking.expect("A walks");
    let fp = &result.fixed_points[i].fixed_point;
    assert!(fp.stable && fp.dx.unwrap().abs() < 1e-8);
    assert!(result.walking_analysis.is_some());
    // Bad parameters are a message naming the parameter, not a panic.
    let err = worker::analyse(ParamSpec::new(95.0, 14_000.0, 816.0), || 0.0).unwrap_err();
    assert!(err.contains("alpha") && err.contains("90"), "{err}");
}

#[wasm_bindgen_test]
fn map_cells_travel_as_compact_data_and_keep_their_class() {
    use bslip::model::scan::{scan_line, Axis, Cell, Guess, ScanGrid, ScanSettings};
    use bslip::web::protocol::CellData;
    let axis = |from, to, step| Axis { from, to, step };
    let grid = ScanGrid::new(
        axis(68.0, 70.0, 1.0),
        axis(14_000.0, 14_000.0, 1.0),
        axis(816.0, 816.0, 1.0),
    )
    .unwrap();
    let cells = scan_line(
        &grid.line(0),
        &[Guess::default(), Guess::default(), Guess::default()],
        &ScanSettings::new(bslip::model::report::GaitChoice::Both),
    );
    let data: Vec<CellData> = cells.iter().map(CellData::from).collect();
    let text = serde_json::to_string(&data).unwrap();
    let back: Vec<CellData> = serde_json::from_str(&text).unwrap();
    for (c, d) in cells.iter().zip(&back) {
        let c2 = Cell::from(d);
        assert_eq!(c.class, c2.class);
        assert_eq!(c.stable, c2.stable);
        assert_eq!(c.dx.is_some(), c2.dx.is_some());
    }
    // A at 69°, 14 kN/m walks with two symmetric peaks, as in the single-point analysis.
    assert_eq!(
        cells[1].class,
        bslip::model::scan::CellClass::Walking {
            peaks: 2,
            symmetric: true
        }
    );
}

#[wasm_bindgen_test]
fn the_app_restarts_from_the_fixed_point_and_keeps_walking() {
    let mut app = App::new(ui_a());
    app.restart();
    assert!(matches!(
        app.run.as_ref().unwrap().origin,
        Origin::Apex(None)
    ));
    app.awaiting = Some(1);
    let result = worker::analyse(ui_a().spec(), || 0.0).unwrap();
    // A stale answer is ignored.
    app.accept(2, result.clone());
    assert!(app.analysis.is_none());
    app.accept(1, result);
    let run = app.run.as_ref().unwrap();
    assert_eq!(run.origin, Origin::FixedPoint);
    for _ in 0..240 {
        app.advance(1.0 / 60.0);
    }
    match app.run.as_ref().unwrap().tracker.status() {
        GaitStatus::Walking { steps } => assert!(steps >= 6, "{steps}"),
        s => panic!("{s:?}"),
    }
    // The plot window holds at most its span of samples.
    let h = &app.history;
    assert!(h.back().unwrap().time - h.front().unwrap().time <= 3.0 + 1e-9);
}

#[wasm_bindgen_test]
fn a_push_changes_the_apex_and_a_big_one_makes_it_take_off() {
    let mut app = App::new(ui_a());
    app.awaiting = Some(1);
    app.accept(1, worker::analyse(ui_a().spec(), || 0.0).unwrap());
    app.push_pending = Some(0.02);
    for _ in 0..300 {
        app.advance(1.0 / 60.0);
    }
    let status = app.run.as_ref().unwrap().tracker.status();
    assert!(
        app.push_pending.is_none(),
        "the push was applied at an apex"
    );
    assert!(matches!(status, GaitStatus::Failed { .. }), "{status:?}");
}

#[wasm_bindgen_test]
fn without_a_fixed_point_the_run_starts_from_the_apex_height_and_says_why() {
    let ui = Ui {
        alpha: 60.0,
        k_kn: 3.0,
        ..ui_a()
    };
    let mut app = App::new(ui);
    app.awaiting = Some(1);
    app.accept(1, worker::analyse(ui.spec(), || 0.0).unwrap());
    match &app.run {
        Some(run) => {
            assert!(matches!(&run.origin, Origin::Apex(Some(why)) if why.contains("no stable")))
        }
        None => assert!(!app.notices.is_empty()),
    }
}
