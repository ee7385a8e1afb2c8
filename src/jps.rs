//! Jump point search (DESIGN 3): A* over jump points only.
//!
//! `cut` follows Harabor and Grastien (AAAI 2011). `strict` (no corner cutting) follows
//! the JPS+ rules: forced neighbours arise on straight moves only, and a diagonal jump
//! continues only while both orthogonal cells beside the step are free.

use crate::grid::{octile, Grid, Rule, SQRT2};
use crate::search::{SearchResult, Searcher};

/// JPS from `start` to `goal` (cell indices, both free).
pub fn jps(grid: &Grid, start: u32, goal: u32, rule: Rule) -> SearchResult {
    Searcher::new().jps(grid, start, goal, rule)
}

/// The read-only context of one query's jumps.
struct Jumper<'a> {
    grid: &'a Grid,
    strict: bool,
    gx: i32,
    gy: i32,
}

impl Jumper<'_> {
    #[inline]
    fn free(&self, x: i32, y: i32) -> bool {
        self.grid.free(x, y)
    }

    #[inline]
    fn step_ok(&self, x: i32, y: i32, dx: i32, dy: i32) -> bool {
        if !self.free(x + dx, y + dy) {
            return false;
        }
        if self.strict && dx != 0 && dy != 0 {
            return self.free(x + dx, y) && self.free(x, y + dy);
        }
        true
    }

    /// Whether (x, y), entered by a straight move (dx, dy), has a forced neighbour.
    #[cfg(test)]
    fn straight_forced(&self, x: i32, y: i32, dx: i32, dy: i32) -> bool {
        // (px, py) are the two sides perpendicular to the move.
        let (sx, sy) = (dy, dx);
        if self.strict {
            // A side cell is forced when it is free but the cell behind it is blocked:
            // the parent could not have reached it diagonally.
            (self.free(x + sx, y + sy) && !self.free(x + sx - dx, y + sy - dy))
                || (self.free(x - sx, y - sy) && !self.free(x - sx - dx, y - sy - dy))
        } else {
            (!self.free(x + sx, y + sy) && self.free(x + sx + dx, y + sy + dy))
                || (!self.free(x - sx, y - sy) && self.free(x - sx + dx, y - sy + dy))
        }
    }

    /// A straight scan from (x, y) in direction (dx, 0) or (0, dy) to the next jump point,
    /// 64 cells at a time on the grid's bit lines.
    #[inline]
    fn straight(&self, x: i32, y: i32, dx: i32, dy: i32) -> Option<(i32, i32)> {
        if dy == 0 {
            let goal = (y == self.gy).then_some(self.gx as usize + 1);
            let (pos, wall) = self.grid.row_bits().scan(
                y as usize + 1,
                x as usize + 1,
                dx > 0,
                self.strict,
                goal,
            );
            (!wall).then_some((pos as i32 - 1, y))
        } else {
            let goal = (x == self.gx).then_some(self.gy as usize + 1);
            let (pos, wall) = self.grid.col_bits().scan(
                x as usize + 1,
                y as usize + 1,
                dy > 0,
                self.strict,
                goal,
            );
            (!wall).then_some((x, pos as i32 - 1))
        }
    }

    /// Scans from (x, y) in direction (dx, dy) to the next jump point.
    fn jump(&self, mut x: i32, mut y: i32, dx: i32, dy: i32) -> Option<(i32, i32)> {
        if dx == 0 || dy == 0 {
            return self.straight(x, y, dx, dy);
        }
        loop {
            if !self.step_ok(x, y, dx, dy) {
                return None;
            }
            x += dx;
            y += dy;
            if x == self.gx && y == self.gy {
                return Some((x, y));
            }
            if !self.strict
                && ((!self.free(x - dx, y) && self.free(x - dx, y + dy))
                    || (!self.free(x, y - dy) && self.free(x + dx, y - dy)))
            {
                return Some((x, y));
            }
            if self.straight(x, y, dx, 0).is_some() || self.straight(x, y, 0, dy).is_some() {
                return Some((x, y));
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

    /// Directions worth scanning from (x, y), reached by a move (dx, dy); all eight at the start.
    fn successors(&self, x: i32, y: i32, dx: i32, dy: i32, out: &mut Vec<(i32, i32)>) {
        out.clear();
        if dx == 0 && dy == 0 {
            for d in 0..8 {
                out.push((crate::grid::DX[d], crate::grid::DY[d]));
            }
            return;
        }
        if dx != 0 && dy != 0 {
            out.extend_from_slice(&[(dx, 0), (0, dy), (dx, dy)]);
            if !self.strict {
                if !self.free(x - dx, y) {
                    out.push((-dx, dy));
                }
                if !self.free(x, y - dy) {
                    out.push((dx, -dy));
                }
            }
            return;
        }
        out.push((dx, dy));
        let (sx, sy) = (dy, dx);
        for s in [1, -1] {
            let (px, py) = (sx * s, sy * s);
            if self.strict {
                if self.free(x + px, y + py) && !self.free(x + px - dx, y + py - dy) {
                    out.push((px, py));
                    out.push((px + dx, py + dy));
                }
            } else if !self.free(x + px, y + py) {
                out.push((px + dx, py + dy));
            }
        }
    }
}

impl Searcher {
    /// JPS reusing this searcher's buffers: the form to call when one map is queried
    /// many times.
    ///
    /// ```rust
    /// use jpiaco::{mapfmt::parse_map, Rule, Searcher};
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
    pub fn jps(&mut self, grid: &Grid, start: u32, goal: u32, rule: Rule) -> SearchResult {
        self.begin(grid.len());
        let (gx, gy) = grid.coords(goal);
        let j = Jumper {
            grid,
            strict: rule == Rule::Strict,
            gx: gx as i32,
            gy: gy as i32,
        };
        let h = |x: i32, y: i32| octile(x as u32, y as u32, gx, gy);
        let (sx, sy) = grid.coords(start);
        self.relax(start, 0.0, h(sx as i32, sy as i32), start);
        let mut expanded = 0u32;
        let mut dirs = Vec::with_capacity(8);
        while let Some(node) = self.open.pop() {
            let c = node.idx;
            if self.is_closed(c) || node.g() > self.g[c as usize] {
                continue;
            }
            self.close(c);
            expanded += 1;
            if c == goal {
                let waypoints = self.chain(start, goal);
                let path = interpolate(grid, &waypoints);
                let generated = std::mem::take(&mut self.generated);
                return SearchResult::finish(grid, path, generated, expanded);
            }
            let (x, y) = grid.coords(c);
            let (x, y) = (x as i32, y as i32);
            let (px, py) = grid.coords(self.parent[c as usize]);
            let dx = (x - px as i32).signum();
            let dy = (y - py as i32).signum();
            j.successors(x, y, dx, dy, &mut dirs);
            let gc = self.g[c as usize];
            for &(ddx, ddy) in &dirs {
                if let Some((nx, ny)) = j.jump(x, y, ddx, ddy) {
                    let steps = (nx - x).abs().max((ny - y).abs()) as f64;
                    let cost = if ddx != 0 && ddy != 0 {
                        steps * SQRT2
                    } else {
                        steps
                    };
                    let n = grid.index(nx as u32, ny as u32);
                    self.relax(n, gc + cost, h(nx, ny), c);
                }
            }
        }
        let generated = std::mem::take(&mut self.generated);
        SearchResult::finish(grid, Vec::new(), generated, expanded)
    }
}

/// Every cell between consecutive jump points (each pair is joined by a straight or
/// diagonal line).
fn interpolate(grid: &Grid, waypoints: &[u32]) -> Vec<u32> {
    let mut out = Vec::new();
    if let Some(&first) = waypoints.first() {
        out.push(first);
    }
    for w in waypoints.windows(2) {
        let (ax, ay) = grid.coords(w[0]);
        let (bx, by) = grid.coords(w[1]);
        let dx = (bx as i32 - ax as i32).signum();
        let dy = (by as i32 - ay as i32).signum();
        let (mut x, mut y) = (ax as i32, ay as i32);
        while (x, y) != (bx as i32, by as i32) {
            x += dx;
            y += dy;
            out.push(grid.index(x as u32, y as u32));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::astar::dijkstra;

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
                for strict in [true, false] {
                    for _ in 0..200 {
                        let (gx, gy) = (rng.below(w) as i32, rng.below(h) as i32);
                        let j = Jumper {
                            grid: &g,
                            strict,
                            gx,
                            gy,
                        };
                        let (x, y) = (rng.below(w) as i32, rng.below(h) as i32);
                        for (dx, dy) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
                            assert_eq!(
                                j.straight(x, y, dx, dy),
                                j.straight_scalar(x, y, dx, dy),
                                "{w}x{h} strict={strict} from ({x},{y}) dir ({dx},{dy}) goal ({gx},{gy})"
                            );
                        }
                    }
                }
            }
        }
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
            crate::metrics::validate_path(&g, &a.path, 0, g.index(11, 0), rule).unwrap();
            // Jump points are a subset of generated nodes and fewer than A*'s.
            assert!(a.generated.len() < b.generated.len());
        }
    }
}
