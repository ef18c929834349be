//! The physics of the bipedal spring–mass model. Pure: no I/O, no clock, no web.

pub mod analysis;
pub mod dynamics;
pub mod events;
pub mod fixed_points;
pub mod hybrid;
pub mod integrator;
pub mod linalg;
pub mod monitor;
pub mod newton;
pub mod params;
pub mod report;
pub mod return_map;
pub mod scan;
pub mod simulation;
pub mod step;
pub mod trajectory;
pub mod variational;
