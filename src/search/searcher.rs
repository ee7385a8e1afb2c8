//! What the exact searches share: their result and the per-cell state reused across queries.
//!
//! JPS, A* and Dijkstra alike, so one query costs its work, not the map size. The open list
//! they share is in `open_list.rs`.

use crate::grid::metrics::{length_of_counts, path_metrics, turning_points, PathMetrics};
use crate::grid::{dir_of, free_distance, Grid, Rule, DY};
use crate::search::landmarks::Landmarks;
use crate::search::open_list::{OpenList, OpenNode};

/// The answer of one exact search.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SearchResult {
    /// Whether the goal is reachable from the start; when it is not, `path` is empty and
    /// `length` is 0.
    pub found: bool,
    /// Length of `path` (0 when not found).
    pub length: f64,
    /// Every cell from start to goal.
    pub path: Vec<u32>,
    /// Start, the cells where the path turns, and goal.
    pub jump_points: Vec<u32>,
    /// Every node the search generated, once each: put on its open list or, by a jump
    /// search following a corridor or a single successor, expanded on the way (for JPS:
    /// jump points).
    pub generated: Vec<u32>,
    /// Nodes taken off the open list and expanded.
    pub expanded: u32,
    /// Length, turns and turn angles of `path`, for comparing it with a colony's path.
    pub metrics: PathMetrics,
}

impl SearchResult {
    /// The result for `path` (empty when not found) with its metrics and turning points.
    pub fn finish(grid: &Grid, path: Vec<u32>, generated: Vec<u32>, expanded: u32) -> Self {
        let found = !path.is_empty();
        let metrics = path_metrics(grid, &path);
        SearchResult {
            found,
            length: metrics.length,
            jump_points: turning_points(grid, &path),
            path,
            generated,
            expanded,
            metrics,
        }
    }
}

impl SearchResult {
    /// [`SearchResult::finish`] for a path given by its waypoints (each consecutive pair on
    /// one straight or diagonal line, as JPS returns them): the metrics and turning points
    /// come from the segments, not cell by cell, and equal those of the full path.
    /// `segments` is scratch space, reused across queries (its contents are replaced).
    pub(crate) fn from_waypoints(
        grid: &Grid,
        waypoints: &[u32],
        segments: &mut Vec<Segment>,
        generated: Vec<u32>,
        expanded: u32,
    ) -> Self {
        // One pass over the segments: their metrics, turning points, and where each one's
        // cells lie in the path (first cell, index step, length). Each waypoint's
        // coordinates are computed once.
        let width = grid.width() as i32;
        let mut m = PathMetrics::default();
        let mut jump_points = Vec::with_capacity(waypoints.len());
        jump_points.extend(waypoints.first());
        segments.clear();
        let mut last: Option<u8> = None;
        let mut from_xy = waypoints.first().map_or((0, 0), |&c| grid.coords(c));
        for (k, w) in waypoints.windows(2).enumerate() {
            let (x0, y0) = from_xy;
            let (x1, y1) = grid.coords(w[1]);
            from_xy = (x1, y1);
            let (dx, dy) = (x1 as i32 - x0 as i32, y1 as i32 - y0 as i32);
            let steps = dx.unsigned_abs().max(dy.unsigned_abs());
            let d = dir_of(dx.signum(), dy.signum()).expect("waypoints differ");
            // The jump point searches run on uniform maps only: a step costs its length.
            if m.add_segment(last, d, steps, steps) {
                jump_points.push(waypoints[k]);
            }
            last = Some(d);
            segments.push((w[0], dy.signum() * width + dx.signum(), steps as usize));
        }
        // Every cell between consecutive waypoints, written in place, a block of cells at
        // a time: a path through a maze has thousands of segments of a few cells, and a
        // loop that stops at each one's exact length mispredicts its exit once per segment
        // (docs/bench/performance.md, "What makes the searches fast"). A block may run past its segment; the next segment's first
        // block overwrites that, and the last one's is cut off.
        let cells = (m.straight_steps + m.diagonal_steps) as usize;
        let mut path = Vec::new();
        if let Some(&first) = waypoints.first() {
            path = vec![0u32; 1 + cells + PATH_BLOCK];
            path[0] = first;
            let mut at = 1;
            for &(from, step, n) in segments.iter() {
                let mut done = 0;
                let mut c = from;
                while done < n {
                    let block = &mut path[at + done..at + done + PATH_BLOCK];
                    for (k, cell) in block.iter_mut().enumerate() {
                        *cell = c.wrapping_add_signed(step * (k as i32 + 1));
                    }
                    c = c.wrapping_add_signed(step * PATH_BLOCK as i32);
                    done += PATH_BLOCK;
                }
                at += n;
            }
            path.truncate(at);
        }
        if path.len() > 1 {
            jump_points.extend(waypoints.last());
        }
        debug_assert!(grid.uniform(), "waypoint paths come from uniform maps");
        m.length = length_of_counts(m.straight_cost, m.diagonal_cost);
        SearchResult {
            found: !path.is_empty(),
            length: m.length,
            jump_points,
            path,
            generated,
            expanded,
            metrics: m,
        }
    }
}

