#![cfg(not(target_arch = "wasm32"))]
//! The colony: determinism, "all switches off is the classic ACO" against an independent
//! plain implementation, and the invariants each improvement promises.

mod common;

use jpiaco::colony::power::pow;
use jpiaco::grid::generate;
use jpiaco::grid::metrics::path_metrics;
use jpiaco::grid::{euclid, Grid, Rule};
use jpiaco::rng::Rng;
use jpiaco::{Colony, DeadEnd, Params, Searcher, SeedMode};

fn classic20() -> (Grid, u32, u32) {
    let g = common::load("classic20.txt");
    let s = g.index(0, 0);
    let t = g.index(19, 19);
    (g, s, t)
}

/// The classic ACO of docs/algorithm.md written plainly (no tables, no reuse), drawing one random
/// number per move like the engine. Returns the best length so far after each iteration
/// and the final pheromone.
fn classic_reference(
    grid: &Grid,
    start: u32,
    goal: u32,
    p: &Params,
    iterations: u32,
) -> (Vec<Option<f64>>, Vec<u32>, Vec<f64>) {
    let mut rng = Rng::new(p.seed);
    let n = grid.len();
    let mut tau: Vec<f64> = (0..n as u32)
        .map(|i| if grid.free_index(i) { p.tau0 } else { 0.0 })
        .collect();
    let (gx, gy) = grid.coords(goal);
    // The move budget, from an independent optimal path (equal lengths have equal step
    // counts, as sqrt(2) is irrational).
    let opt = path_metrics(
        grid,
        &jpiaco::search::astar::dijkstra(grid, start, goal, p.rule).path,
    );
    let mut budget = p.max_steps.unwrap_or(
        ((opt.straight_steps + opt.diagonal_steps) * jpiaco::colony::params::MOVE_BUDGET_FACTOR)
            .max(grid.width() + grid.height()),
    );
    // The default budget grows after each iteration until the first ant arrives, up to
    // two moves per free cell; a budget that was set stays.
    let free = (0..n as u32).filter(|&i| grid.free_index(i)).count() as u32;
    let cap = match p.max_steps {
        Some(b) => b,
        None => budget.max(free * jpiaco::colony::params::MOVE_BUDGET_CAP_PER_CELL),
    };
    let max_back = p.max_backtracks.unwrap_or(u32::MAX);
    let mut best: Option<(f64, Vec<u32>)> = None;
    let mut curve = Vec::new();
    for _ in 0..iterations {
        let mut arrived: Vec<(f64, Vec<u32>)> = Vec::new();
        for _ in 0..p.ants {
            let mut visited = vec![false; n];
            let mut path = vec![start];
            visited[start as usize] = true;
            let mut cur = start;
            let mut ok = true;
            let mut moves = 0u32;
            let mut back = 0u32;
            while cur != goal {
                if moves >= budget {
                    ok = false;
                    break;
                }
                let (x, y) = grid.coords(cur);
                let mut cand = Vec::new();
                for d in 0..8u8 {
                    if !grid.can_step(x as i32, y as i32, d, p.rule) {
                        continue;
                    }
                    let j = (cur as i64 + grid.offset(d)) as u32;
                    if visited[j as usize] {
                        continue;
                    }
                    let (jx, jy) = grid.coords(j);
                    let eta = if j == goal {
                        p.eta_goal
                    } else {
                        1.0 / euclid(jx, jy, gx, gy)
                    };
                    let w = pow(tau[j as usize], p.alpha) * pow(eta, p.beta);
                    cand.push((j, w));
                }
                if cand.is_empty() {
                    // Dead end: step back (the dead cell stays visited) or die.
                    if p.dead_end == DeadEnd::Backtrack && back < max_back && path.len() > 1 {
                        path.pop();
                        cur = *path.last().unwrap();
                        back += 1;
                        moves += 1;
                        continue;
                    }
                    ok = false;
                    break;
                }
                let total: f64 = cand.iter().map(|c| c.1).sum();
                let r = rng.next_f64();
                let mut pick = cand.len() - 1;
                if total > 0.0 && total.is_finite() {
                    let mut acc = 0.0;
                    for (i, c) in cand.iter().enumerate() {
                        acc += c.1;
                        if acc > r * total {
                            pick = i;
                            break;
                        }
                    }
                } else {
                    pick = ((r * cand.len() as f64) as usize).min(cand.len() - 1);
                }
                cur = cand[pick].0;
                visited[cur as usize] = true;
                path.push(cur);
                moves += 1;
            }
            if ok {
                arrived.push((path_metrics(grid, &path).length, path));
            }
        }
        if best.is_none() && arrived.is_empty() {
            budget = (budget * jpiaco::colony::params::MOVE_BUDGET_GROWTH).min(cap);
        }
        for t in tau.iter_mut() {
            *t *= 1.0 - p.rho;
        }
        for (len, path) in &arrived {
            for &c in path {
                tau[c as usize] += p.q / len.max(1.0);
            }
        }
        for (len, path) in &arrived {
            if best.as_ref().is_none_or(|b| *len < b.0 - 1e-9) {
                best = Some((*len, path.clone()));
            }
        }
        curve.push(best.as_ref().map(|b| b.0));
    }
    let path = best.map(|b| b.1).unwrap_or_default();
    (curve, path, tau)
}

