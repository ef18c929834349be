//! The page's constants: the numbers the user chooses (their ranges, units
//! and inputs), playback speeds, panels, the map's slice.

use super::choices::{Choice, Choices};
use super::text;
use crate::model::studies::scan::Axis;
use crate::schedule::SliceAxes;

/// A closed range, in SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

/// The units a number is written in: SI (URL, share links) or as shown on
/// its slider and number box.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Units {
    /// SI: deg, N/m, J, m.
    Si,
    /// As shown: deg, kN/m, J, m.
    Shown,
}

/// A number the user chooses: its range, units, inputs and place in
/// [`Choices`]. The state holds it in SI units; only showing it or reading
/// it from an input converts (k: N/m in the state, kN/m on the slider).
#[derive(Clone, Copy, Debug)]
pub struct Quantity {
    /// Its key in the URL.
    pub key: &'static str,
    /// Its name in the notices of the number box.
    pub label: &'static str,
    /// The slider's id; the number box is `{input}-num`.
    pub input: &'static str,
    /// The range (SI).
    pub range: Range,
    /// The SI unit.
    pub unit: &'static str,
    /// The unit shown.
    pub shown_unit: &'static str,
    /// SI units per unit shown.
    pub per_shown: f64,
    /// The slider's step (shown units).
    pub step: f64,
    /// The value in the choices (SI).
    pub get: fn(&Choices) -> f64,
    /// The choice of the value `v` (SI).
    pub choice: fn(f64) -> Choice,
}

impl Quantity {
    /// `si` in the units shown.
    pub fn shown(&self, si: f64) -> f64 {
        si / self.per_shown
    }

    /// `shown` in SI units.
    pub fn si(&self, shown: f64) -> f64 {
        shown * self.per_shown
    }

    /// `si` as the inputs show it: in the units shown, to the slider's step.
    pub fn text(&self, si: f64) -> String {
        let digits = if self.step >= 1.0 {
            0
        } else {
            (-self.step.log10()).ceil() as usize
        };
        format!("{:.digits$}", self.shown(si))
    }

    fn in_units(&self, units: Units) -> (f64, f64, &'static str) {
        match units {
            Units::Si => (self.range.min, self.range.max, self.unit),
            Units::Shown => (
                self.shown(self.range.min),
                self.shown(self.range.max),
                self.shown_unit,
            ),
        }
    }

    /// The range as the notices say it ("2–60 kN/m").
    pub fn allowed(&self, units: Units) -> String {
        let (lo, hi, unit) = self.in_units(units);
        format!("{}–{} {unit}", text::num(lo), text::num(hi))
    }

    /// `v` (in `units`) limited to the range, with a notice naming `name`,
    /// the value (compact: never hundreds of digits) and the range when it
    /// was outside.
    pub fn limit(&self, name: &str, v: f64, units: Units) -> (f64, Option<String>) {
        let (lo, hi, _) = self.in_units(units);
        if v >= lo && v <= hi {
            return (v, None);
        }
        let c = v.clamp(lo, hi);
        let notice = format!(
            "{name} = {} is outside {}: using {}",
            text::num(v),
            self.allowed(units),
            text::num(c)
        );
        (c, Some(notice))
    }
}

/// α0 in degrees (must match index.html).
pub const ALPHA: Quantity = Quantity {
    key: "alpha",
    label: "alpha",
    input: "alpha",
    range: Range {
        min: 45.0,
        max: 89.0,
    },
    unit: "deg",
    shown_unit: "deg",
    per_shown: 1.0,
    step: 0.05,
    get: |c| c.alpha_deg,
    choice: Choice::Alpha,
};

/// k: N/m in the state and the URL, kN/m on the slider.
pub const STIFFNESS: Quantity = Quantity {
    key: "k",
    label: "k",
    input: "k",
    range: Range {
        min: 2_000.0,
        max: 60_000.0,
    },
    unit: "N/m",
    shown_unit: "kN/m",
    per_shown: 1000.0,
    step: 0.05,
    get: |c| c.stiffness,
    choice: Choice::Stiffness,
};

/// Es in J.
pub const ENERGY: Quantity = Quantity {
    key: "energy",
    label: "energy",
    input: "energy",
    range: Range {
        min: 500.0,
        max: 3000.0,
    },
    unit: "J",
    shown_unit: "J",
    per_shown: 1.0,
    step: 1.0,
    get: |c| c.energy,
    choice: Choice::Energy,
};

/// The starting apex height in m (for l0 = 1 m).
pub const APEX_Y: Quantity = Quantity {
    key: "y",
    label: "apex height",
    input: "apex-y",
    range: Range {
        min: 0.70,
        max: 1.00,
    },
    unit: "m",
    shown_unit: "m",
    per_shown: 1.0,
    step: 0.001,
    get: |c| c.apex_y,
    choice: Choice::ApexY,
};

/// Every number with a slider and a number box.
pub const QUANTITIES: [Quantity; 4] = [ALPHA, STIFFNESS, ENERGY, APEX_Y];

/// Playback speeds offered.
pub const SPEEDS: [f64; 5] = [0.1, 0.25, 0.5, 1.0, 2.0];

/// The page's panels, as named in `panels=` and `data-panel`.
pub const PANELS: [&str; 6] = ["controls", "readouts", "stage", "plots", "pattern", "map"];

/// Seconds of simulated time the live plots show.
pub const PLOT_WINDOW: f64 = 3.0;
/// Interval (s of simulated time) between plotted samples.
pub const SAMPLE_DT: f64 = 1.0 / 200.0;
/// COM positions the trail keeps.
pub const TRAIL_POINTS: usize = 2400;

/// The map's slice: α0 60–80° by 0.25°, k 5–30 kN/m by 0.25 kN/m (81 × 101
/// cells); first coarse, by 2° and 2.5 kN/m (11 × 11).
pub const MAP_SLICE: SliceAxes = SliceAxes {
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
    coarse_k_step: 2_500.0,
};

/// Number of the map's workers.
pub const MAP_WORKERS: usize = 2;
