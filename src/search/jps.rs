//! Jump point search: A* over jump points only.
//!
//! `cut` follows Harabor and Grastien (AAAI 2011). `strict` (no corner cutting) follows
//! the JPS+ rules: forced neighbours arise on straight moves only, and a diagonal jump
//! continues only while both orthogonal cells beside the step are free.
//!
//! What keeps an expansion cheap: the pruned successor directions come from one table
//! lookup by the incoming direction and the 3x3 neighbourhood (three word reads of the
//! bit rows); straight scans read the grid's precomputed stop bits, 64 cells a word;
//! the node store and open list are [`Searcher`]'s compact ones.

use crate::grid::{nb_free_count, nb_narrow, octile, Grid, Neighbourhood, Rule, DX, DY, SQRT2};
use crate::search::successors::{successor_table, SuccessorTable};
use crate::search::{Corners, Popped, SearchResult, Searcher};

/// JPS from `start` to `goal` (cell indices, both free).
pub fn jps(grid: &Grid, start: u32, goal: u32, rule: Rule) -> SearchResult {
    Searcher::new().jps(grid, start, goal, rule)
}

/// A successor of a JPS2 diagonal jump: its cell, the cost of the diagonal part, the
/// straight steps after it, and the direction of its last move.
type Found = (i32, i32, f64, i32, u8);

/// The read-only context of one query's jumps, under rule `strict` (`STRICT`) or `cut`: a
/// constant, so each rule's loops are compiled without the other's tests.
struct Jumper<'a, const STRICT: bool> {
    grid: &'a Grid,
    gx: i32,
    gy: i32,
}

impl<'a, const STRICT: bool> Jumper<'a, STRICT> {
    /// The jumps of a query towards `goal` on `grid`.
    fn new(grid: &'a Grid, goal: u32) -> Self {
        let (gx, gy) = grid.coords(goal);
        Jumper {
            grid,
            gx: gx as i32,
            gy: gy as i32,
        }
    }

    /// Free, for any cell on the map or its border ring.
    #[inline]
    fn free(&self, x: i32, y: i32) -> bool {
        !self.grid.blocked_or_border(x, y)
    }

    /// Whether the move (dx, dy) from (x, y) is legal under the rule (the jumps read this
    /// from their scans; the scalar reference scan asks).
    #[cfg(test)]
    fn step_ok(&self, x: i32, y: i32, dx: i32, dy: i32) -> bool {
        if !self.free(x + dx, y + dy) {
            return false;
        }
        if STRICT && dx != 0 && dy != 0 {
            return self.free(x + dx, y) && self.free(x, y + dy);
        }
        true
    }

    /// Whether (x, y), entered by a straight move (dx, dy), has a forced neighbour.
    #[cfg(test)]
    fn straight_forced(&self, x: i32, y: i32, dx: i32, dy: i32) -> bool {
        // (px, py) are the two sides perpendicular to the move.
        let (sx, sy) = (dy, dx);
        if STRICT {
            // A side cell is forced when it is free but the cell behind it is blocked:
            // the parent could not have reached it diagonally.
            (self.free(x + sx, y + sy) && !self.free(x + sx - dx, y + sy - dy))
                || (self.free(x - sx, y - sy) && !self.free(x - sx - dx, y - sy - dy))
        } else {
            (!self.free(x + sx, y + sy) && self.free(x + sx + dx, y + sy + dy))
                || (!self.free(x - sx, y - sy) && self.free(x - sx + dx, y - sy + dy))
        }
    }

    /// The goal's column if it is on row `y`: where a row scan must stop.
    #[inline(always)]
    fn goal_x(&self, y: i32) -> Option<i32> {
        (y == self.gy).then_some(self.gx)
    }

    /// The goal's row if it is on column `x`: where a column scan must stop.
    #[inline(always)]
    fn goal_y(&self, x: i32) -> Option<i32> {
        (x == self.gx).then_some(self.gy)
    }

