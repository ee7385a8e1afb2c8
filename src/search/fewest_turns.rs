//! The exact optimal path with the fewest turns.
//!
//! Among all shortest paths from start to goal, one whose number of turns (cells where the
//! heading changes) is least.
//!
//! Why this way: a move `i -> j` in direction `d` lies on some shortest path exactly when
//! `g(i) + step(d) + D(j) == g(goal)`, with `g` the distance from start and `D` the
//! distance to goal. Kept as exact step counts ([`Counts`](crate::grid::field::Counts)), that
//! test has no tolerance.
//! Those moves form a DAG ordered by `g`, so one pass over its cells in increasing `g`
//! minimises turns over the states (cell, incoming direction): staying on the heading
//! costs 0, changing it costs 1. The work is two distance fields plus a sort of the cells
//! that lie on some shortest path, then eight relaxations per such cell.

use crate::grid::field::{distance_field, distance_field_to};
use crate::grid::{Grid, Rule};

/// Number of move directions, and so of incoming-direction states per cell.
const DIRS: usize = 8;
/// Turn count of a state not reached yet.
const UNSEEN: u32 = u32::MAX;
/// Predecessor marker of the states left by the start cell's first move (free of turns).
const FROM_START: u8 = u8::MAX;
/// Slot marker of a cell on no shortest path.
const OFF_DAG: u32 = u32::MAX;

