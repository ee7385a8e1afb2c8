#![cfg(not(target_arch = "wasm32"))]
//! A robot with a size and a turn limit, against independent references, on random maps
//! under every movement rule: the closed cells are those the definition gives (a brute-force
//! scan for wall centres within the radius); the optimum on the open cells is a plain
//! Dijkstra's on the grid inflated by that scan; with a turn limit, the optimum (length, then
//! turns) is a plain Dijkstra's over (cell, heading) written here, with lengths compared
//! exactly; no returned path enters a closed cell or turns past the limit; both colonies'
//! best paths keep to the open cells.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use jpiaco::grid::clearance::{Clearance, Inflation};
use jpiaco::grid::metrics::validate_path;
use jpiaco::grid::{is_diagonal, turn_units, Grid, Rule, DX, DY};
use jpiaco::search::astar::dijkstra;
use jpiaco::search::jps_plus::JumpTable;
use jpiaco::search::turn_limited::{turn_limited, within_limit, TurnLimit, TURN_LIMITS};
use jpiaco::search::Exact;
use jpiaco::{Colony, Params, Searcher};
use proptest::prelude::*;

mod common;
use common::strategies;

/// Blocked cells of the grid inflated by `r`: the walls, and every free cell with a wall
/// cell's centre within `r` of its centre (by a scan of every pair).
fn inflated(grid: &Grid, r: f64) -> Vec<bool> {
    let cells = grid.len() as u32;
    (0..cells)
        .map(|i| {
            let (x, y) = grid.coords(i);
            !grid.free_index(i)
                || (0..cells).any(|j| {
                    let (wx, wy) = grid.coords(j);
                    let d2 = (wx as f64 - x as f64).powi(2) + (wy as f64 - y as f64).powi(2);
                    !grid.free_index(j) && d2.sqrt() <= r + 1e-9
                })
        })
        .collect()
}

/// A length `straight + diagonal * sqrt(2)` (each step weighted by its cell's cost), kept
/// as integers and compared exactly.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
struct Exactly(i64, i64);

