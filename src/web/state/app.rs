//! The page's state and what happens to it: choices, restarts, playback,
//! pushes, the worker's replies, notices. No DOM here; `controls`, `stage`,
//! `plots` and `readouts` read and draw it. The run's playback is
//! `playback.rs`'s.

use super::choices::{Choice, Choices, StartMode};
use super::protocol::{AnalyseResult, BranchData, BranchJob, Request, Response};
use super::quantity;
use super::run::Run;
pub use super::run::{sample_key, section_point};
use super::words;
use bslip::i18n::Args;
use bslip::model::maps::fixed_points::FixedPoint;
use bslip::model::maps::gait::Gait;
use bslip::model::maps::param::Param;
use bslip::model::plant::hybrid::{EventRecord, SolverConfig};
use bslip::model::plant::params::{ParamSpec, Params};
use bslip::model::plant::simulation::{Sample, Simulation};
use bslip::model::studies::scan::Guess;
use bslip::schedule::Latest;
use std::collections::VecDeque;

/// What became of a worker reply.
#[derive(Clone, Debug, PartialEq)]
pub enum Receipt {
    /// The analysis of the latest request: stored (and the run restarted if
    /// it waited for the fixed point).
    Accepted,
    /// The latest request's parameters were rejected (the message is a notice).
    Rejected(String),
    /// A reply to an older request: dropped.
    Stale,
    /// Not an analysis reply.
    Ignored,
}

/// What a change of the choices did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Effect {
    /// The parameters changed: the worker must be asked again.
    pub params: bool,
    /// The run started again.
    pub restarted: bool,
}

/// The most notices kept (older ones are counted, not shown).
pub const MAX_NOTICES: usize = 20;

/// The page's state.
pub struct App {
    /// The user's choices.
    pub choices: Choices,
    /// Valid parameters of the choices (None while they are invalid).
    pub params: Option<Params>,
    /// Solver settings.
    pub cfg: SolverConfig,
    /// The live run (None if no valid start exists).
    pub run: Option<Run>,
    /// Samples in the plot window.
    pub history: VecDeque<Sample>,
    /// COM path for the trail.
    pub trail: VecDeque<(f64, f64)>,
    /// The worker's latest analysis of exactly `choices.spec()`.
    pub analysis: Option<AnalyseResult>,
    /// The analysis requests: only the reply to the latest is accepted.
    pub requests: Latest<()>,
    /// The stable gaits of the last analysis accepted (of earlier
    /// parameters once they change): the next request's Newton starts, used
    /// only where the search finds no stable gait (`Request::Analyse`).
    pub starts: Guess,
    /// A push waiting for the next apex.
    pub push_pending: Option<f64>,
    /// Something changed that the readouts must show.
    pub dirty: bool,
    /// Status announcements for the live region.
    pub announce: Option<String>,
    /// Messages for the notice bar: every distinct problem since the user
    /// last dismissed them, oldest first (at most [`MAX_NOTICES`]).
    pub notices: Vec<String>,
    /// Notices dropped for the cap.
    pub notices_dropped: usize,
    /// Bumped whenever `notices` changes (the page redraws the bar then).
    pub notices_rev: u64,
    /// The apexes passed since the embedding host last took them
    /// (`embed::Host::after_frame`; at most [`MAX_APEX_LOG`]).
    pub apex_log: Vec<EventRecord>,
    /// The live run's apex states on the return map's section, in order:
    /// the start, every completed step's apex ([Δx, y]; running [0, y]),
    /// and after a push the pushed apex (at most
    /// [`super::config::SECTION_TRAIL`]).
    pub section: VecDeque<[f64; 2]>,
    /// The ghost: a second simulation on the stable fixed point's orbit,
    /// from the same start time as the run (when `choices.ghost`).
    pub ghost: Option<Simulation>,
    /// The worker's branch of exactly `branch_of`, for the branches panel.
    pub branch: Option<BranchData>,
    /// What the latest branch request is of.
    pub branch_of: Option<BranchOf>,
    /// The branch requests: only the reply to the latest is accepted.
    pub branch_requests: Latest<()>,
}

/// What a branch is of: the parameters but the one varied (set to 0),
/// the gait, the parameter varied. Moving the varied slider moves the
/// current point along the same branch: it asks for no new one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BranchOf {
    /// The parameters, the varied one set to 0.
    pub others: ParamSpec,
    /// The gait.
    pub gait: Gait,
    /// The parameter varied.
    pub vary: Param,
}

