//! The ant colonies: one engine for classic ACO and JPIACO, its parameters and their table,
//! the two boards' variants, one move explained (and its formula typeset), and
//! platform-exact powers.

pub mod engine;
pub mod explain;
pub mod mathml;
pub mod params;
pub mod power;
pub mod variant;

pub use engine::*;
pub use variant::{
    change, comparison, describe, oracle, paper_form, preset, preset_variants, variant_names,
    Preset, Variant, CUSTOM, PRESETS,
};
