//! Lessons: a guided sequence of runs a teacher steps through in class, as one JSON file.
//!
//! Each step names a map (a page preset and its size), a switch preset ([`PRESETS`]) with
//! parameters over it, what to watch in two or three sentences, optionally a change
//! script run during it (a wall dropped at an iteration), and optionally its claims: what
//! the text says the boards will show, as data ([`Claim`]), which the page and `jpiaco
//! lesson check` decide from the run ([`crate::experiment::lesson`]). Reading is all or
//! nothing: a bad field is refused with an error naming the step and the field, so a
//! teacher's own lesson either loads whole or says what to fix.
//!
//! ```json
//! {"format": "jpiaco-lesson", "version": 1, "title": "The paper, one improvement at a time",
//!  "steps": [{"title": "Classic ACO alone", "text": "...", "map": {"preset": "classic20"},
//!             "preset": "classic", "params": {"iterations": 60},
//!             "claims": [{"kind": "bestAbove", "board": "jpiaco", "after": 60, "ratio": 1.02}]}]}
//! ```

use serde::Deserialize;

use crate::colony::params::{Params, Value};
use crate::colony::{comparison, describe, preset, PRESETS};
use crate::error::Error;
use crate::formats::script::{parse_events, Event};
use crate::grid::metrics::RECOVERY_FACTOR;
use crate::grid::presets::{map_preset, DEFAULT_DENSITY, DEFAULT_SIDE};

/// The `format` field of every lesson.
pub const LESSON_FORMAT: &str = "jpiaco-lesson";
/// The lesson version this build reads.
pub const LESSON_VERSION: u32 = 1;
/// The largest lesson text accepted.
pub const MAX_LESSON_BYTES: usize = 1024 * 1024;
/// The most steps a lesson has.
pub const MAX_STEPS: usize = 50;
/// The longest title or text of a step, in characters.
pub const MAX_TEXT_CHARS: usize = 2000;
/// The map sides a lesson may ask for (the page's map form's range).
pub const MAP_SIDES: std::ops::RangeInclusive<u32> = 10..=512;

/// The map of a step, as the page's map form loads it: a preset name, and for the
/// generated presets the size, wall density and seed.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LessonMap {
    /// A preset of the page (`classic20`, `arena`, `empty`, `random`, `blocks`, `rooms`,
    /// `maze`); the page refuses a name it does not offer.
    pub preset: String,
    /// Width of a generated map.
    pub width: Option<u32>,
    /// Height of a generated map.
    pub height: Option<u32>,
    /// Wall share of the random and block presets, in [0, 0.6].
    pub density: Option<f64>,
    /// Seed of a generated map.
    pub seed: Option<u64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LessonFile {
    // Checked on the raw JSON first (a lesson of another version is named as such); kept
    // here so `deny_unknown_fields` admits them.
    #[allow(dead_code)]
    format: String,
    #[allow(dead_code)]
    version: u32,
    title: String,
    steps: Vec<StepFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StepFile {
    title: String,
    text: String,
    map: LessonMap,
    preset: String,
    #[serde(default)]
    params: serde_json::Map<String, serde_json::Value>,
    #[serde(default)]
    events: String,
    #[serde(default)]
    claims: Vec<Claim>,
}

/// The two boards a claim can name, as the comparison names them (the left board runs
/// the classic colony of the step's settings, the right one the step's colony).
pub const CLAIM_BOARDS: [&str; 2] = ["aco", "jpiaco"];

fn right_board() -> String {
    CLAIM_BOARDS[1].to_string()
}

/// What a step says its run will show, as data: the page shows it under the step's text
/// and, after the run, whether it held; `jpiaco lesson check` runs it over seeds. Every
/// length is measured against L, the optimal length of the map at that iteration (it
/// changes when a scripted wall falls). `board` is `"aco"` (left) or `"jpiaco"` (right,
/// the default).
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(tag = "kind", rename_all = "camelCase", deny_unknown_fields)]
pub enum Claim {
    /// The board's best reaches L by iteration `by`.
    #[serde(rename_all = "camelCase")]
    ReachesOptimum {
        #[serde(default = "right_board")]
        /// The board (`"aco"` left, `"jpiaco"` right).
        board: String,
        /// The last iteration it may reach L at.
        by: u32,
    },
    /// After `after` iterations the board's best is at most `ratio` x L.
    BestWithin {
        #[serde(default = "right_board")]
        /// The board (`"aco"` left, `"jpiaco"` right).
        board: String,
        /// The iteration whose best is measured.
        after: u32,
        /// The bound on best / L.
        ratio: f64,
    },
    /// After `after` iterations the board's best is above `ratio` x L (it is not there yet).
    BestAbove {
        #[serde(default = "right_board")]
        /// The board (`"aco"` left, `"jpiaco"` right).
        board: String,
        /// The iteration whose best is measured.
        after: u32,
        /// The bound on best / L.
        ratio: f64,
    },
    /// The board's best stabilizes (its last improvement, the page's "Stabilized at")
    /// at an earlier iteration than the same board's in the step before, run with the same
    /// seed.
    StabilizesEarlier {
        #[serde(default = "right_board")]
        /// The board (`"aco"` left, `"jpiaco"` right).
        board: String,
    },
    /// At the end of the run the board's best path has fewer turns than the other board's.
    FewerTurns {
        #[serde(default = "right_board")]
        /// The board (`"aco"` left, `"jpiaco"` right).
        board: String,
    },
    /// After each scripted change the board's best is back within [`RECOVERY_FACTOR`] of
    /// the new L within `within` iterations (the page's "Recovered after an edit").
    Recovers {
        #[serde(default = "right_board")]
        /// The board (`"aco"` left, `"jpiaco"` right).
        board: String,
        /// The most iterations after each change it may take.
        within: u32,
    },
}

