//! The map and what is computed from the map alone.
//!
//! Cells and moves, the movement rule, the map as bits, a round robot's clearance, path
//! measures, distance fields, generated maps, the page's map presets.

mod bits;
pub mod cells;
pub mod clearance;
pub mod field;
pub mod generate;
pub mod metrics;
pub mod presets;
pub mod rule;

pub(crate) use bits::{nb_free, nb_free_count, nb_narrow, Neighbourhood, NEIGHBOURHOODS};
pub(crate) use cells::nb_moves;
pub use cells::{
    dir_of, euclid, free_distance, is_diagonal, manhattan, octile, paper_number, step_cost,
    turn_units, Grid, DX, DY, MAX_COST, MAX_SIDE, SQRT2,
};
pub use rule::Rule;
