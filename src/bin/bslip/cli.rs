//! Argument parsing and the commands. Errors become one line on stderr and an
//! exit code here, at the boundary.

use crate::args::{integer, number, param, param_line, positive, usage_line, BodyArgs};
use bslip::model::maps::failure::StepFailure;
use bslip::model::maps::fixed_points::SearchConfig;
use bslip::model::maps::gait::Gait;
use bslip::model::maps::gait::GaitChoice;
use bslip::model::maps::step::{running_step, walking_step};
use bslip::model::plant::apex::{ApexError, WalkingApex};
use bslip::model::plant::hybrid::SolverConfig;
use bslip::model::plant::params::{Compact, ParamName, Params};
use bslip::model::studies::analysis::Analysis;
use bslip::model::studies::report::{
    analyse_fixed_point, best, best_index, fixed_point_reports, FixedPointReport, ParamsReport,
};
use clap::{Args, Parser, Subcommand, ValueEnum};
use serde_json::json;
use std::ffi::OsString;
use std::fmt::Write as _;
use std::io::Write as _;

/// The allowed apex heights of `step`, in words.
pub const Y_ALLOWED: &str = "y >= y_TD = l0 sin(alpha) m (walking: dx^2 + y^2 <= l0^2)";
/// The allowed Δx of `step`, in words.
pub const DX_ALLOWED: &str = "a finite number of metres with dx^2 + y^2 <= l0^2";

/// The bipedal spring–mass model of walking and running (Geyer, Seyfarth & Blickhan 2006).
#[derive(Parser, Debug)]
#[command(name = "bslip", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Every distinct fixed point of the apex return map, with stability and gait scalars.
    FixedPoints {
        #[command(flatten)]
        params: ParamArgs,
        /// Which gait's return map to search.
        #[arg(long, value_enum, default_value_t = GaitArg::Walking)]
        gait: GaitArg,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// One step from an apex state: the next apex and its events, or the failure.
    Step {
        #[command(flatten)]
        params: ParamArgs,
        /// Δx = x_COM − x_foot at the apex (m); walking only.
        #[arg(long, value_name = "M", allow_hyphen_values = true, value_parser = number(DX_ALLOWED))]
        dx: Option<f64>,
        /// Apex height y (m).
        #[arg(long, value_name = "M", allow_hyphen_values = true, value_parser = positive(Y_ALLOWED))]
        y: f64,
        /// Walking (apex in single support) or running (apex in flight).
        #[arg(long, value_enum, default_value_t = GaitArg::Walking)]
        gait: GaitArg,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// The stance-phase pattern (paper's figure 3) of the most stable fixed point.
    Pattern {
        #[command(flatten)]
        params: ParamArgs,
        /// Which gait's fixed points to consider.
        #[arg(long, value_enum, default_value_t = GaitArg::Walking)]
        gait: GaitArg,
        /// Number of samples over the stance.
        #[arg(long, default_value_t = 101, allow_hyphen_values = true, value_parser = integer("samples", 2, 100_000))]
        samples: u32,
        /// Print CSV instead of a table.
        #[arg(long)]
        csv: bool,
    },
    /// Scan α0 × k (× Es) for stable walking and running: one CSV/JSON row per cell.
    Scan(crate::scan_cmd::ScanArgs),
    /// Draw one of the paper's figures (3, 4a, 4b) as SVG.
    Figure(crate::figure::FigureArgs),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum GaitArg {
    Walking,
    Running,
}

impl From<GaitArg> for GaitChoice {
    fn from(g: GaitArg) -> Self {
        match g {
            GaitArg::Walking => GaitChoice::Walking,
            GaitArg::Running => GaitChoice::Running,
        }
    }
}

/// The model parameters; m, l0 and g default to the paper's values.
#[derive(Args, Debug, Clone, Copy)]
struct ParamArgs {
    /// Angle of attack α0 (degrees).
    #[arg(long, value_name = "DEG", allow_hyphen_values = true, value_parser = param(ParamName::Alpha0))]
    alpha: f64,
    /// Leg stiffness k (N/m).
    #[arg(long, value_name = "N_PER_M", allow_hyphen_values = true, value_parser = param(ParamName::Stiffness))]
    k: f64,
    /// System energy Es (J).
    #[arg(long, value_name = "J", allow_hyphen_values = true, value_parser = param(ParamName::Energy))]
    energy: f64,
    #[command(flatten)]
    body: BodyArgs,
}

impl ParamArgs {
    fn params(&self) -> Result<Params, Failure> {
        let spec = self.body.spec(self.alpha, self.k, self.energy);
        Params::new(spec).map_err(|e| Failure::Usage(param_line(&e, &spec)))
    }
}

/// Runs the CLI on `args` and returns the exit code.
pub fn run<I: IntoIterator<Item = OsString>>(args: I) -> i32 {
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            return match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    print!("{e}");
                    0
                }
                _ => {
                    eprintln!("error: {}", usage_line(&e));
                    2
                }
            };
        }
    };
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let result = execute(cli.command, &mut out).and_then(|()| out.flush().map_err(Failure::from));
    match result {
        Ok(()) => 0,
        Err(Failure::Usage(msg)) => {
            eprintln!("error: {msg}");
            2
        }
        Err(Failure::Nothing(msg)) => {
            eprintln!("{msg}");
            1
        }
    }
}

