//! Tests of the page's core (`src/web/state`), natively: `cargo test -p
//! bslip-web --test state` (run by `cargo test --workspace`).

use bslip::model::maps::failure::StepFailure;
use bslip::model::maps::gait::Gait;
use bslip::model::maps::monitor::GaitStatus;
use bslip::model::plant::params::{ParamSpec, Params};
use bslip::model::studies::presets;
use bslip::model::studies::scan::Guess;
use bslip_web::state::app::{App, Receipt};
use bslip_web::state::choices::{Choice, Choices, Panels, StartMode};
use bslip_web::state::compute as worker;
use bslip_web::state::config;
use bslip_web::state::protocol::{self, Request};
use bslip_web::state::quantity::{self, Units};
use bslip_web::state::run::{status_text, Origin};
use bslip_web::state::text;
use bslip_web::state::url;

/// Preset A from its fixed point, paused (the page plays it; the tests
/// say when).
fn a() -> Choices {
    Choices {
        play: false,
        ..Choices::default()
    }
}

/// The query pairs of `q` ("k=v&k=v").
fn pairs(q: &str) -> Vec<(String, String)> {
    q.split('&')
        .map(|kv| {
            let (k, v) = kv.split_once('=').unwrap();
            (k.to_string(), v.to_string())
        })
        .collect()
}

#[test]
fn share_links_round_trip() {
    let c = Choices {
        alpha_deg: 73.2,
        stiffness: 14_500.0,
        energy: 900.0,
        gait: Gait::Running,
        start: StartMode::Apex,
        apex_y: 0.975,
        speed: 0.5,
        play: true,
        projector: true,
        ..Choices::default()
    };
    let q = url::query(&c, &[("embed", "1")]);
    let (changes, notices) = url::parse(pairs(&q));
    assert!(notices.is_empty(), "{notices:?}");
    // The link reproduces every choice it carries (k in N/m, not kN/m),
    // and autoplay=1 plays the embedded page.
    assert_eq!(
        Choices::default().with(changes),
        Choices { embed: true, ..c },
        "{q}"
    );
    assert!(q.contains("k=14500") && q.contains("alpha=73.2"), "{q}");
    // A paused page's link, and one from the fixed point, too (it carries
    // no apex height: that of the page it opens is kept).
    let paused = Choices {
        play: false,
        start: StartMode::FixedPoint,
        apex_y: 0.97,
        ..c
    };
    let q = url::query(&paused, &[]);
    assert!(!pairs(&q).iter().any(|(k, _)| k == "y"), "{q}");
    assert_eq!(Choices::default().with(url::parse(pairs(&q)).0), paused);
    // The presentation layout and the panels chosen travel too; the
    // layout's own panels are not repeated.
    let present = Choices::default().with([Choice::Present(true)]);
    let q = url::query(&present, &[]);
    assert!(
        q.contains("layout=present") && !q.contains("panels="),
        "{q}"
    );
    assert_eq!(Choices::default().with(url::parse(pairs(&q)).0), present);
    for names in [&["map", "returnmap"][..], &["stage", "plots", "pattern"]] {
        for base in [Choices::default(), present] {
            let c = base.with([Choice::Panels(Panels::of(names))]);
            let q = url::query(&c, &[]);
            assert!(q.contains(&format!("panels={}", names.join(","))), "{q}");
            assert_eq!(Choices::default().with(url::parse(pairs(&q)).0), c, "{q}");
        }
    }
}

#[test]
fn a_preset_in_the_url_comes_first_and_an_embed_waits_for_play() {
    // Explicit values override the preset wherever it stands.
    let (changes, notices) = url::parse([("alpha", "71"), ("preset", "b"), ("embed", "1")]);
    assert!(notices.is_empty(), "{notices:?}");
    let c = Choices::default().with(changes);
    assert_eq!(
        (c.alpha_deg, c.stiffness, c.energy),
        (71.0, 14_000.0, 816.0)
    );
    assert_eq!(c.gait, presets::B.gait);
    assert!(c.embed && !c.play, "an embedded page waits for Play");
    let (changes, _) = url::parse([("autoplay", "1"), ("embed", "1")]);
    assert!(
        Choices::default().with(changes).play,
        "unless autoplay says so"
    );
    let (changes, _) = url::parse([("preset", "running")]);
    let c = Choices::default().with(changes);
    assert_eq!((c.gait, c.energy, c.play), (Gait::Running, 1785.0, true));
}

