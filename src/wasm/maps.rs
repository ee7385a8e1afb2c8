//! The map and its endpoints: new planners, loaded maps and links, painting, endpoints.
//!
//! Making a planner, loading maps and share links, painting cells and moving start and
//! goal.

use js_sys::Array;
use wasm_bindgen::prelude::*;

use super::args::{bad_arg, bool_arg, int_arg, size_density_seed, str_arg, throw};
use super::Planner;
use crate::formats::map::MapFormat;
use crate::grid::generate;
use crate::grid::{Grid, MAX_COST, MAX_SIDE};
use crate::session::{Boards, Session};

impl Planner {
    /// Loads a map generated from size and seed (the rooms and terrain presets), joined
    /// like `loadRandom`; returns the walls unblocked.
    fn load_generated(
        &mut self,
        width: &JsValue,
        height: &JsValue,
        seed: &JsValue,
        make: fn(u32, u32, u64) -> Result<Grid, crate::Error>,
    ) -> Result<u32, JsValue> {
        let w = int_arg(width, "width", 1, MAX_SIDE)?;
        let h = int_arg(height, "height", 1, MAX_SIDE)?;
        let seed = int_arg(seed, "seed", 0, u32::MAX)?;
        let g = make(w, h, seed as u64).map_err(throw)?;
        Ok(self.s.load_connected(g))
    }
}