/// A segment of a path between two waypoints: its first cell, the index step along it
/// and its number of steps.
pub(crate) type Segment = (u32, i32, usize);

/// Cells [`SearchResult::from_waypoints`] writes per block.
const PATH_BLOCK: usize = 8;

/// Asks the processor to bring the cache line of `item` in ahead of use (a hint: no
/// effect on results; nothing on targets without a prefetch instruction, such as wasm).
/// The searches read a node's per-cell data (the JPS+ jump entries) only when it comes
/// off the open list, long after it was pushed: a miss on every expansion on big maps,
/// and on the critical path, since the next pushes depend on it.
#[inline(always)]
pub(crate) fn prefetch<T>(item: &T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: a prefetch reads nothing architecturally and cannot fault.
    unsafe {
        use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
        _mm_prefetch::<_MM_HINT_T0>(item as *const T as *const i8);
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = item;
}

/// The direction of the start node, which has no incoming move (directions are 0..8).
pub(crate) const NO_DIR: u8 = 8;

/// One cell's search state: its cost and how it was reached. Whether it belongs to the
/// current query lives apart, in [`Searcher::marks`], so the test that comes first on
/// every visit reads a small array that stays in cache, and a new node's state is only
/// written, never read.
#[derive(Clone, Copy, Default)]
pub(crate) struct Node {
    pub g: f64,
    /// The parent's index in the low [`PARENT_BITS`] bits, the direction of the move from
    /// it (JPS prunes by it; [`NO_DIR`] at the start) above them.
    link: u32,
}

/// Bits of a parent index in [`Node`]: enough for the largest map ([`crate::grid::MAX_SIDE`]
/// squared cells).
const PARENT_BITS: u32 = 24;
const _: () = assert!(
    (crate::grid::MAX_SIDE as u64).pow(2) <= 1 << PARENT_BITS,
    "a parent index must fit"
);

impl Node {
    /// The parent cell.
    #[inline]
    pub fn parent(&self) -> u32 {
        self.link & ((1 << PARENT_BITS) - 1)
    }

    /// The direction of the move from the parent.
    #[inline]
    pub fn dir(&self) -> u8 {
        (self.link >> PARENT_BITS) as u8
    }
}

/// Reusable per-cell search state. A generation stamp marks which entries belong to
/// the current query, so nothing is cleared between queries.
#[derive(Default)]
pub struct Searcher {
    pub(crate) nodes: Vec<Node>,
    /// Per cell: `2 * generation` when seen in the current query, plus 1 once closed.
    /// Two bytes a cell (512 KiB on 512x512), apart from `nodes`, so it stays in cache.
    marks: Vec<u16>,
    generation: u16,
    /// Whether this query lowered an open node's cost without lowering its f (both land
    /// on the same point of the tie grid, [`tie_grid`]), or without a new entry
    /// ([`Searcher::relax_unqueued`]):
    /// only then can a superseded entry come off the open list before the node's current
    /// one (or instead of none), and [`Searcher::pop_open`] must compare costs.
    f_collision: bool,
    /// Steps per unit of the grid f is put on before it orders the open list
    /// ([`tie_grid`]), for the map size the buffers were made for (set with them).
    f_grid: f64,
    /// One step of that grid, `1 / f_grid` (a power of two, so multiplying by it is exact,
    /// and no division is on the push path).
    f_step: f64,
    /// The weighted step count [`tie_grid`] was sized for (cells times the highest cost).
    tie_cells: usize,
    open: OpenList,
    pub(crate) generated: Vec<u32>,
    /// How many nodes the last query generated: the next query's `generated` starts with
    /// that capacity, so it rarely grows (queries on one map generate similar numbers).
    generated_hint: usize,
    /// Landmark distances that strengthen the heuristic (see [`Searcher::set_landmarks`]).
    landmarks: Option<Landmarks>,
    /// The goal's landmark distances while a query uses them; empty otherwise.
    goal_row: Vec<i32>,
    /// Scratch space of the jump searches' results, kept so a query allocates only what
    /// it returns.
    pub(crate) scratch: PathScratch,
    /// Entries the query pushed (for the tests of what is expanded without a push).
    #[cfg(test)]
    pub(crate) pushes: usize,
}

/// What a jump search builds its result from: the jump points of the parent chain, the
/// same with JPS2's corners put back, and the segments between them.
#[derive(Default)]
pub(crate) struct PathScratch {
    pub waypoints: Vec<u32>,
    pub cornered: Vec<u32>,
    pub segments: Vec<Segment>,
}

/// Steps per unit of the grid the searches put f on, for a map of `cells` cells, so that
/// costs equal in exact arithmetic are equal on the open list, and its tie-break (the
/// deeper node first) applies to them.
///
/// Every length on the map is `a + b√2` for whole numbers of straight and diagonal steps
/// (on a map with costs, of cost-weighted steps: `cells` is then the map's cells times its
/// highest cost, [`Searcher::begin_costed`]).
/// As floats, two sums of the same steps can differ in their last bits (a node's g adds
/// its jumps in path order, octile distance is computed otherwise), and such a split tie
/// would come off in the order of its rounding instead of deepest first, which costs
/// expansions where a map has many equally short paths (random walls under `cut`:
/// docs/bench/performance.md, "f on a tie grid"). Two different lengths of paths of at
/// most `cells` steps differ by at least `1 / ((1 + √2) cells)` (for whole `p`, `q` not both 0,
/// `|p + q√2| |p - q√2| = |p² - 2q²| >= 1`), and the grid's step is at most a quarter of
/// that. The open list then returns a node whose f is within a step of the least; for a
/// node `n` that comes off at a cost above its least, a node `m` on its shortest path is
/// open at its least cost, and consistency gives `f(m) <= g*(n) + h(n)`, so
/// `g(n) - g*(n)` is below a step plus the float error: two path lengths closer than four
/// steps, so equal. Every node closes at its least cost and every search stays exact, as
/// long as the float error of a cost stays below about three steps: about 1e-11 on 512x512
/// against a step of 2^-22 (2.4e-7), so a tie splits only where the error straddles a
/// step's edge. On the largest maps (4096x4096, a step of 2^-28) a path of a million jumps
/// could gather more, as it could, without the grid, more than the gap between two lengths
/// (a limit of float costs, not of the grid).
fn tie_grid(cells: usize) -> f64 {
    let finest_gap = 1.0 / ((1.0 + std::f64::consts::SQRT_2) * cells.max(1) as f64);
    2f64.powi((4.0 / finest_gap).log2().ceil() as i32)
}

/// The last generation before the marks (`2 * generation + 1`) would overflow.
const MAX_GENERATION: u16 = u16::MAX / 2 - 1;

/// A node taken off the open list: its cell, its cost, and the direction of the move
/// that reached it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Popped {
    pub idx: u32,
    pub g: f64,
    pub dir: u8,
}