#[test]
fn hostile_and_out_of_range_queries_are_clamped_or_ignored() {
    let (changes, notices) = url::parse([
        ("alpha", "120"),
        ("k", "<script>alert(1)</script>"),
        ("energy", "NaN"),
        ("speed", "7"),
        ("preset", "Z"),
        ("panels", "stage,<img src=x>,plots"),
        ("utm_source", "x"),
    ]);
    assert_eq!(
        changes,
        [
            Choice::Alpha(89.0),
            Choice::Speed(2.0),
            Choice::Panels(Panels::of(&["stage", "plots"])),
        ]
    );
    let panels = Choices::default().with(changes).panels.unwrap();
    assert!(panels.contains("stage") && panels.contains("plots") && !panels.contains("map"));
    assert_eq!(notices.len(), 6, "{notices:?}");
    assert!(notices.contains(&"ignored preset: expected A, B, C or running".to_string()));
    // Notices never echo hostile text.
    assert!(notices.iter().all(|n| !n.contains('<')));
    let (changes, _) = url::parse([("k", "1e6"), ("y", "-3")]);
    assert_eq!(changes, [Choice::Stiffness(60_000.0), Choice::ApexY(0.7)]);
    let (changes, notices) = url::parse([("gait", "flying"), ("start", "nope")]);
    assert!(changes.is_empty());
    assert_eq!(
        notices,
        [
            "ignored gait: expected walking or running",
            "ignored start: expected fp or apex"
        ]
    );
}

#[test]
fn k_is_in_n_per_m_everywhere_but_on_its_slider() {
    let k = quantity::STIFFNESS;
    // The slider and number box show kN/m; the choices hold N/m.
    assert_eq!(k.text(14_350.0), "14.35");
    assert_eq!(k.si(14.35), 14_350.0);
    assert_eq!(k.choice(k.si(20.0)), Choice::Stiffness(20_000.0));
    assert_eq!(k.get(&a()), 14_000.0);
    // A number box clamps in the units it shows, the URL in SI units.
    assert_eq!(
        k.limit("k", 100.0, Units::Shown),
        (
            60.0,
            Some("k = 100 is outside 2–60 kN/m: using 60".to_string())
        )
    );
    assert_eq!(k.limit("k", 14_000.0, Units::Si), (14_000.0, None));
    assert_eq!(k.allowed(Units::Si), "2000–60000 N/m");
    assert_eq!(quantity::APEX_Y.text(0.975), "0.975");
    assert_eq!(quantity::ENERGY.text(816.0), "816");
    // A map click and a slider make the same choice of the same k.
    let mut by_slider = App::new(a());
    by_slider.choose([k.choice(k.si(7.25))]);
    let mut by_click = App::new(a());
    by_click.choose([Choice::Stiffness(7_250.0)]);
    assert_eq!(by_slider.choices, by_click.choices);
    assert_eq!(by_slider.params, by_click.params);
}

#[test]
fn numbers_in_messages_are_compact_and_never_negative_zero() {
    assert_eq!(text::num(1e308), "1e308");
    assert_eq!(text::num(f64::MAX), "1.79769e308");
    assert_eq!(text::num(5e-324), "5e-324");
    assert_eq!(text::num(0.1 + 0.2), "0.3");
    assert_eq!(text::num(-0.0), "0");
    assert_eq!(text::num(60_000.0), "60000");
    assert_eq!(text::num(0.975), "0.975");
    assert_eq!(text::num(f64::INFINITY), "∞");
    assert_eq!(text::fixed(-0.00001, 4), "0.0000");
    assert_eq!(text::fixed(-0.0, 4), "0.0000");
    assert_eq!(text::fixed(-0.25, 2), "-0.25");
    assert_eq!(text::signed(-1e-9, 4), "0.0000");
    assert_eq!(text::signed(0.012, 4), "+0.0120");
    assert_eq!(text::signed(-0.05, 4), "−0.0500");
    // A fall at ground level reads "COM height 0.0000 m".
    let f = StepFailure::Fell {
        time: 1.25,
        y: -1e-12,
    };
    assert_eq!(
        text::step_failure(&f),
        "fell at t = 1.2500 s (COM height 0.0000 m)"
    );
}

#[test]
fn every_clamp_of_a_hostile_link_has_its_own_compact_notice() {
    let (changes, notices) = url::parse([("alpha", "1e309"), ("k", "1e-400"), ("energy", "-0")]);
    assert_eq!(
        changes,
        [
            Choice::Alpha(89.0),
            Choice::Stiffness(2_000.0),
            Choice::Energy(500.0)
        ]
    );
    assert_eq!(
        notices,
        [
            "alpha = ∞ is outside 45–89 deg: using 89",
            "k = 0 is outside 2000–60000 N/m: using 2000",
            "energy = 0 is outside 500–3000 J: using 500",
        ]
    );
    let (_, notices) = url::parse([("energy", "1e308")]);
    assert_eq!(
        notices,
        ["energy = 1e308 is outside 500–3000 J: using 3000"]
    );
    let long = format!("1{}", "0".repeat(150));
    let (_, notices) = url::parse([("energy", long.as_str())]);
    assert_eq!(
        notices,
        ["energy = 1e150 is outside 500–3000 J: using 3000"]
    );
    // Garbage names the parameter and its range.
    let (_, notices) = url::parse([("alpha", "NaN")]);
    assert_eq!(notices, ["ignored alpha: not a number (allowed 45–89 deg)"]);
}

