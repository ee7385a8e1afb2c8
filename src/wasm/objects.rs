//! The plain JavaScript objects the API returns, as [`super::types`] declares them.
//!
//! Stats, search results, explained moves, edit records and parameters, built field by field.

use js_sys::{Array, Object, Reflect, Uint32Array};
use wasm_bindgen::prelude::*;

use crate::colony::params::{Params, Value};
use crate::colony::StepStats;
use crate::colony::{explain, mathml};
use crate::experiment::lesson::Verdict;
use crate::formats::lesson::{Claim, Lesson, StepClaim};
use crate::grid::metrics::PathMetrics;
use crate::search::SearchResult;
use crate::session::EditRecord;

pub(super) fn set(obj: &Object, key: &str, v: impl Into<JsValue>) {
    // Setting a plain property on a fresh Object cannot fail.
    let _ = Reflect::set(obj, &JsValue::from_str(key), &v.into());
}

/// A parameter value as JavaScript sees it.
pub(super) fn js_value(v: Value) -> JsValue {
    match v {
        Value::Num(n) => JsValue::from_f64(n),
        Value::Str(s) => JsValue::from_str(&s),
        Value::Bool(b) => JsValue::from_bool(b),
        Value::Null => JsValue::NULL,
    }
}

pub(super) fn opt_num(v: Option<f64>) -> JsValue {
    v.map_or(JsValue::NULL, JsValue::from_f64)
}

/// The JavaScript object of an edit record.
pub(super) fn edit_object(r: &EditRecord) -> Object {
    let o = Object::new();
    set(&o, "iteration", r.iteration);
    set(&o, "optimal", r.optimal);
    let rec: Array = r
        .recovery
        .iter()
        .map(|k| opt_num(k.map(f64::from)))
        .collect();
    set(&o, "recovery", rec);
    o
}

pub(super) fn params_object(p: &Params) -> Object {
    let o = Object::new();
    for (k, v) in p.fields() {
        set(&o, k, js_value(v));
    }
    o
}

pub(super) fn opt_u32(v: Option<u32>) -> JsValue {
    opt_num(v.map(f64::from))
}

/// An `ExplainedMove`.
pub(super) fn move_object(m: &explain::Move) -> Object {
    let o = Object::new();
    set(&o, "ant", m.ant);
    set(&o, "index", m.index);
    set(&o, "kind", m.kind.name());
    let cause = match m.kind {
        explain::MoveKind::DeadEnd(c) => JsValue::from_str(c.name()),
        _ => JsValue::NULL,
    };
    set(&o, "deadEnd", cause);
    set(&o, "cell", m.cell);
    set(&o, "x", m.x);
    set(&o, "y", m.y);
    set(&o, "heading", opt_u32(m.heading.map(u32::from)));
    set(&o, "backSteps", m.back_steps);
    set(&o, "path", Uint32Array::from(&m.path[..]));
    let candidates: Array = m
        .candidates
        .iter()
        .map(|c| {
            let co = Object::new();
            set(&co, "cell", c.cell);
            set(&co, "x", c.x);
            set(&co, "y", c.y);
            set(&co, "heading", c.heading);
            set(&co, "cost", c.cost);
            set(&co, "stepCost", c.step_cost);
            set(&co, "tau", c.tau);
            set(&co, "tauAlpha", c.tau_alpha);
            set(&co, "etaBeta", c.eta_beta);
            set(&co, "headingChange", opt_u32(c.heading_change));
            set(&co, "turn", opt_u32(c.turn));
            set(&co, "regret", opt_num(c.regret));
            set(&co, "weight", c.weight);
            set(&co, "p", c.p);
            set(&co, "picked", c.picked);
            JsValue::from(co)
        })
        .collect();
    set(&o, "candidates", candidates);
    let draw = m.draw.map_or(JsValue::NULL, |d| {
        let dobj = Object::new();
        set(&dobj, "r", d.r);
        set(&dobj, "target", d.target);
        set(&dobj, "total", d.total);
        set(&dobj, "uniform", d.uniform);
        set(&dobj, "pick", d.pick as u32);
        dobj.into()
    });
    set(&o, "draw", draw);
    set(&o, "next", opt_u32(m.next));
    set(&o, "last", m.kind.is_last());
    let notes: Array = m.notes.iter().map(|n| JsValue::from_str(n)).collect();
    set(&o, "notes", notes);
    o
}

/// An `ExplainFormula`.
/// A MathML tree for the page to build elements from: an element is `[tag, ...children]`,
/// a text a string (no markup to parse).
fn math_js(n: &mathml::Node) -> JsValue {
    match n {
        mathml::Node::Text(t) => JsValue::from_str(t),
        mathml::Node::El(tag, kids) => {
            let a = Array::of1(&JsValue::from_str(tag));
            for k in kids {
                a.push(&math_js(k));
            }
            a.into()
        }
    }
}

