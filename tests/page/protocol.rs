//! The page ↔ worker protocol packed as numbers (`web::state::protocol`):
//! every kind of message comes back as it went, a request is never read as
//! a response (nor the reverse), and anything else — a cut message, one
//! number too many, numbers out of range, random numbers — is refused
//! (None), never a panic.

use bslip::model::maps::failure::StepFailure;
use bslip::model::maps::fixed_points::{FixedPoint, FoundBy};
use bslip::model::maps::gait::Gait;
use bslip::model::maps::linalg::Complex;
use bslip::model::maps::param::Param;
use bslip::model::plant::apex::ApexError;
use bslip::model::plant::hybrid::SimError;
use bslip::model::plant::integrator::IntegratorError;
use bslip::model::plant::params::ParamSpec;
use bslip::model::plant::params::{ParamError, ParamName};
use bslip::model::studies::analysis::{Analysis, GaitSummary, StancePattern};
use bslip::model::studies::continuation::{
    CellJob, Change, ChangeKind, CoarseCell, CurveEnd, CurveHalf, CurvePoint, EndCause, Period,
    SegmentJob, Way,
};
use bslip::model::studies::report::ParamsReport;
use bslip::model::studies::scan::{Axis, Guess, ScanGrid};
use bslip::model::studies::scan::{Cell, CellClass, CellSource};
use bslip::schedule::curves::{MapAnswer, MapCoarse, MapWork, TraceJob};
use bslip::schedule::{CurveFill, DomainAxes};
use bslip_web::state::compute;
use bslip_web::state::protocol::{
    self, AnalyseResult, BranchData, BranchJob, FixedPointData, Request, Response,
};

/// Distinct numbers, so that two fields read in each other's place differ.
struct Numbers(f64);

impl Numbers {
    fn next(&mut self) -> f64 {
        self.0 += 1.0;
        self.0 * 1.125 - 0.0625
    }
    fn list(&mut self, n: usize) -> Vec<f64> {
        (0..n).map(|_| self.next()).collect()
    }
}

fn fixed_point(n: &mut Numbers, gait: Gait, found_by: FoundBy) -> FixedPoint {
    FixedPoint {
        gait,
        dx: (gait == Gait::Walking).then(|| n.next()),
        y: n.next(),
        eigenvalues: vec![
            Complex {
                re: n.next(),
                im: n.next(),
            },
            Complex {
                re: n.next(),
                im: -0.5,
            },
        ],
        eigenvectors: vec![
            vec![
                Complex {
                    re: n.next(),
                    im: n.next(),
                },
                Complex {
                    re: n.next(),
                    im: 0.0,
                },
            ],
            vec![Complex {
                re: n.next(),
                im: n.next(),
            }],
        ],
        max_abs_eigenvalue: n.next(),
        stable: gait == Gait::Walking,
        residual: n.next(),
        found_by,
        seeds: vec![3, 0, 49],
    }
}

fn summary(n: &mut Numbers, peaks: usize, symmetric: bool) -> GaitSummary {
    GaitSummary {
        speed: n.next(),
        step_length: n.next(),
        step_time: n.next(),
        double_support_time: n.next(),
        duty_factor: n.next(),
        peaks,
        symmetric,
        recovery_percent: n.next(),
        vertical_excursion: n.next(),
        peak_ratio: n.next(),
    }
}

fn analysis(n: &mut Numbers) -> Analysis {
    Analysis {
        pattern: StancePattern {
            percent: n.list(3),
            time: n.list(3),
            fx: n.list(3),
            fy: n.list(3),
            dy: n.list(3),
            d_ek_x: n.list(3),
            d_ep: n.list(3),
            pendulum_dy: n.list(2),
            double_support: vec![(n.next(), n.next()), (n.next(), n.next())],
            stance_time: n.next(),
        },
        summary: summary(n, 2, false),
    }
}

