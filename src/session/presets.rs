//! Loading the page's map presets into a session, as the page's preset menu does.
//!
//! The presets themselves are [`crate::grid::presets`].

use crate::error::Error;
use crate::grid::generate;
pub use crate::grid::presets::{
    map_preset, MapPreset, Source, ARENA, CLASSIC20, DEFAULT_DENSITY, DEFAULT_SIDE, MAP_PRESETS,
};
use crate::grid::Grid;
use crate::session::Session;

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
