//! The explain panel: the last iteration's ants replayed move by move, and their rule.
//!
//! The choice rule comes with its values.

use js_sys::Object;
use wasm_bindgen::prelude::*;

use super::args::{bad_arg, int_arg, throw};
use super::objects::{formula_object, move_object};
use super::Planner;
use crate::colony::explain;
use crate::colony::Colony;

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