fn run(colony: &mut Colony, k: u32) -> Vec<Option<f64>> {
    (0..k)
        .map(|_| colony.step().best.map(|m| m.length))
        .collect()
}

#[test]
fn all_switches_off_is_exactly_the_classic_aco() {
    let (grid, s, g) = classic20();
    for (rule, dead_end) in [
        (Rule::Strict, DeadEnd::Backtrack),
        (Rule::Cut, DeadEnd::Backtrack),
        (Rule::Strict, DeadEnd::Die),
        (Rule::Cut, DeadEnd::Die),
    ] {
        for seed in [1u64, 7, 123] {
            let p = Params {
                rule,
                seed,
                dead_end,
                ..Params::classic()
            };
            let mut colony = Colony::new(grid.clone(), s, g, p.clone()).unwrap();
            let curve = run(&mut colony, 30);
            let (ref_curve, ref_path, ref_tau) = classic_reference(&grid, s, g, &p, 30);
            assert_eq!(curve, ref_curve, "rule {rule} seed {seed} {dead_end:?}");
            assert_eq!(colony.best_path(), &ref_path[..]);
            assert_eq!(colony.pheromone_f64(), &ref_tau[..], "pheromone differs");
        }
    }
}

#[test]
fn improvement_settings_are_inert_when_switched_off() {
    let (grid, s, g) = classic20();
    let plain = Params::classic();
    let odd = Params {
        gau: 77.0,
        turn_weight: 9.0,
        pau_max: 500.0,
        pau_min: 3.0,
        seed_mode: SeedMode::JumpPoints,
        ..Params::classic()
    };
    let mut a = Colony::new(grid.clone(), s, g, plain).unwrap();
    let mut b = Colony::new(grid, s, g, odd).unwrap();
    assert_eq!(run(&mut a, 20), run(&mut b, 20));
    assert_eq!(a.pheromone_f64(), b.pheromone_f64());
}

#[test]
fn same_seed_same_run_and_reset_replays() {
    let (grid, s, g) = classic20();
    let p = Params {
        seed: 99,
        ..Params::default()
    };
    let mut a = Colony::new(grid.clone(), s, g, p.clone()).unwrap();
    let mut b = Colony::new(grid.clone(), s, g, p).unwrap();
    let ra: Vec<_> = (0..15).map(|_| a.step()).collect();
    let rb: Vec<_> = (0..15).map(|_| b.step()).collect();
    assert_eq!(ra, rb);
    assert_eq!(a.ant_cells(), b.ant_cells());
    a.reset();
    let again: Vec<_> = (0..15).map(|_| a.step()).collect();
    assert_eq!(again, ra);
    // A different seed takes different walks.
    let mut c = Colony::new(
        grid,
        s,
        g,
        Params {
            seed: 100,
            ..Params::default()
        },
    )
    .unwrap();
    c.step();
    b.reset();
    b.step();
    assert_ne!(b.ant_cells(), c.ant_cells());
}

