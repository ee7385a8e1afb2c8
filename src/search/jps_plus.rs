//! JPS+ (Harabor and Grastien, ICAPS 2014): every cell's jump in every direction, precomputed.
//!
//! A query reads each jump instead of scanning for it (but along the corridors it follows,
//! where JPS's short scans beat a table read that no prefetch covers).
//!
//! A [`JumpTable`] holds, per cell and direction, the distance to the jump point that
//! online JPS ([`crate::search::jps`]) would stop at when it jumps from that cell in that
//! direction with no goal on the way, or, when the jump runs into a wall, how many legal
//! steps there are before it. The query then finds the goal geometrically: on a straight
//! ray, when the goal lies within reach; on a diagonal, when the goal's row or column lies
//! within reach, where it adds the cell on that row or column as a jump point (the
//! JPS+ "target" node), from which a straight jump reaches the goal.
//!
//! Both diagonal rules are supported: the table is built with the same forced-neighbour
//! and pruning rules as online JPS under its rule (`strict`: the JPS+ rules of the
//! paper; `cut`: Harabor and Grastien 2011, diagonal forced neighbours included).
//!
//! After one cell changes, [`JumpTable::update_cell`] recomputes only what can change:
//! the straight entries of the three rows and three columns through the cell, then the
//! diagonal entries from each affected cell backwards along its diagonal, as far as the
//! values keep changing. The result equals [`JumpTable::build`] on the new map.

use crate::grid::{octile, Grid, Rule, DX, DY, SQRT2};
use crate::search::jps::in_corridor;
use crate::search::searcher::Corners;
use crate::search::successors::successor_table;
use crate::search::{prefetch, SearchResult, Searcher};

/// Directions per cell.
const DIRS: usize = 8;

/// The straight directions (east, south, west, north) and the diagonal ones.
const STRAIGHT: [usize; 4] = [0, 2, 4, 6];
const DIAGONAL: [usize; 4] = [1, 3, 5, 7];

/// How far around an edited cell a diagonal entry may read the map directly: its own
/// step (one cell) and the diagonal forced neighbours of the next cell (two cells).
const DIAGONAL_REACH: i32 = 2;

/// Precomputed jumps for one map and one diagonal rule.
///
/// Entry `(cell, d)` is `k > 0` when the jump from `cell` in direction `d` stops at the
/// jump point `k` steps away, and `-k <= 0` when it meets a wall after `k` legal steps.
/// Blocked cells hold 0. Two bytes per entry: 16 bytes per cell.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JumpTable {
    width: u32,
    height: u32,
    rule: Rule,
    dist: Vec<i16>,
}

impl JumpTable {
    /// The table of `grid` under `rule`, from scratch: eight sweeps over the cells.
    ///
    /// ```rust
    /// use jpiaco::{search::jps_plus::JumpTable, formats::map::parse_map, Rule, Searcher};
    ///
    /// let grid = parse_map("000\n010\n000\n").unwrap();
    /// let table = JumpTable::build(&grid, Rule::Strict);
    /// let r = Searcher::new().jps_plus(&grid, &table, grid.index(0, 0), grid.index(2, 2));
    /// assert_eq!(r.length, 4.0);
    /// ```
    ///
    /// Under `4` and `one`, where JPS+ is not defined, the table holds no jumps and the
    /// searches that read it run as the four-connected JPS or A*
    /// ([`crate::search::Exact::under`]).
    pub fn build(grid: &Grid, rule: Rule) -> JumpTable {
        let (w, h) = (grid.width() as i32, grid.height() as i32);
        let jumps = rule.jump_strict().is_some();
        let mut t = JumpTable {
            width: grid.width(),
            height: grid.height(),
            rule,
            dist: vec![0; if jumps { grid.len() * DIRS } else { 0 }],
        };
        if !jumps {
            return t;
        }
        // Straight entries first: the diagonal ones read them.
        for d in STRAIGHT.into_iter().chain(DIAGONAL) {
            t.sweep(grid, d, 0..=w - 1, 0..=h - 1, &mut Vec::new());
        }
        t
    }

    /// The rule the table was built for.
    pub fn rule(&self) -> Rule {
        self.rule
    }

