//! Ridders' extrapolation of central differences with its own error
//! estimate: the independent oracle of the exact derivatives
//! (`tests/jacobian.rs` for ∂R/∂s, `tests/sensitivity.rs` for ∂R/∂p).

/// Ridders' extrapolation of the central difference `(f(h) − f(−h)) / 2h`
/// of every component of `f` (Richardson tableau with step ratio 1.4 from
/// `h0`). Returns the estimate with the smallest error estimate per
/// component, and that error. A step at which `f` fails is skipped (the
/// tableau restarts below it).
pub fn ridders<const N: usize>(
    f: &dyn Fn(f64) -> Option<[f64; N]>,
    h0: f64,
) -> ([f64; N], [f64; N]) {
    const CON: f64 = 1.4;
    const LEVELS: usize = 14;
    let mut best = ([f64::NAN; N], [f64::INFINITY; N]);
    for c in 0..N {
        let mut table = [[0.0f64; LEVELS]; LEVELS];
        let mut h = h0;
        let mut start = 0;
        for i in 0..LEVELS {
            let diff = match (f(h), f(-h)) {
                (Some(a), Some(b)) => (a[c] - b[c]) / (2.0 * h),
                _ => {
                    start = i + 1;
                    h /= CON;
                    continue;
                }
            };
            table[0][i] = diff;
            let mut fac = CON * CON;
            for j in 1..=(i - start) {
                table[j][i] = (table[j - 1][i] * fac - table[j - 1][i - 1]) / (fac - 1.0);
                fac *= CON * CON;
                let err = (table[j][i] - table[j - 1][i])
                    .abs()
                    .max((table[j][i] - table[j - 1][i - 1]).abs());
                if err <= best.1[c] {
                    best.0[c] = table[j][i];
                    best.1[c] = err;
                }
            }
            // Higher order made it worse by a factor of two: stop.
            if i > start
                && (table[i - start][i] - table[i - start - 1][i - 1]).abs() >= 2.0 * best.1[c]
            {
                break;
            }
            h /= CON;
        }
    }
    best
}

/// [`ridders`] from first steps 1e-4, 1e-5 and 1e-6 (the map can jump
/// close to a fixed point, e.g. where a new apex appears), keeping per
/// component the estimate with the smallest error.
pub fn ridders_best<const N: usize>(f: &dyn Fn(f64) -> Option<[f64; N]>) -> ([f64; N], [f64; N]) {
    let mut best = ([f64::NAN; N], [f64::INFINITY; N]);
    for h0 in [1e-4, 1e-5, 1e-6] {
        let (d, err) = ridders(f, h0);
        for c in 0..N {
            if err[c] < best.1[c] {
                best.0[c] = d[c];
                best.1[c] = err[c];
            }
        }
    }
    best
}