    /// A straight scan from (x, y) along its row, east (`EAST`) or west, to the next jump
    /// point, 64 cells at a time on the grid's stop tables.
    #[inline(always)]
    fn row<const EAST: bool>(&self, x: i32, y: i32) -> Option<(i32, i32)> {
        let (pos, wall) = self.grid.scan_row::<EAST>(y, x, STRICT, self.goal_x(y));
        (!wall).then_some((pos, y))
    }

    /// [`Jumper::row`] along the column, south (`SOUTH`) or north.
    #[inline(always)]
    fn col<const SOUTH: bool>(&self, x: i32, y: i32) -> Option<(i32, i32)> {
        let (pos, wall) = self.grid.scan_col::<SOUTH>(x, y, STRICT, self.goal_y(x));
        (!wall).then_some((x, pos))
    }

    /// A straight scan from (x, y) in direction (dx, 0) or (0, dy).
    #[cfg(test)]
    fn straight(&self, x: i32, y: i32, dx: i32, dy: i32) -> Option<(i32, i32)> {
        match (dx, dy) {
            (1, 0) => self.row::<true>(x, y),
            (-1, 0) => self.row::<false>(x, y),
            (0, 1) => self.col::<true>(x, y),
            _ => self.col::<false>(x, y),
        }
    }

    /// [`Jumper::jump`] with the cost of the jump.
    #[inline(always)]
    fn successor(&self, x: i32, y: i32, d: usize) -> Option<(i32, i32, f64)> {
        let (nx, ny) = self.jump(x, y, d)?;
        let steps = (nx - x).abs().max((ny - y).abs()) as f64;
        let cost = if DX[d] != 0 && DY[d] != 0 {
            steps * SQRT2
        } else {
            steps
        };
        Some((nx, ny, cost))
    }

    /// Scans from (x, y) in direction `d` to the next jump point; the first step must be
    /// legal (the successor tables leave out the others). One specialised loop per
    /// direction, so the scans inline with their direction fixed.
    #[inline(always)]
    fn jump(&self, x: i32, y: i32, d: usize) -> Option<(i32, i32)> {
        match d {
            0 => self.row::<true>(x, y),
            1 => self.diagonal::<true, true>(x, y),
            2 => self.col::<true>(x, y),
            3 => self.diagonal::<false, true>(x, y),
            4 => self.row::<false>(x, y),
            5 => self.diagonal::<false, false>(x, y),
            6 => self.col::<false>(x, y),
            _ => self.diagonal::<true, false>(x, y),
        }
    }

    /// A diagonal jump towards east (`EAST`) or west and south (`SOUTH`) or north.
    #[inline(always)]
    fn diagonal<const EAST: bool, const SOUTH: bool>(
        &self,
        mut x: i32,
        mut y: i32,
    ) -> Option<(i32, i32)> {
        let dx = if EAST { 1 } else { -1 };
        let dy = if SOUTH { 1 } else { -1 };
        loop {
            x += dx;
            y += dy;
            if x == self.gx && y == self.gy {
                return Some((x, y));
            }
            if !STRICT
                && ((!self.free(x - dx, y) && self.free(x - dx, y + dy))
                    || (!self.free(x, y - dy) && self.free(x + dx, y - dy)))
            {
                return Some((x, y));
            }
            // The scans also tell whether the two cells beside the next step are free: a
            // scan that stops at a wall one step away found it blocked.
            let (east, east_wall) = self.grid.scan_row::<EAST>(y, x, STRICT, self.goal_x(y));
            if !east_wall {
                return Some((x, y));
            }
            let (south, south_wall) = self.grid.scan_col::<SOUTH>(x, y, STRICT, self.goal_y(x));
            if !south_wall {
                return Some((x, y));
            }
            let step = if STRICT {
                east != x + dx && south != y + dy && self.free(x + dx, y + dy)
            } else {
                self.free(x + dx, y + dy)
            };
            if !step {
                return None;
            }
        }
    }

