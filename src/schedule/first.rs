//! [`first`]: which of the two fills that share the pool's workers, the
//! α0 × k map ([`super::CurveFill`]) and the return map's basin
//! ([`super::BasinFill`]), goes first while both have work: the map when
//! its panel is in view ([`in_view`]) and the return map's is not, so that
//! the panel the class is looking at fills first; otherwise the basin, the
//! shorter job (at 816 J about a third of the map's work), so the map
//! waits for less time than the basin would wait for it. The other holds
//! back its new hand-outs (those in flight finish) until the first is
//! complete.

/// The fill that goes first.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum First {
    /// The return map's basin.
    #[default]
    Basin,
    /// The α0 × k map.
    Map,
}

/// The share of a box that must show for it to count as in view.
pub const IN_VIEW: f64 = 1.0 / 3.0;

/// Whether a box from `top` to `bottom` (viewport coordinates, CSS px) is
/// in view in a viewport `height` tall: at least [`IN_VIEW`] of it shows,
/// or it fills the viewport. A box without a position (not laid out, not
/// finite) is not.
pub fn in_view(top: f64, bottom: f64, height: f64) -> bool {
    if !(top.is_finite() && bottom.is_finite() && height.is_finite()) || bottom <= top {
        return false;
    }
    let shown = (bottom.min(height) - top.max(0.0)).max(0.0);
    shown >= IN_VIEW * (bottom - top) || shown >= height
}

/// The fill that goes first, from whether each panel is [`in_view`].
pub fn first(map_in_view: bool, basin_in_view: bool) -> First {
    if map_in_view && !basin_in_view {
        First::Map
    } else {
        First::Basin
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_box_is_in_view_when_a_third_of_it_shows_or_it_fills_the_viewport() {
        let inf = f64::INFINITY;
        // (top, bottom, viewport height, in view)
        let table = [
            (0.0, 300.0, 700.0, true),
            (500.0, 800.0, 700.0, true),
            (600.0, 900.0, 700.0, true),
            (601.0, 901.0, 700.0, false),
            // The map's panel at load at 1400 × 1000: its top 6 px show.
            (994.0, 1426.0, 1000.0, false),
            (1440.0, 1966.0, 1000.0, false),
            (-200.0, 100.0, 700.0, true),
            (-201.0, 99.0, 700.0, false),
            (-500.0, -20.0, 700.0, false),
            (-2000.0, 3000.0, 700.0, true),
            (f64::NAN, 10.0, 700.0, false),
            (0.0, inf, 700.0, false),
            (10.0, 10.0, 700.0, false),
        ];
        for (top, bottom, h, want) in table {
            assert_eq!(in_view(top, bottom, h), want, "box {top}..{bottom} in {h}");
        }
    }

    #[test]
    fn the_map_goes_first_only_in_view_with_the_return_map_out_of_it() {
        let table = [
            (true, false, First::Map),
            (false, true, First::Basin),
            (true, true, First::Basin),
            (false, false, First::Basin),
        ];
        for (m, b, want) in table {
            assert_eq!(first(m, b), want, "map in view {m}, basin in view {b}");
        }
    }
}
