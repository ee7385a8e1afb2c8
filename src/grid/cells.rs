//! The grid's cells and moves: free, blocked and costly cells, the eight moves, distances.
//!
//! Cells are stored row-major, `i = y * W + x`, (0,0) top-left, `y` downwards (MovingAI).
//! Users see the paper's 1-based number `n = i + 1`. The movement rule is
//! [`crate::grid::rule`]'s, the bit-packed copies the jump searches scan in `bits.rs`.

use crate::error::Error;
use crate::grid::bits::{
    nb_free, nb_narrow, stop_slot, BitLines, Neighbourhood, NO_GOAL, STOP_SLOTS,
};
use crate::grid::rule::Rule;

/// Largest side accepted for a map, so that a hostile file is refused with an error
/// instead of exhausting memory.
pub const MAX_SIDE: u32 = 4096;

/// Cost of a diagonal step.
pub const SQRT2: f64 = std::f64::consts::SQRT_2;

/// The eight directions, clockwise from east: the `x` step of direction `d`. Neighbouring
/// indices differ by 45 degrees, so the turn between two headings is their distance on
/// this circle.
pub const DX: [i32; 8] = [1, 1, 0, -1, -1, -1, 0, 1];
/// The `y` step of direction `d` (`y` grows downwards, so index 2 is south).
pub const DY: [i32; 8] = [0, 1, 1, 1, 0, -1, -1, -1];

/// Direction index of a unit step `(dx, dy)`, each component in -1..=1, not both zero.
#[inline]
pub fn dir_of(dx: i32, dy: i32) -> Option<u8> {
    // A table lookup: the path builder asks once per waypoint, and a search over the
    // eight directions would mispredict its exit each time (docs/bench/performance.md,
    // "What makes the searches fast").
    if !(-1..=1).contains(&dx) || !(-1..=1).contains(&dy) {
        return None;
    }
    let d = DIR_BY_STEP[((dy + 1) * 3 + dx + 1) as usize];
    (d != NO_STEP).then_some(d)
}

/// No direction: the (0, 0) entry of [`DIR_BY_STEP`].
const NO_STEP: u8 = u8::MAX;

/// Direction index by `(dy + 1) * 3 + (dx + 1)`, from [`DX`] and [`DY`].
const DIR_BY_STEP: [u8; 9] = {
    let mut t = [NO_STEP; 9];
    let mut d = 0;
    while d < 8 {
        t[((DY[d] + 1) * 3 + DX[d] + 1) as usize] = d as u8;
        d += 1;
    }
    t
};

/// Whether direction `d` is diagonal (odd indices).
#[inline]
pub fn is_diagonal(d: u8) -> bool {
    d & 1 == 1
}

/// Change of heading between two directions, in units of 45 degrees (0..=4).
#[inline]
pub fn turn_units(a: u8, b: u8) -> u8 {
    let d = (a as i32 - b as i32).rem_euclid(8) as u8;
    d.min(8 - d)
}

/// Cost of one step in direction `d`.
#[inline]
pub fn step_cost(d: u8) -> f64 {
    if is_diagonal(d) {
        SQRT2
    } else {
        1.0
    }
}