#[test]
fn seeding_raises_the_seed_cells() {
    let (grid, s, g) = classic20();
    for (mode, max_min) in [(SeedMode::JumpPoints, false), (SeedMode::Path, true)] {
        let p = Params {
            seed_mode: mode,
            max_min,
            ..Params::classic()
        };
        let p = Params {
            jps_seed: true,
            ..p
        };
        let c = Colony::new(grid.clone(), s, g, p.clone()).unwrap();
        let want: &[u32] = match mode {
            SeedMode::JumpPoints => &c.jps().jump_points,
            SeedMode::Path => &c.jps().path,
        };
        assert_eq!(c.seed_cells(), want);
        let base = if max_min {
            p.q / (p.rho * c.jps().length)
        } else {
            p.tau0
        };
        let tau = c.pheromone_f64();
        for i in 0..grid.len() as u32 {
            let want = if !grid.free_index(i) {
                0.0
            } else if c.seed_cells().contains(&i) {
                p.gau * base
            } else {
                base
            };
            assert!((tau[i as usize] - want).abs() < 1e-12, "cell {i}");
        }
    }
}

#[test]
fn max_min_bounds_hold_after_every_update() {
    let (grid, s, g) = classic20();
    let p = Params {
        max_min: true,
        ..Params::classic()
    };
    let mut c = Colony::new(grid, s, g, p.clone()).unwrap();
    for _ in 0..30 {
        let st = c.step();
        if let Some(b) = st.best {
            let hi = p.q / (p.rho * b.length);
            let lo = hi / 40.0;
            assert!(st.tau_max <= hi * (1.0 + 1e-12), "{} > {hi}", st.tau_max);
            assert!(st.tau_min >= lo * (1.0 - 1e-12), "{} < {lo}", st.tau_min);
        }
    }
}

#[test]
fn reward_and_punishment_change_the_field_by_pau() {
    let (grid, s, g) = classic20();
    let base = Params {
        seed: 5,
        ..Params::classic()
    };
    let rp = Params {
        reward_punish: true,
        ..base.clone()
    };
    let mut a = Colony::new(grid.clone(), s, g, base).unwrap();
    let mut b = Colony::new(grid, s, g, rp.clone()).unwrap();
    // The first iteration's walks are identical (same pheromone); only the update differs.
    a.step();
    let st = b.step();
    assert_eq!(a.ant_cells(), b.ant_cells());
    assert_eq!(st.pau, rp.pau_max);
    let best_len = st.iter_best.unwrap();
    let gain = rp.pau_max * rp.q / best_len;
    let offs = b.ant_offsets();
    let best_ant = (0..rp.ants as usize)
        .find(|&k| {
            b.ant_arrived()[k] == 1 && {
                let p = &b.ant_cells()[offs[k] as usize..offs[k + 1] as usize];
                (path_metrics(b.grid(), p).length - best_len).abs() < 1e-12
            }
        })
        .unwrap();
    let path = &b.ant_cells()[offs[best_ant] as usize..offs[best_ant + 1] as usize];
    for &c in path {
        let d = b.pheromone_f64()[c as usize] - a.pheromone_f64()[c as usize];
        assert!((d - gain).abs() < 1e-9, "cell {c}: {d} vs {gain}");
    }
    let lowered = (0..b.grid().len())
        .filter(|&i| b.pheromone_f64()[i] < a.pheromone_f64()[i] - 1e-12)
        .count();
    assert!(lowered > 0, "the worst path lost nothing");
}

#[test]
fn backtracking_ants_arrive_more_often() {
    let (grid, s, g) = classic20();
    let die = Params {
        seed: 3,
        dead_end: DeadEnd::Die,
        ..Params::classic()
    };
    let back = Params {
        dead_end: DeadEnd::Backtrack,
        ..die.clone()
    };
    let mut a = Colony::new(grid.clone(), s, g, die).unwrap();
    let mut b = Colony::new(grid, s, g, back).unwrap();
    let arrived = |c: &mut Colony| (0..10).map(|_| c.step().arrived).sum::<u32>();
    let (da, db) = (arrived(&mut a), arrived(&mut b));
    assert!(db > da, "backtrack {db} vs die {da}");
}

#[test]
fn every_ant_dead_ends_without_hanging() {
    // A one-wide corridor with a dead-end side pocket next to the start: with beta large,
    // ants head for the pocket; whatever they do, every iteration reports and ends.
    let text = "0000000000\n0111111110\n0000000010\n1111111010\n0000000000\n";
    let grid = jpiaco::formats::map::parse_matrix(text).unwrap();
    let p = Params {
        ants: 20,
        ..Params::classic()
    };
    let mut c = Colony::new(grid.clone(), grid.index(0, 2), grid.index(9, 4), p).unwrap();
    let t0 = std::time::Instant::now();
    for _ in 0..50 {
        let st = c.step();
        assert_eq!(st.arrived + st.lost, 20);
    }
    assert!(t0.elapsed().as_secs_f64() < 1.0);
}

