//! The plant: the bipedal spring–mass model and its numerical integration
//! (paper §2, appendix a).

pub mod apex;
pub mod dynamics;
pub mod events;
pub mod hybrid;
pub mod integrator;
pub mod params;
pub mod simulation;
pub mod trajectory;