#[wasm_bindgen]
impl Planner {
    /// An empty `width x height` map (each side 1..=4096), start top-left, goal bottom-right.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
    ) -> Result<Planner, JsValue> {
        let w = int_arg(&width, "width", 1, MAX_SIDE)?;
        let h = int_arg(&height, "height", 1, MAX_SIDE)?;
        Ok(Planner {
            s: Session::new(w, h).map_err(throw)?,
        })
    }

    /// An empty `width x height` map running two boards side by side, the classic colony
    /// (`"aco"`, every switch off) and JPIACO (`"jpiaco"`, the parameters as set): the
    /// page's comparison. Edits, parameters and the exact search are shared.
    pub fn comparison(
        #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
    ) -> Result<Planner, JsValue> {
        let mut p = Planner::new(width, height)?;
        p.s.set_boards(Boards::Comparison);
        Ok(p)
    }

    /// A planner from MovingAI `.map` or matrix text.
    #[wasm_bindgen(js_name = fromMapText)]
    pub fn from_map_text(
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
    ) -> Result<Planner, JsValue> {
        let text = str_arg(&text, "text")?;
        Ok(Planner {
            s: Session::from_map_text(&text).map_err(throw)?,
        })
    }

    /// Puts start and goal on the free cells nearest the top-left and bottom-right corners.
    #[wasm_bindgen(js_name = resetEndpoints)]
    pub fn reset_endpoints(&mut self) {
        self.s.reset_endpoints();
    }

    /// Replaces the map with parsed text; on error the current map stays.
    #[wasm_bindgen(js_name = loadMapText)]
    pub fn load_map_text(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
    ) -> Result<(), JsValue> {
        let text = str_arg(&text, "text")?;
        self.s.load_map_text(&text).map_err(throw)
    }

    /// Replaces the map with random obstacles (`density` in [0, 1]). Start and goal stay
    /// where they are free (else move to the nearest free cell), then the fewest walls
    /// that join them are unblocked; returns how many (0 when they were joined already).
    #[wasm_bindgen(js_name = loadRandom)]
    pub fn load_random(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] density: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
    ) -> Result<u32, JsValue> {
        let (w, h, d, seed) = size_density_seed(&width, &height, &density, &seed)?;
        let g = generate::random_obstacles(w, h, d, seed).map_err(throw)?;
        Ok(self.s.load_connected(g))
    }

    /// Replaces the map with random rectangles of walls (sides 2 to a tenth of the map's
    /// side) up to `density`, joined like `loadRandom`; returns the walls unblocked.
    #[wasm_bindgen(js_name = loadBlocks)]
    pub fn load_blocks(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] density: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
    ) -> Result<u32, JsValue> {
        let (w, h, d, seed) = size_density_seed(&width, &height, &density, &seed)?;
        let g = generate::blocks(w, h, d, seed).map_err(throw)?;
        Ok(self.s.load_connected(g))
    }

    /// Replaces the map with rooms of 15 x 15 cells joined by doors (as `jpiaco gen
    /// rooms`), joined like `loadRandom` (every room is reachable, so this returns 0).
    #[wasm_bindgen(js_name = loadRooms)]
    pub fn load_rooms(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
    ) -> Result<u32, JsValue> {
        self.load_generated(&width, &height, &seed, |w, h, seed| {
            generate::rooms(w, h, generate::ROOM_SIDE, generate::ROOM_EXTRA_DOORS, seed)
        })
    }

    /// Replaces the map with terrain: scattered walls and patches of mud of costs 2 to 9
    /// (as `jpiaco gen mud`), joined like `loadRandom`; returns the walls unblocked.
    #[wasm_bindgen(js_name = loadMud)]
    pub fn load_mud(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
    ) -> Result<u32, JsValue> {
        self.load_generated(&width, &height, &seed, generate::mud)
    }

    /// Replaces the map with terrain: scattered walls and a river of cost 9 with fords of
    /// cost 2 between the corners (as `jpiaco gen river`), joined like `loadRandom`;
    /// returns the walls unblocked.
    #[wasm_bindgen(js_name = loadRiver)]
    pub fn load_river(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
    ) -> Result<u32, JsValue> {
        self.load_generated(&width, &height, &seed, generate::river)
    }

    /// Loads map preset `name` as the page's preset menu does (`session::presets`, the same
    /// maps `jpiaco lesson check` runs on): `classic20` and `arena` (built in), `empty`, and
    /// the generated `random`, `blocks`, `rooms`, `maze`, `mud`, `river` of `width x height`
    /// from `seed` (wall share `density` in [0, 1] for random and blocks), start and goal on
    /// the free cells nearest the top-left and bottom-right corners and joined. Returns the
    /// walls unblocked to join them. An unknown name throws, listing the presets.
    #[wasm_bindgen(js_name = loadPreset)]
    pub fn load_preset(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] density: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
    ) -> Result<u32, JsValue> {
        let name = str_arg(&name, "name")?;
        // The map files have a size of their own: the form's fields are not read for them.
        let preset = crate::session::presets::map_preset(&name).map_err(throw)?;
        let (w, h, d, seed) = if preset.sized {
            size_density_seed(&width, &height, &density, &seed)?
        } else {
            (1, 1, 0.0, 0)
        };
        self.s.load_preset(&name, w, h, d, seed).map_err(throw)
    }

    /// Replaces the map with a generated maze.
    #[wasm_bindgen(js_name = loadMaze)]
    pub fn load_maze(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
    ) -> Result<(), JsValue> {
        let w = int_arg(&width, "width", 1, MAX_SIDE)?;
        let h = int_arg(&height, "height", 1, MAX_SIDE)?;
        let seed = int_arg(&seed, "seed", 0, u32::MAX)?;
        let g = generate::maze(w, h, seed as u64).map_err(throw)?;
        self.s.load_grid(g);
        Ok(())
    }

    /// Replaces the map with an empty one of the given size.
    #[wasm_bindgen(js_name = loadEmpty)]
    pub fn load_empty(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
    ) -> Result<(), JsValue> {
        let w = int_arg(&width, "width", 1, MAX_SIDE)?;
        let h = int_arg(&height, "height", 1, MAX_SIDE)?;
        self.s.load_grid(Grid::new(w, h).map_err(throw)?);
        Ok(())
    }

    /// The map as `"movingai"` or `"matrix"` text.
    #[wasm_bindgen(js_name = toMapText)]
    pub fn to_map_text(
        &self,
        #[wasm_bindgen(unchecked_param_type = "MapFormat")] format: JsValue,
    ) -> Result<String, JsValue> {
        let f = str_arg(&format, "format")?;
        Ok(self
            .s
            .to_map_text(MapFormat::parse(&f).map_err(|m| bad_arg("format", m))?))
    }

    /// Map, start, goal and parameters as one share-link string.
    #[wasm_bindgen(js_name = toLink)]
    pub fn to_link(&self) -> String {
        self.s.to_link()
    }

    /// Loads a share link; on error nothing changes.
    #[wasm_bindgen(js_name = loadLink)]
    pub fn load_link(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
    ) -> Result<(), JsValue> {
        let text = str_arg(&text, "link")?;
        self.s.load_link(&text).map_err(throw)
    }

    /// Map width in cells, for sizing the canvas.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> u32 {
        self.s.grid().width()
    }

    /// Map height in cells.
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> u32 {
        self.s.grid().height()
    }

    /// `[x, y]` of the start.
    #[wasm_bindgen(unchecked_return_type = "[number, number]")]
    pub fn start(&self) -> Array {
        let (x, y) = self.s.start();
        Array::of2(&x.into(), &y.into())
    }

    /// `[x, y]` of the goal.
    #[wasm_bindgen(unchecked_return_type = "[number, number]")]
    pub fn goal(&self) -> Array {
        let (x, y) = self.s.goal();
        Array::of2(&x.into(), &y.into())
    }

    /// Blocks or frees one cell; returns whether it changed (start and goal stay free).
    #[wasm_bindgen(js_name = setCell)]
    pub fn set_cell(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
        #[wasm_bindgen(unchecked_param_type = "boolean")] blocked: JsValue,
    ) -> Result<bool, JsValue> {
        let (x, y) = self.xy(&x, &y)?;
        let b = bool_arg(&blocked, "blocked")?;
        self.s.set_cell(x, y, b).map_err(throw)
    }

    /// Sets every cell of a 4-connected line (a drag between two pointer events).
    /// Returns the number of cells changed.
    #[wasm_bindgen(js_name = paintLine)]
    pub fn paint_line(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] x0: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y0: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] x1: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y1: JsValue,
        #[wasm_bindgen(unchecked_param_type = "boolean")] blocked: JsValue,
    ) -> Result<u32, JsValue> {
        let (x0, y0) = self.xy(&x0, &y0)?;
        let (x1, y1) = self.xy(&x1, &y1)?;
        let b = bool_arg(&blocked, "blocked")?;
        self.s.paint_line(x0, y0, x1, y1, b).map_err(throw)
    }

    /// Paints terrain of `cost` (1 to 9; 1 is plain ground) on the free cells of a
    /// 4-connected line (walls stay walls). A step costs its length times the cost of the
    /// cell it enters. Returns the number of cells changed; a running colony takes the
    /// change at its next step.
    #[wasm_bindgen(js_name = paintCostLine)]
    pub fn paint_cost_line(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] x0: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y0: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] x1: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y1: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] cost: JsValue,
    ) -> Result<u32, JsValue> {
        let (x0, y0) = self.xy(&x0, &y0)?;
        let (x1, y1) = self.xy(&x1, &y1)?;
        let cost = int_arg(&cost, "cost", 1, MAX_COST as u32)? as u8;
        self.s.paint_cost_line(x0, y0, x1, y1, cost).map_err(throw)
    }

    /// Frees every cell (start and goal stay); stops the colony.
    pub fn clear(&mut self) {
        self.s.clear();
    }

    /// Moves the start; throws (with the reason) outside the map or on a wall.
    #[wasm_bindgen(js_name = setStart)]
    pub fn set_start(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
    ) -> Result<(), JsValue> {
        let (x, y) = self.xy(&x, &y)?;
        self.s.set_start(x, y).map_err(throw)
    }

    /// Moves the goal; throws (with the reason) outside the map or on a wall.
    #[wasm_bindgen(js_name = setGoal)]
    pub fn set_goal(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
    ) -> Result<(), JsValue> {
        let (x, y) = self.xy(&x, &y)?;
        self.s.set_goal(x, y).map_err(throw)
    }
}