#[test]
fn jpiaco_beats_classic_on_classic20() {
    // The library-level form of docs/colony-quality.md's compare claim, on fewer seeds.
    // Under both rules: within 1% of the optimum, fewer turns, earlier stabilization.
    let (grid, s, g) = classic20();
    for rule in [Rule::Strict, Rule::Cut] {
        let base = Params {
            rule,
            ..Params::default()
        };
        let variants = jpiaco::experiment::table2_variants(&base);
        let r = jpiaco::experiment::compare(&grid, s, g, &variants, 5).unwrap();
        let aco = &r.rows[0];
        let jp = &r.rows[1];
        assert_eq!((aco.name, jp.name), ("aco", "jpiaco"));
        assert!(
            jp.ratio.unwrap() <= 1.01,
            "{rule}: jpiaco ratio {:?}",
            jp.ratio
        );
        assert!(jp.mean_turns.unwrap() < aco.mean_turns.unwrap(), "{rule}");
        assert!(
            jp.mean_stabilized.unwrap() < aco.mean_stabilized.unwrap(),
            "{rule}"
        );
        assert_eq!(r.rows.len(), 18);
    }
}

/// A cup: the start sits inside a wall shaped like a "[" rotated to face away from the
/// goal, so an ant pulled toward the goal fills the cup before it walks out of its mouth.
fn cup() -> (Grid, u32, u32) {
    let mut g = Grid::new(160, 160).unwrap();
    for y in 10..=150 {
        g.set_blocked(120, y, true);
    }
    for x in 10..=120 {
        g.set_blocked(x, 10, true);
        g.set_blocked(x, 150, true);
    }
    let (s, t) = (g.index(110, 80), g.index(150, 80));
    (g, s, t)
}

#[test]
fn the_default_budget_grows_until_an_ant_arrives_and_the_reference_agrees() {
    let (grid, s, g) = cup();
    let free = (0..grid.len() as u32)
        .filter(|&i| grid.free_index(i))
        .count() as u32;
    // Few ants, so that a whole iteration can miss.
    let p = Params {
        seed: 5,
        ants: 2,
        ..Params::classic()
    };
    let mut colony = Colony::new(grid.clone(), s, g, p.clone()).unwrap();
    let start_budget = colony.move_budget();
    let mut budgets = vec![start_budget];
    let mut first_arrival = None;
    for k in 1..=12 {
        let st = colony.step();
        budgets.push(colony.move_budget());
        if st.arrived > 0 && first_arrival.is_none() {
            first_arrival = Some(k);
        }
    }
    let first = first_arrival.expect("within the growing budget an ant arrives");
    assert!(
        first > 1,
        "the pocket defeats the first budget {start_budget}: {budgets:?}"
    );
    for k in 1..budgets.len() {
        let want = if k < first {
            (budgets[k - 1] * jpiaco::colony::params::MOVE_BUDGET_GROWTH).min(2 * free)
        } else {
            budgets[k - 1]
        };
        assert_eq!(budgets[k], want, "iteration {k}: {budgets:?}");
    }
    colony.reset();
    assert_eq!(colony.move_budget(), start_budget);
    let curve = run(&mut colony, 12);
    let (ref_curve, ref_path, _) = classic_reference(&grid, s, g, &p, 12);
    assert_eq!(curve, ref_curve);
    assert_eq!(colony.best_path(), &ref_path[..]);
    // A budget that was set does not grow.
    let fixed = Params {
        max_steps: Some(start_budget),
        ..p
    };
    let mut c = Colony::new(grid, s, g, fixed).unwrap();
    c.step_many(3);
    assert_eq!(c.move_budget(), start_budget);
}

/// An open map with a wall dropped across the middle, leaving one gap at the bottom.
fn wall_with_gap(g: &Grid) -> Grid {
    let mut edited = g.clone();
    let x = g.width() / 2;
    for y in 0..g.height() - 2 {
        edited.set_blocked(x, y, true);
    }
    edited
}