impl BranchOf {
    /// The branch the choices `c` show.
    pub fn of(c: &Choices) -> BranchOf {
        BranchOf {
            others: c.vary.set(c.spec(), 0.0),
            gait: c.gait,
            vary: c.vary,
        }
    }
}

/// The most apexes [`App::apex_log`] keeps.
pub const MAX_APEX_LOG: usize = 64;

impl App {
    /// A page with `choices`, not yet started.
    pub fn new(choices: Choices) -> App {
        App {
            choices,
            params: Params::new(choices.spec()).ok(),
            cfg: SolverConfig::default(),
            run: None,
            history: VecDeque::new(),
            trail: VecDeque::new(),
            analysis: None,
            starts: Guess::default(),
            requests: Latest::new(),
            push_pending: None,
            dirty: true,
            announce: None,
            notices: Vec::new(),
            notices_dropped: 0,
            notices_rev: 0,
            apex_log: Vec::new(),
            section: VecDeque::new(),
            ghost: None,
            branch: None,
            branch_of: None,
            branch_requests: Latest::new(),
        }
    }

    /// Adds a notice unless the same text is already shown.
    pub fn notice(&mut self, msg: impl Into<String>) {
        let msg = msg.into();
        if self.notices.contains(&msg) {
            return;
        }
        self.notices.push(msg);
        if self.notices.len() > MAX_NOTICES {
            self.notices.remove(0);
            self.notices_dropped += 1;
        }
        self.notices_rev += 1;
    }

    /// Forgets the notices (the user dismissed them).
    pub fn dismiss_notices(&mut self) {
        self.notices.clear();
        self.notices_dropped = 0;
        self.notices_rev += 1;
    }

    /// True while a fixed-point start waits for the worker's analysis of the
    /// current parameters: the run is a placeholder and does not move.
    pub fn pending_fixed_point(&self) -> bool {
        self.choices.start == StartMode::FixedPoint
            && self.params.is_some()
            && self.analysis.is_none()
    }

    /// True while a valid run plays: the user wants it to, it has started
    /// (not waiting for the fixed point) and it is not over.
    pub fn is_playing(&self) -> bool {
        self.choices.play
            && !self.pending_fixed_point()
            && self.run.as_ref().is_some_and(|r| !r.finished)
    }

    /// The request for the analysis of the current parameters, with a new
    /// id; from now on only its reply is accepted. None (and nothing awaited)
    /// while the parameters are invalid.
    pub fn analysis_request(&mut self) -> Option<Request> {
        let Some(p) = self.params else {
            self.requests.forget();
            return None;
        };
        let id = self.requests.issue();
        Some(Request::Analyse {
            id,
            spec: p.spec(),
            starts: self.starts.clone(),
        })
    }

    /// The request for the branch the choices show, with a new id, unless
    /// it was asked already (None then, and while the parameters are
    /// invalid). The branch is followed over the varied slider's range.
    pub fn branch_request(&mut self) -> Option<Request> {
        let of = BranchOf::of(&self.choices);
        if self.branch_of == Some(of) {
            return None;
        }
        self.branch = None;
        self.branch_of = Some(of);
        let Some(p) = self.params else {
            self.branch_requests.forget();
            return None;
        };
        let q = quantity::of_param(self.choices.vary);
        let id = self.branch_requests.issue();
        Some(Request::Branch {
            id,
            job: BranchJob {
                spec: p.spec(),
                gait: self.choices.gait,
                vary: self.choices.vary,
                range: [q.range.min, q.range.max],
                state: None,
            },
        })
    }

    /// Forgets what the branch is of: the next [`App::branch_request`]
    /// asks again (after the worker was replaced by the main thread).
    pub fn forget_branch(&mut self) {
        self.branch_of = None;
        self.branch_requests.forget();
    }

