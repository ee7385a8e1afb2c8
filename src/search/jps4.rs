//! Jump point search on four-connected grids (the `4` rule).
//!
//! A* over jump points with the Manhattan heuristic, the exact search there in place of the
//! 8-connected JPS family.
//!
//! The canonical paths go straight, and a vertical run turns into a horizontal one only
//! where that pays: a horizontal jump stops at the goal or at a cell with a forced
//! neighbour (a free cell above or below whose cell behind it is blocked); a vertical jump
//! stops at the goal, at a forced neighbour (a free cell left or right whose cell behind is
//! blocked), or where a horizontal jump from the cell would stop. A node reached moving
//! horizontally goes on forward and tries both vertical moves; one reached moving
//! vertically goes on forward and tries both horizontal ones; the start tries all four.
//! The rules are those of PathFinding.js' JPS without diagonal moves; the property tests
//! hold every length to Dijkstra's.

use crate::grid::{manhattan, Grid, Rule, DX, DY};
use crate::search::searcher::Corners;
use crate::search::{Popped, SearchResult, Searcher, NO_DIR};

/// The four straight directions (indices of [`DX`] and [`DY`]): east, south, west, north.
const STRAIGHT: [u8; 4] = [0, 2, 4, 6];

/// The jumps of a map towards one goal.
struct Jumper4<'a> {
    grid: &'a Grid,
    goal: (i32, i32),
}

impl Jumper4<'_> {
    fn free(&self, x: i32, y: i32) -> bool {
        self.grid.free(x, y)
    }

    /// Whether a horizontal move into (x, y) in `dx` stops there: the goal, or a forced
    /// neighbour above or below.
    fn stops_horizontally(&self, x: i32, y: i32, dx: i32) -> bool {
        (x, y) == self.goal
            || (self.free(x, y - 1) && !self.free(x - dx, y - 1))
            || (self.free(x, y + 1) && !self.free(x - dx, y + 1))
    }

    /// The jump point a horizontal jump from (x, y) in `dx` reaches, and its steps.
    fn jump_horizontal(&self, mut x: i32, y: i32, dx: i32) -> Option<(i32, i32, u32)> {
        let mut steps = 0;
        loop {
            x += dx;
            steps += 1;
            if !self.free(x, y) {
                return None;
            }
            if self.stops_horizontally(x, y, dx) {
                return Some((x, y, steps));
            }
        }
    }

    /// The jump point a jump from (x, y) in direction `d` reaches, and its steps.
    fn jump(&self, x: i32, y: i32, d: u8) -> Option<(i32, i32, u32)> {
        let (dx, dy) = (DX[d as usize], DY[d as usize]);
        if dy == 0 {
            return self.jump_horizontal(x, y, dx);
        }
        let (mut x, mut y, mut steps) = (x, y, 0);
        loop {
            x += dx;
            y += dy;
            steps += 1;
            if !self.free(x, y) {
                return None;
            }
            let forced = (self.free(x - 1, y) && !self.free(x - 1, y - dy))
                || (self.free(x + 1, y) && !self.free(x + 1, y - dy));
            if (x, y) == self.goal
                || forced
                || self.jump_horizontal(x, y, 1).is_some()
                || self.jump_horizontal(x, y, -1).is_some()
            {
                return Some((x, y, steps));
            }
        }
    }

    /// The directions a node reached moving in `dir` tries: forward and both sides.
    fn successors(dir: u8) -> [u8; 3] {
        [dir, (dir + 2) % 8, (dir + 6) % 8]
    }
}

impl Searcher {
    /// Jump point search on a four-connected grid (`4`): the optimal path, its turning
    /// cells and the jump points it generated.
    ///
    /// ```rust
    /// use jpiaco::{formats::map::parse_map, Rule, Searcher};
    ///
    /// let grid = parse_map("0000\n0110\n0000\n").unwrap();
    /// let r = Searcher::new().jps4(&grid, grid.index(0, 0), grid.index(3, 2));
    /// assert_eq!(r.length, 5.0);
    /// let a = Searcher::new().astar(&grid, grid.index(0, 0), grid.index(3, 2), Rule::Four);
    /// assert_eq!(r.length, a.length);
    /// ```
    ///
    /// On a map with cell costs, where jumps are not exact, this is A*.
    pub fn jps4(&mut self, grid: &Grid, start: u32, goal: u32) -> SearchResult {
        if !grid.uniform() {
            return self.astar(grid, start, goal, Rule::Four);
        }
        let (gx, gy) = grid.coords(goal);
        let j = Jumper4 {
            grid,
            goal: (gx as i32, gy as i32),
        };
        self.jump_search(
            grid,
            start,
            goal,
            Rule::Four,
            Corners::None,
            |s: &mut Searcher, c: Popped, x, y| {
                let dirs: &[u8] = if c.dir == NO_DIR {
                    &STRAIGHT
                } else {
                    &Jumper4::successors(c.dir)
                };
                for &d in dirs {
                    if let Some((nx, ny, steps)) = j.jump(x, y, d) {
                        let n = grid.index(nx as u32, ny as u32);
                        let h = manhattan(nx as u32, ny as u32, gx, gy);
                        s.relax(n, c.g + steps as f64, h, c.idx, d);
                    }
                }
                0
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::generate;
    use crate::search::astar::dijkstra;

    /// On mazes, rooms and random walls JPS4 returns Dijkstra's length and expands fewer
    /// nodes than A*.
    #[test]
    fn jps4_is_exact_and_expands_fewer_nodes_than_astar() {
        let maps = [
            generate::maze(41, 41, 3).unwrap(),
            generate::rooms(64, 64, 8, 0.3, 5).unwrap(),
            generate::random_obstacles(60, 60, 0.25, 9).unwrap(),
        ];
        for g in maps {
            let (s, t) = (0, g.len() as u32 - 1);
            let mut g = g;
            for c in [s, t] {
                let (x, y) = g.coords(c);
                g.set_blocked(x, y, false);
            }
            let truth = dijkstra(&g, s, t, Rule::Four);
            let mut searcher = Searcher::new();
            let r = searcher.jps4(&g, s, t);
            let a = searcher.astar(&g, s, t, Rule::Four);
            assert_eq!(r.found, truth.found);
            if truth.found {
                assert_eq!(r.length, truth.length);
                assert!(
                    r.expanded < a.expanded,
                    "jps4 {} vs A* {}",
                    r.expanded,
                    a.expanded
                );
            }
        }
    }
}
