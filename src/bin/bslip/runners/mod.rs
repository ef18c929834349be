//! The runners: the model's studies computed on every core (rayon), with
//! a progress line on stderr ([`progress`]), shared by the commands and
//! the figures.

pub mod basin;
pub mod boundaries;
pub mod branch;
pub mod gaits;
pub mod progress;
pub mod scan;
