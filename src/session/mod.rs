//! An editing session (map, endpoints, parameters, boards, the run), the run report it
//! writes and reproduces, and the page's map presets.

mod boards;
pub mod presets;
mod replay;
pub mod report;
mod run;
mod script;
pub mod state;

pub use crate::grid::metrics::RECOVERY_FACTOR;
pub use boards::{Boards, PresetSet};
pub use script::ScriptError;
pub use state::{EditRecord, Session};
