//! The page's map presets, natively: the two map files of `www/maps` (built in) and the
//! generated kinds, loaded the way the page's preset menu loads them, so a lesson's map
//! is the same map in the browser and in `jpiaco lesson check`.

use crate::error::Error;
use crate::grid::{generate, Grid};
use crate::session::Session;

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

impl Session {
    /// Loads map preset `name` as the page's preset menu does: a built-in file or an
    /// empty map with start and goal on the free cells nearest the top-left and
    /// bottom-right corners; a generated map of `width x height` from `seed` (wall share
    /// `density` for random and blocks), joined like [`Session::load_connected`]. Returns
    /// the walls unblocked to join start and goal. On error the map stays.
    pub fn load_preset(
        &mut self,
        name: &str,
        width: u32,
        height: u32,
        density: f64,
        seed: u64,
    ) -> Result<u32, Error> {
        let preset = map_preset(name)?;
        if !(0.0..=1.0).contains(&density) {
            return Err(Error::argument(
                "density",
                format!("density must be in [0, 1], got {density}"),
            ));
        }
        Ok(match preset.source {
            Source::File(text) => {
                self.load_map_text(text)?;
                self.reset_endpoints();
                0
            }
            Source::Empty => {
                self.load_grid(Grid::new(width, height)?);
                self.reset_endpoints();
                0
            }
            Source::Maze => {
                self.load_grid(generate::maze(width, height, seed)?);
                self.reset_endpoints();
                0
            }
            Source::Joined(make) => {
                let grid = make(width, height, density, seed)?;
                self.load_grid(Grid::new(width, height)?);
                self.reset_endpoints();
                self.load_connected(grid)
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_load_as_the_page_loads_them() {
        let mut s = Session::new(5, 5).unwrap();
        s.load_preset("classic20", 40, 40, 0.25, 1).unwrap();
        assert_eq!((s.grid().width(), s.start()), (20, (0, 0)));
        let carved = s.load_preset("random", 30, 20, 0.4, 7).unwrap();
        assert_eq!((s.grid().width(), s.grid().height()), (30, 20));
        let mut again = Session::new(9, 9).unwrap();
        assert_eq!(again.load_preset("random", 30, 20, 0.4, 7).unwrap(), carved);
        assert_eq!(
            again.to_link(),
            s.to_link(),
            "the same map whatever came before"
        );
        s.reset().expect("S and G are joined");
        for p in MAP_PRESETS {
            s.load_preset(p.name, 32, 32, 0.25, 3).unwrap();
            s.reset().unwrap_or_else(|e| panic!("{}: {e}", p.name));
        }
        let e = s.load_preset("forest", 40, 40, 0.25, 1).unwrap_err();
        assert!(
            e.to_string().contains("the presets are classic20, arena"),
            "{e}"
        );
        assert!(s.load_preset("random", 40, 40, 2.0, 1).is_err());
    }
}
