//! The domain map's slice — the α0 × k grid at one Es — as the page's map
//! ([`crate::schedule::curves::CurveFill`]) shows it: its extent, fine and
//! coarse, and a cell as shown (computed, or labelled by its region).

use crate::model::studies::scan::{Axis, Cell, CellClass, ScanError, ScanGrid};

/// The extent of a slice: α0 and k with the fine grid's steps, and the
/// coarse grid's steps (multiples of the fine ones: the coarse cells are
/// fine cells, see [`DomainAxes::strides`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DomainAxes {
    /// α0 (deg), fine step.
    pub alpha: Axis,
    /// k (N/m), fine step.
    pub k: Axis,
    /// α0 step of the coarse grid (deg).
    pub coarse_alpha_step: f64,
    /// k step of the coarse grid (N/m).
    pub coarse_k_step: f64,
}

impl DomainAxes {
    /// The fine grid at Es = `energy` (J).
    pub fn grid(&self, energy: f64) -> Result<ScanGrid, ScanError> {
        ScanGrid::new(self.alpha, self.k, Axis::single(energy))
    }

    /// The coarse grid's steps in fine cells (α0, k): each coarse step
    /// over the fine one, rounded, at least 1.
    pub fn strides(&self) -> [usize; 2] {
        let ratio = |coarse: f64, fine: f64| (coarse / fine).round().max(1.0) as usize;
        [
            ratio(self.coarse_alpha_step, self.alpha.step),
            ratio(self.coarse_k_step, self.k.step),
        ]
    }
}

/// The page's map's slice, figure 4b's window: α0 60–80° by 0.25°, k
/// 5–30 kN/m by 0.25 kN/m (81 × 101 cells); first coarse, by 2° and 2 kN/m
/// (11 × 13: the boundaries' stride, [`crate::schedule::curves::map_config`]).
pub const MAP_SLICE: DomainAxes = DomainAxes {
    alpha: Axis {
        from: 60.0,
        to: 80.0,
        step: 0.25,
    },
    k: Axis {
        from: 5_000.0,
        to: 30_000.0,
        step: 250.0,
    },
    coarse_alpha_step: 2.0,
    coarse_k_step: 2_000.0,
};

/// A cell of the map as shown.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DomainCell<'a> {
    /// Computed.
    Computed(&'a Cell),
    /// Not computed: the class of the region it lies in.
    Filled(CellClass),
}