impl Searcher {
    /// An empty searcher; its buffers are sized to the map on the first query (and again
    /// only when the map's size changes).
    pub fn new() -> Self {
        Self::default()
    }

    /// Starts a query on a map of `n` cells.
    pub(crate) fn begin(&mut self, n: usize) {
        self.begin_costed(n, 1);
    }

    /// Starts a query on a map of `n` cells whose costs are at most `max_cost`: path
    /// lengths are then sums of up to `n * max_cost` weighted steps, and the tie grid is
    /// made finer to match ([`tie_grid`]).
    pub(crate) fn begin_costed(&mut self, n: usize, max_cost: u8) {
        let weighted = n * max_cost.max(1) as usize;
        if self.nodes.len() != n || self.tie_cells != weighted {
            self.nodes = vec![Node::default(); n];
            self.marks = vec![0; n];
            self.generation = 0;
            self.f_grid = tie_grid(weighted);
            self.f_step = 1.0 / self.f_grid;
            self.tie_cells = weighted;
        }
        self.generation += 1;
        if self.generation > MAX_GENERATION {
            self.marks.fill(0);
            self.generation = 1;
        }
        self.f_collision = false;
        // No landmark bound unless the query asks for one ([`Searcher::aim`]).
        self.goal_row.clear();
        self.open.clear();
        self.generated = Vec::with_capacity(self.generated_hint);
        #[cfg(test)]
        {
            self.pushes = 0;
        }
    }

