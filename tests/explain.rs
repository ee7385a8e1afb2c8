#![cfg(not(target_arch = "wasm32"))]
//! Explain a move: the replayed walk is the colony's. For every ant of an iteration and
//! every move, on several maps, both rules, both colonies, both dead-end policies and
//! alpha 1 and not 1: the explained pick is the ant's next cell, the probabilities sum to
//! 1, every candidate is a legal move (and every legal move a candidate), and the factors
//! multiply to the weight.

mod common;

use std::collections::HashSet;

use jpiaco::colony::explain::{
    self, explain_ant, explain_at, explain_move, formula, DeadEndCause, Move, MoveKind,
};
use jpiaco::colony::power::pow;
use jpiaco::grid::generate;
use jpiaco::grid::{Grid, Rule, DX, DY};
use jpiaco::{Colony, DeadEnd, Params};

/// Probabilities must sum to 1 within this.
const SUM_TOLERANCE: f64 = 1e-6;
/// Iterations run before the explained one, so the pheromone is no longer uniform.
const WARM_ITERATIONS: u32 = 3;
/// An alpha that is not 1, so `tau^alpha` comes from its own table.
const ODD_ALPHA: f64 = 1.5;

/// The maps: classic20, a random map and a maze, with their start and goal.
fn maps() -> Vec<(&'static str, Grid, u32, u32)> {
    let classic = common::load("classic20.txt");
    let (s, g) = (classic.index(0, 0), classic.index(19, 19));
    let mut out = vec![("classic20", classic, s, g)];
    for (name, mut grid) in [
        (
            "random40",
            generate::random_obstacles(40, 40, 0.25, 5).unwrap(),
        ),
        ("maze21", generate::maze(21, 21, 2).unwrap()),
    ] {
        let ((sx, sy), (gx, gy), _) = generate::connect_corners(&mut grid);
        let (s, g) = (grid.index(sx, sy), grid.index(gx, gy));
        out.push((name, grid, s, g));
    }
    out
}