pub(super) fn formula_object(f: &explain::Formula) -> Object {
    let o = Object::new();
    set(&o, "heuristic", f.heuristic.name());
    set(&o, "alpha", f.alpha);
    set(&o, "beta", f.beta);
    set(&o, "turnWeight", f.turn_weight);
    set(&o, "etaGoal", f.eta_goal);
    set(&o, "rule", f.rule.name());
    set(&o, "deadEnd", f.dead_end.name());
    set(&o, "moveBudget", f.move_budget);
    set(&o, "maxBacktracks", opt_u32(f.max_backtracks));
    set(&o, "text", f.text.as_str());
    let blocks: Array = mathml::formula(f).iter().map(math_js).collect();
    set(&o, "mathml", blocks);
    let terms: Array = f
        .terms
        .iter()
        .map(|(term, meaning)| {
            let t = Object::new();
            set(&t, "term", *term);
            let m = mathml::term(term);
            set(&t, "mathml", m.as_ref().map_or(JsValue::NULL, math_js));
            set(&t, "meaning", *meaning);
            JsValue::from(t)
        })
        .collect();
    set(&o, "terms", terms);
    o
}

pub(super) fn metrics_into(o: &Object, m: &PathMetrics) {
    set(o, "length", m.length);
    set(o, "turns", m.turns);
    set(o, "totalTurnDeg", m.total_turn_deg);
    set(o, "maxTurnDeg", m.max_turn_deg);
}

pub(super) fn search_object(r: &SearchResult) -> Object {
    let o = Object::new();
    set(&o, "found", r.found);
    metrics_into(&o, &r.metrics);
    set(&o, "path", Uint32Array::from(&r.path[..]));
    set(&o, "jumpPoints", Uint32Array::from(&r.jump_points[..]));
    set(&o, "generated", Uint32Array::from(&r.generated[..]));
    set(&o, "expanded", r.expanded);
    o
}

pub(super) fn stats_object(s: &StepStats) -> Object {
    let o = Object::new();
    set(&o, "iteration", s.iteration);
    set(&o, "arrived", s.arrived);
    set(&o, "lost", s.lost);
    set(&o, "iterBest", opt_num(s.iter_best));
    set(&o, "iterMean", opt_num(s.iter_mean));
    set(&o, "iterWorst", opt_num(s.iter_worst));
    set(&o, "bestLength", opt_num(s.best.map(|m| m.length)));
    set(&o, "bestTurns", opt_num(s.best.map(|m| m.turns as f64)));
    set(
        &o,
        "bestTotalTurnDeg",
        opt_num(s.best.map(|m| m.total_turn_deg as f64)),
    );
    set(
        &o,
        "bestMaxTurnDeg",
        opt_num(s.best.map(|m| m.max_turn_deg as f64)),
    );
    set(&o, "improved", s.improved);
    set(&o, "pau", s.pau);
    set(&o, "tauMin", s.tau_min);
    set(&o, "tauMax", s.tau_max);
    set(
        &o,
        "stabilizedAt",
        opt_num(s.stabilized_at.map(|k| k as f64)),
    );
    o
}

/// A `Lesson`.
pub(super) fn lesson_object(l: &Lesson) -> Object {
    let o = Object::new();
    set(&o, "title", l.title.as_str());
    let steps: Array = l
        .steps
        .iter()
        .map(|s| {
            let step = Object::new();
            set(&step, "title", s.title.as_str());
            set(&step, "text", s.text.as_str());
            let map = Object::new();
            set(&map, "preset", s.map.preset.as_str());
            set(&map, "width", opt_num(s.map.width.map(f64::from)));
            set(&map, "height", opt_num(s.map.height.map(f64::from)));
            set(&map, "density", opt_num(s.map.density));
            set(&map, "seed", opt_num(s.map.seed.map(|v| v as f64)));
            set(&step, "map", map);
            set(&step, "preset", s.preset.as_str());
            set(&step, "params", params_object(&s.params));
            set(&step, "events", s.events_text.as_str());
            set(&step, "eventCount", s.events.len() as u32);
            let mut at: Vec<u32> = s.events.iter().map(|e| e.iteration).collect();
            at.dedup();
            set(&step, "eventIterations", Uint32Array::from(&at[..]));
            let claims: Array = s
                .claims
                .iter()
                .map(|c| JsValue::from(claim_object(c)))
                .collect();
            set(&step, "claims", claims);
            JsValue::from(step)
        })
        .collect();
    set(&o, "steps", steps);
    o
}

/// A lesson step's claim: `{kind, board, text}` and its own fields (`by`, `after`, `ratio`,
/// `within`).
fn claim_object(c: &StepClaim) -> Object {
    let o = Object::new();
    set(&o, "kind", c.claim.kind());
    set(&o, "board", c.claim.board());
    set(&o, "text", c.text.as_str());
    match &c.claim {
        Claim::ReachesOptimum { by, .. } => set(&o, "by", *by),
        Claim::BestWithin { after, ratio, .. } | Claim::BestAbove { after, ratio, .. } => {
            set(&o, "after", *after);
            set(&o, "ratio", *ratio);
        }
        Claim::Recovers { within, .. } => set(&o, "within", *within),
        Claim::StabilizesEarlier { .. } | Claim::FewerTurns { .. } => {}
    }
    o
}

/// A claim's `Verdict` on a run.
pub(super) fn verdict_object(v: &Verdict) -> Object {
    let o = Object::new();
    set(&o, "holds", v.holds);
    set(&o, "value", opt_num(v.value));
    set(&o, "measured", v.measured.as_str());
    o
}
