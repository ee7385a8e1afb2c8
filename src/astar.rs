//! Plain A* with the octile heuristic: the reference and the baseline JPS is measured
//! against (DESIGN 3). Dijkstra is the same search with a zero heuristic.

use crate::grid::{octile, step_cost, Grid, Rule};
use crate::search::{SearchResult, Searcher};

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
        self.begin(grid.len());
        let (gx, gy) = grid.coords(goal);
        let h = |i: u32| {
            if heuristic {
                let (x, y) = grid.coords(i);
                octile(x, y, gx, gy)
            } else {
                0.0
            }
        };
        self.relax(start, 0.0, h(start), start);
        let mut expanded = 0u32;
        while let Some(node) = self.open.pop() {
            let c = node.idx;
            if self.is_closed(c) || node.g() > self.g[c as usize] {
                continue;
            }
            self.close(c);
            expanded += 1;
            if c == goal {
                let path = self.chain(start, goal);
                let generated = std::mem::take(&mut self.generated);
                return SearchResult::finish(grid, path, generated, expanded);
            }
            let (x, y) = grid.coords(c);
            let gc = self.g[c as usize];
            for d in 0..8u8 {
                if !grid.can_step(x as i32, y as i32, d, rule) {
                    continue;
                }
                let n = (c as i64 + grid.offset(d)) as u32;
                self.relax(n, gc + step_cost(d), h(n), c);
            }
        }
        let generated = std::mem::take(&mut self.generated);
        SearchResult::finish(grid, Vec::new(), generated, expanded)
    }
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