/// Checks every move of every ant of `colony`'s last iteration (`seen`: the pheromone
/// before that iteration) and returns the kinds of move met.
fn check_iteration(colony: &Colony, seen: &[f64], what: &str) -> HashSet<&'static str> {
    let p = colony.params();
    let grid = colony.grid();
    assert_eq!(
        colony.seen_pheromone(),
        seen,
        "{what}: the pheromone the ants saw"
    );
    let mut kinds = HashSet::new();
    let offsets = colony.ant_offsets();
    for a in 0..colony.ant_arrived().len() {
        let recorded = &colony.ant_cells()[offsets[a] as usize..offsets[a + 1] as usize];
        let moves = explain_ant(colony, a as u32).unwrap();
        let what = format!("{what}, ant {a}");
        // The path as the moves build it, with the move that pushed each cell.
        let mut stack = vec![colony.start()];
        let mut pushed_by: Vec<Option<usize>> = vec![None];
        let mut visited: HashSet<u32> = HashSet::from([colony.start()]);
        let mut survivors = Vec::new();
        for (k, m) in moves.iter().enumerate() {
            let what = format!("{what}, move {k}");
            assert_eq!(m.index as usize, k, "{what}");
            assert_eq!(m.ant as usize, a, "{what}");
            assert_eq!(m.path, stack, "{what}: the path so far");
            assert_eq!(m.cell, *stack.last().unwrap(), "{what}");
            assert_eq!(grid.coords(m.cell), (m.x, m.y), "{what}");
            assert_eq!(m.kind.is_last(), k + 1 == moves.len(), "{what}");
            kinds.insert(m.kind.name());
            let legal = legal_moves(grid, m.cell, p.rule, &visited);
            match m.kind {
                MoveKind::Step => {
                    check_choice(m, p, seen, &legal, &what);
                    let next = m.next.unwrap();
                    stack.push(next);
                    pushed_by.push(Some(k));
                    visited.insert(next);
                }
                MoveKind::Backtrack => {
                    assert!(legal.is_empty(), "{what}: a back step at a dead end");
                    assert_eq!(p.dead_end, DeadEnd::Backtrack, "{what}");
                    assert!(m.candidates.is_empty() && m.draw.is_none(), "{what}");
                    assert_eq!(m.next, Some(stack[stack.len() - 2]), "{what}");
                    stack.pop();
                    pushed_by.pop();
                }
                MoveKind::DeadEnd(cause) => {
                    assert!(legal.is_empty(), "{what}: a dead end");
                    let expected = match (p.dead_end, stack.len()) {
                        (DeadEnd::Die, _) => DeadEndCause::Policy,
                        (DeadEnd::Backtrack, 1) => DeadEndCause::AtStart,
                        (DeadEnd::Backtrack, _) => DeadEndCause::BacktrackLimit,
                    };
                    assert_eq!(cause, expected, "{what}");
                    if cause == DeadEndCause::BacktrackLimit {
                        assert_eq!(Some(m.back_steps), p.max_backtracks, "{what}");
                    }
                }
                MoveKind::OutOfMoves => {
                    assert_eq!(m.index, colony.seen_move_budget(), "{what}");
                    assert_ne!(m.cell, colony.goal(), "{what}");
                }
                MoveKind::Arrived => assert_eq!(m.cell, colony.goal(), "{what}"),
            }
            if m.kind.is_last() {
                assert!(m.next.is_none() && m.candidates.is_empty(), "{what}");
            }
        }
        let arrived = moves.last().unwrap().kind == MoveKind::Arrived;
        assert_eq!(arrived, colony.ant_arrived()[a] == 1, "{what}");
        // The moves build the walk; an arrived ant's recorded path is the walk with its
        // loops erased when loop erasure is on.
        let walked = stack;
        let kept = if arrived && p.loop_erasure {
            erased(grid, p.rule, &walked)
        } else {
            walked.clone()
        };
        assert_eq!(kept, recorded, "{what}: the moves build the recorded path");
        // Every choice that stayed on the path picked the recorded path's next cell.
        for (depth, by) in pushed_by.iter().enumerate() {
            if let Some(k) = *by {
                survivors.push(k);
                assert_eq!(moves[k].next, Some(walked[depth]), "{what}, move {k}");
                assert_eq!(moves[k].path.len(), depth, "{what}, move {k}");
            }
        }
        // A click on a path cell opens the move made there last: on along the path.
        for (i, &c) in walked.iter().enumerate() {
            let m = explain_at(colony, a as u32, c).unwrap().unwrap();
            if i + 1 < walked.len() {
                assert_eq!(m.next, Some(walked[i + 1]), "{what}, cell {c}");
                assert_eq!(m.kind, MoveKind::Step, "{what}, cell {c}");
            } else {
                assert!(m.kind.is_last(), "{what}, cell {c}");
            }
            assert_eq!(m, moves[m.index as usize], "{what}, cell {c}");
        }
        // One move by its number is the same move.
        let k = moves.len() / 2;
        assert_eq!(explain_move(colony, a as u32, k as u32).unwrap(), moves[k]);
        assert!(survivors.len() + 1 == walked.len(), "{what}");
    }
    kinds
}

/// Loop erasure written plainly: each cell of the walk joins the earliest kept cell one
/// legal move away, dropping the cells between.
fn erased(grid: &Grid, rule: Rule, walked: &[u32]) -> Vec<u32> {
    let mut out: Vec<u32> = Vec::new();
    for &c in walked {
        let near: Vec<u32> = legal_moves(grid, c, rule, &HashSet::new())
            .iter()
            .map(|&(j, _)| j)
            .collect();
        if let Some(k) = out.iter().position(|o| near.contains(o)) {
            out.truncate(k + 1);
        }
        out.push(c);
    }
    out
}

/// The cells the ant may step to from `cell` under `rule`, found from the grid alone.
fn legal_moves(grid: &Grid, cell: u32, rule: Rule, visited: &HashSet<u32>) -> Vec<(u32, u8)> {
    let (x, y) = grid.coords(cell);
    (0..8u8)
        .filter(|&d| grid.can_step(x as i32, y as i32, d, rule))
        .map(|d| {
            let j = grid.index(
                (x as i32 + DX[d as usize]) as u32,
                (y as i32 + DY[d as usize]) as u32,
            );
            (j, d)
        })
        .filter(|(j, _)| !visited.contains(j))
        .collect()
}

