//! How the CLI writes the numbers of its text, CSV and error lines: the
//! library's one formatter (`bslip::format`: fixed decimals with no
//! negative zero, signed columns whose zero has no sign, computed numbers
//! in six significant digits, lower bounds rounded up, the user's numbers
//! echoed in [`Compact`] form), and the parameters as given. (JSON gives
//! every number in full, as serde_json writes it.)

use bslip::format::Compact;
pub use bslip::format::{at_least, fixed, four_digits, imaginary, short, signed};
use bslip::model::plant::params::Params;

/// α0, k and Es as given: `alpha = 69 deg, k = 14000 N/m, energy = 816 J`.
pub fn given(p: &Params) -> String {
    format!(
        "alpha = {} deg, k = {} N/m, energy = {} J",
        Compact(p.alpha0_deg()),
        Compact(p.stiffness()),
        Compact(p.energy())
    )
}