/// An analysis with every field set and every number different.
fn analyse_result() -> AnalyseResult {
    let n = &mut Numbers(0.0);
    AnalyseResult {
        params: ParamsReport {
            alpha_deg: n.next(),
            k: n.next(),
            energy: n.next(),
            mass: n.next(),
            leg_length: n.next(),
            gravity: n.next(),
            k_hat: n.next(),
            energy_hat: n.next(),
        },
        fixed_points: vec![
            FixedPointData {
                fixed_point: fixed_point(n, Gait::Walking, FoundBy::NewtonFromSeed),
                summary: Some(summary(n, 3, true)),
            },
            FixedPointData {
                fixed_point: fixed_point(n, Gait::Walking, FoundBy::NewtonFromIterate),
                summary: None,
            },
            FixedPointData {
                fixed_point: fixed_point(n, Gait::Running, FoundBy::Bracket),
                summary: Some(summary(n, 1, true)),
            },
            FixedPointData {
                fixed_point: fixed_point(n, Gait::Running, FoundBy::NewtonFromGuess),
                summary: None,
            },
        ],
        walking: Some(0),
        running: Some(2),
        walking_analysis: Some(analysis(n)),
        running_analysis: Some(analysis(n)),
        elapsed_ms: n.next(),
    }
}

fn grid() -> ScanGrid {
    let axis = |from, to, step| Axis { from, to, step };
    ScanGrid::new(
        axis(60.0, 80.0, 0.25),
        axis(5_000.0, 30_000.0, 250.0),
        Axis::single(816.0),
    )
    .unwrap()
}

/// The curve map's work, one of each kind.
fn map_requests() -> Vec<Request> {
    let works = vec![
        MapWork::Coarse(vec![
            CellJob {
                alpha_deg: 60.0,
                k: 5_000.0,
                index: (0, 0),
            },
            CellJob {
                alpha_deg: 62.0,
                k: 7_000.0,
                index: (1, 1),
            },
        ]),
        MapWork::Segments(vec![SegmentJob {
            alpha_deg: 68.0,
            k: 13_000.0,
            state: [-0.0125, 0.9708],
            param: Param::Stiffness,
            to: 15_000.0,
        }]),
        MapWork::Traces(
            changes()[..3]
                .iter()
                .zip([Way::Forward, Way::Backward, Way::Forward])
                .map(|(c, way)| TraceJob {
                    seed: c.clone(),
                    way,
                })
                .collect(),
        ),
        MapWork::Cells {
            cells: vec![3, 8180],
            hints: vec![
                Guess::default(),
                Guess {
                    walking: vec![[0.0, 0.97]],
                    running: vec![1.01],
                },
            ],
        },
        MapWork::Traces(vec![]),
    ];
    works
        .into_iter()
        .enumerate()
        .map(|(i, work)| Request::Map {
            id: 20 + i as u32,
            grid: grid(),
            work,
        })
        .collect()
}

/// A scan cell with distinct numbers.
fn scan_cell(n: &mut Numbers, class: CellClass, found_by: CellSource) -> Cell {
    Cell {
        alpha_deg: n.next(),
        k: n.next(),
        energy: n.next(),
        class,
        peaks: Some(2),
        symmetric: Some(false),
        stable: true,
        dx: Some(n.next()),
        y: Some(n.next()),
        max_abs_eigenvalue: None,
        speed: Some(n.next()),
        vertical_excursion: Some(n.next()),
        found_by,
        running_y: Some(n.next()),
    }
}