/// One roulette choice: the candidates are the legal moves, their factors multiply to
/// their weights, the chances sum to 1, and the draw lands in the picked one's slice.
fn check_choice(m: &Move, p: &Params, seen: &[f64], legal: &[(u32, u8)], what: &str) {
    let got: Vec<(u32, u8)> = m.candidates.iter().map(|c| (c.cell, c.heading)).collect();
    assert_eq!(
        got, legal,
        "{what}: the candidates are the legal moves, in order"
    );
    let draw = m.draw.expect("a step has a draw");
    assert!((0.0..1.0).contains(&draw.r), "{what}");
    let total: f64 = m.candidates.iter().map(|c| c.weight).sum();
    assert_eq!(total, draw.total, "{what}");
    let sum: f64 = m.candidates.iter().map(|c| c.p).sum();
    assert!(
        (sum - 1.0).abs() < SUM_TOLERANCE,
        "{what}: sum of p is {sum}"
    );
    let picked: Vec<usize> = (0..m.candidates.len())
        .filter(|&c| m.candidates[c].picked)
        .collect();
    assert_eq!(picked, [draw.pick], "{what}: one candidate is picked");
    assert_eq!(m.next, Some(m.candidates[draw.pick].cell), "{what}");
    let below: f64 = m.candidates[..draw.pick].iter().map(|c| c.p).sum();
    let upto = below + m.candidates[draw.pick].p;
    assert!(
        draw.uniform || (below - SUM_TOLERANCE <= draw.r && draw.r < upto + SUM_TOLERANCE),
        "{what}: r {} outside the picked slice [{below}, {upto})",
        draw.r
    );
    if !draw.uniform {
        assert_eq!(draw.target, draw.r * draw.total, "{what}");
    }
    for c in &m.candidates {
        assert_eq!(c.weight, c.tau_alpha * c.eta_beta, "{what}");
        assert_eq!(c.tau, seen[c.cell as usize], "{what}");
        assert_eq!(c.tau_alpha, pow(c.tau, p.alpha), "{what}");
        assert_eq!(c.turn.is_some(), p.turn_heuristic, "{what}");
        assert_eq!(
            c.regret.is_some(),
            p.field_heuristic || p.detour_heuristic,
            "{what}"
        );
        assert!(c.eta_beta > 0.0 && c.eta_beta.is_finite(), "{what}");
    }
}

#[test]
fn every_explained_move_is_the_move_the_colony_made() {
    let mut kinds = HashSet::new();
    for (name, grid, start, goal) in maps() {
        for rule in [Rule::Strict, Rule::Cut] {
            for (colony, base) in [("aco", Params::classic()), ("jpiaco", Params::default())] {
                for dead_end in [DeadEnd::Backtrack, DeadEnd::Die] {
                    for alpha in [1.0, ODD_ALPHA] {
                        let p = Params {
                            rule,
                            dead_end,
                            alpha,
                            ants: 20,
                            ..base.clone()
                        };
                        let what =
                            format!("{name} {} {colony} {dead_end:?} alpha {alpha}", rule.name());
                        let mut c = Colony::new(grid.clone(), start, goal, p).unwrap();
                        c.step_many(WARM_ITERATIONS);
                        let seen = c.pheromone_f64().to_vec();
                        c.step();
                        kinds.extend(check_iteration(&c, &seen, &what));
                    }
                }
            }
        }
    }
    for k in ["step", "backtrack", "deadEnd", "outOfMoves", "arrived"] {
        assert!(kinds.contains(k), "no move of kind {k} was checked");
    }
}

