//! The run: started, stepped, handed edits and change scripts, and ended.
//!
//! The boards step in whole rounds or against a time budget; the run says what it has
//! reached.

use js_sys::{Array, Object, Reflect};
use wasm_bindgen::prelude::*;

use super::args::{bad_arg, int_arg, num_arg, str_arg, throw};
use super::objects::{edit_object, set, stats_object};
use super::Planner;
use crate::colony::StepStats;

/// Most iterations one `stepMany` call runs, so a call always returns promptly.
const MAX_STEP_MANY: u32 = 100_000;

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

/// The host's `performance.now()` in ms (0 where the host has none): wasm has no clock of
/// its own, and this one call is all the API needs of the host.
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

#[wasm_bindgen]
impl Planner {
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
}