/// The curve map's answers, one of each kind.
fn map_responses() -> Vec<Response> {
    let mut n = Numbers(500.0);
    let point = |n: &mut Numbers, bounds| CurvePoint {
        alpha_deg: n.next(),
        k: n.next(),
        dx: Some(n.next()),
        y: n.next(),
        eigenvalues: vec![
            Complex {
                re: n.next(),
                im: n.next(),
            },
            Complex {
                re: n.next(),
                im: 0.0,
            },
        ],
        bounds_stability: bounds,
    };
    let half = CurveHalf {
        seed: point(&mut n, true),
        points: vec![point(&mut n, true), point(&mut n, false)],
        end: CurveEnd::Grazes {
            cause: EndCause::Step {
                failure: StepFailure::TookOff { time: n.next() },
            },
        },
    };
    let others = [
        CurveEnd::Meets { plus_one: true },
        CurveEnd::Window,
        CurveEnd::Turns,
        CurveEnd::Closed,
        CurveEnd::PointLimit,
        CurveEnd::Lost,
        CurveEnd::Meets { plus_one: false },
    ];
    let mut halves = vec![Some(half.clone()), None];
    for end in others {
        halves.push(Some(CurveHalf {
            end,
            points: vec![point(&mut n, false)],
            ..half.clone()
        }));
    }
    let coarse = MapCoarse {
        cell: CoarseCell {
            job: CellJob {
                alpha_deg: n.next(),
                k: n.next(),
                index: (3, 4),
            },
            fixed_points: vec![fixed_point(
                &mut n,
                Gait::Walking,
                FoundBy::NewtonFromIterate,
            )],
            class: CellClass::Walking {
                peaks: 3,
                symmetric: true,
            },
        },
        scan: scan_cell(
            &mut n,
            CellClass::WalkingAndRunning {
                peaks: 2,
                symmetric: false,
            },
            CellSource::Search,
        ),
    };
    let answers = vec![
        MapAnswer::Coarse(vec![coarse]),
        MapAnswer::Segments(vec![changes(), vec![]]),
        MapAnswer::Traces(halves),
        MapAnswer::Cells(vec![
            scan_cell(&mut n, CellClass::None, CellSource::Continuation),
            scan_cell(&mut n, CellClass::Running, CellSource::Search),
        ]),
    ];
    answers
        .into_iter()
        .enumerate()
        .map(|(i, answer)| Response::Map {
            id: 30 + i as u32,
            answer,
            elapsed_ms: 1.5 + i as f64,
        })
        .collect()
}

fn requests() -> Vec<Request> {
    let mut v = requests_before_the_map();
    v.extend(map_requests());
    v
}

fn requests_before_the_map() -> Vec<Request> {
    vec![
        Request::Analyse {
            id: 7,
            spec: ParamSpec {
                alpha0_deg: 69.5,
                stiffness: 14_250.0,
                energy: 816.25,
                mass: 80.5,
                leg_length: 1.125,
                gravity: 9.81,
            },
            starts: Guess {
                walking: vec![[0.125, 0.9859], [-0.0625, 0.97]],
                running: vec![1.015625],
            },
        },
        Request::Basin {
            id: 9,
            spec: ParamSpec::new(69.0, 14_000.0, 816.0),
            job: vec![
                0.0, -0.3, 0.3, 0.1, 0.97, 0.97, 1.0, 30.0, 0.01, 0.0, 2.0, 0.0,
            ],
        },
        Request::Branch {
            id: 10,
            job: BranchJob {
                spec: ParamSpec::new(69.0, 14_000.0, 816.0),
                gait: Gait::Walking,
                vary: Param::Stiffness,
                range: [5_000.0, 40_000.0],
                state: Some([-0.0125, 0.9708]),
            },
        },
        Request::Branch {
            id: 11,
            job: BranchJob {
                spec: ParamSpec::new(68.0, 20_000.0, 1_000.0),
                gait: Gait::Running,
                vary: Param::Energy,
                range: [600.0, 2_000.0],
                state: None,
            },
        },
    ]
}

