//! The map and what is computed from the map alone: cells and moves, path measures,
//! distance fields, generated maps.

pub mod cells;
pub mod field;
pub mod generate;
pub mod metrics;

pub use cells::*;
