//! The editing session, its run, the run reports it writes and reproduces, and presets.
//!
//! A session holds a map, endpoints, parameters, boards and the run on them; it writes
//! run reports and reproduces them, and loads the page's map presets.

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
