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

/// A unit eigenvector of `m` for its eigenvalue `l` (complex in general):
/// `(b, λ − a)` or `(λ − d, c)`, whichever is longer, scaled to length 1 with
/// its first non-zero component real and positive. For `m = λ I` (every
/// vector is one) the unit vector along the axis `axis` (0 or 1).
pub fn eigenvector2(m: &Mat2, l: Complex, axis: usize) -> [Complex; 2] {
    let c = |re: f64, im: f64| Complex { re, im };
    let (a, b, cc, d) = (m[0][0], m[0][1], m[1][0], m[1][1]);
    let u = [c(b, 0.0), c(l.re - a, l.im)];
    let v = [c(l.re - d, l.im), c(cc, 0.0)];
    let norm = |w: &[Complex; 2]| (w[0].abs().powi(2) + w[1].abs().powi(2)).sqrt();
    let w = if norm(&u) >= norm(&v) { u } else { v };
    let n = norm(&w);
    let scale = m
        .iter()
        .flatten()
        .fold(0.0f64, |x, y| x.max(y.abs()))
        .max(l.abs());
    if n <= 1e-14 * scale.max(f64::MIN_POSITIVE) {
        let mut e = [c(0.0, 0.0); 2];
        e[axis.min(1)] = c(1.0, 0.0);
        return e;
    }
    // Rotate so the first non-zero component is real and positive.
    let lead = if w[0].abs() > 1e-12 * n { w[0] } else { w[1] };
    let r = lead.abs();
    let (cr, ci) = (lead.re / r, -lead.im / r); // the conjugate phase
    let rot = |z: Complex| c((z.re * cr - z.im * ci) / n, (z.re * ci + z.im * cr) / n);
    [rot(w[0]), rot(w[1])]
}

/// The eigenvectors of `m` for `eigenvalues` (as [`eigenvector2`]).
pub fn eigenvectors2(m: &Mat2, eigenvalues: &[Complex; 2]) -> [[Complex; 2]; 2] {
    [
        eigenvector2(m, eigenvalues[0], 0),
        eigenvector2(m, eigenvalues[1], 1),
    ]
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
    fn eigenvectors_satisfy_m_v_equals_lambda_v() {
        let cases: [Mat2; 6] = [
            [[0.5, 0.2], [0.1, 0.3]],
            [[0.0, -1.0], [1.0, 0.0]],
            [[0.9, 0.5], [-0.4, 0.7]],
            [[-2.0, 0.0], [0.0, 0.25]],
            [[0.78, -3.4], [0.09, 0.83]],
            [[0.7, 0.0], [0.0, 0.7]],
        ];
        for m in cases {
            let e = eigenvalues2(&m);
            for (l, v) in e.iter().zip(eigenvectors2(&m, &e)) {
                let len = (v[0].abs().powi(2) + v[1].abs().powi(2)).sqrt();
                assert!((len - 1.0).abs() < 1e-12, "{m:?}");
                for row in 0..2 {
                    // (m v)_row − λ v_row, complex.
                    let re = m[row][0] * v[0].re + m[row][1] * v[1].re
                        - (l.re * v[row].re - l.im * v[row].im);
                    let im = m[row][0] * v[0].im + m[row][1] * v[1].im
                        - (l.re * v[row].im + l.im * v[row].re);
                    assert!(re.abs() < 1e-12 && im.abs() < 1e-12, "{m:?} {l:?} {v:?}");
                }
            }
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
