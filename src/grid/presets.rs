//! The page's map presets, natively.
//!
//! The two map files of `www/maps` (built in) and the generated kinds, named as the page's
//! preset menu names them, so a lesson's map is the same map in the browser and in
//! `jpiaco lesson check`. `Session::load_preset` loads one.

use crate::error::Error;
use crate::grid::{generate, Grid};

/// The 20x20 map of the paper's Table 2 (`www/maps/classic20.txt`).
pub const CLASSIC20: &str = include_str!("../../www/maps/classic20.txt");
/// The MovingAI arena map (`www/maps/arena.map`).
pub const ARENA: &str = include_str!("../../www/maps/arena.map");

/// A generated preset's size and wall share when its lesson or form names none (the page's
/// map form starts with these).
pub const DEFAULT_SIDE: u32 = 40;
/// See [`DEFAULT_SIDE`].
pub const DEFAULT_DENSITY: f64 = 0.25;

/// How a preset makes its map.
#[derive(Clone, Copy, Debug)]
pub enum Source {
    /// Map text built into the program.
    File(&'static str),
    /// An empty map of the size asked for.
    Empty,
    /// A generated map that may cut the corners apart: start and goal go on the free cells
    /// nearest the top-left and bottom-right corners and the fewest walls that join them
    /// are unblocked.
    Joined(fn(u32, u32, f64, u64) -> Result<Grid, Error>),
    /// A maze (every free cell reachable).
    Maze,
}

/// A map preset of the page's menu.
#[derive(Clone, Copy, Debug)]
pub struct MapPreset {
    /// Its name in the menu, a lesson and a link.
    pub name: &'static str,
    /// How it makes its map.
    pub source: Source,
    /// Whether its size (and for random and blocks, its wall share) matters.
    pub sized: bool,
    /// Whether it is drawn from a seed.
    pub seeded: bool,
}

/// The presets, in the page's menu order.
pub const MAP_PRESETS: [MapPreset; 9] = [
    MapPreset {
        name: "classic20",
        source: Source::File(CLASSIC20),
        sized: false,
        seeded: false,
    },
    MapPreset {
        name: "arena",
        source: Source::File(ARENA),
        sized: false,
        seeded: false,
    },
    MapPreset {
        name: "empty",
        source: Source::Empty,
        sized: true,
        seeded: false,
    },
    MapPreset {
        name: "random",
        source: Source::Joined(generate::random_obstacles),
        sized: true,
        seeded: true,
    },
    MapPreset {
        name: "blocks",
        source: Source::Joined(generate::blocks),
        sized: true,
        seeded: true,
    },
    MapPreset {
        name: "rooms",
        source: Source::Joined(|w, h, _, seed| {
            generate::rooms(w, h, generate::ROOM_SIDE, generate::ROOM_EXTRA_DOORS, seed)
        }),
        sized: true,
        seeded: true,
    },
    MapPreset {
        name: "maze",
        source: Source::Maze,
        sized: true,
        seeded: true,
    },
    MapPreset {
        name: "mud",
        source: Source::Joined(|w, h, _, seed| generate::mud(w, h, seed)),
        sized: true,
        seeded: true,
    },
    MapPreset {
        name: "river",
        source: Source::Joined(|w, h, _, seed| generate::river(w, h, seed)),
        sized: true,
        seeded: true,
    },
];

/// The preset called `name`, or an error listing the names there are.
pub fn map_preset(name: &str) -> Result<&'static MapPreset, Error> {
    MAP_PRESETS.iter().find(|p| p.name == name).ok_or_else(|| {
        let names: Vec<&str> = MAP_PRESETS.iter().map(|p| p.name).collect();
        Error::argument(
            "preset",
            format!(
                "no map preset {name:?}; the presets are {}",
                names.join(", ")
            ),
        )
    })
}
