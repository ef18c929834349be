//! Output: how the commands write numbers ([`numbers`]) and the text and
//! JSON pieces that more than one command prints ([`fixed_points`],
//! [`branch`], [`apex`]).

pub mod apex;
pub mod branch;
pub mod fixed_points;
pub mod numbers;
