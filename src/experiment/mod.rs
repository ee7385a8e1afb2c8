//! What the CLI measures: scenarios, Table 2, change scripts, the suite and lessons.
//!
//! Exact search over scenarios, the colony comparison (the paper's Table 2), change
//! scripts over seeds, the quality suite, and a lesson's claims.

pub mod compare;
pub mod dynamic;
pub mod lesson;
pub mod scen;
pub mod suite;

pub use compare::{
    ablation_variants, compare, compare_with_threads, default_threads, run_parallel,
    suite_variants, table2_variants, Ablation, CompareJson, CompareReport, CompareRow, Timings,
};
pub use scen::{random_scenarios, reference_rows, ScenSummary, ScenarioRun};
