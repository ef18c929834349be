//! The physics of the bipedal spring–mass model. Pure: no I/O, no clock, no web.

pub mod dynamics;
pub mod events;
pub mod fixed_points;
pub mod hybrid;
pub mod integrator;
pub mod linalg;
pub mod params;
pub mod return_map;
pub mod step;
