//! The model's typed values as messages: the message id and the typed
//! arguments for each outcome the model reports (stability, failed steps,
//! apex states that cannot start, the gait as it happens, phases, failure
//! kinds, the map's classes, presets). The page formats them in its
//! language; nothing here is English text (that is in `www/locales/en.ftl`).

use crate::model::maps::failure::{FailureKind, StepFailure};
use crate::model::maps::gait::Gait;
use crate::model::maps::monitor::GaitStatus;
use crate::model::maps::param::Param;
use crate::model::plant::apex::ApexError;
use crate::model::plant::events::Phase;
use crate::model::plant::hybrid::SimError;
use crate::model::plant::integrator::IntegratorError;
use crate::model::studies::continuation::{Change, ChangeKind, EndCause, Period};
use crate::model::studies::scan::CellClass;
use crate::model::studies::stability::StabilityWords;
use bslip_i18n::{Args, Msg, Number};

/// What the leading eigenvalue does to the size of a disturbance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StabilityKind {
    /// |λ| = 0: gone after one step.
    Vanishes,
    /// |λ| < 1: halves every `halving_steps` steps.
    Shrinks,
    /// |λ| > 1: grows by |λ| per step.
    Grows,
    /// |λ| = 1 (within the model's tolerance).
    Neutral,
}

impl StabilityKind {
    /// Every kind.
    pub const ALL: [StabilityKind; 4] = [
        StabilityKind::Vanishes,
        StabilityKind::Shrinks,
        StabilityKind::Grows,
        StabilityKind::Neutral,
    ];

    /// Its message id.
    pub fn id(self) -> &'static str {
        match self {
            StabilityKind::Vanishes => "stability-vanishes",
            StabilityKind::Shrinks => "stability-shrinks",
            StabilityKind::Grows => "stability-grows",
            StabilityKind::Neutral => "stability-neutral",
        }
    }

    /// The kind of `w`.
    pub fn of(w: &StabilityWords) -> StabilityKind {
        match (w.halving_steps, w.doubling_steps) {
            (Some(_), _) if w.factor == 0.0 => StabilityKind::Vanishes,
            (Some(_), _) => StabilityKind::Shrinks,
            (None, Some(_)) => StabilityKind::Grows,
            (None, None) => StabilityKind::Neutral,
        }
    }
}

/// How a disturbance moves besides its size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Motion {
    /// A complex pair: it turns this many degrees per step.
    Turns(f64),
    /// A negative real eigenvalue: it changes side every step.
    Flips,
    /// A positive real eigenvalue.
    None,
}

impl Motion {
    /// The value of `$motion`.
    pub fn key(self) -> &'static str {
        match self {
            Motion::Turns(_) => "turns",
            Motion::Flips => "flips",
            Motion::None => "none",
        }
    }

    /// The motion of `w`.
    pub fn of(w: &StabilityWords) -> Motion {
        match (w.turn_deg, w.flips) {
            (Some(t), _) => Motion::Turns(t),
            (None, true) => Motion::Flips,
            (None, false) => Motion::None,
        }
    }
}

/// The stability sentence of `w` (`model::studies::stability::describe`):
/// `$steps` the halving steps (one decimal), `$factor` |λ|max (two),
/// `$turn` the turn per step (whole degrees; 0 without a turn), `$motion`.
pub fn stability(w: &StabilityWords) -> Msg {
    let kind = StabilityKind::of(w);
    let motion = Motion::of(w);
    let turn = match motion {
        Motion::Turns(t) => t,
        _ => 0.0,
    };
    let args = Args::new()
        .str("motion", motion.key())
        .num("turn", Number::fixed(turn, 0))
        .num("steps", Number::fixed(w.halving_steps.unwrap_or(0.0), 1))
        .num("factor", Number::fixed(w.factor, 2));
    Msg::new(kind.id(), args)
}

/// The model's name of a phase (`$phase` of message `phase`).
pub fn phase(p: Phase) -> Msg {
    let key = match p {
        Phase::Flight => "flight",
        Phase::Single(_) => "single",
        Phase::Double => "double",
    };
    Msg::new("phase", Args::new().str("phase", key))
}

/// A gait's name (the gait select's options).
pub fn gait(g: Gait) -> Msg {
    Msg::plain(match g {
        Gait::Walking => "gait-walking",
        Gait::Running => "gait-running",
    })
}

/// A basin legend's words for a failure kind.
pub fn failure_kind(k: FailureKind) -> Msg {
    Msg::new("failure-kind", Args::new().str("kind", k.code()))
}

