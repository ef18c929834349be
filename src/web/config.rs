//! The page's constants: slider ranges, presets, playback speeds.

/// A closed slider range with its step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Slider step.
    pub step: f64,
}

impl Range {
    /// `v` limited to the range.
    pub fn clamp(&self, v: f64) -> f64 {
        v.clamp(self.min, self.max)
    }
    /// True inside the range.
    pub fn contains(&self, v: f64) -> bool {
        v >= self.min && v <= self.max
    }
}

/// α0 in degrees (must match index.html).
pub const ALPHA: Range = Range {
    min: 45.0,
    max: 89.0,
    step: 0.05,
};
/// k in kN/m.
pub const K_KN: Range = Range {
    min: 2.0,
    max: 60.0,
    step: 0.05,
};
/// Es in J.
pub const ENERGY: Range = Range {
    min: 500.0,
    max: 3000.0,
    step: 1.0,
};
/// Starting apex height in m (for l0 = 1 m).
pub const APEX_Y: Range = Range {
    min: 0.70,
    max: 1.00,
    step: 0.001,
};
/// Playback speeds offered.
pub const SPEEDS: [f64; 5] = [0.1, 0.25, 0.5, 1.0, 2.0];

/// Which gait the page shows and starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GaitPref {
    /// Apex in single support.
    Walking,
    /// Apex in flight.
    Running,
}

impl GaitPref {
    /// The name used in the URL and the select.
    pub fn as_str(self) -> &'static str {
        match self {
            GaitPref::Walking => "walking",
            GaitPref::Running => "running",
        }
    }
    /// Parses the name.
    pub fn parse(s: &str) -> Option<GaitPref> {
        match s {
            "walking" => Some(GaitPref::Walking),
            "running" => Some(GaitPref::Running),
            _ => None,
        }
    }
}

/// Where a restart begins.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StartMode {
    /// The most stable fixed point, when there is one.
    FixedPoint,
    /// The chosen apex height.
    Apex,
}

impl StartMode {
    /// The name used in the URL and the radio buttons.
    pub fn as_str(self) -> &'static str {
        match self {
            StartMode::FixedPoint => "fp",
            StartMode::Apex => "apex",
        }
    }
    /// Parses the name.
    pub fn parse(s: &str) -> Option<StartMode> {
        match s {
            "fp" => Some(StartMode::FixedPoint),
            "apex" => Some(StartMode::Apex),
            _ => None,
        }
    }
}

/// A named parameter set: the walking examples A, B and C of figure 3 of
/// Geyer, Seyfarth & Blickhan (2006), and a point in the stable running
/// domain of their figure 4a (see docs/reproduction.md, "The running domain").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Preset {
    /// Name in the URL and on the button.
    pub name: &'static str,
    /// α0 (deg).
    pub alpha: f64,
    /// k (kN/m).
    pub k_kn: f64,
    /// Es (J).
    pub energy: f64,
    /// The gait to show.
    pub gait: GaitPref,
}

/// The presets.
pub const PRESETS: [Preset; 4] = [
    Preset {
        name: "A",
        alpha: 69.0,
        k_kn: 14.0,
        energy: 816.0,
        gait: GaitPref::Walking,
    },
    Preset {
        name: "B",
        alpha: 73.0,
        k_kn: 14.0,
        energy: 816.0,
        gait: GaitPref::Walking,
    },
    Preset {
        name: "C",
        alpha: 76.5,
        k_kn: 20.0,
        energy: 816.0,
        gait: GaitPref::Walking,
    },
    Preset {
        name: "running",
        alpha: 68.0,
        k_kn: 20.0,
        energy: 1785.0,
        gait: GaitPref::Running,
    },
];

/// The preset called `name` (case-insensitive).
pub fn preset(name: &str) -> Option<Preset> {
    PRESETS
        .iter()
        .copied()
        .find(|p| p.name.eq_ignore_ascii_case(name))
}

/// The page's panels, as named in `panels=`.
pub const PANELS: [&str; 6] = ["controls", "readouts", "stage", "plots", "pattern", "map"];

/// Seconds of simulated time the live plots show.
pub const PLOT_WINDOW: f64 = 3.0;
/// Interval (s of simulated time) between plotted samples.
pub const SAMPLE_DT: f64 = 1.0 / 200.0;
