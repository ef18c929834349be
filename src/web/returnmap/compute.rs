//! The worker's side of the basin: the outcomes of a batch of cells
//! (`model::studies::basin::outcome`) and, for running, the graph of the
//! map (`model::studies::cobweb::running_graph`). The attractors (the
//! stable fixed points, `model::studies::basin::attractors`) are searched
//! once per parameter set and gait and kept for the next batches.

use super::wire::{BasinData, BasinJob};
use bslip::model::maps::fixed_points::FixedPoint;
use bslip::model::maps::gait::Gait;
use bslip::model::plant::params::{ParamSpec, Params};
use bslip::model::studies::basin::{attractors, check_settings, outcome, BasinGrid, BasinSettings};
use bslip::model::studies::cobweb::running_graph;
use std::cell::RefCell;

thread_local! {
    /// The attractors of the last parameter set and gait asked about.
    static ATTRACTORS: RefCell<Option<(ParamSpec, Gait, Vec<FixedPoint>)>> = const { RefCell::new(None) };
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
            Some((s, g, f)) if *s == spec && *g == gait => f.clone(),
            _ => {
                let f = attractors(&p, &settings.solver, gait);
                *a = Some((spec, gait, f.clone()));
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
