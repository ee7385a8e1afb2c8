#![cfg(not(target_arch = "wasm32"))]
//! Property tests: on random maps and mazes with loops under both rules, JPS, JPS2, JPS+
//! and A* are exactly as short as Dijkstra, with octile distance or with landmark bounds
//! as their heuristic,
//! every path any algorithm returns is a legal walk, and JPS+ tables kept up to date by
//! local edits equal tables built from scratch.

use jpiaco::grid::metrics::validate_path;
use jpiaco::grid::{Grid, Rule};
use jpiaco::search::astar::dijkstra;
use jpiaco::search::jps_plus::JumpTable;
use jpiaco::search::landmarks::Landmarks;
use jpiaco::search::smooth::{smooth, waypoint_length};
use jpiaco::{Colony, DeadEnd, Params, SearchResult, Searcher};
use proptest::prelude::*;

mod common;
use common::strategies;

/// Whether the segment between the centres of cells `a` and `b` meets the square of cell
/// `c`: its closed square (`strict`: touching a corner counts) or its open one (`cut`). An
/// independent check of `smooth::line_of_sight`: a clipping of the segment to the square in
/// exact integer arithmetic (coordinates doubled, so centres are integers).
fn segment_meets_cell(grid: &Grid, a: u32, b: u32, c: u32, closed: bool) -> bool {
    let p = |i: u32| {
        let (x, y) = grid.coords(i);
        (2 * x as i64 + 1, 2 * y as i64 + 1)
    };
    let ((ax, ay), (bx, by)) = (p(a), p(b));
    let (cx, cy) = grid.coords(c);
    let (lo_x, lo_y) = (2 * cx as i64, 2 * cy as i64);
    // The parameter interval [lo, hi] (as fractions n / d, d > 0) where one coordinate is
    // inside [lo, lo + 2]; None when it never is.
    let range = |a: i64, b: i64, lo: i64| -> Option<((i64, i64), (i64, i64))> {
        let d = b - a;
        if d == 0 {
            let inside = if closed {
                a >= lo && a <= lo + 2
            } else {
                a > lo && a < lo + 2
            };
            return inside.then_some(((0, 1), (1, 1)));
        }
        let (t0, t1) = ((lo - a, d), (lo + 2 - a, d));
        let norm = |(n, d): (i64, i64)| if d < 0 { (-n, -d) } else { (n, d) };
        let (t0, t1) = (norm(t0), norm(t1));
        let less = |x: (i64, i64), y: (i64, i64)| x.0 * y.1 < y.0 * x.1;
        Some(if less(t0, t1) { (t0, t1) } else { (t1, t0) })
    };
    let (Some(rx), Some(ry)) = (range(ax, bx, lo_x), range(ay, by, lo_y)) else {
        return false;
    };
    let cmp = |x: (i64, i64), y: (i64, i64)| (x.0 * y.1).cmp(&(y.0 * x.1));
    let max = |x, y| if cmp(x, y).is_ge() { x } else { y };
    let min = |x, y| if cmp(x, y).is_le() { x } else { y };
    let lo = max(max(rx.0, ry.0), (0, 1));
    let hi = min(min(rx.1, ry.1), (1, 1));
    if closed {
        cmp(lo, hi).is_le()
    } else {
        cmp(lo, hi).is_lt()
    }
}

/// Search `name`'s result `r` from `s` to `g` against Dijkstra's `truth`: found alike, the
/// same length and a legal path when found, no path when not.
fn agrees_with(
    truth: &SearchResult,
    name: &str,
    r: &SearchResult,
    grid: &Grid,
    s: u32,
    g: u32,
    rule: Rule,
) -> Result<(), TestCaseError> {
    prop_assert_eq!(r.found, truth.found, "{}", name);
    if truth.found {
        prop_assert!(
            (r.length - truth.length).abs() < 1e-9,
            "{} {} vs dijkstra {}",
            name,
            r.length,
            truth.length
        );
        validate_path(grid, &r.path, s, g, rule).map_err(TestCaseError::fail)?;
    } else {
        prop_assert!(r.path.is_empty(), "{}", name);
    }
    Ok(())
}