#[test]
fn a_failed_step_is_worded_by_its_kind() {
    let cases = [
        (
            StepFailure::Fell { time: 1.0, y: 0.5 },
            "fell after 3 steps: fell at t",
        ),
        (
            StepFailure::TookOff { time: 1.0 },
            "took off after 3 steps: took off in",
        ),
        (
            StepFailure::TurnedBack { time: 1.0 },
            "turned back after 3 steps: turned backward",
        ),
        (
            StepFailure::LeadingLegLifted { time: 1.0 },
            "stumbled after 3 steps: the leading leg",
        ),
        (
            StepFailure::DoubleSupport { time: 1.0 },
            "landed on both legs after 3 steps: the second leg",
        ),
        (
            StepFailure::NoApex { limit: 5.0 },
            "stopped after 3 steps: no apex within 5.00 s",
        ),
    ];
    for (failure, want) in cases {
        let text = status_text(&GaitStatus::Failed { failure, steps: 3 });
        assert!(text.starts_with(want), "{text} (wanted {want}…)");
    }
    assert_eq!(
        status_text(&GaitStatus::Walking { steps: 2 }),
        "walking (2 steps)"
    );
    assert_eq!(status_text(&GaitStatus::Starting), "starting");
}

#[test]
fn the_app_keeps_every_distinct_notice_once() {
    let mut app = App::new(a());
    for m in ["a", "b", "a", "c", "b"] {
        app.notice(m);
    }
    assert_eq!(app.notices, ["a", "b", "c"]);
    // A start that cannot be made is said once, however often it is retried.
    let mut app = App::new(Choices {
        alpha_deg: 89.0,
        start: StartMode::Apex,
        ..a()
    });
    for _ in 0..3 {
        app.restart();
        app.toggle_play();
    }
    let req = app.analysis_request().unwrap();
    let reply =
        protocol::decode_response(&worker::handle(&protocol::encode(&req), || 0.0).unwrap())
            .unwrap();
    assert_eq!(app.receive(reply), Receipt::Accepted);
    let cannot: Vec<_> = app
        .notices
        .iter()
        .filter(|n| n.contains("cannot start"))
        .collect();
    assert_eq!(cannot.len(), 1, "{:?}", app.notices);
    assert!(cannot[0].contains("touchdown height"), "{}", cannot[0]);
    // Play never shows pressed without a valid run.
    assert!(app.run.is_none() && app.choices.play && !app.is_playing());
}

#[test]
fn worker_protocol_round_trips_as_numbers() {
    let req = Request::Analyse {
        id: 7,
        spec: ParamSpec::new(69.0, 14_000.0, 816.0),
        starts: Guess {
            walking: vec![[0.125, 0.9859]],
            running: vec![1.01],
        },
    };
    let back = protocol::decode_request(&protocol::encode(&req)).unwrap();
    assert_eq!(back, req);
    let none = Guess::default();
    let result = worker::analyse(ParamSpec::new(69.0, 14_000.0, 816.0), &none, || 0.0).unwrap();
    // The stable walking point of A in the browser is the core's (symmetric, |λ| < 1).
    let i = result.walking.expect("A walks");
    let fp = &result.fixed_points[i].fixed_point;
    assert!(fp.stable && fp.dx.unwrap().abs() < 1e-8);
    assert!(result.walking_analysis.is_some());
    // Bad parameters are a message naming the parameter, not a panic.
    let err = worker::analyse(ParamSpec::new(95.0, 14_000.0, 816.0), &none, || 0.0).unwrap_err();
    assert!(err.contains("alpha") && err.contains("90"), "{err}");
    // Not a request: no reply.
    let ready = protocol::encode(&protocol::Response::Ready);
    assert_eq!(worker::handle(&ready, || 0.0), None);
    assert_eq!(protocol::decode_response(&[99.0, 1.0]), None);
}

/// The worker's packed reply, as it posts it, for `req` as the page posts it.
fn worker_reply(req: &Request) -> Vec<f64> {
    worker::handle(&protocol::encode(req), || 0.0).expect("a reply")
}

