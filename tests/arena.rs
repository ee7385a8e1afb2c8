#![cfg(not(target_arch = "wasm32"))]
//! JPS and A* on the MovingAI arena benchmark: every optimal length matches the file.

mod common;

use jpiaco::formats::map::parse_scen;
use jpiaco::{Rule, Searcher};

#[test]
fn jps_and_astar_match_every_arena_scenario() {
    let grid = common::load("arena.map");
    let text = std::fs::read_to_string(common::map_path("arena.map.scen")).unwrap();
    let rows = parse_scen(&text).unwrap();
    assert_eq!(rows.len(), 160);
    let mut searcher = Searcher::new();
    let (mut jps_expanded, mut astar_expanded) = (0u64, 0u64);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!((r.width, r.height), (grid.width(), grid.height()));
        let s = grid.index(r.sx, r.sy);
        let g = grid.index(r.gx, r.gy);
        let j = searcher.jps(&grid, s, g, Rule::Strict);
        let a = searcher.astar(&grid, s, g, Rule::Strict);
        // The file rounds lengths to 5 decimals.
        for (name, got) in [("jps", &j), ("astar", &a)] {
            assert!(got.found, "row {k}: {name} found no path");
            let rel = (got.length - r.optimal).abs() / r.optimal.max(1.0);
            assert!(
                rel <= 1e-5,
                "row {k}: {name} {} vs optimal {}",
                got.length,
                r.optimal
            );
        }
        jps_expanded += j.expanded as u64;
        astar_expanded += a.expanded as u64;
    }
    assert!(
        jps_expanded * 2 < astar_expanded,
        "jps expanded {jps_expanded} nodes, A* {astar_expanded}"
    );
}

#[test]
fn classic20_reference_lengths() {
    let grid = common::load("classic20.txt");
    assert_eq!((grid.width(), grid.height()), (20, 20));
    let s = grid.index(0, 0);
    let g = grid.index(19, 19);
    let strict = Searcher::new().jps(&grid, s, g, Rule::Strict);
    let cut = Searcher::new().jps(&grid, s, g, Rule::Cut);
    assert!((strict.length - 37.8995).abs() < 1e-4, "{}", strict.length);
    assert!((cut.length - 34.3848).abs() < 1e-4, "{}", cut.length);
}

/// Under `4`, the four-connected JPS and A* give Dijkstra's length on every MovingAI map of
/// the repository (random connected pairs) and on generated mazes, and JPS expands fewer
/// nodes than A* on each map.
#[test]
fn jps4_and_astar_under_4_equal_dijkstra_on_every_map_and_maze() {
    use jpiaco::experiment::random_scenarios;
    use jpiaco::grid::generate;
    let mut maps: Vec<(String, jpiaco::Grid)> = ["arena.map", "losttemple.map", "random100.map"]
        .iter()
        .map(|m| (m.to_string(), common::load(m)))
        .collect();
    for seed in 1..=3 {
        maps.push((
            format!("maze seed {seed}"),
            generate::maze(81, 81, seed).unwrap(),
        ));
    }
    let mut searcher = Searcher::new();
    for (name, grid) in &maps {
        let rows = random_scenarios(grid, name, 40, 7, Rule::Four).unwrap();
        let (mut jps, mut astar) = (0u64, 0u64);
        for r in &rows {
            let (s, g) = (grid.index(r.sx, r.sy), grid.index(r.gx, r.gy));
            let truth = searcher.dijkstra(grid, s, g, Rule::Four);
            let j = searcher.jps4(grid, s, g);
            let a = searcher.astar(grid, s, g, Rule::Four);
            assert!(truth.found, "{name}: a connected pair");
            for (algo, got) in [("jps4", &j), ("astar", &a)] {
                assert_eq!(got.length, truth.length, "{name}: {algo}");
            }
            jps += j.expanded as u64;
            astar += a.expanded as u64;
        }
        assert!(jps < astar, "{name}: jps4 expanded {jps} nodes, A* {astar}");
    }
}