/// A rectangular map of free (0) and blocked (1) cells.
///
/// Beside the cells it keeps two bit-packed copies, by rows and by columns, each with a
/// blocked border, so JPS scans a straight line 64 cells at a time with no bounds checks;
/// and, per diagonal rule and scan direction, the bits where a straight jump stops (a wall
/// or a forced neighbour), kept in step by [`Grid::set_blocked`] with a few word updates,
/// so a scan reads one word per 64 cells instead of deriving the forced cells each time.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Grid {
    width: u32,
    height: u32,
    /// `2^RECIPROCAL_SHIFT / width`, rounded up: [`Grid::coords`] divides by the width
    /// with a multiply and a shift instead of a division, which the searches do once per
    /// node they expand and the path builder once per waypoint (docs/bench/performance.md,
    /// "What makes the searches fast").
    width_reciprocal: u64,
    cells: Vec<u8>,
    rows: BitLines,
    cols: BitLines,
    /// Jump stops along the rows, indexed by [`stop_slot`].
    row_stops: [BitLines; STOP_SLOTS],
    /// Jump stops along the columns, indexed by [`stop_slot`].
    col_stops: [BitLines; STOP_SLOTS],
    /// Free cells, and among them the narrow ones ([`nb_narrow`]), kept in step by
    /// [`Grid::set_blocked`]: whether a map is maze-like ([`Grid::mostly_narrow`]).
    free_cells: u32,
    narrow_cells: u32,
    /// The traversal cost of each cell, 1..=[`MAX_COST`]; empty while every cell costs 1
    /// (a uniform map: most maps, and all the jump point searches are defined for).
    costs: Vec<u8>,
    /// Cells whose cost is not 1: the map is uniform again when it reaches 0.
    costly: u32,
}

/// The highest traversal cost of a cell (1 is a plain free cell).
pub const MAX_COST: u8 = 9;

/// The shift of [`Grid::coords`]'s reciprocal. Exact for every cell index: with
/// `r = 2^s / w` rounded up, `i * r / 2^s` exceeds `i / w` by less than `i / 2^s`, under
/// 2^-16 for the at most 2^24 cells of a map, while the fraction of `i / w` stays
/// `1 / w` (at least 2^-12) below the next integer; and `i * r` fits in 64 bits.
const RECIPROCAL_SHIFT: u32 = 40;
const _: () = assert!(
    (MAX_SIDE as u64).pow(2) <= 1 << (RECIPROCAL_SHIFT - 16) && (MAX_SIDE as u64) < 1 << 16,
    "coords' reciprocal must stay exact"
);

/// The directions one may step in from a cell with neighbourhood `nb` under `rule`, as a
/// bit mask over the direction indices of [`DX`] and [`DY`].
pub(crate) fn nb_moves(nb: Neighbourhood, rule: Rule) -> u8 {
    let mut m = 0;
    for d in 0..8u8 {
        let (dx, dy) = (DX[d as usize], DY[d as usize]);
        let ok = nb_free(nb, dx, dy)
            && (!is_diagonal(d) || rule.diagonal_ok(nb_free(nb, dx, 0), nb_free(nb, 0, dy)));
        if ok {
            m |= 1 << d;
        }
    }
    m
}

impl Grid {
    /// An all-free grid. Sides must be in `1..=MAX_SIDE`.
    pub fn new(width: u32, height: u32) -> Result<Grid, Error> {
        let mut g = Grid::uncounted(width, height)?;
        g.count_cells();
        Ok(g)
    }

    /// [`Grid::new`] with the free and narrow counts left at 0, for a caller that counts
    /// once it has set the cells.
    fn uncounted(width: u32, height: u32) -> Result<Grid, Error> {
        check_size(width, height)?;
        let rows = BitLines::new(height as usize + 2, width as usize + 2);
        let cols = BitLines::new(width as usize + 2, height as usize + 2);
        Ok(Grid {
            width,
            height,
            width_reciprocal: (1u64 << RECIPROCAL_SHIFT) / width as u64 + 1,
            cells: vec![0; width as usize * height as usize],
            row_stops: rows.all_stops(),
            col_stops: cols.all_stops(),
            rows,
            cols,
            free_cells: 0,
            narrow_cells: 0,
            costs: Vec::new(),
            costly: 0,
        })
    }

    /// Counts the free and the narrow cells afresh.
    fn count_cells(&mut self) {
        let (mut free, mut narrow) = (0, 0);
        for y in 0..self.height as i32 {
            for x in 0..self.width as i32 {
                free += self.free(x, y) as u32;
                narrow += self.narrow_free(x, y) as u32;
            }
        }
        (self.free_cells, self.narrow_cells) = (free, narrow);
    }