/// A claim with its sentence for the class (from its data and the colonies the step runs).
#[derive(Clone, Debug, PartialEq)]
pub struct StepClaim {
    /// The claim.
    pub claim: Claim,
    /// What it says, in words.
    pub text: String,
}

impl Claim {
    /// Its `kind` as the file spells it.
    pub fn kind(&self) -> &'static str {
        match self {
            Claim::ReachesOptimum { .. } => "reachesOptimum",
            Claim::BestWithin { .. } => "bestWithin",
            Claim::BestAbove { .. } => "bestAbove",
            Claim::StabilizesEarlier { .. } => "stabilizesEarlier",
            Claim::FewerTurns { .. } => "fewerTurns",
            Claim::Recovers { .. } => "recovers",
        }
    }

    /// The board it names.
    pub fn board(&self) -> &str {
        match self {
            Claim::ReachesOptimum { board, .. }
            | Claim::BestWithin { board, .. }
            | Claim::BestAbove { board, .. }
            | Claim::StabilizesEarlier { board }
            | Claim::FewerTurns { board }
            | Claim::Recovers { board, .. } => board,
        }
    }

    /// The board's index in the comparison (0 left, 1 right).
    pub fn board_index(&self) -> usize {
        CLAIM_BOARDS
            .iter()
            .position(|b| *b == self.board())
            .expect("a checked claim names a board")
    }

    /// Refuses what cannot be measured in step `index` (0-based) with `params` and
    /// `events`.
    fn check(&self, index: usize, params: &Params, events: &[Event]) -> Result<(), String> {
        let kind = self.kind();
        if !CLAIM_BOARDS.contains(&self.board()) {
            return Err(format!(
                "{kind}: board must be \"aco\" or \"jpiaco\", got {:?}",
                self.board()
            ));
        }
        let n = params.iterations;
        let iteration = |name: &str, k: u32| {
            if (1..=n).contains(&k) {
                Ok(())
            } else {
                Err(format!(
                    "{kind}: {name} must be an iteration of the step, 1 to {n}, got {k}"
                ))
            }
        };
        match self {
            Claim::ReachesOptimum { by, .. } => iteration("by", *by),
            Claim::BestWithin { after, ratio, .. } | Claim::BestAbove { after, ratio, .. } => {
                iteration("after", *after)?;
                if ratio.is_finite() && *ratio >= 1.0 {
                    Ok(())
                } else {
                    Err(format!("{kind}: ratio must be a number >= 1, got {ratio}"))
                }
            }
            Claim::StabilizesEarlier { .. } if index == 0 => {
                Err(format!("{kind}: the first step has no step before"))
            }
            Claim::StabilizesEarlier { .. } | Claim::FewerTurns { .. } => Ok(()),
            Claim::Recovers { within, .. } => {
                if events.is_empty() {
                    return Err(format!("{kind}: the step has no scripted change"));
                }
                iteration("within", *within)
            }
        }
    }

    /// The claim in words, each board named by the colony it runs in the step.
    pub fn describe(&self, params: &Params) -> String {
        let boards = comparison(params);
        let name = |b: usize| {
            let side = if b == 0 { "left" } else { "right" };
            format!("{} ({side} board)", describe(&boards[b].params))
        };
        let who = name(self.board_index());
        match self {
            Claim::ReachesOptimum { by, .. } => {
                format!("{who} reaches the optimal length L by iteration {by}.")
            }
            Claim::BestWithin { after, ratio, .. } => {
                format!("After {after} iterations, {who} is at most {ratio} × L.")
            }
            Claim::BestAbove { after, ratio, .. } => {
                format!("After {after} iterations, {who} is still above {ratio} × L.")
            }
            Claim::StabilizesEarlier { .. } => {
                format!("{who} stabilizes earlier than in the step before.")
            }
            Claim::FewerTurns { .. } => format!(
                "At the end, the best path of {who} has fewer turns than that of {}.",
                name(1 - self.board_index())
            ),
            Claim::Recovers { within, .. } => format!(
                "{who} is back within {:.0}% of the new L within {within} iterations of the scripted change.",
                (RECOVERY_FACTOR - 1.0) * 100.0
            ),
        }
    }
}

