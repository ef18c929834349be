//! Small dense linear algebra for the continuation's bordered systems: at
//! most four unknowns (two apex coordinates and two parameters).

/// A vector of at most four components; the first `n` are used.
pub type Vector = [f64; 4];

/// A matrix of at most 4 × 4 entries, row-major; the first `n` rows and
/// columns are used.
pub type Matrix = [[f64; 4]; 4];

/// The Euclidean norm of the first `n` components.
pub fn norm(v: &Vector, n: usize) -> f64 {
    v[..n].iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// The dot product of the first `n` components.
pub fn dot(a: &Vector, b: &Vector, n: usize) -> f64 {
    a[..n].iter().zip(&b[..n]).map(|(x, y)| x * y).sum()
}

/// `a − b` (all four components).
pub fn sub(a: &Vector, b: &Vector) -> Vector {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]
}

/// `a + t b` (all four components).
pub fn axpy(a: &Vector, t: f64, b: &Vector) -> Vector {
    [
        a[0] + t * b[0],
        a[1] + t * b[1],
        a[2] + t * b[2],
        a[3] + t * b[3],
    ]
}

/// The largest absolute value of the first `n` components.
pub fn max_abs(v: &Vector, n: usize) -> f64 {
    v[..n].iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// Solves `a x = b` for the leading `n × n` block by Gaussian elimination
/// with row scaling and partial pivoting; `None` when it is singular to working precision.
pub fn solve(a: &Matrix, b: &Vector, n: usize) -> Option<Vector> {
    let mut m = *a;
    let mut r = *b;
    // Each row scaled to a largest entry of one (the rows of a bordered
    // system differ by orders of magnitude).
    for i in 0..n {
        let s = max_abs(&m[i], n);
        if !(s.is_finite() && s > 0.0) {
            return None;
        }
        for v in &mut m[i][..n] {
            *v /= s;
        }
        r[i] /= s;
    }
    let scale = 1.0;
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))
            .expect("a row");
        if m[pivot][col].abs() <= 1e-14 * scale {
            return None;
        }
        m.swap(col, pivot);
        r.swap(col, pivot);
        let (pivot_row, pivot_r) = (m[col], r[col]);
        for (row, ri) in m.iter_mut().zip(r.iter_mut()).take(n).skip(col + 1) {
            let f = row[col] / pivot_row[col];
            for (v, pv) in row[col..n].iter_mut().zip(&pivot_row[col..n]) {
                *v -= f * pv;
            }
            *ri -= f * pivot_r;
        }
    }
    let mut x = [0.0; 4];
    for row in (0..n).rev() {
        let s: f64 = (row + 1..n).map(|c| m[row][c] * x[c]).sum();
        x[row] = (r[row] - s) / m[row][row];
    }
    x[..n].iter().all(|v| v.is_finite()).then_some(x)
}

/// The unit tangent of the curve whose `n − 1` equations have the rows
/// `rows` (each of `n` entries) as derivative: the null vector, oriented
/// so that it points along `prev` (`prev · t > 0`). Found by solving the
/// bordered system `[rows; prevᵀ] z = e_n`; `None` when that is singular
/// (`prev` orthogonal to the null space, or the rows of rank below n − 1).
pub fn tangent(rows: &Matrix, n: usize, prev: &Vector) -> Option<Vector> {
    let mut a = *rows;
    a[n - 1] = *prev;
    let mut e = [0.0; 4];
    e[n - 1] = 1.0;
    let z = solve(&a, &e, n)?;
    let len = norm(&z, n);
    let mut t = [0.0; 4];
    for i in 0..n {
        t[i] = z[i] / len;
    }
    Some(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solve_det_and_tangent() {
        let a: Matrix = [
            [2.0, 1.0, 0.0, 1.0],
            [1.0, 3.0, 1.0, 0.0],
            [0.0, 1.0, 4.0, 1.0],
            [1.0, 0.0, 1.0, 5.0],
        ];
        let b = [1.0, 2.0, 3.0, 4.0];
        for n in 1..=4 {
            let x = solve(&a, &b, n).unwrap();
            for (row, bi) in a.iter().zip(&b).take(n) {
                let ax: f64 = (0..n).map(|c| row[c] * x[c]).sum();
                assert!((ax - bi).abs() < 1e-13, "n = {n}");
            }
        }

        assert!(solve(
            &[
                [1.0, 2.0, 0.0, 0.0],
                [2.0, 4.0, 0.0, 0.0],
                [0.0; 4],
                [0.0; 4]
            ],
            &b,
            2
        )
        .is_none());
        // The null vector of one equation x + 2y − z = 0 along (1, 0, 1).
        let rows: Matrix = [[1.0, 2.0, -1.0, 0.0], [0.0; 4], [0.0; 4], [0.0; 4]];
        let prev = [1.0, 0.0, 1.0, 0.0];
        // Two equations in three unknowns: add x − y = 0.
        let mut two = rows;
        two[1] = [1.0, -1.0, 0.0, 0.0];
        let t = tangent(&two, 3, &prev).unwrap();
        assert!((norm(&t, 3) - 1.0).abs() < 1e-14 && dot(&t, &prev, 3) > 0.0);
        for r in &two[..2] {
            assert!(dot(r, &t, 3).abs() < 1e-14);
        }
    }
}
