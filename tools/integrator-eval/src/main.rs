//! Accuracy, work and speed of bslip's DOP853 against `differential-equations`
//! on the single-support phase of a walking step at example A (see lib.rs).
//!
//! `cargo run --release` prints Markdown tables. Timings are the median (and
//! quartiles) over 105 batches of repeated whole integrations per solver,
//! the batches of all solvers interleaved (see `time_all`).

use bslip::model::hybrid::SolverConfig;
use bslip::model::params::Params;
use integrator_eval::*;
use std::hint::black_box;
use std::time::{Duration, Instant};

/// Times every row's integration: median and quartiles (ns) of one call.
/// Batches (≥ 3 ms each) run round-robin over all rows, 5 rounds of 21, so
/// that load from other processes falls on every solver alike.
fn time_all(rows: &mut [Row]) {
    let mut batch = Vec::new();
    for r in rows.iter_mut() {
        // Warm up and size the batch.
        let start = Instant::now();
        let mut n = 0u64;
        while start.elapsed() < Duration::from_millis(50) {
            (r.bench)();
            n += 1;
        }
        let per_call = start.elapsed().as_secs_f64() / n as f64;
        batch.push(((3e-3 / per_call).ceil() as u64).max(1));
    }
    let mut samples = vec![Vec::new(); rows.len()];
    for _round in 0..5 {
        for (i, r) in rows.iter_mut().enumerate() {
            for _ in 0..21 {
                let t = Instant::now();
                for _ in 0..batch[i] {
                    (r.bench)();
                }
                samples[i].push(t.elapsed().as_secs_f64() * 1e9 / batch[i] as f64);
            }
        }
    }
    for (r, mut s) in rows.iter_mut().zip(samples) {
        s.sort_by(|a, b| a.total_cmp(b));
        let q = |f: f64| s[((s.len() - 1) as f64 * f).round() as usize];
        r.timing = (q(0.5), q(0.25), q(0.75));
    }
}

