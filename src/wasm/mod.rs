//! The JavaScript API: a thin layer over [`crate::session::Session`].
//!
//! It checks every argument's type and range (a wrong one throws an `Error` naming it and
//! changes nothing), calls the core, and hands out typed-array views into wasm memory
//! (valid until the next call that changes the planner) instead of copies.
//!
//! The `Planner` class is declared here; its methods are in one file per concern: the map
//! and its endpoints (`maps`), parameters and boards (`params`), the run (`run`), exact
//! searches (`searches`), run reports and lessons (`reports`), ROS maps and poses in metres
//! (`robot`), the drawing views (`views`) and the explain panel (`explain`).

mod args;
mod explain;
mod maps;
mod objects;
mod params;
mod reports;
mod robot;
mod run;
mod searches;
mod types;
mod views;

use wasm_bindgen::prelude::*;

use args::{int_arg, throw};

use crate::colony::Colony;
use crate::session::Session;

/// A map, its start and goal, the colony parameters, and the colonies run on them: one
/// board (`new Planner`) or the classic colony and JPIACO side by side
/// (`Planner.comparison`).
#[wasm_bindgen]
pub struct Planner {
    s: Session,
}

impl Planner {
    /// The index of board `board`: a name of `boards()` or an index (undefined: the last
    /// board); anything else throws (`field` `"board"`).
    fn board_of(&self, board: &JsValue) -> Result<usize, JsValue> {
        let n = self.s.boards().names().len();
        Ok(if board.is_undefined() {
            n - 1
        } else if let Some(name) = board.as_string() {
            self.s.board_index(&name).map_err(throw)?
        } else {
            int_arg(board, "board", 0, n as u32 - 1)? as usize
        })
    }

    /// The colony of board `board` (as [`Planner::board_of`] reads it), `None` when no run
    /// is on.
    fn colony_of(&self, board: &JsValue) -> Result<Option<&Colony>, JsValue> {
        Ok(self.s.colonies().get(self.board_of(board)?))
    }

    /// A path argument: a `Uint32Array` of cell indices, each inside the map.
    fn path_arg(&self, path: &JsValue) -> Result<Vec<u32>, JsValue> {
        if !path.is_instance_of::<js_sys::Uint32Array>() {
            return Err(args::bad_arg(
                "path",
                format!(
                    "path must be a Uint32Array of cells, got {}",
                    args::describe(path)
                ),
            ));
        }
        let cells = js_sys::Uint32Array::from(path.clone()).to_vec();
        let grid = self.s.grid();
        if let Some(&c) = cells.iter().find(|&&c| c as usize >= grid.len()) {
            return Err(args::bad_arg(
                "path",
                format!(
                    "cell {c} is outside the {}x{} map",
                    grid.width(),
                    grid.height()
                ),
            ));
        }
        Ok(cells)
    }

    /// The cell `(x, y)` of two arguments, each checked to be inside the map.
    fn xy(&self, x: &JsValue, y: &JsValue) -> Result<(u32, u32), JsValue> {
        let g = self.s.grid();
        Ok((
            int_arg(x, "x", 0, g.width() - 1)?,
            int_arg(y, "y", 0, g.height() - 1)?,
        ))
    }
}
