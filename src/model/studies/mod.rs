//! Studies of the maps: the stance analysis (figure 3), the reports, and
//! the parameter-domain scans (figure 4).

pub mod analysis;
pub mod basin;
pub mod cobweb;
pub mod continuation;
pub mod presets;
pub mod report;
pub mod scan;
pub mod stability;
