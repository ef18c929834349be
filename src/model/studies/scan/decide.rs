//! The decision at one cell: the full search, and continuation where it
//! finds no stable fixed point.

use super::cell::{Cell, CellClass, CellSource, Guess};
use crate::model::maps::fixed_points::{find_running, find_walking};
use crate::model::maps::fixed_points::{
    polish_running, polish_walking, FixedPoint, FoundBy, SearchConfig,
};
use crate::model::maps::gait::{Gait, GaitChoice};
use crate::model::plant::hybrid::SolverConfig;
use crate::model::plant::params::Params;
use crate::model::studies::analysis::GaitSummary;
use crate::model::studies::report::{
    analyse_fixed_point, best, report_of, FixedPointReport, SUMMARY_SAMPLES,
};
use serde::{Deserialize, Serialize};

/// How a scan decides a cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ScanMethod {
    /// The full search at every cell, and continuation from the neighbours'
    /// stable fixed points where it finds none (module docs).
    Continuation,
    /// The full search at every cell only: exactly the single-point analysis.
    FullSearch,
}

/// Settings of a scan.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScanSettings {
    /// Which gaits.
    pub gait: GaitChoice,
    /// With or without continuation.
    pub method: ScanMethod,
    /// The integrator of every fixed point, search and analysis.
    pub solver: SolverConfig,
    /// The search.
    pub search: SearchConfig,
}

impl ScanSettings {
    /// Default solver and search, continuation.
    pub fn new(gait: GaitChoice) -> ScanSettings {
        ScanSettings {
            gait,
            method: ScanMethod::Continuation,
            solver: SolverConfig::default(),
            search: SearchConfig::default(),
        }
    }
}

/// One gait's answer at a cell.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Found {
    fp: FixedPoint,
    summary: Option<GaitSummary>,
    source: CellSource,
}

/// One gait's outcome: found, or not (and how that was decided).
pub(super) type Outcome = Result<Found, CellSource>;

/// The most stable of `fps` ([`best`]), taken out.
fn most_stable_of(fps: Vec<FixedPoint>) -> Option<FixedPoint> {
    best(&fps).cloned()
}

fn found(p: &Params, s: &ScanSettings, fp: FixedPoint, source: CellSource) -> Found {
    let summary = analyse_fixed_point(p, &s.solver, &fp, SUMMARY_SAMPLES).map(|a| a.summary);
    Found {
        fp,
        summary,
        source,
    }
}

/// Newton from each guess of `gait`: the stable fixed points it verifies.
fn continue_gait(p: &Params, s: &ScanSettings, gait: Gait, guess: &Guess) -> Vec<FixedPoint> {
    let (cfg, opts) = (&s.solver, &s.search);
    let fps: Vec<FixedPoint> = match gait {
        Gait::Walking => guess
            .walking
            .iter()
            .filter_map(|g| polish_walking(p, cfg, opts, *g))
            .collect(),
        Gait::Running => guess
            .running
            .iter()
            .filter_map(|g| polish_running(p, cfg, opts, *g))
            .collect(),
    };
    fps.into_iter().filter(|f| f.stable).collect()
}

/// The full search for one gait: every fixed point it finds.
fn search_gait(p: &Params, s: &ScanSettings, gait: Gait) -> Vec<FixedPoint> {
    match gait {
        Gait::Walking => find_walking(p, &s.solver, &s.search).fixed_points,
        Gait::Running => find_running(p, &s.solver, &s.search).fixed_points,
    }
}

/// One gait's fixed points at `p` by a cell's rule: every fixed point the
/// full search finds; where none of them is stable, with
/// [`ScanMethod::Continuation`], also the stable ones that Newton verifies
/// from `guess` (found by [`FoundBy::NewtonFromGuess`]), each once
/// ([`SearchConfig::same_fixed_point`]).
fn gait_fixed_points(p: &Params, s: &ScanSettings, gait: Gait, guess: &Guess) -> Vec<FixedPoint> {
    with_starts(p, s, gait, guess, search_gait(p, s, gait))
}