/// Why a command did not succeed.
pub enum Failure {
    /// Bad arguments: exit code 2.
    Usage(String),
    /// Nothing to show, or the output could not be written: exit code 1.
    Nothing(String),
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Self {
        Failure::Nothing(format!("error: cannot write the output: {e}"))
    }
}

fn execute(cmd: Command, out: &mut dyn std::io::Write) -> Result<(), Failure> {
    let cfg = SolverConfig::default();
    let opts = SearchConfig::default();
    let text = match cmd {
        Command::Scan(args) => return crate::scan_cmd::run(&args, out),
        Command::Figure(args) => crate::figure::run(&args).map_err(|e| match e {
            crate::figure::FigureError::Usage(m) => Failure::Usage(m),
            crate::figure::FigureError::Failed(m) => Failure::Nothing(m),
        })?,
        Command::FixedPoints { params, gait, json } => {
            let p = params.params()?;
            let reports = fixed_point_reports(&p, &cfg, &opts, gait.into());
            if json {
                let v = json!({ "params": ParamsReport::of(&p), "fixed_points": reports, "best": best_index(&reports) });
                format!(
                    "{}\n",
                    serde_json::to_string_pretty(&v).expect("serializable")
                )
            } else {
                fixed_points_table(&p, &reports)
            }
        }
        Command::Step {
            params,
            dx,
            y,
            gait,
            json,
        } => {
            let p = params.params()?;
            step(&p, &cfg, dx, y, gait, json)?
        }
        Command::Pattern {
            params,
            gait,
            samples,
            csv,
        } => {
            let p = params.params()?;
            let reports = fixed_point_reports(&p, &cfg, &opts, gait.into());
            let Some(best) = best(&reports) else {
                return Err(Failure::Nothing(format!(
                    "no stable {} fixed point at alpha = {} deg, k = {} N/m, energy = {} J",
                    match gait {
                        GaitArg::Walking => "walking",
                        GaitArg::Running => "running",
                    },
                    Compact(p.alpha0_deg()),
                    Compact(p.stiffness()),
                    Compact(p.energy())
                )));
            };
            let a = analyse_fixed_point(&p, &cfg, &best.fixed_point, samples as usize).ok_or_else(
                || Failure::Nothing("the fixed point's gait could not be analysed".into()),
            )?;
            if csv {
                pattern_csv(&a)
            } else {
                pattern_table(&p, best, &a)
            }
        }
    };
    out.write_all(text.as_bytes())?;
    Ok(())
}

/// The line of an apex that cannot start a step, naming `--dx`/`--y` and
/// what they must satisfy.
fn apex_line(e: &ApexError, dx: Option<f64>, y: f64) -> String {
    let at = match dx {
        Some(dx) => format!("--dx {} --y {}", Compact(dx), Compact(y)),
        None => format!("--y {}", Compact(y)),
    };
    match *e {
        ApexError::NotFinite => format!("invalid {at}: allowed values are finite numbers"),
        ApexError::BelowGround { y } => {
            format!("invalid --y {}: allowed range is y > 0 m", Compact(y))
        }
        ApexError::LegTooLong { length, l0 } => format!(
            "invalid {at}: the stance leg sqrt(dx^2 + y^2) = {} m exceeds l0 = {} m; allowed range is dx^2 + y^2 <= l0^2",
            Compact(length),
            Compact(l0)
        ),
        ApexError::BelowTouchdown { y, y_td } => format!(
            "invalid --y {}: allowed range is y >= y_TD = l0 sin(alpha) = {} m",
            Compact(y),
            Compact(y_td)
        ),
        ApexError::EnergyTooLow { energy, needed } => format!(
            "invalid {at}: the potential and spring energy there, {} J, leave nothing of --energy {} J for the speed; allowed range is m g y + k (l0 - sqrt(dx^2 + y^2))^2 / 2 < energy",
            Compact(needed),
            Compact(energy)
        ),
    }
}

