//! Fewer points for the same polyline: a path in whole pixels (what a
//! plotters backend strokes) without its repeated points and without the
//! points that lie on the straight run from the point before to the point
//! after, in the same direction. What is left is the same polyline (the
//! same segments; a join between two segments in one direction adds
//! nothing), with fewer segments to rasterise: a live plot samples 200
//! times a second, several samples to a pixel. The engines' antialiasing
//! of the joins left out differs by a few levels of 255 on about 1 % of a
//! curve's pixels (tests/browser/web.rs).

/// A point in pixels.
pub type Pixel = (i32, i32);

/// Whether `b` lies on the run from `a` to `c`, strictly going on (the
/// same direction): then `a → b → c` is the segment `a → c`.
fn passes(a: Pixel, b: Pixel, c: Pixel) -> bool {
    let (u, v) = (
        (i64::from(b.0 - a.0), i64::from(b.1 - a.1)),
        (i64::from(c.0 - b.0), i64::from(c.1 - b.1)),
    );
    u.0 * v.1 == u.1 * v.0 && u.0 * v.0 + u.1 * v.1 > 0
}

/// `path` thinned (see the module documentation): its first and last
/// points kept, and every turn.
pub fn thin_path(path: impl IntoIterator<Item = Pixel>) -> Vec<Pixel> {
    let mut out: Vec<Pixel> = Vec::new();
    for p in path {
        if out.last() == Some(&p) {
            continue;
        }
        if let [.., a, b] = out[..] {
            if passes(a, b, p) {
                out.pop();
            }
        }
        out.push(p);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The pixels a path's segments pass through, walked one pixel at a
    /// time (an independent picture of the polyline: its segments as sets).
    fn covered(path: &[Pixel]) -> std::collections::BTreeSet<(i64, i64)> {
        let mut set = std::collections::BTreeSet::new();
        for w in path.windows(2) {
            let (a, b) = (w[0], w[1]);
            let n = (b.0 - a.0).abs().max((b.1 - a.1).abs()).max(1) as i64;
            for i in 0..=n {
                // Exact in rationals: points on the segment at steps of 1/n.
                let x = i64::from(a.0) * n + i * i64::from(b.0 - a.0);
                let y = i64::from(a.1) * n + i * i64::from(b.1 - a.1);
                set.insert((x * 1000 / n, y * 1000 / n));
            }
        }
        if path.len() == 1 {
            set.insert((i64::from(path[0].0) * 1000, i64::from(path[0].1) * 1000));
        }
        set
    }

    #[test]
    fn thinned_paths_as_a_table() {
        let cases: &[(&[Pixel], &[Pixel])] = &[
            (&[], &[]),
            (&[(1, 1)], &[(1, 1)]),
            (&[(1, 1), (1, 1), (1, 1)], &[(1, 1)]),
            // A horizontal run, then a turn.
            (
                &[(0, 0), (1, 0), (2, 0), (3, 0), (3, 1)],
                &[(0, 0), (3, 0), (3, 1)],
            ),
            // A diagonal with repeats.
            (&[(0, 0), (1, 1), (1, 1), (2, 2), (3, 3)], &[(0, 0), (3, 3)]),
            // Turning back on itself is a turn, kept.
            (&[(0, 0), (2, 0), (1, 0)], &[(0, 0), (2, 0), (1, 0)]),
            // A zigzag keeps every point.
            (
                &[(0, 0), (1, 1), (2, 0), (3, 1)],
                &[(0, 0), (1, 1), (2, 0), (3, 1)],
            ),
        ];
        for (path, want) in cases {
            assert_eq!(thin_path(path.iter().copied()), *want, "{path:?}");
        }
    }

    /// On sampled curves: the same segments, the same ends, every point
    /// kept from the path, and fewer points where samples share pixels.
    #[test]
    fn thinning_keeps_the_polyline() {
        for (k, f) in [
            |x: f64| 40.0 * (x / 30.0).sin(),
            |x: f64| 0.02 * x * x,
            |x: f64| if x < 100.0 { 0.0 } else { 0.3 * (x - 100.0) },
        ]
        .iter()
        .enumerate()
        {
            let path: Vec<Pixel> = (0..600)
                .map(|i| {
                    let x = i as f64 * 0.5;
                    (x.round() as i32, f(x).round() as i32)
                })
                .collect();
            let thin = thin_path(path.iter().copied());
            assert_eq!(thin.first(), path.first());
            assert_eq!(thin.last(), path.last());
            assert!(thin.iter().all(|p| path.contains(p)));
            assert_eq!(covered(&thin), covered(&path), "curve {k}");
            // The sine and the ramp move less than a pixel a sample over
            // most of their length (the parabola, steep, keeps most).
            if k != 1 {
                assert!(
                    10 * thin.len() < 6 * path.len(),
                    "curve {k}: {} of {}",
                    thin.len(),
                    path.len()
                );
            }
        }
    }
}
