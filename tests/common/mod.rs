//! Helpers shared by the integration tests (included with `mod common;`).
#![allow(dead_code)]

use std::path::PathBuf;

use jpiaco::formats::map::parse_map;
use jpiaco::grid::Grid;

/// The test maps live in the repository, in `maps/`.
pub fn map_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("maps")
        .join(name)
}

pub fn load(name: &str) -> Grid {
    let p = map_path(name);
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    parse_map(&text).unwrap()
}

/// Proptest strategies shared by the property tests.
pub mod strategies {
    use jpiaco::grid::{Grid, Rule};
    use proptest::prelude::*;

    /// A random map with sides in `sides`, each cell a wall with a probability below
    /// `max_density`, and its start and goal forced free.
    pub fn map(
        sides: std::ops::RangeInclusive<u32>,
        max_density: f64,
    ) -> impl Strategy<Value = (Grid, u32, u32)> {
        (sides.clone(), sides, 0.0f64..max_density).prop_flat_map(|(w, h, density)| {
            let n = (w * h) as usize;
            (
                prop::collection::vec(prop::bool::weighted(density), n),
                0..w * h,
                0..w * h,
            )
                .prop_map(move |(blocked, s, g)| {
                    let mut cells: Vec<u8> = blocked.into_iter().map(u8::from).collect();
                    cells[s as usize] = 0;
                    cells[g as usize] = 0;
                    (Grid::from_cells(w, h, cells).unwrap(), s, g)
                })
        })
    }

    /// A perfect maze with sides in `sides`, up to `openings` of its walls knocked
    /// through (loops of corridors, so a corridor can be reached the long way first),
    /// and a start and goal on free cells.
    pub fn braided_maze(
        sides: std::ops::RangeInclusive<u32>,
        openings: usize,
    ) -> impl Strategy<Value = (Grid, u32, u32)> {
        (sides.clone(), sides, any::<u64>()).prop_flat_map(move |(w, h, seed)| {
            let n = w * h;
            (prop::collection::vec(0..n, 0..=openings), 0..n, 0..n).prop_map(
                move |(holes, s, g)| {
                    let mut grid = jpiaco::grid::generate::maze(w, h, seed).unwrap();
                    for c in holes.into_iter().chain([s, g]) {
                        grid.set_blocked(c % w, c / w, false);
                    }
                    (grid, s, g)
                },
            )
        })
    }

    /// Every movement rule.
    pub fn rule() -> impl Strategy<Value = Rule> {
        prop_oneof![
            Just(Rule::Strict),
            Just(Rule::Cut),
            Just(Rule::Four),
            Just(Rule::One)
        ]
    }
}
