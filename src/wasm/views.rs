//! The drawing views: typed arrays over wasm memory of the map, pheromone, paths, ants.
//!
//! The map's cells and costs, a board's pheromone, best path and seeded cells, and the
//! last iteration's ants.

use js_sys::{Float32Array, Object, Uint32Array, Uint8Array};
use wasm_bindgen::prelude::*;

use super::objects::set;
use super::Planner;

#[wasm_bindgen]
impl Planner {
    /// View: cells, 0 free and 1 blocked, row-major.
    pub fn cells(&self) -> Uint8Array {
        // SAFETY: the view aliases the grid; it is read by JS before the next call that
        // changes the planner (which may move or grow memory), as documented.
        unsafe { Uint8Array::view(self.s.grid().cells()) }
    }

    /// One byte per cell, 1 where the robot (`robotRadius`) cannot stand: a free cell with
    /// a wall cell's centre within the radius. Kept in step with every painted cell; a view
    /// into wasm memory, valid until the next call that changes the planner.
    #[wasm_bindgen(js_name = closedCells)]
    pub fn closed_cells(&mut self) -> Uint8Array {
        // SAFETY: a view of the session's buffer, read before the next call into wasm.
        unsafe { Uint8Array::view(self.s.closed_cells()) }
    }

    /// View: each cell's traversal cost (1..=9, row-major), or `null` on a map without costs
    /// (every cell costs 1). A step costs its length times the cost of the cell it enters.
    #[wasm_bindgen(unchecked_return_type = "Uint8Array | null")]
    pub fn costs(&self) -> JsValue {
        match self.s.grid().costs() {
            // SAFETY: as `cells()`.
            Some(c) => unsafe { Uint8Array::view(c) }.into(),
            None => JsValue::NULL,
        }
    }

    /// View: each cell's traversal cost on the map the robot plans on: the painted terrain,
    /// raised near the walls by nav2's margin (`inflationRadius`, `costScaling`), 1 on a
    /// wall or a closed cell; `null` where every cell costs 1 there. What the boards draw.
    #[wasm_bindgen(js_name = planningCosts, unchecked_return_type = "Uint8Array | null")]
    pub fn planning_costs(&self) -> JsValue {
        match self.s.planning_grid().costs() {
            // SAFETY: as `cells()` (the session keeps this map in step with the painted one).
            Some(c) => unsafe { Uint8Array::view(c) }.into(),
            None => JsValue::NULL,
        }
    }

    /// View: pheromone per cell of board `board` (a name of `boards()` or an index;
    /// undefined: the last board); empty without a run.
    pub fn pheromone(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "BoardName | number")] board: JsValue,
    ) -> Result<Float32Array, JsValue> {
        let v: &[f32] = self.colony_of(&board)?.map_or(&[], |c| c.pheromone());
        Ok(unsafe { Float32Array::view(v) })
    }

    /// View: board `board`'s best path so far (as `pheromone`), cell indices.
    #[wasm_bindgen(js_name = bestPath)]
    pub fn best_path(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "BoardName | number")] board: JsValue,
    ) -> Result<Uint32Array, JsValue> {
        let v: &[u32] = self.colony_of(&board)?.map_or(&[], |c| c.best_path());
        Ok(unsafe { Uint32Array::view(v) })
    }

    /// View: the cells JPS seeded on board `board` (as `pheromone`; none on the classic
    /// colony).
    #[wasm_bindgen(js_name = seedCells)]
    pub fn seed_cells(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "BoardName | number")] board: JsValue,
    ) -> Result<Uint32Array, JsValue> {
        let v: &[u32] = self.colony_of(&board)?.map_or(&[], |c| c.seed_cells());
        Ok(unsafe { Uint32Array::view(v) })
    }

    /// Views of the last iteration's ants: `{cells, offsets, arrived}`; ant `a` walked
    /// `cells[offsets[a] .. offsets[a + 1]]`, and `arrived[a]` is 1 if it reached the goal.
    /// On board `board`, as `pheromone`.
    #[wasm_bindgen(js_name = antPaths, unchecked_return_type = "AntPaths")]
    pub fn ant_paths(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "BoardName | number")] board: JsValue,
    ) -> Result<Object, JsValue> {
        let o = Object::new();
        let (cells, offsets, arrived): (&[u32], &[u32], &[u8]) = match self.colony_of(&board)? {
            Some(c) => (c.ant_cells(), c.ant_offsets(), c.ant_arrived()),
            None => (&[], &[], &[]),
        };
        unsafe {
            set(&o, "cells", Uint32Array::view(cells));
            set(&o, "offsets", Uint32Array::view(offsets));
            set(&o, "arrived", Uint8Array::view(arrived));
        }
        Ok(o)
    }
}