/// One step of a lesson, checked: its parameters whole, its change script parsed.
#[derive(Clone, Debug, PartialEq)]
pub struct LessonStep {
    /// The step's heading.
    pub title: String,
    /// What to watch and why, for the class to read.
    pub text: String,
    /// The map the step loads.
    pub map: LessonMap,
    /// The switch preset the step starts from.
    pub preset: String,
    /// Every parameter of the run: the preset on the defaults, then the step's own.
    pub params: Params,
    /// The change script run during the step (`ITER block X0,Y0 X1,Y1`, ...), as written.
    pub events_text: String,
    /// That script, parsed.
    pub events: Vec<Event>,
    /// What the step says its run will show (none: it says nothing checkable).
    pub claims: Vec<StepClaim>,
}

/// A lesson, checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Lesson {
    /// Its title.
    pub title: String,
    /// Its steps, in order (at least one).
    pub steps: Vec<LessonStep>,
}

/// The lesson refusal: what is wrong, where.
fn bad(message: impl Into<String>) -> Error {
    Error::argument("lesson", message)
}

/// A JSON value as a parameter value (numbers, words, switches, `null` for auto).
fn param_value(v: &serde_json::Value) -> Option<Value> {
    Some(match v {
        serde_json::Value::Number(n) => Value::Num(n.as_f64()?),
        serde_json::Value::String(s) => Value::Str(s.clone()),
        serde_json::Value::Bool(b) => Value::Bool(*b),
        serde_json::Value::Null => Value::Null,
        _ => return None,
    })
}

impl LessonMap {
    /// The map checked, with the size and wall share of a generated preset filled in
    /// ([`DEFAULT_SIDE`], [`DEFAULT_DENSITY`]) where the step leaves them out, so the
    /// page and the CLI load the same map. A step with claims on a generated map must
    /// name its seed (else each run would draw another map).
    fn filled(&self, claimed: bool) -> Result<LessonMap, String> {
        self.check()?;
        let preset = map_preset(&self.preset).map_err(|e| format!("map.preset: {e}"))?;
        if !preset.sized {
            return Ok(self.clone());
        }
        if claimed && preset.seeded && self.seed.is_none() {
            return Err(format!(
                "map.seed: a step with claims on the generated preset {:?} must name its map's seed",
                self.preset
            ));
        }
        Ok(LessonMap {
            width: self.width.or(Some(DEFAULT_SIDE)),
            height: self.height.or(Some(DEFAULT_SIDE)),
            density: self.density.or(Some(DEFAULT_DENSITY)),
            ..self.clone()
        })
    }

    fn check(&self) -> Result<(), String> {
        for (name, side) in [("width", self.width), ("height", self.height)] {
            if side.is_some_and(|s| !MAP_SIDES.contains(&s)) {
                return Err(format!(
                    "map.{name} must be in {}..={}, got {}",
                    MAP_SIDES.start(),
                    MAP_SIDES.end(),
                    side.unwrap_or(0)
                ));
            }
        }
        if let Some(d) = self.density.filter(|d| !(0.0..=0.6).contains(d)) {
            return Err(format!("map.density must be in [0, 0.6], got {d}"));
        }
        if self.preset.is_empty() {
            return Err("map.preset must name a map preset".into());
        }
        Ok(())
    }
}

