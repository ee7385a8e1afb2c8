//! Maps that change while the colonies run: a change script (`ITER block X0,Y0 X1,Y1`, ...)
//! replayed on both colonies over seeds, with how many iterations each took to get back
//! within 1% of the new optimum (`jpiaco dynamic`).

use crate::colony::Colony;
use crate::error::Error;
use crate::experiment::{run_parallel, Variant};
use crate::grid::Grid;
use crate::mapfmt::MapError;

/// A colony has recovered from a change when its best is within this factor of the new
/// optimum.
pub const RECOVERY_FACTOR: f64 = 1.01;

/// One change to the map or the endpoints. Rectangles are inclusive and may be given
/// corner to corner in any order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Change {
    /// Block every cell of the rectangle (start and goal stay free).
    Block((u32, u32), (u32, u32)),
    /// Free every cell of the rectangle.
    Free((u32, u32), (u32, u32)),
    /// Move the start.
    Start(u32, u32),
    /// Move the goal.
    Goal(u32, u32),
}

/// A change applied before iteration `iteration` runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Event {
    /// The iteration it comes before (1-based).
    pub iteration: u32,
    /// What changes.
    pub change: Change,
    /// Its line in the script, for messages.
    pub line: usize,
}

/// Parses a change script: one event per line, `#` starts a comment. A bad line is an
/// error naming the line and what is allowed.
pub fn parse_events(text: &str) -> Result<Vec<Event>, MapError> {
    let mut events = Vec::new();
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        let body = raw.split('#').next().unwrap_or("").trim();
        if body.is_empty() {
            continue;
        }
        let bad = |what: &str| MapError {
            line: Some(line),
            message: format!(
                "{what} (an event is `ITER block X0,Y0 X1,Y1`, `ITER free X0,Y0 X1,Y1`, \
                 `ITER start X,Y` or `ITER goal X,Y`), got {body:?}"
            ),
        };
        let words: Vec<&str> = body.split_whitespace().collect();
        let iteration: u32 = words[0]
            .parse()
            .ok()
            .filter(|&k: &u32| k >= 1)
            .ok_or_else(|| bad("the iteration must be an integer >= 1"))?;
        let point = |w: Option<&&str>| -> Result<(u32, u32), MapError> {
            w.and_then(|w| w.split_once(','))
                .and_then(|(x, y)| Some((x.trim().parse().ok()?, y.trim().parse().ok()?)))
                .ok_or_else(|| bad("a cell is X,Y with whole numbers"))
        };
        let change = match (words.get(1).copied(), words.len()) {
            (Some("block"), 4) => Change::Block(point(words.get(2))?, point(words.get(3))?),
            (Some("free"), 4) => Change::Free(point(words.get(2))?, point(words.get(3))?),
            (Some("start"), 3) => {
                let (x, y) = point(words.get(2))?;
                Change::Start(x, y)
            }
            (Some("goal"), 3) => {
                let (x, y) = point(words.get(2))?;
                Change::Goal(x, y)
            }
            _ => return Err(bad("unknown event")),
        };
        events.push(Event {
            iteration,
            change,
            line,
        });
    }
    events.sort_by_key(|e| e.iteration);
    Ok(events)
}

/// A map with its start and goal, as (x, y).
type Scene = (Grid, (u32, u32), (u32, u32));

/// The map and endpoints after `events` (all at one iteration) are applied to them.
impl Event {
    /// Every cell the event names is inside a `w x h` map (the message names the line).
    fn check_inside(&self, w: u32, h: u32) -> Result<(), Error> {
        let points = match self.change {
            Change::Block(a, b) | Change::Free(a, b) => vec![a, b],
            Change::Start(x, y) | Change::Goal(x, y) => vec![(x, y)],
        };
        match points.into_iter().find(|&(x, y)| x >= w || y >= h) {
            Some((x, y)) => Err(Error::argument(
                "events",
                format!(
                    "line {}: cell ({x},{y}) is outside the {w}x{h} map",
                    self.line
                ),
            )),
            None => Ok(()),
        }
    }