    /// Whether (x, y) is a free narrow cell.
    #[inline]
    fn narrow_free(&self, x: i32, y: i32) -> bool {
        self.free(x, y) && nb_narrow(self.neighbourhood(x, y))
    }

    /// The narrow free cells among (x, y) and its neighbours: all an edit of (x, y) can
    /// change.
    fn narrow_around(&self, x: i32, y: i32) -> u32 {
        let mut n = 0;
        for dy in -1..=1 {
            for dx in -1..=1 {
                n += self.narrow_free(x + dx, y + dy) as u32;
            }
        }
        n
    }

    /// Whether most free cells are narrow (at most four free neighbours), where the searches
    /// under `cut` expand a node's single successor at once: a maze of corridors one cell wide (where
    /// nearly every free cell is), or random walls on about half the cells or more. On
    /// open maps and rooms, and random walls on a quarter of the cells, a small share.
    #[inline]
    pub fn mostly_narrow(&self) -> bool {
        2 * self.narrow_cells as u64 > self.free_cells as u64
    }

    /// A grid from row-major cells, nonzero meaning blocked.
    pub fn from_cells(width: u32, height: u32, cells: Vec<u8>) -> Result<Grid, Error> {
        check_size(width, height)?;
        if cells.len() != width as usize * height as usize {
            return Err(Error::argument(
                "cells",
                format!(
                    "a {width}x{height} grid needs {} cells, got {}",
                    width as usize * height as usize,
                    cells.len()
                ),
            ));
        }
        let mut g = Grid::uncounted(width, height)?;
        for (i, c) in cells.into_iter().enumerate() {
            if c != 0 {
                let (x, y) = g.coords(i as u32);
                g.set_bits(x, y, true);
            }
        }
        // One pass over the stop tables and the counts instead of a local update per wall.
        g.row_stops = g.rows.all_stops();
        g.col_stops = g.cols.all_stops();
        g.count_cells();
        Ok(g)
    }

    /// Number of columns.
    #[inline]
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Number of rows.
    #[inline]
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Number of cells (`width * height`), the size of any per-cell array.
    #[inline]
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Always false for a grid built by [`Grid::new`], whose sides are at least 1; it
    /// exists to pair with [`Grid::len`].
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// Row-major cells, 0 free and 1 blocked.
    pub fn cells(&self) -> &[u8] {
        &self.cells
    }

    /// Whether every cell costs 1 (no terrain): the map the jump point searches are exact on.
    #[inline]
    pub fn uniform(&self) -> bool {
        self.costly == 0
    }

    /// The traversal cost of cell `i` (1..=[`MAX_COST`]; 1 for a blocked cell: a wall painted
    /// on terrain removes it). A step costs its length times the cost of the cell it enters.
    #[inline]
    pub fn cost(&self, i: u32) -> u8 {
        if self.costs.is_empty() {
            1
        } else {
            self.costs[i as usize]
        }
    }

    /// Row-major costs, or `None` for a uniform map.
    pub fn costs(&self) -> Option<&[u8]> {
        (!self.uniform()).then_some(&self.costs[..])
    }

    /// A traversal cost is 1..=[`MAX_COST`]; else an error (field `cost`) saying so.
    pub fn check_cost(cost: u8) -> Result<(), Error> {
        if !(1..=MAX_COST).contains(&cost) {
            return Err(Error::argument(
                "cost",
                format!("a cell's cost must be an integer in 1..={MAX_COST}, got {cost}"),
            ));
        }
        Ok(())
    }