/// One change of each kind, and a branch end for every cause, each with
/// distinct numbers.
fn changes() -> Vec<Change> {
    let mut n = Numbers(100.0);
    let apex = vec![
        ApexError::NotFinite,
        ApexError::BelowGround { y: n.next() },
        ApexError::LegTooLong {
            length: n.next(),
            l0: n.next(),
        },
        ApexError::BelowTouchdown {
            y: n.next(),
            y_td: n.next(),
        },
        ApexError::EnergyTooLow {
            energy: n.next(),
            needed: n.next(),
        },
    ];
    let mut failures: Vec<StepFailure> = apex.into_iter().map(StepFailure::InvalidApex).collect();
    failures.extend([
        StepFailure::TurnedBack { time: n.next() },
        StepFailure::TookOff { time: n.next() },
        StepFailure::Fell {
            time: n.next(),
            y: n.next(),
        },
        StepFailure::LeadingLegLifted { time: n.next() },
        StepFailure::DoubleSupport { time: n.next() },
        StepFailure::NoApex { limit: n.next() },
        StepFailure::Numerical(SimError::Integrator(IntegratorError::NonFinite {
            t: n.next(),
        })),
        StepFailure::Numerical(SimError::Integrator(IntegratorError::StepTooSmall {
            t: n.next(),
        })),
        StepFailure::Numerical(SimError::WorkLimit { t: n.next() }),
        StepFailure::Numerical(SimError::Ended),
    ]);
    let mut kinds = vec![
        ChangeKind::Fold,
        ChangeKind::PeriodDoubling,
        ChangeKind::NeimarkSacker {
            angle_deg: n.next(),
        },
        ChangeKind::Pitchfork,
        ChangeKind::BranchEnd {
            cause: EndCause::NotSmooth,
        },
        ChangeKind::BranchEnd {
            cause: EndCause::Params {
                error: ParamError {
                    name: ParamName::EnergyHat,
                    value: n.next(),
                },
            },
        },
    ];
    kinds.extend(failures.into_iter().map(|failure| ChangeKind::BranchEnd {
        cause: EndCause::Step { failure },
    }));
    kinds
        .into_iter()
        .enumerate()
        .map(|(i, kind)| Change {
            kind,
            gait: if i % 2 == 0 {
                Gait::Walking
            } else {
                Gait::Running
            },
            period: if i % 3 == 0 { Period::Two } else { Period::One },
            param: Param::ALL[i % 3],
            value: n.next(),
            params: ParamSpec::new(60.0 + n.next() / 100.0, 10_000.0 + n.next(), 800.0),
            dx: (i % 2 == 0).then(|| n.next()),
            y: n.next(),
            eigenvalues: vec![Complex {
                re: n.next(),
                im: n.next(),
            }],
            eigenvector: (i % 4 == 1).then(|| {
                [
                    Complex {
                        re: n.next(),
                        im: n.next(),
                    },
                    Complex {
                        re: n.next(),
                        im: n.next(),
                    },
                ]
            }),
            max_abs_eigenvalue: n.next(),
            symmetric: i % 5 == 0,
            stable_before: i % 2 == 1,
            stable_after: i % 3 == 1,
            direction: if i % 2 == 0 { 1.0 } else { -1.0 },
        })
        .collect()
}

fn responses() -> Vec<Response> {
    let mut v = responses_before_the_map();
    v.extend(map_responses());
    v
}

fn responses_before_the_map() -> Vec<Response> {
    vec![
        Response::Ready,
        Response::WorkerFailed {
            reason: "α0 ≥ 90°: «it could not load» 😀".to_string(),
        },
        Response::WorkerFailed {
            reason: String::new(),
        },
        Response::Working { id: 12 },
        Response::Analysis {
            id: 3,
            result: Ok(Box::new(analyse_result())),
        },
        Response::Analysis {
            id: 4,
            result: Ok(Box::new(AnalyseResult {
                fixed_points: vec![],
                walking: None,
                running: None,
                walking_analysis: None,
                running_analysis: None,
                ..analyse_result()
            })),
        },
        Response::Analysis {
            id: 5,
            result: Err("invalid alpha0 95: allowed is 0 < alpha0 < 90 deg".to_string()),
        },
        Response::Basin {
            id: 6,
            result: Ok(vec![3.5, 1.0, 0.0, 0.97, 1.0, 0.0, 0.0, 7.0, 0.0]),
        },
        Response::Basin {
            id: 7,
            result: Err("invalid basin job".to_string()),
        },
        Response::Branch {
            id: 13,
            result: Ok(Box::new(BranchData {
                vary: Param::Alpha0,
                points: vec![[68.0, -0.01, 0.97, 0.8, 1.0], [68.5, -0.02, 0.98, 1.2, 0.0]],
                changes: changes(),
                elapsed_ms: 12.5,
            })),
        },
        Response::Branch {
            id: 14,
            result: Err("the branch cannot start: no stable fixed point".to_string()),
        },
    ]
}