    /// For a rectangle: its cells, and whether they become walls.
    fn rectangle(&self) -> Option<(impl Iterator<Item = (u32, u32)>, bool)> {
        let (a, b, blocked) = match self.change {
            Change::Block(a, b) => (a, b, true),
            Change::Free(a, b) => (a, b, false),
            _ => return None,
        };
        let xs = a.0.min(b.0)..=a.0.max(b.0);
        let cells =
            (a.1.min(b.1)..=a.1.max(b.1)).flat_map(move |y| xs.clone().map(move |x| (x, y)));
        Some((cells, blocked))
    }
}

fn apply(
    grid: &Grid,
    start: (u32, u32),
    goal: (u32, u32),
    events: &[Event],
) -> Result<Scene, Error> {
    let (mut g, mut s, mut t) = (grid.clone(), start, goal);
    for e in events {
        e.check_inside(g.width(), g.height())?;
        if let Some((cells, blocked)) = e.rectangle() {
            for (x, y) in cells {
                g.set_blocked(x, y, blocked && (x, y) != s && (x, y) != t);
            }
        }
        match e.change {
            Change::Start(x, y) => s = (x, y),
            Change::Goal(x, y) => t = (x, y),
            _ => {}
        }
    }
    Ok((g, s, t))
}

/// One colony's runs after one change.
#[derive(Clone, Debug, PartialEq)]
pub struct EventRow {
    /// The variant's name (`aco`, `jpiaco`).
    pub name: &'static str,
    /// Runs that got within `RECOVERY_FACTOR` of the new optimum before the next change.
    pub recovered_runs: u32,
    /// Runs in all.
    pub runs: u32,
    /// Mean iterations to recover, over the runs that recovered.
    pub mean_recovery: Option<f64>,
    /// Mean best length at the next change (or the end), over the runs that had a path.
    pub mean_best_after: Option<f64>,
}

/// The optimum after one change and how each colony recovered.
#[derive(Clone, Debug, PartialEq)]
pub struct EventReport {
    /// The iteration the change came before.
    pub iteration: u32,
    /// The optimal length on the changed map.
    pub optimal: f64,
    /// One row per variant.
    pub rows: Vec<EventRow>,
}

/// What one run recorded after each change: (iterations to recover, best at the next change).
type RunTrace = Vec<(Option<u32>, Option<f64>)>;

fn one_run(
    grid: &Grid,
    start: (u32, u32),
    goal: (u32, u32),
    groups: &[Vec<Event>],
    params: crate::params::Params,
) -> Result<(RunTrace, Vec<f64>), Error> {
    let idx = |g: &Grid, (x, y): (u32, u32)| g.index(x, y);
    let mut colony = Colony::new(grid.clone(), idx(grid, start), idx(grid, goal), params)?;
    let (mut g, mut s, mut t) = (grid.clone(), start, goal);
    let mut trace = Vec::new();
    let mut optima = Vec::new();
    let last = colony.params().iterations;
    for (n, events) in groups.iter().enumerate() {
        let at = events[0].iteration;
        while colony.iteration() + 1 < at {
            colony.step();
        }
        (g, s, t) = apply(&g, s, t, events)?;
        colony
            .edit(g.clone(), idx(&g, s), idx(&g, t))
            .map_err(|e| {
                Error::argument(
                    "events",
                    format!("line {}: {}", events[0].line, Error::from(e)),
                )
            })?;
        let optimal = colony.jps().length;
        optima.push(optimal);
        let until = groups.get(n + 1).map_or(last, |next| next[0].iteration - 1);
        let mut recovered = None;
        while colony.iteration() < until {
            let st = colony.step();
            if recovered.is_none()
                && st
                    .best
                    .is_some_and(|b| b.length <= optimal * RECOVERY_FACTOR)
            {
                recovered = Some(colony.iteration() + 1 - at);
            }
        }
        trace.push((recovered, colony.best_metrics().map(|m| m.length)));
    }
    Ok((trace, optima))
}