/// Why an apex state cannot start a step (the page's digits: heights in
/// mm, the leg to 0.1 mm, the energy to 0.1 J).
pub fn apex_error(e: &ApexError) -> Msg {
    match *e {
        ApexError::NotFinite => Msg::plain("apex-not-finite"),
        ApexError::BelowGround { y } => Msg::new(
            "apex-below-ground",
            Args::new().num("y", Number::fixed(y, 3)),
        ),
        ApexError::LegTooLong { length, l0 } => Msg::new(
            "apex-leg-too-long",
            Args::new()
                .num("length", Number::fixed(length, 4))
                .num("l0", Number::compact(l0)),
        ),
        ApexError::BelowTouchdown { y, y_td } => Msg::new(
            "apex-below-touchdown",
            Args::new()
                .num("y", Number::fixed(y, 3))
                .num("ytd", Number::fixed(y_td, 4)),
        ),
        ApexError::EnergyTooLow { energy, needed } => Msg::new(
            "apex-energy-too-low",
            Args::new()
                .num("energy", Number::compact(energy))
                .num("needed", Number::fixed(needed, 1)),
        ),
    }
}

/// Why the numerics stopped.
pub fn sim_error(e: &SimError) -> Msg {
    let at = |id, t: f64| Msg::new(id, Args::new().num("time", Number::compact(t)));
    match *e {
        SimError::Integrator(IntegratorError::NonFinite { t }) => at("failure-non-finite", t),
        SimError::Integrator(IntegratorError::StepTooSmall { t }) => {
            at("failure-step-too-small", t)
        }
        SimError::WorkLimit { t } => at("failure-work-limit", t),
        SimError::Ended => Msg::plain("failure-ended"),
    }
}

/// A failed step, with its time (s, four decimals).
pub fn step_failure(f: &StepFailure) -> Msg {
    let at = |id, t: f64| Msg::new(id, Args::new().num("time", Number::fixed(t, 4)));
    match *f {
        StepFailure::InvalidApex(ref e) => apex_error(e),
        StepFailure::TurnedBack { time } => at("failure-turned-back", time),
        StepFailure::TookOff { time } => at("failure-took-off", time),
        StepFailure::Fell { time, y } => Msg::new(
            "failure-fell",
            Args::new()
                .num("time", Number::fixed(time, 4))
                .num("y", Number::fixed(y, 4)),
        ),
        StepFailure::LeadingLegLifted { time } => at("failure-leading-leg-lifted", time),
        StepFailure::DoubleSupport { time } => at("failure-double-support", time),
        StepFailure::NoApex { limit } => Msg::new(
            "failure-no-apex",
            Args::new().num("limit", Number::fixed(limit, 2)),
        ),
        StepFailure::Numerical(ref e) => sim_error(e),
    }
}

/// The gait as it happens. A failure's `$reason` is its own message,
/// formatted first by `format` (the page's [`crate::i18n::Localizer::text`]).
pub fn gait_status(s: &GaitStatus, format: impl Fn(&Msg) -> String) -> Msg {
    match s {
        GaitStatus::Starting => Msg::plain("status-starting"),
        GaitStatus::Walking { steps } => Msg::new(
            "status-walking",
            Args::new().num("steps", Number::int(*steps as f64)),
        ),
        GaitStatus::Running { steps } => Msg::new(
            "status-running",
            Args::new().num("steps", Number::int(*steps as f64)),
        ),
        GaitStatus::Failed { failure, steps } => Msg::new(
            "status-failed",
            Args::new()
                .str("failure", failure.code())
                .num("steps", Number::int(*steps as f64))
                .str("reason", format(&step_failure(failure))),
        ),
    }
}

/// A class of the α0 × k map (`legend`: the legend's entry, where walking
/// with `shared_peaks` or more peaks is one entry, `plot::legend_label`).
pub fn cell_class(c: &CellClass, legend: bool, shared_peaks: usize) -> Msg {
    let yes = |b: bool| if b { "yes" } else { "no" };
    match *c {
        CellClass::None => Msg::plain("class-none"),
        CellClass::Walking { peaks, symmetric } if legend && peaks >= shared_peaks => Msg::new(
            "class-walking-or-more",
            Args::new()
                .num("peaks", Number::int(shared_peaks as f64))
                .str("symmetric", yes(symmetric)),
        ),
        CellClass::Walking { peaks, symmetric } => Msg::new(
            "class-walking",
            Args::new()
                .num("peaks", Number::int(peaks as f64))
                .str("symmetric", yes(symmetric)),
        ),
        CellClass::Running => Msg::plain("class-running"),
        CellClass::WalkingAndRunning { .. } => Msg::plain("class-walking-and-running"),
    }
}