    /// Whether the table was built for a map of `grid`'s size.
    pub fn fits(&self, grid: &Grid) -> bool {
        (self.width, self.height) == (grid.width(), grid.height())
    }

    /// Brings the table in step with `grid` after cell (x, y) was blocked or freed
    /// ([`Grid::set_blocked`]); the table must have been in step before the edit. Costs
    /// a few rows and columns instead of the map.
    pub fn update_cell(&mut self, grid: &Grid, x: u32, y: u32) {
        assert!(self.fits(grid), "the table was built for another map size");
        if self.rule.jump_strict().is_none() {
            return;
        }
        let (w, h) = (self.width as i32, self.height as i32);
        let (x, y) = (x as i32, y as i32);
        // Straight entries: a cell's forced neighbours lie on the rows (columns) beside it.
        let mut changed = Vec::new();
        let rows = (y - 1).max(0)..=(y + 1).min(h - 1);
        let cols = (x - 1).max(0)..=(x + 1).min(w - 1);
        for d in [0, 4] {
            self.sweep(grid, d, 0..=w - 1, rows.clone(), &mut changed);
        }
        for d in [2, 6] {
            self.sweep(grid, d, cols.clone(), 0..=h - 1, &mut changed);
        }
        // Diagonal entries: those that read the map near the cell, and those whose next
        // cell's straight entries changed; then backwards while the values change.
        for d in DIAGONAL {
            let (dx, dy) = (DX[d], DY[d]);
            let mut seeds: Vec<(i32, i32)> =
                changed.iter().map(|&(cx, cy)| (cx - dx, cy - dy)).collect();
            for sy in y - DIAGONAL_REACH..=y + DIAGONAL_REACH {
                for sx in x - DIAGONAL_REACH..=x + DIAGONAL_REACH {
                    seeds.push((sx, sy));
                }
            }
            seeds.retain(|&(sx, sy)| grid.in_bounds(sx, sy));
            // Farther along the direction first, so a cell's next cell is final before it.
            seeds.sort_unstable_by_key(|&(sx, sy)| std::cmp::Reverse(sx * dx + sy * dy));
            seeds.dedup();
            for (mut px, mut py) in seeds {
                while grid.in_bounds(px, py) {
                    let v = self.value(grid, px, py, d);
                    let slot = self.slot(px, py, d);
                    if self.dist[slot] == v {
                        break;
                    }
                    self.dist[slot] = v;
                    px -= dx;
                    py -= dy;
                }
            }
        }
    }

    /// The eight entries of cell `c`, by direction.
    #[inline]
    fn entries(&self, c: u32) -> &[i16; DIRS] {
        let at = c as usize * DIRS;
        self.dist[at..at + DIRS].try_into().expect("eight entries")
    }

    #[inline]
    fn slot(&self, x: i32, y: i32, d: usize) -> usize {
        (y as usize * self.width as usize + x as usize) * DIRS + d
    }

    /// Entry `(x, y, d)`; 0 outside the map.
    #[inline]
    fn get(&self, x: i32, y: i32, d: usize) -> i16 {
        if x < 0 || y < 0 || x >= self.width as i32 || y >= self.height as i32 {
            0
        } else {
            self.dist[self.slot(x, y, d)]
        }
    }

    /// Recomputes direction `d` over the cells `xs` x `ys`, each after the cell it steps
    /// to, and pushes every cell whose entry changed.
    fn sweep(
        &mut self,
        grid: &Grid,
        d: usize,
        xs: std::ops::RangeInclusive<i32>,
        ys: std::ops::RangeInclusive<i32>,
        changed: &mut Vec<(i32, i32)>,
    ) {
        let far_first = |r: std::ops::RangeInclusive<i32>, step: i32| -> Vec<i32> {
            if step > 0 {
                r.rev().collect()
            } else {
                r.collect()
            }
        };
        let (xs, ys) = (far_first(xs, DX[d]), far_first(ys, DY[d]));
        for &y in &ys {
            for &x in &xs {
                let v = self.value(grid, x, y, d);
                let slot = self.slot(x, y, d);
                if self.dist[slot] != v {
                    self.dist[slot] = v;
                    changed.push((x, y));
                }
            }
        }
    }