    /// Sets the traversal cost of free cell (x, y), 1..=[`MAX_COST`]; other costs, and a
    /// cost above 1 on a wall, are refused with an error naming what is allowed, changing
    /// nothing.
    pub fn set_cost(&mut self, x: u32, y: u32, cost: u8) -> Result<(), Error> {
        Grid::check_cost(cost)?;
        if x >= self.width || y >= self.height {
            return Err(Error::argument(
                "cost",
                format!("({x}, {y}) is off the {}x{} map", self.width, self.height),
            ));
        }
        if cost != 1 && !self.free(x as i32, y as i32) {
            return Err(Error::argument(
                "cost",
                format!("({x}, {y}) is a wall: only a free cell has a cost"),
            ));
        }
        if self.costs.is_empty() {
            if cost == 1 {
                return Ok(());
            }
            self.costs = vec![1; self.cells.len()];
        }
        let i = self.index(x, y) as usize;
        let was = std::mem::replace(&mut self.costs[i], cost);
        match (was == 1, cost == 1) {
            (true, false) => self.costly += 1,
            (false, true) => self.costly -= 1,
            _ => {}
        }
        if self.costly == 0 {
            // Uniform again: the same map as one that never had costs.
            self.costs = Vec::new();
        }
        Ok(())
    }

    /// Row-major cell index of (x, y), the form every search takes.
    #[inline]
    pub fn index(&self, x: u32, y: u32) -> u32 {
        y * self.width + x
    }

    /// (x, y) of cell index `i`; the inverse of [`Grid::index`].
    #[inline]
    pub fn coords(&self, i: u32) -> (u32, u32) {
        debug_assert!(i < 1 << 24, "no map has 2^24 cells");
        let y = ((i as u64 * self.width_reciprocal) >> RECIPROCAL_SHIFT) as u32;
        (i - y * self.width, y)
    }

    /// Whether (x, y) lies on the map; signed so a neighbour of an edge cell can be asked.
    #[inline]
    pub fn in_bounds(&self, x: i32, y: i32) -> bool {
        (x as u32) < self.width && (y as u32) < self.height
    }

    /// Free and inside the map; anything outside counts as blocked.
    #[inline]
    pub fn free(&self, x: i32, y: i32) -> bool {
        self.in_bounds(x, y) && self.cells[(y as u32 * self.width + x as u32) as usize] == 0
    }

    /// Whether cell index `i` is free; by index for the hot loops, so `i` must be inside
    /// the map (unlike [`Grid::free`], which takes anything).
    #[inline]
    pub fn free_index(&self, i: u32) -> bool {
        self.cells[i as usize] == 0
    }

    /// Blocks or frees (x, y), keeping the bit lines and stop tables JPS scans in step with
    /// the cells (a few words around the cell, not the map).
    pub fn set_blocked(&mut self, x: u32, y: u32, blocked: bool) {
        let (xi, yi) = (x as i32, y as i32);
        let before = (self.free(xi, yi) as u32, self.narrow_around(xi, yi));
        self.set_bits(x, y, blocked);
        let (r, c) = (y as usize + 1, x as usize + 1);
        self.rows.refresh_stops_near(&mut self.row_stops, r, c);
        self.cols.refresh_stops_near(&mut self.col_stops, c, r);
        self.free_cells = self.free_cells - before.0 + !blocked as u32;
        self.narrow_cells = self.narrow_cells - before.1 + self.narrow_around(xi, yi);
        if blocked {
            // A wall has no terrain: painting one on mud removes the mud.
            self.set_cost(x, y, 1).expect("1 is a cost");
        }
    }

    /// The cell and its two bits, without the stop tables.
    fn set_bits(&mut self, x: u32, y: u32, blocked: bool) {
        let i = self.index(x, y) as usize;
        self.cells[i] = blocked as u8;
        self.rows.set(y as usize + 1, x as usize + 1, blocked);
        self.cols.set(x as usize + 1, y as usize + 1, blocked);
    }

    /// Frees every cell, keeping the size.
    pub fn clear(&mut self) {
        *self = Grid::new(self.width, self.height).expect("same size as before");
    }