#[test]
fn tight_limits_and_an_edit_are_explained_too() {
    let (name, grid, start, goal) = maps().swap_remove(1);
    // A small move budget and few back steps: ants run out of both.
    let p = Params {
        max_steps: Some(60),
        max_backtracks: Some(2),
        ants: 30,
        ..Params::classic()
    };
    let mut c = Colony::new(grid.clone(), start, goal, p).unwrap();
    let seen = c.pheromone_f64().to_vec();
    c.step();
    let kinds = check_iteration(&c, &seen, name);
    assert!(
        kinds.contains("outOfMoves") && kinds.contains("deadEnd"),
        "{kinds:?}"
    );
    // After an edit the ants are gone until the next iteration, which walks the new map.
    // (Freeing a wall keeps the goal reachable.)
    let mut edited = grid.clone();
    let wall = (0..grid.len() as u32)
        .find(|&i| !grid.free_index(i))
        .unwrap();
    let (wx, wy) = grid.coords(wall);
    edited.set_blocked(wx, wy, false);
    c.edit(edited, start, goal).unwrap();
    assert_eq!(explain_move(&c, 0, 0).unwrap_err().field(), Some("ant"));
    let seen = c.pheromone_f64().to_vec();
    c.step();
    check_iteration(&c, &seen, "after an edit");
    assert_eq!(formula(&c).move_budget, 60);
}

/// The heuristic's terms written from docs/algorithm.md, for one map and goal, without the
/// colony's or explain's code: the straight-line and octile distances to G, and `D`, the
/// exact distance to G round the walls (a Dijkstra of its own over the legal moves).
struct Definitions {
    goal: u32,
    euclid: Vec<f64>,
    octile: Vec<f64>,
    exact: Vec<f64>,
}

impl Definitions {
    fn new(grid: &Grid, goal: u32, rule: Rule) -> Definitions {
        let n = grid.len();
        let (gx, gy) = grid.coords(goal);
        let (mut euclid, mut octile) = (vec![0.0; n], vec![0.0; n]);
        for i in 0..n as u32 {
            let (x, y) = grid.coords(i);
            let dx = (x as f64 - gx as f64).abs();
            let dy = (y as f64 - gy as f64).abs();
            euclid[i as usize] = (dx * dx + dy * dy).sqrt();
            octile[i as usize] = dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy);
        }
        // Every legal move i -> k costs its length times the cost of k; Dijkstra from G
        // over the moves reversed.
        let mut into: Vec<Vec<(u32, f64)>> = vec![Vec::new(); n];
        for i in 0..n as u32 {
            if grid.free_index(i) {
                for (k, d) in legal_moves(grid, i, rule, &HashSet::new()) {
                    into[k as usize].push((i, length_of(d) * grid.cost(k) as f64));
                }
            }
        }
        let mut exact = vec![f64::INFINITY; n];
        let mut done = vec![false; n];
        exact[goal as usize] = 0.0;
        while let Some(k) = (0..n)
            .filter(|&k| !done[k] && exact[k].is_finite())
            .min_by(|&a, &b| exact[a].total_cmp(&exact[b]))
        {
            done[k] = true;
            for &(i, c) in &into[k] {
                if exact[k] + c < exact[i as usize] {
                    exact[i as usize] = exact[k] + c;
                }
            }
        }
        Definitions {
            goal,
            euclid,
            octile,
            exact,
        }
    }
}

/// The length of a step in heading `d`: 1 straight, sqrt 2 diagonal.
fn length_of(d: u8) -> f64 {
    if DX[d as usize] != 0 && DY[d as usize] != 0 {
        std::f64::consts::SQRT_2
    } else {
        1.0
    }
}

/// The heading change from `a` to `b` in units of 45 degrees (0..=4).
fn heading_change(a: u8, b: u8) -> u32 {
    let d = (b as i32 - a as i32).rem_euclid(8) as u32;
    d.min(8 - d)
}

/// Whether `got` is `want` within a relative `1e-9` (or `1e-12` near 0).
fn close(got: f64, want: f64) -> bool {
    (got - want).abs() <= 1e-9 * want.abs().max(1e-3)
}

