//! The host's commands ([`bslip::embed::Command`], parsed from its
//! messages; the lesson scenes send the same) as the page's [`Action`]s.
//! The parameters, presets, panels and theme go through the URL's parser
//! ([`super::url::actions`]): the same ranges, clamping and notices as a
//! link; the rest are the buttons' actions.

use super::action::Action;
use super::url;
use bslip::embed::Command;

/// The actions of `cmd` (`Get` asks for none; its answer is the host's): the parameters, presets,
/// panels and theme as query pairs through the URL's parser, the rest as
/// the buttons' actions.
pub fn actions(cmd: &Command) -> Vec<Action> {
    let pair = |k: &str, v: String| url::actions([(k.to_string(), v)]);
    match cmd {
        Command::Set(pairs) => url::actions(pairs.iter().cloned()),
        Command::Preset(name) => pair("preset", name.clone()),
        Command::Theme(name) => pair("theme", name.clone()),
        Command::Panels(list) => pair("panels", list.join(",")),
        Command::Play => vec![Action::Play],
        Command::Pause => vec![Action::Pause],
        Command::Reset => vec![Action::Reset],
        Command::Step { until_apex } => vec![Action::Step {
            until_apex: *until_apex,
        }],
        Command::Push(dy) => vec![Action::Push(Some(*dy))],
        Command::Get => Vec::new(),
    }
}
