//! `bslip step`: one step from an apex state (appendix b, d) — its events
//! and the next apex, or the failure. The model's typed result decides: an
//! apex that cannot start a step is a usage error (exit 2), a physical
//! failure a result; then it is written as text or JSON.

use crate::failure::Failure;
use crate::output::apex::{apex_line, ApexFlags, ApexOut};
use crate::output::numbers::{fixed, short, signed};
use crate::usage::allowed::{DX_ALLOWED, Y_ALLOWED};
use crate::usage::flags::ParamArgs;
use crate::usage::parse::{named, number, positive};
use bslip::model::maps::failure::StepFailure;
use bslip::model::maps::gait::Gait;
use bslip::model::maps::step::{running_step, walking_step};
use bslip::model::plant::apex::WalkingApex;
use bslip::model::plant::hybrid::{EventRecord, SimError, SolverConfig};
use bslip::model::plant::integrator::IntegratorError;
use bslip::model::plant::params::Params;
use bslip::model::studies::report::ParamsReport;
use clap::Args;
use serde::Serialize;
use std::fmt::Write as _;

/// Arguments of `bslip step`.
#[derive(Args, Debug, Clone, Copy)]
pub struct StepArgs {
    #[command(flatten)]
    params: ParamArgs,
    /// Δx = x_COM − x_foot at the apex (m); walking only.
    #[arg(long, value_name = "M", allow_hyphen_values = true, value_parser = number(DX_ALLOWED))]
    dx: Option<f64>,
    /// Apex height y (m).
    #[arg(long, value_name = "M", allow_hyphen_values = true, value_parser = positive(Y_ALLOWED))]
    y: f64,
    /// Walking (apex in single support) or running (apex in flight).
    #[arg(long, default_value_t = Gait::Walking, value_parser = named(Gait::BOTH, Gait::as_str))]
    gait: Gait,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

/// An event as printed: its name, time (s) and the COM position (m).
#[derive(Serialize)]
struct EventOut {
    event: String,
    time: f64,
    x: f64,
    y: f64,
}

impl From<&EventRecord> for EventOut {
    fn from(e: &EventRecord) -> EventOut {
        EventOut {
            event: e.kind.name(),
            time: e.time,
            x: e.state.pos.x,
            y: e.state.pos.y,
        }
    }
}

/// A completed step as printed (walking adds the foot and double support).
#[derive(Serialize)]
struct StepOut {
    next_apex: ApexOut,
    events: [EventOut; 3],
    #[serde(skip_serializing_if = "Option::is_none")]
    right_foot_x: Option<f64>,
    step_time: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    double_support_time: Option<f64>,
}

/// A failed step as printed.
#[derive(Serialize)]
struct FailureOut {
    failure: &'static str,
    reason: String,
}

/// The whole `--json` document.
#[derive(Serialize)]
struct StepJson<'a> {
    params: ParamsReport,
    apex: ApexOut,
    ok: bool,
    step: StepMember<'a>,
}