/// [`gait_fixed_points`] where the full search found `fps`.
fn with_starts(
    p: &Params,
    s: &ScanSettings,
    gait: Gait,
    guess: &Guess,
    mut fps: Vec<FixedPoint>,
) -> Vec<FixedPoint> {
    if s.method == ScanMethod::Continuation && best(&fps).is_none() {
        for fp in continue_gait(p, s, gait, guess) {
            if !fps.iter().any(|f| s.search.same_fixed_point(p, f, &fp)) {
                fps.push(fp);
            }
        }
    }
    fps
}

/// Where a cell's fixed point came from.
fn source_of(fp: &FixedPoint) -> CellSource {
    match fp.found_by {
        FoundBy::NewtonFromGuess => CellSource::Continuation,
        _ => CellSource::Search,
    }
}

/// One gait at one cell: the most stable of [`gait_fixed_points`].
fn gait_outcome(p: &Params, s: &ScanSettings, gait: Gait, guess: &Guess) -> Outcome {
    outcome_of(p, s, gait_fixed_points(p, s, gait, guess))
}

/// The most stable of one gait's `fps` at a cell.
fn outcome_of(p: &Params, s: &ScanSettings, fps: Vec<FixedPoint>) -> Outcome {
    match most_stable_of(fps) {
        Some(fp) => {
            let source = source_of(&fp);
            Ok(found(p, s, fp, source))
        }
        None => Err(CellSource::Search),
    }
}

/// A cell's two gaits (`None`: not scanned).
#[derive(Clone, Debug)]
pub(super) struct Parts {
    pub(super) walking: Option<Outcome>,
    pub(super) running: Option<Outcome>,
}

/// Whether `choice` scans walking, and running.
pub(super) fn gaits(choice: GaitChoice) -> (bool, bool) {
    (
        choice.includes(Gait::Walking),
        choice.includes(Gait::Running),
    )
}

pub(super) fn cell_of(p: &Params, parts: &Parts) -> Cell {
    let w = parts.walking.as_ref().and_then(|o| o.as_ref().ok());
    let r = parts.running.as_ref().and_then(|o| o.as_ref().ok());
    let shape = |f: &Found| match f.summary {
        Some(s) => (s.peaks, s.symmetric),
        // Not analysable (not seen for a stable fixed point): no peak count.
        None => (0, f.fp.dx.is_some_and(|d| d.abs() < 1e-6 * p.leg_length())),
    };
    let class = match (w, r) {
        (Some(w), Some(_)) => {
            let (peaks, symmetric) = shape(w);
            CellClass::WalkingAndRunning { peaks, symmetric }
        }
        (Some(w), None) => {
            let (peaks, symmetric) = shape(w);
            CellClass::Walking { peaks, symmetric }
        }
        (None, Some(_)) => CellClass::Running,
        (None, None) => CellClass::None,
    };
    let shown = w.or(r);
    // A `none` cell is the full search's answer.
    let source = shown.map_or(CellSource::Search, |f| f.source);
    Cell {
        alpha_deg: p.alpha0_deg(),
        k: p.stiffness(),
        energy: p.energy(),
        class,
        peaks: shown.map(|f| shape(f).0),
        symmetric: shown.map(|f| shape(f).1),
        stable: shown.is_some(),
        dx: shown.and_then(|f| f.fp.dx),
        y: shown.map(|f| f.fp.y),
        max_abs_eigenvalue: shown.map(|f| f.fp.max_abs_eigenvalue),
        speed: shown.and_then(|f| f.summary.map(|s| s.speed)),
        vertical_excursion: shown.and_then(|f| f.summary.map(|s| s.vertical_excursion)),
        found_by: source,
        running_y: r.map(|f| f.fp.y),
    }
}

pub(super) fn parts_at(p: &Params, s: &ScanSettings, guess: &Guess) -> Parts {
    parts_searched(p, s, guess, None)
}

