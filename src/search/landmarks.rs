//! Landmark lower bounds (ALT), a stronger heuristic that keeps every search exact.
//!
//! ALT (A*, landmarks and the triangle inequality; Goldberg and Harrelson, SODA 2005): the
//! exact distance from a few landmark cells to every cell,
//! computed once per map, give every exact search a heuristic at least as strong as
//! octile distance and still consistent, so the searches stay exact and expand fewer
//! nodes where walls make octile distance weak (mazes, rooms).
//!
//! For a landmark `L` and any cells `n`, `t`, the triangle inequality gives
//! `d(n, t) >= |d(L, t) - d(L, n)|`, and the bound changes by at most the cost of a move
//! when `n` moves, so it is consistent; the largest over the landmarks, and over octile
//! distance, is too.
//!
//! Distances are kept per cell, the landmarks of one cell side by side: with up to 16
//! landmarks one query reads one cache line per node it generates. They are stored in
//! fixed point, four bytes each, so a row of 8 landmarks is half a line and the bound is
//! integer arithmetic.
//! A stored distance is the true one times `2^s`, rounded down, with `s` as large as the
//! map's longest distance allows (at least 5 on any map, 20 at most); two
//! stored distances then differ from `2^s` times the true difference by less than one
//! unit. The bound scales their difference by `1 - 2^-s`: since two cells are at least
//! one cell apart, and a move costs at least one, that takes off more than the rounding
//! can add, so the bound stays below the true distance and consistent. It also takes one
//! unit off the difference first, for the float rounding of the lengths it was stored
//! from.
//!
//! The landmarks are picked farthest first: the first is the cell farthest from the
//! first free cell, each next one the cell farthest from those picked (the usual choice
//! for ALT; landmarks on the edge of the map bound the most queries). A table is only
//! valid for the map it was built on: after an edit, build it again (an exact Dijkstra
//! pass per landmark), which is why the page, whose map changes while the user paints,
//! does not use one.

use crate::grid::field::distance_field;
use crate::grid::{Grid, Rule};

/// The most landmarks a table holds. Each 16 beyond the first take a cache line more per
/// node generated, so more landmarks save expansions but not always time
/// (docs/bench/performance.md, "Why JPS+ on random512 under `cut` stays below 5x"). The
/// cap leaves room to measure such trade-offs.
pub const MAX_LANDMARKS: usize = 64;

/// The most memory a table may take (4 bytes per cell and landmark): 16 landmarks on
/// 2048x2048, 4 on the largest map.
pub const MAX_BYTES: usize = 256 << 20;

/// A stored distance: fixed point, [`Landmarks::scale`] units per cell.
type Fixed = i32;

/// The stored distance of a cell the landmark does not reach.
const UNREACHED: Fixed = Fixed::MAX;

/// The most fraction bits of a stored distance (finer buys nothing: the bound's own
/// margin is one unit).
const MAX_FRACTION_BITS: i32 = 20;

/// Exact distances from a few landmark cells to every cell of one map, under one rule.
#[derive(Clone, Debug, PartialEq)]
pub struct Landmarks {
    width: u32,
    height: u32,
    rule: Rule,
    cells: Vec<u32>,
    /// `dist[c * count + l]`: the distance from landmark `l` to cell `c` in fixed point
    /// ([`UNREACHED`] when there is no path).
    dist: Vec<Fixed>,
    /// Units of a stored distance per cell (a power of two).
    scale: f64,
    /// What turns a difference of stored distances, less one unit, into a bound in
    /// cells: `(1 - 1 / scale) / scale`.
    to_bound: f64,
}

impl Landmarks {
    /// `count` landmarks on `grid` under `rule`, picked farthest first; fewer when the
    /// map's first connected area has fewer free cells. An error for a `count` outside
    /// `1..=MAX_LANDMARKS`, a table over [`MAX_BYTES`] or a map with no free cell.
    ///
    /// ```rust
    /// use jpiaco::{search::landmarks::Landmarks, formats::map::parse_map, Rule, Searcher};
    ///
    /// let grid = parse_map("0000\n1110\n0000\n").unwrap();
    /// let lm = Landmarks::build(&grid, Rule::Strict, 2).unwrap();
    /// let mut s = Searcher::new();
    /// s.set_landmarks(Some(lm));
    /// let r = s.jps(&grid, grid.index(0, 0), grid.index(0, 2), Rule::Strict);
    /// // Round the wall's end at (3, 1): three steps east, two south, three west.
    /// assert_eq!(r.length, 8.0);
    /// ```
    pub fn build(grid: &Grid, rule: Rule, count: usize) -> Result<Landmarks, String> {
        Self::build_with_fraction(grid, rule, count, MAX_FRACTION_BITS)
    }