    /// The entry of (x, y) in direction `d` from the map and the entry of the next cell.
    fn value(&self, grid: &Grid, x: i32, y: i32, d: usize) -> i16 {
        let (dx, dy) = (DX[d], DY[d]);
        let strict = self.rule == Rule::Strict;
        if !grid.free(x, y) || !grid.can_step(x, y, d as u8, self.rule) {
            return 0;
        }
        let (nx, ny) = (x + dx, y + dy);
        let jump_point = if dx == 0 || dy == 0 {
            straight_forced(grid, nx, ny, dx, dy, strict)
        } else {
            // A diagonal stops where a straight jump along either component finds a jump
            // point, or (cut) at a diagonal forced neighbour.
            let sx = crate::grid::dir_of(dx, 0).expect("unit move") as usize;
            let sy = crate::grid::dir_of(0, dy).expect("unit move") as usize;
            self.get(nx, ny, sx) > 0
                || self.get(nx, ny, sy) > 0
                || (!strict && diagonal_forced(grid, nx, ny, dx, dy))
        };
        if jump_point {
            return 1;
        }
        let next = self.get(nx, ny, d);
        if next > 0 {
            next + 1
        } else {
            next - 1
        }
    }
}

/// Whether (x, y), entered by a straight move (dx, dy), has a forced neighbour (the rules
/// of [`crate::search::jps`]).
fn straight_forced(grid: &Grid, x: i32, y: i32, dx: i32, dy: i32, strict: bool) -> bool {
    let (sx, sy) = (dy, dx);
    let free = |x: i32, y: i32| grid.free(x, y);
    if strict {
        (free(x + sx, y + sy) && !free(x + sx - dx, y + sy - dy))
            || (free(x - sx, y - sy) && !free(x - sx - dx, y - sy - dy))
    } else {
        (!free(x + sx, y + sy) && free(x + sx + dx, y + sy + dy))
            || (!free(x - sx, y - sy) && free(x - sx + dx, y - sy + dy))
    }
}

/// Whether (x, y), entered by a diagonal move (dx, dy), has a forced neighbour under `cut`.
fn diagonal_forced(grid: &Grid, x: i32, y: i32, dx: i32, dy: i32) -> bool {
    let free = |x: i32, y: i32| grid.free(x, y);
    (!free(x - dx, y) && free(x - dx, y + dy)) || (!free(x, y - dy) && free(x + dx, y - dy))
}

impl Searcher {
    /// JPS+ from `start` to `goal` (cell indices, both free) on `grid` with its jump
    /// `table` (built, or kept up to date, for this map; the rule is the table's). Returns
    /// the same optimal length as [`Searcher::jps`] under that rule; its path may be
    /// another optimal one, and its expansions differ by the target nodes.
    ///
    /// # Panics
    /// If the table was built for another map size.
    pub fn jps_plus(
        &mut self,
        grid: &Grid,
        table: &JumpTable,
        start: u32,
        goal: u32,
    ) -> SearchResult {
        assert!(table.fits(grid), "the table was built for another map size");
        if table.rule.jump_strict().is_none() || !grid.uniform() {
            // No table form under `4` and `one` or with cell costs: JPS (four-connected)
            // or A*.
            return self.jps(grid, start, goal, table.rule);
        }
        let (gx, gy) = grid.coords(goal);
        let (gxi, gyi) = (gx as i32, gy as i32);
        let successors = successor_table(table.rule);
        let strict = table.rule == Rule::Strict;
        let follow_single = !strict && grid.mostly_narrow();
        self.jump_search(
            grid,
            start,
            goal,
            table.rule,
            Corners::None,
            |s, c, x, y| {
                let nb = grid.neighbourhood(x, y);
                if strict && in_corridor(nb) {
                    let fetch = |n| table.fetch(n);
                    return s.follow_strict_corridor(grid, goal, (c, x, y, nb), fetch);
                }
                if follow_single {
                    let jump = |x: i32, y: i32, d| {
                        table.jump(grid.index(x as u32, y as u32), x, y, d, gxi, gyi)
                    };
                    let fetch = |n| table.fetch(n);
                    return s.follow_single_cut(grid, goal, (c, x, y, nb), jump, fetch);
                }
                let mut dirs = successors[c.dir as usize][nb];
                while dirs != 0 {
                    let d = dirs.trailing_zeros() as usize;
                    dirs &= dirs - 1;
                    if let Some((nx, ny, cost)) = table.jump(c.idx, x, y, d, gxi, gyi) {
                        let n = grid.index(nx as u32, ny as u32);
                        table.fetch(n);
                        let h = octile(nx as u32, ny as u32, gx, gy);
                        s.relax(n, c.g + cost, h, c.idx, d as u8);
                    }
                }
                0
            },
        )
    }
}