    /// Lets the query that has just begun ([`Searcher::begin`]) towards `goal` under
    /// `rule` bound its heuristic with the landmarks, if there are any and they hold
    /// for `rule`. Not called by Dijkstra, which has no heuristic.
    ///
    /// # Panics
    /// If the landmarks were built for another map size.
    pub(crate) fn aim(&mut self, grid: &Grid, goal: u32, rule: Rule) {
        if let Some(lm) = &self.landmarks {
            assert!(
                lm.fits(grid),
                "the landmarks were built for another map size"
            );
            // On a map with cell costs distances are not symmetric (a step costs the cell it
            // enters), which the landmark bound assumes: none there.
            if lm.bounds(rule) && grid.uniform() {
                self.goal_row.extend_from_slice(lm.row(goal));
            }
        }
    }

    /// Sets the landmark table the exact searches (not Dijkstra) bound their heuristic
    /// with, or none; see [`crate::search::landmarks`]. The table must be of the map queried and
    /// is used only for queries under a rule it bounds ([`Landmarks::bounds`]).
    pub fn set_landmarks(&mut self, landmarks: Option<Landmarks>) {
        self.landmarks = landmarks;
    }

    /// The landmark table, if one is set.
    pub fn landmarks(&self) -> Option<&Landmarks> {
        self.landmarks.as_ref()
    }

    /// The nodes this query generated, for its result.
    #[inline]
    pub(crate) fn take_generated(&mut self) -> Vec<u32> {
        self.generated_hint = self.generated.len();
        std::mem::take(&mut self.generated)
    }

    #[inline]
    fn seen_mark(&self) -> u16 {
        self.generation * 2
    }

    /// Takes the next node to expand off the open list: skips entries that are closed or
    /// superseded by a cheaper one, and closes the node it returns.
    ///
    /// A node's entries were pushed with falling costs and so (its h fixed) f that never
    /// rises:
    /// its current entry comes off first, and every later one finds it closed. Only
    /// when two of its f collided ([`Searcher::f_collision`]) can a superseded entry
    /// come first; then the cost is checked against the node store.
    #[inline(always)]
    pub(crate) fn pop_open(&mut self) -> Option<Popped> {
        let closed = self.seen_mark() + 1;
        while let Some(e) = self.open.pop() {
            let i = e.idx as usize;
            if self.marks[i] == closed
                || (self.f_collision && e.not_g != !self.nodes[i].g.to_bits())
            {
                continue;
            }
            self.marks[i] = closed;
            return Some(Popped {
                idx: e.idx,
                g: f64::from_bits(!e.not_g),
                dir: e.dir,
            });
        }
        None
    }

