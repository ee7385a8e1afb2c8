//! An editing session (map, endpoints, parameters, boards, the run) and the run report it
//! writes and reproduces.

pub mod report;
pub mod state;

pub use state::*;