impl JumpTable {
    /// The JPS+ jump from `cell` at (x, y) in direction `d` towards the goal at (gx, gy):
    /// the jump point and the cost of the jump, or none. A jump stops short at the goal,
    /// or at the goal's row or column on a diagonal (the JPS+ target), when that lies
    /// within the entry's reach.
    #[inline(always)]
    fn jump(
        &self,
        cell: u32,
        x: i32,
        y: i32,
        d: usize,
        gx: i32,
        gy: i32,
    ) -> Option<(i32, i32, f64)> {
        let (dx, dy) = (DX[d], DY[d]);
        let v = self.entries(cell)[d] as i32;
        // How far the goal lies along the ray, or along the diagonal to its row or column;
        // 0 when it is not ahead.
        let ahead = if dx != 0 && dy != 0 {
            goal_ahead_diagonal(x, y, dx, dy, gx, gy)
        } else {
            goal_ahead_straight(x, y, dx, dy, gx, gy)
        };
        let steps = if ahead > 0 && ahead <= v.abs() {
            ahead
        } else if v > 0 {
            v
        } else {
            return None;
        };
        let cost = if dx != 0 && dy != 0 {
            steps as f64 * SQRT2
        } else {
            steps as f64
        };
        Some((x + steps * dx, y + steps * dy, cost))
    }

    /// Fetches the entries of `cell` into the cache, for a node just pushed: its pop would
    /// read them a miss at a time.
    #[inline(always)]
    fn fetch(&self, cell: u32) {
        prefetch(&self.dist[cell as usize * DIRS]);
    }
}

