//! The page's panels: each draws on its canvas what the core holds.
//!
//! - [`stage`]: the animation; [`plots`]: the live plots and the stance
//!   pattern; [`domains`]: the α0 × k domain map; [`return_map`]: the
//!   return-map panel (the apex section or the cobweb, and the basin).

pub mod domains;
pub mod plots;
pub mod return_map;
pub mod stage;