    /// The 3x3 neighbourhood of (x, y) as a [`Neighbourhood`] pattern, read from the bit
    /// rows in three word reads. (x, y) must be on the map or on its border ring.
    #[inline]
    pub(crate) fn neighbourhood(&self, x: i32, y: i32) -> Neighbourhood {
        self.rows.bits3x3(y as usize, x as usize)
    }

    /// Whether (x, y) is blocked, by its bit; (x, y) may be on the blocked border ring
    /// around the map, so the hot loops need no bounds test.
    #[inline]
    pub(crate) fn blocked_or_border(&self, x: i32, y: i32) -> bool {
        self.rows.get((y + 1) as usize, (x + 1) as usize)
    }

    /// A straight jump scan along row `y` from `x` (exclusive) east (`FORWARD`) or west:
    /// the first column that is blocked, is `goal_x` (`None` for no goal on this row), or
    /// has a forced neighbour under the rule, and whether it is blocked. `x` may be -1 or
    /// `width` (the border).
    #[inline(always)]
    pub(crate) fn scan_row<const FORWARD: bool>(
        &self,
        y: i32,
        x: i32,
        strict: bool,
        goal_x: Option<i32>,
    ) -> (i32, bool) {
        let stops = &self.row_stops[stop_slot(strict, FORWARD)];
        let goal = goal_x.map_or(NO_GOAL, |g| (g + 1) as usize);
        let (pos, wall) =
            self.rows
                .scan::<FORWARD>(stops, (y + 1) as usize, (x + 1) as usize, goal);
        (pos as i32 - 1, wall)
    }

    /// [`Grid::scan_row`] along column `x`, south (`FORWARD`) or north.
    #[inline(always)]
    pub(crate) fn scan_col<const FORWARD: bool>(
        &self,
        x: i32,
        y: i32,
        strict: bool,
        goal_y: Option<i32>,
    ) -> (i32, bool) {
        let stops = &self.col_stops[stop_slot(strict, FORWARD)];
        let goal = goal_y.map_or(NO_GOAL, |g| (g + 1) as usize);
        let (pos, wall) =
            self.cols
                .scan::<FORWARD>(stops, (x + 1) as usize, (y + 1) as usize, goal);
        (pos as i32 - 1, wall)
    }

    /// The free cell nearest (x, y) by Chebyshev rings (row-major within a ring), if any.
    pub fn nearest_free(&self, x: u32, y: u32) -> Option<(u32, u32)> {
        let (x, y) = (x as i64, y as i64);
        let reach = self.width.max(self.height) as i64;
        for r in 0..=reach {
            // The ring's top and bottom rows, then its side columns: O(r) cells per ring.
            let rows = if r == 0 { vec![y] } else { vec![y - r, y + r] };
            for &yy in &rows {
                for xx in x - r..=x + r {
                    if self.free(xx as i32, yy as i32) {
                        return Some((xx as u32, yy as u32));
                    }
                }
            }
            for yy in y - r + 1..y + r {
                for xx in [x - r, x + r] {
                    if r > 0 && self.free(xx as i32, yy as i32) {
                        return Some((xx as u32, yy as u32));
                    }
                }
            }
        }
        None
    }

    /// Whether the step from (x, y) in direction `d` is allowed under `rule`.
    #[inline]
    pub fn can_step(&self, x: i32, y: i32, d: u8, rule: Rule) -> bool {
        let dx = DX[d as usize];
        let dy = DY[d as usize];
        if !self.free(x + dx, y + dy) {
            return false;
        }
        !is_diagonal(d) || rule.diagonal_ok(self.free(x + dx, y), self.free(x, y + dy))
    }

