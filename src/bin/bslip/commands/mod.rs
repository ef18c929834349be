//! The commands, one file each. A command imports the shared modules
//! (`usage`, `runners`, `output`, `failure`) and the library, never
//! another command (tests/house.rs).

pub mod basin;
pub mod boundaries;
pub mod continuation;
pub mod figure;
pub mod fixed_points;
pub mod pattern;
pub mod scan;
pub mod step;
