//! Native benchmark of the core: `cargo bench --bench core [-- --out FILE.json] [-- --quick]
//! [-- --exact-only] [-- --rule cut]` (the exact searches under `strict` unless told).
//!
//! Medians of repeated runs: every exact search (JPS, JPS2, JPS+ with its table build, A*)
//! per query on the MovingAI arena scenarios and on the 512x512 maps of `bench-out/maps`
//! (made by scripts/bench.sh, if present), with expansions per query; the JPS+ table's
//! build against its local update after one edit; a robot's closed cells (`RobotMap`),
//! built against updated after one painted cell; and one colony
//! iteration (50 ants) on classic20, random maps of 100, 256 and 512 cells a side and the
//! quality suite's `noise20_256`, and
//! with 10..200 ants on 100x100. The colony runs are the same runs the Node half times in
//! wasm (same maps, seeds and iterations), so their ratio compares equal work.

use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

use jpiaco::experiment::reference_rows;
use jpiaco::experiment::suite;
use jpiaco::formats::map::{parse_map, parse_scen};
use jpiaco::grid::generate::random_obstacles;
use jpiaco::search::jps_plus::JumpTable;
use jpiaco::search::Exact;
use jpiaco::{Colony, Grid, Params, Rule, Searcher};

/// Colony protocol shared with benches/node/node-bench.mjs: iterations run untimed first, then
/// the timed ones; the random maps' wall density.
const WARM_ITERATIONS: u32 = 5;
const TIMED_ITERATIONS: u32 = 30;
const RANDOM_DENSITY: f64 = 0.2;
pub const COLONY_SIDES: [u32; 3] = [100, 256, 512];
pub const ANT_COUNTS: [u32; 5] = [10, 25, 50, 100, 200];
/// The suite map timed as well: `noise20_256`.
const SUITE_NOISE: u32 = 20;
const SUITE_SIDE: u32 = 256;

