//! Path metrics (length, turns, turn angles) and a check that a path is a legal walk.

use crate::grid::{dir_of, is_diagonal, turn_units, Grid, Rule, SQRT2};

/// A colony has recovered from a change when its best is within this factor of the new
/// optimum.
pub const RECOVERY_FACTOR: f64 = 1.01;

/// Degrees in one unit of heading change.
pub const DEG_PER_UNIT: u32 = 45;

/// What the paper measures of a path: its length and how much it turns. The step counts
/// are kept beside the length so lengths can be compared exactly (see `field`).
///
/// On a map with cell costs ([`Grid::cost`]) a step costs its length times the cost of the
/// cell it enters, and `length` is that cost: `straight_cost + sqrt(2) * diagonal_cost`, still
/// exact in integers. On a uniform map the cost sums are the step counts.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct PathMetrics {
    /// Sum of step costs: straight steps plus `sqrt(2)` times diagonal steps, each times the
    /// cost of the cell it enters.
    pub length: f64,
    /// Orthogonal steps.
    pub straight_steps: u32,
    /// Diagonal steps.
    pub diagonal_steps: u32,
    /// The costs of the cells the orthogonal steps enter (`straight_steps` on a uniform map).
    pub straight_cost: u32,
    /// The costs of the cells the diagonal steps enter (`diagonal_steps` on a uniform map).
    pub diagonal_cost: u32,
    /// Cells where the direction changes.
    pub turns: u32,
    /// Sum of the heading changes, in degrees.
    pub total_turn_deg: u32,
    /// Largest single heading change, in degrees (0 for a straight path).
    pub max_turn_deg: u32,
}

impl PathMetrics {
    /// Adds `steps` moves in direction `d`, entering cells of costs summing to `cost`,
    /// after a segment in direction `last` (`None` at the start): the step counts and cost
    /// sums, and a turn when the heading changes. Returns whether it turned. Cell by cell
    /// (`path_metrics`) and segment by segment (JPS's waypoints) count alike through this.
    #[inline]
    pub(crate) fn add_segment(&mut self, last: Option<u8>, d: u8, steps: u32, cost: u32) -> bool {
        if is_diagonal(d) {
            self.diagonal_steps += steps;
            self.diagonal_cost += cost;
        } else {
            self.straight_steps += steps;
            self.straight_cost += cost;
        }
        let t = last.map_or(0, |l| turn_units(l, d) as u32 * DEG_PER_UNIT);
        if t > 0 {
            self.turns += 1;
            self.total_turn_deg += t;
            self.max_turn_deg = self.max_turn_deg.max(t);
        }
        t > 0
    }
}

/// Metrics of a path given as cell indices. The path must be a chain of unit steps
/// (as `validate_path` checks); steps that are not are ignored.
pub fn path_metrics(grid: &Grid, path: &[u32]) -> PathMetrics {
    let mut m = PathMetrics::default();
    let mut last: Option<u8> = None;
    for w in path.windows(2) {
        let Some(d) = step_dir(grid, w[0], w[1]) else {
            continue;
        };
        m.add_segment(last, d, 1, grid.cost(w[1]) as u32);
        last = Some(d);
    }
    m.length = length_of_counts(m.straight_cost, m.diagonal_cost);
    m
}

/// Length from step counts. Summing this way makes equal paths equal to the last bit,
/// whatever order the steps came in.
#[inline]
pub fn length_of_counts(straight: u32, diagonal: u32) -> f64 {
    straight as f64 + diagonal as f64 * SQRT2
}

/// Direction of the unit step from cell `a` to cell `b`, if it is one.
pub fn step_dir(grid: &Grid, a: u32, b: u32) -> Option<u8> {
    let (ax, ay) = grid.coords(a);
    let (bx, by) = grid.coords(b);
    let dx = bx as i64 - ax as i64;
    let dy = by as i64 - ay as i64;
    if dx.abs() > 1 || dy.abs() > 1 || (dx == 0 && dy == 0) {
        return None;
    }
    dir_of(dx as i32, dy as i32)
}

/// The cells of a path where it turns, with its first and last cell: the waypoints
/// a user sees as the path's jump points.
pub fn turning_points(grid: &Grid, path: &[u32]) -> Vec<u32> {
    let mut out = Vec::new();
    if let Some(&first) = path.first() {
        out.push(first);
    }
    for w in path.windows(3) {
        if step_dir(grid, w[0], w[1]) != step_dir(grid, w[1], w[2]) {
            out.push(w[1]);
        }
    }
    if path.len() > 1 {
        out.push(*path.last().unwrap());
    }
    out
}

/// Checks that `path` runs from `start` to `goal` through free cells by legal steps
/// under `rule`. Returns the first problem found.
pub fn validate_path(
    grid: &Grid,
    path: &[u32],
    start: u32,
    goal: u32,
    rule: Rule,
) -> Result<(), String> {
    if path.first() != Some(&start) {
        return Err(format!("path does not begin at start {start}"));
    }
    if path.last() != Some(&goal) {
        return Err(format!("path does not end at goal {goal}"));
    }
    for &c in path {
        if c as usize >= grid.len() {
            return Err(format!("cell {c} is outside the map"));
        }
        if !grid.free_index(c) {
            return Err(format!("cell {c} is blocked"));
        }
    }
    for w in path.windows(2) {
        let d = step_dir(grid, w[0], w[1])
            .ok_or_else(|| format!("cells {} and {} are not neighbours", w[0], w[1]))?;
        let (x, y) = grid.coords(w[0]);
        if !grid.can_step(x as i32, y as i32, d, rule) {
            return Err(format!(
                "step {} -> {} breaks the {rule} diagonal rule",
                w[0], w[1]
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metrics_of_an_l_path() {
        let g = Grid::new(4, 4).unwrap();
        // (0,0) -> (1,1) -> (2,1) -> (3,1) -> (3,2)
        let p = [0, 5, 6, 7, 11];
        let m = path_metrics(&g, &p);
        assert_eq!(m.diagonal_steps, 1);
        assert_eq!(m.straight_steps, 3);
        assert!((m.length - (3.0 + SQRT2)).abs() < 1e-12);
        assert_eq!(m.turns, 2);
        assert_eq!(m.total_turn_deg, 45 + 90);
        assert_eq!(m.max_turn_deg, 90);
        assert_eq!(turning_points(&g, &p), vec![0, 5, 7, 11]);
        assert!(validate_path(&g, &p, 0, 11, Rule::Strict).is_ok());
    }

    #[test]
    fn validation_rejects_bad_paths() {
        let mut g = Grid::new(3, 3).unwrap();
        g.set_blocked(1, 0, true);
        // Corner cut past (1,0): fine under cut, not under strict.
        assert!(validate_path(&g, &[0, 4], 0, 4, Rule::Cut).is_ok());
        assert!(validate_path(&g, &[0, 4], 0, 4, Rule::Strict).is_err());
        assert!(validate_path(&g, &[0, 2], 0, 2, Rule::Cut).is_err());
        assert!(validate_path(&g, &[0, 1], 0, 1, Rule::Cut).is_err());
        assert!(validate_path(&g, &[3, 4], 0, 4, Rule::Cut).is_err());
    }
}