    /// Offers node `i` with cost `g` from `parent`, reached by a move in direction `dir`;
    /// pushes it if it is new or cheaper.
    #[inline(always)]
    pub(crate) fn relax(&mut self, i: u32, g: f64, h: f64, parent: u32, dir: u8) {
        // Closed, or open at a cost as good: nothing to do (and no landmark row to read).
        let Some(was_open) = self.improves(i, g) else {
            return;
        };
        let h = self.bounded(i, h);
        let f = self.on_grid(g + h);
        if was_open && self.on_grid(self.nodes[i as usize].g + h).to_bits() == f.to_bits() {
            self.f_collision = true;
        }
        self.record(i, g, parent, dir, was_open);
        self.open.push(OpenNode::new(f, g, i, dir));
        #[cfg(test)]
        {
            self.pushes += 1;
        }
    }

    /// `f` rounded down to the query's tie grid ([`tie_grid`]).
    #[inline(always)]
    fn on_grid(&self, f: f64) -> f64 {
        // Through i64: a few branch-free instructions each way (f is finite,
        // non-negative and far below 2^63 steps of the grid).
        (f * self.f_grid) as i64 as f64 * self.f_step
    }

    /// Whether node `i` is not yet seen in this query.
    #[inline(always)]
    pub(crate) fn unseen(&self, i: u32) -> bool {
        self.marks[i as usize] < self.seen_mark()
    }

    /// [`Searcher::relax`] without the push, for a node its caller expands at once
    /// instead of through the open list: records node `i` if it is new or cheaper, and
    /// says whether it was.
    #[inline(always)]
    pub(crate) fn relax_unqueued(&mut self, i: u32, g: f64, parent: u32, dir: u8) -> bool {
        let Some(was_open) = self.improves(i, g) else {
            return false;
        };
        // An open node keeps a dearer entry, which now would come off as if current: let
        // every pop compare costs, so that entry is skipped.
        self.f_collision |= was_open;
        self.record(i, g, parent, dir, was_open);
        true
    }

    /// Whether cost `g` improves node `i` in this query: `None` when the node is closed
    /// or open at a cost as good, else whether it is open already.
    #[inline(always)]
    fn improves(&self, i: u32, g: f64) -> Option<bool> {
        let seen = self.seen_mark();
        let m = self.marks[i as usize];
        // Lower by less than a step of the tie grid is the same length, rounded otherwise
        // ([`tie_grid`]: different lengths lie four steps apart): no improvement, so no
        // superseded entry of an equal f, which would make every pop check the node.
        if m > seen || (m == seen && g >= self.nodes[i as usize].g - self.f_step) {
            return None;
        }
        Some(m == seen)
    }

    /// Writes node `i`'s cost and how it was reached; a node not yet open is marked seen
    /// and counted as generated.
    #[inline(always)]
    fn record(&mut self, i: u32, g: f64, parent: u32, dir: u8, was_open: bool) {
        if !was_open {
            self.marks[i as usize] = self.seen_mark();
            self.generated.push(i);
        }
        let link = parent | (dir as u32) << PARENT_BITS;
        self.nodes[i as usize] = Node { g, link };
    }

    /// The heuristic `h` of cell `i`, raised to its landmark bound when the query has one.
    #[inline(always)]
    fn bounded(&self, i: u32, h: f64) -> f64 {
        match &self.landmarks {
            Some(lm) if !self.goal_row.is_empty() => h.max(lm.bound(i, &self.goal_row)),
            _ => h,
        }
    }

    /// The chain of parents from `goal` back to `start`, in start-to-goal order.
    pub(crate) fn chain(&self, start: u32, goal: u32) -> Vec<u32> {
        let mut out = Vec::new();
        self.chain_into(start, goal, &mut out);
        out
    }

    /// [`Searcher::chain`] into `out`, which it empties first.
    pub(crate) fn chain_into(&self, start: u32, goal: u32, out: &mut Vec<u32>) {
        out.clear();
        out.push(goal);
        let mut c = goal;
        while c != start {
            c = self.nodes[c as usize].parent();
            out.push(c);
        }
        out.reverse();
    }
}

/// Whether a search's parent chain needs the corners of its edges put back: JPS2's edges
/// go diagonally, then straight ([`Searcher::put_back_corners`]).
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Corners {
    None,
    PutBack,
}

