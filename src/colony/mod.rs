//! The ant colonies: one engine for classic ACO and JPIACO, an ant's walk, its parameters
//! and their table, the two boards' variants, one move explained (and its formula typeset),
//! and platform-exact powers.

pub mod engine;
pub mod explain;
pub mod mathml;
pub mod params;
mod pheromone;
pub mod power;
mod schema;
pub mod variant;
mod walk;

pub use engine::{robot_grid, Colony, StepStats, MAX_COLONY_CELLS};
pub(crate) use pheromone::IMPROVEMENT_EPS;
pub use variant::{
    change, comparison, describe, oracle, paper_form, preset, preset_variants, variant_names,
    Preset, Variant, CUSTOM, PRESETS,
};
pub use walk::DeadEndCause;
pub(crate) use walk::{chance, At, Choice, Factors, Outcome, Watch};