/// Checks every term of every candidate of move `m` against its definition
/// (docs/algorithm.md) and returns how many candidates it checked.
fn check_terms(
    m: &Move,
    p: &Params,
    grid: &Grid,
    defs: &Definitions,
    tn: &[u32],
    what: &str,
) -> usize {
    let i = m.cell;
    let steps: Vec<(u32, u32)> = m
        .candidates
        .iter()
        .map(|c| {
            let turned = m.heading.is_some_and(|l| l != c.heading) as u32;
            let field = if p.field_heuristic && p.turn_heuristic {
                tn[c.cell as usize * 8 + c.heading as usize]
            } else {
                0
            };
            (turned, turned.saturating_add(field))
        })
        .collect();
    let fewest = steps.iter().map(|s| s.1).min().unwrap_or(0);
    for (c, &(_, turns)) in m.candidates.iter().zip(&steps) {
        let what = format!("{what}, candidate ({}, {})", c.x, c.y);
        let j = c.cell as usize;
        let theta = m.heading.map(|l| heading_change(l, c.heading));
        assert_eq!(c.heading_change, theta, "{what}: the heading change");
        let step = length_of(c.heading) * grid.cost(c.cell) as f64;
        assert!(close(c.step_cost, step), "{what}: step cost");
        assert!(close(c.tau_alpha, c.tau.powf(p.alpha)), "{what}: tau^alpha");
        let (eta, turn, regret) = if p.field_heuristic {
            let regret = step + defs.exact[j] - defs.exact[i as usize];
            let extra = turns - fewest;
            let turn = p.turn_heuristic.then_some(extra);
            let cost = 1.0 + regret + turn.map_or(0.0, |t| p.turn_weight * t as f64);
            (1.0 / cost, turn, Some(regret))
        } else if p.detour_heuristic {
            let detour = step + defs.octile[j] - defs.octile[i as usize];
            let extra = turns - fewest;
            let turn = p.turn_heuristic.then_some(extra);
            let cost =
                1.0 + p.detour_weight * detour + turn.map_or(0.0, |t| p.turn_weight * t as f64);
            (1.0 / cost, turn, Some(detour))
        } else {
            let turn = p.turn_heuristic.then(|| theta.unwrap_or(0));
            let eta = if c.cell == defs.goal {
                p.eta_goal
            } else {
                1.0 / (defs.euclid[j] + turn.map_or(0.0, |t| p.turn_weight * t as f64))
            };
            (eta, turn, None)
        };
        assert_eq!(c.turn, turn, "{what}: the turn term");
        match (c.regret, regret) {
            (Some(got), Some(want)) => assert!(
                (got - want.max(0.0)).abs() < 1e-9,
                "{what}: regret or detour {got}, by its definition {want}"
            ),
            (got, want) => assert_eq!(got.is_some(), want.is_some(), "{what}"),
        }
        assert!(
            close(c.eta_beta, eta.powf(p.beta)),
            "{what}: eta^beta {} against its definition {} (eta {eta})",
            c.eta_beta,
            eta.powf(p.beta)
        );
        assert_eq!(c.weight, c.tau_alpha * c.eta_beta, "{what}: the weight");
    }
    // The notes say what the numbers hide: a tiny factor, every step turning.
    let tiny = m
        .candidates
        .iter()
        .all(|c| c.eta_beta < explain::TINY_FACTOR);
    assert_eq!(
        m.notes.iter().any(|n| n.contains("η^β here is tiny")),
        p.beta > 1.0 && !m.candidates.is_empty() && tiny,
        "{what}: {:?}",
        m.notes
    );
    let all_turn = !m.candidates.is_empty() && steps.iter().all(|s| s.0 == 1);
    assert_eq!(
        m.notes
            .iter()
            .any(|n| n.contains("Every allowed step turns")),
        all_turn && p.turn_heuristic && p.detour_heuristic && !p.field_heuristic,
        "{what}: {:?}",
        m.notes
    );
    m.candidates.len()
}