/// Every message the tests send, packed.
fn all_packed() -> Vec<Vec<f64>> {
    let mut v: Vec<Vec<f64>> = requests().iter().map(protocol::encode).collect();
    v.extend(responses().iter().map(protocol::encode));
    v
}

/// Decoded as either kind (a panic fails the test).
fn decodes(words: &[f64]) -> bool {
    protocol::decode_request(words).is_some() || protocol::decode_response(words).is_some()
}

#[test]
fn every_message_kind_round_trips() {
    for req in requests() {
        assert_eq!(
            protocol::decode_request(&protocol::encode(&req)),
            Some(req.clone()),
            "{req:?}"
        );
    }
    for r in responses() {
        assert_eq!(
            protocol::decode_response(&protocol::encode(&r)),
            Some(r.clone()),
            "{r:?}"
        );
    }
}

#[test]
fn the_worker_analysis_of_a_comes_back_whole() {
    // A real answer (fixed points of both gaits, two stance patterns of
    // 201 samples), every number exactly.
    let result = compute::analyse(
        ParamSpec::new(69.0, 14_000.0, 816.0),
        &Guess::default(),
        || 0.0,
    )
    .unwrap();
    assert!(result.walking_analysis.is_some() && result.fixed_points.len() >= 2);
    let r = Response::Analysis {
        id: 1,
        result: Ok(Box::new(result)),
    };
    assert_eq!(protocol::decode_response(&protocol::encode(&r)), Some(r));
}

#[test]
fn the_worker_branch_of_a_in_k_comes_back_whole_and_in_order() {
    // A real branch: A's walking gait followed over the k slider's range
    // from the search's fixed point, both ways, joined at the start.
    let (lo, hi) = (8_000.0, 30_000.0);
    let job = BranchJob {
        spec: ParamSpec::new(69.0, 14_000.0, 816.0),
        gait: Gait::Walking,
        vary: Param::Stiffness,
        range: [lo, hi],
        state: None,
    };
    let b = compute::branch(&job, || 0.0).unwrap();
    // Joined once at the start: exactly one point at k = 14000 N/m, and
    // the parameter runs up from below it to above it with no jump back
    // to the start (a fold may turn the branch, a join would repeat it).
    let at_start = b.points.iter().filter(|p| p[0] == 14_000.0).count();
    assert_eq!(
        at_start,
        1,
        "{:?}",
        b.points.iter().map(|p| p[0]).collect::<Vec<_>>()
    );
    let i = b.points.iter().position(|p| p[0] == 14_000.0).unwrap();
    assert!(i > 0 && i + 1 < b.points.len());
    assert!(b.points[i - 1][0] < 14_000.0 && b.points[i + 1][0] > 14_000.0);
    assert!(b
        .points
        .iter()
        .all(|p| p[0] >= lo - 1e-9 && p[0] <= hi + 1e-9));
    // The changes are met in the branch's order: NS before PD above A.
    let kinds: Vec<&str> = b.changes.iter().map(|c| c.kind.code()).collect();
    assert!(kinds.contains(&"neimark_sacker"), "{kinds:?}");
    let r = Response::Branch {
        id: 2,
        result: Ok(Box::new(b)),
    };
    assert_eq!(protocol::decode_response(&protocol::encode(&r)), Some(r));
}

