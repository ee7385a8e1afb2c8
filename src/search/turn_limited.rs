//! The exact optimum for a robot that cannot turn sharply: A* over (cell, heading).
//!
//! A turn limit forbids a step that changes the heading by more than the limit (in units
//! of 45 degrees), so the best way into a cell depends on the heading it arrives by: the
//! search runs over the states (cell, heading of the step that entered it), the start
//! alone having no heading. The key is the length, then the number of turns, so among the
//! shortest paths under the limit it returns one with the fewest turns (the fewest-turn
//! optimum under the limit). Lengths are exact step counts
//! ([`Counts`]); the heuristic is the free-space distance, which
//! no limit can shorten (every cost is at least 1), so the search stays exact.

use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;

use crate::error::Error;
use crate::grid::field::Counts;
use crate::grid::{turn_units, Grid, Rule};
use crate::search::{SearchResult, Searcher};

/// Headings a cell can be entered by.
const DIRS: usize = 8;
/// The predecessor of the states entered from the start.
const FROM_START: u32 = u32::MAX;

/// The turn limits accepted, in degrees: 180 is no limit.
pub const TURN_LIMITS: [u32; 4] = [45, 90, 135, 180];

/// The most a step may turn the heading, in units of 45 degrees (4: no limit).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TurnLimit(u8);

impl TurnLimit {
    /// No limit: any step may follow any other (a U-turn too).
    pub const NONE: TurnLimit = TurnLimit(4);

    /// The limit of `deg` degrees, one of [`TURN_LIMITS`].
    pub fn from_degrees(deg: u32) -> Result<TurnLimit, Error> {
        if TURN_LIMITS.contains(&deg) {
            Ok(TurnLimit((deg / 45) as u8))
        } else {
            Err(Error::argument(
                "max-turn",
                format!("a turn limit of {deg} degrees is not allowed: it must be 45, 90, 135 or 180 (no limit)"),
            ))
        }
    }

    /// The limit in degrees.
    pub fn degrees(self) -> u32 {
        self.0 as u32 * 45
    }

    /// Whether there is no limit.
    pub fn is_none(self) -> bool {
        self.0 >= 4
    }

    /// Whether a step in direction `next` may follow one in direction `last` (`None`: the
    /// first step, which may go any way).
    #[inline]
    pub fn allows(self, last: Option<u8>, next: u8) -> bool {
        last.is_none_or(|a| turn_units(a, next) <= self.0)
    }
}

/// A state on the open list: smallest estimate first, then fewest turns, then the lowest
/// state, so the search is deterministic.
#[derive(PartialEq)]
struct Open {
    f: f64,
    turns: u32,
    state: u32,
}

impl Eq for Open {}

impl Ord for Open {
    fn cmp(&self, o: &Self) -> Ordering {
        self.f
            .total_cmp(&o.f)
            .then(self.turns.cmp(&o.turns))
            .then(self.state.cmp(&o.state))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// The shortest path from `start` to `goal` under `rule` in which no step turns the
/// heading by more than `limit`, with the fewest turns among the shortest; not found when
/// the limit leaves no path (or an endpoint is blocked). Each step costs its length times
/// the cost of the cell it enters, as in A*.
pub fn turn_limited(
    grid: &Grid,
    start: u32,
    goal: u32,
    rule: Rule,
    limit: TurnLimit,
) -> SearchResult {
    let n = grid.len();
    let none = || SearchResult::finish(grid, Vec::new(), Vec::new(), 0);
    if start as usize >= n
        || goal as usize >= n
        || !grid.free_index(start)
        || !grid.free_index(goal)
    {
        return none();
    }
    if start == goal {
        return SearchResult::finish(grid, vec![start], vec![start], 0);
    }
    let mut search = Search {
        grid,
        masks: grid.move_masks(rule),
        offsets: std::array::from_fn(|d| grid.offset(d as u8)),
        rule,
        goal: grid.coords(goal),
        limit,
        g: vec![Counts::UNREACHED; n * DIRS],
        turns: vec![u32::MAX; n * DIRS],
        pred: vec![FROM_START; n * DIRS],
        closed: vec![false; n * DIRS],
        seen: vec![false; n],
        generated: vec![start],
        open: BinaryHeap::new(),
    };
    search.seen[start as usize] = true;
    let mut expanded = 1u32;
    for d in 0..DIRS as u8 {
        search.relax(start, None, Counts::ZERO, 0, FROM_START, d);
    }
    let mut end = None;
    while let Some(Reverse(Open { state, .. })) = search.open.pop() {
        let s = state as usize;
        if search.closed[s] {
            continue;
        }
        search.closed[s] = true;
        let (c, a) = ((s / DIRS) as u32, (s % DIRS) as u8);
        if c == goal {
            end = Some(s);
            break;
        }
        expanded += 1;
        let (gs, ts) = (search.g[s], search.turns[s]);
        for d in 0..DIRS as u8 {
            search.relax(c, Some(a), gs, ts, state, d);
        }
    }
    let Some(mut s) = end else {
        return SearchResult::finish(grid, Vec::new(), search.generated, expanded);
    };
    let mut path = vec![(s / DIRS) as u32];
    while search.pred[s] != FROM_START {
        s = search.pred[s] as usize;
        path.push((s / DIRS) as u32);
    }
    path.push(start);
    path.reverse();
    SearchResult::finish(grid, path, search.generated, expanded)
}

/// The search's state: per (cell, heading) the best length, its turns, the state before.
struct Search<'a> {
    grid: &'a Grid,
    masks: Vec<u8>,
    offsets: [i64; DIRS],
    rule: Rule,
    goal: (u32, u32),
    limit: TurnLimit,
    g: Vec<Counts>,
    turns: Vec<u32>,
    pred: Vec<u32>,
    closed: Vec<bool>,
    seen: Vec<bool>,
    generated: Vec<u32>,
    open: BinaryHeap<Reverse<Open>>,
}

impl Search<'_> {
    /// The free-space distance from cell `j` to the goal as step counts, so that an
    /// estimate `g + h` is exact: two states whose estimates tie compare equal, and the
    /// turns decide (with `g.length() + h` in floating point a tie could come out a bit
    /// either way and the fewest-turn path be lost).
    fn free_steps(&self, j: u32) -> Counts {
        let (x, y) = self.grid.coords(j);
        let (dx, dy) = (x.abs_diff(self.goal.0), y.abs_diff(self.goal.1));
        match self.rule {
            Rule::Four => Counts {
                straight: dx + dy,
                diagonal: 0,
            },
            Rule::Strict | Rule::Cut | Rule::One => Counts {
                straight: dx.max(dy) - dx.min(dy),
                diagonal: dx.min(dy),
            },
        }
    }

