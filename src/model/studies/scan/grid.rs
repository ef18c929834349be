//! Scan grids: validated axes of α0, k and Es, and the grid they span.

use crate::model::plant::params::{Body, ParamName, Params};
use serde::{Deserialize, Serialize};
use std::fmt;

/// Most values on one axis.
pub const MAX_AXIS_VALUES: usize = 100_000;

/// Most cells in one grid: a scan this size finishes in minutes on two
/// cores. Measured on the 816 J slice of figure 4b (8181 cells, release
/// build): about 2.3 ms of CPU per cell (the full search at every cell) and
/// about 0.3 kB of memory per cell (the CLI holds the cells, not their CSV or
/// JSON text). At 250 000 cells that is about 5 minutes on two cores and
/// 80 MB; the former cap of 4 000 000 meant over an hour and, with the JSON
/// built in memory at 3.2 kB per cell, 13 GB.
pub const MAX_CELLS: usize = 250_000;

/// One axis of a scan: the values `from, from + step, …` up to `to`
/// (inclusive, to within 1e-9 of a step).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    /// First value.
    pub from: f64,
    /// Last value (reached if `to − from` is a multiple of `step`).
    pub to: f64,
    /// Spacing (> 0).
    pub step: f64,
}

/// What is wrong with an axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum AxisProblem {
    /// Not of the form `FROM:TO:STEP` (or a single number).
    Syntax,
    /// A bound or the step is not a finite number.
    NotFinite,
    /// The step is zero or negative.
    StepNotPositive,
    /// `to` is below `from`.
    Reversed,
    /// A value lies outside the parameter's allowed range.
    OutOfRange,
    /// More than [`MAX_AXIS_VALUES`] values.
    TooManyValues,
}

/// A rejected scan: the axis and its range, or the grid's size.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum ScanError {
    /// An axis is invalid.
    Axis {
        /// The axis (`alpha`, `k` or `energy`).
        axis: ParamName,
        /// The axis as given.
        text: String,
        /// What is wrong.
        problem: AxisProblem,
    },
    /// The grid has more than [`MAX_CELLS`] cells.
    TooManyCells {
        /// Cells asked for.
        cells: usize,
    },
    /// A cell's parameters are invalid (the body's m, l0, g, or a derived
    /// scale at a corner of the grid).
    Params(crate::model::plant::params::ParamError),
}

impl AxisProblem {
    /// What is wrong, in words, whatever the axis stands for.
    pub fn words(&self) -> &'static str {
        match self {
            AxisProblem::Syntax => "expected from:to:step or a single value",
            AxisProblem::NotFinite => "from, to and step must be finite numbers",
            AxisProblem::StepNotPositive => "step must be > 0",
            AxisProblem::Reversed => "to must be >= from",
            AxisProblem::OutOfRange => "a value lies out of range",
            AxisProblem::TooManyValues => "too many values",
        }
    }

    /// What is wrong, in words, for an axis of the parameter `axis` (with
    /// its range and the limit on values).
    pub fn describe(&self, axis: ParamName) -> String {
        match self {
            AxisProblem::OutOfRange => format!("every value must lie in {}", axis.allowed()),
            AxisProblem::TooManyValues => format!("at most {MAX_AXIS_VALUES} values per axis"),
            other => other.words().to_string(),
        }
    }
}