    /// A JPS2 diagonal jump towards east (`EAST`) or west and south (`SOUTH`) or north:
    /// where a straight scan from a diagonal cell finds a jump point, that jump point is
    /// the successor (the diagonal cell is not a node) and the diagonal goes on. Stops at
    /// the goal, at a wall, or (cut) at a diagonal forced neighbour, which stays a node.
    #[inline(always)]
    fn diagonal2<const EAST: bool, const SOUTH: bool>(
        &self,
        mut x: i32,
        mut y: i32,
        out: &mut Vec<Found>,
    ) {
        let dx = if EAST { 1 } else { -1 };
        let dy = if SOUTH { 1 } else { -1 };
        let d = crate::grid::dir_of(dx, dy).expect("a unit move");
        let (hd, vd) = (if EAST { 0 } else { 4 }, if SOUTH { 2 } else { 6 });
        let mut k = 0;
        loop {
            x += dx;
            y += dy;
            k += 1;
            let diag = k as f64 * SQRT2;
            if x == self.gx && y == self.gy {
                out.push((x, y, diag, 0, d));
                return;
            }
            if !STRICT
                && ((!self.free(x - dx, y) && self.free(x - dx, y + dy))
                    || (!self.free(x, y - dy) && self.free(x + dx, y - dy)))
            {
                out.push((x, y, diag, 0, d));
                return;
            }
            let (jx, east_wall) = self.grid.scan_row::<EAST>(y, x, STRICT, self.goal_x(y));
            if !east_wall {
                out.push((jx, y, diag, (jx - x).abs(), hd));
            }
            let (jy, south_wall) = self.grid.scan_col::<SOUTH>(x, y, STRICT, self.goal_y(x));
            if !south_wall {
                out.push((x, jy, diag, (jy - y).abs(), vd));
            }
            // As in [`Jumper::diagonal`]: a scan that stopped at a wall one step away found
            // the cell beside the next step blocked.
            let beside_blocked = (east_wall && jx == x + dx) || (south_wall && jy == y + dy);
            if (STRICT && beside_blocked) || !self.free(x + dx, y + dy) {
                return;
            }
        }
    }

    /// The scalar form of a straight scan (cell by cell), kept as the reference the bit
    /// scan is tested against.
    #[cfg(test)]
    fn straight_scalar(&self, mut x: i32, mut y: i32, dx: i32, dy: i32) -> Option<(i32, i32)> {
        loop {
            if !self.step_ok(x, y, dx, dy) {
                return None;
            }
            x += dx;
            y += dy;
            if (x == self.gx && y == self.gy) || self.straight_forced(x, y, dx, dy) {
                return Some((x, y));
            }
        }
    }
}

impl Searcher {
    /// JPS reusing this searcher's buffers: the form to call when one map is queried
    /// many times.
    ///
    /// ```rust
    /// use jpiaco::{formats::map::parse_map, Rule, Searcher};
    ///
    /// let grid = parse_map("000\n010\n000\n").unwrap();
    /// let (start, goal) = (grid.index(0, 0), grid.index(2, 2));
    /// let mut searcher = Searcher::new();
    ///
    /// // `strict` may not cut the wall's corners: four straight steps round it.
    /// let strict = searcher.jps(&grid, start, goal, Rule::Strict);
    /// assert!(strict.found);
    /// assert_eq!(strict.length, 4.0);
    ///
    /// // `cut` may: the two steps round a corner become one diagonal.
    /// let cut = searcher.jps(&grid, start, goal, Rule::Cut);
    /// assert_eq!(cut.length, 2.0 + std::f64::consts::SQRT_2);
    /// assert_eq!(cut.path.len(), 4);
    /// ```
    ///
    /// Under `4` this is the four-connected JPS ([`Searcher::jps4`]); under `one`, where
    /// no JPS is defined, A* (the exact searches by rule: [`crate::search::Exact::under`]).
    pub fn jps(&mut self, grid: &Grid, start: u32, goal: u32, rule: Rule) -> SearchResult {
        if !grid.uniform() {
            // Jumps assume every step costs its length: with cell costs, A*.
            return self.astar(grid, start, goal, rule);
        }
        match rule {
            Rule::Strict => self.jps_under::<true>(grid, start, goal),
            Rule::Cut => self.jps_under::<false>(grid, start, goal),
            Rule::Four => self.jps4(grid, start, goal),
            Rule::One => self.astar(grid, start, goal, rule),
        }
    }

