//! Model parameters (paper §2) and their validation.
//!
//! A [`Params`] value is always valid: the only way to build one is
//! [`Params::new`], which checks every field and names the first bad one in a
//! [`ParamError`].

use crate::format::Compact;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Default body mass m (kg), paper §2.
pub const DEFAULT_MASS: f64 = 80.0;
/// Default leg rest length l0 (m), paper §2.
pub const DEFAULT_LEG_LENGTH: f64 = 1.0;
/// Default gravitational acceleration g (m/s²), paper §2.
pub const DEFAULT_GRAVITY: f64 = 9.81;

/// The raw, unvalidated parameter set as a user states it (angle in degrees).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParamSpec {
    /// Angle of attack α0 of the swing leg to the ground, in degrees.
    pub alpha0_deg: f64,
    /// Leg stiffness k in N/m.
    pub stiffness: f64,
    /// System energy Es in J (kinetic + gravitational + elastic; ground level y = 0).
    pub energy: f64,
    /// Body mass m in kg.
    pub mass: f64,
    /// Leg rest length l0 in m.
    pub leg_length: f64,
    /// Gravitational acceleration g in m/s².
    pub gravity: f64,
}

impl ParamSpec {
    /// A spec with the paper's m, l0 and g.
    pub fn new(alpha0_deg: f64, stiffness: f64, energy: f64) -> Self {
        Body::PAPER.spec(alpha0_deg, stiffness, energy)
    }
    /// The value of the input `name`; `None` for a derived quantity.
    pub fn get(&self, name: ParamName) -> Option<f64> {
        match name {
            ParamName::Alpha0 => Some(self.alpha0_deg),
            ParamName::Stiffness => Some(self.stiffness),
            ParamName::Energy => Some(self.energy),
            ParamName::Mass => Some(self.mass),
            ParamName::LegLength => Some(self.leg_length),
            ParamName::Gravity => Some(self.gravity),
            ParamName::TimeScale | ParamName::KHat | ParamName::EnergyHat => None,
        }
    }

    /// Its body: m, l0 and g.
    pub fn body(&self) -> Body {
        Body {
            mass: self.mass,
            leg_length: self.leg_length,
            gravity: self.gravity,
        }
    }
}

/// The body: the point mass, the legs' rest length and gravity — the
/// parameters the paper fixes (§2) while α0, k and Es vary.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Body {
    /// Body mass m in kg.
    pub mass: f64,
    /// Leg rest length l0 in m.
    pub leg_length: f64,
    /// Gravitational acceleration g in m/s².
    pub gravity: f64,
}

impl Body {
    /// The paper's body: m = 80 kg, l0 = 1 m, g = 9.81 m/s².
    pub const PAPER: Body = Body {
        mass: DEFAULT_MASS,
        leg_length: DEFAULT_LEG_LENGTH,
        gravity: DEFAULT_GRAVITY,
    };

    /// The spec of this body with α0 (deg), k (N/m) and Es (J).
    pub fn spec(&self, alpha0_deg: f64, stiffness: f64, energy: f64) -> ParamSpec {
        ParamSpec {
            alpha0_deg,
            stiffness,
            energy,
            mass: self.mass,
            leg_length: self.leg_length,
            gravity: self.gravity,
        }
    }
}

impl Default for Body {
    fn default() -> Body {
        Body::PAPER
    }
}

/// Smallest and largest body mass m (kg).
pub const MASS_RANGE: (f64, f64) = (1e-6, 1e6);
/// Smallest and largest leg rest length l0 (m).
pub const LEG_LENGTH_RANGE: (f64, f64) = (1e-6, 1e6);
/// Smallest and largest time scale sqrt(l0/g) (s).
pub const TIME_SCALE_RANGE: (f64, f64) = (1e-3, 1e6);
/// Smallest and largest dimensionless stiffness k̂ = k l0 / (m g).
pub const K_HAT_RANGE: (f64, f64) = (1e-6, 1e6);
/// Smallest and largest dimensionless energy Ês = Es / (m g l0).
pub const ENERGY_HAT_RANGE: (f64, f64) = (1e-6, 1e6);