fn step(
    p: &Params,
    cfg: &SolverConfig,
    dx: Option<f64>,
    y: f64,
    gait: GaitArg,
    json: bool,
) -> Result<String, Failure> {
    let event =
        |name: String, t: f64, x: f64, yy: f64| json!({"event": name, "time": t, "x": x, "y": yy});
    // An apex that cannot start a step is a usage error; a physical failure is a result.
    let invalid = |f: &StepFailure| match f {
        StepFailure::InvalidApex(e) => Some(Failure::Usage(apex_line(e, dx, y))),
        _ => None,
    };
    let (ok, body) = match gait {
        GaitArg::Walking => {
            let dx = dx.ok_or_else(|| {
                Failure::Usage(format!(
                    "missing --dx: a walking step needs it ({DX_ALLOWED})"
                ))
            })?;
            match walking_step(p, cfg, WalkingApex { dx, y }) {
                Ok(s) => (
                    true,
                    json!({
                        "next_apex": {"dx": s.apex.dx, "y": s.apex.y},
                        "events": [
                            event(s.touchdown.kind.name(), s.touchdown.time, s.touchdown.state.pos.x, s.touchdown.state.pos.y),
                            event(s.takeoff.kind.name(), s.takeoff.time, s.takeoff.state.pos.x, s.takeoff.state.pos.y),
                            event(s.apex_event.kind.name(), s.apex_event.time, s.apex_event.state.pos.x, s.apex_event.state.pos.y),
                        ],
                        "right_foot_x": s.step_length,
                        "step_time": s.duration(),
                        "double_support_time": s.double_support(),
                    }),
                ),
                Err(f) => match invalid(&f) {
                    Some(usage) => return Err(usage),
                    None => (false, json!({"failure": f.code(), "reason": f.to_string()})),
                },
            }
        }
        GaitArg::Running => {
            if dx.is_some() {
                return Err(Failure::Usage(
                    "invalid --dx: it applies to walking only (a running apex is in flight); allowed with --gait walking".into(),
                ));
            }
            match running_step(p, cfg, y) {
                Ok(s) => (
                    true,
                    json!({
                        "next_apex": {"y": s.y},
                        "events": [
                            event(s.touchdown.kind.name(), s.touchdown.time, s.touchdown.state.pos.x, s.touchdown.state.pos.y),
                            event(s.takeoff.kind.name(), s.takeoff.time, s.takeoff.state.pos.x, s.takeoff.state.pos.y),
                            event(s.apex_event.kind.name(), s.apex_event.time, s.apex_event.state.pos.x, s.apex_event.state.pos.y),
                        ],
                        "step_time": s.apex_event.time,
                    }),
                ),
                Err(f) => match invalid(&f) {
                    Some(usage) => return Err(usage),
                    None => (false, json!({"failure": f.code(), "reason": f.to_string()})),
                },
            }
        }
    };
    if json {
        let apex = match dx {
            Some(dx) => json!({"dx": dx, "y": y}),
            None => json!({"y": y}),
        };
        let v = json!({"params": ParamsReport::of(p), "apex": apex, "ok": ok, "step": body});
        return Ok(format!(
            "{}\n",
            serde_json::to_string_pretty(&v).expect("serializable")
        ));
    }
    let mut out = String::new();
    if ok {
        if let Some(events) = body["events"].as_array() {
            for e in events {
                let _ = writeln!(
                    out,
                    "{:<16} t = {:.6} s   x = {:+.6} m   y = {:.6} m",
                    e["event"].as_str().unwrap_or(""),
                    e["time"].as_f64().unwrap_or(f64::NAN),
                    e["x"].as_f64().unwrap_or(f64::NAN),
                    e["y"].as_f64().unwrap_or(f64::NAN)
                );
            }
        }
        let na = &body["next_apex"];
        match na.get("dx") {
            Some(dx) => {
                let _ = writeln!(
                    out,
                    "next apex: dx = {:+.9} m, y = {:.9} m",
                    dx.as_f64().unwrap_or(f64::NAN),
                    na["y"].as_f64().unwrap_or(f64::NAN)
                );
            }
            None => {
                let _ = writeln!(
                    out,
                    "next apex: y = {:.9} m",
                    na["y"].as_f64().unwrap_or(f64::NAN)
                );
            }
        }
    } else {
        let _ = writeln!(
            out,
            "step failed ({}): {}",
            body["failure"].as_str().unwrap_or(""),
            body["reason"].as_str().unwrap_or("")
        );
    }
    Ok(out)
}

/// Four decimals (`17.8389`), or four in exponent form outside 0.01–1e6.
fn four_digits(v: f64) -> String {
    if (1e-2..1e6).contains(&v.abs()) {
        format!("{v:.4}")
    } else {
        format!("{v:.4e}")
    }
}

