//! Which Runge–Kutta pair the stepper uses (its coefficients are in
//! `dopri5_tableau.rs` and `dop853_tableau.rs`).

use serde::{Deserialize, Serialize};

/// Which Runge–Kutta pair to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Method {
    /// Dormand–Prince 5(4), dense output of order 4.
    Dopri5,
    /// Dormand–Prince 8(5,3), dense output of order 7.
    Dop853,
}
