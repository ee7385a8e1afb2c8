//! Plain A* with the octile heuristic (Manhattan under `4`), and Dijkstra.
//!
//! A* is the reference and the baseline JPS is measured against. Dijkstra is the same search
//! with a zero heuristic.

use std::sync::OnceLock;

use crate::grid::{
    free_distance, nb_moves, step_cost, Grid, Rule, DX, DY, MAX_COST, NEIGHBOURHOODS,
};
use crate::search::{Popped, SearchResult, Searcher, NO_DIR};

/// A* from `start` to `goal` (cell indices, both free).
pub fn astar(grid: &Grid, start: u32, goal: u32, rule: Rule) -> SearchResult {
    Searcher::new().astar(grid, start, goal, rule)
}

/// Dijkstra from `start` to `goal`: the ground truth the tests hold JPS and A* to.
pub fn dijkstra(grid: &Grid, start: u32, goal: u32, rule: Rule) -> SearchResult {
    Searcher::new().dijkstra(grid, start, goal, rule)
}

impl Searcher {
    /// A* reusing this searcher's buffers, so repeated queries on one map allocate nothing
    /// per cell.
    pub fn astar(&mut self, grid: &Grid, start: u32, goal: u32, rule: Rule) -> SearchResult {
        self.best_first(grid, start, goal, rule, true)
    }

    /// Dijkstra (A* with a zero heuristic) reusing this searcher's buffers.
    pub fn dijkstra(&mut self, grid: &Grid, start: u32, goal: u32, rule: Rule) -> SearchResult {
        self.best_first(grid, start, goal, rule, false)
    }

    fn best_first(
        &mut self,
        grid: &Grid,
        start: u32,
        goal: u32,
        rule: Rule,
        heuristic: bool,
    ) -> SearchResult {
        match grid.costs() {
            None => self.best_first_on::<false>(grid, &[], start, goal, rule, heuristic),
            Some(costs) => self.best_first_on::<true>(grid, costs, start, goal, rule, heuristic),
        }
    }

    /// [`Searcher::best_first`] on a uniform map (`COSTS` false) or one with cell costs,
    /// where a step costs its length times the cost of the cell it enters. The heuristic
    /// stays the free-space distance: every cost is at least 1.
    fn best_first_on<const COSTS: bool>(
        &mut self,
        grid: &Grid,
        costs: &[u8],
        start: u32,
        goal: u32,
        rule: Rule,
        heuristic: bool,
    ) -> SearchResult {
        self.begin_costed(grid.len(), if COSTS { MAX_COST } else { 1 });
        if heuristic {
            self.aim(grid, goal, rule);
        }
        let (gx, gy) = grid.coords(goal);
        let h = |x: i32, y: i32| {
            if heuristic {
                free_distance(rule, x as u32, y as u32, gx, gy)
            } else {
                0.0
            }
        };
        let moves = move_table(rule);
        let offsets: [i64; 8] = std::array::from_fn(|d| grid.offset(d as u8));
        let (sx, sy) = grid.coords(start);
        self.relax(start, 0.0, h(sx as i32, sy as i32), start, NO_DIR);
        let mut expanded = 0u32;
        while let Some(Popped { idx: c, g: gc, .. }) = self.pop_open() {
            expanded += 1;
            if c == goal {
                let path = self.chain(start, goal);
                let generated = self.take_generated();
                return SearchResult::finish(grid, path, generated, expanded);
            }
            let (x, y) = grid.coords(c);
            let (x, y) = (x as i32, y as i32);
            let mut m = moves[grid.neighbourhood(x, y)];
            while m != 0 {
                let d = m.trailing_zeros() as usize;
                m &= m - 1;
                let n = (c as i64 + offsets[d]) as u32;
                let hn = h(x + DX[d], y + DY[d]);
                let step = if COSTS {
                    step_cost(d as u8) * costs[n as usize] as f64
                } else {
                    step_cost(d as u8)
                };
                self.relax(n, gc + step, hn, c, d as u8);
            }
        }
        let generated = self.take_generated();
        SearchResult::finish(grid, Vec::new(), generated, expanded)
    }
}

/// The legal moves of a cell (a bit mask over direction indices) by its neighbourhood,
/// per rule, built on first use: one lookup instead of eight bounds-checked tests.
fn move_table(rule: Rule) -> &'static [u8; NEIGHBOURHOODS] {
    static TABLES: OnceLock<[[u8; NEIGHBOURHOODS]; Rule::ALL.len()]> = OnceLock::new();
    let t = TABLES.get_or_init(|| Rule::ALL.map(|r| std::array::from_fn(|nb| nb_moves(nb, r))));
    &t[rule.index()]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::SQRT2;

    #[test]
    fn open_grid_is_octile() {
        let g = Grid::new(10, 10).unwrap();
        let r = astar(&g, 0, g.index(9, 4), Rule::Strict);
        assert!(r.found);
        assert!((r.length - (5.0 + 4.0 * SQRT2)).abs() < 1e-9);
    }

    #[test]
    fn walled_goal_not_found() {
        let mut g = Grid::new(5, 5).unwrap();
        for x in 0..5 {
            g.set_blocked(x, 2, true);
        }
        let r = astar(&g, 0, g.index(4, 4), Rule::Cut);
        assert!(!r.found);
        assert!(r.path.is_empty());
        assert_eq!(r.length, 0.0);
    }

    #[test]
    fn strict_is_longer_past_a_corner() {
        // . #
        // . .
        let g = Grid::from_cells(2, 2, vec![0, 1, 0, 0]).unwrap();
        let strict = dijkstra(&g, 0, 3, Rule::Strict);
        let cut = dijkstra(&g, 0, 3, Rule::Cut);
        assert!((strict.length - 2.0).abs() < 1e-12);
        assert!((cut.length - SQRT2).abs() < 1e-12);
    }
}
