//! The page's panels behind one interface, [`Panel`]: the stage, the live
//! plots, the stance pattern, the domain map and the return-map panel.
//!
//! Each frame the page ([`crate::page::Page::frame`]) goes through them in
//! one loop ([`step`]): every panel is *updated* (work that goes on shown
//! or not: the camera, the workers' posting), and each panel that is shown
//! (`panels=`, the layout) has its canvas fitted to its box and its
//! *redraw key* taken: what it would show now. It is drawn only when the
//! key differs from the one it was last drawn with — at once when the
//! key's `now` part differs (a new sample, a moved crosshair, a new size or
//! theme), and at most every `wait_ms` when only its `soon` part does (new
//! cells of a map that is filling). That is the one rule for redrawing.
//!
//! - [`label`]: canvas labels measured before they are placed; [`canvas`]:
//!   the plotted panels' plotters backend (text sizes remembered).
//! - [`stage`]: the animation; [`plots`]: the live plots; [`pattern`]: the
//!   stance pattern; [`domains`]: the α0 × k domain map; [`return_map`]:
//!   the return-map panel (the apex section or the cobweb, and the basin);
//!   [`branches`]: the branch of the current gait as a parameter moves,
//!   with its changes.
//!
//! The key and the rule are [`crate::state::redraw`]'s.

pub mod branches;
pub mod canvas;
pub mod domains;
pub mod label;
pub mod pattern;
pub mod plots;
pub mod return_map;
pub mod stage;

pub use crate::state::redraw::{Drawn, Key, Print};

use crate::shell::dom;
use crate::shell::perf::Perf;
use crate::shell::theme::{Look, Palette};
use crate::state::app::App;
use crate::workers::Pool;
use web_sys::HtmlCanvasElement;

/// What the page's work in the workers is doing this frame (read before
/// the panels update: the domain map and the basin share the workers and
/// hold back for each other).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Busy {
    /// The domain map is filling.
    pub map: bool,
    /// The basin is filling (to full resolution).
    pub basin: bool,
}

/// What a panel's update may use.
pub struct Tick<'a> {
    /// The page's state.
    pub app: &'a App,
    /// The workers of the domain map and the basin.
    pub pool: &'a mut Pool,
    /// The theme's colours and scale.
    pub pal: &'a Palette,
    /// The frame's time (ms).
    pub now: f64,
    /// Whether the panel is shown.
    pub shown: bool,
    /// The workers' work this frame.
    pub busy: Busy,
}

/// What a panel's key and drawing may use.
pub struct View<'a> {
    /// The page's state.
    pub app: &'a App,
    /// The theme's colours and scale.
    pub pal: &'a Palette,
    /// The frame's time (ms).
    pub now: f64,
    /// The workers' work this frame.
    pub busy: Busy,
}

/// One panel of the page; see the module documentation.
pub trait Panel {
    /// Its name, as in `panels=` and `data-panel`.
    fn name(&self) -> &'static str;

    /// Its canvas (fitted to its box by the frame loop).
    fn canvas(&self) -> &HtmlCanvasElement;

    /// Each frame, shown or not.
    fn update(&mut self, _tick: &mut Tick<'_>) {}

    /// What it would show now.
    fn key(&self, view: &View<'_>) -> Key;

    /// Draws it; a failure is logged, and drawn again next frame.
    fn draw(&mut self, view: &View<'_>) -> Result<(), String>;
}

/// Updates `panel`, shown or not; then, if its canvas is shown and
/// `fitted` to its box, draws it if its key asks for it. Times both into
/// `perf` under the panel's name. True if it was drawn.
pub fn step(
    panel: &mut dyn Panel,
    drawn: &mut Drawn,
    tick: &mut Tick<'_>,
    fitted: bool,
    perf: &mut Perf,
) -> bool {
    let name = panel.name();
    let t0 = dom::now();
    panel.update(tick);
    let t1 = dom::now();
    perf.update_part(name, t1 - t0);
    if !fitted {
        // Not shown: drawn afresh once it is.
        drawn.forget();
        return false;
    }
    let pal = tick.pal;
    let view = View {
        app: tick.app,
        pal,
        now: tick.now,
        busy: tick.busy,
    };
    let look = Look::of(panel.canvas(), pal);
    let key = panel.key(&view).with_look(look.size, look.dpr, look.theme);
    if !drawn.due(&key, tick.now) {
        return false;
    }
    if let Err(e) = panel.draw(&view) {
        web_sys::console::warn_1(&format!("{name}: {e}").into());
        drawn.forget();
        return true;
    }
    drawn.drew(key, tick.now);
    perf.draw_part(name, dom::now() - t1);
    true
}