#[test]
fn an_edit_keeps_the_run_going_on_the_new_map() {
    let g = Grid::new(40, 40).unwrap();
    let (s, t) = (g.index(0, 0), g.index(39, 39));
    for p in [Params::default(), Params::classic()] {
        let mut c = Colony::new(g.clone(), s, t, p.clone()).unwrap();
        c.step_many(10);
        let edited = wall_with_gap(&g);
        c.edit(edited.clone(), s, t).unwrap();
        assert_eq!(c.iteration(), 10, "the run goes on");
        for i in 0..edited.len() as u32 {
            if !edited.free_index(i) {
                assert_eq!(
                    c.pheromone_f64()[i as usize],
                    0.0,
                    "a new wall has no pheromone"
                );
            }
        }
        let optimal = c.jps().length;
        let dijkstra = jpiaco::search::astar::dijkstra(&edited, s, t, p.rule).length;
        assert!(
            (optimal - dijkstra).abs() < 1e-9,
            "the optimum moved with the map"
        );
        let mut recovered = None;
        for k in 11..=110 {
            let st = c.step();
            assert_eq!(st.iteration, k);
            for a in 0..c.ant_offsets().len() - 1 {
                let path =
                    &c.ant_cells()[c.ant_offsets()[a] as usize..c.ant_offsets()[a + 1] as usize];
                assert!(
                    path.iter().all(|&i| edited.free_index(i)),
                    "an ant crossed a wall"
                );
            }
            if let Some(b) = st.best {
                jpiaco::grid::metrics::validate_path(&edited, c.best_path(), s, t, p.rule).unwrap();
                if recovered.is_none() && b.length <= optimal * 1.01 {
                    recovered = Some(k);
                }
            }
        }
        if !p.is_classic() {
            assert!(
                recovered.is_some(),
                "JPIACO gets within 1% of the new optimum"
            );
        }
    }
}

#[test]
fn a_refused_edit_changes_nothing() {
    let g = Grid::new(20, 20).unwrap();
    let (s, t) = (g.index(0, 0), g.index(19, 19));
    let mut c = Colony::new(g.clone(), s, t, Params::default()).unwrap();
    c.step_many(5);
    let tau = c.pheromone_f64().to_vec();
    let best = c.best_path().to_vec();
    // A full wall: the goal is cut off.
    let mut cut = g.clone();
    for y in 0..20 {
        cut.set_blocked(10, y, true);
    }
    let e = c.edit(cut, s, t).unwrap_err();
    assert!(matches!(e, jpiaco::Error::Unreachable { .. }), "{e}");
    let e = c.edit(Grid::new(21, 20).unwrap(), s, t).unwrap_err();
    assert!(e.to_string().contains("size"), "{e}");
    let mut walled = g.clone();
    walled.set_blocked(19, 19, true);
    assert!(c.edit(walled, s, t).is_err(), "the goal on a wall");
    assert_eq!(c.pheromone_f64(), &tau[..]);
    assert_eq!(c.best_path(), &best[..]);
    assert_eq!(c.grid(), &g);
    assert_eq!(c.iteration(), 5);
    // Moving the goal drops the best path (it joined the old goal).
    c.edit(g.clone(), s, g.index(10, 19)).unwrap();
    assert!(c.best_path().is_empty());
    assert_eq!(c.step().iteration, 6);
}

#[test]
fn reseeding_after_an_edit_is_a_switch() {
    let g = Grid::new(30, 30).unwrap();
    let (s, t) = (g.index(0, 0), g.index(29, 29));
    let edited = wall_with_gap(&g);
    let seeded = |reseed: bool| {
        let p = Params {
            reseed_on_edit: reseed,
            ..Params::default()
        };
        let mut c = Colony::new(g.clone(), s, t, p).unwrap();
        c.step_many(3);
        c.edit(edited.clone(), s, t).unwrap();
        let tau = c.pheromone_f64();
        let path = c.jps().path.clone();
        path.iter().map(|&i| tau[i as usize]).sum::<f64>()
    };
    assert!(
        seeded(true) > seeded(false),
        "re-seeding raises the new path"
    );
}