    /// For every cell, a bit mask of the directions it may step in under `rule`
    /// (0 for blocked cells). Built once per map, it makes the ant step branch-light.
    pub fn move_masks(&self, rule: Rule) -> Vec<u8> {
        let mut masks = vec![0u8; self.cells.len()];
        for y in 0..self.height as i32 {
            for x in 0..self.width as i32 {
                if !self.free(x, y) {
                    continue;
                }
                let mut m = 0u8;
                for d in 0..8u8 {
                    if self.can_step(x, y, d, rule) {
                        m |= 1 << d;
                    }
                }
                masks[(y as u32 * self.width + x as u32) as usize] = m;
            }
        }
        masks
    }

    /// Index offset of one step in direction `d`.
    #[inline]
    pub fn offset(&self, d: u8) -> i64 {
        DY[d as usize] as i64 * self.width as i64 + DX[d as usize] as i64
    }

    /// Checks that (x, y) is inside and free: the cell's index, or an endpoint error on
    /// `what` (`start` or `goal`), which also names the point in the message.
    pub fn check_endpoint(&self, what: &'static str, x: i64, y: i64) -> Result<u32, Error> {
        if x < 0 || y < 0 || x >= self.width as i64 || y >= self.height as i64 {
            return Err(Error::endpoint(
                what,
                format!(
                    "{what} ({x},{y}) is outside the {}x{} map (x in 0..{}, y in 0..{})",
                    self.width,
                    self.height,
                    self.width - 1,
                    self.height - 1
                ),
            ));
        }
        if !self.free(x as i32, y as i32) {
            return Err(Error::endpoint(
                what,
                format!(
                    "{what} ({x},{y}) (cell {}) is on a wall",
                    paper_number(self.index(x as u32, y as u32))
                ),
            ));
        }
        Ok(self.index(x as u32, y as u32))
    }
}

fn check_size(width: u32, height: u32) -> Result<(), Error> {
    let fits = |side| (1..=MAX_SIDE).contains(&side);
    if !fits(width) || !fits(height) {
        return Err(Error::argument(
            if fits(width) { "height" } else { "width" },
            format!(
                "map size {width}x{height} is out of range: each side must be in 1..={MAX_SIDE}"
            ),
        ));
    }
    Ok(())
}

/// The paper's 1-based cell number of index `i`.
#[inline]
pub fn paper_number(i: u32) -> u32 {
    i + 1
}

/// Euclidean distance between the centres of two cells.
#[inline]
pub fn euclid(ax: u32, ay: u32, bx: u32, by: u32) -> f64 {
    let dx = ax as f64 - bx as f64;
    let dy = ay as f64 - by as f64;
    (dx * dx + dy * dy).sqrt()
}

/// Octile distance: the exact shortest length on an empty 8-connected grid.
#[inline]
pub fn octile(ax: u32, ay: u32, bx: u32, by: u32) -> f64 {
    let dx = ax.abs_diff(bx) as f64;
    let dy = ay.abs_diff(by) as f64;
    let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
    hi + (SQRT2 - 1.0) * lo
}

/// Manhattan distance between two cells: the four-connected free-space distance.
#[inline]
pub fn manhattan(ax: u32, ay: u32, bx: u32, by: u32) -> f64 {
    (ax.abs_diff(bx) + ay.abs_diff(by)) as f64
}