#[test]
fn the_page_takes_the_worker_reply_to_its_latest_request_only() {
    let mut app = App::new(a());
    app.restart();
    assert!(app.pending_fixed_point());
    assert_eq!(app.run.as_ref().unwrap().origin, Origin::Pending);
    // Two requests for A (e.g. a reset of the search): only the later counts.
    let first = app.analysis_request().unwrap();
    let latest = app.analysis_request().unwrap();
    let (first_text, latest_text) = (worker_reply(&first), worker_reply(&latest));
    let stale = protocol::decode_response(&first_text).unwrap();
    assert_eq!(app.receive(stale), Receipt::Stale);
    assert!(app.analysis.is_none() && app.pending_fixed_point());
    let reply = protocol::decode_response(&latest_text).unwrap();
    assert_eq!(app.receive(reply.clone()), Receipt::Accepted);
    assert_eq!(app.run.as_ref().unwrap().origin, Origin::FixedPoint);
    let y = app.stable_fixed_point().unwrap().y;
    assert!((y - 0.970834667).abs() < 1e-6, "{y}");
    // The same reply again is stale now, and so is any reply once the
    // parameters have changed: the reply for A does not become B's analysis.
    assert_eq!(app.receive(reply), Receipt::Stale);
    let b = app.analysis_request().unwrap();
    app.choose([Choice::Alpha(73.0)]);
    assert_eq!(app.requests.latest(), None);
    assert_eq!(
        app.receive(protocol::decode_response(&worker_reply(&b)).unwrap()),
        Receipt::Stale
    );
    assert!(app.analysis.is_none());
    // A rejected request is a notice, naming the parameter.
    let mut bad = App::new(a());
    let Some(Request::Analyse { id, .. }) = bad.analysis_request() else {
        panic!()
    };
    let req = Request::Analyse {
        id,
        spec: ParamSpec::new(95.0, 14_000.0, 816.0),
        starts: Guess::default(),
    };
    let r = bad.receive(protocol::decode_response(&worker_reply(&req)).unwrap());
    assert!(
        matches!(&r, Receipt::Rejected(m) if m.contains("alpha")),
        "{r:?}"
    );
    assert_eq!(bad.notices.len(), 1);
}

/// Near B's Neimark–Sacker curve (816 J, 6.75 kN/m) the search finds the
/// stable gait at 67.25° and not at 67.75°: the page's next request
/// carries the last stable gait as its Newton start, and the worker's
/// answer has the stable gait, found from it, as `bslip fixed-points
/// --dx --y` finds it. A fresh page at 67.75° has no start and no stable gait.
#[test]
fn the_next_analysis_starts_from_the_last_stable_gait_where_the_search_misses_it() {
    use bslip::model::maps::fixed_points::FoundBy;
    let answer = |app: &mut App| {
        let req = app.analysis_request().unwrap();
        let reply = protocol::decode_response(&worker_reply(&req)).unwrap();
        assert_eq!(app.receive(reply), Receipt::Accepted);
        req
    };
    let at = |alpha_deg: f64| Choices {
        alpha_deg,
        stiffness: 6750.0,
        energy: 816.0,
        ..a()
    };
    let mut fresh = App::new(at(67.75));
    let Request::Analyse { starts, .. } = answer(&mut fresh) else {
        panic!()
    };
    assert!(starts.is_empty(), "a fresh page has no start");
    assert!(
        fresh.stable_fixed_point().is_none(),
        "the search alone finds no stable gait"
    );
    let mut app = App::new(at(67.25));
    answer(&mut app);
    let before = app
        .stable_fixed_point()
        .expect("the search finds B at 67.25°")
        .clone();
    app.choose([Choice::Alpha(67.75)]);
    let Request::Analyse { starts, .. } = answer(&mut app) else {
        panic!()
    };
    assert_eq!(starts.walking, vec![[before.dx.unwrap(), before.y]]);
    let fp = app
        .stable_fixed_point()
        .expect("found from the start")
        .clone();
    assert_eq!(fp.found_by, FoundBy::NewtonFromGuess);
    assert!(
        fp.stable && fp.dx.unwrap() > 0.05,
        "B is asymmetric: {fp:?}"
    );
    // The same as the model's, from the same start.
    let p = Params::new(ParamSpec::new(67.75, 6750.0, 816.0)).unwrap();
    let lib = bslip::model::studies::scan::fixed_points_at(
        &p,
        &bslip::model::studies::scan::ScanSettings::new(bslip::model::maps::gait::GaitChoice::Both),
        &starts,
    );
    assert!(lib.iter().any(|r| r.fixed_point == fp));
    // Parameters without a stable gait keep the start.
    app.choose([Choice::Alpha(80.0)]);
    let Request::Analyse { starts: kept, .. } = answer(&mut app) else {
        panic!()
    };
    assert_eq!(kept.walking, vec![[fp.dx.unwrap(), fp.y]]);
}