impl Searcher {
    /// The best-first loop every jump point search shares: from `start`, pop the best open
    /// node, stop at `goal`, else hand the node and its coordinates to `expand`, which
    /// relaxes its successors and returns how many other nodes it expanded on the way
    /// (0 unless it follows corridors or single successors). The result is built from the
    /// jump points of the chain.
    #[inline(always)]
    pub(crate) fn jump_search(
        &mut self,
        grid: &Grid,
        start: u32,
        goal: u32,
        rule: Rule,
        corners: Corners,
        mut expand: impl FnMut(&mut Searcher, Popped, i32, i32) -> u32,
    ) -> SearchResult {
        self.begin(grid.len());
        self.aim(grid, goal, rule);
        let (gx, gy) = grid.coords(goal);
        let (sx, sy) = grid.coords(start);
        self.relax(
            start,
            0.0,
            free_distance(rule, sx, sy, gx, gy),
            start,
            NO_DIR,
        );
        let mut expanded = 0u32;
        while let Some(c) = self.pop_open() {
            expanded += 1;
            if c.idx == goal {
                let mut t = std::mem::take(&mut self.scratch);
                self.chain_into(start, goal, &mut t.waypoints);
                let waypoints = match corners {
                    Corners::None => &t.waypoints,
                    Corners::PutBack => {
                        self.put_back_corners(grid, &t.waypoints, &mut t.cornered);
                        &t.cornered
                    }
                };
                let generated = self.take_generated();
                let r = SearchResult::from_waypoints(
                    grid,
                    waypoints,
                    &mut t.segments,
                    generated,
                    expanded,
                );
                self.scratch = t;
                return r;
            }
            let (x, y) = grid.coords(c.idx);
            expanded += expand(self, c, x as i32, y as i32);
        }
        let generated = self.take_generated();
        SearchResult::finish(grid, Vec::new(), generated, expanded)
    }

