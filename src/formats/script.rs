//! Change scripts: the map edits and endpoint moves of a run, one per line.
//!
//! Lines are `ITER block X0,Y0 X1,Y1`, `ITER free ...`, `ITER cost X0,Y0 X1,Y1 C` (terrain of
//! cost C, 1..=9, on the rectangle's free cells), `ITER start X,Y`, `ITER goal X,Y`, as
//! `jpiaco run` and `jpiaco dynamic` read them, and a session runs them
//! ([`crate::session::Session::run_script`]).

use crate::error::{Error, MapError};
use crate::grid::MAX_COST;

/// One change to the map or the endpoints. Rectangles are inclusive and may be given
/// corner to corner in any order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Change {
    /// Block every cell of the rectangle (start and goal stay free).
    Block((u32, u32), (u32, u32)),
    /// Free every cell of the rectangle.
    Free((u32, u32), (u32, u32)),
    /// Give every free cell of the rectangle this traversal cost (walls stay walls).
    Cost((u32, u32), (u32, u32), u8),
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
                 `ITER cost X0,Y0 X1,Y1 C`, `ITER start X,Y` or `ITER goal X,Y`), got {body:?}"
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
            (Some("cost"), 5) => {
                let cost = words[4]
                    .parse()
                    .ok()
                    .filter(|c| (1..=MAX_COST).contains(c))
                    .ok_or_else(|| bad(&format!("a cost is an integer in 1..={MAX_COST}")))?;
                Change::Cost(point(words.get(2))?, point(words.get(3))?, cost)
            }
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

impl Event {
    /// Every cell the event names is inside a `w x h` map (the message names the line).
    pub fn check_inside(&self, w: u32, h: u32) -> Result<(), Error> {
        let points = match self.change {
            Change::Block(a, b) | Change::Free(a, b) | Change::Cost(a, b, _) => vec![a, b],
            Change::Start(x, y) | Change::Goal(x, y) => vec![(x, y)],
        };
        match points.into_iter().find(|&(x, y)| x >= w || y >= h) {
            Some((x, y)) => Err(Error::argument(
                "events",
                format!("cell ({x},{y}) is outside the {w}x{h} map"),
            )),
            None => Ok(()),
        }
    }

    /// For a rectangle (block, free, cost): its cells, row by row.
    pub fn rectangle(&self) -> Option<impl Iterator<Item = (u32, u32)>> {
        let (a, b) = match self.change {
            Change::Block(a, b) | Change::Free(a, b) | Change::Cost(a, b, _) => (a, b),
            Change::Start(..) | Change::Goal(..) => return None,
        };
        let xs = a.0.min(b.0)..=a.0.max(b.0);
        Some((a.1.min(b.1)..=a.1.max(b.1)).flat_map(move |y| xs.clone().map(move |x| (x, y))))
    }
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
        let mud = parse_events("5 cost 2,2 4,3 7\n").unwrap();
        assert_eq!(mud[0].change, Change::Cost((2, 2), (4, 3), 7));
        assert_eq!(mud[0].rectangle().unwrap().count(), 6);
        for (text, line) in [
            ("1 block 0,0\n", 1),
            ("\n0 start 1,1\n", 2),
            ("3 fly 1,1\n", 1),
            ("3 start 1;1\n", 1),
            ("3 cost 1,1 2,2 10\n", 1),
            ("3 cost 1,1 2,2 0\n", 1),
            ("3 cost 1,1 2,2\n", 1),
        ] {
            let e = parse_events(text).unwrap_err();
            assert_eq!(e.line, Some(line), "{text:?}: {e}");
            assert!(e.message.contains("ITER block"), "{e}");
        }
    }
}