    /// [`Landmarks::build`] with at most `fraction_bits` bits of fraction per stored
    /// distance (the tests use coarse ones to check that rounding keeps the bounds).
    fn build_with_fraction(
        grid: &Grid,
        rule: Rule,
        count: usize,
        fraction_bits: i32,
    ) -> Result<Landmarks, String> {
        if !(1..=MAX_LANDMARKS).contains(&count) {
            return Err(format!(
                "landmarks: {count} is not allowed, expected 1 to {MAX_LANDMARKS}"
            ));
        }
        let bytes = grid.len() * count * std::mem::size_of::<Fixed>();
        if bytes > MAX_BYTES {
            return Err(format!(
                "landmarks: {count} on {}x{} would take {} MiB, more than the {} MiB allowed; use at most {}",
                grid.width(),
                grid.height(),
                bytes >> 20,
                MAX_BYTES >> 20,
                MAX_BYTES / (grid.len() * std::mem::size_of::<Fixed>())
            ));
        }
        let first = (0..grid.len() as u32)
            .find(|&c| grid.free_index(c))
            .ok_or("landmarks: the map has no free cell")?;
        let mut fields: Vec<Vec<f64>> = Vec::with_capacity(count);
        let mut cells = Vec::with_capacity(count);
        // The first landmark is the cell farthest from `first`; then `nearest` holds, per
        // cell, the distance to the nearest landmark picked so far.
        let mut nearest: Vec<f64> = lengths(grid, first, rule);
        let mut next = farthest(&nearest);
        nearest.fill(f64::INFINITY);
        while let Some(c) = next.filter(|c| cells.len() < count && !cells.contains(c)) {
            let f = lengths(grid, c, rule);
            for (n, d) in nearest.iter_mut().zip(&f) {
                *n = n.min(*d);
            }
            cells.push(c);
            fields.push(f);
            // Once every reachable cell is a landmark, the farthest is one of them.
            next = farthest(&nearest);
        }
        // As many fraction bits as the longest distance leaves room for.
        let longest = fields
            .iter()
            .flatten()
            .copied()
            .filter(|d| d.is_finite())
            .fold(1.0, f64::max);
        let whole_bits = longest.log2().floor() as i32 + 1;
        let fraction_bits = (Fixed::BITS as i32 - 2 - whole_bits).min(fraction_bits);
        let scale = 2f64.powi(fraction_bits);
        let k = cells.len();
        let mut dist = vec![UNREACHED; grid.len() * k];
        for (l, f) in fields.iter().enumerate() {
            for (c, d) in f.iter().enumerate() {
                if d.is_finite() {
                    dist[c * k + l] = (d * scale).floor() as Fixed;
                }
            }
        }
        Ok(Landmarks {
            width: grid.width(),
            height: grid.height(),
            rule,
            cells,
            dist,
            scale,
            to_bound: (1.0 - 1.0 / scale) / scale,
        })
    }

    /// The landmark cells, in the order they were picked.
    pub fn cells(&self) -> &[u32] {
        &self.cells
    }

    /// The rule the distances were computed under.
    pub fn rule(&self) -> Rule {
        self.rule
    }

    /// Whether the table was built for a map of `grid`'s size.
    pub fn fits(&self, grid: &Grid) -> bool {
        (self.width, self.height) == (grid.width(), grid.height())
    }

    /// Whether its bounds hold for a query under `rule`: distances under a rule that
    /// allows fewer moves are never shorter, so a table bounds its own rule and every rule
    /// it allows all the moves of (a `cut` table bounds all four, a `4` table only `4`).
    pub fn bounds(&self, rule: Rule) -> bool {
        self.rule.allows_all_of(rule)
    }

    /// Units of a stored distance per cell.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The stored distances from every landmark to `cell`.
    #[inline]
    pub(crate) fn row(&self, cell: u32) -> &[Fixed] {
        let k = self.cells.len();
        &self.dist[cell as usize * k..(cell as usize + 1) * k]
    }

    /// A lower bound on the distance from `cell` to the cell whose [`Landmarks::row`] is
    /// `goal`. Unreached cells need no test: a landmark in another connected area reaches
    /// neither cell of a pair that has a path (both [`UNREACHED`], a difference of 0), and
    /// where it reaches only one there is no path, for which any finite bound is sound
    /// (the search then closes every cell it can reach and reports none). Without the
    /// test the bound is branch-free integer code, which measured faster
    /// (docs/bench/performance.md, "Landmark bounds").
    #[inline]
    pub(crate) fn bound(&self, cell: u32, goal: &[Fixed]) -> f64 {
        let mut most: Fixed = 0;
        for (&a, &b) in self.row(cell).iter().zip(goal) {
            most = most.max((a - b).abs());
        }
        (most - 1).max(0) as f64 * self.to_bound
    }
}

/// Distances from `source` as lengths (infinite where unreached).
fn lengths(grid: &Grid, source: u32, rule: Rule) -> Vec<f64> {
    distance_field(grid, source, rule)
        .iter()
        .map(|c| c.length())
        .collect()
}

