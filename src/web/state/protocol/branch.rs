//! The branches panel's messages as numbers ([`super::pack`]): the job,
//! and the branch with its typed changes, down to why a branch ends (the
//! step's failure and its numbers), so that the page says each change
//! from the same values as the CLI (`continuation::sentence`).

use super::pack::{Pack, Reader};
use bslip::model::maps::failure::StepFailure;
use bslip::model::maps::gait::Gait;
use bslip::model::maps::linalg::Complex;
use bslip::model::maps::param::Param;
use bslip::model::plant::apex::ApexError;
use bslip::model::plant::hybrid::SimError;
use bslip::model::plant::integrator::IntegratorError;
use bslip::model::plant::params::{ParamError, ParamName, ParamSpec};
use bslip::model::studies::continuation::{Change, ChangeKind, EndCause, Period};

/// What the branches panel asks: the branch of fixed points of `gait`
/// through `spec` as `vary` moves over `range`, from the fixed point at
/// `state` (or, without one, the most stable the search finds).
#[derive(Clone, Debug, PartialEq)]
pub struct BranchJob {
    /// The parameters (the start).
    pub spec: ParamSpec,
    /// The gait.
    pub gait: Gait,
    /// The parameter varied.
    pub vary: Param,
    /// Its range: the branch is followed both ways to these ends (or to
    /// where it ends).
    pub range: [f64; 2],
    /// The fixed point to start from ([Δx, y]; running [0, y]).
    pub state: Option<[f64; 2]>,
}

/// A branch as the page draws it: its points in order of the varied
/// parameter along the branch, and its changes, typed.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchData {
    /// The parameter varied.
    pub vary: Param,
    /// Each point: the parameter's value, Δx* (NaN for running), y*,
    /// |λ|max, 1 if stable else 0.
    pub points: Vec<[f64; 5]>,
    /// The changes located along it, in the order met.
    pub changes: Vec<Change>,
    /// Time the worker spent (ms).
    pub elapsed_ms: f64,
}

impl Pack for Param {
    fn pack(&self, out: &mut Vec<f64>) {
        let i = Param::ALL.iter().position(|p| p == self).unwrap_or(0);
        out.push(i as f64);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(Param::ALL[r.whole(2.0)?])
    }
}

impl Pack for Period {
    fn pack(&self, out: &mut Vec<f64>) {
        (*self == Period::Two).pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(if bool::unpack(r)? {
            Period::Two
        } else {
            Period::One
        })
    }
}

/// Every name a parameter error can carry, in a fixed order.
const NAMES: [ParamName; 9] = [
    ParamName::Alpha0,
    ParamName::Stiffness,
    ParamName::Energy,
    ParamName::Mass,
    ParamName::LegLength,
    ParamName::Gravity,
    ParamName::TimeScale,
    ParamName::KHat,
    ParamName::EnergyHat,
];

impl Pack for ParamError {
    fn pack(&self, out: &mut Vec<f64>) {
        let i = NAMES.iter().position(|n| *n == self.name).unwrap_or(0);
        out.extend_from_slice(&[i as f64, self.value]);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(ParamError {
            name: NAMES[r.whole(8.0)?],
            value: r.num()?,
        })
    }
}