impl fmt::Display for ScanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScanError::Axis {
                axis,
                text,
                problem,
            } => write!(
                f,
                "invalid {} axis {text}: {}",
                axis.as_str(),
                problem.describe(*axis)
            ),
            ScanError::TooManyCells { cells } => write!(
                f,
                "the grid has {cells} cells: at most {MAX_CELLS} are allowed"
            ),
            ScanError::Params(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ScanError {}

impl Axis {
    /// One value.
    pub fn single(value: f64) -> Axis {
        Axis {
            from: value,
            to: value,
            step: 1.0,
        }
    }

    /// Parses `FROM:TO:STEP` or a single number for the axis `name`, and validates it.
    pub fn parse(name: ParamName, text: &str) -> Result<Axis, ScanError> {
        let err = |problem| ScanError::Axis {
            axis: name,
            text: text.to_string(),
            problem,
        };
        let parts: Vec<&str> = text.split(':').map(str::trim).collect();
        let num = |s: &str| s.parse::<f64>().map_err(|_| err(AxisProblem::Syntax));
        let axis = match parts.as_slice() {
            [v] => Axis::single(num(v)?),
            [a, b, c] => Axis {
                from: num(a)?,
                to: num(b)?,
                step: num(c)?,
            },
            _ => return Err(err(AxisProblem::Syntax)),
        };
        axis.check(name, text)?;
        Ok(axis)
    }

    /// Checks the axis as the values of the parameter `name`.
    pub fn validate(&self, name: ParamName) -> Result<(), ScanError> {
        self.check(name, &self.to_string())
    }

    /// What is wrong with the axis as a list of values, whatever they
    /// stand for: not finite, step not positive, reversed, too many values.
    pub fn shape_problem(&self) -> Option<AxisProblem> {
        if !(self.from.is_finite() && self.to.is_finite() && self.step.is_finite()) {
            return Some(AxisProblem::NotFinite);
        }
        if self.step <= 0.0 {
            return Some(AxisProblem::StepNotPositive);
        }
        if self.to < self.from {
            return Some(AxisProblem::Reversed);
        }
        if (self.to - self.from) / self.step >= MAX_AXIS_VALUES as f64 {
            return Some(AxisProblem::TooManyValues);
        }
        None
    }

    /// [`Axis::validate`], naming the axis as the user wrote it (`text`).
    fn check(&self, name: ParamName, text: &str) -> Result<(), ScanError> {
        let err = |problem| ScanError::Axis {
            axis: name,
            text: text.to_string(),
            problem,
        };
        if let Some(problem) = self.shape_problem() {
            return Err(err(problem));
        }
        let last = self.value(self.len() - 1);
        let in_range = |v: f64| match name {
            ParamName::Alpha0 => v > 0.0 && v < 90.0,
            _ => v > 0.0,
        };
        if !in_range(self.value(0)) || !in_range(last) {
            return Err(err(AxisProblem::OutOfRange));
        }
        Ok(())
    }

    /// Number of values.
    pub fn len(&self) -> usize {
        ((self.to - self.from) / self.step + 1e-9).floor() as usize + 1
    }

    /// Always false: an axis has at least one value.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The `i`-th value, `from + i · step` (not accumulated), rounded to 13
    /// significant digits: the number a user would type for it (60.3, not
    /// 60.300000000000004), so that a cell and the single-point analysis at
    /// its printed parameters agree exactly.
    pub fn value(&self, i: usize) -> f64 {
        let v = self.from + i as f64 * self.step;
        format!("{v:.12e}").parse().unwrap_or(v)
    }

    /// All values.
    pub fn values(&self) -> Vec<f64> {
        (0..self.len()).map(|i| self.value(i)).collect()
    }
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.from == self.to {
            write!(f, "{}", self.from)
        } else {
            write!(f, "{}:{}:{}", self.from, self.to, self.step)
        }
    }
}

/// A validated grid α0 (deg) × k (N/m) × Es (J), with the body parameters
/// (m, l0, g) of `body`. Deserializing validates it too (e.g. in a worker).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawGrid")]
pub struct ScanGrid {
    alpha: Axis,
    k: Axis,
    energy: Axis,
    body: Body,
}

/// A grid as it arrives from outside, before validation.
#[derive(Deserialize)]
struct RawGrid {
    alpha: Axis,
    k: Axis,
    energy: Axis,
    body: Body,
}

impl TryFrom<RawGrid> for ScanGrid {
    type Error = ScanError;
    fn try_from(r: RawGrid) -> Result<ScanGrid, ScanError> {
        ScanGrid::with_body(r.alpha, r.k, r.energy, r.body)
    }
}

impl ScanGrid {
    /// A grid with the paper's m, l0 and g.
    pub fn new(alpha: Axis, k: Axis, energy: Axis) -> Result<ScanGrid, ScanError> {
        ScanGrid::with_body(alpha, k, energy, Body::PAPER)
    }