/// The free-space distance between two cells under `rule`, a lower bound of every path's
/// length (the exact searches' heuristic): Manhattan under `4`, octile under the others.
#[inline]
pub fn free_distance(rule: Rule, ax: u32, ay: u32, bx: u32, by: u32) -> f64 {
    match rule {
        Rule::Four => manhattan(ax, ay, bx, by),
        Rule::Strict | Rule::Cut | Rule::One => octile(ax, ay, bx, by),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbering_and_coords() {
        let g = Grid::new(10, 10).unwrap();
        assert_eq!(g.index(0, 0), 0);
        assert_eq!(paper_number(g.index(9, 9)), 100);
        assert_eq!(g.coords(23), (3, 2));
    }

    #[test]
    fn dir_of_inverts_the_direction_steps() {
        for d in 0..8u8 {
            assert_eq!(dir_of(DX[d as usize], DY[d as usize]), Some(d));
        }
        for (dx, dy) in [(0, 0), (2, 0), (0, -2), (5, 5)] {
            assert_eq!(dir_of(dx, dy), None);
        }
    }

    #[test]
    fn coords_divides_exactly_for_every_width_and_row() {
        // The reciprocal errs most on the last rows of the tallest map; coords does not
        // read the height, so a one-row grid of each width stands for the tall one.
        for w in 1..=MAX_SIDE {
            let g = Grid::new(w, 1).unwrap();
            for y in (0..8).chain(MAX_SIDE - 8..MAX_SIDE) {
                for x in [0, 1, w / 2, w - 1].into_iter().filter(|&x| x < w) {
                    let i = y * w + x;
                    assert_eq!(g.coords(i), (x, y), "width {w}, cell {i}");
                }
            }
        }
    }

    #[test]
    fn a_maze_is_mostly_narrow_and_open_maps_are_not() {
        assert!(crate::grid::generate::maze(41, 41, 1)
            .unwrap()
            .mostly_narrow());
        let mut g = Grid::new(41, 41).unwrap();
        assert!(!g.mostly_narrow());
        // Walls on every other row leave corridors one cell wide.
        for y in (1..41).step_by(2) {
            for x in 0..41 {
                g.set_blocked(x, y, true);
            }
        }
        assert!(g.mostly_narrow());
        assert_eq!(g, Grid::from_cells(41, 41, g.cells().to_vec()).unwrap());
        // Knocking most of them down again opens the map.
        for y in (1..37).step_by(2) {
            for x in 0..41 {
                g.set_blocked(x, y, false);
            }
        }
        assert!(!g.mostly_narrow());
        assert_eq!((g.free_cells, g.narrow_cells), {
            let f = Grid::from_cells(41, 41, g.cells().to_vec()).unwrap();
            (f.free_cells, f.narrow_cells)
        });
    }

    #[test]
    fn turn_units_wrap() {
        assert_eq!(turn_units(0, 7), 1);
        assert_eq!(turn_units(0, 4), 4);
        assert_eq!(turn_units(2, 6), 4);
        assert_eq!(turn_units(1, 3), 2);
        assert_eq!(turn_units(5, 5), 0);
    }

    #[test]
    fn nearest_free_cell() {
        let mut g = Grid::new(5, 5).unwrap();
        assert_eq!(g.nearest_free(2, 2), Some((2, 2)));
        for y in 0..5 {
            for x in 0..5 {
                g.set_blocked(x, y, true);
            }
        }
        assert_eq!(g.nearest_free(0, 0), None);
        g.set_blocked(4, 1, false);
        assert_eq!(g.nearest_free(0, 0), Some((4, 1)));
        assert_eq!(g.nearest_free(4, 4), Some((4, 1)));
    }

    #[test]
    fn size_limits() {
        assert_eq!(Grid::new(0, 5).unwrap_err().field(), Some("width"));
        assert_eq!(
            Grid::new(5, MAX_SIDE + 1).unwrap_err().field(),
            Some("height")
        );
        assert!(Grid::from_cells(2, 2, vec![0; 3]).is_err());
    }

    #[test]
    fn endpoints_checked() {
        let g = Grid::from_cells(2, 1, vec![0, 1]).unwrap();
        assert!(g.check_endpoint("start", 0, 0).is_ok());
        let e = g.check_endpoint("start", 1, 0).unwrap_err();
        assert!(e.to_string().contains("wall"), "{e}");
        assert_eq!((e.kind(), e.field()), ("endpoint", Some("start")), "{e}");
        let e = g.check_endpoint("goal", 2, 0).unwrap_err();
        assert!(e.to_string().contains("outside"), "{e}");
        assert_eq!(e.field(), Some("goal"), "{e}");
    }
}