/// A shortest path from `start` to `goal` under `rule` whose number of turns is the
/// least over all shortest paths, as cell indices from start to goal.
///
/// `None` when the goal cannot be reached, or when start or goal is blocked or outside
/// the map. `start == goal` (free) gives `vec![start]`. Ties between equally good paths
/// go to the lowest direction index, so the answer is deterministic.
pub fn fewest_turn_path(grid: &Grid, start: u32, goal: u32, rule: Rule) -> Option<Vec<u32>> {
    let n = grid.len();
    if start as usize >= n || goal as usize >= n {
        return None;
    }
    if !grid.free_index(start) || !grid.free_index(goal) {
        return None;
    }
    if start == goal {
        return Some(vec![start]);
    }
    let from_start = distance_field(grid, start, rule);
    let best_len = from_start[goal as usize];
    if !best_len.reached() {
        return None;
    }
    let to_goal = distance_field_to(grid, goal, rule);
    let on_dag = |i: usize| {
        from_start[i].reached()
            && to_goal[i].reached()
            && from_start[i].plus(to_goal[i]) == best_len
    };

    // The cells on some shortest path, in increasing distance from start: a topological
    // order of the DAG, since each optimal move adds at least one unit of length. The
    // index breaks ties so the order, and hence the answer, is deterministic.
    let mut order: Vec<u32> = (0..n as u32).filter(|&i| on_dag(i as usize)).collect();
    order.sort_unstable_by(|&a, &b| {
        from_start[a as usize]
            .length()
            .total_cmp(&from_start[b as usize].length())
            .then(a.cmp(&b))
    });
    let mut slot = vec![OFF_DAG; n];
    for (k, &c) in order.iter().enumerate() {
        slot[c as usize] = k as u32;
    }

    // turns[k * DIRS + a]: fewest turns reaching order[k] by a last move in direction a;
    // pred: the direction of the move before it (FROM_START for the first move).
    let mut turns = vec![UNSEEN; order.len() * DIRS];
    let mut pred = vec![FROM_START; order.len() * DIRS];
    let masks = grid.move_masks(rule);
    let offsets: [i64; DIRS] = std::array::from_fn(|d| grid.offset(d as u8));

    for (k, &c) in order.iter().enumerate() {
        let ci = c as usize;
        let mut states = [UNSEEN; DIRS];
        states.copy_from_slice(&turns[k * DIRS..(k + 1) * DIRS]);
        // The cheapest way in, whatever its heading (lowest direction on ties); a move in
        // another heading pays one turn on top of it. The start has no heading yet.
        let (min_dir, min_turns) = if c == start {
            (FROM_START, 0)
        } else {
            let (d, &t) = states
                .iter()
                .enumerate()
                .min_by_key(|&(d, &t)| (t, d))
                .expect("DIRS > 0");
            if t == UNSEEN {
                continue; // on the DAG but not reached from start (cannot happen)
            }
            (d as u8, t)
        };
        let mask = masks[ci];
        for d in 0..DIRS as u8 {
            if mask & (1 << d) == 0 {
                continue;
            }
            let j = (ci as i64 + offsets[d as usize]) as usize;
            let sj = slot[j];
            let step = from_start[ci].plus_costed_step(d, grid.cost(j as u32));
            if sj == OFF_DAG || step.plus(to_goal[j]) != best_len {
                continue;
            }
            // Keep the heading if that is no worse than turning from the cheapest way in.
            let straight = states[d as usize];
            let (cost, from) = if c == start {
                (0, FROM_START)
            } else if straight != UNSEEN && straight <= min_turns + 1 {
                (straight, d)
            } else {
                (min_turns + 1, min_dir)
            };
            let s = sj as usize * DIRS + d as usize;
            if cost < turns[s] {
                turns[s] = cost;
                pred[s] = from;
            }
        }
    }

    // Walk back from the goal's best state.
    let gk = slot[goal as usize] as usize;
    let (mut dir, _) = turns[gk * DIRS..(gk + 1) * DIRS]
        .iter()
        .enumerate()
        .min_by_key(|&(d, &t)| (t, d))
        .filter(|&(_, &t)| t != UNSEEN)?;
    let steps = (best_len.straight + best_len.diagonal) as usize;
    let mut path = Vec::with_capacity(steps + 1);
    let mut cur = goal;
    path.push(cur);
    loop {
        let from = pred[slot[cur as usize] as usize * DIRS + dir];
        cur = (cur as i64 - offsets[dir]) as u32;
        path.push(cur);
        if from == FROM_START {
            break;
        }
        dir = from as usize;
    }
    debug_assert_eq!(cur, start);
    path.reverse();
    Some(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::field::Counts;
    use crate::grid::metrics::{path_metrics, validate_path};
    use crate::search::astar::dijkstra;

    /// Length in exact counts of a path of unit steps.
    fn counts_of(grid: &Grid, path: &[u32]) -> Counts {
        let m = path_metrics(grid, path);
        Counts {
            straight: m.straight_steps,
            diagonal: m.diagonal_steps,
        }
    }

    /// A grid from text rows, `#` blocked.
    fn grid(rows: &[&str]) -> Grid {
        let w = rows[0].len() as u32;
        let cells = rows
            .iter()
            .flat_map(|r| r.bytes().map(|b| u8::from(b == b'#')))
            .collect();
        Grid::from_cells(w, rows.len() as u32, cells).unwrap()
    }

    /// The path, after checking it is legal and as short as Dijkstra's.
    fn checked(g: &Grid, s: u32, t: u32, rule: Rule) -> Vec<u32> {
        let p = fewest_turn_path(g, s, t, rule).expect("reachable");
        validate_path(g, &p, s, t, rule).unwrap();
        let truth = dijkstra(g, s, t, rule);
        assert!((path_metrics(g, &p).length - truth.length).abs() < 1e-9);
        assert_eq!(counts_of(g, &p), distance_field(g, s, rule)[t as usize]);
        p
    }

    #[test]
    fn straight_line_on_an_open_map_has_no_turn() {
        let g = Grid::new(12, 7).unwrap();
        for rule in [Rule::Strict, Rule::Cut] {
            let p = checked(&g, g.index(1, 3), g.index(10, 3), rule);
            assert_eq!(path_metrics(&g, &p).turns, 0);
            assert_eq!(p.len(), 10);
            let p = checked(&g, g.index(0, 0), g.index(6, 6), rule);
            assert_eq!(path_metrics(&g, &p).turns, 0);
        }
    }

    #[test]
    fn off_axis_goal_needs_exactly_one_turn() {
        // 4 straight and 3 diagonal steps: every order is shortest, one turn is least.
        let g = Grid::new(10, 10).unwrap();
        for rule in [Rule::Strict, Rule::Cut] {
            let (s, t) = (g.index(0, 0), g.index(7, 3));
            let p = checked(&g, s, t, rule);
            let m = path_metrics(&g, &p);
            assert_eq!(m.turns, 1);
            assert!(m.turns <= dijkstra(&g, s, t, rule).metrics.turns);
        }
    }

    #[test]
    fn l_shaped_corridor() {
        let g = grid(&[".....", "####.", "####.", "####.", "####."]);
        let (s, t) = (g.index(0, 0), g.index(4, 4));
        // Strict: the corner cannot be cut, so along the row then down the column.
        let p = checked(&g, s, t, Rule::Strict);
        assert_eq!(path_metrics(&g, &p).turns, 1);
        assert_eq!(p.len(), 9);
        // Cut: the diagonal across the corner is shorter, and costs a second turn.
        let p = checked(&g, s, t, Rule::Cut);
        let m = path_metrics(&g, &p);
        assert_eq!((m.straight_steps, m.diagonal_steps), (6, 1));
        assert_eq!(m.turns, 2);
    }

    #[test]
    fn strict_and_cut_differ_around_a_pillar() {
        let g = grid(&["...", ".#.", "..."]);
        let (s, t) = (g.index(0, 0), g.index(2, 2));
        // Strict: 4 straight steps round the pillar, one turn.
        let p = checked(&g, s, t, Rule::Strict);
        let m = path_metrics(&g, &p);
        assert_eq!((m.straight_steps, m.diagonal_steps, m.turns), (4, 0, 1));
        // Cut: 2 + sqrt(2) is shorter; it must turn twice, although a 1-turn path exists.
        let p = checked(&g, s, t, Rule::Cut);
        let m = path_metrics(&g, &p);
        assert_eq!((m.straight_steps, m.diagonal_steps, m.turns), (2, 1, 2));
        // Squeezing between two diagonal walls: cut only.
        let g = grid(&[".#", "#."]);
        assert_eq!(fewest_turn_path(&g, 0, 3, Rule::Cut), Some(vec![0, 3]));
        assert_eq!(fewest_turn_path(&g, 0, 3, Rule::Strict), None);
    }

    #[test]
    fn unreachable_blocked_and_out_of_range_give_none() {
        let g = grid(&["..#..", "..#..", "..#.."]);
        for rule in [Rule::Strict, Rule::Cut] {
            assert_eq!(
                fewest_turn_path(&g, g.index(0, 0), g.index(4, 2), rule),
                None
            );
            assert_eq!(
                fewest_turn_path(&g, g.index(2, 0), g.index(0, 0), rule),
                None
            );
            assert_eq!(fewest_turn_path(&g, 0, g.len() as u32, rule), None);
        }
    }

    #[test]
    fn start_equal_to_goal() {
        let g = grid(&["..", ".#"]);
        for rule in [Rule::Strict, Rule::Cut] {
            assert_eq!(fewest_turn_path(&g, 2, 2, rule), Some(vec![2]));
            assert_eq!(fewest_turn_path(&g, 3, 3, rule), None);
        }
    }

    #[test]
    fn deterministic_and_never_worse_than_dijkstra() {
        let g = crate::grid::generate::random_obstacles(40, 30, 0.25, 11).unwrap();
        let free: Vec<u32> = (0..g.len() as u32).filter(|&i| g.free_index(i)).collect();
        for rule in [Rule::Strict, Rule::Cut] {
            for k in 0..20 {
                let (s, t) = (free[k * 7 % free.len()], free[(k * 131 + 50) % free.len()]);
                let p = fewest_turn_path(&g, s, t, rule);
                assert_eq!(p, fewest_turn_path(&g, s, t, rule));
                let truth = dijkstra(&g, s, t, rule);
                assert_eq!(p.is_some(), truth.found);
                if let Some(p) = p {
                    validate_path(&g, &p, s, t, rule).unwrap();
                    let m = path_metrics(&g, &p);
                    assert!((m.length - truth.length).abs() < 1e-9);
                    assert!(m.turns <= truth.metrics.turns);
                }
            }
        }
    }
}
