//! The colonies side by side: a named parameter set, and the one rule for which board runs
//! which colony.

use crate::colony::params::Params;

/// A row of the comparison: a named variant of the parameters.
#[derive(Clone, Debug)]
pub struct Variant {
    /// The row's label in the report (`aco`, `jpiaco`, `jpiaco_no_field`, ...).
    pub name: &'static str,
    /// The parameters every seed of the row runs with (the seed itself is replaced).
    pub params: Params,
}

/// The two colonies every side-by-side comparison runs (the page's two boards, `jpiaco
/// dynamic`, the quality suite), in the order they are shown: the classic colony (`aco`,
/// every switch off) and JPIACO (`jpiaco`) with `base`'s switches as set. The one place
/// that says which board runs which colony.
pub fn comparison(base: &Params) -> [Variant; 2] {
    [
        Variant {
            name: "aco",
            params: base.with_switches(false),
        },
        Variant {
            name: "jpiaco",
            params: base.clone(),
        },
    ]
}
