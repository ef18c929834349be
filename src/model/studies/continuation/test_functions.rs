//! Test functions of the changes of a fixed point (NOTES, Kuznetsov's
//! *Elements of applied bifurcation theory*, ch. 4 and 10): each changes
//! sign where an eigenvalue of the map's Jacobian J crosses the unit circle.
//!
//! - det(J − I) = (λ1 − 1)(λ2 − 1): an eigenvalue crosses +1 (a fold, or a
//!   branch point where another branch crosses);
//! - det(J + I) = (λ1 + 1)(λ2 + 1): an eigenvalue crosses −1 (period doubling);
//! - det J − 1 = |λ|² − 1 while the pair is complex: the pair crosses the
//!   unit circle (Neimark–Sacker).
//!
//! The running map is one-dimensional: λ − 1 and λ + 1.

use super::problem::Orbit;
use crate::model::maps::linalg::Mat2;
use serde::{Deserialize, Serialize};

/// Which test function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TestKind {
    /// det(J − I): an eigenvalue at +1.
    PlusOne,
    /// det(J + I): an eigenvalue at −1.
    MinusOne,
    /// det J − 1 with a complex pair: |λ| = 1.
    ComplexPair,
}

/// The test functions at one point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TestValues {
    /// det(J − I) (running: λ − 1).
    pub plus_one: f64,
    /// det(J + I) (running: λ + 1).
    pub minus_one: f64,
    /// det J − 1 while the eigenvalues are a complex pair (walking only).
    pub complex_pair: Option<f64>,
}

/// The discriminant ((a − d)/2)² + b c: negative for a complex pair.
pub fn discriminant(j: &Mat2) -> f64 {
    let hd = 0.5 * (j[0][0] - j[1][1]);
    hd * hd + j[0][1] * j[1][0]
}

impl TestKind {
    /// Its value for the Jacobian `j` of `orbit` (`None`: not defined here,
    /// a real pair for [`TestKind::ComplexPair`]).
    pub fn value(self, orbit: Orbit, j: &Mat2) -> Option<f64> {
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        let tr = j[0][0] + j[1][1];
        match (orbit, self) {
            (Orbit::Running, TestKind::PlusOne) => Some(j[1][1] - 1.0),
            (Orbit::Running, TestKind::MinusOne) => Some(j[1][1] + 1.0),
            (Orbit::Running, TestKind::ComplexPair) => None,
            // det(J − λ I) = λ² − tr λ + det at λ = ±1.
            (_, TestKind::PlusOne) => Some(1.0 - tr + det),
            (_, TestKind::MinusOne) => Some(1.0 + tr + det),
            (_, TestKind::ComplexPair) => (discriminant(j) < 0.0).then_some(det - 1.0),
        }
    }
}

impl TestValues {
    /// The test functions of the Jacobian `j` of `orbit`.
    pub fn of(orbit: Orbit, j: &Mat2) -> TestValues {
        TestValues {
            plus_one: TestKind::PlusOne.value(orbit, j).unwrap_or(f64::NAN),
            minus_one: TestKind::MinusOne.value(orbit, j).unwrap_or(f64::NAN),
            complex_pair: TestKind::ComplexPair.value(orbit, j),
        }
    }
}

/// Whether `a` and `b` have strictly opposite signs (a zero counts with
/// the side it is reached from: only a sign change brackets an event).
pub fn changes_sign(a: f64, b: f64) -> bool {
    (a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_test_vanishes_where_its_eigenvalue_is_on_the_unit_circle() {
        // diag(1, 0.5): +1; diag(−1, 0.3): −1; rotation by 40° at |λ| = 1.
        let (c, s) = (40f64.to_radians().cos(), 40f64.to_radians().sin());
        let cases: [(Mat2, TestKind); 3] = [
            ([[1.0, 0.0], [0.0, 0.5]], TestKind::PlusOne),
            ([[-1.0, 0.0], [0.0, 0.3]], TestKind::MinusOne),
            ([[c, -s], [s, c]], TestKind::ComplexPair),
        ];
        for (j, kind) in cases {
            assert!(
                kind.value(Orbit::Walking, &j).unwrap().abs() < 1e-15,
                "{kind:?}"
            );
            // Scaled by 1.01 the sign is that of |λ| > 1 … and by 0.99 the other.
            let sc = |f: f64| [[j[0][0] * f, j[0][1] * f], [j[1][0] * f, j[1][1] * f]];
            let (a, b) = (
                kind.value(Orbit::Walking, &sc(1.01)).unwrap(),
                kind.value(Orbit::Walking, &sc(0.99)).unwrap(),
            );
            assert!(changes_sign(a, b), "{kind:?}: {a} {b}");
        }
        assert_eq!(
            TestKind::ComplexPair.value(Orbit::Walking, &[[2.0, 0.0], [0.0, 0.5]]),
            None
        );
        let run = [[0.0, 0.0], [0.0, -1.0]];
        assert_eq!(TestKind::MinusOne.value(Orbit::Running, &run), Some(0.0));
    }
}
