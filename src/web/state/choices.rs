//! The user's choices, held once, in SI units (α0 in deg, k in N/m, Es in
//! J, heights in m), and the one way they change: [`Choices::apply`] of a
//! [`Choice`]. Sliders, number boxes, selects, presets, map clicks, the URL
//! and share links all make `Choice`s; [`super::app::App::choose`] applies
//! them and does what follows (new parameters, a restart).

use bslip::i18n::Lang;
use bslip::model::maps::gait::Gait;
use bslip::model::maps::param::Param;
use bslip::model::plant::params::ParamSpec;
use bslip::model::studies::presets::{self, Preset};
use std::str::FromStr;

/// Where a restart begins.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StartMode {
    /// The most stable fixed point, when there is one.
    FixedPoint,
    /// The chosen apex height.
    Apex,
}

impl StartMode {
    /// Both, in the order of the radio buttons.
    pub const ALL: [StartMode; 2] = [StartMode::FixedPoint, StartMode::Apex];

    /// The name used in the URL and the radio buttons.
    pub fn as_str(self) -> &'static str {
        match self {
            StartMode::FixedPoint => "fp",
            StartMode::Apex => "apex",
        }
    }
}

impl FromStr for StartMode {
    /// What is allowed, in words.
    type Err = &'static str;
    fn from_str(s: &str) -> Result<StartMode, &'static str> {
        StartMode::ALL
            .into_iter()
            .find(|m| m.as_str() == s)
            .ok_or("expected fp or apex")
    }
}

/// The page's panels, as named in `panels=` and `data-panel`.
pub const PANELS: [&str; 8] = [
    "controls",
    "readouts",
    "stage",
    "plots",
    "pattern",
    "map",
    "returnmap",
    "branches",
];

/// A set of the page's panels ([`PANELS`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Panels([bool; PANELS.len()]);

impl Panels {
    /// The panels named in `names` (unknown names are not panels).
    pub fn of(names: &[&str]) -> Panels {
        Panels(PANELS.map(|p| names.contains(&p)))
    }

    /// Whether `name` is one of them.
    pub fn contains(&self, name: &str) -> bool {
        PANELS.iter().zip(self.0).any(|(p, on)| on && *p == name)
    }

    /// Whether `name` is shown by the choices `c` (`panels=`, else the
    /// layout's own: every panel, or in the embed view the stage,
    /// controls, readouts and plots).
    pub fn shows(c: &Choices, name: &str) -> bool {
        match c.panels {
            Some(p) => p.contains(name),
            None => !c.embed || ["controls", "readouts", "stage", "plots"].contains(&name),
        }
    }

    /// The panels of `layout=present`: the stage and the plots.
    pub fn present() -> Panels {
        Panels::of(&["stage", "plots"])
    }

    /// Their names, in the page's order.
    pub fn names(&self) -> Vec<&'static str> {
        PANELS
            .iter()
            .zip(self.0)
            .filter_map(|(p, on)| on.then_some(*p))
            .collect()
    }

    /// None at all.
    pub fn is_empty(&self) -> bool {
        !self.0.contains(&true)
    }
}

/// What the branches panel plots against the varied parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BranchAxis {
    /// The fixed point's apex height y* (m).
    Height,
    /// The largest |λ| of its eigenvalues.
    MaxAbsEigenvalue,
}

impl BranchAxis {
    /// Both, in the order of the select.
    pub const ALL: [BranchAxis; 2] = [BranchAxis::Height, BranchAxis::MaxAbsEigenvalue];

    /// The name in the URL (`branch=`) and the select.
    pub fn as_str(self) -> &'static str {
        match self {
            BranchAxis::Height => "y",
            BranchAxis::MaxAbsEigenvalue => "lambda",
        }
    }
}

impl FromStr for BranchAxis {
    /// What is allowed, in words.
    type Err = &'static str;
    fn from_str(s: &str) -> Result<BranchAxis, &'static str> {
        BranchAxis::ALL
            .into_iter()
            .find(|a| a.as_str() == s)
            .ok_or("expected y or lambda")
    }
}

/// Everything the user chooses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Choices {
    /// α0 (deg).
    pub alpha_deg: f64,
    /// k (N/m).
    pub stiffness: f64,
    /// Es (J).
    pub energy: f64,
    /// The gait to show and start.
    pub gait: Gait,
    /// Where a restart begins.
    pub start: StartMode,
    /// Apex height of the apex start (m).
    pub apex_y: f64,
    /// The user wants the animation to play (Play pressed, a preset chosen,
    /// autoplay). A run that ends does not change it; the run plays only
    /// while [`super::app::App::is_playing`].
    pub play: bool,
    /// Playback speed (simulated seconds per second).
    pub speed: f64,
    /// Height of a push (m).
    pub push: f64,
    /// High-contrast projector theme.
    pub projector: bool,
    /// Compact view for an iframe.
    pub embed: bool,
    /// The presentation layout (`layout=present`): the stage and the
    /// ground reaction forces, large, nothing else.
    pub present: bool,
    /// Panels to show (`None`: the layout's own, all or the embed's).
    pub panels: Option<Panels>,
    /// A faint second walker on the fixed point's own orbit.
    pub ghost: bool,
    /// N, the most steps per cell of the return map's basin.
    pub basin_steps: u32,
    /// The return map's view of the apex section, [Δx from, Δx to, y
    /// from, y to] (m; running uses y only); `None`: the whole region
    /// where apex states exist.
    pub section: Option<[f64; 4]>,
    /// The parameter the branches panel varies: the slider last moved.
    pub vary: Param,
    /// What the branches panel plots.
    pub branch_axis: BranchAxis,
    /// The page's language.
    pub lang: Lang,
}