/// Which parameter was rejected: one of the six inputs of a [`ParamSpec`],
/// or a quantity the model derives from several of them ([`ParamName::inputs`]).
///
/// Why the derived quantities are bounded: the model integrates in SI units,
/// so every number it computes is a dimensionless quantity of the gait
/// (bounded by powers of k̂ and Ês) times a product of small powers of the
/// unit scales m, l0 and sqrt(l0/g) (a speed is l0/sqrt(l0/g), an energy
/// m g l0, a stiffness over mass k̂ g/l0, a step's time limit a multiple of
/// sqrt(l0/g)). With m and l0 within 1e±6, sqrt(l0/g) within [1e-3, 1e6] s
/// and k̂, Ês within 1e±6, all of them stay within about 1e±100 of one, far from
/// f64 overflow (1.8e308) and the subnormals (2.2e-308): no step time limit,
/// step size or energy becomes infinite, zero or NaN. Outside, they do: at
/// g = 5e-309 m/s² sqrt(l0/g) is infinite and so was every step's time limit.
/// Lower bound of the time scale: the event times are located to an absolute
/// 1e-13 s, which at sqrt(l0/g) = 1e-6 s moves example A's (dimensionless)
/// eigenvalues by 6e-6. Measured at A's k̂, Ês with l0 from 1e-6 to 1e6 m:
/// at sqrt(l0/g) = 1e-3 s |λ|max agrees with l0 = 1 m, g = 9.81 m/s² to
/// 5e-8 and y*/l0 to 1e-11; from 1e-2 s to 1e6 s to 1e-9 and 1e-12.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ParamName {
    /// α0
    Alpha0,
    /// k
    Stiffness,
    /// Es
    Energy,
    /// m
    Mass,
    /// l0
    LegLength,
    /// g
    Gravity,
    /// The time scale sqrt(l0/g), derived from l0 and g.
    TimeScale,
    /// The dimensionless stiffness k̂ = k l0 / (m g) (paper §3).
    KHat,
    /// The dimensionless energy Ês = Es / (m g l0) (paper §3).
    EnergyHat,
}

impl ParamName {
    /// The six inputs of a [`ParamSpec`], in its order.
    pub const INPUTS: [ParamName; 6] = [
        ParamName::Alpha0,
        ParamName::Stiffness,
        ParamName::Energy,
        ParamName::Mass,
        ParamName::LegLength,
        ParamName::Gravity,
    ];

    /// The name: for an input as used by the CLI and the page, for a derived
    /// quantity as in the JSON reports (`k_hat`, `energy_hat`, `time_scale`).
    pub fn as_str(self) -> &'static str {
        match self {
            ParamName::Alpha0 => "alpha",
            ParamName::Stiffness => "k",
            ParamName::Energy => "energy",
            ParamName::Mass => "mass",
            ParamName::LegLength => "leg-length",
            ParamName::Gravity => "gravity",
            ParamName::TimeScale => "time_scale",
            ParamName::KHat => "k_hat",
            ParamName::EnergyHat => "energy_hat",
        }
    }

    /// The allowed range, in words with units.
    pub fn allowed(self) -> &'static str {
        match self {
            ParamName::Alpha0 => "0 < alpha < 90 deg",
            ParamName::Stiffness => "k > 0 N/m",
            ParamName::Energy => "energy > 0 J",
            ParamName::Mass => "1e-6 <= mass <= 1e6 kg",
            ParamName::LegLength => "1e-6 <= leg-length <= 1e6 m",
            ParamName::Gravity => "gravity > 0 m/s^2",
            ParamName::TimeScale => "1e-3 <= sqrt(l0/g) <= 1e6 s",
            ParamName::KHat => "1e-6 <= k l0/(m g) <= 1e6",
            ParamName::EnergyHat => "1e-6 <= Es/(m g l0) <= 1e6",
        }
    }

    /// The inputs this quantity is computed from (an input: itself).
    pub fn inputs(self) -> &'static [ParamName] {
        use ParamName::*;
        match self {
            Alpha0 => &[Alpha0],
            Stiffness => &[Stiffness],
            Energy => &[Energy],
            Mass => &[Mass],
            LegLength => &[LegLength],
            Gravity => &[Gravity],
            TimeScale => &[LegLength, Gravity],
            KHat => &[Stiffness, LegLength, Mass, Gravity],
            EnergyHat => &[Energy, Mass, Gravity, LegLength],
        }
    }

    /// Whether this is a derived quantity rather than an input.
    pub fn is_derived(self) -> bool {
        self.inputs() != [self]
    }

    /// The formula of a derived quantity in the inputs' symbols.
    pub fn formula(self) -> Option<&'static str> {
        match self {
            ParamName::TimeScale => Some("sqrt(l0/g)"),
            ParamName::KHat => Some("k l0/(m g)"),
            ParamName::EnergyHat => Some("Es/(m g l0)"),
            _ => None,
        }
    }
}