fn fixed_points_table(p: &Params, reports: &[FixedPointReport]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "alpha = {} deg, k = {} N/m, energy = {} J  (k^ = {}, Es^ = {})",
        Compact(p.alpha0_deg()),
        Compact(p.stiffness()),
        Compact(p.energy()),
        four_digits(p.k_hat()),
        four_digits(p.energy_hat())
    );
    if reports.is_empty() {
        let _ = writeln!(out, "no fixed point found");
        return out;
    }
    for (i, r) in reports.iter().enumerate() {
        let fp = &r.fixed_point;
        let gait = match fp.gait {
            Gait::Walking => "walking",
            Gait::Running => "running",
        };
        let eig: Vec<String> = fp
            .eigenvalues
            .iter()
            .map(|l| {
                if l.im == 0.0 {
                    format!("{:.6}", l.re)
                } else {
                    format!("{:.6}{:+.6}i", l.re, l.im)
                }
            })
            .collect();
        let _ = writeln!(
            out,
            "#{} {gait} {}  dx = {}  y = {:.9} m  |lambda|max = {:.6}  eigenvalues: {}",
            i + 1,
            if fp.stable { "STABLE" } else { "unstable" },
            fp.dx
                .map(|d| format!("{d:+.9} m"))
                .unwrap_or_else(|| "-".into()),
            fp.y,
            fp.max_abs_eigenvalue,
            eig.join(", ")
        );
        if let Some(s) = &r.summary {
            let _ = writeln!(
                out,
                "   speed {:.4} m/s, step {:.4} m in {:.4} s, double support {:.4} s, duty {:.3}, {} GRF peak(s), {}, recovery {:.1} %",
                s.speed,
                s.step_length,
                s.step_time,
                s.double_support_time,
                s.duty_factor,
                s.peaks,
                if s.symmetric { "symmetric" } else { "asymmetric" },
                s.recovery_percent
            );
        }
    }
    out
}

const CSV_HEADER: &str =
    "percent_stance,time_s,fx_bw,fy_bw,dy_m,d_ek_x_J,d_ep_J,pendulum_dy_m,double_support";

fn pattern_csv(a: &Analysis) -> String {
    let pat = &a.pattern;
    let mut out = String::from(CSV_HEADER);
    out.push('\n');
    for i in 0..pat.percent.len() {
        let _ = writeln!(
            out,
            "{:.6},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{}",
            pat.percent[i],
            pat.time[i],
            pat.fx[i],
            pat.fy[i],
            pat.dy[i],
            pat.d_ek_x[i],
            pat.d_ep[i],
            pat.pendulum_dy[i],
            u8::from(pat.in_double_support(i))
        );
    }
    out
}

fn pattern_table(p: &Params, r: &FixedPointReport, a: &Analysis) -> String {
    let mut out = String::new();
    let s = &a.summary;
    let _ = writeln!(
        out,
        "stable {} fixed point at alpha = {} deg, k = {} N/m, energy = {} J: y* = {:.6} m{}",
        match r.fixed_point.gait {
            Gait::Walking => "walking",
            Gait::Running => "running",
        },
        Compact(p.alpha0_deg()),
        Compact(p.stiffness()),
        Compact(p.energy()),
        r.fixed_point.y,
        r.fixed_point
            .dx
            .map(|d| format!(", dx* = {d:+.6} m"))
            .unwrap_or_default()
    );
    let _ = writeln!(
        out,
        "stance {:.4} s, {} vertical GRF peak(s), {}, recovery {:.1} %, COM excursion {:.4} m",
        a.pattern.stance_time,
        s.peaks,
        if s.symmetric {
            "symmetric"
        } else {
            "asymmetric"
        },
        s.recovery_percent,
        s.vertical_excursion
    );
    let _ = writeln!(
        out,
        "{:>8} {:>8} {:>8} {:>9} {:>9} {:>9} {:>9}  DS",
        "%stance", "Fx[bw]", "Fy[bw]", "dy[m]", "dEkx[J]", "dEp[J]", "IPdy[m]"
    );
    let pat = &a.pattern;
    let stride = (pat.percent.len() / 20).max(1);
    for i in (0..pat.percent.len()).step_by(stride) {
        let _ = writeln!(
            out,
            "{:8.1} {:+8.3} {:8.3} {:+9.4} {:+9.2} {:+9.2} {:+9.4}  {}",
            pat.percent[i],
            pat.fx[i],
            pat.fy[i],
            pat.dy[i],
            pat.d_ek_x[i],
            pat.d_ep[i],
            pat.pendulum_dy[i],
            if pat.in_double_support(i) { "*" } else { "" }
        );
    }
    out
}
