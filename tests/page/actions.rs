//! The one dispatch of the page's actions (`src/web/state/action.rs`):
//! every input's path ends in `App::dispatch`, so the same action from a
//! button, a key, a link or a host's message does the same. Natively:
//! `cargo test -p bslip-web --test actions`.

use bslip::embed::{parse_text, Command, Parsed};
use bslip::model::studies::presets;
use bslip_web::state::action::{push_announcement, Action, Effects};
use bslip_web::state::app::App;
use bslip_web::state::choices::{Choice, Choices, Number, Panels};
use bslip_web::state::commands;
use bslip_web::state::url;

fn paused_a() -> App {
    App::new(Choices {
        play: false,
        ..Choices::default()
    })
}

/// The command of a host's message text.
fn command(json: &str) -> Command {
    match parse_text(json) {
        Parsed::Command(c) => c.command,
        other => panic!("{json}: {other:?}"),
    }
}

#[test]
fn a_push_from_the_button_and_from_a_host_is_one_action() {
    // The button pushes by the chosen height; the host's message by its own.
    let mut button = paused_a();
    button.dispatch([Action::Choose(Choice::Push(0.01))]);
    button.dispatch([Action::Push(None)]);
    let mut host = paused_a();
    host.dispatch(commands::actions(&command(
        r#"{"type": "bslip:push", "height": 0.01}"#,
    )));
    for app in [&button, &host] {
        assert_eq!(app.push_pending, Some(0.01));
        assert_eq!(
            app.announce.as_deref(),
            Some("push of +10 mm at the next apex")
        );
    }
    assert_eq!(push_announcement(-0.005), "push of −5 mm at the next apex");
    assert_eq!(
        push_announcement(0.0025),
        "push of +2.5 mm at the next apex"
    );
}

#[test]
fn reset_from_a_key_and_from_a_host_restart_the_run() {
    for actions in [
        vec![Action::Reset],
        commands::actions(&command(r#"{"type": "bslip:reset"}"#)),
    ] {
        let mut app = paused_a();
        app.restart();
        app.dispatch([Action::Push(Some(0.004))]);
        let fx = app.dispatch(actions);
        assert!(fx.restarted && fx.clock, "{fx:?}");
        assert_eq!(app.push_pending, None, "a reset forgets the push");
        assert_eq!(app.run.as_ref().unwrap().sim.time(), 0.0);
    }
}

#[test]
fn a_number_box_takes_numbers_clamps_with_a_notice_and_refuses_the_rest() {
    let mut app = paused_a();
    let fx = app.dispatch([Action::Enter {
        number: Number::Stiffness,
        text: " 20 ".into(),
    }]);
    assert_eq!(app.choices.stiffness, 20_000.0, "kN/m in the box, N/m held");
    assert!(fx.params && fx.restarted);
    assert!(app.notices.is_empty());
    app.dispatch([Action::Enter {
        number: Number::Alpha,
        text: "120".into(),
    }]);
    assert_eq!(app.choices.alpha_deg, 89.0);
    assert_eq!(app.notices, ["alpha = 120 is outside 45–89 deg: using 89"]);
    let before = app.choices;
    let fx = app.dispatch([Action::Enter {
        number: Number::Energy,
        text: "lots".into(),
    }]);
    assert_eq!(app.choices, before, "nothing changes");
    assert_eq!(fx, Effects::default());
    assert_eq!(
        app.notices.last().unwrap(),
        "energy: not a number (allowed 500–3000 J); kept 816"
    );
}

#[test]
fn a_links_actions_make_the_choices_the_parser_makes() {
    for q in [
        "preset=B&alpha=71&embed=1&panels=stage,map",
        "k=1e9&energy=abc&gait=running&layout=present",
        "speed=0.3&theme=projector&ghost=1&basin_n=7",
    ] {
        let pairs: Vec<(String, String)> = q
            .split('&')
            .map(|kv| {
                let (k, v) = kv.split_once('=').unwrap();
                (k.to_string(), v.to_string())
            })
            .collect();
        let (changes, notices) = url::parse(pairs.clone());
        let want = Choices::default().with(changes);
        let mut app = App::new(Choices::default());
        app.dispatch(url::actions(pairs));
        assert_eq!(app.choices, want, "{q}");
        assert_eq!(app.notices, notices, "{q}");
    }
}

#[test]
fn a_preset_and_the_values_after_it_are_one_change_with_one_restart() {
    let mut app = paused_a();
    let fx = app.dispatch([
        Action::Choose(Choice::Preset(presets::C)),
        Action::Choose(Choice::Alpha(75.0)),
    ]);
    assert_eq!(
        app.choices.alpha_deg, 75.0,
        "the value overrides the preset"
    );
    assert_eq!(app.choices.stiffness, presets::C.stiffness);
    assert!(fx.params && fx.restarted && fx.clock);
    assert_eq!(app.announce.as_deref(), Some("preset C"));
}

#[test]
fn play_pause_and_the_view_say_what_follows() {
    let mut app = paused_a();
    let fx = app.dispatch([Action::Choose(Choice::Panels(Panels::of(&["stage"])))]);
    assert!(fx.view && !fx.params && !fx.restarted);
    // No analysis yet: a fixed-point start waits, so Play changes nothing
    // that plays; once playing is possible the clock starts afresh.
    app.dispatch([Action::Choose(Choice::Start(
        bslip_web::state::choices::StartMode::Apex,
    ))]);
    assert!(!app.is_playing());
    let fx = app.dispatch([Action::Play]);
    assert!(app.is_playing() && fx.clock, "{fx:?}");
    let fx = app.dispatch([Action::Play]);
    assert!(app.is_playing() && !fx.clock, "playing already: {fx:?}");
    let fx = app.dispatch(commands::actions(&command(r#"{"type": "bslip:pause"}"#)));
    assert!(!app.is_playing() && fx.clock);
    assert!(commands::actions(&command(r#"{"type": "bslip:get"}"#)).is_empty());
}
