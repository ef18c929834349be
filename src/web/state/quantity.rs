//! The numbers the user chooses with a slider: each one's URL key, range,
//! SI unit and unit shown (k in kN/m on the slider), step, and the
//! [`Number`] of the choices it sets; the only place units convert.

use super::choices::{Choice, Choices, Number};
use super::text;
use super::words;
use bslip::i18n::Args;
use bslip::model::maps::param::Param;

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
    /// Its name in the notices of the number box: the message of that id,
    /// or the URL key if none (see [`Quantity::label`]).
    pub label_id: Option<&'static str>,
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
    /// Which of the choices it is.
    pub number: Number,
}

impl Quantity {
    /// The choices' `number`, called `key` (in the URL, in notices and as
    /// its slider's id), in `unit` (also as shown), in `range`, with the
    /// slider's `step`.
    const fn new(
        number: Number,
        key: &'static str,
        unit: &'static str,
        range: (f64, f64),
        step: f64,
    ) -> Quantity {
        Quantity {
            key,
            label_id: None,
            input: key,
            range: Range {
                min: range.0,
                max: range.1,
            },
            unit,
            shown_unit: unit,
            per_shown: 1.0,
            step,
            number,
        }
    }

    /// Shown in `unit`, of which one is `per_shown` SI units.
    const fn shown_in(self, unit: &'static str, per_shown: f64) -> Quantity {
        Quantity {
            shown_unit: unit,
            per_shown,
            ..self
        }
    }

    /// Named by the message `label_id` in notices, with the slider `input`.
    const fn named(self, label_id: &'static str, input: &'static str) -> Quantity {
        Quantity {
            label_id: Some(label_id),
            input,
            ..self
        }
    }

    /// Its name in the notices of the number box, in the page's language
    /// (α0, k and Es by their URL keys).
    pub fn label(&self) -> String {
        self.label_id.map_or_else(|| self.key.to_string(), words::t)
    }

    /// Its value in `c` (SI).
    pub fn get(&self, c: &Choices) -> f64 {
        c.number(self.number)
    }

    /// The choice of its value `v` (SI).
    pub fn choice(&self, v: f64) -> Choice {
        Choice::number(self.number, v)
    }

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
        words::ta(
            "range",
            Args::new()
                .str("from", text::num(lo))
                .str("to", text::num(hi))
                .str("unit", unit),
        )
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
        let notice = words::ta(
            "notice-outside",
            Args::new()
                .str("name", name)
                .str("value", text::num(v))
                .str("allowed", self.allowed(units))
                .str("using", text::num(c)),
        );
        (c, Some(notice))
    }
}

/// α0 in degrees. (The inputs of index.html get their ranges and steps
/// from here.)
pub const ALPHA: Quantity = Quantity::new(Number::Alpha, "alpha", "deg", (45.0, 89.0), 0.05);

/// k: N/m in the state and the URL, kN/m on the slider.
pub const STIFFNESS: Quantity =
    Quantity::new(Number::Stiffness, "k", "N/m", (2e3, 6e4), 0.05).shown_in("kN/m", 1000.0);

/// Es in J.
pub const ENERGY: Quantity = Quantity::new(Number::Energy, "energy", "J", (500.0, 3000.0), 1.0);

/// The starting apex height in m (for l0 = 1 m): `y` in the URL.
pub const APEX_Y: Quantity = Quantity::new(Number::ApexY, "y", "m", (0.70, 1.00), 0.001)
    .named("quantity-apex-height", "apex-y");

/// Every number with a slider and a number box.
pub const QUANTITIES: [Quantity; 4] = [ALPHA, STIFFNESS, ENERGY, APEX_Y];

/// The quantity of the model's parameter `p`.
pub fn of_param(p: Param) -> &'static Quantity {
    match p {
        Param::Alpha0 => &ALPHA,
        Param::Stiffness => &STIFFNESS,
        Param::Energy => &ENERGY,
    }
}