#[test]
fn a_request_is_not_a_response_nor_the_reverse() {
    for req in requests() {
        assert_eq!(
            protocol::decode_response(&protocol::encode(&req)),
            None,
            "{req:?}"
        );
    }
    for r in responses() {
        assert_eq!(
            protocol::decode_request(&protocol::encode(&r)),
            None,
            "{r:?}"
        );
    }
}

#[test]
fn a_cut_message_or_one_with_a_number_too_many_is_refused() {
    for words in all_packed() {
        for k in 0..words.len() {
            assert!(!decodes(&words[..k]), "the first {k} numbers of {words:?}");
        }
        let mut more = words.clone();
        more.push(0.0);
        assert!(!decodes(&more), "one more number: {more:?}");
    }
}

#[test]
fn numbers_out_of_range_are_refused() {
    let analyse = protocol::encode(&requests()[0]);
    let ready = protocol::encode(&Response::Ready);
    let failed = protocol::encode(&Response::WorkerFailed {
        reason: "ab".into(),
    });
    // The curve map's cells: one walking cell, found where it lies in the message.
    let cell = Cell {
        alpha_deg: 69.25,
        k: 14_500.0,
        energy: 816.0,
        class: CellClass::Walking {
            peaks: 2,
            symmetric: false,
        },
        peaks: Some(2),
        symmetric: Some(false),
        stable: true,
        dx: Some(0.01),
        y: Some(0.97),
        max_abs_eigenvalue: Some(0.8),
        speed: Some(1.1),
        vertical_excursion: Some(0.03),
        found_by: CellSource::Search,
        running_y: None,
    };
    let cells = protocol::encode(&Response::Map {
        id: 8,
        answer: MapAnswer::Cells(vec![cell]),
        elapsed_ms: 2.5,
    });
    let packed_cell = protocol::pack::write(&cell);
    let o = (0..cells.len())
        .find(|&i| cells[i..].starts_with(&packed_cell))
        .expect("the cell in its message");
    let with = |w: &[f64], i: usize, x: f64| {
        let mut w = w.to_vec();
        w[i] = x;
        w
    };
    let cases: Vec<(&str, Vec<f64>)> = vec![
        ("nothing", vec![]),
        ("tag 0", vec![0.0]),
        ("tag 4, no request", with(&analyse, 0, 4.0)),
        ("tag 10, no response", with(&ready, 0, 10.0)),
        ("tag 17", with(&ready, 0, 17.0)),
        ("a fractional tag", with(&analyse, 0, 1.5)),
        ("a NaN tag", with(&analyse, 0, f64::NAN)),
        ("a fractional id", with(&analyse, 1, 7.5)),
        ("a negative id", with(&analyse, 1, -1.0)),
        ("an id beyond u32", with(&analyse, 1, 4_294_967_296.0)),
        ("an infinite id", with(&analyse, 1, f64::INFINITY)),
        ("a surrogate for a character", with(&failed, 2, 55_296.0)),
        ("a character beyond Unicode", with(&failed, 2, 1_114_112.0)),
        ("a length longer than the message", with(&failed, 1, 3.0)),
        ("a huge length", with(&failed, 1, 4e9)),
        // The cell: α0, k, Es, its class (code, peaks, symmetric), then
        // its peaks (an option: flag, value), symmetric (flag, value) and
        // stable.
        ("class 4", with(&cells, o + 3, 4.0)),
        ("a class's symmetric 2", with(&cells, o + 5, 2.0)),
        ("an option flag 2", with(&cells, o + 6, 2.0)),
        ("stable 2", with(&cells, o + 10, 2.0)),
    ];
    for (what, words) in cases {
        assert!(!decodes(&words), "{what}: {words:?}");
    }
    // The unchanged messages are read (so the cases above fail for their one number).
    for w in [&analyse, &ready, &failed, &cells] {
        assert!(decodes(w), "{w:?}");
    }
}

