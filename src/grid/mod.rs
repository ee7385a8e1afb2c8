//! The map and what is computed from the map alone: cells and moves, path measures,
//! distance fields, generated maps, the page's map presets.

pub mod cells;
pub mod field;
pub mod generate;
pub mod metrics;
pub mod presets;

pub use cells::*;