/// Reads a lesson: all of it, or an error naming the step (1-based, with its title) and
/// the field at fault.
pub fn parse_lesson(text: &str) -> Result<Lesson, Error> {
    if text.len() > MAX_LESSON_BYTES {
        return Err(bad(format!(
            "the lesson is {} bytes; the largest accepted is {MAX_LESSON_BYTES}",
            text.len()
        )));
    }
    let head: serde_json::Value =
        serde_json::from_str(text).map_err(|e| bad(format!("not valid JSON: {e}")))?;
    if head.get("format").and_then(|f| f.as_str()) != Some(LESSON_FORMAT) {
        return Err(bad(format!(
            "not a lesson: \"format\" must be \"{LESSON_FORMAT}\""
        )));
    }
    match head.get("version").and_then(|v| v.as_u64()) {
        Some(v) if v == LESSON_VERSION as u64 => {}
        _ => {
            return Err(bad(format!(
                "\"version\" must be {LESSON_VERSION}, the version this build reads"
            )))
        }
    }
    let file: LessonFile = serde_json::from_value(head).map_err(|e| bad(e.to_string()))?;
    if file.steps.is_empty() || file.steps.len() > MAX_STEPS {
        return Err(bad(format!(
            "\"steps\" must hold 1 to {MAX_STEPS} steps, got {}",
            file.steps.len()
        )));
    }
    let steps = file
        .steps
        .into_iter()
        .enumerate()
        .map(|(k, s)| {
            let at = |m: String| bad(format!("step {} ({:?}): {m}", k + 1, s.title));
            check_step(k, &s).map_err(at)
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Lesson {
        title: file.title,
        steps,
    })
}

fn check_step(index: usize, s: &StepFile) -> Result<LessonStep, String> {
    for (name, t) in [("title", &s.title), ("text", &s.text)] {
        if t.trim().is_empty() || t.chars().count() > MAX_TEXT_CHARS {
            return Err(format!("{name} must hold 1 to {MAX_TEXT_CHARS} characters"));
        }
    }
    let map = s.map.filled(!s.claims.is_empty())?;
    let base = preset(&s.preset, &Params::default()).ok_or_else(|| {
        let names: Vec<String> = PRESETS.iter().map(|p| format!("{:?}", p.name)).collect();
        format!(
            "preset must be one of {}, got {:?}",
            names.join(", "),
            s.preset
        )
    })?;
    let mut fields = Vec::with_capacity(s.params.len());
    for (k, v) in &s.params {
        let v = param_value(v)
            .ok_or_else(|| format!("params.{k}: must be a number, a word, true/false or null"))?;
        fields.push((k.as_str(), v));
    }
    let params = base.with_fields(fields).map_err(|e| match e.field {
        "params" => format!("params: {}", e.message),
        _ => format!("params.{e}"),
    })?;
    let events = parse_events(&s.events).map_err(|e| format!("events: {e}"))?;
    if let Some(e) = events.iter().find(|e| e.iteration > params.iterations) {
        return Err(format!(
            "events: line {}: iteration {} is after the step's last ({})",
            e.line, e.iteration, params.iterations
        ));
    }
    let claims = s
        .claims
        .iter()
        .enumerate()
        .map(|(n, c)| {
            c.check(index, &params, &events)
                .map_err(|m| format!("claims[{n}]: {m}"))?;
            Ok(StepClaim {
                claim: c.clone(),
                text: c.describe(&params),
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    Ok(LessonStep {
        title: s.title.clone(),
        text: s.text.clone(),
        map,
        preset: s.preset.clone(),
        params,
        events_text: s.events.clone(),
        events,
        claims,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lesson(step: &str) -> String {
        format!(
            r#"{{"format": "jpiaco-lesson", "version": 1, "title": "t", "steps": [
                {{"title": "one", "text": "Watch.", "map": {{"preset": "classic20"}}, "preset": "classic"}},
                {step}]}}"#
        )
    }

    #[test]
    fn the_repositorys_lesson_reads() {
        let l = parse_lesson(include_str!("../../www/lessons/paper.json")).unwrap();
        assert!(l.steps.len() >= 6, "{}", l.steps.len());
        assert!(l.steps[0].params.is_classic());
        assert!(
            l.steps.iter().any(|s| !s.events.is_empty()),
            "a wall is dropped in one step"
        );
        assert!(
            l.steps.iter().all(|s| !s.claims.is_empty()),
            "every step says what to watch as data"
        );
        // Each board is named by the colony it runs: in step 1 both run the classic colony.
        assert!(
            l.steps[0].claims[0]
                .text
                .contains("Classic ACO (right board)"),
            "{:?}",
            l.steps[0].claims
        );
    }

    #[test]
    fn a_step_is_its_preset_with_its_own_params_on_top() {
        let l = parse_lesson(&lesson(
            r#"{"title": "two", "text": "Seeded.", "map": {"preset": "random", "width": 40, "height": 40, "density": 0.25, "seed": 3},
                "preset": "classic", "params": {"jpsSeed": true, "iterations": 30}, "events": "20 block 5,0 5,8\n"}"#,
        ))
        .unwrap();
        let s = &l.steps[1];
        assert_eq!(s.params.switches_on(), vec!["jpsSeed"]);
        assert_eq!(s.params.iterations, 30);
        assert_eq!(s.events.len(), 1);
        assert_eq!(s.map.width, Some(40));
    }

    #[test]
    fn a_bad_field_is_refused_naming_its_step_and_field() {
        for (step, needle) in [
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "classic20"}, "preset": "classic", "params": {"rho": 2}}"#,
                "params.rho",
            ),
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "classic20"}, "preset": "classic", "params": {"nope": 1}}"#,
                "nope",
            ),
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "classic20"}, "preset": "fast"}"#,
                "preset must be one of",
            ),
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "classic20", "width": 5}, "preset": "classic"}"#,
                "map.width",
            ),
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "classic20"}, "preset": "classic", "events": "9 fly 1,1"}"#,
                "events: line 1",
            ),
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "classic20"}, "preset": "classic", "events": "900 free 1,1 1,1"}"#,
                "after the step's last",
            ),
            (
                r#"{"title": "two", "text": "", "map": {"preset": "classic20"}, "preset": "classic"}"#,
                "text must hold",
            ),
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "classic20"}, "preset": "classic", "colour": 1}"#,
                "unknown field `colour`",
            ),
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "classic20"}, "preset": "classic", "claims": [{"kind": "reachesOptimum", "by": 0}]}"#,
                "claims[0]: reachesOptimum: by must be an iteration of the step, 1 to 100, got 0",
            ),
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "classic20"}, "preset": "classic", "claims": [{"kind": "bestWithin", "board": "left", "after": 5, "ratio": 1.1}]}"#,
                "claims[0]: bestWithin: board must be",
            ),
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "classic20"}, "preset": "classic", "claims": [{"kind": "bestAbove", "after": 5, "ratio": 0.5}]}"#,
                "ratio must be a number >= 1",
            ),
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "classic20"}, "preset": "classic", "claims": [{"kind": "recovers", "within": 5}]}"#,
                "the step has no scripted change",
            ),
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "rooms"}, "preset": "classic", "claims": [{"kind": "fewerTurns"}]}"#,
                "must name its map's seed",
            ),
            (
                r#"{"title": "two", "text": "x", "map": {"preset": "forest"}, "preset": "classic"}"#,
                "map.preset: no map preset \"forest\"",
            ),
        ] {
            let e = parse_lesson(&lesson(step)).unwrap_err();
            let m = e.to_string();
            assert_eq!((e.kind(), e.field()), ("argument", Some("lesson")), "{m}");
            assert!(m.contains(needle), "{needle}: {m}");
            if !needle.contains("unknown field") {
                assert!(m.starts_with("step 2 (\"two\")"), "{m}");
            }
        }
        for (text, needle) in [
            ("{", "not valid JSON"),
            (r#"{"format": "x"}"#, "not a lesson"),
            (
                r#"{"format": "jpiaco-lesson", "version": 2}"#,
                "\"version\" must be 1",
            ),
            (
                r#"{"format": "jpiaco-lesson", "version": 1, "title": "t", "steps": []}"#,
                "1 to 50 steps",
            ),
        ] {
            let m = parse_lesson(text).unwrap_err().to_string();
            assert!(m.contains(needle), "{needle}: {m}");
        }
    }
}
