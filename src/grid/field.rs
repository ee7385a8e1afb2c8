//! Exact distance fields: the shortest distance from one cell to every other.
//!
//! Kept as step counts (straight, diagonal) so that lengths compare exactly.
//!
//! Why counts: `a + b sqrt(2)` with integers `a, b` is equal for two paths only when both
//! counts are equal (`sqrt(2)` is irrational), so "this move lies on an optimal path" is an
//! integer test, with no float tolerance to choose. The field is what the colony's
//! distance-field heuristic reads (`Params::field_heuristic`) and what the fewest-turn
//! optimal search walks.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use crate::grid::metrics::length_of_counts;
use crate::grid::{is_diagonal, Grid, Rule};

/// A distance in step counts: `straight + sqrt(2) * diagonal`, exact. On a map with cell
/// costs each step counts the cost of the cell it enters (the counts are then cost-weighted
/// sums, still whole numbers). `UNREACHED` marks cells with no path to the source.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Counts {
    /// Straight steps (each weighted by the cost of the cell it enters).
    pub straight: u32,
    /// Diagonal steps (each weighted by the cost of the cell it enters).
    pub diagonal: u32,
}

impl Counts {
    /// The distance of the source to itself.
    pub const ZERO: Counts = Counts {
        straight: 0,
        diagonal: 0,
    };
    /// The marker for a cell with no path to the source: [`Counts::length`] is infinite
    /// for it, so it never looks shorter than a real distance.
    pub const UNREACHED: Counts = Counts {
        straight: u32::MAX,
        diagonal: u32::MAX,
    };

    /// Whether this is a real distance rather than [`Counts::UNREACHED`].
    #[inline]
    pub fn reached(self) -> bool {
        self != Counts::UNREACHED
    }

    /// The length `straight + diagonal * sqrt(2)` (infinite when unreached).
    #[inline]
    pub fn length(self) -> f64 {
        if self.reached() {
            length_of_counts(self.straight, self.diagonal)
        } else {
            f64::INFINITY
        }
    }

    /// One more step in direction `d`.
    #[inline]
    pub fn plus_step(self, d: u8) -> Counts {
        self.plus_costed_step(d, 1)
    }

    /// One more step in direction `d` into a cell of cost `cost`.
    #[inline]
    pub fn plus_costed_step(self, d: u8, cost: u8) -> Counts {
        let cost = cost as u32;
        if is_diagonal(d) {
            Counts {
                straight: self.straight,
                diagonal: self.diagonal + cost,
            }
        } else {
            Counts {
                straight: self.straight + cost,
                diagonal: self.diagonal,
            }
        }
    }

    /// The sum of two distances, as when a path is joined from two pieces.
    #[inline]
    pub fn plus(self, o: Counts) -> Counts {
        Counts {
            straight: self.straight + o.straight,
            diagonal: self.diagonal + o.diagonal,
        }
    }
}

/// Shortest distance from `source` to every cell under `rule` (Dijkstra); each step costs
/// its length times the cost of the cell it enters. Moves are symmetric under every rule,
/// so on a uniform map this is also the distance from every cell to `source`; with cell
/// costs that is [`distance_field_to`].
pub fn distance_field(grid: &Grid, source: u32, rule: Rule) -> Vec<Counts> {
    field(grid, source, rule, false)
}

/// Shortest distance from every cell to `target` under `rule`: a step costs its length
/// times the cost of the cell it enters, so the cell's own cost is not in its distance
/// (the goal's is). The same as [`distance_field`] on a uniform map.
pub fn distance_field_to(grid: &Grid, target: u32, rule: Rule) -> Vec<Counts> {
    field(grid, target, rule, true)
}