/// Where the readouts' stable gait was found from a start (the search
/// misses it), the basin's job carries the start and the worker's
/// attractors have that gait; without it, none (the search's answer).
#[test]
fn the_basins_attractors_are_the_readouts_gaits_found_from_a_start() {
    use bslip::model::studies::basin::BasinGrid;
    use bslip::model::studies::scan::Axis;
    use bslip_web::state::protocol::basin::{BasinData, BasinJob};
    let spec = ParamSpec::new(67.75, 6750.0, 816.0);
    let p = Params::new(spec).unwrap();
    let start = Guess {
        walking: vec![[0.125, 0.9859]],
        running: Vec::new(),
    };
    let reports = bslip::model::studies::scan::fixed_points_at(
        &p,
        &bslip::model::studies::scan::ScanSettings::new(
            bslip::model::maps::gait::GaitChoice::Walking,
        ),
        &start,
    );
    let b = reports
        .iter()
        .map(|r| &r.fixed_point)
        .find(|f| f.stable)
        .unwrap();
    let attractors = |starts: Guess| {
        let job = BasinJob {
            grid: BasinGrid::new(Gait::Walking, Axis::single(0.13), Axis::single(0.9855)).unwrap(),
            steps: 5,
            radius: 0.01,
            graph: 0,
            starts,
            cells: vec![(0, 0)],
        };
        let reply = worker_reply(&Request::Basin {
            id: 3,
            spec,
            job: job.pack(),
        });
        let protocol::Response::Basin { result, .. } = protocol::decode_response(&reply).unwrap()
        else {
            panic!("not a basin reply");
        };
        BasinData::unpack(&result.unwrap()).unwrap().attractors
    };
    assert_eq!(attractors(start.clone()), vec![[b.dx.unwrap(), b.y]]);
    assert!(
        attractors(Guess::default()).is_empty(),
        "the search alone finds no attractor"
    );
}

#[test]
fn map_cells_travel_whole_and_keep_their_class() {
    use bslip::model::studies::scan::{scan_line, Axis, Cell, Guess, ScanGrid, ScanSettings};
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
        &ScanSettings::new(bslip::model::maps::gait::GaitChoice::Both),
    );
    let words = protocol::pack::write(&cells);
    let back: Vec<Cell> = protocol::pack::read(&words).unwrap();
    assert_eq!(back, cells);
    // A at 69°, 14 kN/m walks with two symmetric peaks, as in the single-point analysis.
    assert_eq!(
        cells[1].class,
        bslip::model::studies::scan::CellClass::Walking {
            peaks: 2,
            symmetric: true
        }
    );
}

/// Answers the app's latest request the way the page does (packed both ways).
fn answer(app: &mut App) -> Receipt {
    let req = app.analysis_request().expect("valid parameters");
    app.receive(protocol::decode_response(&worker_reply(&req)).unwrap())
}

/// Plays `seconds` in frames of 1/60 s.
fn play(app: &mut App, seconds: f64) {
    for _ in 0..(seconds * 60.0).round() as usize {
        app.advance(1.0 / 60.0);
    }
}

#[test]
fn the_app_restarts_from_the_fixed_point_and_keeps_walking() {
    let mut app = App::new(a());
    app.choices.play = true;
    app.restart();
    // The placeholder does not move before the fixed point is known.
    play(&mut app, 0.5);
    assert_eq!(app.run.as_ref().unwrap().sim.time(), 0.0);
    assert!(!app.is_playing());
    assert_eq!(answer(&mut app), Receipt::Accepted);
    assert_eq!(app.run.as_ref().unwrap().origin, Origin::FixedPoint);
    assert!(app.is_playing());
    play(&mut app, 4.0);
    let run = app.run.as_ref().unwrap();
    match run.tracker.status() {
        GaitStatus::Walking { steps } => assert!(steps >= 6, "{steps}"),
        s => panic!("{s:?}"),
    }
    // The live speed and step length are the steady state's (the model's
    // tracker, apex to apex, as the step map), not the page's own sums.
    let a = app.analysis.as_ref().unwrap();
    let steady = a.fixed_points[a.stable_index(Gait::Walking).unwrap()]
        .summary
        .unwrap();
    let live = run.live();
    assert!(
        (live.speed.unwrap() - steady.speed).abs() < 1e-6,
        "{live:?} vs {steady:?}"
    );
    assert!(
        (live.step_length.unwrap() - steady.step_length).abs() < 1e-6,
        "{live:?}"
    );
    // The plot window holds at most its span of samples.
    let h = &app.history;
    assert!(h.back().unwrap().time - h.front().unwrap().time <= 3.0 + 1e-9);
}

