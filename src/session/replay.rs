//! A session's run as a run report, and a run report run again in a session.
//!
//! The report itself (its fields, reading, merging, comparing) is [`crate::session::report`];
//! this writes one from a session's run and reproduces one.

use crate::colony::variant_names;
use crate::error::Error;
use crate::formats::link;
use crate::formats::script::{Change, Event};
use crate::session::boards::{Boards, SINGLE_BOARD};
use crate::session::report::{
    params_json, BoardBest, ReportEvent, RunReport, REPORT_FORMAT, REPORT_VERSION,
};
use crate::session::state::Session;

impl Session {
    /// The current run as a run report (`session::report`): its first state, its changes,
    /// every iteration's stats and each board's best. Refused without a run, or once the run has
    /// gone past its `iterations` (the report covers those).
    pub fn run_report(&self) -> Result<RunReport, Error> {
        let refuse = |m: &str| Error::Report {
            line: None,
            message: m.to_string(),
        };
        let log = self
            .log
            .as_ref()
            .ok_or_else(|| refuse("no run to report: start one first"))?;
        if self.iteration() as usize != log.rows.len() {
            return Err(refuse(&format!(
                "the run went on past its {} iterations; a report covers a run of at most that many",
                log.rows.len()
            )));
        }
        let g = &self.grid;
        let xy = |i: u32| {
            let (x, y) = g.coords(i);
            [x, y]
        };
        let first = link::decode(&log.start_link).expect("the planner wrote this link");
        Ok(RunReport {
            format: REPORT_FORMAT.to_string(),
            version: REPORT_VERSION,
            generator: format!("jpiaco {}", env!("CARGO_PKG_VERSION")),
            link: log.start_link.clone(),
            width: g.width(),
            height: g.height(),
            start: [first.start.0, first.start.1],
            goal: [first.goal.0, first.goal.1],
            params: params_json(&first.params),
            placement: first.placement,
            boards: self.boards.names().iter().map(|n| n.to_string()).collect(),
            optimal: log.optimal,
            events: self
                .edits
                .iter()
                .map(|e| ReportEvent {
                    iteration: e.iteration,
                    freed: e.freed.iter().map(|&i| xy(i)).collect(),
                    blocked: e.blocked.iter().map(|&i| xy(i)).collect(),
                    costs: e
                        .costs
                        .iter()
                        .map(|&(i, c)| {
                            let [x, y] = xy(i);
                            [x, y, c as u32]
                        })
                        .collect(),
                    start: [e.ends.0 .0, e.ends.0 .1],
                    goal: [e.ends.1 .0, e.ends.1 .1],
                    optimal: e.optimal,
                })
                .collect(),
            iterations: log.rows.clone(),
            best: self
                .boards
                .names()
                .iter()
                .zip(&self.colonies)
                .map(|(name, c)| BoardBest {
                    board: name.to_string(),
                    length: c.best_metrics().map(|m| m.length),
                    path: c.best_path().iter().map(|&i| xy(i)).collect(),
                    world: first.placement.map(|p| p.poses(g, c.best_path())),
                })
                .collect(),
        })
    }

    /// Runs `report`'s run again from its first state, with its changes at their
    /// iterations: the session as it ends, for comparing (`RunReport::first_difference`)
    /// and showing. Boards named other than a session's are refused.
    pub fn replay_report(report: &RunReport) -> Result<Session, Error> {
        let mut p = Session::new(1, 1)?;
        p.load_link(&report.link)?;
        let boards = [Boards::Single, Boards::Comparison]
            .into_iter()
            .chain((0..Boards::Comparison.names().len() as u8).map(Boards::OfComparison))
            .chain(Boards::presets(&report.boards).ok())
            .find(|b| b.names() == report.boards)
            .ok_or_else(|| Error::Report {
                line: None,
                message: format!(
                    "boards {:?}: a session runs [\"{SINGLE_BOARD}\"], [\"aco\", \"jpiaco\"] or variants in the order {:?}",
                    report.boards,
                    variant_names().collect::<Vec<_>>()
                ),
            })?;
        p.set_boards(boards);
        p.reset()?;
        // Each recorded change is taken whole, at the iteration it was made at.
        let mut done = 0;
        for (n, change) in report.events.iter().enumerate() {
            let steps = change.iteration.saturating_sub(done);
            p.run_script(&[], steps).map_err(|e| e.error)?;
            done = done.max(change.iteration);
            p.run_script(&script_of(n, change), 0)
                .map_err(|e| e.error)?;
        }
        let left = (report.iterations.len() as u32).saturating_sub(done);
        p.run_script(&[], left).map_err(|e| e.error)?;
        Ok(p)
    }
}

impl RunReport {
    /// Runs the report again from its first state ([`Session::replay_report`]) and
    /// compares the two: the session as the replay ends, and where the runs first differ
    /// (`None` when the run is reproduced). `jpiaco replay` and the page's "Open run
    /// report" both check a report here.
    pub fn verify(&self) -> Result<(Session, Option<String>), Error> {
        let session = Session::replay_report(self)?;
        let difference = self.first_difference(&session.run_report()?);
        Ok((session, difference))
    }
}

/// Recorded change `n` of a report as change script events, as the page restores a
/// snapshot: free, move the endpoints, block, then the costs, taken before the iteration
/// after the one it was made at. Each event's line is the change's 1-based number.
fn script_of(n: usize, e: &ReportEvent) -> Vec<Event> {
    let event = |change| Event {
        iteration: e.iteration + 1,
        change,
        line: n + 1,
    };
    let freed = e
        .freed
        .iter()
        .map(|&[x, y]| event(Change::Free((x, y), (x, y))));
    let ends = [
        event(Change::Start(e.start[0], e.start[1])),
        event(Change::Goal(e.goal[0], e.goal[1])),
    ];
    let blocked = e
        .blocked
        .iter()
        .map(|&[x, y]| event(Change::Block((x, y), (x, y))));
    let costs = e
        .costs
        .iter()
        .map(|&[x, y, c]| event(Change::Cost((x, y), (x, y), c as u8)));
    freed.chain(ends).chain(blocked).chain(costs).collect()
}