    /// [`Searcher::jps`] under `strict` (`STRICT`) or `cut`.
    fn jps_under<const STRICT: bool>(
        &mut self,
        grid: &Grid,
        start: u32,
        goal: u32,
    ) -> SearchResult {
        let (gx, gy) = grid.coords(goal);
        let j = Jumper::<STRICT>::new(grid, goal);
        let rule = Rule::of_strict(STRICT);
        let table = successor_table(rule);
        let follow_single = !STRICT && grid.mostly_narrow();
        self.jump_search(grid, start, goal, rule, Corners::None, |s, c, x, y| {
            let nb = grid.neighbourhood(x, y);
            let jump = |x, y, d| j.successor(x, y, d);
            if follow_single {
                let node = (c, x, y, nb);
                return s.follow_single(grid, table, goal, node, jump, jump, |_| {});
            }
            if in_corridor(nb) {
                return s.follow_corridor(grid, table, goal, (c, x, y, nb), jump, |_| {});
            }
            let mut dirs = table[c.dir as usize][nb];
            while dirs != 0 {
                let d = dirs.trailing_zeros() as usize;
                dirs &= dirs - 1;
                if let Some((nx, ny, cost)) = j.successor(x, y, d) {
                    let n = grid.index(nx as u32, ny as u32);
                    let h = octile(nx as u32, ny as u32, gx, gy);
                    s.relax(n, c.g + cost, h, c.idx, d as u8);
                }
            }
            0
        })
    }

    /// [`Searcher::follow_corridor`] under `strict` with JPS's scans, for the searches
    /// that jump otherwise (JPS2's diagonals, the tables of JPS+ and JPS2+): under
    /// `strict` a corridor cell has no diagonal way on (a diagonal needs both its sides
    /// free), and a corridor's straight scans are short and read the small bit rows, where
    /// a table would make each followed node's entries a cache miss on the critical path
    /// (a push fetches them ahead of the pop; JPS+ following with its own table was
    /// slower than not following at all: docs/bench/performance.md, "Corridors followed").
    pub(crate) fn follow_strict_corridor(
        &mut self,
        grid: &Grid,
        goal: u32,
        node: (Popped, i32, i32, Neighbourhood),
        pushed: impl FnMut(u32),
    ) -> u32 {
        let j = Jumper::<true>::new(grid, goal);
        let jump = |x, y, d| j.successor(x, y, d);
        self.follow_corridor(
            grid,
            successor_table(Rule::Strict),
            goal,
            node,
            jump,
            pushed,
        )
    }

