//! Which colonies a session runs ([`Boards`]).
//!
//! One board, the comparison, one board of the comparison, or switch presets side by
//! side.

use crate::colony::params::Params;
#[cfg(doc)]
use crate::colony::CUSTOM;
use crate::colony::{comparison, preset_variants, variant_names, Variant};
use crate::error::Error;

/// Which colonies a session runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Boards {
    /// One board, named `"colony"`, running the parameters as set.
    Single,
    /// The classic colony and JPIACO on one map, as [`crate::colony::comparison`] says.
    Comparison,
    /// One board of the comparison, `0` the classic colony and `1` JPIACO, named and run as
    /// there: the page steps each board in a worker of its own, and the boards' reports put
    /// side by side ([`RunReport::merge`](crate::session::report::RunReport::merge)) are
    /// the comparison's. Made by [`Boards::of_comparison`].
    OfComparison(u8),
    /// Switch presets side by side (the page's variants view), and perhaps the custom
    /// variant (the parameters as set, [`CUSTOM`]): one board per variant of the set, in
    /// [`variant_names`] order, each named by its variant and run on the session's shared
    /// settings. Made by [`Boards::presets`].
    Presets(PresetSet),
}

/// A non-empty set of the variants of [`variant_names`] (bit `i` for its `i`th name); only
/// [`Boards::presets`] makes one, so a session always has a board.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PresetSet(u8);

/// The name of the one board of a [`Boards::Single`] session.
pub(crate) const SINGLE_BOARD: &str = "colony";

impl Boards {
    /// The boards' names and parameters for the session's parameters `base`.
    pub fn variants(self, base: &Params) -> Vec<Variant> {
        match self {
            Boards::Single => vec![Variant {
                name: SINGLE_BOARD,
                params: base.clone(),
            }],
            Boards::Comparison => comparison(base).to_vec(),
            Boards::OfComparison(i) => vec![comparison(base)[i as usize].clone()],
            Boards::Presets(PresetSet(set)) => {
                let names: Vec<&str> = variant_names()
                    .enumerate()
                    .filter(|(i, _)| set & (1 << i) != 0)
                    .map(|(_, name)| name)
                    .collect();
                preset_variants(&names, base).expect("a preset set names known variants once")
            }
        }
    }

    /// The boards of the variants called `names` (presets and [`CUSTOM`], at most one
    /// board each, shown in [`variant_names`] order), or an error naming the variants there
    /// are.
    pub fn presets<S: AsRef<str>>(names: &[S]) -> Result<Boards, Error> {
        let variants =
            preset_variants(names, &Params::default()).map_err(|m| Error::argument("boards", m))?;
        let set = variants.iter().fold(0u8, |set, v| {
            let i = variant_names()
                .position(|name| name == v.name)
                .expect("a variant name");
            set | 1 << i
        });
        Ok(Boards::Presets(PresetSet(set)))
    }

    /// The comparison's board called `name` alone, or an error naming the boards there are.
    pub fn of_comparison(name: &str) -> Result<Boards, Error> {
        let names = Boards::Comparison.names();
        let i = names.iter().position(|&n| n == name).ok_or_else(|| {
            Error::argument(
                "board",
                format!(
                    "no board \"{name}\" in the comparison; its boards are {}",
                    names.join(", ")
                ),
            )
        })?;
        Ok(Boards::OfComparison(i as u8))
    }

    /// The boards' names, in order.
    pub fn names(self) -> Vec<&'static str> {
        self.variants(&Params::default())
            .into_iter()
            .map(|v| v.name)
            .collect()
    }
}
