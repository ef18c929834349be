//! 2×2 linear algebra: solving, eigenvalues.

use serde::de::{Deserialize, Deserializer};
use serde::ser::{Serialize, SerializeTuple, Serializer};

/// A complex number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Complex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl Complex {
    /// The modulus |z|.
    pub fn abs(self) -> f64 {
        self.re.hypot(self.im)
    }
}

/// Serialised as `[re, im]`.
impl Serialize for Complex {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut t = s.serialize_tuple(2)?;
        t.serialize_element(&self.re)?;
        t.serialize_element(&self.im)?;
        t.end()
    }
}

/// Read from `[re, im]`.
impl<'de> Deserialize<'de> for Complex {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let [re, im] = <[f64; 2]>::deserialize(d)?;
        Ok(Complex { re, im })
    }
}

/// A 2×2 matrix in row-major order `[[a, b], [c, d]]`.
pub type Mat2 = [[f64; 2]; 2];

/// Solves `m x = r`; `None` when `m` is singular to working precision.
pub fn solve2(m: &Mat2, r: [f64; 2]) -> Option<[f64; 2]> {
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let scale = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    if !det.is_finite() || det.abs() <= 1e-14 * scale * scale {
        return None;
    }
    Some([
        (r[0] * m[1][1] - m[0][1] * r[1]) / det,
        (m[0][0] * r[1] - r[0] * m[1][0]) / det,
    ])
}

/// The two eigenvalues of `m`, larger modulus first.
pub fn eigenvalues2(m: &Mat2) -> [Complex; 2] {
    let tr = m[0][0] + m[1][1];
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let half = 0.5 * tr;
    // Discriminant in the cancellation-free form ((a − d)/2)² + b c.
    let hd = 0.5 * (m[0][0] - m[1][1]);
    let disc = hd * hd + m[0][1] * m[1][0];
    let mut out = if disc >= 0.0 {
        let sq = disc.sqrt();
        // The larger root without cancellation; the other from the determinant.
        let big = if half >= 0.0 { half + sq } else { half - sq };
        let small = if big != 0.0 { det / big } else { 0.0 };
        [Complex { re: big, im: 0.0 }, Complex { re: small, im: 0.0 }]
    } else {
        let sq = (-disc).sqrt();
        [Complex { re: half, im: sq }, Complex { re: half, im: -sq }]
    };
    if out[1].abs() > out[0].abs() {
        out.swap(0, 1);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenvalues_satisfy_trace_and_determinant() {
        let cases: [Mat2; 5] = [
            [[0.5, 0.2], [0.1, 0.3]],
            [[0.0, -1.0], [1.0, 0.0]],
            [[0.9, 0.5], [-0.4, 0.7]],
            [[1e-8, 1.0], [0.0, 1e-8]],
            [[-2.0, 0.0], [0.0, 0.25]],
        ];
        for m in cases {
            let [a, b] = eigenvalues2(&m);
            let tr = m[0][0] + m[1][1];
            let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            assert!((a.re + b.re - tr).abs() < 1e-14 && (a.im + b.im).abs() < 1e-14);
            let pr = a.re * b.re - a.im * b.im;
            let pi = a.re * b.im + a.im * b.re;
            assert!((pr - det).abs() < 1e-14 && pi.abs() < 1e-14, "{m:?}");
            assert!(a.abs() >= b.abs());
        }
    }

    #[test]
    fn solve_and_singular() {
        let m = [[2.0, 1.0], [1.0, 3.0]];
        let x = solve2(&m, [3.0, 5.0]).unwrap();
        assert!((2.0 * x[0] + x[1] - 3.0).abs() < 1e-15);
        assert!((x[0] + 3.0 * x[1] - 5.0).abs() < 1e-15);
        assert!(solve2(&[[1.0, 2.0], [2.0, 4.0]], [1.0, 1.0]).is_none());
    }
}
