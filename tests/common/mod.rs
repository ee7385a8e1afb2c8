//! Helpers shared by the integration tests (included with `mod common;`).
#![allow(dead_code)]

use std::path::PathBuf;

use jpiaco::grid::Grid;
use jpiaco::mapfmt::parse_map;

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
