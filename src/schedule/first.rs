//! [`first`]: which of the two fills that share the pool's workers, the
//! α0 × k map ([`super::CurveFill`]) and the return map's basin
//! ([`super::BasinFill`]), goes first while both have work: the one whose
//! panel is nearer the screen, so that the panel the class is looking at,
//! or scrolls to next, fills first. The other holds back its new hand-outs
//! (those in flight finish) until the first is complete.
//!
//! A tie (both panels in view, or equally far) goes to the basin: the
//! shorter job (at 816 J about a third of the map's work), so the map waits
//! for less time than the basin would wait for it.

/// The fill that goes first.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum First {
    /// The return map's basin.
    #[default]
    Basin,
    /// The α0 × k map.
    Map,
}

/// How far (CSS px) a box from `top` to `bottom` (viewport coordinates)
/// lies outside a viewport `height` tall: 0 when any of it shows; infinite
/// for a box without a position (not laid out).
pub fn gap(top: f64, bottom: f64, height: f64) -> f64 {
    if !(top.is_finite() && bottom.is_finite() && height.is_finite()) {
        return f64::INFINITY;
    }
    (top - height).max(-bottom).max(0.0)
}

/// The fill that goes first, from its panels' [`gap`]s (a NaN gap counts
/// as infinitely far).
pub fn first(map_gap: f64, basin_gap: f64) -> First {
    let far = |g: f64| if g.is_nan() { f64::INFINITY } else { g };
    if far(map_gap) < far(basin_gap) {
        First::Map
    } else {
        First::Basin
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_box_shows_when_any_of_it_is_inside_the_viewport() {
        // (top, bottom, viewport height, gap)
        let table = [
            (0.0, 100.0, 700.0, 0.0),
            (690.0, 900.0, 700.0, 0.0),
            (700.0, 900.0, 700.0, 0.0),
            (994.0, 1426.0, 1000.0, 0.0),
            (1440.0, 1966.0, 1000.0, 440.0),
            (-500.0, -20.0, 700.0, 20.0),
            (-500.0, 0.0, 700.0, 0.0),
            (-2000.0, 3000.0, 700.0, 0.0),
            (f64::NAN, 10.0, 700.0, f64::INFINITY),
            (0.0, f64::INFINITY, 700.0, f64::INFINITY),
        ];
        for (top, bottom, h, want) in table {
            assert_eq!(gap(top, bottom, h), want, "box {top}..{bottom} in {h}");
        }
    }

    #[test]
    fn the_nearer_panel_goes_first_and_a_tie_goes_to_the_basin() {
        let inf = f64::INFINITY;
        // (map gap, basin gap, first)
        let table = [
            (0.0, 440.0, First::Map),
            (440.0, 0.0, First::Basin),
            (0.0, 0.0, First::Basin),
            (300.0, 300.0, First::Basin),
            (10.0, 900.0, First::Map),
            (inf, 0.0, First::Basin),
            (0.0, inf, First::Map),
            (inf, inf, First::Basin),
            (f64::NAN, 5.0, First::Basin),
            (5.0, f64::NAN, First::Map),
        ];
        for (m, b, want) in table {
            assert_eq!(first(m, b), want, "map {m}, basin {b}");
        }
    }
}
