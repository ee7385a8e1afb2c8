//! Maps that change while the colonies run, over seeds (`jpiaco dynamic`).
//!
//! A change script replayed on both boards of a session for each seed, with how many
//! iterations each took to get back within [`RECOVERY_FACTOR`] of the new optimum.

use crate::colony::params::Params;
use crate::error::Error;
use crate::experiment::run_parallel;
use crate::formats::script::Event;
use crate::grid::Grid;
use crate::session::report::RunReport;
use crate::session::{Boards, Session, RECOVERY_FACTOR};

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

/// What one seed's run recorded after each change, per board: (iterations to recover,
/// best at the next change).
pub(crate) type RunTrace = Vec<Vec<(Option<u32>, Option<f64>)>>;

/// One seed's run of both boards through the script, as a session runs it.
fn one_run(
    grid: &Grid,
    start: (u32, u32),
    goal: (u32, u32),
    events: &[Event],
    params: Params,
) -> Result<RunReport, Error> {
    let iterations = params.iterations;
    let mut session = Session::from_grid(grid.clone(), params);
    session.set_boards(Boards::Comparison);
    session.set_start(start.0, start.1)?;
    session.set_goal(goal.0, goal.1)?;
    session.reset()?;
    session
        .run_script(events, iterations)
        .map_err(|e| Error::argument("events", e.to_string()))?;
    session.run_report()
}

/// Per change (the iterations the script's events come before): the optimum after it,
/// and per board the iterations to get back within [`RECOVERY_FACTOR`] of it and the best
/// at the next change, read from the run's report.
pub(crate) fn trace(report: &RunReport, at: &[u32]) -> (RunTrace, Vec<f64>) {
    let mut optimal = report.optimal;
    let mut trace = Vec::new();
    let mut optima = Vec::new();
    let last = report.iterations.len() as u32;
    for (n, &k) in at.iter().enumerate() {
        if let Some(e) = report.events.iter().rev().find(|e| e.iteration < k) {
            optimal = e.optimal;
        }
        optima.push(optimal);
        let until = at.get(n + 1).map_or(last, |next| next - 1).min(last);
        let rows = &report.iterations[(k.min(last + 1) - 1) as usize..until as usize];
        let boards = (0..report.boards.len())
            .map(|b| {
                let recovered = rows.iter().position(|r| {
                    r.boards[b]
                        .best_length
                        .is_some_and(|l| l <= optimal * RECOVERY_FACTOR)
                });
                let best = report.iterations[..until as usize]
                    .last()
                    .and_then(|r| r.boards[b].best_length);
                (recovered.map(|p| p as u32 + 1), best)
            })
            .collect();
        trace.push(boards);
    }
    (trace, optima)
}

/// Replays `events` on both boards of a session with `base`'s parameters (classic ACO and
/// JPIACO, [`crate::colony::comparison`]) for seeds `1..=seeds` (runs spread over
/// `threads`). An event past the run's end is refused, as is a change that leaves the goal
/// unreachable (each naming its line).
pub fn replay(
    grid: &Grid,
    start: (u32, u32),
    goal: (u32, u32),
    events: &[Event],
    base: &Params,
    seeds: u32,
    threads: usize,
) -> Result<Vec<EventReport>, Error> {
    let mut at: Vec<u32> = events.iter().map(|e| e.iteration).collect();
    at.dedup();
    let runs = run_parallel((1..=seeds).collect(), threads, |seed| {
        let params = Params {
            seed: seed as u64,
            ..base.clone()
        };
        one_run(grid, start, goal, events, params)
    });
    let mut reports: Vec<EventReport> = Vec::new();
    let mut traces: Vec<RunTrace> = Vec::new();
    for run in runs {
        let report = run?;
        let (trace, optima) = trace(&report, &at);
        if reports.is_empty() {
            reports = at
                .iter()
                .zip(&optima)
                .map(|(&iteration, &optimal)| EventReport {
                    iteration,
                    optimal,
                    rows: Vec::new(),
                })
                .collect();
        }
        traces.push(trace);
    }
    for (k, report) in reports.iter_mut().enumerate() {
        for (b, name) in Boards::Comparison.names().into_iter().enumerate() {
            let rec: Vec<f64> = traces
                .iter()
                .filter_map(|t| t[k][b].0)
                .map(f64::from)
                .collect();
            let best: Vec<f64> = traces.iter().filter_map(|t| t[k][b].1).collect();
            let mean = |x: &[f64]| (!x.is_empty()).then(|| x.iter().sum::<f64>() / x.len() as f64);
            report.rows.push(EventRow {
                name,
                recovered_runs: rec.len() as u32,
                runs: traces.len() as u32,
                mean_recovery: mean(&rec),
                mean_best_after: mean(&best),
            });
        }
    }
    Ok(reports)
}
