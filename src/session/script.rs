//! Change scripts run on a session, event by event, as a painter would make them.
//!
//! Each event is taken before the iteration it names, and the run is stepped between
//! them.

use std::fmt;

use crate::error::Error;
use crate::formats::script::{Change, Event};
use crate::session::state::Session;

/// An event of a change script that a session refused: its line in the script (none for a
/// failure not tied to one event), and why.
#[derive(Clone, Debug, PartialEq)]
pub struct ScriptError {
    /// The event's 1-based line in the script.
    pub line: Option<usize>,
    /// Why it was refused.
    pub error: Error,
}

impl fmt::Display for ScriptError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "line {l}: {}", self.error),
            None => write!(f, "{}", self.error),
        }
    }
}

impl std::error::Error for ScriptError {}

impl Session {
    /// Runs the current run (started with `reset`) `iterations` more, taking each event
    /// before the iteration it names, as a painter would: a rectangle cell by cell (start
    /// and goal stay free), an endpoint moved (refused on a wall); the boards take one
    /// iteration's changes at once ([`Session::apply_edits`]). An event at `iterations + 1`
    /// comes after the last iteration; a later one is refused before anything runs, as is
    /// a change that leaves the goal unreachable, each naming its line. `jpiaco run`,
    /// `jpiaco dynamic` and a run report's replay all run through here.
    pub fn run_script(&mut self, events: &[Event], iterations: u32) -> Result<(), ScriptError> {
        let first = self.iteration();
        if let Some(e) = events.iter().find(|e| e.iteration > first + iterations + 1) {
            return Err(ScriptError {
                line: Some(e.line),
                error: Error::argument(
                    "events",
                    format!(
                        "iteration {} is after the run's last ({})",
                        e.iteration,
                        first + iterations
                    ),
                ),
            });
        }
        let mut events = events.iter().peekable();
        for k in first + 1..=first + iterations + 1 {
            let mut line = None;
            while let Some(e) = events.next_if(|e| e.iteration <= k) {
                let at = |error| ScriptError {
                    line: Some(e.line),
                    error,
                };
                self.take_event(e).map_err(at)?;
                line = line.or(Some(e.line));
            }
            if let Some(line) = line {
                self.apply_edits().map_err(|error| ScriptError {
                    line: Some(line),
                    error,
                })?;
            }
            if k <= first + iterations {
                self.step_boards()
                    .map_err(|error| ScriptError { line: None, error })?;
            }
        }
        Ok(())
    }

    /// Takes the events of `events` that come before iteration `k` (those naming `k`), as
    /// [`Session::run_script`] takes them; the run takes the changes at its next step.
    /// Returns how many were taken; the first refused one stops, naming its line.
    pub fn take_events_at(&mut self, events: &[Event], k: u32) -> Result<u32, ScriptError> {
        let mut taken = 0;
        for e in events.iter().filter(|e| e.iteration == k) {
            self.take_event(e).map_err(|error| ScriptError {
                line: Some(e.line),
                error,
            })?;
            taken += 1;
        }
        Ok(taken)
    }

    /// One event's change, on the map and endpoints the run takes at its next step.
    fn take_event(&mut self, e: &Event) -> Result<(), Error> {
        e.check_inside(self.grid().width(), self.grid().height())?;
        for (x, y) in e.rectangle().into_iter().flatten() {
            match e.change {
                Change::Block(..) => self.set_cell(x, y, true)?,
                Change::Free(..) => self.set_cell(x, y, false)?,
                Change::Cost(_, _, c) => self.set_cell_cost(x, y, c)?,
                Change::Start(..) | Change::Goal(..) => false,
            };
        }
        match e.change {
            Change::Start(x, y) => self.set_start(x, y),
            Change::Goal(x, y) => self.set_goal(x, y),
            _ => Ok(()),
        }
    }
}