impl Ord for Exactly {
    fn cmp(&self, o: &Self) -> Ordering {
        // sign of p + q sqrt(2), with p, q the differences.
        let (p, q) = (self.0 - o.0, self.1 - o.1);
        match (p.signum(), q.signum()) {
            (a, b) if a >= 0 && b >= 0 => (a + b).cmp(&0),
            (a, b) if a <= 0 && b <= 0 => 0.cmp(&-(a + b)),
            (1, _) => (p * p).cmp(&(2 * q * q)),
            _ => (2 * q * q).cmp(&(p * p)),
        }
    }
}
impl PartialOrd for Exactly {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// The best (length, turns) from `start` to `goal` over states (cell, heading) where no
/// step turns by more than `limit` units of 45 degrees, by plain Dijkstra (no heuristic);
/// `None` when the goal is not reached.
fn reference(grid: &Grid, start: u32, goal: u32, rule: Rule, limit: u8) -> Option<(Exactly, u32)> {
    if start == goal {
        return Some((Exactly(0, 0), 0));
    }
    const NONE: usize = 8;
    let n = grid.len();
    let mut best = vec![None::<(Exactly, u32)>; n * 9];
    let mut heap = BinaryHeap::new();
    let key = |s: usize| s;
    best[key(start as usize * 9 + NONE)] = Some((Exactly(0, 0), 0));
    heap.push(std::cmp::Reverse((
        Exactly(0, 0),
        0u32,
        start as usize * 9 + NONE,
    )));
    while let Some(std::cmp::Reverse((len, turns, s))) = heap.pop() {
        if best[s] != Some((len, turns)) {
            continue;
        }
        let (c, a) = ((s / 9) as u32, s % 9);
        if c == goal {
            return Some((len, turns));
        }
        let (x, y) = grid.coords(c);
        for d in 0..8u8 {
            if !grid.can_step(x as i32, y as i32, d, rule)
                || (a != NONE && turn_units(a as u8, d) > limit)
            {
                continue;
            }
            let j = grid.index(
                (x as i32 + DX[d as usize]) as u32,
                (y as i32 + DY[d as usize]) as u32,
            );
            let cost = grid.cost(j) as i64;
            let next = if is_diagonal(d) {
                Exactly(len.0, len.1 + cost)
            } else {
                Exactly(len.0 + cost, len.1)
            };
            let t = turns + (a != NONE && a != d as usize) as u32;
            let ns = j as usize * 9 + d as usize;
            if best[ns].is_none_or(|b| (next, t) < b) {
                best[ns] = Some((next, t));
                heap.push(std::cmp::Reverse((next, t, ns)));
            }
        }
    }
    None
}

/// The exact length of a path on `grid`, as [`reference`] counts it.
fn exact_length(grid: &Grid, path: &[u32]) -> Exactly {
    let mut len = Exactly(0, 0);
    for w in path.windows(2) {
        let ((ax, ay), (bx, by)) = (grid.coords(w[0]), grid.coords(w[1]));
        let cost = grid.cost(w[1]) as i64;
        if ax != bx && ay != by {
            len.1 += cost;
        } else {
            len.0 += cost;
        }
    }
    len
}

/// A map of `strategies::map` with some free cells given costs 2 or 3 (under `with_costs`).
fn with_terrain(mut grid: Grid, costs: &[u8], with_costs: bool) -> Grid {
    if with_costs {
        for i in 0..grid.len() as u32 {
            let (x, y) = grid.coords(i);
            let c = costs[i as usize % costs.len()];
            if grid.free_index(i) && c > 1 {
                grid.set_cost(x, y, c).unwrap();
            }
        }
    }
    grid
}

const RADII: [f64; 8] = [0.0, 0.5, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn the_optimum_with_a_radius_is_dijkstra_on_the_inflated_grid(
        (grid, s, g) in strategies::map(2..=14, 0.25),
        rule in strategies::rule(),
        r in prop::sample::select(&RADII[..]),
    ) {
        let c = Clearance::new(&grid, r).unwrap();
        let blocked = inflated(&grid, r);
        let closed: Vec<u32> = (0..grid.len() as u32).filter(|&i| grid.free_index(i) && blocked[i as usize]).collect();
        prop_assert_eq!(c.closed_cells(), closed);
        let stands = |i: u32| !blocked[i as usize];
        prop_assert_eq!(c.check_endpoint(&grid, "start", s).is_ok(), stands(s));
        if !stands(s) || !stands(g) {
            return Ok(());
        }
        let cells: Vec<u8> = blocked.iter().map(|&b| b as u8).collect();
        let truth = dijkstra(&Grid::from_cells(grid.width(), grid.height(), cells).unwrap(), s, g, rule);
        let open = c.open_grid(&grid);
        for exact in Exact::ALL {
            let table = exact.under(&open, rule).needs_table().then(|| JumpTable::build(&open, rule));
            let got = exact.run(&mut Searcher::new(), &open, table.as_ref(), s, g, rule);
            prop_assert_eq!(got.found, truth.found, "{}", exact.name());
            prop_assert!((got.length - truth.length).abs() < 1e-9, "{} {} vs {}", exact.name(), got.length, truth.length);
            prop_assert!(got.path.iter().all(|&i| stands(i)), "{} enters a closed cell", exact.name());
            if got.found {
                prop_assert!(validate_path(&grid, &got.path, s, g, rule).is_ok());
            }
        }
    }

    /// nav2's safety margin: each open cell's cost is the larger of its painted terrain and
    /// nav2's decay at its distance to the nearest wall centre (by a scan of every pair),
    /// mapped onto 1..=9; the optimum is Dijkstra's on that map, under every rule.
    #[test]
    fn the_optimum_with_a_safety_margin_is_dijkstra_on_the_costed_inflated_grid(
        (grid, s, g) in strategies::map(2..=12, 0.2),
        rule in strategies::rule(),
        r in prop::sample::select(&RADII[..4]),
        margin in prop::sample::select(&[0.5, 1.0, 2.0, 3.5, 6.0][..]),
        scaling in prop::sample::select(&[0.1, 0.5, 1.0, 3.0][..]),
        costs in prop::collection::vec(1u8..=3, 1..8),
        with_costs in any::<bool>(),
    ) {
        let grid = with_terrain(grid, &costs, with_costs);
        let inflation = Inflation { radius: margin, scaling };
        let c = Clearance::with_margin(&grid, r, inflation).unwrap();
        let blocked = inflated(&grid, r);
        let mut truth_map = Grid::from_cells(grid.width(), grid.height(), blocked.iter().map(|&b| b as u8).collect()).unwrap();
        for i in 0..grid.len() as u32 {
            if blocked[i as usize] {
                continue;
            }
            let (x, y) = grid.coords(i);
            let d = (0..grid.len() as u32)
                .filter(|&j| !grid.free_index(j))
                .map(|j| {
                    let (wx, wy) = grid.coords(j);
                    ((wx as f64 - x as f64).powi(2) + (wy as f64 - y as f64).powi(2)).sqrt()
                })
                .fold(f64::INFINITY, f64::min);
            let nav2 = if d <= margin + 1e-9 { (252.0 * (-scaling * (d - r).max(0.0)).exp()).floor() } else { 0.0 };
            let want = grid.cost(i).max(1 + (8.0 * nav2 / 252.0).round() as u8);
            prop_assert_eq!(c.open_cost(&grid, i), want, "cell ({},{}) at {} from a wall", x, y, d);
            if want > 1 {
                truth_map.set_cost(x, y, want).unwrap();
            }
        }
        let open = c.open_grid(&grid);
        for i in 0..grid.len() as u32 {
            prop_assert_eq!(open.free_index(i), truth_map.free_index(i));
            prop_assert_eq!(open.cost(i), truth_map.cost(i));
        }
        if blocked[s as usize] || blocked[g as usize] {
            return Ok(());
        }
        let truth = dijkstra(&truth_map, s, g, rule);
        for exact in Exact::ALL {
            let table = exact.under(&open, rule).needs_table().then(|| JumpTable::build(&open, rule));
            let got = exact.run(&mut Searcher::new(), &open, table.as_ref(), s, g, rule);
            prop_assert_eq!(got.found, truth.found, "{}", exact.name());
            prop_assert!((got.length - truth.length).abs() < 1e-9, "{} {} vs {}", exact.name(), got.length, truth.length);
        }
    }

    /// The session keeps the robot's view in step cell by cell (`RobotMap::update`): after
    /// every painted wall, freed cell or cost, its closed cells are the brute-force scan's,
    /// its planning map is the inflated grid with the painted costs, and its optimum is
    /// Dijkstra's there.
    #[test]
    fn a_painted_map_keeps_the_robots_closed_cells_and_optimum(
        (grid, s, g) in strategies::map(3..=12, 0.2),
        rule in strategies::rule(),
        r in prop::sample::select(&RADII[..]),
        margin in prop::sample::select(&[0.0, 0.0, 1.5, 3.0][..]),
        paints in prop::collection::vec((0u32..144, 0u8..4), 1..12),
    ) {
        use jpiaco::session::Session;
        let p = Params { rule, robot_radius: r, inflation_radius: margin, ..Params::default() };
        if !p.robot() {
            return Ok(());
        }
        let mut session = Session::from_grid(grid.clone(), p.clone());
        let (sx, sy) = grid.coords(s);
        let (gx, gy) = grid.coords(g);
        session.set_start(sx, sy).unwrap();
        session.set_goal(gx, gy).unwrap();
        for (cell, what) in paints {
            let (x, y) = session.grid().coords(cell % grid.len() as u32);
            // 0: a wall, 1: free, 2 and 3: that cost on a free cell.
            match what {
                0 => { session.set_cell(x, y, true).unwrap(); }
                1 => { session.set_cell(x, y, false).unwrap(); }
                c => { session.set_cell_cost(x, y, c).unwrap(); }
            }
            let now = session.grid().clone();
            let blocked = inflated(&now, r);
            let closed: Vec<u8> = (0..now.len()).map(|i| (now.free_index(i as u32) && blocked[i]) as u8).collect();
            prop_assert_eq!(session.closed_cells(), &closed[..]);
            let fresh = Clearance::with_margin(&now, r, p.inflation()).unwrap().open_grid(&now);
            let open = session.planning_grid();
            for i in 0..now.len() as u32 {
                prop_assert_eq!(open.free_index(i), !blocked[i as usize], "cell {} open", i);
                if open.free_index(i) {
                    prop_assert_eq!(open.cost(i), fresh.cost(i), "cell {} cost", i);
                }
            }
            if blocked[s as usize] || blocked[g as usize] {
                prop_assert!(session.exact().is_err(), "a closed endpoint is refused");
                continue;
            }
            let truth = dijkstra(&fresh, s, g, rule);
            let got = session.exact().unwrap();
            prop_assert_eq!(got.found, truth.found);
            prop_assert!((got.length - truth.length).abs() < 1e-9, "{} vs {}", got.length, truth.length);
        }
    }

    #[test]
    fn the_optimum_under_a_turn_limit_is_dijkstra_over_cell_and_heading(
        (grid, s, g) in strategies::map(2..=12, 0.3),
        rule in strategies::rule(),
        deg in prop::sample::select(&TURN_LIMITS[..]),
        costs in prop::collection::vec(1u8..=3, 1..8),
        with_costs in any::<bool>(),
    ) {
        let grid = with_terrain(grid, &costs, with_costs);
        let limit = TurnLimit::from_degrees(deg).unwrap();
        let got = turn_limited(&grid, s, g, rule, limit);
        let truth = reference(&grid, s, g, rule, (deg / 45) as u8);
        prop_assert_eq!(got.found, truth.is_some(), "limit {}", deg);
        if let Some((len, turns)) = truth {
            prop_assert_eq!(exact_length(&grid, &got.path), len, "length under {} deg", deg);
            prop_assert_eq!(got.metrics.turns, turns, "the fewest turns among the shortest");
            prop_assert!(within_limit(&grid, &got.path, limit) || got.path.len() < 3);
            prop_assert!(validate_path(&grid, &got.path, s, g, rule).is_ok());
            if limit.is_none() {
                prop_assert!((got.length - dijkstra(&grid, s, g, rule).length).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn a_radius_and_a_turn_limit_together_keep_both(
        (grid, s, g) in strategies::map(3..=12, 0.15),
        rule in strategies::rule(),
        r in prop::sample::select(&RADII[..5]),
        deg in prop::sample::select(&TURN_LIMITS[..3]),
    ) {
        let c = Clearance::new(&grid, r).unwrap();
        if c.is_closed(s) || c.is_closed(g) {
            return Ok(());
        }
        let open = c.open_grid(&grid);
        let limit = TurnLimit::from_degrees(deg).unwrap();
        let got = turn_limited(&open, s, g, rule, limit);
        let truth = reference(&open, s, g, rule, (deg / 45) as u8);
        prop_assert_eq!(got.found, truth.is_some());
        prop_assert!(got.path.iter().all(|&i| !c.is_closed(i)));
        prop_assert!(within_limit(&open, &got.path, limit) || got.path.len() < 3);
    }
}

#[test]
fn both_colonies_keep_to_the_open_cells() {
    for seed in 0..6u64 {
        let grid = jpiaco::grid::generate::random_obstacles(30, 30, 0.08, seed).unwrap();
        let c = Clearance::new(&grid, 1.5).unwrap();
        let open = c.open_grid(&grid);
        let free: Vec<u32> = (0..open.len() as u32)
            .filter(|&i| open.free_index(i))
            .collect();
        let (s, g) = (free[0], *free.last().unwrap());
        if !dijkstra(&open, s, g, Rule::Strict).found {
            continue;
        }
        for base in [Params::classic(), Params::default()] {
            let p = Params {
                iterations: 20,
                seed,
                ..base
            };
            let mut colony = Colony::new(open.clone(), s, g, p).unwrap();
            colony.step_many(20);
            let best = colony.best_path();
            assert!(
                best.iter().all(|&i| !c.is_closed(i) && grid.free_index(i)),
                "seed {seed}"
            );
            if !best.is_empty() {
                assert!(validate_path(&grid, best, s, g, Rule::Strict).is_ok());
            }
        }
    }
}

#[test]
fn both_colonies_keep_to_the_turn_limit_and_reach_its_optimum() {
    for seed in 0..6u64 {
        let grid = jpiaco::grid::generate::random_obstacles(24, 24, 0.2, seed).unwrap();
        let free: Vec<u32> = (0..grid.len() as u32)
            .filter(|&i| grid.free_index(i))
            .collect();
        let (s, g) = (free[0], *free.last().unwrap());
        for deg in [45, 90, 135] {
            let limit = TurnLimit::from_degrees(deg).unwrap();
            let optimum = turn_limited(&grid, s, g, Rule::Strict, limit);
            if !optimum.found {
                continue;
            }
            for base in [Params::classic(), Params::default()] {
                let jpiaco = base.jps_seed;
                let p = Params {
                    iterations: 30,
                    seed,
                    max_turn: limit,
                    ..base
                };
                let mut colony = Colony::new(grid.clone(), s, g, p).unwrap();
                assert_eq!(
                    colony.jps().length,
                    optimum.length,
                    "the colony's optimum is the limited one"
                );
                colony.step_many(30);
                let best = colony.best_path();
                if best.is_empty() {
                    continue;
                }
                assert!(within_limit(&grid, best, limit), "seed {seed}, {deg} deg");
                assert!(validate_path(&grid, best, s, g, Rule::Strict).is_ok());
                let length = colony.best_metrics().unwrap().length;
                assert!(length >= optimum.length - 1e-9);
                if jpiaco {
                    // The seed is the limited optimum: JPIACO keeps it.
                    assert!(
                        (length - optimum.length).abs() < 1e-9,
                        "seed {seed}, {deg} deg: {length} vs {}",
                        optimum.length
                    );
                }
            }
        }
    }
}

/// The radius as a parameter: a colony closes the cells itself (its optimum is the one on
/// the inflated grid), and a session's exact search, endpoints and run do the same.
#[test]
fn the_radius_parameter_closes_the_same_cells_in_a_colony_and_a_session() {
    use jpiaco::session::Session;
    for seed in 0..4u64 {
        let grid = jpiaco::grid::generate::random_obstacles(30, 30, 0.06, seed).unwrap();
        let r = 1.5;
        let c = Clearance::new(&grid, r).unwrap();
        let open = c.open_grid(&grid);
        let free: Vec<u32> = (0..open.len() as u32)
            .filter(|&i| open.free_index(i))
            .collect();
        let (s, g) = (free[0], *free.last().unwrap());
        let truth = dijkstra(&open, s, g, Rule::Strict);
        if !truth.found {
            continue;
        }
        let p = Params {
            iterations: 15,
            seed,
            robot_radius: r,
            ..Params::default()
        };
        let mut colony = Colony::new(grid.clone(), s, g, p.clone()).unwrap();
        assert!(
            (colony.jps().length - truth.length).abs() < 1e-9,
            "the colony's optimum is the robot's"
        );
        colony.step_many(15);
        assert!(colony.best_path().iter().all(|&i| !c.is_closed(i)));

        let mut session = Session::from_grid(grid.clone(), p);
        session
            .set_start(grid.coords(s).0, grid.coords(s).1)
            .unwrap();
        session
            .set_goal(grid.coords(g).0, grid.coords(g).1)
            .unwrap();
        assert!((session.exact().unwrap().length - truth.length).abs() < 1e-9);
        assert!((session.astar().unwrap().length - truth.length).abs() < 1e-9);
        assert_eq!(
            session.closed_cells().iter().filter(|&&b| b == 1).count(),
            c.count()
        );
        session.reset().unwrap();
        session.step_boards().unwrap();
        for colony in session.colonies() {
            assert!(colony.best_path().iter().all(|&i| !c.is_closed(i)));
        }
        // A closed endpoint is refused by name.
        if let Some(&closed) = c.closed_cells().first() {
            let (x, y) = grid.coords(closed);
            let e = session
                .set_start(x, y)
                .and_then(|_| session.exact().map(|_| ()))
                .unwrap_err();
            assert!(e.to_string().contains("cannot stand on it"), "{e}");
        }
    }
}

/// A run on a ROS map: its report carries the placement and each board's best path in
/// metres, reads back and replays equal; a share link keeps the placement; a report whose
/// placement or poses are not its link's is refused by name.
#[test]
fn a_run_report_on_a_ros_map_carries_its_placement_and_paths_in_metres() {
    use jpiaco::formats::ros::Unknown;
    use jpiaco::session::report::RunReport;
    use jpiaco::session::Session;
    let read = |name: &str| std::fs::read(common::map_path(name)).unwrap();
    let yaml = String::from_utf8(read("lab.yaml")).unwrap();
    let mut session = Session::comparison(4, 4).unwrap();
    session
        .load_ros_map(&yaml, &read("lab.pgm"), Unknown::Blocked)
        .unwrap();
    session
        .set_params(Params {
            iterations: 6,
            robot_radius: 2.0,
            max_turn: TurnLimit::from_degrees(90).unwrap(),
            ..Params::default()
        })
        .unwrap();
    session.set_start(20, 30).unwrap();
    session.set_goal(80, 80).unwrap();
    let placement = *session.placement().unwrap();
    assert_eq!(
        (placement.resolution, placement.origin),
        (0.05, [-1.0, -0.5, 0.0])
    );
    session.reset().unwrap();
    for _ in 0..6 {
        session.step_boards().unwrap();
    }
    let report = session.run_report().unwrap();
    assert_eq!(report.placement, Some(placement));
    for (b, c) in report.best.iter().zip(session.colonies()) {
        let world = b.world.as_ref().expect("a best path in metres");
        assert_eq!(world.len(), b.path.len());
        assert!(!world.is_empty(), "{} found a path", b.board);
        assert_eq!(world, &placement.poses(session.grid(), c.best_path()));
    }
    let text = report.to_json();
    let back = RunReport::parse(&text).unwrap();
    assert_eq!(back, report);
    let again = Session::replay_report(&back).unwrap();
    assert_eq!(again.placement(), Some(&placement), "the link carries it");
    assert_eq!(report.first_difference(&again.run_report().unwrap()), None);

    // Tampered: the placement, then one pose.
    let mut json: serde_json::Value = serde_json::from_str(&text).unwrap();
    json["placement"]["resolution"] = 0.1.into();
    let e = RunReport::parse(&json.to_string()).unwrap_err();
    assert!(e.to_string().contains("placement is"), "{e}");
    let mut json: serde_json::Value = serde_json::from_str(&text).unwrap();
    json["best"][1]["world"][0][0] = 99.0.into();
    let e = RunReport::parse(&json.to_string()).unwrap_err();
    assert!(e.to_string().contains("best[1].world"), "{e}");
}