/// A parameter outside its allowed range (or not a finite number).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParamError {
    /// The rejected parameter (an input or a derived quantity).
    pub name: ParamName,
    /// The value given or derived.
    pub value: f64,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid {}", self.name.as_str())?;
        if let Some(formula) = self.name.formula() {
            let inputs: Vec<&str> = self.name.inputs().iter().map(|n| n.as_str()).collect();
            write!(f, " = {formula}")?;
            write!(f, " = {} (from {})", Compact(self.value), inputs.join(", "))?;
        } else {
            write!(f, " = {}", Compact(self.value))?;
        }
        write!(f, ": allowed range is {}", self.name.allowed())
    }
}

impl std::error::Error for ParamError {}

/// A validated parameter set. Angles are stored in radians.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Params {
    spec: ParamSpec,
    alpha0: f64,
    touchdown_height: f64,
    touchdown_offset: f64,
}

fn within((lo, hi): (f64, f64)) -> impl Fn(f64) -> bool {
    move |v| (lo..=hi).contains(&v)
}

impl Params {
    /// Validates `spec`: every value finite; k, Es, g > 0; 0° < α0 < 90°;
    /// m and l0 in [`MASS_RANGE`] and [`LEG_LENGTH_RANGE`]; then the derived
    /// sqrt(l0/g), k̂ and Ês in [`TIME_SCALE_RANGE`], [`K_HAT_RANGE`] and
    /// [`ENERGY_HAT_RANGE`] (see [`ParamName`] for why). The error names the
    /// first bad one, inputs before derived quantities.
    pub fn new(spec: ParamSpec) -> Result<Params, ParamError> {
        let (a, k, e, m, l0, g) = (
            spec.alpha0_deg,
            spec.stiffness,
            spec.energy,
            spec.mass,
            spec.leg_length,
            spec.gravity,
        );
        let inputs = [
            (ParamName::Alpha0, a, a > 0.0 && a < 90.0),
            (ParamName::Stiffness, k, k > 0.0),
            (ParamName::Energy, e, e > 0.0),
            (ParamName::Mass, m, within(MASS_RANGE)(m)),
            (ParamName::LegLength, l0, within(LEG_LENGTH_RANGE)(l0)),
            (ParamName::Gravity, g, g > 0.0),
        ];
        for (name, value, ok) in inputs {
            if !value.is_finite() || !ok {
                return Err(ParamError { name, value });
            }
        }
        // The same expressions as time_scale(), k_hat() and energy_hat().
        let derived = [
            (ParamName::TimeScale, (l0 / g).sqrt(), TIME_SCALE_RANGE),
            (ParamName::KHat, k * l0 / (m * g), K_HAT_RANGE),
            (ParamName::EnergyHat, e / (m * g * l0), ENERGY_HAT_RANGE),
        ];
        for (name, value, range) in derived {
            // NaN and ±inf fail the range test too.
            if !within(range)(value) {
                return Err(ParamError { name, value });
            }
        }
        let alpha0 = spec.alpha0_deg.to_radians();
        Ok(Params {
            spec,
            alpha0,
            touchdown_height: spec.leg_length * alpha0.sin(),
            touchdown_offset: spec.leg_length * alpha0.cos(),
        })
    }

    /// The paper's defaults (m = 80 kg, l0 = 1 m, g = 9.81 m/s²) with α0 in degrees, k in N/m, Es in J.
    pub fn paper(alpha0_deg: f64, stiffness: f64, energy: f64) -> Result<Params, ParamError> {
        Params::new(ParamSpec::new(alpha0_deg, stiffness, energy))
    }

