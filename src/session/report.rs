//! The run report: one JSON file from which a run is reproduced exactly.
//!
//! It says everything about a run of a session (its first
//! map, endpoints and parameters as a share link, the changes made during it, each board's
//! stats per iteration and its best path), written by the page and by `jpiaco run`, and read
//! back by both to reproduce the run exactly ([`crate::session::Session::replay_report`]).
//!
//! Reading is all or nothing: text that is too large, malformed, cut short, from another
//! format version, or whose parts disagree (a cell outside the map, an iteration out of
//! order, parameters that are not the link's) is refused with an error naming the part.

use serde::{Deserialize, Serialize};

use crate::colony::params::{Params, Value};
use crate::colony::StepStats;
use crate::error::Error;
use crate::formats::link;
use crate::formats::ros::Placement;
use crate::grid::{Grid, MAX_COST};

/// The `format` field of every report.
pub const REPORT_FORMAT: &str = "jpiaco-run-report";
/// The report version this build writes and reads.
pub const REPORT_VERSION: u32 = 1;
/// The largest report text accepted (a 512x512 map run for 10 000 iterations on two boards
/// is about 3 MB).
pub const MAX_REPORT_BYTES: usize = 16 * 1024 * 1024;

/// What one board's iteration gave, as the report keeps it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct BoardStats {
    /// Ants that reached the goal.
    pub arrived: u32,
    /// Ants that did not.
    pub lost: u32,
    /// The iteration's best arrived length.
    pub iter_best: Option<f64>,
    /// The mean arrived length.
    pub iter_mean: Option<f64>,
    /// The best length so far.
    pub best_length: Option<f64>,
    /// Turns of the best path so far.
    pub best_turns: Option<u32>,
}

impl From<&StepStats> for BoardStats {
    fn from(s: &StepStats) -> BoardStats {
        BoardStats {
            arrived: s.arrived,
            lost: s.lost,
            iter_best: s.iter_best,
            iter_mean: s.iter_mean,
            best_length: s.best.map(|m| m.length),
            best_turns: s.best.map(|m| m.turns),
        }
    }
}

/// One iteration of every board.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct IterationRow {
    /// 1-based.
    pub iteration: u32,
    /// One entry per board, in `boards` order.
    pub boards: Vec<BoardStats>,
}

/// A change of map or endpoints the run took on after iteration `iteration`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct ReportEvent {
    /// The iteration the run had reached; the change applies from the next.
    pub iteration: u32,
    /// Cells freed, `[x, y]`.
    pub freed: Vec<[u32; 2]>,
    /// Cells blocked.
    pub blocked: Vec<[u32; 2]>,
    /// Free cells whose traversal cost changed, `[x, y, cost]` (left out of the JSON when
    /// none, so a run on a map without terrain writes what it always wrote).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub costs: Vec<[u32; 3]>,
    /// Start after the change.
    pub start: [u32; 2],
    /// Goal after the change.
    pub goal: [u32; 2],
    /// The optimal length on the changed map.
    pub optimal: f64,
}

/// A board's best path at the end of the run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct BoardBest {
    /// The board's name.
    pub board: String,
    /// Its length (`null`: no ant arrived).
    pub length: Option<f64>,
    /// Its cells, `[x, y]`, start to goal.
    pub path: Vec<[u32; 2]>,
    /// On a map placed in the world (`placement`): one `[x, y, yaw]` per cell of `path`, its
    /// centre in metres and the heading of the step out of it in radians
    /// ([`Placement::poses`]). Left out of the JSON on a map in cells only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub world: Option<Vec<[f64; 3]>>,
}