    /// Expands node `c` at (x, y), a corridor cell (neighbourhood `nb`), and then, as long
    /// as the jump point it leads to is a corridor cell too with a single way on (and not
    /// the goal), that one, at once, without the open list; returns how many nodes it
    /// expanded besides `c`. `jump(x, y, d)` is the search's jump from a node, with its
    /// cost; `pushed` sees every node offered to the open list.
    ///
    /// In a maze nearly every jump point is a corridor corner with one way on, and each
    /// would cost a push, a walk to the next bucket of the open list and a pop. Expanding
    /// a node before its turn keeps every length exact: its
    /// successors only get the costs of real paths, and if a cheaper path to the node
    /// turns up later, it is pushed as usual and expanded again. A node followed while
    /// open keeps its dearer entry, which the pops then skip ([`Searcher::relax_unqueued`]).
    /// Open areas have next to no corridor cells, so elsewhere this costs one test per
    /// expansion. Under `cut` a maze's jump points lie before its corners, with a
    /// diagonal way on beside the straight one, so this finds little to follow there:
    /// on such maps JPS follows single successors instead ([`Searcher::follow_single`]).
    #[inline(never)]
    pub(crate) fn follow_corridor(
        &mut self,
        grid: &Grid,
        table: &SuccessorTable,
        goal: u32,
        node: (Popped, i32, i32, Neighbourhood),
        mut jump: impl FnMut(i32, i32, usize) -> Option<(i32, i32, f64)>,
        mut pushed: impl FnMut(u32),
    ) -> u32 {
        let (gx, gy) = grid.coords(goal);
        let (mut c, mut x, mut y, mut nb) = node;
        let mut followed = 0;
        loop {
            let mut dirs = table[c.dir as usize][nb];
            let mut next = None;
            while dirs != 0 {
                let d = dirs.trailing_zeros() as usize;
                dirs &= dirs - 1;
                let Some((nx, ny, cost)) = jump(x, y, d) else {
                    continue;
                };
                let n = grid.index(nx as u32, ny as u32);
                let g = c.g + cost;
                if next.is_none() && n != goal {
                    let nbn = grid.neighbourhood(nx, ny);
                    if in_corridor(nbn) && table[d][nbn].count_ones() == 1 {
                        if self.relax_unqueued(n, g, c.idx, d as u8) {
                            let p = Popped {
                                idx: n,
                                g,
                                dir: d as u8,
                            };
                            next = Some((p, nx, ny, nbn));
                        }
                        continue;
                    }
                }
                pushed(n);
                let h = octile(nx as u32, ny as u32, gx, gy);
                self.relax(n, g, h, c.idx, d as u8);
            }
            let Some(t) = next else {
                return followed;
            };
            (c, x, y, nb) = t;
            followed += 1;
        }
    }
}

/// A node [`Searcher::follow_single`] expands or pushes: its cell and coordinates, its
/// cost from the start, its octile distance to the goal and the direction of its last
/// move.
#[derive(Clone, Copy)]
struct Successor {
    n: u32,
    x: i32,
    y: i32,
    g: f64,
    h: f64,
    d: u8,
}

impl Searcher {
    /// [`Searcher::follow_single`] under `cut` with JPS's scans after the node's own
    /// jumps, `first_jump` (JPS+'s table).
    pub(crate) fn follow_single_cut(
        &mut self,
        grid: &Grid,
        goal: u32,
        node: (Popped, i32, i32, Neighbourhood),
        first_jump: impl FnMut(i32, i32, usize) -> Option<(i32, i32, f64)>,
        pushed: impl FnMut(u32),
    ) -> u32 {
        let j = Jumper::<false>::new(grid, goal);
        let jump = |x, y, d| j.successor(x, y, d);
        let table = successor_table(Rule::Cut);
        self.follow_single(grid, table, goal, node, first_jump, jump, pushed)
    }

    /// Expands node `c` at (x, y) (neighbourhood `nb`) with `first_jump`, the search's
    /// jump; if it has a single successor, expands that one at once with `jump`, and so
    /// on while each node has a single successor; returns how many nodes it expanded
    /// besides `c`. A single successor is pushed instead (relaxed: a node it does not
    /// improve stays as it is), and the chain ends, at the goal, at a cell with more than
    /// four free neighbours, or at a node already seen in the query (open, closed or
    /// followed: so a chain never comes round to a node twice, and leaves no stale entry
    /// behind); `pushed` sees every node pushed.
    ///
    /// This is [`Searcher::follow_corridor`] for `cut` in a maze, where a corridor's jump
    /// points lie before its corners with two ways on, straight into the corner, which
    /// dies there, and diagonally round it: their single successor only shows once both
    /// are scanned. Expanding it early keeps every length exact, as there.
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn follow_single(
        &mut self,
        grid: &Grid,
        table: &SuccessorTable,
        goal: u32,
        node: (Popped, i32, i32, Neighbourhood),
        mut first_jump: impl FnMut(i32, i32, usize) -> Option<(i32, i32, f64)>,
        mut jump: impl FnMut(i32, i32, usize) -> Option<(i32, i32, f64)>,
        mut pushed: impl FnMut(u32),
    ) -> u32 {
        let (c, x, y, nb) = node;
        let here = Successor {
            n: c.idx,
            x,
            y,
            g: c.g,
            h: 0.0,
            d: c.dir,
        };
        let dirs = table[c.dir as usize][nb];
        let Some(mut t) = self.successors(grid, goal, here, dirs, &mut first_jump, &mut pushed)
        else {
            return 0;
        };
        let mut parent = c.idx;
        let mut followed = 0;
        loop {
            let nb = grid.neighbourhood(t.x, t.y);
            if t.n == goal || !nb_narrow(nb) || !self.unseen(t.n) {
                pushed(t.n);
                self.relax(t.n, t.g, t.h, parent, t.d);
                return followed;
            }
            // Unseen, so recorded whatever its cost.
            self.relax_unqueued(t.n, t.g, parent, t.d);
            followed += 1;
            let dirs = table[t.d as usize][nb];
            let Some(next) = self.successors(grid, goal, t, dirs, &mut jump, &mut pushed) else {
                return followed;
            };
            parent = t.n;
            t = next;
        }
    }