#[test]
fn a_big_push_at_a_makes_it_take_off_two_steps_later() {
    // bslip step from (0, y* + 0.02) at A: two steps, then the stance leg
    // takes off in single support (walking → flight).
    let mut app = App::new(a());
    app.choices.play = true;
    app.restart();
    answer(&mut app);
    app.push_pending = Some(0.02);
    play(&mut app, 5.0);
    assert!(
        app.push_pending.is_none(),
        "the push was applied at an apex"
    );
    let status = app.run.as_ref().unwrap().tracker.status();
    assert!(
        matches!(
            status,
            GaitStatus::Failed {
                failure: StepFailure::TookOff { .. },
                steps: 2
            }
        ),
        "{status:?}"
    );
}

#[test]
fn a_small_push_at_a_is_absorbed() {
    let mut app = App::new(a());
    app.choices.play = true;
    app.restart();
    answer(&mut app);
    app.push_pending = Some(-0.005);
    play(&mut app, 5.0);
    assert!(app.push_pending.is_none());
    let status = app.run.as_ref().unwrap().tracker.status();
    assert!(
        matches!(status, GaitStatus::Walking { steps } if steps >= 8),
        "{status:?}"
    );
}

/// The state of the run after the history `h` and then preset B (with a
/// frame before the worker answers, as in the page), 2 s into B.
fn preset_b_after(h: &str) -> (bool, f64, GaitStatus, (f64, f64)) {
    let mut app = App::new(a());
    app.choices.play = true;
    app.restart();
    answer(&mut app);
    match h {
        "live" => play(&mut app, 1.0),
        "paused" => {
            play(&mut app, 1.0);
            app.toggle_play();
        }
        "took off" | "turned back" => {
            let gait = if h == "took off" {
                Gait::Walking
            } else {
                Gait::Running
            };
            app.choose([
                Choice::Start(StartMode::Apex),
                Choice::ApexY(0.999),
                Choice::Gait(gait),
            ]);
            play(&mut app, 6.0);
            let st = app.run.as_ref().unwrap().tracker.status();
            assert!(matches!(st, GaitStatus::Failed { .. }), "{h}: {st:?}");
            assert!(
                !app.is_playing(),
                "{h}: a failed run that is over does not play"
            );
        }
        "no start" => {
            app.choose([Choice::Alpha(89.0), Choice::Start(StartMode::Apex)]);
            answer(&mut app);
            assert!(app.run.is_none());
            app.toggle_play();
            assert!(!app.is_playing());
        }
        _ => panic!("{h}"),
    }
    let b = presets::preset("B").unwrap();
    app.choose([Choice::Preset(b)]);
    play(&mut app, 1.0 / 60.0); // the frame before the worker's answer
    assert_eq!(answer(&mut app), Receipt::Accepted);
    play(&mut app, 2.0);
    let run = app.run.as_ref().unwrap();
    let s = run.sim.sample();
    (
        app.is_playing(),
        run.sim.time(),
        run.tracker.status(),
        (s.state.pos.x, s.state.pos.y),
    )
}

#[test]
fn a_preset_plays_the_same_whatever_came_before() {
    let reference = preset_b_after("live");
    assert!(reference.0, "B plays");
    assert!(
        matches!(reference.2, GaitStatus::Walking { steps } if steps >= 3),
        "{:?}",
        reference.2
    );
    for h in ["took off", "turned back", "paused", "no start", "live"] {
        assert_eq!(preset_b_after(h), reference, "after {h}");
    }
}

#[test]
fn play_restarts_a_run_that_is_over() {
    let mut app = App::new(Choices {
        start: StartMode::Apex,
        apex_y: 0.999,
        gait: Gait::Running,
        ..a()
    });
    app.choices.play = true;
    app.restart();
    play(&mut app, 3.0);
    assert!(app.run.as_ref().unwrap().finished && !app.is_playing());
    app.toggle_play();
    assert!(app.is_playing());
    assert_eq!(app.run.as_ref().unwrap().sim.time(), 0.0);
    app.toggle_play();
    assert!(!app.is_playing() && !app.choices.play);
}

#[test]
fn without_a_fixed_point_the_run_starts_from_the_apex_height_and_says_why() {
    // At 60°, 3 kN/m there is no stable walking fixed point; the apex start
    // at 0.97 m is valid.
    let mut app = App::new(Choices {
        alpha_deg: 60.0,
        stiffness: 3_000.0,
        ..a()
    });
    app.restart();
    answer(&mut app);
    assert!(app.stable_fixed_point().is_none());
    let run = app.run.as_ref().expect("a run from the apex height");
    assert!(
        matches!(&run.origin, Origin::Apex(Some(why)) if why.contains("no stable")),
        "{:?}",
        run.origin
    );
}

