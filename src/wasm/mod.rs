//! The JavaScript API: a thin layer over [`crate::session::Session`].
//!
//! It checks every argument's type and range (a wrong one throws an `Error` naming it and
//! changes nothing), calls the core, and hands out typed-array views into wasm memory
//! (valid until the next call that changes the planner) instead of copies.

mod args;
mod objects;
mod types;

use js_sys::{Array, Float32Array, Object, Reflect, Uint32Array, Uint8Array};
use wasm_bindgen::prelude::*;

use args::{bad_arg, bool_arg, describe, int_arg, num_arg, size_density_seed, str_arg, throw};
use objects::{
    edit_object, formula_object, js_value, lesson_object, move_object, params_object,
    search_object, set, stats_object, verdict_object,
};

use crate::colony::explain;
use crate::colony::params::{Kind, ParamError, Value};
use crate::colony::{Colony, StepStats};
use crate::experiment::{compare, CompareJson, Timings};
use crate::formats::map::MapFormat;
use crate::grid::generate;
use crate::grid::{Grid, MAX_COST, MAX_SIDE};
use crate::search::Exact;
use crate::session::report::RunReport;
use crate::session::{Boards, Session};

/// Most iterations one `stepMany` call runs, so a call always returns promptly.
const MAX_STEP_MANY: u32 = 100_000;
/// Most seeds per row of `compareBoards` (a page's Table 2 is a few seeds; the CLI runs more).
const MAX_TABLE_SEEDS: u32 = 100;

/// A map, its start and goal, the colony parameters, and the colonies run on them: one
/// board (`new Planner`) or the classic colony and JPIACO side by side
/// (`Planner.comparison`).
#[wasm_bindgen]
pub struct Planner {
    s: Session,
}

/// Whether each claim of step `step` of lesson `text` held on `run` (seed `seed` runs the
/// step before, for a `stabilizesEarlier` claim): `lessonVerdicts`' answer.
fn verdicts(text: &JsValue, step: &JsValue, run: &RunReport, seed: u64) -> Result<Array, JsValue> {
    use crate::experiment::lesson::{evaluate, run_step};
    use crate::formats::lesson::Claim;
    let text = str_arg(text, "text")?;
    let lesson = crate::formats::lesson::parse_lesson(&text).map_err(throw)?;
    let last = lesson.steps.len() as u32 - 1;
    let k = int_arg(step, "step", 0, last)? as usize;
    let claims = &lesson.steps[k].claims;
    let before = if k > 0
        && claims
            .iter()
            .any(|c| matches!(c.claim, Claim::StabilizesEarlier { .. }))
    {
        Some(run_step(&lesson.steps[k - 1], seed).map_err(throw)?)
    } else {
        None
    };
    Ok(claims
        .iter()
        .map(|c| JsValue::from(verdict_object(&evaluate(&c.claim, run, before.as_ref()))))
        .collect())
}

/// The host's `performance.now()` in ms (0 where the host has none): wasm has no clock of
/// its own, and this one call is all the API needs of the host.
/// Stats objects of a round, each with `ms`, the time its board's iteration took.
fn timed_stats(stats: &[(StepStats, f64)]) -> Array {
    stats
        .iter()
        .map(|(st, ms)| {
            let o = stats_object(st);
            set(&o, "ms", *ms);
            o
        })
        .collect()
}

fn now_ms() -> f64 {
    let global = js_sys::global();
    let Ok(perf) = Reflect::get(&global, &JsValue::from_str("performance")) else {
        return 0.0;
    };
    let Ok(now) = Reflect::get(&perf, &JsValue::from_str("now")) else {
        return 0.0;
    };
    now.dyn_ref::<js_sys::Function>()
        .and_then(|f| f.call0(&perf).ok())
        .and_then(|v| v.as_f64())
        .unwrap_or(0.0)
}

impl Planner {
    /// The colony of board `board` (a name of `boards()` or an index; undefined: the last
    /// board), `None` when no run is on.
    fn colony_of(&self, board: &JsValue) -> Result<Option<&Colony>, JsValue> {
        let n = self.s.boards().names().len();
        let i = if board.is_undefined() {
            n - 1
        } else if let Some(name) = board.as_string() {
            self.s.board_index(&name).map_err(throw)?
        } else {
            int_arg(board, "board", 0, n as u32 - 1)? as usize
        };
        Ok(self.s.colonies().get(i))
    }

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