    /// The successors of node `from` in directions `dirs`: pushed if there are several
    /// (`pushed` sees each), returned if there is one. The first is held back until a
    /// second one shows.
    #[inline(always)]
    fn successors(
        &mut self,
        grid: &Grid,
        goal: u32,
        from: Successor,
        mut dirs: u8,
        jump: &mut impl FnMut(i32, i32, usize) -> Option<(i32, i32, f64)>,
        pushed: &mut impl FnMut(u32),
    ) -> Option<Successor> {
        let (gx, gy) = grid.coords(goal);
        let mut held: Option<Successor> = None;
        let mut many = false;
        while dirs != 0 {
            let d = dirs.trailing_zeros() as usize;
            dirs &= dirs - 1;
            let Some((nx, ny, cost)) = jump(from.x, from.y, d) else {
                continue;
            };
            let t = Successor {
                n: grid.index(nx as u32, ny as u32),
                x: nx,
                y: ny,
                g: from.g + cost,
                h: octile(nx as u32, ny as u32, gx, gy),
                d: d as u8,
            };
            if !many {
                let Some(first) = held.take() else {
                    held = Some(t);
                    continue;
                };
                many = true;
                pushed(first.n);
                self.relax(first.n, first.g, first.h, from.n, first.d);
            }
            pushed(t.n);
            self.relax(t.n, t.g, t.h, from.n, t.d);
        }
        held
    }
}

/// Whether a cell with neighbourhood `nb` has at most two free neighbours: a corridor
/// cell, where a jump search arriving from one side has at most one way on.
#[inline(always)]
pub(crate) fn in_corridor(nb: Neighbourhood) -> bool {
    nb_free_count(nb) <= 2
}

impl Searcher {
    /// JPS2 (Harabor and Grastien, ICAPS 2014): JPS whose diagonal jumps do not stop at
    /// the cells where a straight scan finds a jump point, but generate that jump point
    /// directly, with the diagonal cell as a corner of the edge. Same lengths as
    /// [`Searcher::jps`] under both rules, with fewer expansions where diagonals meet
    /// many straight jump points (under `cut`, diagonal forced neighbours stay nodes).
    ///
    /// Under `cut` on a map whose free cells are mostly narrow ([`Grid::mostly_narrow`]:
    /// a maze, or random walls on about half the cells) it is JPS, and JPS2+ is JPS+: every
    /// node expanded as they expand it there, where a node's single successor is expanded
    /// at once, without the open list. JPS2's own expansion prunes more of a maze's
    /// expansions but follows none, so each costs a push and a pop: it measured slower
    /// than JPS there, and JPS2+ far slower in wasm than natively, most likely its table
    /// read on every pop, which natively a prefetch at the push hides and wasm has no
    /// prefetch for (docs/bench/performance.md, "Single successors followed").
    ///
    /// ```rust
    /// use jpiaco::{formats::map::parse_map, Rule, Searcher};
    ///
    /// let grid = parse_map("0000\n0100\n0000\n").unwrap();
    /// let r = Searcher::new().jps2(&grid, grid.index(0, 0), grid.index(3, 2), Rule::Strict);
    /// assert_eq!(r.length, 3.0 + std::f64::consts::SQRT_2);
    /// ```
    ///
    /// Under `4` and `one`, where JPS2 is not defined, this is [`Searcher::jps`] (the
    /// four-connected JPS, or A*).
    pub fn jps2(&mut self, grid: &Grid, start: u32, goal: u32, rule: Rule) -> SearchResult {
        if !grid.uniform() {
            return self.astar(grid, start, goal, rule);
        }
        match rule.jump_strict() {
            Some(true) => self.jps2_under::<true>(grid, start, goal),
            Some(false) => self.jps2_under::<false>(grid, start, goal),
            None => self.jps(grid, start, goal, rule),
        }
    }