/// The worker's reply to `req`, packed as on the wire.
fn through_worker(req: &Request) -> protocol::Response {
    protocol::decode_response(&worker::handle(&protocol::encode(req), || 0.0).unwrap()).unwrap()
}

#[test]
fn basin_messages_round_trip_and_garbage_is_refused() {
    use bslip::model::maps::failure::FailureKind;
    use bslip::model::studies::basin::{BasinGrid, Outcome};
    use bslip::model::studies::scan::Axis;
    use bslip_web::state::protocol::basin::{BasinData, BasinJob};
    let job = BasinJob {
        grid: BasinGrid::new(
            Gait::Walking,
            Axis {
                from: -0.3,
                to: 0.3,
                step: 0.1,
            },
            Axis::single(0.97),
        )
        .unwrap(),
        steps: 30,
        radius: 0.01,
        graph: 0,
        starts: Guess {
            walking: vec![[0.125, 0.9859]],
            running: Vec::new(),
        },
        cells: vec![(0, 0), (6, 0), (3, 0)],
    };
    assert_eq!(BasinJob::unpack(&job.pack()), Some(job.clone()));
    let data = BasinData {
        outcomes: vec![
            Outcome::Converged {
                target: 1,
                steps: 7,
            },
            Outcome::Failed {
                failure: FailureKind::LeadingLegLifted,
                step: 2,
            },
            Outcome::Wandering,
        ],
        attractors: vec![[0.0, 0.97], [-0.01, 0.98]],
        graph: vec![(0.95, Some(0.96)), (1.2, None)],
        elapsed_ms: 3.5,
    };
    assert_eq!(BasinData::unpack(&data.pack()), Some(data.clone()));
    // Wrong lengths, fractions, unknown codes: none.
    let mut packed = data.pack();
    packed.push(1.0);
    assert_eq!(BasinData::unpack(&packed), None);
    assert_eq!(BasinJob::unpack(&job.pack()[..11]), None);
    let mut j = job.pack();
    j[10] = 0.5;
    assert_eq!(BasinJob::unpack(&j), None);
    let mut d = data.pack();
    d[6] = 7.0; // the first outcome's kind
    assert_eq!(BasinData::unpack(&d), None);
}

#[test]
fn the_worker_answers_a_basin_job_as_the_model() {
    use bslip::model::plant::hybrid::SolverConfig;
    use bslip::model::plant::params::Params;
    use bslip::model::studies::basin::{self, BasinGrid, BasinSettings, Outcome};
    use bslip::model::studies::scan::Axis;
    use bslip_web::state::protocol::basin::{BasinData, BasinJob};
    let spec = ParamSpec::new(69.0, 14_000.0, 816.0);
    let p = Params::new(spec).unwrap();
    let grid = BasinGrid::new(
        Gait::Walking,
        Axis {
            from: -0.04,
            to: 0.04,
            step: 0.02,
        },
        Axis {
            from: 0.90,
            to: 0.98,
            step: 0.01,
        },
    )
    .unwrap();
    let cells: Vec<(u16, u16)> = (0..5).flat_map(|i| (0..9).map(move |j| (i, j))).collect();
    let job = BasinJob {
        grid,
        steps: 30,
        radius: 0.01,
        graph: 0,
        starts: Guess::default(),
        cells: cells.clone(),
    };
    let reply = through_worker(&Request::Basin {
        id: 7,
        spec,
        job: job.pack(),
    });
    let protocol::Response::Basin { id, result } = reply else {
        panic!("not a basin reply");
    };
    assert_eq!(id, 7);
    let data = BasinData::unpack(&result.unwrap()).unwrap();
    let settings = BasinSettings::default();
    let att = basin::attractors(&p, &SolverConfig::default(), Gait::Walking);
    assert_eq!(data.attractors.len(), att.len());
    for (&(i, j), o) in cells.iter().zip(&data.outcomes) {
        let want = basin::outcome(
            &p,
            Gait::Walking,
            &att,
            &settings,
            grid.state(i as usize, j as usize),
        );
        assert_eq!(*o, want, "cell ({i}, {j})");
    }
    // Below y_TD (0.934 m at 69°): not an apex state, at step 0.
    assert!(matches!(data.outcomes[0], Outcome::Failed { step: 0, .. }));
    // Bad parameters and bad jobs are refused with a message.
    let bad = through_worker(&Request::Basin {
        id: 8,
        spec: ParamSpec::new(95.0, 14_000.0, 816.0),
        job: job.pack(),
    });
    assert!(
        matches!(bad, protocol::Response::Basin { result: Err(ref m), .. } if m.contains("alpha"))
    );
    let bad = through_worker(&Request::Basin {
        id: 9,
        spec,
        job: vec![1.0, 2.0],
    });
    assert!(matches!(
        bad,
        protocol::Response::Basin { result: Err(_), .. }
    ));
}