    /// The step from cell `c` (entered by `last`, reached with `g0` and `t0` turns, state
    /// `from`) in direction `d`, where the rule and the limit allow it.
    fn relax(&mut self, c: u32, last: Option<u8>, g0: Counts, t0: u32, from: u32, d: u8) {
        if self.masks[c as usize] & (1 << d) == 0 || !self.limit.allows(last, d) {
            return;
        }
        let j = (c as i64 + self.offsets[d as usize]) as u32;
        let s = j as usize * DIRS + d as usize;
        let gj = g0.plus_costed_step(d, self.grid.cost(j));
        let tj = t0 + last.is_some_and(|a| a != d) as u32;
        let better = match gj.length().total_cmp(&self.g[s].length()) {
            Ordering::Less => true,
            Ordering::Equal => tj < self.turns[s],
            Ordering::Greater => false,
        };
        if !better || self.closed[s] {
            return;
        }
        self.g[s] = gj;
        self.turns[s] = tj;
        self.pred[s] = from;
        if !self.seen[j as usize] {
            self.seen[j as usize] = true;
            self.generated.push(j);
        }
        self.open.push(Reverse(Open {
            f: gj.plus(self.free_steps(j)).length(),
            turns: tj,
            state: s as u32,
        }));
    }
}

impl Searcher {
    /// The exact optimum under `limit`: JPS with no limit (reusing this searcher's
    /// buffers), the search over (cell, heading) with one. The one rule every planner that
    /// takes a turn limit (a colony's optimum and seed, a session's exact search) reads.
    pub fn optimum(
        &mut self,
        grid: &Grid,
        start: u32,
        goal: u32,
        rule: Rule,
        limit: TurnLimit,
    ) -> SearchResult {
        if limit.is_none() {
            self.jps(grid, start, goal, rule)
        } else {
            turn_limited(grid, start, goal, rule, limit)
        }
    }
}

/// Whether no step of `path` turns the heading by more than `limit`.
pub fn within_limit(grid: &Grid, path: &[u32], limit: TurnLimit) -> bool {
    use crate::grid::metrics::step_dir;
    let dirs: Vec<Option<u8>> = path
        .windows(2)
        .map(|w| step_dir(grid, w[0], w[1]))
        .collect();
    dirs.windows(2).all(|w| match (w[0], w[1]) {
        (Some(a), Some(b)) => limit.allows(Some(a), b),
        _ => false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::map::parse_map;
    use crate::search::astar::dijkstra;

    #[test]
    fn no_limit_is_the_plain_optimum() {
        let g = parse_map("00000\n01110\n00010\n01000\n00000\n").unwrap();
        for rule in [Rule::Strict, Rule::Cut, Rule::Four, Rule::One] {
            let r = turn_limited(&g, 0, 24, rule, TurnLimit::NONE);
            assert_eq!(r.length, dijkstra(&g, 0, 24, rule).length, "{rule}");
        }
    }

    #[test]
    fn a_limit_that_leaves_no_way_round_reports_no_path() {
        // The goal is straight below the start's corridor end: a 90-degree corner only.
        let g = parse_map("000\n110\n110\n").unwrap();
        let (s, t) = (g.index(0, 0), g.index(2, 2));
        assert!(turn_limited(&g, s, t, Rule::Four, TurnLimit::from_degrees(90).unwrap()).found);
        assert!(!turn_limited(&g, s, t, Rule::Four, TurnLimit::from_degrees(45).unwrap()).found);
        let eased = TurnLimit::from_degrees(45).unwrap();
        assert!(
            !turn_limited(&g, s, t, Rule::Strict, eased).found,
            "strict: no diagonal past the wall"
        );
        let r = turn_limited(&g, s, t, Rule::One, eased);
        assert!(
            r.found,
            "one: a diagonal with one side free eases the corner"
        );
        assert_eq!(r.path, vec![0, 1, 5, 8]);
        assert!(within_limit(&g, &r.path, eased));
        assert!(!within_limit(&g, &[0, 1, 2, 5, 8], eased));
    }

    #[test]
    fn a_limit_other_than_45_90_135_180_is_refused_by_name() {
        let e = TurnLimit::from_degrees(60).unwrap_err();
        assert_eq!(e.field(), Some("max-turn"));
        assert!(e.to_string().contains("45, 90, 135 or 180"), "{e}");
        assert!(TurnLimit::from_degrees(180).unwrap().is_none());
        assert_eq!(TurnLimit::from_degrees(135).unwrap().degrees(), 135);
    }
}