/// [`parts_at`], with the walking full search's fixed points given where
/// it has run already.
fn parts_searched(
    p: &Params,
    s: &ScanSettings,
    guess: &Guess,
    walking: Option<Vec<FixedPoint>>,
) -> Parts {
    let (walk, run) = gaits(s.gait);
    let walking_fps = |w: Option<Vec<FixedPoint>>| match w {
        Some(fps) => with_starts(p, s, Gait::Walking, guess, fps),
        None => gait_fixed_points(p, s, Gait::Walking, guess),
    };
    Parts {
        walking: walk.then(|| outcome_of(p, s, walking_fps(walking))),
        running: run.then(|| gait_outcome(p, s, Gait::Running, guess)),
    }
}

/// Every fixed point of `settings`' gaits at `p` by a cell's rule, walking
/// first: the full search's (as
/// `bslip fixed-points` finds them), and for each gait of which it finds no
/// stable one, the stable fixed points that Newton verifies from `guess`:
/// the rule of [`scan_cell`] for one parameter set and the starts its
/// caller knows (the page: the gait of the parameters before; `bslip
/// fixed-points --dx --y`; the basin's attractors). Near a Neimark–Sacker
/// curve a stable gait's basin can hold none of the search's 50 seeds.
pub fn cell_fixed_points(p: &Params, settings: &ScanSettings, guess: &Guess) -> Vec<FixedPoint> {
    let (walk, run) = gaits(settings.gait);
    let mut fps = Vec::new();
    for (gait, wanted) in [(Gait::Walking, walk), (Gait::Running, run)] {
        if wanted {
            fps.extend(gait_fixed_points(p, settings, gait, guess));
        }
    }
    fps
}

/// [`cell_fixed_points`], each with its gait's scalars ([`report_of`]).
pub fn fixed_points_at(
    p: &Params,
    settings: &ScanSettings,
    guess: &Guess,
) -> Vec<FixedPointReport> {
    cell_fixed_points(p, settings, guess)
        .into_iter()
        .map(|fp| report_of(p, &settings.solver, fp))
        .collect()
}

/// One cell, continuing from `guess` (the stable fixed points of adjacent
/// cells; empty for none).
pub fn scan_cell(p: &Params, settings: &ScanSettings, guess: &Guess) -> Cell {
    cell_of(p, &parts_at(p, settings, guess))
}

/// [`scan_cell`] where the walking full search (`find_walking` at
/// `settings`' solver and search) has run already and found `walking`: the
/// page's map shares it with the boundaries' coarse cell there.
pub fn scan_cell_searched(
    p: &Params,
    settings: &ScanSettings,
    guess: &Guess,
    walking: Vec<FixedPoint>,
) -> Cell {
    cell_of(p, &parts_searched(p, settings, guess, Some(walking)))
}

/// Fills the gaits that `parts` lacks by continuation from `guess`; true if
/// anything was found.
pub(super) fn continue_missing(
    p: &Params,
    s: &ScanSettings,
    parts: &mut Parts,
    guess: &Guess,
) -> bool {
    let mut changed = false;
    for (slot, gait, any) in [
        (&mut parts.walking, Gait::Walking, !guess.walking.is_empty()),
        (&mut parts.running, Gait::Running, !guess.running.is_empty()),
    ] {
        if let (Some(Err(_)), true) = (&slot, any) {
            if let Some(fp) = most_stable_of(continue_gait(p, s, gait, guess)) {
                *slot = Some(Ok(found(p, s, fp, CellSource::Continuation)));
                changed = true;
            }
        }
    }
    changed
}

pub(super) fn guess_of(parts: &Parts) -> Guess {
    let mut g = Guess::default();
    if let Some(Ok(f)) = &parts.walking {
        g.walking.push([f.fp.dx.unwrap_or(0.0), f.fp.y]);
    }
    if let Some(Ok(f)) = &parts.running {
        g.running.push(f.fp.y);
    }
    g
}