/// Dijkstra from `source` outwards; `towards` says the distances are of paths into
/// `source` (a relaxed step from `c` back to neighbour `j` enters `c`).
fn field(grid: &Grid, source: u32, rule: Rule, towards: bool) -> Vec<Counts> {
    let n = grid.len();
    let mut dist = vec![Counts::UNREACHED; n];
    if source as usize >= n || !grid.free_index(source) {
        return dist;
    }
    let masks = grid.move_masks(rule);
    let offsets: [i64; 8] = std::array::from_fn(|d| grid.offset(d as u8));
    // Lengths are non-negative, so their IEEE bits order like the numbers.
    let mut open = BinaryHeap::new();
    dist[source as usize] = Counts::ZERO;
    open.push(Reverse((0u64, source)));
    while let Some(Reverse((key, c))) = open.pop() {
        let dc = dist[c as usize];
        if key != dc.length().to_bits() {
            continue; // a stale entry: c was reached more cheaply since
        }
        let mask = masks[c as usize];
        for d in 0..8u8 {
            if mask & (1 << d) == 0 {
                continue;
            }
            let j = (c as i64 + offsets[d as usize]) as usize;
            let entered = if towards { c } else { j as u32 };
            let nd = dc.plus_costed_step(d, grid.cost(entered));
            let len = nd.length();
            if len < dist[j].length() {
                dist[j] = nd;
                open.push(Reverse((len.to_bits(), j as u32)));
            }
        }
    }
    dist
}

/// A turn count no path reaches (cells with no path to the goal).
pub const NO_TURNS: u32 = u32::MAX;

/// For every cell `j` and heading `e` an ant arrived in: the fewest turns left to the goal
/// along moves that stay on a shortest path to it (`dist` is [`distance_field_to`] the
/// goal). Index `j * 8 + e`. The turn-aware form of the field heuristic scores a step by
/// the turns it adds against the best step from there, as the length form scores distance.
///
/// Every shortest move ends in a cell nearer the goal, so taking cells by increasing
/// distance finds each cell's successors already done: one pass, 64 checks per cell.
pub fn turns_to_goal(grid: &Grid, dist: &[Counts], goal: u32, rule: Rule) -> Vec<u32> {
    let n = grid.len();
    let mut turns = vec![NO_TURNS; n * 8];
    let mut order: Vec<u32> = (0..n as u32)
        .filter(|&i| dist[i as usize].reached())
        .collect();
    order.sort_by(|&a, &b| {
        dist[a as usize]
            .length()
            .total_cmp(&dist[b as usize].length())
            .then(a.cmp(&b))
    });
    let masks = grid.move_masks(rule);
    let offsets: [i64; 8] = std::array::from_fn(|d| grid.offset(d as u8));
    for &j in &order {
        let ju = j as usize;
        if j == goal {
            turns[ju * 8..ju * 8 + 8].fill(0);
            continue;
        }
        // Shortest moves from j and the fewest turns after each.
        let mut after = [NO_TURNS; 8];
        for f in 0..8u8 {
            if masks[ju] & (1 << f) == 0 {
                continue;
            }
            let k = (j as i64 + offsets[f as usize]) as usize;
            if dist[k].plus_costed_step(f, grid.cost(k as u32)) == dist[ju] {
                after[f as usize] = turns[k * 8 + f as usize];
            }
        }
        for e in 0..8usize {
            let mut best = NO_TURNS;
            for (f, &a) in after.iter().enumerate() {
                if a != NO_TURNS {
                    best = best.min(a + (f != e) as u32);
                }
            }
            turns[ju * 8 + e] = best;
        }
    }
    turns
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::search::astar::dijkstra;

    #[test]
    fn field_matches_dijkstra_lengths() {
        let g = crate::grid::generate::random_obstacles(30, 20, 0.3, 7).unwrap();
        for rule in [Rule::Strict, Rule::Cut] {
            let src = (0..g.len() as u32).find(|&i| g.free_index(i)).unwrap();
            let f = distance_field(&g, src, rule);
            for t in (0..g.len() as u32).step_by(7) {
                if !g.free_index(t) {
                    assert!(!f[t as usize].reached());
                    continue;
                }
                let r = dijkstra(&g, src, t, rule);
                assert_eq!(r.found, f[t as usize].reached());
                if r.found {
                    assert!((r.length - f[t as usize].length()).abs() < 1e-9);
                }
            }
        }
    }
}