/// The default JPIACO reads no exact search beyond its seed: the switch set is pinned here,
/// and changing a default switch is a decision this test makes visible.
#[test]
fn the_default_switch_set_is_pinned() {
    let p = Params::default();
    let on = p.switches_on();
    assert_eq!(
        on,
        [
            "jpsSeed",
            "turnHeuristic",
            "rewardPunish",
            "maxMin",
            "seedFewestTurns",
            "turnTieBreak",
            "eliteDeposit",
            "reseedOnEdit",
            "detourHeuristic",
            "seedAtBounds",
            "loopErasure",
            "pBestBounds",
        ]
    );
    assert!(
        !p.field_heuristic,
        "the distance field is the oracle, off by default"
    );
}

/// The first move's candidates at the start, with the heuristic factor of each.
fn start_etas(grid: &Grid, params: &Params) -> Vec<(u32, f64)> {
    let (start, goal) = (grid.index(1, 1), grid.index(28, 28));
    let mut c = Colony::new(grid.clone(), start, goal, params.clone()).unwrap();
    c.step();
    let m = jpiaco::colony::explain::explain_move(&c, 0, 0).unwrap();
    m.candidates.iter().map(|k| (k.cell, k.eta_beta)).collect()
}

/// The default heuristic of a cell knows no walls: painting a wall far from it (here one
/// across the way to the goal) leaves every factor the ants read there unchanged, where the
/// oracle's distance field changes.
#[test]
fn the_default_heuristic_of_a_cell_ignores_a_far_wall() {
    let open = Grid::new(30, 30).unwrap();
    let mut walled = open.clone();
    for x in 5..30 {
        walled.set_blocked(x, 15, true);
    }
    let p = Params::default();
    assert_eq!(start_etas(&open, &p), start_etas(&walled, &p));
    let oracle = Params {
        field_heuristic: true,
        ..Params::default()
    };
    assert_ne!(start_etas(&open, &oracle), start_etas(&walled, &oracle));
}

/// JPS seeding is load-bearing on the page's own maps: on the default map (classic20) and
/// the presets with more than one way through (arena, random, blocks and rooms at the
/// page's 40x40 and a few seeds), switching seeding off leaves JPIACO worse or slower, by
/// the quality suite's seeding target. (The empty preset's optimum is the straight
/// diagonal the heuristic points along, and a maze has one way through: nothing for a
/// seed to show there.)
#[test]
fn switching_seeding_off_shows_on_the_pages_maps() {
    use jpiaco::colony::Variant;
    use jpiaco::experiment::compare;
    use jpiaco::experiment::suite::{seeding_shows, TARGETS};
    let mut maps: Vec<(String, Grid, u32, u32)> = Vec::new();
    let (grid, s, g) = classic20();
    maps.push(("classic20".into(), grid, s, g));
    let arena = jpiaco::experiment::suite::movingai_maps().remove(0);
    maps.push(("arena".into(), arena.grid, arena.start, arena.goal));
    for seed in [1, 2] {
        for (kind, mut grid) in [
            (
                "random",
                generate::random_obstacles(40, 40, 0.25, seed).unwrap(),
            ),
            ("blocks", generate::blocks(40, 40, 0.25, seed).unwrap()),
            (
                "rooms",
                generate::rooms(
                    40,
                    40,
                    generate::ROOM_SIDE,
                    generate::ROOM_EXTRA_DOORS,
                    seed,
                )
                .unwrap(),
            ),
        ] {
            let ((sx, sy), (gx, gy), _) = generate::connect_corners(&mut grid);
            let (s, g) = (grid.index(sx, sy), grid.index(gx, gy));
            maps.push((format!("{kind} seed {seed}"), grid, s, g));
        }
    }
    for rule in [Rule::Strict, Rule::Cut] {
        let on = Params {
            rule,
            ..Params::default()
        };
        let off = Params {
            jps_seed: false,
            ..on.clone()
        };
        let variants = [
            Variant {
                name: "jpiaco",
                params: on,
            },
            Variant {
                name: "no_seed",
                params: off,
            },
        ];
        for (name, grid, s, g) in &maps {
            let r = compare(grid, *s, *g, &variants, 4).unwrap();
            assert!(
                seeding_shows(&TARGETS, &r.rows[0], &r.rows[1]),
                "{name} {rule}: seeded {:?} at {:?}, seeding off {:?} at {:?}",
                r.rows[0].ratio,
                r.rows[0].mean_stabilized,
                r.rows[1].ratio,
                r.rows[1].mean_stabilized
            );
        }
    }
}