    /// A grid with the m, l0 and g of `body`. Every cell is valid: the axes
    /// lie in their parameters' ranges, and the derived scales (k̂, Ês),
    /// monotonic in k and Es, are checked at every corner of the grid.
    pub fn with_body(
        alpha: Axis,
        k: Axis,
        energy: Axis,
        body: Body,
    ) -> Result<ScanGrid, ScanError> {
        alpha.validate(ParamName::Alpha0)?;
        k.validate(ParamName::Stiffness)?;
        energy.validate(ParamName::Energy)?;
        let ends = |a: &Axis| [a.value(0), a.value(a.len() - 1)];
        for a in ends(&alpha) {
            for kk in ends(&k) {
                for e in ends(&energy) {
                    Params::new(body.spec(a, kk, e)).map_err(ScanError::Params)?;
                }
            }
        }
        let cells = alpha
            .len()
            .saturating_mul(k.len())
            .saturating_mul(energy.len());
        if cells > MAX_CELLS {
            return Err(ScanError::TooManyCells { cells });
        }
        Ok(ScanGrid {
            alpha,
            k,
            energy,
            body,
        })
    }

    /// The body (m, l0, g).
    pub fn body(&self) -> Body {
        self.body
    }

    /// The α0 axis (deg).
    pub fn alpha(&self) -> Axis {
        self.alpha
    }
    /// The k axis (N/m).
    pub fn k(&self) -> Axis {
        self.k
    }
    /// The Es axis (J).
    pub fn energy(&self) -> Axis {
        self.energy
    }
    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.alpha.len() * self.k.len() * self.energy.len()
    }
    /// Number of lines (one per (Es, k)); each line runs over α0.
    pub fn lines(&self) -> usize {
        self.k.len() * self.energy.len()
    }

    /// The parameters of one cell.
    pub fn params(&self, alpha_index: usize, k_index: usize, energy_index: usize) -> Params {
        Params::new(self.body.spec(
            self.alpha.value(alpha_index),
            self.k.value(k_index),
            self.energy.value(energy_index),
        ))
        .expect("a validated grid's cells are valid")
    }

    /// The cells of line `line` (= energy_index · k.len() + k_index), in
    /// order of α0. Lines are numbered energy-major, then by k. Panics if
    /// `line >= self.lines()`, like an index out of bounds.
    pub fn line(&self, line: usize) -> Vec<Params> {
        let (e, k) = (line / self.k.len(), line % self.k.len());
        (0..self.alpha.len())
            .map(|a| self.params(a, k, e))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::maps::gait::GaitChoice;
    use crate::model::studies::scan::ScanSettings;

    #[test]
    fn grids_validate_when_deserialized() {
        let grid = ScanGrid::new(
            Axis {
                from: 60.0,
                to: 80.0,
                step: 0.25,
            },
            Axis::single(14_000.0),
            Axis::single(816.0),
        )
        .unwrap();
        let text = serde_json::to_string(&grid).unwrap();
        let back: ScanGrid = serde_json::from_str(&text).unwrap();
        assert_eq!(back, grid);
        let bad = text.replace("\"to\":80.0", "\"to\":95.0");
        assert_ne!(bad, text);
        let err = serde_json::from_str::<ScanGrid>(&bad).unwrap_err();
        // In the model's terms, without the CLI's flag syntax.
        let text = err.to_string();
        assert!(
            text.contains("alpha axis") && !text.contains("--"),
            "{text}"
        );
        assert!(text.contains(ParamName::Alpha0.allowed()), "{text}");
        let settings = ScanSettings::new(GaitChoice::Both);
        let s: ScanSettings =
            serde_json::from_str(&serde_json::to_string(&settings).unwrap()).unwrap();
        assert_eq!(s, settings);
    }

    #[test]
    fn every_corner_of_a_grid_is_checked() {
        // k̂ = k l0/(m g) leaves its range only at the far corner in k.
        let body = Body {
            mass: 1e-3,
            ..Body::PAPER
        };
        let ok = ScanGrid::with_body(
            Axis::single(70.0),
            Axis::single(5.0),
            Axis::single(1e-3),
            body,
        );
        assert!(ok.is_ok(), "{ok:?}");
        let far = ScanGrid::with_body(
            Axis::single(70.0),
            Axis {
                from: 5.0,
                to: 50_000.0,
                step: 5.0,
            },
            Axis::single(1e-3),
            body,
        );
        match far {
            Err(ScanError::Params(e)) => assert_eq!(e.name, ParamName::KHat),
            other => panic!("{other:?}"),
        }
    }
}
