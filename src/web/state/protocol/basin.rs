//! The basin's messages as flat lists of numbers (inside the messages of
//! [`super`]): a job ([`BasinJob`]) and its answer
//! ([`BasinData`]). Packing by hand keeps serde's per-type code out of the
//! page's wasm; every unpack checks lengths and ranges and fails with
//! `None` rather than guess.

use bslip::model::maps::failure::FailureKind;
use bslip::model::maps::gait::Gait;
use bslip::model::studies::basin::{BasinGrid, Outcome};
use bslip::model::studies::scan::{Axis, Guess};

use super::pack::{Pack, Reader};

/// What a worker computes: the outcomes of `cells` of `grid` with N =
/// `steps` and `radius`, and `graph` points of the running map.
#[derive(Clone, Debug, PartialEq)]
pub struct BasinJob {
    /// The grid (its gait is the basin's).
    pub grid: BasinGrid,
    /// N, the most steps per cell.
    pub steps: u32,
    /// Radius of arrival (units of l0).
    pub radius: f64,
    /// Points of the running graph y → R(y) to add (0: none).
    pub graph: u32,
    /// Newton starts of the attractors where the search finds none (the
    /// page's analysis's starts: `studies::basin::attractors_from`).
    pub starts: Guess,
    /// The cells (Δx index, y index).
    pub cells: Vec<(u16, u16)>,
}

/// A whole number in `0..=max` (exactly), or None.
fn whole(v: f64, max: f64) -> Option<f64> {
    (v.fract() == 0.0 && (0.0..=max).contains(&v)).then_some(v)
}

impl BasinJob {
    /// As numbers: gait (0 walking, 1 running), the Δx axis (from, to,
    /// step), the y axis, N, radius, graph points, the starts (a count and
    /// Δx, y each; a count and y each), then i, j of each cell.
    pub fn pack(&self) -> Vec<f64> {
        let g = &self.grid;
        let mut v = vec![
            match g.gait {
                Gait::Walking => 0.0,
                Gait::Running => 1.0,
            },
            g.dx.from,
            g.dx.to,
            g.dx.step,
            g.y.from,
            g.y.to,
            g.y.step,
            self.steps as f64,
            self.radius,
            self.graph as f64,
        ];
        self.starts.pack(&mut v);
        for &(i, j) in &self.cells {
            v.push(i as f64);
            v.push(j as f64);
        }
        v
    }

    /// The job packed in `v`; None if it is no job (the grid itself is
    /// checked by the worker, `BasinGrid::new`).
    pub fn unpack(v: &[f64]) -> Option<BasinJob> {
        let r = &mut Reader::new(v);
        let gait = Gait::unpack(r)?;
        let (dx, y) = (Axis::unpack(r)?, Axis::unpack(r)?);
        let steps = u32::unpack(r)?;
        let radius = r.num()?;
        let graph = u32::unpack(r)?;
        let starts = Guess::unpack(r)?;
        if !r.left().is_multiple_of(2) {
            return None;
        }
        let mut cells = Vec::new();
        while r.left() > 0 {
            cells.push((r.whole(65535.0)? as u16, r.whole(65535.0)? as u16));
        }
        Some(BasinJob {
            grid: BasinGrid { gait, dx, y },
            steps,
            radius,
            graph,
            starts,
            cells,
        })
    }
}

/// A worker's answer to a [`BasinJob`].
#[derive(Clone, Debug, PartialEq)]
pub struct BasinData {
    /// One per cell of the job, in its order.
    pub outcomes: Vec<Outcome>,
    /// The attractors' apex states [Δx, y] (running: [0, y]), numbered as
    /// the outcomes' targets.
    pub attractors: Vec<[f64; 2]>,
    /// The running graph (y, R(y) or None where the step fails), if asked.
    pub graph: Vec<(f64, Option<f64>)>,
    /// Time the worker spent (ms).
    pub elapsed_ms: f64,
}

/// An outcome as three numbers: (0, target, steps), (1, the failure
/// kind's index in `FailureKind::ALL`, step), (2, 0, 0) for wandering.
fn outcome_numbers(o: &Outcome) -> [f64; 3] {
    match *o {
        Outcome::Converged { target, steps } => [0.0, target as f64, steps as f64],
        Outcome::Failed { failure, step } => [
            1.0,
            FailureKind::ALL
                .iter()
                .position(|k| *k == failure)
                .unwrap_or(0) as f64,
            step as f64,
        ],
        Outcome::Wandering => [2.0, 0.0, 0.0],
    }
}

/// The outcome of three numbers, None for numbers that are none.
pub fn outcome_of(v: &[f64]) -> Option<Outcome> {
    let a = whole(*v.get(1)?, u32::MAX as f64)?;
    let b = whole(*v.get(2)?, u32::MAX as f64)? as u32;
    match whole(*v.first()?, 2.0)? as u8 {
        0 => Some(Outcome::Converged {
            target: a as usize,
            steps: b,
        }),
        1 => Some(Outcome::Failed {
            failure: *FailureKind::ALL.get(a as usize)?,
            step: b,
        }),
        _ => Some(Outcome::Wandering),
    }
}

/// The outcome as a test hook's text: "kind,a,b" of [`outcome_of`]'s numbers.
pub fn outcome_text(o: &Outcome) -> String {
    let n = outcome_numbers(o);
    format!("{},{},{}", n[0], n[1], n[2])
}

impl BasinData {
    /// As numbers: elapsed ms; the number of attractors, then Δx, y of
    /// each; the number of outcomes, then three numbers each; the number of
    /// graph points, then y, R(y) of each (R(y) = −1 where the step fails;
    /// heights are positive).
    pub fn pack(&self) -> Vec<f64> {
        let mut v = vec![self.elapsed_ms, self.attractors.len() as f64];
        for a in &self.attractors {
            v.extend_from_slice(a);
        }
        v.push(self.outcomes.len() as f64);
        for o in &self.outcomes {
            v.extend_from_slice(&outcome_numbers(o));
        }
        v.push(self.graph.len() as f64);
        for &(y, next) in &self.graph {
            v.push(y);
            v.push(next.unwrap_or(-1.0));
        }
        v
    }

    /// The answer packed in `v`; None if it is none.
    pub fn unpack(v: &[f64]) -> Option<BasinData> {
        let r = &mut Reader::new(v);
        let elapsed_ms = r.num()?;
        let mut attractors = Vec::new();
        for _ in 0..r.whole(1e6)? {
            attractors.push(<[f64; 2]>::unpack(r)?);
        }
        let mut outcomes = Vec::new();
        for _ in 0..r.whole(1e7)? {
            outcomes.push(outcome_of(r.nums(3)?)?);
        }
        let mut graph = Vec::new();
        for _ in 0..r.whole(1e7)? {
            let (y, next) = <(f64, f64)>::unpack(r)?;
            graph.push((y, (next >= 0.0).then_some(next)));
        }
        (r.left() == 0).then_some(BasinData {
            outcomes,
            attractors,
            graph,
            elapsed_ms,
        })
    }
}
