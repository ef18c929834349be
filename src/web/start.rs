//! The page's start: reads the URL, makes the [`Page`] with its workers,
//! wires every input and the host's messages to it (each handler turns
//! into [`Page::act`]), and runs the animation loop. The only file that
//! knows both the page and the handlers that hold it.

use crate::embed;
use crate::page::{Page, Parts, Shared};
use crate::shell::{bench, controls, dom, i18n, sync};
use crate::state::action::Action;
use crate::state::app::App;
use crate::state::choices::{Choice, Choices};
use crate::state::url;
use crate::state::words;
use crate::workers::{self, Pool, Role, SingleWorker};
use dom::now;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// Starts the page: reads the URL, wires the controls, spawns the workers
/// (once each) and runs the animation loop.
pub fn start() {
    console_error_panic_hook::set_once();
    bench::install();
    i18n::english();
    let pairs = dom::query_pairs();
    let mut app = App::new(Choices::default());
    let nav = dom::languages();
    let nav: Vec<&str> = nav.iter().map(String::as_str).collect();
    let lang = url::initial_lang(&pairs, &nav);
    app.dispatch([Action::Choose(Choice::Lang(lang))]);
    let (_, url_notices) = url::parse(pairs.clone());
    app.dispatch(url::actions(pairs.clone()));
    let choices = app.choices;
    // The workers answer into the page, which they reach through a weak
    // reference (they only call back later, from their message events).
    let page: Shared = Rc::new_cyclic(|weak: &std::rc::Weak<RefCell<Page>>| {
        let w = weak.clone();
        let fixed = SingleWorker::spawn(
            Role::FixedPoints,
            Rc::new(move |r| {
                if let Some(page) = w.upgrade() {
                    page.borrow_mut().on_response(r);
                }
            }),
            now(),
        );
        let w = weak.clone();
        let branches = SingleWorker::later(
            Role::Branches,
            Rc::new(move |r| {
                if let Some(page) = w.upgrade() {
                    page.borrow_mut().on_branch_reply(r);
                }
            }),
        );
        let w = weak.clone();
        let replies: workers::pool::Spawner = Rc::new(move |i| {
            let w = w.clone();
            Rc::new(move |r| {
                if let Some(page) = w.upgrade() {
                    page.borrow_mut().on_map_reply(i, r);
                }
            })
        });
        let pool = Pool::start(workers::pool_size_here(), replies, now());
        RefCell::new(Page::new(Parts {
            app,
            fixed,
            branches,
            pool,
            url_pairs: pairs,
            url_notices,
        }))
    });
    {
        let mut p = page.borrow_mut();
        if !p.fixed.is_worker() {
            p.app.notice(words::t("notice-no-workers"));
        }
        // A placeholder at the apex height until the worker's fixed point
        // (or, for an apex start, the run itself).
        p.app.restart();
        p.request_analysis();
    }
    sync::apply_view(&choices);
    controls::wire(&page);
    i18n::wire(&page);
    i18n::follow(&page);
    sync::sync(&choices);
    embed::attach(&page);
    run_loop(page);
}

fn run_loop(page: Shared) {
    type FrameFn = Closure<dyn FnMut(f64)>;
    let cell: Rc<RefCell<Option<FrameFn>>> = Rc::new(RefCell::new(None));
    let again = cell.clone();
    *cell.borrow_mut() = Some(Closure::new(move |t: f64| {
        i18n::follow(&page);
        page.borrow_mut().frame(t);
        if let Some(cb) = again.borrow().as_ref() {
            let _ = dom::window().request_animation_frame(cb.as_ref().unchecked_ref());
        }
    }));
    let first = cell.borrow();
    if let Some(cb) = first.as_ref() {
        let _ = dom::window().request_animation_frame(cb.as_ref().unchecked_ref());
    }
}