/// A jump point search builds its result from the waypoints; its metrics and turning
/// points must equal those computed cell by cell from its path.
fn same_as_cell_by_cell(grid: &Grid, r: &SearchResult) -> Result<(), TestCaseError> {
    let cells = SearchResult::finish(grid, r.path.clone(), Vec::new(), 0);
    prop_assert_eq!(&r.metrics, &cells.metrics);
    prop_assert_eq!(&r.jump_points, &cells.jump_points);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    #[test]
    fn jps_and_astar_equal_dijkstra((grid, s, g) in strategies::map(2..=27, 0.45), rule in strategies::rule()) {
        let mut searcher = Searcher::new();
        let truth = dijkstra(&grid, s, g, rule);
        let j = searcher.jps(&grid, s, g, rule);
        let a = searcher.astar(&grid, s, g, rule);
        prop_assert_eq!(j.found, truth.found);
        prop_assert_eq!(a.found, truth.found);
        if truth.found {
            prop_assert!((j.length - truth.length).abs() < 1e-9, "jps {} vs dijkstra {}", j.length, truth.length);
            prop_assert!((a.length - truth.length).abs() < 1e-9, "astar {} vs dijkstra {}", a.length, truth.length);
            validate_path(&grid, &j.path, s, g, rule).map_err(TestCaseError::fail)?;
            validate_path(&grid, &a.path, s, g, rule).map_err(TestCaseError::fail)?;
            validate_path(&grid, &truth.path, s, g, rule).map_err(TestCaseError::fail)?;
            // The jump points lie on the path, in order, from start to goal.
            prop_assert_eq!(j.jump_points.first(), Some(&s));
            prop_assert_eq!(j.jump_points.last(), Some(&g));
            let mut k = 0;
            for jp in &j.jump_points {
                while k < j.path.len() && j.path[k] != *jp { k += 1; }
                prop_assert!(k < j.path.len(), "jump point {} not on the path", jp);
            }
            same_as_cell_by_cell(&grid, &j)?;
        } else {
            prop_assert!(j.path.is_empty() && a.path.is_empty());
        }
    }

    #[test]
    fn jps2_jps_plus_and_jps2_plus_equal_dijkstra((grid, s, g) in strategies::map(2..=27, 0.45), rule in strategies::rule()) {
        let mut searcher = Searcher::new();
        let truth = dijkstra(&grid, s, g, rule);
        let table = JumpTable::build(&grid, rule);
        let results = [
            ("jps2", searcher.jps2(&grid, s, g, rule)),
            ("jpsplus", searcher.jps_plus(&grid, &table, s, g)),
            ("jps2plus", searcher.jps2_plus(&grid, &table, s, g)),
        ];
        for (name, r) in results {
            agrees_with(&truth, name, &r, &grid, s, g, rule)?;
            if truth.found {
                prop_assert_eq!(r.jump_points.first(), Some(&s));
                prop_assert_eq!(r.jump_points.last(), Some(&g));
                same_as_cell_by_cell(&grid, &r)?;
            }
        }
    }

    #[test]
    fn every_search_bounded_by_landmarks_equals_dijkstra(
        (grid, s, g) in strategies::map(2..=27, 0.45),
        rule in strategies::rule(),
        count in 1usize..=6,
        built_cut in any::<bool>(),
    ) {
        // Landmarks of either rule: cut ones bound both rules, strict ones must be left
        // out of a cut query (their distances can exceed a cut path's).
        let lm_rule = if built_cut { Rule::Cut } else { Rule::Strict };
        let mut searcher = Searcher::new();
        searcher.set_landmarks(Some(Landmarks::build(&grid, lm_rule, count).unwrap()));
        let truth = dijkstra(&grid, s, g, rule);
        let table = JumpTable::build(&grid, rule);
        let results = [
            ("jps", searcher.jps(&grid, s, g, rule)),
            ("jps2", searcher.jps2(&grid, s, g, rule)),
            ("jpsplus", searcher.jps_plus(&grid, &table, s, g)),
            ("jps2plus", searcher.jps2_plus(&grid, &table, s, g)),
            ("astar", searcher.astar(&grid, s, g, rule)),
            ("dijkstra", searcher.dijkstra(&grid, s, g, rule)),
        ];
        for (name, r) in results {
            agrees_with(&truth, name, &r, &grid, s, g, rule)?;
        }
    }

    #[test]
    fn jump_searches_following_corridors_equal_dijkstra(
        (grid, s, g) in strategies::braided_maze(3..=95, 48),
        rule in strategies::rule(),
        count in 1usize..=3,
    ) {
        // In mazes with loops the jump searches expand corridor corners at once, before
        // their turn (all four under `strict`; under `cut`, these mazes being mostly
        // narrow cells, their single successors, JPS2 and JPS2+ as JPS and JPS+),
        // and a corner followed the long way round is reached again the short way: every
        // length must stay Dijkstra's, with octile distance and with landmarks.
        let truth = dijkstra(&grid, s, g, rule);
        let table = JumpTable::build(&grid, rule);
        let landmarks = Landmarks::build(&grid, rule, count).unwrap();
        for lm in [None, Some(landmarks)] {
            let mut searcher = Searcher::new();
            searcher.set_landmarks(lm);
            let results = [
                ("jps", searcher.jps(&grid, s, g, rule)),
                ("jps2", searcher.jps2(&grid, s, g, rule)),
                ("jpsplus", searcher.jps_plus(&grid, &table, s, g)),
                ("jps2plus", searcher.jps2_plus(&grid, &table, s, g)),
            ];
            for (name, r) in &results {
                agrees_with(&truth, name, r, &grid, s, g, rule)?;
                if truth.found {
                    same_as_cell_by_cell(&grid, r)?;
                }
            }
            // Under `cut` on a mostly narrow map, JPS2 is JPS and JPS2+ is JPS+.
            if rule == Rule::Cut && grid.mostly_narrow() {
                prop_assert_eq!(&results[1].1, &results[0].1);
                prop_assert_eq!(&results[3].1, &results[2].1);
            }
        }
    }

    #[test]
    fn jps_plus_tables_after_local_edits_equal_fresh_ones(
        (grid, s, g) in strategies::map(1..=20, 0.45),
        rule in strategies::rule(),
        edits in prop::collection::vec((0u32..20, 0u32..20, any::<bool>()), 1..40),
    ) {
        let mut grid = grid;
        let mut table = JumpTable::build(&grid, rule);
        for (x, y, blocked) in edits {
            let (x, y) = (x % grid.width(), y % grid.height());
            grid.set_blocked(x, y, blocked);
            table.update_cell(&grid, x, y);
            prop_assert_eq!(&table, &JumpTable::build(&grid, rule), "after ({},{})", x, y);
        }
        // And the updated table still answers exactly.
        if grid.free_index(s) && grid.free_index(g) {
            let truth = dijkstra(&grid, s, g, rule);
            let r = Searcher::new().jps_plus(&grid, &table, s, g);
            prop_assert_eq!(r.found, truth.found);
            prop_assert!((r.length - truth.length).abs() < 1e-9);
        }
    }

    #[test]
    fn smoothed_paths_stay_clear_and_are_never_longer((grid, s, g) in strategies::map(2..=27, 0.45), rule in strategies::rule()) {
        let r = Searcher::new().jps(&grid, s, g, rule);
        if !r.found {
            return Ok(());
        }
        let w = smooth(&grid, &r.path, rule);
        prop_assert_eq!(w.first(), Some(&s));
        prop_assert_eq!(w.last(), Some(&g));
        prop_assert!(waypoint_length(&grid, &w) <= r.length + 1e-9);
        for seg in w.windows(2) {
            for c in 0..grid.len() as u32 {
                if !grid.free_index(c) {
                    prop_assert!(
                        // Closed squares where a line may not pass a blocked corner (`strict`,
                        // `4`); open ones where it may (`cut`, and `one`, whose extra
                        // condition, one free side at a corner, this check leaves out).
                        !segment_meets_cell(&grid, seg[0], seg[1], c, matches!(rule, Rule::Strict | Rule::Four)),
                        "segment {:?} -> {:?} meets wall {:?} under {}",
                        grid.coords(seg[0]), grid.coords(seg[1]), grid.coords(c), rule
                    );
                }
            }
        }
    }

    #[test]
    fn colony_paths_are_legal(
        (grid, s, g) in strategies::map(2..=27, 0.45),
        rule in strategies::rule(),
        backtrack in any::<bool>(),
        classic in any::<bool>(),
        seed in 0..=jpiaco::colony::params::MAX_JS_SEED,
    ) {
        let base = if classic { Params::classic() } else { Params::default() };
        let params = Params {
            ants: 8,
            iterations: 5,
            rule,
            seed,
            dead_end: if backtrack { DeadEnd::Backtrack } else { DeadEnd::Die },
            ..base
        };
        let Ok(mut colony) = Colony::new(grid.clone(), s, g, params) else {
            // Only an unreachable goal may refuse a colony here.
            prop_assert!(!dijkstra(&grid, s, g, rule).found);
            return Ok(());
        };
        let optimal = colony.jps().length;
        for _ in 0..5 {
            let st = colony.step();
            prop_assert_eq!(st.arrived + st.lost, 8);
            let offs = colony.ant_offsets().to_vec();
            for a in 0..8 {
                let path = &colony.ant_cells()[offs[a] as usize..offs[a + 1] as usize];
                prop_assert_eq!(path[0], s);
                if colony.ant_arrived()[a] == 1 {
                    validate_path(&grid, path, s, g, rule).map_err(TestCaseError::fail)?;
                }
            }
            if let Some(b) = st.best {
                validate_path(&grid, colony.best_path(), s, g, rule).map_err(TestCaseError::fail)?;
                prop_assert!(b.length >= optimal - 1e-9);
            }
            prop_assert!(st.tau_min >= 0.0 && st.tau_min <= st.tau_max && st.tau_max.is_finite());
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    /// The four-connected JPS (`4`) against Dijkstra on random walls and braided mazes:
    /// the same length, a legal path through its own jump points.
    #[test]
    fn jps4_equals_dijkstra(
        (grid, s, g) in prop_oneof![strategies::map(2..=27, 0.45), strategies::braided_maze(3..=41, 24)],
    ) {
        let truth = dijkstra(&grid, s, g, Rule::Four);
        let r = Searcher::new().jps4(&grid, s, g);
        agrees_with(&truth, "jps4", &r, &grid, s, g, Rule::Four)?;
        if truth.found {
            prop_assert!(r.expanded <= truth.expanded, "jps4 expanded {} against Dijkstra's {}", r.expanded, truth.expanded);
            prop_assert_eq!(r.jump_points.first(), Some(&s));
            prop_assert_eq!(r.jump_points.last(), Some(&g));
        }
    }
}

/// A plain Dijkstra over cells, written here with float step costs (a step costs its
/// length times the cost of the cell it enters): the reference for maps with costs.
fn costed_reference(grid: &Grid, s: u32, g: u32, rule: Rule) -> Option<f64> {
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;
    let mut best = vec![f64::INFINITY; grid.len()];
    let mut open = BinaryHeap::new();
    best[s as usize] = 0.0;
    open.push(Reverse((0u64, s)));
    while let Some(Reverse((bits, c))) = open.pop() {
        let d = f64::from_bits(bits);
        if d > best[c as usize] {
            continue;
        }
        if c == g {
            return Some(d);
        }
        let (x, y) = grid.coords(c);
        for dir in 0..8u8 {
            if !grid.can_step(x as i32, y as i32, dir, rule) {
                continue;
            }
            let (dx, dy) = (
                jpiaco::grid::DX[dir as usize],
                jpiaco::grid::DY[dir as usize],
            );
            let n = grid.index((x as i32 + dx) as u32, (y as i32 + dy) as u32);
            let len = if dx != 0 && dy != 0 {
                std::f64::consts::SQRT_2
            } else {
                1.0
            };
            let nd = d + len * grid.cost(n) as f64;
            if nd < best[n as usize] {
                best[n as usize] = nd;
                open.push(Reverse((nd.to_bits(), n)));
            }
        }
    }
    None
}

/// The cost of a path of unit steps, computed here.
fn path_cost(grid: &Grid, path: &[u32]) -> f64 {
    path.windows(2)
        .map(|w| {
            let ((ax, ay), (bx, by)) = (grid.coords(w[0]), grid.coords(w[1]));
            let len = if ax != bx && ay != by {
                std::f64::consts::SQRT_2
            } else {
                1.0
            };
            len * grid.cost(w[1]) as f64
        })
        .sum()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// On maps with cell costs, under every rule: every exact search, Dijkstra, the
    /// distance fields and the fewest-turn optimum give the cheapest cost, each path legal
    /// and costing what it says.
    #[test]
    fn every_search_on_costed_maps_equals_a_plain_dijkstra(
        (grid, s, g) in strategies::map(2..=20, 0.3),
        rule in strategies::rule(),
        costs in prop::collection::vec((1u8..=9, any::<bool>()), 400),
    ) {
        let mut grid = grid;
        for (i, &(c, dear)) in costs.iter().enumerate().take(grid.len()) {
            let (x, y) = grid.coords(i as u32);
            if grid.free_index(i as u32) {
                grid.set_cost(x, y, if dear { c } else { 1 }).unwrap();
            }
        }
        let truth = costed_reference(&grid, s, g, rule);
        let table = JumpTable::build(&grid, rule);
        let mut searcher = Searcher::new();
        let results = [
            ("astar", searcher.astar(&grid, s, g, rule)),
            ("dijkstra", searcher.dijkstra(&grid, s, g, rule)),
            ("jps", searcher.jps(&grid, s, g, rule)),
            ("jps2", searcher.jps2(&grid, s, g, rule)),
            ("jps4", searcher.jps4(&grid, s, g)),
            ("jpsplus", searcher.jps_plus(&grid, &table, s, g)),
            ("jps2plus", searcher.jps2_plus(&grid, &table, s, g)),
        ];
        for (name, r) in &results {
            // jps4 is the four-connected search, whatever the rule asked.
            let (want, r_rule) = if *name == "jps4" {
                (costed_reference(&grid, s, g, Rule::Four), Rule::Four)
            } else {
                (truth, rule)
            };
            prop_assert_eq!(r.found, want.is_some(), "{}", name);
            if let Some(t) = want {
                prop_assert!((r.length - t).abs() < 1e-9, "{} {} vs {}", name, r.length, t);
                validate_path(&grid, &r.path, s, g, r_rule).map_err(TestCaseError::fail)?;
                prop_assert!((path_cost(&grid, &r.path) - t).abs() < 1e-9, "{}: the path costs what it says", name);
            }
        }
        if let Some(t) = truth {
            let from = jpiaco::grid::field::distance_field(&grid, s, rule)[g as usize].length();
            let to = jpiaco::grid::field::distance_field_to(&grid, g, rule)[s as usize].length();
            prop_assert!((from - t).abs() < 1e-9 && (to - t).abs() < 1e-9, "fields {} {} vs {}", from, to, t);
            let p = jpiaco::search::fewest_turns::fewest_turn_path(&grid, s, g, rule).expect("reachable");
            validate_path(&grid, &p, s, g, rule).map_err(TestCaseError::fail)?;
            prop_assert!((path_cost(&grid, &p) - t).abs() < 1e-9, "fewest turns costs {} vs {}", path_cost(&grid, &p), t);
        } else {
            prop_assert!(jpiaco::search::fewest_turns::fewest_turn_path(&grid, s, g, rule).is_none());
        }
    }
}