#[test]
fn an_invalid_grid_is_refused_as_it_is_read() {
    let map = requests()
        .into_iter()
        .find(|r| matches!(r, Request::Map { .. }))
        .expect("a map request");
    let words = protocol::encode(&map);
    // Tag, id, then the α0 axis (from, to, step): α0 up to 95° is no grid.
    let mut bad = words.clone();
    bad[3] = 95.0;
    assert_eq!(protocol::decode_request(&bad), None);
    let mut reversed = words.clone();
    reversed[2] = 81.0;
    assert_eq!(protocol::decode_request(&reversed), None);
    assert!(protocol::decode_request(&words).is_some());
}

#[test]
fn no_numbers_make_the_reader_panic() {
    // Every number of every message replaced by each of a few awkward
    // ones, and random lists of small whole numbers (which hit the tags
    // and lengths): decoded or refused, never a panic.
    let awkward = [
        f64::NAN,
        -1.0,
        0.5,
        1e300,
        f64::INFINITY,
        4e9,
        0.0,
        1.0,
        16.0,
    ];
    for words in all_packed() {
        for i in 0..words.len() {
            for x in awkward {
                let mut w = words.clone();
                w[i] = x;
                let _ = decodes(&w);
            }
        }
    }
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let mut read = 0;
    for _ in 0..20_000 {
        let len = (next() % 40) as usize;
        let w: Vec<f64> = (0..len).map(|_| (next() % 18) as f64).collect();
        read += decodes(&w) as usize;
    }
    // Some random lists are messages (e.g. [11] or [13, id]): the reader
    // was reached past the tag.
    assert!(read > 0);
}

#[test]
fn the_worker_ignores_what_is_not_a_request() {
    for words in [
        vec![],
        vec![11.0],
        vec![f64::NAN],
        protocol::encode(&Response::Working { id: 1 }),
    ] {
        assert_eq!(compute::handle(&words, || 0.0), None, "{words:?}");
    }
}

/// A slice of 66–70° × 8–12 kN/m at 816 J, fine 0.25° × 250 N/m.
const SMALL: DomainAxes = DomainAxes {
    alpha: Axis {
        from: 66.0,
        to: 70.0,
        step: 0.25,
    },
    k: Axis {
        from: 8_000.0,
        to: 12_000.0,
        step: 250.0,
    },
    coarse_alpha_step: 2.0,
    coarse_k_step: 2_000.0,
};

/// Runs the curve map on `SMALL`, every message of it through the
/// protocol (the page's request packed, the worker's `compute::answer`,
/// its response packed) when `packed`, else in-process.
fn run_map(packed: bool) -> CurveFill {
    let mut s = CurveFill::new(SMALL, 2);
    s.start(816.0).unwrap();
    s.ready(0);
    s.ready(1);
    while !s.is_complete() {
        let rs = s.requests();
        assert!(!rs.is_empty());
        for r in rs {
            let answer = if packed {
                let req = Request::Map {
                    id: r.id,
                    grid: r.grid,
                    work: r.work.clone(),
                };
                let req = protocol::decode_request(&protocol::encode(&req)).unwrap();
                let resp = compute::answer(req, || 0.0, &mut |_| {});
                match protocol::decode_response(&protocol::encode(&resp)) {
                    Some(Response::Map { id, answer, .. }) if id == r.id => answer,
                    other => panic!("not the map's answer: {other:?}"),
                }
            } else {
                bslip::schedule::curves::answer(&r.grid, &r.work)
            };
            assert!(s.on_answer(r.worker, r.id, answer));
        }
    }
    s
}

#[test]
fn the_curve_maps_real_work_comes_back_whole_through_the_protocol() {
    let (through, direct) = (run_map(true), run_map(false));
    assert!(!direct.curves().is_empty(), "the slice has curves");
    assert_eq!(through.curves(), direct.curves());
    assert_eq!(through.seeds(), direct.seeds());
    assert_eq!(through.image(), direct.image());
    assert!(through.coarse().eq(direct.coarse()));
}