/// The description of the preset called `name` (`model::studies::presets`).
pub fn preset_description(name: &str) -> Option<Msg> {
    let id = match name {
        "A" => "preset-description-a",
        "B" => "preset-description-b",
        "C" => "preset-description-c",
        "running" => "preset-description-running",
        _ => return None,
    };
    Some(Msg::plain(id))
}

/// A change along a branch (`studies::continuation`) as a message, from its
/// typed values, not from `continuation::sentence`'s English (which
/// English gives word for word: `tests/i18n.rs`). `$at` is `change-at`
/// (α0 in degrees and k in kN/m to two decimals, Es to one), `$side`
/// `change-side` (which side lies ahead), `$gait` `change-gait`, `$turn`
/// the Neimark–Sacker turn per step (whole degrees), `$stability` `loses`,
/// `gains` or `other`, `$stable` (a fold: stable before), `$which` (a
/// pitchfork's `change-pitchfork-which`), `$why` (an end's `change-end-*`).
/// `format` formats the inner messages (the page's language).
pub fn change(c: &Change, format: impl Fn(&Msg) -> String) -> Msg {
    let (param, value) = match c.param {
        Param::Alpha0 => ("alpha", Number::fixed(c.value, 2)),
        Param::Stiffness => ("k", Number::fixed(c.value / 1000.0, 2)),
        Param::Energy => ("energy", Number::fixed(c.value, 1)),
    };
    let at = format(&Msg::new(
        "change-at",
        Args::new().str("param", param).num("value", value),
    ));
    let side = if c.direction < 0.0 { "below" } else { "above" };
    let side = format(&Msg::new("change-side", Args::new().str("side", side)));
    let gait = match (c.gait, c.period) {
        (Gait::Walking, Period::One) => "walking",
        (Gait::Running, Period::One) => "running",
        (Gait::Walking, Period::Two) => "walking-two",
        (Gait::Running, Period::Two) => "running-two",
    };
    let gait = format(&Msg::new("change-gait", Args::new().str("gait", gait)));
    let stability = match (c.stable_before, c.stable_after) {
        (true, false) => "loses",
        (false, true) => "gains",
        _ => "other",
    };
    let args = Args::new()
        .str("at", at)
        .str("side", side)
        .str("gait", gait)
        .str("stability", stability);
    match c.kind {
        ChangeKind::NeimarkSacker { angle_deg } => {
            Msg::new("change-ns", args.num("turn", Number::fixed(angle_deg, 0)))
        }
        ChangeKind::PeriodDoubling => Msg::new("change-pd", args),
        ChangeKind::Fold => Msg::new(
            "change-fold",
            args.str("stable", if c.stable_before { "yes" } else { "no" }),
        ),
        ChangeKind::Pitchfork => {
            let which = Msg::new(
                "change-pitchfork-which",
                Args::new().str("symmetric", if c.symmetric { "yes" } else { "no" }),
            );
            Msg::new("change-pitchfork", args.str("which", format(&which)))
        }
        ChangeKind::BranchEnd { cause } => {
            let why = Msg::plain(end_id(&cause));
            Msg::new("change-end", args.str("why", format(&why)))
        }
    }
}

/// The message of what lies past the end of a branch.
fn end_id(cause: &EndCause) -> &'static str {
    match cause {
        EndCause::Step { failure } => match failure {
            StepFailure::TookOff { .. } => "change-end-took-off",
            StepFailure::LeadingLegLifted { .. } => "change-end-leading-leg",
            StepFailure::Fell { .. } => "change-end-fell",
            StepFailure::TurnedBack { .. } => "change-end-turned-back",
            StepFailure::DoubleSupport { .. } => "change-end-double-support",
            StepFailure::NoApex { .. } => "change-end-no-apex",
            StepFailure::InvalidApex(ApexError::LegTooLong { .. }) => "change-end-leg-too-long",
            StepFailure::InvalidApex(ApexError::BelowTouchdown { .. }) => {
                "change-end-below-touchdown"
            }
            StepFailure::InvalidApex(ApexError::EnergyTooLow { .. }) => "change-end-energy-too-low",
            StepFailure::InvalidApex(_) | StepFailure::Numerical(_) => "change-end-not-computable",
        },
        EndCause::NotSmooth => "change-end-not-smooth",
        EndCause::Params { .. } => "change-end-params",
    }
}