/// The reached cell with the largest finite distance (the lowest index among equals).
fn farthest(dist: &[f64]) -> Option<u32> {
    let mut best: Option<(f64, u32)> = None;
    for (c, &d) in dist.iter().enumerate() {
        if d.is_finite() && best.is_none_or(|(b, _)| d > b) {
            best = Some((d, c as u32));
        }
    }
    best.map(|(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::map::parse_map;
    use crate::Grid;

    #[test]
    fn landmarks_are_picked_farthest_first_and_bound_every_distance() {
        let grid = parse_map("00000\n01110\n00010\n11010\n00000\n").unwrap();
        let lm = Landmarks::build(&grid, Rule::Strict, 3).unwrap();
        assert_eq!(lm.cells().len(), 3);
        // The first landmark is the cell farthest from the first free cell (0, 0).
        let from_first = lengths(&grid, 0, Rule::Strict);
        assert_eq!(lm.cells()[0], farthest(&from_first).unwrap());
        for t in (0..grid.len() as u32).filter(|&c| grid.free_index(c)) {
            let truth = lengths(&grid, t, Rule::Strict);
            let goal = lm.row(t).to_vec();
            for n in (0..grid.len() as u32).filter(|&c| grid.free_index(c)) {
                assert!(lm.bound(n, &goal) <= truth[n as usize], "{n} -> {t}");
            }
        }
    }

    #[test]
    fn coarse_fixed_point_bounds_stay_admissible_and_consistent() {
        // Few bits of fraction: the rounding is as large as it gets relative to a
        // move, and every bound must still be below the true distance and change by at
        // most a move's cost from a cell to its neighbour.
        let grid = parse_map(
            "000000
010110
000010
110000
000100
010000
",
        )
        .unwrap();
        for rule in [Rule::Strict, Rule::Cut] {
            for bits in (1..=8).chain([MAX_FRACTION_BITS]) {
                let lm = Landmarks::build_with_fraction(&grid, rule, 4, bits).unwrap();
                assert_eq!(lm.scale(), 2f64.powi(bits));
                let free: Vec<u32> = (0..grid.len() as u32)
                    .filter(|&c| grid.free_index(c))
                    .collect();
                for &t in &free {
                    let truth = lengths(&grid, t, rule);
                    let goal = lm.row(t).to_vec();
                    for &n in &free {
                        let h = lm.bound(n, &goal);
                        assert!(h <= truth[n as usize], "{bits} bits: {n} -> {t}");
                        let (x, y) = grid.coords(n);
                        for d in 0..8u8 {
                            if grid.can_step(x as i32, y as i32, d, rule) {
                                let m = grid.index(
                                    (x as i32 + crate::grid::DX[d as usize]) as u32,
                                    (y as i32 + crate::grid::DY[d as usize]) as u32,
                                );
                                let step = crate::grid::step_cost(d);
                                assert!(
                                    h <= step + lm.bound(m, &goal),
                                    "{bits} bits: bound from {n} to {t} drops more than a move"
                                );
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_goal_behind_a_wall_is_reported_unreachable_in_either_direction() {
        // The landmarks all lie in the first free cell's area (the top); a query from the
        // top to the bottom sees finite distances at its cells and none at its goal, one
        // from the bottom the reverse: the bound is then meaningless but finite, and every
        // search must still close what it reaches and report no path.
        let grid = parse_map("00000\n01000\n11111\n00010\n00000\n").unwrap();
        let (top, bottom) = (grid.index(0, 0), grid.index(4, 4));
        for rule in [Rule::Strict, Rule::Cut] {
            let mut s = crate::Searcher::new();
            s.set_landmarks(Some(Landmarks::build(&grid, rule, 3).unwrap()));
            for (a, b) in [(top, bottom), (bottom, top)] {
                assert!(!s.jps(&grid, a, b, rule).found);
                assert!(!s.astar(&grid, a, b, rule).found);
            }
            assert!(s.jps(&grid, top, grid.index(4, 1), rule).found);
        }
    }

    #[test]
    fn a_bad_count_or_an_empty_map_is_refused() {
        let grid = parse_map("00\n00\n").unwrap();
        let e = Landmarks::build(&grid, Rule::Cut, 0).unwrap_err();
        assert!(e.contains("expected 1 to 64"), "{e}");
        assert!(Landmarks::build(&grid, Rule::Cut, MAX_LANDMARKS + 1).is_err());
        let walls = parse_map("11\n11\n").unwrap();
        assert!(Landmarks::build(&walls, Rule::Cut, 2).is_err());
        let big = Grid::new(4096, 4096).unwrap();
        let e = Landmarks::build(&big, Rule::Cut, 5).unwrap_err();
        assert!(e.contains("use at most 4"), "{e}");
        // More landmarks than cells: as many as there are.
        assert_eq!(
            Landmarks::build(&grid, Rule::Cut, 8).unwrap().cells().len(),
            4
        );
    }
}