/// A whole run (see the module doc).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct RunReport {
    /// Always [`REPORT_FORMAT`].
    pub format: String,
    /// [`REPORT_VERSION`] of the build that wrote it.
    pub version: u32,
    /// The program and version that wrote it (for people; not checked).
    pub generator: String,
    /// The run's first state (map, start, goal, parameters) as a share link.
    pub link: String,
    /// Map width (the link's).
    pub width: u32,
    /// Map height.
    pub height: u32,
    /// Start at the run's start.
    pub start: [u32; 2],
    /// Goal at the run's start.
    pub goal: [u32; 2],
    /// The parameters (the link's, spelled out for people and scripts).
    pub params: serde_json::Map<String, serde_json::Value>,
    /// Where the map's cells sit in the world, `{resolution, origin}` (the link's, spelled
    /// out); left out of the JSON on a map in cells only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub placement: Option<Placement>,
    /// The boards, in the order of every per-board list.
    pub boards: Vec<String>,
    /// The optimal length at the run's start.
    pub optimal: f64,
    /// The changes made during the run, in order.
    pub events: Vec<ReportEvent>,
    /// Every iteration run, from 1.
    pub iterations: Vec<IterationRow>,
    /// Each board's best path at the end.
    pub best: Vec<BoardBest>,
}

/// The JSON form of the parameters, field by field as `Params::fields()` names them.
pub fn params_json(p: &Params) -> serde_json::Map<String, serde_json::Value> {
    p.fields()
        .into_iter()
        .map(|(k, v)| {
            let v = match v {
                Value::Num(n) => serde_json::json!(n),
                Value::Str(s) => serde_json::Value::String(s),
                Value::Bool(b) => serde_json::Value::Bool(b),
                Value::Null => serde_json::Value::Null,
            };
            (k.to_string(), v)
        })
        .collect()
}

/// The refusal of a report, naming what is wrong.
fn bad(message: impl Into<String>) -> Error {
    Error::Report {
        line: None,
        message: message.into(),
    }
}

impl RunReport {
    /// One run's report from reports of its boards run apart (the page steps each board in
    /// a worker of its own, [`crate::session::Boards::OfComparison`]): the parts' boards side
    /// by side, in the order given, each iteration's stats and bests likewise. Refused,
    /// naming the part, unless every part is of the same run: the same first state,
    /// parameters, changes and iterations.
    pub fn merge(parts: &[RunReport]) -> Result<RunReport, Error> {
        let (first, rest) = parts
            .split_first()
            .ok_or_else(|| bad("no reports to merge: give one per board"))?;
        let mut out = first.clone();
        for (k, part) in rest.iter().enumerate() {
            let n = k + 2;
            let same = |what: &str, equal: bool| {
                if equal {
                    Ok(())
                } else {
                    Err(bad(format!(
                        "report {n} of {} is of another run than report 1: its {what} differ",
                        parts.len()
                    )))
                }
            };
            same("first state (link)", part.link == first.link)?;
            same("parameters", part.params == first.params)?;
            same("optimal length", part.optimal == first.optimal)?;
            same("changes (events)", part.events == first.events)?;
            same(
                "iterations",
                part.iterations.len() == first.iterations.len()
                    && part
                        .iterations
                        .iter()
                        .zip(&first.iterations)
                        .all(|(a, b)| a.iteration == b.iteration),
            )?;
            if let Some(name) = part.boards.iter().find(|b| out.boards.contains(b)) {
                return Err(bad(format!(
                    "report {n} of {} runs board \"{name}\" again: each board once",
                    parts.len()
                )));
            }
            out.boards.extend(part.boards.iter().cloned());
            for (row, more) in out.iterations.iter_mut().zip(&part.iterations) {
                row.boards.extend(more.boards.iter().cloned());
            }
            out.best.extend(part.best.iter().cloned());
        }
        out.check()?;
        Ok(out)
    }

    /// Board `board`'s part of the report: its column of every iteration and its best, the
    /// run's first state, parameters and changes as they are ([`RunReport::merge`] undone).
    /// The page's workers each go on from their board's part of a report opened on the
    /// page. Refused, naming the boards there are, when the report has no such board.
    pub fn part(&self, board: &str) -> Result<RunReport, Error> {
        let k = self.boards.iter().position(|b| b == board).ok_or_else(|| {
            bad(format!(
                "the report has no board \"{board}\": its boards are {:?}",
                self.boards
            ))
        })?;
        let mut out = self.clone();
        out.boards = vec![board.to_string()];
        for row in &mut out.iterations {
            // A row short of the board is left empty: `check` then names it.
            row.boards = row.boards.get(k).cloned().into_iter().collect();
        }
        out.best.retain(|b| b.board == board);
        out.check()?;
        Ok(out)
    }

