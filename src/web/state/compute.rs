//! What a worker computes (`crate::workers::worker` posts it): the answer
//! to each [`Request`] with the model's searches — the fixed points of
//! both gaits with their stance analyses, the curve map's work, and the
//! basin's outcomes of a batch of cells (`model::studies::basin::outcome`)
//! with, for running, the graph of the map
//! (`model::studies::cobweb::running_graph`). The attractors (the stable
//! fixed points, `model::studies::basin::attractors`) are searched once
//! per parameter set and gait and kept for the next batches. Pure: the
//! page answers here too when it has no worker.

use super::protocol::basin::{BasinData, BasinJob};
use super::protocol::{
    self, AnalyseResult, BranchData, BranchJob, FixedPointData, Request, Response,
};
use bslip::model::maps::fixed_points::{FixedPoint, SearchConfig};
use bslip::model::maps::gait::{Gait, GaitChoice};
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::{ParamSpec, Params};
use bslip::model::studies::basin::{
    attractors_from, check_settings, outcome, BasinGrid, BasinSettings,
};
use bslip::model::studies::cobweb::running_graph;
use bslip::model::studies::continuation::{
    Branch, BranchPoint, Continuation, ContinuationConfig, Period, Start,
};
use bslip::model::studies::report::nearest_to_stable;
use bslip::model::studies::report::{
    analyse_fixed_point, best_of_gait, fixed_point_reports, ParamsReport, SUMMARY_SAMPLES,
};
use bslip::model::studies::scan::{fixed_points_at, Guess, ScanSettings};
use std::cell::RefCell;

/// The attractors of a parameter set, a gait and the starts.
type Attractors = (ParamSpec, Gait, Guess, Vec<FixedPoint>);

thread_local! {
    /// The attractors of the last parameter set, gait and starts asked about.
    static ATTRACTORS: RefCell<Option<Attractors>> = const { RefCell::new(None) };
}

/// Most points of the running graph a request may ask for.
pub const MAX_GRAPH: u32 = 2000;

/// The answer to the packed `job` at `spec`: the outcomes of its cells,
/// and its graph points of the running map, packed; an error names what
/// is wrong. `beat` is called after each cell (the worker's heartbeat:
/// `super::super::worker`).
pub fn basin_cells(
    spec: ParamSpec,
    job: &[f64],
    now: impl Fn() -> f64,
    beat: &mut dyn FnMut(),
) -> Result<Vec<f64>, String> {
    let t0 = now();
    let Some(BasinJob {
        grid,
        steps,
        radius,
        cells,
        graph,
        starts,
    }) = BasinJob::unpack(job)
    else {
        return Err("invalid basin job: not a list of cells of a grid".to_string());
    };
    let p = Params::new(spec).map_err(|e| e.to_string())?;
    let settings = BasinSettings {
        steps,
        radius,
        ..BasinSettings::default()
    };
    check_settings(&settings).map_err(|e| e.to_string())?;
    if graph > MAX_GRAPH {
        return Err(format!(
            "invalid graph {graph}: allowed are 0 to {MAX_GRAPH} points"
        ));
    }
    let grid = BasinGrid::new(grid.gait, grid.dx, grid.y).map_err(|e| e.to_string())?;
    let gait = grid.gait;
    let fps = ATTRACTORS.with(|a| {
        let mut a = a.borrow_mut();
        match &*a {
            Some((s, g, from, f)) if *s == spec && *g == gait && *from == starts => f.clone(),
            _ => {
                let f = attractors_from(&p, &settings.solver, gait, &starts);
                *a = Some((spec, gait, starts.clone(), f.clone()));
                f
            }
        }
    });
    let (cols, rows) = (grid.dx.len(), grid.y.len());
    let outcomes = cells
        .iter()
        .map(|&(i, j)| {
            let (i, j) = ((i as usize).min(cols - 1), (j as usize).min(rows - 1));
            let o = outcome(&p, gait, &fps, &settings, grid.state(i, j));
            beat();
            o
        })
        .collect();
    let graph = if graph >= 2 && gait == Gait::Running {
        running_graph(&p, &settings.solver, graph as usize)
            .into_iter()
            .map(|g| (g.y, g.next))
            .collect()
    } else {
        Vec::new()
    };
    Ok(BasinData {
        outcomes,
        attractors: fps.iter().map(|f| [f.dx.unwrap_or(0.0), f.y]).collect(),
        graph,
        elapsed_ms: now() - t0,
    }
    .pack())
}

/// What the worker does with a message: the packed reply to a packed
/// request, None for anything that is not a request.
pub fn handle(words: &[f64], now: impl Fn() -> f64) -> Option<Vec<f64>> {
    handle_with(words, now, &mut |_| {})
}

/// [`handle`], calling `beat` with the request's id after each cell of a
/// batch.
pub fn handle_with(
    words: &[f64],
    now: impl Fn() -> f64,
    beat: &mut dyn FnMut(u32),
) -> Option<Vec<f64>> {
    let req = protocol::decode_request(words)?;
    Some(protocol::encode(&answer(req, now, beat)))
}