impl Pack for ApexError {
    fn pack(&self, out: &mut Vec<f64>) {
        match *self {
            ApexError::NotFinite => out.push(0.0),
            ApexError::BelowGround { y } => out.extend_from_slice(&[1.0, y]),
            ApexError::LegTooLong { length, l0 } => out.extend_from_slice(&[2.0, length, l0]),
            ApexError::BelowTouchdown { y, y_td } => out.extend_from_slice(&[3.0, y, y_td]),
            ApexError::EnergyTooLow { energy, needed } => {
                out.extend_from_slice(&[4.0, energy, needed])
            }
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(match r.whole(4.0)? {
            0 => ApexError::NotFinite,
            1 => ApexError::BelowGround { y: r.num()? },
            2 => ApexError::LegTooLong {
                length: r.num()?,
                l0: r.num()?,
            },
            3 => ApexError::BelowTouchdown {
                y: r.num()?,
                y_td: r.num()?,
            },
            _ => ApexError::EnergyTooLow {
                energy: r.num()?,
                needed: r.num()?,
            },
        })
    }
}

impl Pack for SimError {
    fn pack(&self, out: &mut Vec<f64>) {
        match *self {
            SimError::Integrator(IntegratorError::NonFinite { t }) => {
                out.extend_from_slice(&[0.0, t])
            }
            SimError::Integrator(IntegratorError::StepTooSmall { t }) => {
                out.extend_from_slice(&[1.0, t])
            }
            SimError::WorkLimit { t } => out.extend_from_slice(&[2.0, t]),
            SimError::Ended => out.push(3.0),
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(match r.whole(3.0)? {
            0 => SimError::Integrator(IntegratorError::NonFinite { t: r.num()? }),
            1 => SimError::Integrator(IntegratorError::StepTooSmall { t: r.num()? }),
            2 => SimError::WorkLimit { t: r.num()? },
            _ => SimError::Ended,
        })
    }
}

impl Pack for StepFailure {
    fn pack(&self, out: &mut Vec<f64>) {
        match self {
            StepFailure::InvalidApex(e) => {
                out.push(0.0);
                e.pack(out);
            }
            StepFailure::TurnedBack { time } => out.extend_from_slice(&[1.0, *time]),
            StepFailure::TookOff { time } => out.extend_from_slice(&[2.0, *time]),
            StepFailure::Fell { time, y } => out.extend_from_slice(&[3.0, *time, *y]),
            StepFailure::LeadingLegLifted { time } => out.extend_from_slice(&[4.0, *time]),
            StepFailure::DoubleSupport { time } => out.extend_from_slice(&[5.0, *time]),
            StepFailure::NoApex { limit } => out.extend_from_slice(&[6.0, *limit]),
            StepFailure::Numerical(e) => {
                out.push(7.0);
                e.pack(out);
            }
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(match r.whole(7.0)? {
            0 => StepFailure::InvalidApex(Pack::unpack(r)?),
            1 => StepFailure::TurnedBack { time: r.num()? },
            2 => StepFailure::TookOff { time: r.num()? },
            3 => StepFailure::Fell {
                time: r.num()?,
                y: r.num()?,
            },
            4 => StepFailure::LeadingLegLifted { time: r.num()? },
            5 => StepFailure::DoubleSupport { time: r.num()? },
            6 => StepFailure::NoApex { limit: r.num()? },
            _ => StepFailure::Numerical(Pack::unpack(r)?),
        })
    }
}

impl Pack for EndCause {
    fn pack(&self, out: &mut Vec<f64>) {
        match self {
            EndCause::Step { failure } => {
                out.push(0.0);
                failure.pack(out);
            }
            EndCause::NotSmooth => out.push(1.0),
            EndCause::Params { error } => {
                out.push(2.0);
                error.pack(out);
            }
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(match r.whole(2.0)? {
            0 => EndCause::Step {
                failure: Pack::unpack(r)?,
            },
            1 => EndCause::NotSmooth,
            _ => EndCause::Params {
                error: Pack::unpack(r)?,
            },
        })
    }
}

impl Pack for ChangeKind {
    fn pack(&self, out: &mut Vec<f64>) {
        match self {
            ChangeKind::Fold => out.push(0.0),
            ChangeKind::PeriodDoubling => out.push(1.0),
            ChangeKind::NeimarkSacker { angle_deg } => out.extend_from_slice(&[2.0, *angle_deg]),
            ChangeKind::Pitchfork => out.push(3.0),
            ChangeKind::BranchEnd { cause } => {
                out.push(4.0);
                cause.pack(out);
            }
        }
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(match r.whole(4.0)? {
            0 => ChangeKind::Fold,
            1 => ChangeKind::PeriodDoubling,
            2 => ChangeKind::NeimarkSacker {
                angle_deg: r.num()?,
            },
            3 => ChangeKind::Pitchfork,
            _ => ChangeKind::BranchEnd {
                cause: Pack::unpack(r)?,
            },
        })
    }
}

impl Pack for Change {
    fn pack(&self, out: &mut Vec<f64>) {
        self.kind.pack(out);
        self.gait.pack(out);
        self.period.pack(out);
        self.param.pack(out);
        self.value.pack(out);
        self.params.pack(out);
        self.dx.pack(out);
        self.y.pack(out);
        self.eigenvalues.pack(out);
        self.eigenvector.map(|[a, b]| (a, b)).pack(out);
        self.max_abs_eigenvalue.pack(out);
        self.symmetric.pack(out);
        self.stable_before.pack(out);
        self.stable_after.pack(out);
        self.direction.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(Change {
            kind: Pack::unpack(r)?,
            gait: Pack::unpack(r)?,
            period: Pack::unpack(r)?,
            param: Pack::unpack(r)?,
            value: Pack::unpack(r)?,
            params: Pack::unpack(r)?,
            dx: Pack::unpack(r)?,
            y: Pack::unpack(r)?,
            eigenvalues: Pack::unpack(r)?,
            eigenvector: Option::<(Complex, Complex)>::unpack(r)?.map(|(a, b)| [a, b]),
            max_abs_eigenvalue: Pack::unpack(r)?,
            symmetric: Pack::unpack(r)?,
            stable_before: Pack::unpack(r)?,
            stable_after: Pack::unpack(r)?,
            direction: Pack::unpack(r)?,
        })
    }
}

impl Pack for BranchJob {
    fn pack(&self, out: &mut Vec<f64>) {
        self.spec.pack(out);
        self.gait.pack(out);
        self.vary.pack(out);
        self.range.pack(out);
        self.state.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(BranchJob {
            spec: Pack::unpack(r)?,
            gait: Pack::unpack(r)?,
            vary: Pack::unpack(r)?,
            range: Pack::unpack(r)?,
            state: Pack::unpack(r)?,
        })
    }
}

impl Pack for BranchData {
    fn pack(&self, out: &mut Vec<f64>) {
        self.vary.pack(out);
        self.points.pack(out);
        self.changes.pack(out);
        self.elapsed_ms.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some(BranchData {
            vary: Pack::unpack(r)?,
            points: Pack::unpack(r)?,
            changes: Pack::unpack(r)?,
            elapsed_ms: Pack::unpack(r)?,
        })
    }
}

impl Pack for (Complex, Complex) {
    fn pack(&self, out: &mut Vec<f64>) {
        self.0.pack(out);
        self.1.pack(out);
    }
    fn unpack(r: &mut Reader) -> Option<Self> {
        Some((Complex::unpack(r)?, Complex::unpack(r)?))
    }
}
