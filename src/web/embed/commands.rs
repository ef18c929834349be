//! The host's commands ([`bslip::embed::Command`]) as the page's actions.
//! The parameters, presets, panels and theme go through the URL's parser
//! ([`crate::state::url::actions`]): the same ranges, clamping and notices
//! as a link; the page then carries them out ([`crate::page::Page::act`]),
//! as every input's.

use crate::state::action::Action;
use crate::state::commands;
use bslip::embed::Command;

/// What a command comes to: actions for [`crate::page::Page::act`], or a
/// reply with the state.
pub enum Answer {
    /// Carry these out.
    Act(Vec<Action>),
    /// Reply with `bslip:state`.
    State,
}

/// What `cmd` comes to; its problems (clamped or ignored values) are
/// added to `notices`, and are among the actions too (the page shows them).
pub fn answer(cmd: Command, notices: &mut Vec<String>) -> Answer {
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
    Answer::Act(acts)
}
