//! Any-angle smoothing of a grid path, as a post-pass on the exact path or a colony's best.
//!
//! Straight shortcuts between path cells where the line between their centres stays clear
//! of walls, under the diagonal rule (the Theta* request of grid planners).

use crate::grid::{euclid, Grid, Rule};

/// Whether the segment between the centres of cells `a` and `b` is clear: every cell its
/// interior passes through is free and, where it passes exactly through a corner of four
/// cells, the diagonal rule holds there (`strict`: both cells beside the corner free, as a
/// diagonal step needs; `cut`: only the cells the segment enters).
pub fn line_of_sight(grid: &Grid, a: u32, b: u32, rule: Rule) -> bool {
    let (ax, ay) = grid.coords(a);
    let (bx, by) = grid.coords(b);
    let (mut x, mut y) = (ax as i64, ay as i64);
    let (dx, dy) = (bx as i64 - x, by as i64 - y);
    let (sx, sy) = (dx.signum(), dy.signum());
    let (nx, ny) = (dx.abs(), dy.abs());
    let free = |x: i64, y: i64| grid.free(x as i32, y as i32);
    if !free(x, y) {
        return false;
    }
    // Walk cell to cell. With centres at half-integers, the segment leaves the current cell
    // through a vertical side when (1 + 2 ix) * ny < (1 + 2 iy) * nx, a horizontal one when
    // greater, and exactly through a corner when equal (exact in integers).
    let (mut ix, mut iy) = (0i64, 0i64);
    while ix < nx || iy < ny {
        let lhs = (1 + 2 * ix) * ny;
        let rhs = (1 + 2 * iy) * nx;
        if lhs == rhs {
            // Through a corner: the diagonal neighbour is entered; the two side cells only
            // touch the segment at that corner.
            // Under `4` a line through a corner needs both sides free, as under `strict`.
            let (a, b) = (free(x + sx, y), free(x, y + sy));
            let passes = match rule {
                Rule::Four => a && b,
                r => r.diagonal_ok(a, b),
            };
            if !passes {
                return false;
            }
            x += sx;
            y += sy;
            ix += 1;
            iy += 1;
        } else if lhs < rhs {
            x += sx;
            ix += 1;
        } else {
            y += sy;
            iy += 1;
        }
        if !free(x, y) {
            return false;
        }
    }
    true
}

/// The smoothed path: waypoints (cell indices, centres meant) from the first cell of
/// `path` to its last. Each straight segment runs along the path for as long as the next
/// path cell stays in sight of its start (greedy string pulling: one pass, so it stays
/// cheap on the long paths of the classic colony). Each shortcut replaces a piece of the
/// path by a straight segment between its ends, so the result is never longer than `path`.
pub fn smooth(grid: &Grid, path: &[u32], rule: Rule) -> Vec<u32> {
    let Some(&first) = path.first() else {
        return Vec::new();
    };
    let mut out = vec![first];
    let mut i = 0;
    while i + 1 < path.len() {
        let mut j = i + 1;
        while j + 1 < path.len() && line_of_sight(grid, path[i], path[j + 1], rule) {
            j += 1;
        }
        out.push(path[j]);
        i = j;
    }
    out
}

/// Length of a waypoint list: the straight segments between cell centres.
pub fn waypoint_length(grid: &Grid, waypoints: &[u32]) -> f64 {
    waypoints
        .windows(2)
        .map(|w| {
            let (ax, ay) = grid.coords(w[0]);
            let (bx, by) = grid.coords(w[1]);
            euclid(ax, ay, bx, by)
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_map_smooths_to_the_straight_line() {
        let g = Grid::new(30, 17).unwrap();
        let path = crate::search::Searcher::new()
            .jps(&g, 0, g.len() as u32 - 1, Rule::Strict)
            .path;
        let w = smooth(&g, &path, Rule::Strict);
        assert_eq!(w, vec![0, g.len() as u32 - 1]);
        assert!((waypoint_length(&g, &w) - (29f64.powi(2) + 16f64.powi(2)).sqrt()).abs() < 1e-9);
    }

    #[test]
    fn corners_follow_the_diagonal_rule() {
        // Two walls touching at a corner, the segment passing exactly through it.
        let mut g = Grid::new(3, 3).unwrap();
        g.set_blocked(1, 0, true);
        g.set_blocked(0, 1, true);
        let (a, b) = (g.index(0, 0), g.index(2, 2));
        // (0,0) -> (2,2) passes the corner of (0,1) and (1,0) at (1,1)'s corner.
        assert!(!line_of_sight(&g, a, b, Rule::Strict));
        assert!(line_of_sight(&g, a, b, Rule::Cut));
    }
}