impl Searcher {
    /// JPS2+: JPS+ with JPS2's pruning ([`Searcher::jps2`]). A diagonal jump does not
    /// stop at the cells where the table says a straight jump finds a jump point: it
    /// generates those jump points from the node it left (the diagonal cell a corner of
    /// the edge) and reads on along the diagonal, so the intermediate diagonal cells are
    /// never nodes. Under `cut`, a cell with a diagonal forced neighbour stays a node,
    /// and on a mostly narrow map it is JPS+ ([`Searcher::jps2`] says why). Same lengths
    /// as [`Searcher::jps_plus`] with the same table.
    ///
    /// ```rust
    /// use jpiaco::{search::jps_plus::JumpTable, formats::map::parse_map, Rule, Searcher};
    ///
    /// let grid = parse_map("0000\n0100\n0000\n").unwrap();
    /// let table = JumpTable::build(&grid, Rule::Strict);
    /// let r = Searcher::new().jps2_plus(&grid, &table, grid.index(0, 0), grid.index(3, 2));
    /// assert_eq!(r.length, 3.0 + std::f64::consts::SQRT_2);
    /// ```
    ///
    /// # Panics
    /// If the table was built for another map size.
    pub fn jps2_plus(
        &mut self,
        grid: &Grid,
        table: &JumpTable,
        start: u32,
        goal: u32,
    ) -> SearchResult {
        assert!(table.fits(grid), "the table was built for another map size");
        if table.rule.jump_strict().is_none() || !grid.uniform() {
            // No table form under `4` and `one` or with cell costs: JPS (four-connected)
            // or A*.
            return self.jps(grid, start, goal, table.rule);
        }
        let (gx, gy) = grid.coords(goal);
        let (gxi, gyi) = (gx as i32, gy as i32);
        let cut = table.rule == Rule::Cut;
        let follow_single = cut && grid.mostly_narrow();
        let successors = successor_table(table.rule);
        let width = grid.width();
        self.jump_search(
            grid,
            start,
            goal,
            table.rule,
            Corners::PutBack,
            |s, c, x, y| {
                // Offers the node `steps` cells from (px, py) in direction `d`, `diag`
                // diagonal steps after `c`.
                let offer =
                    |s: &mut Searcher, px: i32, py: i32, d: usize, steps: i32, diag: i32| {
                        let (nx, ny) = (px + steps * DX[d], py + steps * DY[d]);
                        let n = grid.index(nx as u32, ny as u32);
                        table.fetch(n);
                        let straight = if DX[d] != 0 && DY[d] != 0 { 0 } else { steps };
                        let g = c.g + diag as f64 * SQRT2 + straight as f64;
                        s.relax(n, g, octile(nx as u32, ny as u32, gx, gy), c.idx, d as u8);
                    };
                let nb = grid.neighbourhood(x, y);
                if !cut && in_corridor(nb) {
                    let fetch = |n| table.fetch(n);
                    return s.follow_strict_corridor(grid, goal, (c, x, y, nb), fetch);
                }
                if follow_single {
                    // A maze under `cut`: JPS+'s expansion ([`Searcher::jps2`]).
                    let jump = |x: i32, y: i32, d| {
                        table.jump(grid.index(x as u32, y as u32), x, y, d, gxi, gyi)
                    };
                    let fetch = |n| table.fetch(n);
                    return s.follow_single_cut(grid, goal, (c, x, y, nb), jump, fetch);
                }
                let mut dirs = successors[c.dir as usize][nb];
                while dirs != 0 {
                    let d = dirs.trailing_zeros() as usize;
                    dirs &= dirs - 1;
                    let (dx, dy) = (DX[d], DY[d]);
                    if dx == 0 || dy == 0 {
                        let v = table.entries(c.idx)[d] as i32;
                        let ahead = goal_ahead_straight(x, y, dx, dy, gxi, gyi);
                        if ahead > 0 && ahead <= v.abs() {
                            offer(s, x, y, d, ahead, 0);
                        } else if v > 0 {
                            offer(s, x, y, d, v, 0);
                        }
                        continue;
                    }
                    let (hd, vd) = (if dx > 0 { 0 } else { 4 }, if dy > 0 { 2 } else { 6 });
                    let (mut px, mut py, mut diag) = (x, y, 0);
                    loop {
                        let v = table.entries(py as u32 * width + px as u32)[d] as i32;
                        // The goal's row or column within reach: its cell on the diagonal is
                        // a node (the JPS+ target), from which a straight jump ends at the goal.
                        let ahead = goal_ahead_diagonal(px, py, dx, dy, gxi, gyi);
                        if ahead > 0 && ahead <= v.abs() {
                            offer(s, px, py, d, ahead, diag + ahead);
                            break;
                        }
                        if v <= 0 {
                            break;
                        }
                        (px, py, diag) = (px + v * dx, py + v * dy, diag + v);
                        if cut && diagonal_forced(grid, px, py, dx, dy) {
                            offer(s, px, py, d, 0, diag);
                            break;
                        }
                        let at = table.entries(py as u32 * width + px as u32);
                        for sd in [hd, vd] {
                            if at[sd] > 0 {
                                offer(s, px, py, sd, at[sd] as i32, diag);
                            }
                        }
                    }
                }
                0
            },
        )
    }
}

/// How many steps from (x, y) along the straight direction (dx, dy) the goal lies; 0
/// when it is not on that ray.
#[inline]
fn goal_ahead_straight(x: i32, y: i32, dx: i32, dy: i32, gx: i32, gy: i32) -> i32 {
    if dy == 0 {
        if gy == y {
            ((gx - x) * dx).max(0)
        } else {
            0
        }
    } else if gx == x {
        ((gy - y) * dy).max(0)
    } else {
        0
    }
}

/// How many diagonal steps from (x, y) in direction (dx, dy) reach the goal's row or
/// column, whichever comes first; 0 when the goal is not ahead on both axes.
#[inline]
fn goal_ahead_diagonal(x: i32, y: i32, dx: i32, dy: i32, gx: i32, gy: i32) -> i32 {
    let (ex, ey) = ((gx - x) * dx, (gy - y) * dy);
    if ex > 0 && ey > 0 {
        ex.min(ey)
    } else {
        0
    }
}