    /// Runs the variants named in `names` side by side (the page's variants view): switch
    /// presets, and `"custom"`, the parameters as set (named by `describeParams`). One board
    /// each, named by its variant and shown in the order of `switchPresets()` then
    /// `"custom"`, all on this map with the current shared settings; a change drops the
    /// run. Throws (`field` `"boards"`), changing nothing, on a name that is not a variant,
    /// a repeated one or none.
    #[wasm_bindgen(js_name = setVariants)]
    pub fn set_variants(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "VariantName[]")] names: JsValue,
    ) -> Result<(), JsValue> {
        let list: Vec<String> = match names.dyn_ref::<Array>() {
            Some(a) => a
                .iter()
                .map(|v| str_arg(&v, "boards"))
                .collect::<Result<_, _>>()?,
            None => {
                return Err(bad_arg(
                    "boards",
                    format!(
                        "boards must be an array of variant names, got {}",
                        describe(&names)
                    ),
                ))
            }
        };
        self.s.set_boards(Boards::presets(&list).map_err(throw)?);
        Ok(())
    }

    /// The paper's Table 2 for the boards of this planner, as `jpiaco compare --json
    /// --no-timings` prints it for the same map, endpoints, rule, switch sets and shared
    /// settings: every board's colony run for seeds `1..=seeds` from iteration 0, and each
    /// row's means. JSON text, so a worker hands it on as it is. Runs for a while (no
    /// timings: wasm has no clock of its own): call it in a worker. Throws on seeds outside
    /// 1..=100, an endpoint on a wall or an unreachable goal.
    #[wasm_bindgen(js_name = compareBoards)]
    pub fn compare_boards(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] seeds: JsValue,
    ) -> Result<String, JsValue> {
        let seeds = int_arg(&seeds, "seeds", 1, MAX_TABLE_SEEDS)?;
        let (s, g) = self.s.endpoints().map_err(throw)?;
        let report =
            compare(self.s.grid(), s, g, &self.s.board_variants(), seeds).map_err(throw)?;
        let doc = CompareJson::new(&report, self.s.params().rule, Timings::Hidden);
        serde_json::to_string(&doc).map_err(|e| bad_arg("seeds", e.to_string()))
    }

    /// The boards' names, in the order `stepBoards()` reports them.
    #[wasm_bindgen(unchecked_return_type = "BoardName[]")]
    pub fn boards(&self) -> Array {
        self.s
            .boards()
            .names()
            .into_iter()
            .map(JsValue::from_str)
            .collect()
    }

    /// The parameters board `board` runs with (undefined: the last board): in a comparison,
    /// `"aco"` has every switch off.
    #[wasm_bindgen(js_name = boardParams, unchecked_return_type = "Params")]
    pub fn board_params(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "BoardName | number")] board: JsValue,
    ) -> Result<Object, JsValue> {
        let variants = self.s.board_variants();
        let i = match board.as_string() {
            Some(name) => self.s.board_index(&name).map_err(throw)?,
            None if board.is_undefined() => variants.len() - 1,
            None => int_arg(&board, "board", 0, variants.len() as u32 - 1)? as usize,
        };
        Ok(params_object(&variants[i].params))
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

    fn xy(&self, x: &JsValue, y: &JsValue) -> Result<(u32, u32), JsValue> {
        let g = self.s.grid();
        Ok((
            int_arg(x, "x", 0, g.width() - 1)?,
            int_arg(y, "y", 0, g.height() - 1)?,
        ))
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

    /// Sets parameters by name (see `params()`); all or nothing.
    #[wasm_bindgen(js_name = setParams)]
    pub fn set_params(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Partial<Params>")] params: JsValue,
    ) -> Result<(), JsValue> {
        let fields = param_fields(&params, "setParams")?;
        let p = self
            .s
            .params()
            .with_fields(fields.iter().map(|(k, v)| (k.as_str(), v.clone())))
            .map_err(throw)?;
        self.s.set_params(p).map_err(throw)
    }

    /// A colony's name by how it differs from the defaults (`colony::describe`): `"Classic
    /// ACO"`, `"Paper's JPIACO"`, `"JPIACO"`, `"JPIACO, JPS seeding off"`, ... for a board's
    /// title, a chart's legend or a variant's row. `params` is laid over the defaults.
    #[wasm_bindgen(js_name = describeParams)]
    pub fn describe_params(
        #[wasm_bindgen(unchecked_param_type = "Partial<Params>")] params: JsValue,
    ) -> Result<String, JsValue> {
        let fields = param_fields(&params, "describeParams")?;
        let p = crate::colony::params::Params::default()
            .with_fields(fields.iter().map(|(k, v)| (k.as_str(), v.clone())))
            .map_err(throw)?;
        Ok(crate::colony::describe(&p))
    }

    /// What changed from parameters `from` to `to` (`colony::change`), both laid over the
    /// defaults: `"JPS seeding off"`, `"beta 2, seed 5"`, `""` when nothing did. The page's
    /// chart labels the previous run's curves with it.
    #[wasm_bindgen(js_name = describeChange)]
    pub fn describe_change(
        #[wasm_bindgen(unchecked_param_type = "Partial<Params>")] from: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Partial<Params>")] to: JsValue,
    ) -> Result<String, JsValue> {
        let over_defaults = |v: &JsValue| -> Result<crate::colony::params::Params, JsValue> {
            let fields = param_fields(v, "describeChange")?;
            crate::colony::params::Params::default()
                .with_fields(fields.iter().map(|(k, v)| (k.as_str(), v.clone())))
                .map_err(throw)
        };
        Ok(crate::colony::change(
            &over_defaults(&from)?,
            &over_defaults(&to)?,
        ))
    }

    /// The current parameters as a plain object.
    #[wasm_bindgen(unchecked_return_type = "Params")]
    pub fn params(&self) -> Object {
        params_object(self.s.params())
    }

    /// The switch presets a user picks by name (`colony::PRESETS`): `{name, short, label}` for
    /// `classic`, `paper` (the paper's JPIACO), `jpiaco` (the defaults) and `oracle`.
    #[wasm_bindgen(js_name = switchPresets, unchecked_return_type = "SwitchPreset[]")]
    pub fn switch_presets() -> Array {
        crate::colony::PRESETS
            .iter()
            .map(|p| {
                let o = Object::new();
                set(&o, "name", p.name);
                set(&o, "short", p.short);
                set(&o, "label", p.label);
                JsValue::from(o)
            })
            .collect()
    }

    /// The parameters of switch preset `name` on the current ones: what makes the colony
    /// (the JPIACO switches and their settings) is the preset's, the shared settings (ants,
    /// iterations, rule, seed, ...) stay. Pass the result to `setParams`.
    #[wasm_bindgen(js_name = presetParams, unchecked_return_type = "Params")]
    pub fn preset_params(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> Result<Object, JsValue> {
        let name = str_arg(&name, "name")?;
        let p = crate::colony::preset(&name, self.s.params()).ok_or_else(|| {
            let names: Vec<&str> = crate::colony::PRESETS.iter().map(|p| p.name).collect();
            bad_arg(
                "name",
                format!(
                    "a switch preset is one of {}, got {name:?}",
                    names.join(", ")
                ),
            )
        })?;
        Ok(params_object(&p))
    }

    /// Reads a lesson (`formats::lesson`): `{title, steps}`, each step `{title, text, map,
    /// preset, params, events, eventCount}` with every parameter filled in. A bad lesson
    /// throws (`field` `"lesson"`), naming the step and the field.
    #[wasm_bindgen(js_name = parseLesson, unchecked_return_type = "Lesson")]
    pub fn parse_lesson(
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
    ) -> Result<Object, JsValue> {
        let text = str_arg(&text, "text")?;
        let lesson = crate::formats::lesson::parse_lesson(&text).map_err(throw)?;
        Ok(lesson_object(&lesson))
    }

    /// Whether each claim of step `step` (0-based) of lesson `text` held on the run just
    /// finished, decided by the same code as `jpiaco lesson check` (`experiment::lesson`):
    /// `{holds, value, measured}` per claim, in order. A `stabilizesEarlier` claim compares
    /// with the step before, run here with this run's seed. Throws when the lesson cannot be
    /// read, the step is not one of it, or there is no finished run to decide on.
    #[wasm_bindgen(js_name = lessonVerdicts, unchecked_return_type = "ClaimVerdict[]")]
    pub fn lesson_verdicts(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] step: JsValue,
    ) -> Result<Array, JsValue> {
        let run = self.s.run_report().map_err(throw)?;
        if self.s.boards() != Boards::Comparison {
            return Err(bad_arg(
                "step",
                "a lesson's claims are decided on the two boards' run",
            ));
        }
        verdicts(&text, &step, &run, self.s.params().seed)
    }

    /// `lessonVerdicts` on a run report (JSON text) rather than the planner's run: the page
    /// decides a lesson's claims on the run its workers stepped (`mergeReports`). Throws as
    /// `lessonVerdicts` does, or (`kind` `"report"`) on a report that cannot be read.
    #[wasm_bindgen(js_name = lessonVerdictsOf, unchecked_return_type = "ClaimVerdict[]")]
    pub fn lesson_verdicts_of(
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] step: JsValue,
        #[wasm_bindgen(unchecked_param_type = "string")] report: JsValue,
    ) -> Result<Array, JsValue> {
        let run = RunReport::parse(&str_arg(&report, "report")?).map_err(throw)?;
        if run.boards != Boards::Comparison.names() {
            return Err(bad_arg(
                "report",
                "a lesson's claims are decided on the two boards' run",
            ));
        }
        let seed = crate::formats::link::decode(&run.link)
            .map_err(|e| bad_arg("report", e.message))?
            .params
            .seed;
        verdicts(&text, &step, &run, seed)
    }

    /// One run's report (JSON text) from reports of its boards run apart, given in board
    /// order (`RunReport::merge`: a page that steps each board in a worker of its own, each
    /// a planner with `keepBoard`). Throws (`kind` `"report"`), naming the part, when a part
    /// cannot be read or is of another run.
    #[wasm_bindgen(js_name = mergeReports)]
    pub fn merge_reports(
        #[wasm_bindgen(unchecked_param_type = "string[]")] parts: JsValue,
    ) -> Result<String, JsValue> {
        if !Array::is_array(&parts) {
            return Err(bad_arg(
                "parts",
                "parts must be an array of run report texts",
            ));
        }
        let texts = Array::from(&parts)
            .iter()
            .enumerate()
            .map(|(i, t)| {
                t.as_string().ok_or_else(|| {
                    bad_arg("parts", format!("parts[{i}] must be a run report's text"))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let parts = texts
            .iter()
            .map(|t| RunReport::parse(t))
            .collect::<Result<Vec<_>, _>>()
            .map_err(throw)?;
        Ok(RunReport::merge(&parts).map_err(throw)?.to_json())
    }

    /// Board `board`'s part of run report `text` (JSON text; `RunReport::part`, what
    /// `mergeReports` joins): a worker of the page goes on from it, `openReport` on a
    /// planner of that board alone. Throws (`kind` `"report"`) on a report it cannot read
    /// or without that board.
    #[wasm_bindgen(js_name = reportPart)]
    pub fn report_part(
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
        #[wasm_bindgen(unchecked_param_type = "BoardName")] board: JsValue,
    ) -> Result<String, JsValue> {
        let text = str_arg(&text, "text")?;
        let board = str_arg(&board, "board")?;
        let report = RunReport::parse(&text).map_err(throw)?;
        Ok(report.part(&board).map_err(throw)?.to_json())
    }

    /// Runs one board of the comparison alone (`"aco"` or `"jpiaco"`), named and run as
    /// there, on this planner's map and parameters: each of the page's workers steps one.
    /// A change drops the run. Throws (`field` `"board"`), changing nothing, on another name.
    #[wasm_bindgen(js_name = keepBoard)]
    pub fn keep_board(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "BoardName")] name: JsValue,
    ) -> Result<(), JsValue> {
        let name = str_arg(&name, "board")?;
        self.s
            .set_boards(Boards::of_comparison(&name).map_err(throw)?);
        Ok(())
    }

    /// Each board's title: the colony it runs, named by how it differs from the defaults
    /// (`colony::describe`), in board order (`"Classic ACO"`, `"JPIACO"`; in a lesson's
    /// first step `"Classic ACO"` twice).
    #[wasm_bindgen(js_name = boardTitles, unchecked_return_type = "string[]")]
    pub fn board_titles(&self) -> Array {
        self.s
            .board_variants()
            .iter()
            .map(|v| JsValue::from_str(&crate::colony::describe(&v.params)))
            .collect()
    }

    /// Takes the events of change script `script` that come before iteration `iteration`
    /// (a rectangle cell by cell, an endpoint moved), as `jpiaco run` does; the run takes
    /// them at its next step. Returns how many events were taken. A bad script or event
    /// throws, naming its line, and takes nothing of that event.
    #[wasm_bindgen(js_name = takeEvents)]
    pub fn take_events(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] script: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] iteration: JsValue,
    ) -> Result<u32, JsValue> {
        let script = str_arg(&script, "script")?;
        let k = int_arg(&iteration, "iteration", 1, u32::MAX)?;
        let events = crate::formats::script::parse_events(&script).map_err(throw)?;
        self.s
            .take_events_at(&events, k)
            .map_err(|e| bad_arg("script", e.to_string()))
    }

    /// Every parameter, in display order, from the one table in Rust (`params::PARAMS`):
    /// `{name, flag, label, group, kind, min, max, minOpen, maxOpen, auto, choices,
    /// default, meaning, allowed}`. `kind` is `"int"`, `"real"`, `"choice"` or `"switch"`;
    /// `min`/`max` are set for numbers, `choices` for words; `allowed` says it in words.
    /// The page builds its parameter form from it.
    #[wasm_bindgen(js_name = paramSchema, unchecked_return_type = "ParamSpec[]")]
    pub fn param_schema() -> Array {
        let defaults = crate::colony::params::Params::default().fields();
        crate::colony::params::PARAMS
            .iter()
            .zip(defaults)
            .map(|(spec, (_, default))| {
                let o = Object::new();
                set(&o, "name", spec.name);
                set(&o, "flag", format!("--{}", spec.flag));
                set(&o, "label", spec.label);
                set(&o, "group", spec.group.name());
                set(&o, "meaning", spec.meaning);
                set(&o, "allowed", spec.kind.allowed());
                set(&o, "default", js_value(default));
                let kind = match spec.kind {
                    Kind::Int { lo, hi, auto } => {
                        set(&o, "min", lo as f64);
                        set(&o, "max", hi as f64);
                        set(&o, "auto", auto);
                        "int"
                    }
                    Kind::Real {
                        lo,
                        hi,
                        open_lo,
                        open_hi,
                    } => {
                        set(&o, "min", lo);
                        set(&o, "max", hi);
                        set(&o, "minOpen", open_lo);
                        set(&o, "maxOpen", open_hi);
                        "real"
                    }
                    Kind::Choice(words) => {
                        let a: Array = words.iter().map(|w| JsValue::from_str(w)).collect();
                        set(&o, "choices", a);
                        "choice"
                    }
                    Kind::Switch => "switch",
                };
                set(&o, "kind", kind);
                JsValue::from(o)
            })
            .collect()
    }

    /// JPS on the current map: `{found, length, turns, totalTurnDeg, maxTurnDeg, path,
    /// jumpPoints, generated, expanded}` with cells as `Uint32Array`s of indices.
    #[wasm_bindgen(unchecked_return_type = "SearchResult")]
    pub fn jps(&mut self) -> Result<Object, JsValue> {
        Ok(search_object(&self.s.jps().map_err(throw)?))
    }

    /// The optimum the page shows: the session's exact search under the current rule
    /// (`session::SESSION_EXACT`: JPS+, its jump table kept up to date cell by cell while
    /// the map is painted; the four-connected JPS under `4`; A* under `one` and on a map
    /// with costs, where JPS is not defined), in the form of `jps()` plus `algo`, the name
    /// of the search that ran.
    #[wasm_bindgen(unchecked_return_type = "ExactResult")]
    pub fn exact(&mut self) -> Result<Object, JsValue> {
        let o = search_object(&self.s.exact().map_err(throw)?);
        set(&o, "algo", self.s.exact_search().name());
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

    /// The names of the switches that make JPIACO of the classic colony (`setParams`
    /// names, in order): the classic board runs with all of them off.
    #[wasm_bindgen(unchecked_return_type = "SwitchName[]")]
    pub fn switches() -> Array {
        crate::colony::params::switches()
            .map(JsValue::from_str)
            .collect()
    }

    /// A fresh seed from the system (`crypto.getRandomValues` in a browser), at most
    /// 2^53 - 1 so that a JavaScript number holds it exactly: the page's "New seed".
    #[wasm_bindgen(js_name = freshSeed)]
    pub fn fresh_seed() -> Result<f64, JsValue> {
        crate::rng::fresh_seed()
            .map(|s| s as f64)
            .map_err(|m| bad_arg("seed", m))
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

    /// A fresh colony (JPS seeding, iteration 0). Throws if start or goal is on a wall or
    /// the goal is unreachable.
    pub fn reset(&mut self) -> Result<(), JsValue> {
        self.s.reset().map_err(throw)
    }

    /// Ends the run, if one is on (`hasColony` becomes false): the pheromone, paths and edit
    /// records go, the views show the map alone and the next step starts a fresh run.
    #[wasm_bindgen(js_name = endRun)]
    pub fn end_run(&mut self) {
        self.s.end_run();
    }

    /// One iteration of every board; the stats of the last board. After a new map or new
    /// parameters the run restarts at iteration 1; after painting it goes on.
    #[wasm_bindgen(unchecked_return_type = "StepStats")]
    pub fn step(&mut self) -> Result<Object, JsValue> {
        Ok(stats_object(&self.s.step().map_err(throw)?))
    }

    /// One iteration of every board; the stats of each, in `boards()` order, each with `ms`,
    /// the time its iteration took (the host's `performance.now()`).
    #[wasm_bindgen(js_name = stepBoards, unchecked_return_type = "StepStats[]")]
    pub fn step_boards(&mut self) -> Result<Array, JsValue> {
        let stats = self.s.step_boards_timed(now_ms).map_err(throw)?;
        Ok(timed_stats(&stats))
    }

    /// `stepBoards()` spread over calls: the boards' ants walk for about `budgetMs`
    /// milliseconds (at least one ant per board), and once every ant of the round has
    /// walked, the stats come back as from `stepBoards()` (`ms` summed over the calls);
    /// until then `null`, with nothing of the run changed. The same run as whole steps, so
    /// a page keeps its frames short on big maps. Throws on a budget that is not a finite
    /// number of 0 or more.
    #[wasm_bindgen(
        js_name = stepBoardsFor,
        unchecked_return_type = "StepStats[] | null"
    )]
    pub fn step_boards_for(
        &mut self,
        #[wasm_bindgen(js_name = budgetMs, unchecked_param_type = "number")] budget_ms: JsValue,
    ) -> Result<JsValue, JsValue> {
        let budget = num_arg(&budget_ms, "budgetMs")?;
        if budget < 0.0 {
            return Err(bad_arg(
                "budgetMs",
                format!("budgetMs must be 0 or more, got {budget}"),
            ));
        }
        let deadline = now_ms() + budget;
        let stats = self.s.step_boards_until(now_ms, deadline).map_err(throw)?;
        Ok(stats.map_or(JsValue::NULL, |s| timed_stats(&s).into()))
    }

    /// Whether a round of `stepBoardsFor()` is under way: some ants of the next iteration
    /// have walked, and the iteration has not ended (an edit applied now drops the round).
    #[wasm_bindgen(js_name = roundUnderWay)]
    pub fn round_under_way(&self) -> bool {
        self.s.round_under_way()
    }

    /// Hands the edits since the last step to the run now (one exact search; the colonies
    /// take the changed map) and returns the change's record, or `null` when no run is on or
    /// nothing changed. Throws (`kind` `"unreachable"`), changing nothing, when the edits
    /// cut the goal off: the run then waits for an edit that joins them again.
    #[wasm_bindgen(js_name = applyEdits, unchecked_return_type = "EditRecord | null")]
    pub fn apply_edits(&mut self) -> Result<JsValue, JsValue> {
        let r = self.s.apply_edits().map_err(throw)?;
        Ok(r.map_or(JsValue::NULL, |r| edit_object(r).into()))
    }

    /// Every board's stats of the run's last iteration, in `boards()` order (empty before
    /// the first).
    #[wasm_bindgen(js_name = lastStats, unchecked_return_type = "StepStats[]")]
    pub fn last_stats(&self) -> Array {
        self.s.last_stats().iter().map(stats_object).collect()
    }

    /// The current run as a run report, JSON text (`runreport`): its first map, endpoints
    /// and parameters as a share link, the changes during it, every iteration's stats per
    /// board and each board's best path. Throws (`kind` `"report"`) without a run.
    #[wasm_bindgen(js_name = runReport)]
    pub fn run_report(&self) -> Result<String, JsValue> {
        Ok(self.s.run_report().map_err(throw)?.to_json())
    }

    /// The largest run report `openReport` reads, in bytes (`runreport::MAX_REPORT_BYTES`).
    #[wasm_bindgen(js_name = maxReportBytes)]
    pub fn max_report_bytes() -> u32 {
        crate::session::report::MAX_REPORT_BYTES as u32
    }

    /// Opens a run report: reads it, runs it again from its first state with its changes,
    /// and on success takes that session's place (map, endpoints, parameters, boards, the
    /// run at its last iteration). Returns `{iterations, events, reproduced, difference}`:
    /// `reproduced` when every iteration's stats and each best path are the report's,
    /// else `difference` says where they first differ. A bad report throws (`kind`
    /// `"report"`, with `line` for malformed JSON) and changes nothing.
    #[wasm_bindgen(js_name = openReport, unchecked_return_type = "ReportCheck")]
    pub fn open_report(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
    ) -> Result<Object, JsValue> {
        let text = str_arg(&text, "text")?;
        let report = RunReport::parse(&text).map_err(throw)?;
        let (replayed, difference) = report.verify().map_err(throw)?;
        self.s = replayed;
        let o = Object::new();
        set(&o, "iterations", report.iterations.len() as u32);
        set(&o, "events", report.events.len() as u32);
        set(&o, "reproduced", difference.is_none());
        set(
            &o,
            "difference",
            difference.map_or(JsValue::NULL, |d| JsValue::from_str(&d)),
        );
        Ok(o)
    }

    /// The changes the current run took on, with each board's recovery.
    #[wasm_bindgen(unchecked_return_type = "EditRecord[]")]
    pub fn edits(&self) -> Array {
        self.s.edits().iter().map(edit_object).collect()
    }

    /// `n` iterations (1..=100000); the stats of the last.
    #[wasm_bindgen(js_name = stepMany, unchecked_return_type = "StepStats")]
    pub fn step_many(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] n: JsValue,
    ) -> Result<Object, JsValue> {
        let n = int_arg(&n, "n", 1, MAX_STEP_MANY)?;
        Ok(stats_object(&self.s.step_many(n).map_err(throw)?))
    }

    /// Iterations run since the last reset (0 without a colony).
    #[wasm_bindgen(getter)]
    pub fn iteration(&self) -> u32 {
        self.s.iteration()
    }

    /// Whether a colony exists: after `reset` or `step`, until a new map or new parameters
    /// (painting and moving the endpoints keep it; it takes the change at its next step).
    #[wasm_bindgen(getter, js_name = hasColony)]
    pub fn has_colony(&self) -> bool {
        self.s.colony().is_some()
    }

    /// View: cells, 0 free and 1 blocked, row-major.
    pub fn cells(&self) -> Uint8Array {
        // SAFETY: the view aliases the grid; it is read by JS before the next call that
        // changes the planner (which may move or grow memory), as documented.
        unsafe { Uint8Array::view(self.s.grid().cells()) }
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

    /// View: pheromone per cell of board `board` (a name of `boards()` or an index;
    /// undefined: the last board); empty without a run.
    pub fn pheromone(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "BoardName | number")] board: JsValue,
    ) -> Result<Float32Array, JsValue> {
        let v: &[f32] = self.colony_of(&board)?.map_or(&[], |c| c.pheromone());
        Ok(unsafe { Float32Array::view(v) })
    }

    /// The any-angle smoothed form of `path` (cell indices, e.g. `bestPath()` or a JPS
    /// path) under the current rule: `{length, waypoints}`, waypoints at cell centres
    /// (`smooth::smooth`); `null` on a map with cell costs, where a straight line's cost
    /// across terrain is not defined here. Throws on an index outside the map.
    #[wasm_bindgen(js_name = smoothPath, unchecked_return_type = "Smoothed | null")]
    pub fn smooth_path(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Uint32Array")] path: JsValue,
    ) -> Result<JsValue, JsValue> {
        if !path.is_instance_of::<Uint32Array>() {
            return Err(bad_arg(
                "path",
                format!(
                    "path must be a Uint32Array of cells, got {}",
                    describe(&path)
                ),
            ));
        }
        let cells = Uint32Array::from(path).to_vec();
        let grid = self.s.grid();
        if let Some(&c) = cells.iter().find(|&&c| c as usize >= grid.len()) {
            return Err(bad_arg(
                "path",
                format!(
                    "cell {c} is outside the {}x{} map",
                    grid.width(),
                    grid.height()
                ),
            ));
        }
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

/// Explain a move: the last iteration's ants replayed move by move through the
/// colony's own walk (`crate::colony::explain`). The page's explain panel calls these.
#[wasm_bindgen]
impl Planner {
    /// Move `move` (from 0) of ant `ant` of the last iteration: the cell, every candidate
    /// with `tauAlpha`, `etaBeta`, `turn`, `weight` and `p`, the draw and the pick, or the
    /// back step or end of the walk. Throws for an ant or a move that does not exist.
    /// One call replays the ant from its start, so "next move" is `move + 1`. `board` as
    /// in `antPaths` (undefined: the last board).
    #[wasm_bindgen(js_name = explainMove, unchecked_return_type = "ExplainedMove")]
    pub fn explain_move(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] ant: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] index: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "BoardName | number")] board: JsValue,
    ) -> Result<Object, JsValue> {
        explain_move_object(self.colony_of(&board)?, &ant, &index)
    }

    /// The last move ant `ant` made on cell (x, y): on a cell of its drawn path, the choice
    /// that led on along it (on the last cell, how the walk ended); `null` when the ant was
    /// never there. Throws for an ant that does not exist. `board` as in `explainMove`.
    #[wasm_bindgen(js_name = explainAt, unchecked_return_type = "ExplainedMove | null")]
    pub fn explain_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] ant: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "BoardName | number")] board: JsValue,
    ) -> Result<JsValue, JsValue> {
        let (x, y) = self.xy(&x, &y)?;
        let cell = self.s.grid().index(x, y);
        explain_at_object(self.colony_of(&board)?, &ant, cell)
    }

    /// The choice rule of the colony's ants with its values: `{heuristic, alpha, beta,
    /// turnWeight, etaGoal, rule, deadEnd, moveBudget, maxBacktracks, text}`. Throws when
    /// no run is on. `board` as in `explainMove`: in a comparison the classic board's rule
    /// differs from JPIACO's.
    #[wasm_bindgen(js_name = explainFormula, unchecked_return_type = "ExplainFormula")]
    pub fn explain_formula(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "BoardName | number")] board: JsValue,
    ) -> Result<Object, JsValue> {
        let colony = explained_colony(self.colony_of(&board)?)?;
        Ok(formula_object(&explain::formula(colony)))
    }
}