/// Every term of every candidate of every move, recomputed from its definition: several
/// maps (one with terrain), every rule, each of the six heuristics (the switch sets of the
/// classic colony, the paper's form, JPIACO, the oracle, and the forms between), and two
/// seeds. The turn term after a step every candidate turns from is among them (the detour
/// form's `extra` is 0 for each there, by its definition).
#[test]
fn every_term_matches_its_definition() {
    let mut maps = maps();
    let mut mud = generate::mud(30, 30, 4).unwrap();
    let ((sx, sy), (gx, gy), _) = generate::connect_corners(&mut mud);
    let (s, g) = (mud.index(sx, sy), mud.index(gx, gy));
    maps.push(("mud30", mud, s, g));
    let forms = [
        ("classic", Params::classic()),
        ("paper", jpiaco::colony::paper_form(&Params::default())),
        ("jpiaco", Params::default()),
        (
            "detour",
            Params {
                turn_heuristic: false,
                ..Params::default()
            },
        ),
        (
            "distanceTurns",
            Params {
                detour_heuristic: false,
                ..Params::default()
            },
        ),
        (
            "oracle",
            Params {
                field_heuristic: true,
                ..Params::default()
            },
        ),
        (
            "field",
            Params {
                field_heuristic: true,
                turn_heuristic: false,
                ..Params::default()
            },
        ),
    ];
    let mut checked = std::collections::HashMap::new();
    let mut every_step_turned = 0;
    for (name, grid, start, goal) in &maps {
        for rule in [Rule::Strict, Rule::Cut, Rule::Four, Rule::One] {
            let defs = Definitions::new(grid, *goal, rule);
            let dist = jpiaco::grid::field::distance_field_to(grid, *goal, rule);
            let tn = jpiaco::grid::field::turns_to_goal(grid, &dist, *goal, rule);
            for (form, base) in &forms {
                for seed in [1, 7] {
                    let p = Params {
                        rule,
                        seed,
                        ants: 10,
                        ..base.clone()
                    };
                    let mut c = Colony::new(grid.clone(), *start, *goal, p.clone()).unwrap();
                    c.step_many(WARM_ITERATIONS);
                    let heuristic = formula(&c).heuristic.name();
                    for a in 0..c.ant_arrived().len() as u32 {
                        for m in explain_ant(&c, a).unwrap() {
                            let what = format!(
                                "{name} {} {form} seed {seed}, ant {a}, move {}",
                                rule.name(),
                                m.index
                            );
                            let n = check_terms(&m, &p, grid, &defs, &tn, &what);
                            *checked.entry(heuristic).or_insert(0usize) += n;
                            if heuristic == "detourTurns"
                                && m.candidates.len() > 1
                                && m.candidates.iter().all(|c| c.heading_change > Some(0))
                            {
                                every_step_turned += 1;
                                assert!(m.candidates.iter().all(|c| c.turn == Some(0)));
                            }
                        }
                    }
                }
            }
        }
    }
    for h in [
        "distance",
        "distanceTurns",
        "detour",
        "detourTurns",
        "field",
        "fieldTurns",
    ] {
        assert!(
            checked.get(h).copied().unwrap_or(0) > 1000,
            "few candidates of {h}: {checked:?}"
        );
    }
    assert!(every_step_turned > 0, "no move where every step turns");
}

/// The reported move: the page's ant 1, move 6 (0-based ant 0, move 5) after three iterations on
/// classic20 with the defaults, after a diagonal step whose way on is a wall: every allowed
/// step turns, so each candidate's turn term is 0 (its definition), while its heading
/// change is shown; and the paper's form says why its `eta^beta` are about `1e-10`.
#[test]
fn the_turn_term_after_a_blocked_diagonal_and_the_tiny_scale_are_said() {
    let (_, grid, start, goal) = maps().swap_remove(0);
    let mut c = Colony::new(grid.clone(), start, goal, Params::default()).unwrap();
    c.step_many(WARM_ITERATIONS);
    let m = explain_move(&c, 0, 5).unwrap();
    assert_eq!(
        (m.x, m.y, m.heading),
        (5, 2, Some(1)),
        "a south-east step in"
    );
    assert!(m.candidates.iter().all(|k| k.turn == Some(0)), "{m:?}");
    let changes: Vec<u32> = m
        .candidates
        .iter()
        .filter_map(|k| k.heading_change)
        .collect();
    assert_eq!(changes, [1, 2, 3, 3], "45, 90, 135 and 135 degrees");
    assert!(
        m.notes
            .iter()
            .any(|n| n.contains("Every allowed step turns")),
        "{:?}",
        m.notes
    );
    let mut c = Colony::new(
        grid,
        start,
        goal,
        jpiaco::colony::paper_form(&Params::default()),
    )
    .unwrap();
    c.step_many(WARM_ITERATIONS);
    let m = explain_move(&c, 0, 0).unwrap();
    assert!(m.candidates.iter().all(|k| k.eta_beta < 1e-9), "{m:?}");
    let note = m
        .notes
        .iter()
        .find(|n| n.contains("η^β"))
        .expect("a note on eta^beta");
    assert!(note.contains("β = 7"), "{note}");
}