fn max_abs(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

struct Row {
    name: String,
    tol: f64,
    out: Outcome,
    /// One whole integration, without the analysis.
    bench: Box<dyn FnMut()>,
    timing: (f64, f64, f64),
}

fn print_rows(p: &Params, reference: &Outcome, rows: &[Row]) {
    println!(
        "| solver | tol | steps acc/rej | RHS evals | \\|Δt_TD\\| (s) | \\|Δ(x,y)\\|∞ (m) | \\|Δ(vx,vy)\\|∞ (m/s) | \\|y−y_TD\\| (m) | root-finder error (s) | \\|Δt\\| of exact root on own interpolant (s) | \\|E−Es\\| (J) | median µs [q1, q3] | ns / acc. step |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        let o = &r.out;
        let dt = (o.t - reference.t).abs();
        let dpos = max_abs(&o.state[..2], &reference.state[..2]);
        let dvel = max_abs(&o.state[2..], &reference.state[2..]);
        let (root, exact_dt) = match o.exact {
            Some((te, _)) => (
                format!("{:.1e}", (o.t - te).abs()),
                format!("{:.1e}", (te - reference.t).abs()),
            ),
            None => ("–".into(), "–".into()),
        };
        let resid = (o.state[1] - p.touchdown_height()).abs();
        let de = (energy(p, &o.state) - p.energy()).abs();
        let evals = o
            .rhs_evals
            .map(|e| e.to_string())
            .unwrap_or_else(|| "–".into());
        let (m, q1, q3) = r.timing;
        println!(
            "| {} | {:.0e} | {}/{} | {} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {} | {} | {:.1e} | {:.2} [{:.2}, {:.2}] | {:.0} |",
            r.name,
            r.tol,
            o.accepted,
            o.rejected,
            evals,
            dt,
            dpos,
            dvel,
            resid,
            root,
            exact_dt,
            de,
            m / 1e3,
            q1 / 1e3,
            q3 / 1e3,
            m / o.accepted as f64
        );
    }
}

fn main() {
    let p = params();
    let ts = p.time_scale();
    let s0 = initial_state(&p);
    println!("# integrator-eval: single support at example A, apex → touchdown\n");
    println!(
        "start [x, y, vx, vy] = {:?}, y_TD = {:.16} m, E(start) − Es = {:.1e} J\n",
        s0,
        p.touchdown_height(),
        energy(&p, &s0) - p.energy()
    );

    // ---- Reference -------------------------------------------------------
    let h_ref = 1e-3 * ts;
    let r_ours = ours_direct(&p, 1e-14, h_ref, 0.0, true);
    println!("## Reference (tol 1e-14, max step 1e-3·sqrt(l0/g) = {h_ref:.3e} s)\n");
    println!("| solver | event located by | t_TD (s) | state [x, y, vx, vy] at touchdown | steps | \\|Δt\\| vs reference (s) | \\|Δstate\\|∞ vs reference |");
    println!("|---|---|---|---|---|---|---|");
    let row = |name: &str, how: &str, t: f64, s: &[f64; 4], steps: u64| {
        println!(
            "| {name} | {how} | {t:.15} | {s:?} | {steps} | {:.1e} | {:.1e} |",
            (t - r_ours.t).abs(),
            max_abs(s, &r_ours.state)
        );
    };
    row(
        "bslip DOP853 (the reference)",
        "Illinois, to adjacent floats",
        r_ours.t,
        &r_ours.state,
        r_ours.accepted,
    );
    for (name, m) in [
        ("d-e DOP853", DeMethod::Dop853),
        ("d-e Verner 9(8) `rkv989e`", DeMethod::Verner98),
    ] {
        let o = de_event(&p, m, DeEvents::Brent, 1e-14, h_ref, true);
        let (te, se) = o.exact.expect("analysed");
        row(
            name,
            "bisection on its interpolant, to adjacent floats",
            te,
            &se,
            o.accepted,
        );
        row(name, "its `EventSolout` (Brent)", o.t, &o.state, o.accepted);
    }
    println!();

    // ---- The crate's root finder on a known root ------------------------------
    println!("## The crate's `EventSolout` on a cubic with a known root r = t_TD\n");
    println!("| h_max | event time − r (s) |");
    println!("|---|---|");
    for h_max in [0.05 * ts, 0.02 * ts, 1e-3 * ts] {
        let te = de_brent_on_cubic(r_ours.t, h_max);
        println!("| {h_max:.3e} s | {:.1e} |", te - r_ours.t);
    }
    println!();

    // ---- Dense output of the touchdown step ---------------------------------
    println!("## Dense output inside the step that contains the touchdown (tol 1e-12)\n");
    println!("Max-norm error of the interpolated state [x, y, vx, vy] against the reference at fractions s of the step (s = 0 and 1 are the step's end points).\n");
    let fracs: Vec<f64> = (0..=8).map(|i| i as f64 / 8.0).collect();
    println!("| solver | step [t0, t1] (s) | s = 0 | 1/4 | 1/2 | 3/4 | 1 | max over s = k/8 |");
    println!("|---|---|---|---|---|---|---|---|");
    let cap = SolverConfig::default().max_step * ts;
    for (label, h_max) in [("max step 0.05·T", cap), ("no max step", f64::INFINITY)] {
        for (name, samples) in [
            (
                "bslip DOP853",
                ours_touchdown_step(&p, 1e-12, h_max, &fracs),
            ),
            ("d-e DOP853", de_touchdown_step(&p, 1e-12, h_max, &fracs)),
        ] {
            let errs: Vec<f64> = samples
                .iter()
                .map(|(t, y)| max_abs(y, &reference_at(&p, *t)))
                .collect();
            let max = errs.iter().cloned().fold(0.0, f64::max);
            println!(
                "| {name}, {label} | [{:.6}, {:.6}] | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} |",
                samples[0].0, samples[8].0, errs[0], errs[2], errs[4], errs[6], errs[8], max
            );
        }
    }
    println!();

    // ---- Comparison per tolerance ------------------------------------------
    println!(
        "## Comparison (errors against the reference; T = sqrt(l0/g) = {ts:.6} s, bslip's max step 0.05·T = {cap:.4} s)\n"
    );
    let mut rows = Vec::new();
    for tol in [1e-8, 1e-10, 1e-12] {
        let cfg = SolverConfig::default().with_tol(tol);
        let cfg_free = SolverConfig {
            max_step: f64::INFINITY,
            ..cfg
        };
        for (label, c) in [("max step 0.05·T", cfg), ("no max step", cfg_free)] {
            let h_max = c.max_step * ts;
            let hy = ours_hybrid(&p, &c);
            let di = ours_direct(&p, tol, h_max, c.event_tol, true);
            // The one-guard loop is the same algorithm as Hybrid: same steps, same answer.
            assert_eq!((hy.accepted, hy.rejected), (di.accepted, di.rejected));
            assert_eq!(
                hy.t.to_bits(),
                di.t.to_bits(),
                "tol {tol}: {} vs {}",
                hy.t,
                di.t
            );
            assert_eq!(hy.state, di.state);
            rows.push(Row {
                name: format!("bslip `Hybrid`, {label}"),
                tol,
                out: Outcome {
                    rhs_evals: di.rhs_evals,
                    exact: di.exact,
                    ..hy
                },
                bench: Box::new(move || {
                    black_box(ours_hybrid(black_box(&p), black_box(&c)));
                }),
                timing: (0.0, 0.0, 0.0),
            });
            rows.push(Row {
                name: format!("bslip `Stepper` one-guard loop, {label}"),
                tol,
                out: di,
                bench: Box::new(move || {
                    black_box(ours_direct(black_box(&p), tol, h_max, c.event_tol, false));
                }),
                timing: (0.0, 0.0, 0.0),
            });
        }
        for (label, h_max) in [("h_max 0.05·T", cap), ("no h_max", f64::INFINITY)] {
            for (how, ev) in [
                ("`EventSolout` (Brent)", DeEvents::Brent),
                ("Illinois `Solout`", DeEvents::Illinois),
            ] {
                let m = DeMethod::Dop853;
                rows.push(Row {
                    name: format!("d-e DOP853 `solve_ode` + {how}, {label}"),
                    tol,
                    out: de_event(&p, m, ev, tol, h_max, true),
                    bench: Box::new(move || {
                        black_box(de_event(black_box(&p), m, ev, tol, h_max, false));
                    }),
                    timing: (0.0, 0.0, 0.0),
                });
            }
        }
        rows.push(Row {
            name: "d-e DOP853 `IVP::ode(..).event(..).solve()`, no h_max".into(),
            tol,
            out: de_builder(&p, tol, f64::INFINITY),
            bench: Box::new(move || {
                black_box(de_builder(black_box(&p), tol, f64::INFINITY));
            }),
            timing: (0.0, 0.0, 0.0),
        });
    }
    time_all(&mut rows);
    print_rows(&p, &r_ours, &rows);
    println!();
    println!("d-e = differential-equations 0.7.0. RHS evals of `Hybrid` are those of the one-guard loop (same steps, asserted; no other guard changes sign before touchdown, so no other step builds dense output).");
}
