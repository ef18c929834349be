//! [`Action`]: everything a user, a link or a host page can ask of the
//! page, and the one way it happens, [`App::dispatch`].
//!
//! Sliders, number boxes, selects, buttons and keys (`crate::shell`), the
//! URL ([`super::url::actions`]), clicks on the panels, and the host's
//! messages with the lesson scenes that drive the page through them
//! (`crate::embed`) all become actions; so Reset and Push, say, are written
//! once, here. What the page must do afterwards (ask the worker, recentre
//! the camera, show the choices in the inputs) comes back as [`Effects`].

use super::app::App;
use super::choices::{Choice, Number};
use super::quantity::{self, Units};
use super::text;
use super::words;
use bslip::i18n::Args;

/// One thing asked of the page.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// A change of the choices (a slider, a select, a preset, a click on
    /// the domain map, the URL, a host's `bslip:set`).
    Choose(Choice),
    /// Text typed into a number's box, in the units shown: taken if it
    /// is a number (clamped to the range with a notice), else refused
    /// with a notice and the box shows the value kept.
    Enter {
        /// Which number.
        number: Number,
        /// What was typed.
        text: String,
    },
    /// Play (from the start again if the run is over) or pause.
    TogglePlay,
    /// Play, unless playing.
    Play,
    /// Pause.
    Pause,
    /// Pause and advance to the next event, or to the next apex.
    Step {
        /// To the next apex rather than the next event.
        until_apex: bool,
    },
    /// Start the run again from where the choices say.
    Reset,
    /// Raise (or lower) the next apex at constant Es: by `None` the chosen
    /// push height, by `Some` this one (m, a host's).
    Push(Option<f64>),
    /// Restart the run from the apex state [Δx, y] (running: [0, y]) and
    /// play (a click on the return-map panel).
    StartAt([f64; 2]),
    /// A problem found while reading an input (a link, a host's message),
    /// for the notice bar.
    Notice(String),
    /// Forget the notices (Dismiss).
    DismissNotices,
}

/// What the page must do after actions.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Effects {
    /// The parameters changed: ask the worker again.
    pub params: bool,
    /// The run started again: the camera follows it afresh.
    pub restarted: bool,
    /// Playback began, or the run restarted: the frame clock starts
    /// afresh (no jump for the time paused).
    pub clock: bool,
    /// The layout or the panels changed: the view is applied again.
    pub view: bool,
}

impl Effects {
    fn and(self, o: Effects) -> Effects {
        Effects {
            params: self.params || o.params,
            restarted: self.restarted || o.restarted,
            clock: self.clock || o.clock,
            view: self.view || o.view,
        }
    }
}

/// The announcement of a push of `dy` m at the next apex.
pub fn push_announcement(dy: f64) -> String {
    words::ta(
        "announce-push-next",
        Args::new().str("mm", text::signed_num(dy * 1000.0)),
    )
}

impl App {
    /// Carries out `actions` in order; consecutive choices are applied
    /// together ([`App::choose`]: one restart for a preset and the values
    /// that override it). What the page must do next.
    pub fn dispatch(&mut self, actions: impl IntoIterator<Item = Action>) -> Effects {
        let mut fx = Effects::default();
        let mut batch: Vec<Choice> = Vec::new();
        for a in actions {
            match a {
                Action::Choose(c) => batch.push(c),
                other => {
                    fx = fx.and(self.choose_batch(std::mem::take(&mut batch)));
                    fx = fx.and(self.act(other));
                }
            }
        }
        fx.and(self.choose_batch(batch))
    }

    fn choose_batch(&mut self, batch: Vec<Choice>) -> Effects {
        if batch.is_empty() {
            return Effects::default();
        }
        let view = batch
            .iter()
            .any(|c| matches!(c, Choice::Panels(_) | Choice::Present(_) | Choice::Embed(_)));
        let playing = self.is_playing();
        let e = self.choose(batch);
        Effects {
            params: e.params,
            restarted: e.restarted,
            clock: e.restarted || self.is_playing() != playing,
            view,
        }
    }

    fn act(&mut self, a: Action) -> Effects {
        let playing = self.is_playing();
        let mut fx = Effects::default();
        match a {
            Action::Choose(c) => return self.choose_batch(vec![c]),
            Action::Enter { number, text } => return self.enter(number, &text),
            Action::TogglePlay => self.toggle_play(),
            Action::Play => {
                if !playing {
                    self.toggle_play();
                }
            }
            Action::Pause => return self.choose_batch(vec![Choice::Play(false)]),
            Action::Step { until_apex } => self.step_to_event(until_apex),
            Action::Reset => {
                self.restart();
                fx.restarted = true;
            }
            Action::Push(dy) => {
                let dy = dy.unwrap_or(self.choices.push);
                self.push_pending = Some(dy);
                self.announce = Some(push_announcement(dy));
                self.dirty = true;
            }
            Action::StartAt([dx, y]) => {
                self.start_from_apex(dx, y);
                self.announce = Some(words::ta(
                    "announce-started-apex",
                    Args::new()
                        .num("dx", bslip::i18n::Number::fixed(dx, 4))
                        .num("y", bslip::i18n::Number::fixed(y, 4)),
                ));
                fx.restarted = true;
            }
            Action::Notice(msg) => self.notice(msg),
            Action::DismissNotices => self.dismiss_notices(),
        }
        fx.clock = fx.restarted || self.is_playing() != playing;
        fx
    }

    /// The number box of `number` reads `typed` (units shown).
    fn enter(&mut self, number: Number, typed: &str) -> Effects {
        let Some(q) = quantity::QUANTITIES.iter().find(|q| q.number == number) else {
            return Effects::default();
        };
        match typed.trim().parse::<f64>() {
            Ok(v) if v.is_finite() => {
                let (c, notice) = q.limit(&q.label(), v, Units::Shown);
                if let Some(msg) = notice {
                    self.notice(msg);
                }
                self.choose_batch(vec![q.choice(q.si(c))])
            }
            _ => {
                self.notice(words::ta(
                    "notice-box-not-a-number",
                    Args::new()
                        .str("name", q.label())
                        .str("allowed", q.allowed(Units::Shown))
                        .str("kept", q.text(q.get(&self.choices))),
                ));
                Effects::default()
            }
        }
    }
}
