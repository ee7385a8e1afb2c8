#![cfg(not(target_arch = "wasm32"))]
//! The fewest-turn optimal path against brute force: on small random maps under both
//! rules, an exhaustive walk over every simple path gives the shortest length and the
//! fewest turns at that length, and `fewest_turn_path` must match both. On a large map it
//! must be as short as JPS and turn no more often.

use std::time::Instant;

use jpiaco::grid::generate::random_obstacles;
use jpiaco::grid::metrics::{path_metrics, validate_path};
use jpiaco::grid::{turn_units, Grid, Rule, DX, DY};
use jpiaco::search::astar::dijkstra;
use jpiaco::search::fewest_turns::fewest_turn_path;
use jpiaco::Searcher;
use proptest::prelude::*;

mod common;
use common::strategies;

/// Lengths closer than this are equal (exact lengths of different step counts on these
/// small maps differ by far more).
const EPS: f64 = 1e-9;

/// The brute-force answer: (shortest length, fewest turns among paths of that length).
struct Best {
    length: f64,
    turns: u32,
}

/// Depth-first search over every simple path from `start` to `goal`, pruning only a
/// branch already longer than the best complete path found so far.
fn brute_force(grid: &Grid, start: u32, goal: u32, rule: Rule) -> Option<Best> {
    struct Walk<'a> {
        grid: &'a Grid,
        goal: u32,
        rule: Rule,
        on_path: Vec<bool>,
        best: Option<Best>,
    }
    impl Walk<'_> {
        fn go(&mut self, cell: u32, heading: Option<u8>, length: f64, turns: u32) {
            if let Some(b) = &self.best {
                if length > b.length + EPS {
                    return;
                }
            }
            if cell == self.goal {
                let better = match &self.best {
                    None => true,
                    Some(b) => {
                        length < b.length - EPS || (length <= b.length + EPS && turns < b.turns)
                    }
                };
                if better {
                    self.best = Some(Best { length, turns });
                }
                return;
            }
            let (x, y) = self.grid.coords(cell);
            for d in 0..8u8 {
                if !self.grid.can_step(x as i32, y as i32, d, self.rule) {
                    continue;
                }
                let nx = (x as i32 + DX[d as usize]) as u32;
                let ny = (y as i32 + DY[d as usize]) as u32;
                let next = self.grid.index(nx, ny);
                if self.on_path[next as usize] {
                    continue;
                }
                let turned = heading.is_some_and(|h| turn_units(h, d) != 0);
                let step = if d % 2 == 1 {
                    std::f64::consts::SQRT_2
                } else {
                    1.0
                };
                self.on_path[next as usize] = true;
                self.go(next, Some(d), length + step, turns + u32::from(turned));
                self.on_path[next as usize] = false;
            }
        }
    }
    let mut walk = Walk {
        grid,
        goal,
        rule,
        on_path: vec![false; grid.len()],
        best: None,
    };
    walk.on_path[start as usize] = true;
    walk.go(start, None, 0.0, 0);
    walk.best
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn matches_brute_force((grid, s, g) in strategies::map(1..=5, 0.4), rule in strategies::rule()) {
        let truth = brute_force(&grid, s, g, rule);
        let dij = dijkstra(&grid, s, g, rule);
        let got = fewest_turn_path(&grid, s, g, rule);
        prop_assert_eq!(truth.is_some(), dij.found, "the brute force disagrees with Dijkstra");
        prop_assert_eq!(got.is_some(), truth.is_some());
        if let (Some(path), Some(best)) = (got, truth) {
            validate_path(&grid, &path, s, g, rule).map_err(TestCaseError::fail)?;
            let m = path_metrics(&grid, &path);
            prop_assert!((best.length - dij.length).abs() < EPS, "brute {} vs dijkstra {}", best.length, dij.length);
            prop_assert!((m.length - dij.length).abs() < EPS, "length {} vs dijkstra {}", m.length, dij.length);
            prop_assert_eq!(m.turns, best.turns, "path {:?}", path);
        }
    }
}

#[test]
fn large_map_as_short_as_jps_with_no_more_turns() {
    const SIDE: u32 = 512;
    const DENSITY: f64 = 0.2;
    let mut searcher = Searcher::new();
    for seed in 1..=4u64 {
        let mut grid = random_obstacles(SIDE, SIDE, DENSITY, seed).unwrap();
        let ends = [(0, 0), (SIDE - 1, SIDE - 1), (SIDE - 1, 0), (0, SIDE - 1)];
        for &(x, y) in &ends {
            grid.set_blocked(x, y, false);
        }
        for rule in [Rule::Strict, Rule::Cut] {
            for (a, b) in [(ends[0], ends[1]), (ends[2], ends[3])] {
                let (s, g) = (grid.index(a.0, a.1), grid.index(b.0, b.1));
                let jps = searcher.jps(&grid, s, g, rule);
                let t0 = Instant::now();
                let path = fewest_turn_path(&grid, s, g, rule);
                let elapsed = t0.elapsed();
                assert_eq!(path.is_some(), jps.found, "seed {seed} {rule}");
                let Some(path) = path else { continue };
                validate_path(&grid, &path, s, g, rule).unwrap();
                let m = path_metrics(&grid, &path);
                assert!(
                    (m.length - jps.length).abs() < 1e-6,
                    "seed {seed} {rule}: {} vs jps {}",
                    m.length,
                    jps.length
                );
                assert!(m.turns <= jps.metrics.turns, "seed {seed} {rule}");
                eprintln!(
                    "seed {seed} {rule}: length {:.3}, turns {} (jps {}), {:.1} ms",
                    m.length,
                    m.turns,
                    jps.metrics.turns,
                    elapsed.as_secs_f64() * 1e3
                );
            }
        }
    }
}
