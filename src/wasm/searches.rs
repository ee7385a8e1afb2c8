//! Exact searches on the planner's map, queries between any two cells, and smoothing.
//!
//! JPS, the session's optimum, A*, the fewest turns, a query between any two cells, and
//! a path's smoothed form.

use js_sys::{Object, Uint32Array};
use wasm_bindgen::prelude::*;

use super::args::{bad_arg, str_arg, throw};
use super::objects::{search_object, set};
use super::Planner;
use crate::search::Exact;

#[wasm_bindgen]
impl Planner {
    /// JPS on the current map: `{found, length, turns, totalTurnDeg, maxTurnDeg, path,
    /// jumpPoints, generated, expanded}` with cells as `Uint32Array`s of indices.
    #[wasm_bindgen(unchecked_return_type = "SearchResult")]
    pub fn jps(&mut self) -> Result<Object, JsValue> {
        Ok(search_object(&self.s.jps().map_err(throw)?))
    }

    /// The optimum the page shows: the session's exact search under the current rule
    /// (`session::state::SESSION_EXACT`: JPS+, its jump table kept up to date cell by cell while
    /// the map is painted; the four-connected JPS under `4`; A* under `one` and on a map
    /// with costs, where JPS is not defined), in the form of `jps()` plus `algo`, the name
    /// of the search that ran.
    #[wasm_bindgen(unchecked_return_type = "ExactResult")]
    pub fn exact(&mut self) -> Result<Object, JsValue> {
        let o = search_object(&self.s.exact().map_err(throw)?);
        set(&o, "algo", self.s.exact_search_name());
        Ok(o)
    }

    /// A* on the current map, in the form of `jps()`: the baseline to hold JPS's
    /// `expanded` against.
    #[wasm_bindgen(unchecked_return_type = "SearchResult")]
    pub fn astar(&mut self) -> Result<Object, JsValue> {
        Ok(search_object(&self.s.astar().map_err(throw)?))
    }

    /// The optimal path with the fewest turns among all optimal paths (exact), in the form
    /// of `jps()`: its `turns` is the T the page shows beside the optimal length.
    #[wasm_bindgen(js_name = fewestTurns, unchecked_return_type = "SearchResult")]
    pub fn fewest_turns(&self) -> Result<Object, JsValue> {
        Ok(search_object(&self.s.fewest_turns().map_err(throw)?))
    }

    /// One query between any two free cells, without moving start and goal:
    /// `{found, length, path}` (path as a `Uint32Array` of indices). `algo` is `"jps"`
    /// (default), `"astar"`, `"jps2"`, `"jpsplus"` or `"jps2plus"` (the last two build the
    /// map's jump table for this query).
    #[wasm_bindgen(js_name = findPath, unchecked_return_type = "PathQuery")]
    pub fn find_path(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] sx: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] sy: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] gx: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] gy: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Algo")] algo: JsValue,
    ) -> Result<Object, JsValue> {
        let from = self.xy(&sx, &sy)?;
        let to = self.xy(&gx, &gy)?;
        let algo = if algo.is_undefined() {
            Exact::Jps
        } else {
            Exact::parse(&str_arg(&algo, "algo")?).map_err(|m| bad_arg("algo", m))?
        };
        let r = self.s.query(algo, from, to).map_err(throw)?;
        let o = Object::new();
        set(&o, "found", r.found);
        set(&o, "length", r.length);
        set(&o, "path", Uint32Array::from(&r.path[..]));
        Ok(o)
    }

    /// The any-angle smoothed form of `path` (cell indices, e.g. `bestPath()` or a JPS
    /// path) under the current rule: `{length, waypoints}`, waypoints at cell centres
    /// (`smooth::smooth`) on the cells the robot may take; `null` on a map with cell costs, where a straight line's cost
    /// across terrain is not defined here. Throws on an index outside the map.
    #[wasm_bindgen(js_name = smoothPath, unchecked_return_type = "Smoothed | null")]
    pub fn smooth_path(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Uint32Array")] path: JsValue,
    ) -> Result<JsValue, JsValue> {
        let cells = self.path_arg(&path)?;
        // On the map the robot sees: a shortcut keeps its clearance as the cells do.
        let grid = self.s.planning_grid();
        if !grid.uniform() {
            return Ok(JsValue::NULL);
        }
        let w = crate::search::smooth::smooth(grid, &cells, self.s.params().rule);
        let o = Object::new();
        set(
            &o,
            "length",
            crate::search::smooth::waypoint_length(grid, &w),
        );
        set(&o, "waypoints", Uint32Array::from(&w[..]));
        Ok(o.into())
    }
}
