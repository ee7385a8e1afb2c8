//! Run reports, the boards' Table 2 and lessons' verdicts, as the page asks for them.
//!
//! A run's report written, opened, merged and split; the boards' Table 2; a lesson's
//! claims decided on a run.

use js_sys::{Array, Object};
use wasm_bindgen::prelude::*;

use super::args::{bad_arg, int_arg, str_arg, throw};
use super::objects::{lesson_object, set, verdict_object};
use super::Planner;
use crate::experiment::{compare, CompareJson, Timings};
use crate::session::report::RunReport;
use crate::session::Boards;

/// Most seeds per row of `compareBoards` (a page's Table 2 is a few seeds; the CLI runs more).
const MAX_TABLE_SEEDS: u32 = 100;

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

#[wasm_bindgen]
impl Planner {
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

    /// The current run as a run report, JSON text (`session::report`): its first map, endpoints
    /// and parameters as a share link, the changes during it, every iteration's stats per
    /// board and each board's best path. Throws (`kind` `"report"`) without a run.
    #[wasm_bindgen(js_name = runReport)]
    pub fn run_report(&self) -> Result<String, JsValue> {
        Ok(self.s.run_report().map_err(throw)?.to_json())
    }

    /// The largest run report `openReport` reads, in bytes
    /// (`session::report::MAX_REPORT_BYTES`).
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
}