/// The `step` member: the step or its failure, each as it is.
#[derive(Serialize)]
#[serde(untagged)]
enum StepMember<'a> {
    Done(&'a StepOut),
    Failed(&'a FailureOut),
}

/// Runs `step`.
pub fn run(args: &StepArgs) -> Result<String, Failure> {
    let p = args.params.params()?;
    let start = ApexOut {
        dx: args.dx,
        y: args.y,
    };
    let outcome = take_step(&p, &SolverConfig::default(), args.gait, start)?;
    if args.json {
        let doc = StepJson {
            params: ParamsReport::of(&p),
            apex: start,
            ok: outcome.is_ok(),
            step: match &outcome {
                Ok(s) => StepMember::Done(s),
                Err(f) => StepMember::Failed(f),
            },
        };
        return Ok(format!(
            "{}\n",
            serde_json::to_string_pretty(&doc).expect("serializable")
        ));
    }
    Ok(match outcome {
        Ok(s) => step_text(&s),
        Err(f) => format!("step failed ({}): {}\n", f.failure, f.reason),
    })
}

/// The step of `gait` from `start`: the completed step or the physical
/// failure, or the usage error of a start that is no apex.
fn take_step(
    p: &Params,
    cfg: &SolverConfig,
    gait: Gait,
    start: ApexOut,
) -> Result<Result<StepOut, FailureOut>, Failure> {
    let result = match (gait, start.dx) {
        (Gait::Walking, None) => {
            return Err(Failure::Usage(format!(
                "missing --dx: a walking step needs it ({DX_ALLOWED})"
            )))
        }
        (Gait::Walking, Some(dx)) => walking_step(p, cfg, WalkingApex { dx, y: start.y }).map(|s| {
            StepOut {
                next_apex: ApexOut {
                    dx: Some(s.apex.dx),
                    y: s.apex.y,
                },
                events: [(&s.touchdown).into(), (&s.takeoff).into(), (&s.apex_event).into()],
                right_foot_x: Some(s.step_length),
                step_time: s.duration(),
                double_support_time: Some(s.double_support()),
            }
        }),
        (Gait::Running, Some(_)) => {
            return Err(Failure::Usage(
                "invalid --dx: it applies to walking only (a running apex is in flight); allowed with --gait walking".into(),
            ))
        }
        (Gait::Running, None) => running_step(p, cfg, start.y).map(|s| StepOut {
            next_apex: ApexOut { dx: None, y: s.y },
            events: [(&s.touchdown).into(), (&s.takeoff).into(), (&s.apex_event).into()],
            right_foot_x: None,
            step_time: s.apex_event.time,
            double_support_time: None,
        }),
    };
    match result {
        Ok(s) => Ok(Ok(s)),
        Err(StepFailure::InvalidApex(e)) => {
            Err(Failure::Usage(apex_line(&e, start, ApexFlags::PLAIN)))
        }
        Err(f) => Ok(Err(FailureOut {
            failure: f.code(),
            reason: reason(&f),
        })),
    }
}

/// Why a step failed, in words, with the CLI's short numbers.
fn reason(f: &StepFailure) -> String {
    let at = |t: f64| format!("at t = {} s", fixed(t, 4));
    match *f {
        StepFailure::InvalidApex(_) => "the start is not an apex".into(),
        StepFailure::TurnedBack { time } => format!("turned backward {}", at(time)),
        StepFailure::TookOff { time } => format!("took off in single support {}", at(time)),
        StepFailure::Fell { time, y } => {
            format!("fell {} (COM height {} m)", at(time), fixed(y, 4))
        }
        StepFailure::LeadingLegLifted { time } => {
            format!("the leading leg lifted first {}", at(time))
        }
        StepFailure::DoubleSupport { time } => {
            format!("second leg touched down in a running step {}", at(time))
        }
        StepFailure::NoApex { limit } => format!("no apex within {} s", fixed(limit, 2)),
        StepFailure::Numerical(e) => match e {
            SimError::Integrator(IntegratorError::NonFinite { t }) => {
                format!(
                    "integration failed: state became non-finite at t = {} s",
                    short(t)
                )
            }
            SimError::Integrator(IntegratorError::StepTooSmall { t }) => {
                format!(
                    "integration failed: step size underflow at t = {} s",
                    short(t)
                )
            }
            SimError::WorkLimit { t } => format!("work limit reached at t = {} s", short(t)),
            SimError::Ended => e.to_string(),
        },
    }
}

/// A completed step as text: its events, then the next apex.
fn step_text(s: &StepOut) -> String {
    let mut out = String::new();
    for e in &s.events {
        let _ = writeln!(
            out,
            "{:<16} t = {} s   x = {} m   y = {} m",
            e.event,
            fixed(e.time, 6),
            signed(e.x, 6),
            fixed(e.y, 6)
        );
    }
    let y = fixed(s.next_apex.y, 9);
    let _ = match s.next_apex.dx {
        Some(dx) => writeln!(out, "next apex: dx = {} m, y = {y} m", signed(dx, 9)),
        None => writeln!(out, "next apex: y = {y} m"),
    };
    out
}
