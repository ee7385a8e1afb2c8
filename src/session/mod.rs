//! An editing session (map, endpoints, parameters, boards, the run), the run report it
//! writes and reproduces, and the page's map presets.

pub mod presets;
pub mod report;
pub mod state;

pub use state::*;