#[test]
fn the_return_map_view_n_and_ghost_are_url_state() {
    let (changes, notices) = url::parse(pairs("section=-0.1,0.1,0.95,0.99&basin_n=50&ghost=1"));
    assert!(notices.is_empty(), "{notices:?}");
    let c = a().with(changes);
    assert_eq!(c.section, Some([-0.1, 0.1, 0.95, 0.99]));
    assert_eq!(c.basin_steps, 50);
    assert!(c.ghost);
    let (back, _) = url::parse(pairs(&url::query(&c, &[])));
    let c2 = a().with(back);
    assert_eq!(
        (c2.section, c2.basin_steps, c2.ghost),
        (c.section, c.basin_steps, c.ghost)
    );
    let (changes, notices) = url::parse(pairs("section=0.1,-0.1,0.9,1&basin_n=9999&ghost=maybe"));
    let c = a().with(changes);
    assert_eq!(c.section, None);
    assert_eq!(c.basin_steps, config::MAX_BASIN_STEPS);
    assert!(!c.ghost);
    assert_eq!(notices.len(), 3, "{notices:?}");
    assert!(Panels::of(&["returnmap"]).contains("returnmap"));
}

#[test]
fn the_section_trail_and_the_ghost_follow_the_model() {
    use bslip::model::maps::return_map::walking_map;
    use bslip::model::plant::hybrid::SolverConfig;
    let mut app = App::new(Choices { ghost: true, ..a() });
    app.restart();
    let req = app.analysis_request().unwrap();
    assert_eq!(app.receive(through_worker(&req)), Receipt::Accepted);
    assert!(app.ghost.is_some(), "the ghost starts with the run");
    // From an apex off the fixed point: the trail is the map's iterates.
    app.start_from_apex(0.02, 0.965);
    assert!(app.is_playing());
    for _ in 0..120 {
        app.advance(1.0 / 60.0);
    }
    let trail: Vec<[f64; 2]> = app.section.iter().copied().collect();
    assert!(trail.len() >= 3, "{trail:?}");
    assert_eq!(trail[0], [0.02, 0.965]);
    let p = app.params.unwrap();
    let cfg = SolverConfig::default();
    for w in trail.windows(2) {
        let next = walking_map(&p, &cfg, w[0]).unwrap();
        assert!(
            (next[0] - w[1][0]).abs() < 1e-9 && (next[1] - w[1][1]).abs() < 1e-9,
            "{w:?} vs {next:?}"
        );
    }
    // The ghost keeps the run's time and stays on the fixed point's orbit.
    let g = app.ghost.as_ref().unwrap();
    let run = app.run.as_ref().unwrap();
    assert!((g.time() - run.sim.time()).abs() < 1e-12);
    let fp = app.stable_fixed_point().unwrap();
    assert!(g.sample().state.pos.y <= 1.0 && g.sample().state.pos.y > fp.y - 0.1);
    app.choose([Choice::Ghost(false)]);
    assert!(app.ghost.is_none());
}

#[test]
fn a_reply_names_the_request_it_answers_and_map_and_basin_ids_never_clash() {
    use bslip::model::studies::scan::{Axis, ScanGrid};
    use bslip_web::state::protocol::Asked;
    let grid = ScanGrid::new(
        Axis::single(69.0),
        Axis::single(14_000.0),
        Axis::single(816.0),
    )
    .unwrap();
    let id = 7;
    let cells = Request::Map {
        id,
        grid,
        work: bslip::schedule::MapWork::Cells {
            cells: vec![0],
            hints: vec![Default::default()],
        },
    };
    let basin = Request::Basin {
        id,
        spec: ParamSpec::new(76.5, 20_000.0, 816.0),
        job: vec![],
    };
    let analyse = Request::Analyse {
        id,
        spec: ParamSpec::new(69.0, 14_000.0, 816.0),
        starts: Guess::default(),
    };
    let mut tokens = Vec::new();
    for req in [&cells, &basin, &analyse] {
        let reply = through_worker(req);
        assert_eq!(Asked::answered_by(&reply), Some(Asked::of(req)), "{req:?}");
        tokens.push(Asked::of(req).token());
    }
    tokens.sort();
    tokens.dedup();
    assert_eq!(
        tokens.len(),
        3,
        "the same id of three kinds: three requests"
    );
    assert_eq!(Asked::answered_by(&protocol::Response::Ready), None);
    assert_eq!(
        Asked::answered_by(&protocol::Response::Working { id }),
        None
    );
}