/// An iteration walked in parts (`walk_until` stopping after every few ants, as the page
/// spreads a big map's iteration over frames) gives the colony exactly what `step` gives:
/// the same stats, pheromone and ants, for the classic colony and JPIACO; an edit in the
/// middle of a walk drops the ants under way and changes nothing else.
#[test]
fn an_iteration_walked_in_parts_equals_a_whole_step() {
    let (g, s, t) = classic20();
    for params in [Params::classic(), Params::default()] {
        let mut whole = Colony::new(g.clone(), s, t, params.clone()).unwrap();
        let mut parts = Colony::new(g.clone(), s, t, params.clone()).unwrap();
        for k in 1..=12u32 {
            let a = whole.step();
            let mut calls = 0;
            // Stop after every k-th ant (k = 1: after each).
            while !parts.walk_until(|| {
                calls += 1;
                calls % k == 0
            }) {
                assert!(parts.ants_walked() < params.ants);
                assert_eq!(
                    parts.iteration(),
                    k - 1,
                    "nothing moves before the walk ends"
                );
            }
            let b = parts.finish_walk();
            assert_eq!(format!("{a:?}"), format!("{b:?}"));
            assert_eq!(whole.pheromone_f64(), parts.pheromone_f64());
            assert_eq!(whole.ant_cells(), parts.ant_cells());
            assert_eq!(whole.ant_offsets(), parts.ant_offsets());
        }
        // A walk under way, then an edit: the ants under way are gone, the last
        // iteration's too (they walked the old map), and the next step walks afresh.
        let mut n = 0;
        assert!(!parts.walk_until(|| {
            n += 1;
            n == 3
        }));
        assert_eq!(parts.ants_walked(), 3);
        let mut g2 = g.clone();
        let (x, y) = (10u32, 0u32);
        if g2.free(x as i32, y as i32) && g2.index(x, y) != s && g2.index(x, y) != t {
            g2.set_blocked(x, y, true);
        }
        whole.edit(g2.clone(), s, t).unwrap();
        parts.edit(g2, s, t).unwrap();
        assert_eq!(parts.ants_walked(), 0);
        assert_eq!(format!("{:?}", whole.step()), format!("{:?}", parts.step()));
        assert_eq!(whole.pheromone_f64(), parts.pheromone_f64());
    }
}

/// Terrain: a mud field (cost 9) across the straight way from S to G, with a way round it.
/// The exact search goes round (A*, as every exact search runs on a map with costs), and so
/// does JPIACO with the default parameters, its best within 1% of the exact cost; both
/// colonies' paths cost what they report.
#[test]
fn a_mud_field_is_gone_round_by_the_exact_search_and_by_jpiaco() {
    let mut g = Grid::new(40, 21).unwrap();
    for y in 3..18 {
        for x in 12..28 {
            g.set_cost(x, y, 9).unwrap();
        }
    }
    let (s, t) = (g.index(0, 10), g.index(39, 10));
    let exact = Searcher::new().jps(&g, s, t, Rule::Strict);
    let mud = |path: &[u32]| path.iter().filter(|&&c| g.cost(c) == 9).count();
    assert!(exact.found);
    assert_eq!(mud(&exact.path), 0, "the exact path goes round the mud");
    let straight_cost = 12.0 + 16.0 * 9.0 + 12.0;
    assert!(
        exact.length < straight_cost,
        "{} vs {straight_cost}",
        exact.length
    );
    let mut jp = Colony::new(g.clone(), s, t, Params::default()).unwrap();
    jp.step_many(100);
    let best = jp.best_metrics().unwrap();
    assert!(
        best.length <= exact.length * 1.01,
        "JPIACO {} vs {}",
        best.length,
        exact.length
    );
    assert_eq!(mud(jp.best_path()), 0, "JPIACO goes round the mud");
    assert_eq!(path_metrics(&g, jp.best_path()).length, best.length);
    let mut aco = Colony::new(g.clone(), s, t, Params::classic()).unwrap();
    aco.step_many(30);
    if let Some(m) = aco.best_metrics() {
        assert!(m.length >= exact.length - 1e-9);
        assert_eq!(path_metrics(&g, aco.best_path()).length, m.length);
    }
}