/// Median seconds of `reps` runs of `f`.
fn median(reps: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..reps)
        .map(|_| {
            let t0 = Instant::now();
            f();
            t0.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[reps / 2]
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The first seed from 1 whose random map joins the corners (the Node half picks the same).
fn random_map(side: u32) -> (Grid, u64) {
    for seed in 1.. {
        let g = random_obstacles(side, side, RANDOM_DENSITY, seed).unwrap();
        let (s, t) = (0, g.len() as u32 - 1);
        if g.free_index(s) && g.free_index(t) && Searcher::new().jps(&g, s, t, Rule::Strict).found {
            return (g, seed);
        }
    }
    unreachable!()
}

/// Milliseconds per iteration over the timed iterations, median of `reps` fresh runs.
fn colony_ms(grid: &Grid, params: &Params, reps: usize) -> f64 {
    colony_ms_between(grid, 0, grid.len() as u32 - 1, params, reps)
}

/// `colony_ms` from cell `s` to cell `g`.
fn colony_ms_between(grid: &Grid, s: u32, g: u32, params: &Params, reps: usize) -> f64 {
    // Only the timed iterations count; each repetition is a fresh run.
    let mut t: Vec<f64> = (0..reps)
        .map(|_| {
            let mut c = Colony::new(grid.clone(), s, g, params.clone()).unwrap();
            c.step_many(WARM_ITERATIONS);
            let t0 = Instant::now();
            black_box(c.step_many(TIMED_ITERATIONS));
            t0.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[reps / 2] * 1e3 / TIMED_ITERATIONS as f64
}

/// Edits timed for the JPS+ local update: random cells toggled one at a time.
const UPDATE_EDITS: usize = 2000;

/// The JPS+ table on random512 (or a fresh 512x512 random map): build from scratch
/// against one local update after a cell edit, both rules; as a JSON object.
fn jps_plus_update(maps_dir: &Path, quick: bool) -> String {
    let m = maps_dir.join("random512.map");
    let mut grid = if m.exists() {
        parse_map(&read(&m)).unwrap()
    } else {
        random_obstacles(512, 512, 0.25, 1).unwrap()
    };
    let mut out = Vec::new();
    let reps = if quick { 3 } else { 7 };
    for rule in [Rule::Strict, Rule::Cut] {
        let build_ms = median(reps, || {
            black_box(JumpTable::build(&grid, rule));
        }) * 1e3;
        let mut table = JumpTable::build(&grid, rule);
        let mut rng = jpiaco::rng::Rng::new(7);
        let t0 = Instant::now();
        for _ in 0..UPDATE_EDITS {
            let (x, y) = (rng.below(grid.width()), rng.below(grid.height()));
            let blocked = grid.free(x as i32, y as i32);
            grid.set_blocked(x, y, blocked);
            table.update_cell(&grid, x, y);
        }
        let update_us = t0.elapsed().as_secs_f64() * 1e6 / UPDATE_EDITS as f64;
        assert_eq!(
            table,
            JumpTable::build(&grid, rule),
            "local updates drifted"
        );
        println!(
            "JPS+ table {}x{} {rule}: build {build_ms:.2} ms, local update after one edit {update_us:.1} us (incl. Grid::set_blocked)",
            grid.width(),
            grid.height()
        );
        out.push(format!(
            "{{\"rule\": \"{rule}\", \"build_ms\": {build_ms}, \"update_us\": {update_us}}}"
        ));
    }
    format!("[{}]", out.join(", "))
}

/// A robot's view of a map (`RobotMap`): its full pass (the closed cells and the open map,
/// as after a new map or radius) against its update after one painted cell, on random maps
/// of 256 to 1024 a side; the updates are checked against a full pass at the end.
fn robot_map_costs(quick: bool) -> String {
    use jpiaco::grid::clearance::{Inflation, RobotMap};
    let mut out = Vec::new();
    let reps = if quick { 3 } else { 7 };
    for side in [256, 512, 1024] {
        let mut grid = random_obstacles(side, side, RANDOM_DENSITY, 1).unwrap();
        for radius in [2.0, 8.0] {
            let full_ms = median(reps, || {
                black_box(RobotMap::new(&grid, radius, Inflation::NONE).unwrap());
            }) * 1e3;
            let mut robot = RobotMap::new(&grid, radius, Inflation::NONE).unwrap();
            let mut rng = jpiaco::rng::Rng::new(7);
            let t0 = Instant::now();
            for _ in 0..UPDATE_EDITS {
                let (x, y) = (rng.below(side), rng.below(side));
                let blocked = grid.free(x as i32, y as i32);
                grid.set_blocked(x, y, blocked);
                robot.update(&grid, x, y);
            }
            let update_us = t0.elapsed().as_secs_f64() * 1e6 / UPDATE_EDITS as f64;
            let fresh = RobotMap::new(&grid, radius, Inflation::NONE).unwrap();
            assert_eq!(
                robot.clearance(),
                fresh.clearance(),
                "updates drifted from a full pass"
            );
            println!(
                "robot map {side}x{side}, radius {radius} cells: full pass {full_ms:.2} ms, update after one painted cell {update_us:.1} us (incl. Grid::set_blocked)"
            );
            out.push(format!(
                "{{\"side\": {side}, \"radius\": {radius}, \"full_ms\": {full_ms}, \"update_us\": {update_us}}}"
            ));
        }
    }
    format!("[{}]", out.join(", "))
}

struct Queries {
    name: String,
    grid: Grid,
    rows: Vec<(u32, u32, f64)>,
}

fn load_queries(name: &str, map: &Path, scen: &Path) -> Queries {
    let grid = parse_map(&read(map)).unwrap();
    let rows = parse_scen(&read(scen))
        .unwrap()
        .iter()
        .map(|r| (grid.index(r.sx, r.sy), grid.index(r.gx, r.gy), r.optimal))
        .collect();
    Queries {
        name: name.to_string(),
        grid,
        rows,
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let out = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1).cloned());
    let quick = args.iter().any(|a| a == "--quick");
    // `--exact-only`: the search tables alone, without the colony runs.
    let exact_only = args.iter().any(|a| a == "--exact-only");
    // `--rule cut`: the exact searches under corner cutting (default `strict`, the rule of
    // the MovingAI rows' lengths); each row's length to check against is then A*'s.
    let rule = args
        .iter()
        .position(|a| a == "--rule")
        .map(|i| Rule::parse(args.get(i + 1).map_or("", |s| s.as_str())).unwrap())
        .unwrap_or(Rule::Strict);
    let shared = root().join("maps");
    let maps_dir = root().join("bench-out/maps");
    let mut sets = vec![load_queries(
        "arena",
        &shared.join("arena.map"),
        &shared.join("arena.map.scen"),
    )];
    for name in ["losttemple", "random512", "rooms512", "maze512"] {
        let (m, s) = (
            maps_dir.join(format!("{name}.map")),
            maps_dir.join(format!("{name}.scen")),
        );
        if m.exists() && s.exists() {
            sets.push(load_queries(name, &m, &s));
        }
    }

    let mut json = String::from("{\n  \"search\": [\n");
    println!("Exact searches under `{rule}`");
    println!();
    println!("| map | queries | JPS us/query | A* us/query | A* / JPS | JPS max rel. error |");
    println!("| --- | --- | --- | --- | --- | --- |");
    let mut searcher = Searcher::new();
    let mut variant_rows = Vec::new();
    for (k, q) in sets.iter().enumerate() {
        let reps = if quick {
            3
        } else if q.grid.len() > 10_000 {
            5
        } else {
            31
        };
        let n = q.rows.len() as f64;
        let rows = reference_rows(&mut searcher, &q.grid, &q.rows, rule);
        // Every exact search: its table (JPS+), median time per query, expansions and
        // largest error, on the same rows.
        let mut us = Vec::new();
        let mut err_jps: f64 = 0.0;
        for algo in Exact::ALL {
            let prep = if algo.needs_table() {
                median(reps, || {
                    black_box(JumpTable::build(&q.grid, rule));
                }) * 1e3
            } else {
                0.0
            };
            let table = (algo.needs_table()).then(|| JumpTable::build(&q.grid, rule));
            let mut err: f64 = 0.0;
            let mut expanded = 0u64;
            for &(s, g, opt) in &rows {
                let r = algo.run(&mut searcher, &q.grid, table.as_ref(), s, g, rule);
                err = err.max((r.length - opt).abs() / opt.max(1.0));
                expanded += r.expanded as u64;
            }
            // Every search is exact: a bench that times a wrong answer fails (the arena
            // file rounds its lengths to 5 decimals, a relative error of 3.9e-6).
            assert!(
                err <= 1e-5,
                "{} {}: relative error {err}",
                q.name,
                algo.name()
            );
            if algo == Exact::Jps {
                err_jps = err;
            }
            let t = median(reps, || {
                for &(s, g, _) in &rows {
                    black_box(algo.run(&mut searcher, &q.grid, table.as_ref(), s, g, rule));
                }
            }) * 1e6
                / n;
            us.push((algo, t));
            let prep = if algo.needs_table() { prep } else { 0.0 };
            variant_rows.push((q.name.clone(), algo, t, expanded as f64 / n, prep, err));
        }
        let of = |a: Exact| us.iter().find(|(b, _)| *b == a).map(|&(_, t)| t).unwrap();
        let (jps, astar) = (of(Exact::Jps), of(Exact::Astar));
        println!(
            "| {} | {} | {jps:.2} | {astar:.2} | {:.1}x | {err_jps:.1e} |",
            q.name,
            q.rows.len(),
            astar / jps
        );
        json += &format!(
            "    {{\"map\": \"{}\", \"rule\": \"{rule}\", \"queries\": {}, \"jps_us\": {jps}, \"astar_us\": {astar}, \"jps_max_rel_error\": {err_jps}}}{}\n",
            q.name,
            q.rows.len(),
            if k + 1 < sets.len() { "," } else { "" }
        );
    }
    println!();
    println!("| map | algo | us/query | mean expanded | preprocessing ms | max rel. error |");
    println!("| --- | --- | --- | --- | --- | --- |");
    let mut lines = Vec::new();
    for (map, algo, t, exp, prep, err) in &variant_rows {
        println!(
            "| {map} | {} | {t:.2} | {exp:.1} | {prep:.2} | {err:.1e} |",
            algo.name()
        );
        lines.push(format!(
            "    {{\"map\": \"{map}\", \"rule\": \"{rule}\", \"algo\": \"{}\", \"us_per_query\": {t}, \"mean_expanded\": {exp}, \"preprocess_ms\": {prep}, \"max_rel_error\": {err}}}",
            algo.name()
        ));
    }
    println!();
    json += "  ],\n  \"exact\": [\n";
    json += &lines.join(",\n");
    json += "\n  ],\n  \"jps_plus_update\": ";
    json += &jps_plus_update(&maps_dir, quick);
    json += ",\n  \"robot_map\": ";
    json += &robot_map_costs(quick);
    json += ",\n";
    if exact_only {
        json += "  \"colony\": []\n}\n";
        if let Some(path) = out {
            std::fs::write(&path, json).unwrap();
            println!("\nwrote {path}");
        }
        return;
    }
    json += "  \"colony\": [\n";

    println!();
    println!("| colony run | ms / iteration |");
    println!("| --- | --- |");
    let reps = if quick { 1 } else { 5 };
    let c20 = parse_map(&read(&shared.join("classic20.txt"))).unwrap();
    let mut rows: Vec<(String, u32, u32, u64, f64)> = Vec::new();
    for (name, params) in [("jpiaco", Params::default()), ("aco", Params::classic())] {
        let ms = colony_ms(&c20, &params, reps * 3);
        rows.push((format!("{name} classic20"), 20, 50, 0, ms));
        for side in COLONY_SIDES {
            let (g, seed) = random_map(side);
            let ms = colony_ms(&g, &params, reps);
            rows.push((format!("{name} random{side}"), side, 50, seed, ms));
        }
        // The quality suite's own 256x256 map of the page's random preset (noise 20%),
        // between the suite's start and goal.
        let m =
            suite::generated(suite::Kind::Noise(SUITE_NOISE), SUITE_SIDE, suite::MAP_SEED).unwrap();
        let ms = colony_ms_between(&m.grid, m.start, m.goal, &params, reps);
        rows.push((
            format!("{name} {}", m.name),
            SUITE_SIDE,
            50,
            suite::MAP_SEED,
            ms,
        ));
    }
    let (g100, seed100) = random_map(100);
    for ants in ANT_COUNTS {
        let p = Params {
            ants,
            ..Params::default()
        };
        rows.push((
            format!("jpiaco random100 ants{ants}"),
            100,
            ants,
            seed100,
            colony_ms(&g100, &p, reps),
        ));
    }
    for (k, (name, side, ants, seed, ms)) in rows.iter().enumerate() {
        println!("| {name} ({ants} ants) | {ms:.3} |");
        json += &format!(
            "    {{\"run\": \"{name}\", \"side\": {side}, \"ants\": {ants}, \"map_seed\": {seed}, \"ms_per_iter\": {ms}}}{}\n",
            if k + 1 < rows.len() { "," } else { "" }
        );
    }
    json += &format!(
        "  ],\n  \"protocol\": {{\"warm_iterations\": {WARM_ITERATIONS}, \"timed_iterations\": {TIMED_ITERATIONS}, \"random_density\": {RANDOM_DENSITY}}}\n}}\n"
    );
    if let Some(path) = out {
        std::fs::write(&path, json).unwrap();
        println!("\nwrote {path}");
    }
}
