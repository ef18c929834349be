//! The apex return maps and their fixed points (appendix b–d).

pub mod failure;
pub mod fixed_points;
pub mod gait;
pub mod linalg;
pub mod monitor;
pub mod newton;
pub mod param;
pub mod return_map;
pub mod sensitivity;
pub mod step;
pub mod variational;
