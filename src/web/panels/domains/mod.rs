//! The parameter map: the α0 × k slice at the current Es, coloured by the
//! class of each cell (the paper's figure 4b), drawn from curves: Web
//! Workers compute the coarse cells, trace the stability and existence
//! boundaries as curves, and fine cells only where the curves do not explain
//! the coarse cells; every other cell shows its region's class. The curves
//! are drawn over the cells, typed by line style. Which work goes to
//! which worker, in what order, and what counts of their replies is
//! [`bslip::schedule::CurveFill`]'s to decide; this is the view and the
//! wiring: the workers, the canvas (`draw.rs`), and hover, click and
//! keyboard ([`input`]).
//!
//! Each fine cell is drawn as one pixel of an offscreen canvas (the scan's
//! picture: computed cells and the filled rest), repainted when a reply
//! changed it and scaled up onto the visible one, so a redraw is one image
//! copy and the axes whatever the number of cells.

mod curves;
mod draw;
pub mod input;
mod legend;
mod panel;

pub use panel::{curve_name, DomainPoint, DomainTimes, DomainsPanel, MapReply};