    /// The report as indented JSON (numbers in shortest round-trip form, so every length
    /// reads back bit for bit).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a report is plain data") + "\n"
    }

    /// Reads and checks a report (see the module doc); the error names the part at fault
    /// and, for malformed JSON, its line.
    pub fn parse(text: &str) -> Result<RunReport, Error> {
        if text.len() > MAX_REPORT_BYTES {
            return Err(bad(format!(
                "the report is {:.1} MB; the largest accepted is {} MB",
                text.len() as f64 / 1048576.0,
                MAX_REPORT_BYTES / 1048576
            )));
        }
        // The version first, so a report of another version is named as such rather than
        // refused for a field it may lack or add.
        let head: serde_json::Value = serde_json::from_str(text).map_err(json_error)?;
        match head.get("format").and_then(|f| f.as_str()) {
            Some(REPORT_FORMAT) => {}
            _ => {
                return Err(bad(format!(
                    "not a run report: \"format\" must be \"{REPORT_FORMAT}\""
                )))
            }
        }
        match head.get("version").and_then(|v| v.as_u64()) {
            Some(v) if v == REPORT_VERSION as u64 => {}
            Some(v) => {
                return Err(bad(format!(
                    "the report is of version {v}; this build reads version {REPORT_VERSION}"
                )))
            }
            None => return Err(bad("\"version\" must be a whole number")),
        }
        let r: RunReport = serde_json::from_value(head).map_err(json_error)?;
        r.check()?;
        Ok(r)
    }

    /// The parts agree with each other and with the link.
    fn check(&self) -> Result<(), Error> {
        let s = link::decode(&self.link).map_err(|e| bad(format!("link: {}", e.message)))?;
        let g = &s.grid;
        let (w, h) = (g.width(), g.height());
        if (self.width, self.height) != (w, h) {
            return Err(bad(format!(
                "width and height say {}x{}, the link's map is {w}x{h}",
                self.width, self.height
            )));
        }
        for (name, here, link) in [("start", self.start, s.start), ("goal", self.goal, s.goal)] {
            if here != [link.0, link.1] {
                return Err(bad(format!(
                    "{name} is {here:?}, the link's is [{}, {}]",
                    link.0, link.1
                )));
            }
        }
        if self.placement != s.placement {
            return Err(bad(format!(
                "placement is {}, the link's is {}",
                placement_text(self.placement.as_ref()),
                placement_text(s.placement.as_ref())
            )));
        }
        let want = params_json(&s.params);
        // A report written before a switch existed does not name it; the link then has
        // the switch at its link-base value (off), which is how that run went.
        let base = params_json(&Params::link_base());
        let differs = |(k, v): &(&String, &serde_json::Value)| match self.params.get(*k) {
            Some(here) => here != *v,
            None => base.get(*k) != Some(*v),
        };
        if let Some((k, v)) = want.iter().find(differs) {
            return Err(bad(format!(
                "params.{k} is {}, the link's is {v}",
                self.params
                    .get(k)
                    .map_or("missing".to_string(), |x| x.to_string())
            )));
        }
        if let Some(k) = self.params.keys().find(|k| !want.contains_key(*k)) {
            return Err(bad(format!("params.{k} is not a parameter")));
        }
        let n = self.boards.len();
        if n == 0 {
            return Err(bad("\"boards\" is empty"));
        }
        if self.iterations.len() > s.params.iterations as usize {
            return Err(bad(format!(
                "{} iterations, more than the run's {}",
                self.iterations.len(),
                s.params.iterations
            )));
        }
        for (k, row) in self.iterations.iter().enumerate() {
            if row.iteration as usize != k + 1 || row.boards.len() != n {
                return Err(bad(format!(
                    "iterations[{k}] must be iteration {} with {n} boards",
                    k + 1
                )));
            }
        }
        let mut last = 0;
        for (k, e) in self.events.iter().enumerate() {
            if e.iteration < last || e.iteration as usize > self.iterations.len() {
                return Err(bad(format!(
                    "events[{k}]: iteration {} is out of order or after the last iteration",
                    e.iteration
                )));
            }
            last = e.iteration;
            let costed: Vec<[u32; 2]> = e.costs.iter().map(|&[x, y, _]| [x, y]).collect();
            let cells = e
                .freed
                .iter()
                .chain(&e.blocked)
                .chain(&costed)
                .chain([&e.start, &e.goal]);
            check_cells(g, cells, &format!("events[{k}]"))?;
            if let Some([x, y, c]) = e
                .costs
                .iter()
                .find(|c| !(1..=MAX_COST as u32).contains(&c[2]))
            {
                return Err(bad(format!(
                    "events[{k}]: cell ({x},{y}) has cost {c}; a cost is 1..={MAX_COST}"
                )));
            }
        }
        if self.best.len() != n {
            return Err(bad(format!(
                "\"best\" must have {n} entries, one per board"
            )));
        }
        for (b, best) in self.best.iter().enumerate() {
            if best.board != self.boards[b] {
                return Err(bad(format!(
                    "best[{b}] is board \"{}\", boards[{b}] is \"{}\"",
                    best.board, self.boards[b]
                )));
            }
            check_cells(g, best.path.iter(), &format!("best[{b}].path"))?;
            if let Some(world) = &best.world {
                let Some(place) = &s.placement else {
                    return Err(bad(format!(
                        "best[{b}].world: the link's map has no placement in the world"
                    )));
                };
                let path: Vec<u32> = best.path.iter().map(|&[x, y]| g.index(x, y)).collect();
                if *world != place.poses(g, &path) {
                    return Err(bad(format!(
                        "best[{b}].world is not the poses of best[{b}].path on the link's placement"
                    )));
                }
            }
        }
        Ok(())
    }

    /// Where `other` (a replay of this run) first differs from it, in words; `None` when
    /// every iteration, change and best path is the same.
    pub fn first_difference(&self, other: &RunReport) -> Option<String> {
        if self.boards != other.boards {
            return Some(format!("boards {:?} vs {:?}", self.boards, other.boards));
        }
        for (a, b) in self.iterations.iter().zip(&other.iterations) {
            for (k, (x, y)) in a.boards.iter().zip(&b.boards).enumerate() {
                if x != y {
                    // Name the first field that differs, as the JSON spells it.
                    let (jx, jy) = (serde_json::json!(x), serde_json::json!(y));
                    let field = jx
                        .as_object()
                        .and_then(|o| o.iter().find(|(f, v)| jy.get(f.as_str()) != Some(v)))
                        .map_or(String::new(), |(f, v)| {
                            format!(": {f} {v} vs {}", jy[f.as_str()])
                        });
                    return Some(format!(
                        "iteration {}, board {}{field}",
                        a.iteration, self.boards[k]
                    ));
                }
            }
        }
        if self.iterations.len() != other.iterations.len() {
            return Some(format!(
                "{} iterations vs {}",
                self.iterations.len(),
                other.iterations.len()
            ));
        }
        if self.events != other.events {
            return Some("the changes during the run differ".into());
        }
        for (a, b) in self.best.iter().zip(&other.best) {
            if a != b {
                return Some(format!("board {}: the best path differs", a.board));
            }
        }
        None
    }
}

/// Every cell inside the map.
/// A placement as the report's JSON has it, or "none".
fn placement_text(p: Option<&Placement>) -> String {
    p.map_or("none".into(), |p| {
        serde_json::to_string(p).expect("a placement is plain numbers")
    })
}

fn check_cells<'a>(
    g: &Grid,
    cells: impl Iterator<Item = &'a [u32; 2]>,
    what: &str,
) -> Result<(), Error> {
    for &[x, y] in cells {
        if x >= g.width() || y >= g.height() {
            return Err(bad(format!(
                "{what}: cell [{x}, {y}] is outside the {}x{} map",
                g.width(),
                g.height()
            )));
        }
    }
    Ok(())
}

/// A JSON error with its line: cut short, malformed, or a value of the wrong type.
fn json_error(e: serde_json::Error) -> Error {
    let line = (e.line() > 0).then_some(e.line());
    let what = if e.is_eof() {
        "the report is cut short"
    } else {
        "the report is not valid"
    };
    Error::Report {
        line,
        message: format!("{what}: {e}"),
    }
}