/// The colony whose ants are explained; refused when there is none.
fn explained_colony(colony: Option<&Colony>) -> Result<&Colony, JsValue> {
    colony.ok_or_else(|| {
        bad_arg(
            "ant",
            "no ants to explain: run an iteration first (its ants are explained)",
        )
    })
}

/// `explainMove` on a colony (the per-board API calls this with its board's colony).
fn explain_move_object(
    colony: Option<&Colony>,
    ant: &JsValue,
    index: &JsValue,
) -> Result<Object, JsValue> {
    let colony = explained_colony(colony)?;
    let ant = int_arg(ant, "ant", 0, u32::MAX)?;
    let index = int_arg(index, "move", 0, u32::MAX)?;
    let m = explain::explain_move(colony, ant, index).map_err(throw)?;
    Ok(move_object(&m))
}

/// `explainAt` on a colony, for the cell index `cell`.
fn explain_at_object(
    colony: Option<&Colony>,
    ant: &JsValue,
    cell: u32,
) -> Result<JsValue, JsValue> {
    let colony = explained_colony(colony)?;
    let ant = int_arg(ant, "ant", 0, u32::MAX)?;
    let m = explain::explain_at(colony, ant, cell).map_err(throw)?;
    Ok(m.map_or(JsValue::NULL, |m| move_object(&m).into()))
}