    /// [`Searcher::jps2`] under `strict` (`STRICT`) or `cut`.
    fn jps2_under<const STRICT: bool>(
        &mut self,
        grid: &Grid,
        start: u32,
        goal: u32,
    ) -> SearchResult {
        let (gx, gy) = grid.coords(goal);
        let j = Jumper::<STRICT>::new(grid, goal);
        let rule = Rule::of_strict(STRICT);
        let table = successor_table(rule);
        let follow_single = !STRICT && grid.mostly_narrow();
        let mut found: Vec<Found> = Vec::new();
        self.jump_search(grid, start, goal, rule, Corners::PutBack, |s, c, x, y| {
            let nb = grid.neighbourhood(x, y);
            if STRICT && in_corridor(nb) {
                return s.follow_strict_corridor(grid, goal, (c, x, y, nb), |_| {});
            }
            if follow_single {
                // A maze under `cut`: JPS's expansion ([`Searcher::jps2`]).
                let jump = |x, y, d| j.successor(x, y, d);
                let node = (c, x, y, nb);
                return s.follow_single(grid, table, goal, node, jump, jump, |_| {});
            }
            let mut dirs = table[c.dir as usize][nb];
            while dirs != 0 {
                let d = dirs.trailing_zeros() as usize;
                dirs &= dirs - 1;
                found.clear();
                match d {
                    1 => j.diagonal2::<true, true>(x, y, &mut found),
                    3 => j.diagonal2::<false, true>(x, y, &mut found),
                    5 => j.diagonal2::<false, false>(x, y, &mut found),
                    7 => j.diagonal2::<true, false>(x, y, &mut found),
                    _ => {
                        if let Some((nx, ny)) = j.jump(x, y, d) {
                            let steps = (nx - x).abs().max((ny - y).abs());
                            found.push((nx, ny, 0.0, steps, d as u8));
                        }
                    }
                }
                for &(nx, ny, diag, straight, last) in &found {
                    let n = grid.index(nx as u32, ny as u32);
                    let g = c.g + diag + straight as f64;
                    s.relax(n, g, octile(nx as u32, ny as u32, gx, gy), c.idx, last);
                }
            }
            0
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::search::astar::dijkstra;

    #[test]
    fn bit_scans_match_the_scalar_scan() {
        use crate::rng::Rng;
        let mut rng = Rng::new(5);
        for (w, h) in [(5, 4), (63, 3), (64, 5), (65, 70), (130, 9), (1, 130)] {
            for density in [0.1, 0.35] {
                let mut g = Grid::new(w, h).unwrap();
                for y in 0..h {
                    for x in 0..w {
                        if rng.next_f64() < density {
                            g.set_blocked(x, y, true);
                        }
                    }
                }
                check::<true>(&g, &mut rng);
                check::<false>(&g, &mut rng);
            }
        }
    }

    /// 200 random straight scans on `g`, bit scan against the scalar one.
    fn check<const STRICT: bool>(g: &Grid, rng: &mut crate::rng::Rng) {
        let (w, h) = (g.width(), g.height());
        for _ in 0..200 {
            let (gx, gy) = (rng.below(w) as i32, rng.below(h) as i32);
            let j = Jumper::<STRICT> { grid: g, gx, gy };
            let (x, y) = (rng.below(w) as i32, rng.below(h) as i32);
            for (dx, dy) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
                assert_eq!(
                    j.straight(x, y, dx, dy),
                    j.straight_scalar(x, y, dx, dy),
                    "{w}x{h} strict={STRICT} from ({x},{y}) dir ({dx},{dy}) goal ({gx},{gy})"
                );
            }
        }
    }

    #[test]
    fn waypoint_results_equal_cell_by_cell_results() {
        use crate::rng::Rng;
        let mut rng = Rng::new(9);
        let mut searcher = Searcher::new();
        for _ in 0..200 {
            let (w, h) = (2 + rng.below(30), 2 + rng.below(30));
            let mut g = Grid::new(w, h).unwrap();
            for y in 0..h {
                for x in 0..w {
                    if rng.next_f64() < 0.3 {
                        g.set_blocked(x, y, true);
                    }
                }
            }
            let (s, t) = (rng.below(w * h), rng.below(w * h));
            if !g.free_index(s) || !g.free_index(t) {
                continue;
            }
            for rule in [Rule::Strict, Rule::Cut] {
                let r = searcher.jps(&g, s, t, rule);
                let again =
                    SearchResult::finish(&g, r.path.clone(), r.generated.clone(), r.expanded);
                assert_eq!(r, again);
            }
        }
    }

    #[test]
    fn under_cut_a_single_successor_in_a_maze_is_expanded_without_a_push() {
        // An S-shaped corridor: east along the top row, down the last column, west along
        // the bottom row. Under `cut`, the start's single successor is (3, 0), which has
        // two ways on, east into the corner (which dies there) and round it to (4, 1);
        // (4, 1) has one, to (3, 2), and that one the goal: all three are expanded at
        // once, and only the start and the goal are pushed.
        let grid = crate::formats::map::parse_map("00000\n11110\n00000\n").unwrap();
        assert!(grid.mostly_narrow());
        let (start, goal) = (grid.index(0, 0), grid.index(0, 2));
        let best = dijkstra(&grid, start, goal, Rule::Cut).length;
        let table = crate::search::jps_plus::JumpTable::build(&grid, Rule::Cut);
        let mut s = Searcher::new();
        // JPS2 and JPS2+ expand as JPS and JPS+ do in a maze under `cut`.
        for name in ["jps", "jpsplus", "jps2", "jps2plus"] {
            let r = match name {
                "jps" => s.jps(&grid, start, goal, Rule::Cut),
                "jpsplus" => s.jps_plus(&grid, &table, start, goal),
                "jps2" => s.jps2(&grid, start, goal, Rule::Cut),
                _ => s.jps2_plus(&grid, &table, start, goal),
            };
            assert!((r.length - best).abs() < 1e-9, "{name}");
            assert_eq!((r.expanded, s.pushes), (5, 2), "{name}");
        }
        // Under `strict` the corridor's corners are jump points of their own, pushed.
        let r = s.jps(&grid, start, goal, Rule::Strict);
        assert_eq!(r.length, dijkstra(&grid, start, goal, Rule::Strict).length);
    }

    #[test]
    fn start_is_goal() {
        let g = Grid::new(3, 3).unwrap();
        let r = jps(&g, 4, 4, Rule::Strict);
        assert!(r.found);
        assert_eq!(r.path, vec![4]);
        assert_eq!(r.length, 0.0);
    }

    #[test]
    fn around_a_wall_matches_dijkstra() {
        let mut g = Grid::new(12, 9).unwrap();
        for y in 0..7 {
            g.set_blocked(5, y, true);
        }
        for rule in [Rule::Strict, Rule::Cut] {
            let a = jps(&g, 0, g.index(11, 0), rule);
            let b = dijkstra(&g, 0, g.index(11, 0), rule);
            assert!(a.found);
            assert!((a.length - b.length).abs() < 1e-9, "{rule}");
            crate::grid::metrics::validate_path(&g, &a.path, 0, g.index(11, 0), rule).unwrap();
            // Jump points are a subset of generated nodes and fewer than A*'s.
            assert!(a.generated.len() < b.generated.len());
        }
    }
}