/// Applies one event's change to a session the way `apply` does to a map: a rectangle's
/// cells one by one (start and goal stay free), an endpoint moved (refused on a wall). The
/// run takes it at the session's next step or `apply_edits`.
pub fn apply_to_planner(p: &mut crate::planner::Planner, e: &Event) -> Result<(), Error> {
    e.check_inside(p.grid().width(), p.grid().height())?;
    if let Some((cells, blocked)) = e.rectangle() {
        for (x, y) in cells {
            p.set_cell(x, y, blocked)?;
        }
    }
    match e.change {
        Change::Start(x, y) => p.set_start(x, y),
        Change::Goal(x, y) => p.set_goal(x, y),
        _ => Ok(()),
    }
}

/// Replays `events` on every variant for seeds `1..=seeds` (runs spread over `threads`).
/// Events after the last iteration are refused, as is a change that leaves the goal
/// unreachable (naming its line).
pub fn replay(
    grid: &Grid,
    start: (u32, u32),
    goal: (u32, u32),
    events: &[Event],
    variants: &[Variant],
    seeds: u32,
    threads: usize,
) -> Result<Vec<EventReport>, Error> {
    let mut groups: Vec<Vec<Event>> = Vec::new();
    for e in events {
        match groups.last_mut() {
            Some(g) if g[0].iteration == e.iteration => g.push(*e),
            _ => groups.push(vec![*e]),
        }
    }
    for v in variants {
        if let Some(e) = events.iter().find(|e| e.iteration > v.params.iterations) {
            return Err(Error::argument(
                "events",
                format!(
                    "line {}: iteration {} is after the run's last ({})",
                    e.line, e.iteration, v.params.iterations
                ),
            ));
        }
    }
    let jobs: Vec<(usize, u32)> = (0..variants.len())
        .flat_map(|v| (1..=seeds).map(move |s| (v, s)))
        .collect();
    let runs = run_parallel(jobs, threads, |(v, seed)| {
        let params = crate::params::Params {
            seed: seed as u64,
            ..variants[v].params.clone()
        };
        (v, one_run(grid, start, goal, &groups, params))
    });
    let mut reports: Vec<EventReport> = Vec::new();
    let mut traces: Vec<Vec<RunTrace>> = vec![Vec::new(); variants.len()];
    for (v, r) in runs {
        let (trace, optima) = r?;
        if reports.is_empty() {
            reports = groups
                .iter()
                .zip(&optima)
                .map(|(g, &optimal)| EventReport {
                    iteration: g[0].iteration,
                    optimal,
                    rows: Vec::new(),
                })
                .collect();
        }
        traces[v].push(trace);
    }
    for (k, report) in reports.iter_mut().enumerate() {
        for (v, runs) in traces.iter().enumerate() {
            let rec: Vec<f64> = runs.iter().filter_map(|t| t[k].0).map(f64::from).collect();
            let best: Vec<f64> = runs.iter().filter_map(|t| t[k].1).collect();
            let mean = |x: &[f64]| (!x.is_empty()).then(|| x.iter().sum::<f64>() / x.len() as f64);
            report.rows.push(EventRow {
                name: variants[v].name,
                recovered_runs: rec.len() as u32,
                runs: runs.len() as u32,
                mean_recovery: mean(&rec),
                mean_best_after: mean(&best),
            });
        }
    }
    Ok(reports)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scripts_parse_and_bad_lines_name_their_line() {
        let ev =
            parse_events("# a wall\n30 block 5,0 5,8\n\n40 free 5,3 5,3 # a gap\n45 goal 9,9\n")
                .unwrap();
        assert_eq!(ev.len(), 3);
        assert_eq!(ev[0].change, Change::Block((5, 0), (5, 8)));
        assert_eq!((ev[1].iteration, ev[1].line), (40, 4));
        assert_eq!(ev[2].change, Change::Goal(9, 9));
        for (text, line) in [
            ("1 block 0,0\n", 1),
            ("\n0 start 1,1\n", 2),
            ("3 fly 1,1\n", 1),
            ("3 start 1;1\n", 1),
        ] {
            let e = parse_events(text).unwrap_err();
            assert_eq!(e.line, Some(line), "{text:?}: {e}");
            assert!(e.message.contains("ITER block"), "{e}");
        }
    }
}
