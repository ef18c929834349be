//! The one interface of the page's panels ([`Panel`]) and what its calls
//! may use ([`Tick`], [`View`]); the rule that drives it is `step.rs`'s.

use crate::shell::theme::Palette;
use crate::state::app::App;
use crate::state::redraw::Key;
use crate::workers::Pool;
use bslip::schedule::First;
use web_sys::HtmlCanvasElement;

/// What the page's work in the workers is doing this frame (read before
/// the panels update: the domain map and the basin share the workers; while
/// both fill, the one that is not [`Busy::first`] holds back).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Busy {
    /// The domain map is filling.
    pub map: bool,
    /// The basin is filling (to full resolution).
    pub basin: bool,
    /// Which goes first while both fill: the map when its panel is in
    /// view and the return map's is not, else the basin
    /// (`bslip::schedule::first`).
    pub first: First,
}

impl Busy {
    /// The map holds its new lines back: the basin fills and goes first.
    pub fn map_held(&self) -> bool {
        self.basin && self.first == First::Basin
    }

    /// The basin holds its new batches back: the map fills and goes first.
    pub fn basin_held(&self) -> bool {
        self.map && self.first == First::Map
    }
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