/// The outcomes a cell records, as far as continuation needs them: which
/// gaits are missing. (Found gaits are kept in the cell itself.)
pub(super) fn parts_from_cell(c: &Cell, choice: GaitChoice) -> Parts {
    let (walk, run) = gaits(choice);
    let missing = || Err(c.found_by);
    Parts {
        walking: (walk && !c.has_walking()).then(missing),
        running: (run && !c.has_running()).then(missing),
    }
}

/// `old` with the gaits that continuation found in `parts`.
pub(super) fn merge(p: &Params, old: &Cell, parts: &Parts) -> Cell {
    let new = cell_of(p, parts);
    if !old.stable {
        return new;
    }
    // One gait was there already: the cell becomes walking-and-running,
    // showing the walking fixed point.
    let (w, r) = if old.has_walking() {
        (old, &new)
    } else {
        (&new, old)
    };
    let (peaks, symmetric) = (w.peaks.unwrap_or(0), w.symmetric.unwrap_or(false));
    Cell {
        class: CellClass::WalkingAndRunning { peaks, symmetric },
        running_y: r.running_y,
        ..*w
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::maps::fixed_points::FoundBy;

    fn found(gait: Gait, dx: Option<f64>, y: f64, peaks: usize, speed: f64) -> Found {
        Found {
            fp: FixedPoint {
                gait,
                dx,
                y,
                eigenvalues: Vec::new(),
                eigenvectors: Vec::new(),
                max_abs_eigenvalue: 0.5,
                stable: true,
                residual: 0.0,
                found_by: FoundBy::NewtonFromGuess,
                seeds: Vec::new(),
            },
            summary: Some(GaitSummary {
                speed,
                step_length: 0.5,
                step_time: 0.5,
                double_support_time: 0.1,
                duty_factor: 0.6,
                peaks,
                symmetric: dx == Some(0.0),
                recovery_percent: 30.0,
                vertical_excursion: 0.05,
                peak_ratio: 1.0,
            }),
            source: CellSource::Search,
        }
    }

    #[test]
    fn both_gaits_show_the_walking_fixed_point_and_keep_the_running_one() {
        let p = Params::paper(70.0, 20_000.0, 1000.0).unwrap();
        let walk = found(Gait::Walking, Some(0.0), 0.97, 2, 1.2);
        let run = found(Gait::Running, None, 0.9, 1, 3.5);
        let both = cell_of(
            &p,
            &Parts {
                walking: Some(Ok(walk.clone())),
                running: Some(Ok(run.clone())),
            },
        );
        assert_eq!(
            both.class,
            CellClass::WalkingAndRunning {
                peaks: 2,
                symmetric: true
            }
        );
        assert_eq!(
            (both.dx, both.y, both.speed),
            (Some(0.0), Some(0.97), Some(1.2))
        );
        assert_eq!(both.running_y, Some(0.9));
        assert!(both.has_walking() && both.has_running());
        let g = Guess::of(&both);
        assert_eq!((g.walking, g.running), (vec![[0.0, 0.97]], vec![0.9]));
        // Running only: its own numbers; a walking part found later merges in.
        let parts = Parts {
            walking: Some(Err(CellSource::Search)),
            running: Some(Ok(run)),
        };
        let running = cell_of(&p, &parts);
        assert_eq!(running.class, CellClass::Running);
        assert_eq!(
            (running.dx, running.y, running.speed),
            (None, Some(0.9), Some(3.5))
        );
        let merged = merge(
            &p,
            &running,
            &Parts {
                walking: Some(Ok(walk)),
                running: None,
            },
        );
        assert_eq!(merged, both);
        // Nothing: `none`, the search's answer.
        let none = cell_of(
            &p,
            &Parts {
                walking: Some(Err(CellSource::Search)),
                running: Some(Err(CellSource::Search)),
            },
        );
        assert_eq!(
            (none.class, none.found_by),
            (CellClass::None, CellSource::Search)
        );
        assert!(!none.stable && none.y.is_none() && none.running_y.is_none());
    }
}
