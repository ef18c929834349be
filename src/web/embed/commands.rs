//! Carrying out the host's commands ([`bslip::embed::Command`]) on the
//! page. The parameters, presets, panels and theme go through the URL's
//! parser ([`crate::state::url::parse`]): the same ranges, clamping and
//! notices as a link, then [`crate::page::Page::choose`].

use crate::page::Page;
use crate::shell::controls;
use crate::state::choices::Choice;
use crate::state::{text, url};
use bslip::embed::Command;

/// What a command asks back: nothing, or the state.
pub enum Answer {
    /// Done.
    Done,
    /// Reply with `bslip:state`.
    State,
}

/// The choices of the query `pairs`, applied; their notices added to `notices`.
fn choose_pairs(p: &mut Page, pairs: &[(String, String)], notices: &mut Vec<String>) {
    // The same instantiation as the page's own URL (one copy in the wasm).
    let (changes, n) = url::parse(pairs.to_vec());
    notices.extend(n);
    if !changes.is_empty() {
        p.choose(changes);
        p.resume_clock();
    }
}

/// Carries out `cmd` on the page; problems (clamped or ignored values)
/// are added to `notices`, which the page also shows.
pub fn run(p: &mut Page, cmd: Command, notices: &mut Vec<String>) -> Answer {
    let pair = |k: &str, v: String| vec![(k.to_string(), v)];
    match cmd {
        Command::Set(pairs) => choose_pairs(p, &pairs, notices),
        Command::Preset(name) => choose_pairs(p, &pair("preset", name), notices),
        Command::Theme(name) => choose_pairs(p, &pair("theme", name), notices),
        Command::Panels(list) => {
            choose_pairs(p, &pair("panels", list.join(",")), notices);
            controls::apply_view(&p.app.choices);
        }
        Command::Play => {
            if !p.app.is_playing() {
                p.app.toggle_play();
                p.resume_clock();
            }
        }
        Command::Pause => p.choose([Choice::Play(false)]),
        Command::Reset => {
            p.app.restart();
            p.stage.recenter();
            p.resume_clock();
        }
        Command::Step { until_apex } => p.app.step_to_event(until_apex),
        Command::Push(dy) => {
            p.app.push_pending = Some(dy);
            p.app.announce = Some(format!(
                "push of {} mm at the next apex",
                text::signed(dy * 1000.0, 1)
            ));
            p.app.dirty = true;
        }
        Command::Get => return Answer::State,
    }
    for n in notices.iter() {
        p.app.notice(n.clone());
    }
    Answer::Done
}
