//! The host's commands ([`bslip::embed::Command`]) as the page's actions.
//! The parameters, presets, panels and theme go through the URL's parser
//! ([`crate::state::url::actions`]): the same ranges, clamping and notices
//! as a link; then [`crate::page::Page::act`], as every input.

use crate::page::Page;
use crate::state::action::Action;
use crate::state::commands;
use bslip::embed::Command;

/// What a command asks back: nothing, or the state.
pub enum Answer {
    /// Done.
    Done,
    /// Reply with `bslip:state`.
    State,
}

/// Carries out `cmd` on the page; problems (clamped or ignored values)
/// are added to `notices`, which the page also shows.
pub fn run(p: &mut Page, cmd: Command, notices: &mut Vec<String>) -> Answer {
    if cmd == Command::Get {
        return Answer::State;
    }
    let mut acts = Vec::new();
    for a in commands::actions(&cmd) {
        match a {
            Action::Notice(n) => notices.push(n),
            other => acts.push(other),
        }
    }
    acts.extend(notices.iter().cloned().map(Action::Notice));
    p.act(acts);
    Answer::Done
}