impl Default for Choices {
    /// Preset A from its fixed point, playing.
    fn default() -> Choices {
        let mut c = Choices {
            alpha_deg: 0.0,
            stiffness: 0.0,
            energy: 0.0,
            gait: Gait::Walking,
            start: StartMode::FixedPoint,
            apex_y: 0.97,
            play: true,
            speed: 1.0,
            push: 0.005,
            projector: false,
            embed: false,
            present: false,
            panels: None,
            ghost: false,
            basin_steps: 30,
            section: None,
            vary: Param::Stiffness,
            branch_axis: BranchAxis::Height,
            lang: Lang::En,
        };
        c.apply(Choice::Preset(presets::A));
        c
    }
}

/// The numbers among the choices that have a slider.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Number {
    /// α0 (deg).
    Alpha,
    /// k (N/m).
    Stiffness,
    /// Es (J).
    Energy,
    /// Apex height of the apex start (m).
    ApexY,
}

/// One change of the choices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Choice {
    /// α0 (deg).
    Alpha(f64),
    /// k (N/m).
    Stiffness(f64),
    /// Es (J).
    Energy(f64),
    /// Apex height of the apex start (m).
    ApexY(f64),
    /// The gait.
    Gait(Gait),
    /// The start mode.
    Start(StartMode),
    /// A preset: its parameters and gait, from the fixed point, playing.
    Preset(Preset),
    /// Play or pause.
    Play(bool),
    /// Playback speed.
    Speed(f64),
    /// Push height (m).
    Push(f64),
    /// Projector theme on or off.
    Projector(bool),
    /// The compact view for an iframe; it waits for Play (unless a later
    /// `Play` says otherwise).
    Embed(bool),
    /// The presentation layout on (it shows the stage and the plots only)
    /// or off.
    Present(bool),
    /// The panels to show.
    Panels(Panels),
    /// The ghost walker on or off (on: the run starts again with it).
    Ghost(bool),
    /// N of the return map's basin.
    BasinSteps(u32),
    /// The return map's view (`None`: the whole section).
    Section(Option<[f64; 4]>),
    /// The parameter the branches panel varies.
    Vary(Param),
    /// What the branches panel plots.
    BranchAxis(BranchAxis),
    /// The page's language (`lang=`, the language menu, a host's
    /// `bslip:set {lang}`): only the words change.
    Lang(Lang),
}

impl Choice {
    /// The choice of the value `v` of `n`.
    pub fn number(n: Number, v: f64) -> Choice {
        match n {
            Number::Alpha => Choice::Alpha(v),
            Number::Stiffness => Choice::Stiffness(v),
            Number::Energy => Choice::Energy(v),
            Number::ApexY => Choice::ApexY(v),
        }
    }
}

impl Choices {
    /// The value of `n`.
    pub fn number(&self, n: Number) -> f64 {
        match n {
            Number::Alpha => self.alpha_deg,
            Number::Stiffness => self.stiffness,
            Number::Energy => self.energy,
            Number::ApexY => self.apex_y,
        }
    }

    /// The parameters chosen (with the paper's body).
    pub fn spec(&self) -> ParamSpec {
        ParamSpec::new(self.alpha_deg, self.stiffness, self.energy)
    }

    /// Applies `c`.
    pub fn apply(&mut self, c: Choice) {
        match c {
            Choice::Alpha(v) => self.alpha_deg = v,
            Choice::Stiffness(v) => self.stiffness = v,
            Choice::Energy(v) => self.energy = v,
            Choice::ApexY(v) => self.apex_y = v,
            Choice::Gait(g) => self.gait = g,
            Choice::Start(m) => self.start = m,
            Choice::Preset(p) => {
                self.alpha_deg = p.alpha_deg;
                self.stiffness = p.stiffness;
                self.energy = p.energy;
                self.gait = p.gait;
                self.start = StartMode::FixedPoint;
                self.play = true;
            }
            Choice::Play(on) => self.play = on,
            Choice::Speed(v) => self.speed = v,
            Choice::Push(v) => self.push = v,
            Choice::Projector(on) => self.projector = on,
            Choice::Embed(on) => {
                self.embed = on;
                if on {
                    self.play = false;
                }
            }
            Choice::Present(on) => {
                self.present = on;
                if on {
                    self.panels = Some(Panels::present());
                }
            }
            Choice::Panels(p) => self.panels = Some(p),
            Choice::Ghost(on) => self.ghost = on,
            Choice::BasinSteps(n) => self.basin_steps = n,
            Choice::Section(v) => self.section = v,
            Choice::Vary(p) => self.vary = p,
            Choice::BranchAxis(a) => self.branch_axis = a,
            Choice::Lang(l) => self.lang = l,
        }
    }

    /// The choices after `changes`, in order.
    pub fn with(mut self, changes: impl IntoIterator<Item = Choice>) -> Choices {
        for c in changes {
            self.apply(c);
        }
        self
    }
}