    /// Takes a worker reply: the analysis (or the branch) of the latest
    /// request is stored, anything older is dropped.
    pub fn receive(&mut self, r: Response) -> Receipt {
        if let Response::Branch { id, result } = r {
            if !self.branch_requests.settle(id) {
                return Receipt::Stale;
            }
            self.dirty = true;
            return match result {
                Ok(b) => {
                    self.branch = Some(*b);
                    Receipt::Accepted
                }
                Err(msg) => Receipt::Rejected(msg),
            };
        }
        let Response::Analysis { id, result } = r else {
            return Receipt::Ignored;
        };
        if !self.requests.settle(id) {
            return Receipt::Stale;
        }
        match result {
            Ok(res) => {
                self.accept(*res);
                Receipt::Accepted
            }
            Err(msg) => {
                self.notice(msg.clone());
                self.dirty = true;
                Receipt::Rejected(msg)
            }
        }
    }

    /// Applies `changes` in order, then what follows: new parameters drop
    /// the analysis (the caller asks the worker again); new parameters, gait,
    /// start or apex height restart the run (with a fixed-point start and
    /// new parameters, a placeholder until the worker's answer), and so does
    /// a preset, whatever played or failed before.
    pub fn choose(&mut self, changes: impl IntoIterator<Item = Choice>) -> Effect {
        let before = self.choices;
        let mut preset = None;
        let mut vary_chosen = false;
        for c in changes {
            match c {
                Choice::Preset(p) => preset = Some(p),
                Choice::Vary(_) => vary_chosen = true,
                _ => {}
            }
            self.choices.apply(c);
        }
        // The branches panel varies the slider last moved: the one
        // parameter of α0, k and Es that changed alone.
        let moved: Vec<Param> = Param::ALL
            .into_iter()
            .filter(|p| param_value(&self.choices, *p) != param_value(&before, *p))
            .collect();
        if let ([p], None, false) = (moved.as_slice(), preset, vary_chosen) {
            self.choices.vary = *p;
        }
        let now = self.choices;
        let params = now.spec() != before.spec();
        let restarted = params
            || preset.is_some()
            || now.gait != before.gait
            || now.start != before.start
            || now.apex_y != before.apex_y
            || (now.ghost && !before.ghost);
        if params {
            self.params = Params::new(now.spec()).ok();
            self.analysis = None;
            // Replies to earlier requests are for other parameters.
            self.requests.forget();
        }
        if restarted {
            self.restart();
        }
        if !now.ghost {
            self.ghost = None;
        }
        if let Some(p) = preset {
            self.announce = Some(words::ta(
                "announce-preset",
                Args::new().str("name", p.name),
            ));
        }
        self.dirty = true;
        Effect { params, restarted }
    }

    /// Play/pause: pauses a playing run; otherwise plays, from the start
    /// again if the run is over.
    pub fn toggle_play(&mut self) {
        if self.is_playing() {
            self.choices.apply(Choice::Play(false));
        } else {
            if self.run.as_ref().is_some_and(|r| r.finished) {
                self.restart();
            }
            self.choices.apply(Choice::Play(true));
            if self.run.is_none() && !self.pending_fixed_point() {
                self.announce = Some(words::t("announce-nothing-to-play"));
            }
        }
        self.dirty = true;
    }

    /// Stores the analysis of the current parameters; a fixed-point start
    /// that waited for it starts now.
    fn accept(&mut self, result: AnalyseResult) {
        // Each gait's start is its last stable fixed point: parameters
        // without one keep the one before, as the next parameters may have
        // it again where the search misses it.
        for gait in [Gait::Walking, Gait::Running] {
            if let Some(i) = result.stable_index(gait) {
                let fp = &result.fixed_points[i].fixed_point;
                match gait {
                    Gait::Walking => self.starts.walking = vec![[fp.dx.unwrap_or(0.0), fp.y]],
                    Gait::Running => self.starts.running = vec![fp.y],
                }
            }
        }
        self.analysis = Some(result);
        if self.choices.start == StartMode::FixedPoint {
            self.restart();
        }
        self.dirty = true;
    }

    /// The stable fixed point of the shown gait, if any.
    pub fn stable_fixed_point(&self) -> Option<&FixedPoint> {
        let a = self.analysis.as_ref()?;
        let i = a.stable_index(self.choices.gait)?;
        Some(&a.fixed_points[i].fixed_point)
    }
}

/// The value of parameter `p` among the choices (α0 deg, k N/m, Es J).
pub fn param_value(c: &Choices, p: Param) -> f64 {
    match p {
        Param::Alpha0 => c.alpha_deg,
        Param::Stiffness => c.stiffness,
        Param::Energy => c.energy,
    }
}