/// The answer to a request; `beat` is called with its id after each cell
/// of a batch (the heartbeat).
pub fn answer(req: Request, now: impl Fn() -> f64, beat: &mut dyn FnMut(u32)) -> Response {
    match req {
        Request::Analyse { id, spec, starts } => Response::Analysis {
            id,
            result: analyse(spec, &starts, now).map(Box::new),
        },
        Request::Branch { id, job } => Response::Branch {
            id,
            result: branch(&job, now).map(Box::new),
        },
        Request::Basin { id, spec, job } => Response::Basin {
            id,
            result: basin_cells(spec, &job, now, &mut || beat(id)),
        },
        Request::Map { id, grid, work } => {
            let t0 = now();
            let answer = bslip::schedule::curves::answer_each(&grid, &work, &mut || beat(id));
            Response::Map {
                id,
                answer,
                elapsed_ms: now() - t0,
            }
        }
    }
}

/// Both gaits' fixed points and the analysis of the most stable of each;
/// where the search finds no stable gait, Newton from `starts`
/// ([`fixed_points_at`], as `bslip fixed-points --dx --y`).
pub fn analyse(
    spec: ParamSpec,
    starts: &Guess,
    now: impl Fn() -> f64,
) -> Result<AnalyseResult, String> {
    let t0 = now();
    let p = Params::new(spec).map_err(|e| e.to_string())?;
    let settings = ScanSettings::new(GaitChoice::Both);
    let cfg = settings.solver;
    let fixed_points = fixed_points_at(&p, &settings, starts);
    // The index of the most stable stable point of `gait` (the model's choice).
    let best = |gait: Gait| {
        let b = best_of_gait(&fixed_points, gait)?;
        fixed_points.iter().position(|r| std::ptr::eq(r, b))
    };
    let walking = best(Gait::Walking);
    let running = best(Gait::Running);
    let analysis = |i: Option<usize>| {
        i.and_then(|i| analyse_fixed_point(&p, &cfg, &fixed_points[i].fixed_point, SUMMARY_SAMPLES))
    };
    let walking_analysis = analysis(walking);
    let running_analysis = analysis(running);
    Ok(AnalyseResult {
        params: ParamsReport::of(&p),
        fixed_points: fixed_points.into_iter().map(FixedPointData::from).collect(),
        walking,
        running,
        walking_analysis,
        running_analysis,
        elapsed_ms: now() - t0,
    })
}

/// The branch of `job`: from its fixed point (or the most stable the search
/// finds) followed both ways over the range, joined in order of the
/// parameter along the branch, with every change met.
pub fn branch(job: &BranchJob, now: impl Fn() -> f64) -> Result<BranchData, String> {
    let t0 = now();
    let p = Params::new(job.spec).map_err(|e| e.to_string())?;
    let cfg = SolverConfig::default();
    let state = match job.state {
        Some(s) => s,
        None => {
            let fps = fixed_point_reports(&p, &cfg, &SearchConfig::default(), job.gait.into());
            let fp = nearest_to_stable(&fps)
                .map(|r| r.fixed_point.clone())
                .ok_or_else(|| format!("no {} fixed point to follow", job.gait))?;
            [fp.dx.unwrap_or(0.0), fp.y]
        }
    };
    let here = job.vary.value(&p);
    let ccfg = ContinuationConfig::default();
    let [lo, hi] = job.range;
    // Each half from the start to one end of the range (none if the start
    // is at that end).
    let half = |to: f64| -> Result<Option<Branch>, String> {
        if (to - here).abs() < 1e-12 {
            return Ok(None);
        }
        let start = Start {
            params: p,
            gait: job.gait,
            period: Period::One,
            state,
            param: job.vary,
            to,
        };
        let c = Continuation::new(&start, &ccfg).map_err(|e| e.to_string())?;
        Ok(Some(c.run()))
    };
    let (down, up) = (half(lo.min(hi))?, half(lo.max(hi))?);
    let row = |b: &BranchPoint| {
        [
            b.value,
            b.dx.unwrap_or(f64::NAN),
            b.y,
            b.max_abs_eigenvalue,
            if b.stable { 1.0 } else { 0.0 },
        ]
    };
    // The lower half backwards (it ends at the start), then the upper
    // from its start on (the start once).
    let mut points: Vec<[f64; 5]> = Vec::new();
    let mut changes = Vec::new();
    if let Some(d) = &down {
        points.extend(d.points.iter().rev().map(row));
        changes.extend(d.changes.iter().rev().cloned());
    }
    if let Some(u) = &up {
        let skip = usize::from(down.is_some());
        points.extend(u.points.iter().skip(skip).map(row));
        changes.extend(u.changes.iter().cloned());
    }
    Ok(BranchData {
        vary: job.vary,
        points,
        changes,
        elapsed_ms: now() - t0,
    })
}