    /// The spec this was built from.
    pub fn spec(&self) -> ParamSpec {
        self.spec
    }
    /// α0 in radians.
    pub fn alpha0(&self) -> f64 {
        self.alpha0
    }
    /// α0 in degrees.
    pub fn alpha0_deg(&self) -> f64 {
        self.spec.alpha0_deg
    }
    /// k in N/m.
    pub fn stiffness(&self) -> f64 {
        self.spec.stiffness
    }
    /// Es in J.
    pub fn energy(&self) -> f64 {
        self.spec.energy
    }
    /// m in kg.
    pub fn mass(&self) -> f64 {
        self.spec.mass
    }
    /// l0 in m.
    pub fn leg_length(&self) -> f64 {
        self.spec.leg_length
    }
    /// g in m/s².
    pub fn gravity(&self) -> f64 {
        self.spec.gravity
    }
    /// Body weight m g in N.
    pub fn body_weight(&self) -> f64 {
        self.spec.mass * self.spec.gravity
    }
    /// Touchdown height y_TD = l0 sin α0 (paper §2).
    pub fn touchdown_height(&self) -> f64 {
        self.touchdown_height
    }
    /// Horizontal distance l0 cos α0 from the COM to a landing foot.
    pub fn touchdown_offset(&self) -> f64 {
        self.touchdown_offset
    }
    /// Dimensionless stiffness k̂ = k l0 / (m g) (paper §3).
    pub fn k_hat(&self) -> f64 {
        self.spec.stiffness * self.spec.leg_length / self.body_weight()
    }
    /// Dimensionless energy Ês = Es / (m g l0) (paper §3).
    pub fn energy_hat(&self) -> f64 {
        self.spec.energy / (self.body_weight() * self.spec.leg_length)
    }
    /// Natural time scale sqrt(l0 / g) in s.
    pub fn time_scale(&self) -> f64 {
        (self.spec.leg_length / self.spec.gravity).sqrt()
    }
    /// The same parameters with another energy (still valid if `energy` is).
    pub fn with_energy(&self, energy: f64) -> Result<Params, ParamError> {
        Params::new(ParamSpec {
            energy,
            ..self.spec
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_each_bad_field_by_name() {
        let good = ParamSpec::new(69.0, 14_000.0, 816.0);
        type Breaker = fn(&mut ParamSpec);
        let cases: [(Breaker, ParamName); 28] = [
            (|s| s.alpha0_deg = 0.0, ParamName::Alpha0),
            (|s| s.alpha0_deg = 90.0, ParamName::Alpha0),
            (|s| s.alpha0_deg = f64::NAN, ParamName::Alpha0),
            (|s| s.stiffness = -1.0, ParamName::Stiffness),
            (|s| s.stiffness = f64::INFINITY, ParamName::Stiffness),
            (|s| s.energy = 0.0, ParamName::Energy),
            (|s| s.mass = 0.0, ParamName::Mass),
            (|s| s.mass = f64::NAN, ParamName::Mass),
            (|s| s.mass = 1e-308, ParamName::Mass),
            (|s| s.mass = 2e6, ParamName::Mass),
            (|s| s.leg_length = -0.5, ParamName::LegLength),
            (|s| s.leg_length = f64::NEG_INFINITY, ParamName::LegLength),
            (|s| s.leg_length = 1e10, ParamName::LegLength),
            (|s| s.leg_length = 1e-7, ParamName::LegLength),
            (|s| s.gravity = 0.0, ParamName::Gravity),
            (|s| s.gravity = f64::NAN, ParamName::Gravity),
            // sqrt(l0/g) infinite (l0/g overflows), too long, too short.
            (|s| s.gravity = 5e-309, ParamName::TimeScale),
            (|s| s.gravity = 1e-300, ParamName::TimeScale),
            (|s| s.gravity = 1e-13, ParamName::TimeScale),
            (|s| s.gravity = 1e7, ParamName::TimeScale),
            // k l0/(m g) and Es/(m g l0) out of range, also by overflow.
            (|s| s.stiffness = 1e-4, ParamName::KHat),
            (|s| s.stiffness = 1e10, ParamName::KHat),
            (|s| s.stiffness = f64::MAX, ParamName::KHat),
            (|s| s.energy = 1e-4, ParamName::EnergyHat),
            (|s| s.energy = 1e10, ParamName::EnergyHat),
            (
                |s| {
                    s.mass = 1e-6;
                    s.gravity = 1e-6;
                    s.stiffness = 1e-9;
                    s.energy = 1e300;
                },
                ParamName::EnergyHat,
            ),
            (
                |s| {
                    s.mass = 1e6;
                    s.gravity = 1e6;
                    s.leg_length = 1e6;
                    s.energy = 1e18;
                    s.stiffness = 1e-3;
                },
                ParamName::KHat,
            ),
            (
                |s| {
                    s.leg_length = 1e-6;
                    s.gravity = 1e-300;
                },
                ParamName::TimeScale,
            ),
        ];
        for (break_it, name) in cases {
            let mut spec = good;
            break_it(&mut spec);
            let err = Params::new(spec).unwrap_err();
            assert_eq!(err.name, name, "{spec:?}");
            let text = err.to_string();
            assert!(text.contains(name.as_str()), "{text}");
            assert!(text.contains(name.allowed()), "{text}");
            for input in name.inputs() {
                assert!(text.contains(input.as_str()), "{text}");
            }
            assert!(text.len() < 160, "{text}");
        }
        assert!(Params::new(good).is_ok());
    }

    #[test]
    fn the_range_ends_are_accepted_and_keep_every_scale_finite() {
        // The corners of the accepted box: extreme unit scales with extreme
        // dimensionless groups. Each must be valid and give finite,
        // positive, normal derived numbers.
        let (m_lo, m_hi) = MASS_RANGE;
        let (l_lo, l_hi) = LEG_LENGTH_RANGE;
        let (t_lo, t_hi) = TIME_SCALE_RANGE;
        let (kh_lo, kh_hi) = K_HAT_RANGE;
        let (eh_lo, eh_hi) = ENERGY_HAT_RANGE;
        for m in [m_lo, m_hi] {
            for l0 in [l_lo, l_hi] {
                // Slightly inside the time-scale range: g from T rounds.
                for t in [t_lo * 1.000_001, t_hi * 0.999_999] {
                    for kh in [kh_lo * 1.000_001, kh_hi * 0.999_999] {
                        for eh in [eh_lo * 1.000_001, eh_hi * 0.999_999] {
                            let g = l0 / (t * t);
                            let spec = ParamSpec {
                                alpha0_deg: 69.0,
                                stiffness: kh * m * g / l0,
                                energy: eh * m * g * l0,
                                mass: m,
                                leg_length: l0,
                                gravity: g,
                            };
                            let p = Params::new(spec).unwrap_or_else(|e| panic!("{spec:?}: {e}"));
                            let speed2 = 2.0 * p.energy() / p.mass();
                            let k_per_m = p.stiffness() / p.mass();
                            for v in [
                                p.time_scale(),
                                p.body_weight(),
                                speed2,
                                k_per_m,
                                p.stiffness() * p.leg_length().powi(2),
                            ] {
                                assert!(
                                    v.is_normal() && (1e-100..1e100).contains(&v),
                                    "{spec:?}: {v}"
                                );
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn compact_numbers_round_trip_and_stay_short() {
        for (v, text) in [
            (14_000.0, "14000"),
            (0.97, "0.97"),
            (-0.053760706, "-0.053760706"),
            (1e308, "1e308"),
            (1e-308, "1e-308"),
            (-1.5e-9, "-1.5e-9"),
            (f64::MAX, "1.7976931348623157e308"),
            (f64::INFINITY, "inf"),
        ] {
            assert_eq!(Compact(v).to_string(), text);
        }
        for v in [
            f64::MIN_POSITIVE,
            -1.234_567_890_123_456_7e-7,
            5e-324,
            0.1 + 0.2,
            1e22,
        ] {
            let t = Compact(v).to_string();
            assert!(t.len() <= 24, "{t}");
            assert_eq!(t.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{t}");
        }
    }

    #[test]
    fn dimensionless_groups() {
        let p = Params::paper(69.0, 14_000.0, 816.0).unwrap();
        assert!((p.k_hat() - 14_000.0 / (80.0 * 9.81)).abs() < 1e-12);
        assert!((p.energy_hat() - 816.0 / (80.0 * 9.81)).abs() < 1e-12);
        let y_td = p.touchdown_height();
        let off = p.touchdown_offset();
        assert!((y_td.hypot(off) - 1.0).abs() < 1e-15);
    }
}