/// The entries of a parameters object (`setParams`, `describeParams`) as named values; a
/// value that is no number, word, switch or null is refused naming its field.
fn param_fields(params: &JsValue, call: &str) -> Result<Vec<(String, Value)>, JsValue> {
    if !params.is_object() || Array::is_array(params) {
        return Err(bad_arg(
            "params",
            format!(
                "{call} takes an object of parameters, got {}",
                describe(params)
            ),
        ));
    }
    let obj: &Object = params.unchecked_ref();
    let mut fields = Vec::new();
    for entry in Object::entries(obj).iter() {
        let pair: Array = entry.unchecked_into();
        let key = pair.get(0).as_string().unwrap_or_default();
        let v = pair.get(1);
        let value = if let Some(b) = v.as_bool() {
            Value::Bool(b)
        } else if let Some(n) = v.as_f64() {
            Value::Num(n)
        } else if let Some(s) = v.as_string() {
            Value::Str(s)
        } else if v.is_null() {
            Value::Null
        } else {
            // A known parameter is the field at fault; an unknown one is named in words.
            let (field, which) = match crate::colony::params::spec_of(&key) {
                Some(spec) => (spec.name, String::new()),
                None => ("params", format!("{key:?} ")),
            };
            return Err(throw(ParamError::new(
                field,
                format!(
                    "{which}must be a number, string or boolean, got {}",
                    describe(&v)
                ),
            )));
        };
        fields.push((key, value));
    }
    Ok(fields)
}