    /// A parent chain (`chain`, from start to goal) with the corner of every diagonal-then-
    /// straight edge of JPS2 put back, so each consecutive pair lies on one line; into
    /// `out`, which it empties first.
    pub(crate) fn put_back_corners(&self, grid: &Grid, chain: &[u32], out: &mut Vec<u32>) {
        out.clear();
        out.extend(chain.first());
        for w in chain.windows(2) {
            let (px, py) = grid.coords(w[0]);
            let (nx, ny) = grid.coords(w[1]);
            let (ddx, ddy) = (nx as i32 - px as i32, ny as i32 - py as i32);
            if ddx != 0 && ddy != 0 && ddx.abs() != ddy.abs() {
                let last = self.nodes[w[1] as usize].dir() as usize;
                let (cx, cy) = if DY[last] == 0 {
                    (px as i32 + ddx.signum() * ddy.abs(), ny as i32)
                } else {
                    (nx as i32, py as i32 + ddy.signum() * ddx.abs())
                };
                out.push(grid.index(cx as u32, cy as u32));
            }
            out.push(w[1]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lowered_cost_with_the_same_f_still_comes_off_first() {
        // f = g + h rounds both costs to the same float: the superseded entry (larger g)
        // is ahead of the current one at equal f, and must be skipped.
        let h = (1u64 << 53) as f64;
        assert_eq!(0.5 + h, 0.25 + h);
        let mut s = Searcher::new();
        s.begin(4);
        s.relax(2, 0.5, h, 0, 1);
        s.relax(2, 0.25, h, 1, 3);
        let p = s.pop_open().expect("the node is open");
        assert_eq!((p.idx, p.g, p.dir), (2, 0.25, 3));
        assert_eq!(s.nodes[2].parent(), 1);
        assert!(s.pop_open().is_none());
        // The next query starts clean.
        s.begin(4);
        assert!(!s.f_collision);
        s.relax(2, 0.5, 1.0, 0, 1);
        s.relax(2, 0.25, 1.0, 0, 1);
        assert_eq!(s.pop_open().map(|p| p.g), Some(0.25));
        assert!(s.pop_open().is_none());
    }

    #[test]
    fn an_open_node_expanded_at_once_leaves_no_entry_to_expand_again() {
        // Corridor following lowers an open node's cost and expands it without a push:
        // its old entry must then be skipped, not taken for the current one.
        let mut s = Searcher::new();
        s.begin(4);
        s.relax(2, 3.0, 1.0, 0, 1);
        assert!(s.relax_unqueued(2, 2.0, 1, 3));
        assert!(
            !s.relax_unqueued(2, 2.5, 0, 1),
            "a dearer path changes nothing"
        );
        assert_eq!((s.nodes[2].g, s.nodes[2].parent()), (2.0, 1));
        assert!(s.pop_open().is_none());
        // A cheaper path found later is pushed as usual.
        s.relax(2, 1.0, 1.0, 3, 5);
        assert_eq!(s.pop_open().map(|p| (p.idx, p.g, p.dir)), Some((2, 1.0, 5)));
    }

    #[test]
    fn costs_equal_but_for_rounding_are_a_tie_broken_by_depth() {
        use std::f64::consts::SQRT_2;
        // Seven diagonal steps added one at a time, and the same seven as one jump: equal
        // in exact arithmetic, not as floats.
        let one_by_one = (0..7).fold(0.0, |g, _| g + SQRT_2);
        let (g_b, h_b) = (2.0, 7.0 * SQRT_2 - 2.0);
        assert!(g_b + h_b < one_by_one, "the floats differ");
        let mut s = Searcher::new();
        s.begin(100);
        // Node 1 at that depth (h = 0), node 2 shallower with the smaller float f: the
        // deeper one comes off first, as for any tie.
        s.relax(2, g_b, h_b, 0, 0);
        s.relax(1, one_by_one, 0.0, 0, 0);
        assert_eq!(s.pop_open().map(|p| p.idx), Some(1));
        assert_eq!(s.pop_open().map(|p| p.idx), Some(2));
    }

    #[test]
    fn a_cost_lower_by_rounding_alone_is_no_improvement() {
        // The same length reached twice, the second sum a few bits lower: no second entry,
        // and no collision that would make every pop read the node store.
        let mut s = Searcher::new();
        s.begin(100);
        let g = (0..7).fold(0.0, |g, _| g + std::f64::consts::SQRT_2);
        s.relax(2, g, 1.0, 0, 0);
        s.relax(2, 7.0 * std::f64::consts::SQRT_2, 1.0, 1, 0);
        assert!(7.0 * std::f64::consts::SQRT_2 < g);
        assert_eq!(
            (s.pushes, s.f_collision, s.nodes[2].parent()),
            (1, false, 0)
        );
        // A real improvement (here by a diagonal less a straight step) is one.
        s.relax(2, g - (std::f64::consts::SQRT_2 - 1.0), 1.0, 3, 0);
        assert_eq!((s.pushes, s.nodes[2].parent()), (2, 3));
    }

    #[test]
    fn the_tie_grid_keeps_every_two_path_lengths_apart() {
        // Every length of a path of at most `cells` steps, a + b√2: two different ones lie
        // at least four steps of the grid apart, so rounding f down to the grid (one step
        // at most) never orders them otherwise.
        use std::f64::consts::SQRT_2;
        for cells in [1usize, 2, 5, 40, 300] {
            let grid = tie_grid(cells);
            let mut lengths: Vec<f64> = (0..=cells)
                .flat_map(|a| (0..=cells - a).map(move |b| a as f64 + b as f64 * SQRT_2))
                .collect();
            lengths.sort_by(f64::total_cmp);
            for w in lengths.windows(2) {
                let gap = w[1] - w[0];
                assert!(gap * grid >= 4.0, "{cells}: {w:?}");
            }
        }
    }

    #[test]
    fn marks_survive_the_generation_wrapping_round() {
        let mut s = Searcher::new();
        s.begin(3);
        s.relax(1, 1.0, 0.0, 0, 0);
        s.generation = MAX_GENERATION;
        s.begin(3);
        assert_eq!(s.generation, 1);
        assert!(s.marks.iter().all(|&m| m == 0));
        s.relax(1, 2.0, 0.0, 0, 0);
        assert_eq!(s.pop_open().map(|p| (p.idx, p.g)), Some((1, 2.0)));
    }
}