/// JPS+ over one map under one rule: the jump table and a searcher, for a caller that
/// queries while the map is edited (the page while the user paints).
///
/// ```rust
/// use jpiaco::{search::jps_plus::JpsPlus, Grid, Rule};
///
/// let mut grid = Grid::new(5, 5).unwrap();
/// let mut planner = JpsPlus::build(&grid, Rule::Strict);
/// let (s, g) = (grid.index(0, 2), grid.index(4, 2));
/// assert_eq!(planner.query(&grid, s, g).length, 4.0);
/// for y in 1..5 {
///     grid.set_blocked(2, y, true);
///     planner.update_cell(&grid, 2, y);
/// }
/// // Round the wall through the gap at (2, 0), without cutting its corner.
/// assert_eq!(planner.query(&grid, s, g).length, 4.0 + 2.0 * std::f64::consts::SQRT_2);
/// ```
pub struct JpsPlus {
    table: JumpTable,
    searcher: Searcher,
}

impl JpsPlus {
    /// Builds the table of `grid` under `rule`: sweeps over the whole map, so it is built
    /// once and then kept in step with [`JpsPlus::update_cell`], a few rows per edit.
    pub fn build(grid: &Grid, rule: Rule) -> JpsPlus {
        JpsPlus {
            table: JumpTable::build(grid, rule),
            searcher: Searcher::new(),
        }
    }

    /// The rule the table answers under; a change of rule needs a new [`JpsPlus::build`].
    pub fn rule(&self) -> Rule {
        self.table.rule()
    }

    /// The jump table.
    pub fn table(&self) -> &JumpTable {
        &self.table
    }

    /// Call after `grid.set_blocked(x, y, _)`, once per changed cell, before the next
    /// query (see [`JumpTable::update_cell`]).
    pub fn update_cell(&mut self, grid: &Grid, x: u32, y: u32) {
        self.table.update_cell(grid, x, y);
    }

    /// The optimal path from `start` to `goal` (cell indices, both free) on `grid`, which
    /// must be the map the table is in step with.
    pub fn query(&mut self, grid: &Grid, start: u32, goal: u32) -> SearchResult {
        self.searcher.jps_plus(grid, &self.table, start, goal)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;
    use crate::search::astar::dijkstra;

    fn random_grid(rng: &mut Rng, w: u32, h: u32, density: f64) -> Grid {
        let mut g = Grid::new(w, h).unwrap();
        for y in 0..h {
            for x in 0..w {
                if rng.next_f64() < density {
                    g.set_blocked(x, y, true);
                }
            }
        }
        g
    }

    #[test]
    fn lengths_equal_dijkstra() {
        let mut rng = Rng::new(11);
        let mut searcher = Searcher::new();
        for _ in 0..150 {
            let (w, h) = (1 + rng.below(25), 1 + rng.below(25));
            let g = random_grid(&mut rng, w, h, 0.35);
            for rule in [Rule::Strict, Rule::Cut] {
                let t = JumpTable::build(&g, rule);
                for _ in 0..5 {
                    let (s, e) = (rng.below(w * h), rng.below(w * h));
                    if !g.free_index(s) || !g.free_index(e) {
                        continue;
                    }
                    let b = dijkstra(&g, s, e, rule);
                    for a in [
                        searcher.jps_plus(&g, &t, s, e),
                        searcher.jps2_plus(&g, &t, s, e),
                    ] {
                        assert_eq!(a.found, b.found);
                        assert!((a.length - b.length).abs() < 1e-9, "{rule}");
                        if a.found {
                            crate::grid::metrics::validate_path(&g, &a.path, s, e, rule).unwrap();
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn local_updates_equal_a_fresh_build() {
        let mut rng = Rng::new(12);
        for (w, h) in [(1, 1), (2, 9), (17, 13), (40, 3)] {
            for rule in [Rule::Strict, Rule::Cut] {
                let mut g = random_grid(&mut rng, w, h, 0.3);
                let mut t = JumpTable::build(&g, rule);
                for _ in 0..200 {
                    let (x, y) = (rng.below(w), rng.below(h));
                    g.set_blocked(x, y, rng.next_f64() < 0.5);
                    t.update_cell(&g, x, y);
                    assert_eq!(
                        t,
                        JumpTable::build(&g, rule),
                        "{w}x{h} {rule} after ({x},{y})"
                    );
                }
            }
        }
    }
}
