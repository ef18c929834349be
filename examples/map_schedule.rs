//! The page's 816 J map from curves, scheduled for 1, 2 and 3 workers on a
//! virtual clock: each message's work is timed once natively (one
//! thread), and a message goes to the first worker free, as in the page.
//! Prints each phase's work and the wall time it would take, so that the
//! pool's best speed-up is known without a browser (docs/performance.md).
//!   cargo run --release --example map_schedule [energy=816]
//!
//! With `--ceiling`, it instead measures what this machine allows two
//! workers: the map's whole work done once by one thread, then by two
//! threads at once (each the whole work), medians of 3; the ceiling is
//! 2 · t(one) / t(two at once), the speed-up two workers would have if the
//! work split perfectly. Prints one JSON line.
//!
//! With `--scheduler`, it measures the scheduler's own work, which the page
//! does on its main thread while the workers wait at a phase's end: one
//! fill's answers recorded, then the fill replayed from them 21 times;
//! the medians of its total time and of its largest single call. Prints
//! one JSON line.
use bslip::schedule::curves::{answer, CurveFill, Phase};
use bslip::schedule::MAP_SLICE;
use std::collections::BTreeMap;

fn name(p: Phase) -> String {
    match p {
        Phase::Coarse => "coarse".into(),
        Phase::Segments => "segments".into(),
        Phase::Traces { round } => format!("traces {round}"),
        Phase::Fine { round } => format!("fine {round}"),
        Phase::Done => "done".into(),
    }
}

/// The map's whole work at `energy` by one worker (seconds).
fn all_work(energy: f64) -> f64 {
    let t0 = std::time::Instant::now();
    let mut s = CurveFill::new(MAP_SLICE, 1);
    s.start(energy).unwrap();
    s.ready(0);
    while !s.is_complete() {
        for r in s.requests() {
            let a = answer(&r.grid, &r.work);
            s.on_answer(r.worker, r.id, a);
        }
    }
    t0.elapsed().as_secs_f64()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The scheduler's own work (the page's main thread) without the workers':
/// the answers of one fill recorded, then the fill replayed from them, 21
/// times; the medians of its total and of its largest single call.
fn scheduler(energy: f64) {
    let mut s = CurveFill::new(MAP_SLICE, 1);
    s.start(energy).unwrap();
    s.ready(0);
    let mut answers = Vec::new();
    while !s.is_complete() {
        for r in s.requests() {
            let a = answer(&r.grid, &r.work);
            answers.push((r.worker, r.id, a.clone()));
            s.on_answer(r.worker, r.id, a);
        }
    }
    let (mut totals, mut largest) = (Vec::new(), Vec::new());
    for _ in 0..21 {
        let mut s = CurveFill::new(MAP_SLICE, 1);
        let t0 = std::time::Instant::now();
        s.start(energy).unwrap();
        s.ready(0);
        let (mut total, mut max) = (t0.elapsed().as_secs_f64(), 0.0f64);
        for (w, id, a) in answers.iter().cloned() {
            let t0 = std::time::Instant::now();
            let asked = s.requests();
            s.on_answer(w, id, a);
            let dt = t0.elapsed().as_secs_f64();
            assert!(asked.len() <= 1, "one worker");
            total += dt;
            max = max.max(dt);
        }
        assert!(s.is_complete(), "the replay completes the fill");
        totals.push(total);
        largest.push(max);
    }
    println!(
        "{{\"answers\":{},\"scheduler_ms\":{:.2},\"largest_call_ms\":{:.2}}}",
        answers.len(),
        1e3 * median(totals),
        1e3 * median(largest)
    );
}

fn ceiling(energy: f64) {
    let (mut one, mut two) = (Vec::new(), Vec::new());
    for _ in 0..3 {
        one.push(all_work(energy));
        let t0 = std::time::Instant::now();
        std::thread::scope(|sc| {
            let a = sc.spawn(|| all_work(energy));
            let b = sc.spawn(|| all_work(energy));
            a.join().unwrap();
            b.join().unwrap();
        });
        two.push(t0.elapsed().as_secs_f64());
    }
    let (m1, m2) = (median(one.clone()), median(two.clone()));
    println!(
        "{{\"one_s\":{one:?},\"two_at_once_s\":{two:?},\"ceiling\":{:.3}}}",
        2.0 * m1 / m2
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let energy: f64 = args
        .iter()
        .find(|a| !a.starts_with("--"))
        .map_or(816.0, |s| s.parse().unwrap());
    if args.iter().any(|a| a == "--ceiling") {
        return ceiling(energy);
    }
    if args.iter().any(|a| a == "--scheduler") {
        return scheduler(energy);
    }
    for workers in [1usize, 2, 3] {
        let mut s = CurveFill::new(MAP_SLICE, workers);
        s.start(energy).unwrap();
        for w in 0..workers {
            s.ready(w);
        }
        // Virtual time; each worker busy until `free[w]`; answers pending.
        let mut now = 0.0f64;
        let mut pending: Vec<(f64, usize, u32, bslip::schedule::MapAnswer, Phase)> = Vec::new();
        let mut work: BTreeMap<String, (f64, usize, f64)> = BTreeMap::new();
        let mut phase_start = 0.0;
        let mut last_phase = s.phase().unwrap();
        // The scheduler's own time (the page's main thread): its requests
        // and its handling of each answer, the largest of those alone.
        let (mut main_s, mut main_max) = (0.0f64, 0.0f64);
        while !s.is_complete() {
            let t0 = std::time::Instant::now();
            let requests = s.requests();
            let dt = t0.elapsed().as_secs_f64();
            main_s += dt;
            main_max = main_max.max(dt);
            for r in requests {
                let p = s.phase().unwrap();
                let t0 = std::time::Instant::now();
                let a = answer(&r.grid, &r.work);
                let dt = t0.elapsed().as_secs_f64();
                let e = work.entry(name(p)).or_insert((0.0, 0, 0.0));
                e.0 += dt;
                e.1 += 1;
                e.2 = e.2.max(dt);
                pending.push((now + dt, r.worker, r.id, a, p));
            }
            pending.sort_by(|a, b| b.0.total_cmp(&a.0));
            let (t, w, id, a, _) = pending.pop().expect("work pending");
            now = t;
            let t0 = std::time::Instant::now();
            s.on_answer(w, id, a);
            let dt = t0.elapsed().as_secs_f64();
            main_s += dt;
            main_max = main_max.max(dt);
            let p = s.phase().unwrap();
            if p != last_phase {
                let wall = now - phase_start;
                if let Some(e) = work.get_mut(&name(last_phase)) {
                    e.2 = wall;
                }
                phase_start = now;
                last_phase = p;
            }
        }
        let total: f64 = work.values().map(|v| v.0).sum();
        println!(
            "{workers} worker(s): wall {now:.3} s, work {total:.3} s; the scheduler's own {:.1} ms (largest call {:.1} ms)",
            1e3 * main_s,
            1e3 * main_max
        );
        for (k, (cpu, n, wall)) in &work {
            println!("  {k:<10} {n:>4} messages, work {cpu:.3} s, wall {wall:.3} s");
        }
    }
}
