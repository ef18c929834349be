//! One panel's turn in the frame loop ([`step`]): updated, then drawn if
//! shown and its redraw key asks for it, both timed.

use super::panel::{Panel, Tick, View};
use crate::shell::dom;
use crate::shell::perf::Perf;
use crate::shell::theme::Look;
use crate::state::redraw::Drawn;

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
