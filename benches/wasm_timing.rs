//! Every exact search timed in wasm, to set beside the native figures of
//! `cargo bench --bench core -- --exact-only`: the same code, maps and queries (losttemple,
//! random512 = `jpiaco gen random --size 512x512 --density 0.25 --seed 1` and maze512 =
//! `jpiaco gen maze --size 512x512 --seed 1`, where the searches follow corridors, each with
//! the 100 rows of `jpiaco queries MAP --n 100 --seed 1`), without the JS API in between, and the
//! JPS+ table timed apart from its queries. Run by hand (wasm32 only; it prints a table):
//! `wasm-pack test --node --release -- --bench wasm_timing` (a bench: wasm-bindgen-test
//! runs it as a test target, natively it is empty), under corner cutting with
//! `JPIACO_TIMING_RULE=cut` set for the build (each row's length to check is then A*'s;
//! the rows' own lengths are `strict` ones).
//!
//! V8 runs a wasm function first as baseline (Liftoff) code and swaps in optimized
//! (TurboFan) code only after the function has run for a while and its background compile
//! is done: for the large search functions tens of milliseconds on a loaded 2-core VM.
//! So every algorithm runs untimed for [`WARM_MS`] first; with one untimed pass alone, the
//! short losttemple JPS and JPS2 queries (a pass is about 1 ms) were timed in Liftoff code,
//! 1.6x slower than the optimized code, which is what the native figures compare with.
#![cfg(target_arch = "wasm32")]

use jpiaco::experiment::{random_scenarios, reference_rows};
use jpiaco::formats::map::parse_map;
use jpiaco::grid::generate::{maze, random_obstacles};
use jpiaco::search::jps_plus::JumpTable;
use jpiaco::search::Exact;
use jpiaco::{Grid, Rule, Searcher};
use wasm_bindgen::JsCast;
use wasm_bindgen_test::{console_log, wasm_bindgen_test};

/// Timed passes over the rows (the median is reported), after the warm-up.
const PASSES: usize = 5;
/// Untimed passes over the rows run for at least this long (and at least one pass), so
/// the timed passes run V8's optimized code, not its baseline code (see the module doc).
const WARM_MS: f64 = 250.0;
/// Rows per map and their seed, as in scripts/bench.sh.
const QUERIES: u32 = 100;
const SEED: u64 = 1;
/// The side of random512 and maze512, and random512's density, as in scripts/bench.sh.
const SIDE: u32 = 512;
const DENSITY: f64 = 0.25;

/// `performance.now()` in milliseconds.
fn now_ms() -> f64 {
    let perf = js_sys::Reflect::get(&js_sys::global(), &"performance".into()).unwrap();
    let now: js_sys::Function = js_sys::Reflect::get(&perf, &"now".into())
        .unwrap()
        .unchecked_into();
    now.call0(&perf).unwrap().as_f64().unwrap()
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

/// The rule timed: `cut` when the build had `JPIACO_TIMING_RULE=cut`, else `strict`.
fn rule() -> Rule {
    Rule::parse(option_env!("JPIACO_TIMING_RULE").unwrap_or("strict")).unwrap()
}

fn time_map(name: &str, grid: &Grid) {
    let rule = rule();
    let rows = random_scenarios(grid, name, QUERIES, SEED, Rule::Strict).unwrap();
    let mut searcher = Searcher::new();
    let rows: Vec<(u32, u32, f64)> = rows
        .iter()
        .map(|r| (grid.index(r.sx, r.sy), grid.index(r.gx, r.gy), r.optimal))
        .collect();
    let rows = reference_rows(&mut searcher, grid, &rows, rule);
    for algo in Exact::ALL {
        let t0 = now_ms();
        let table = (algo.needs_table()).then(|| JumpTable::build(grid, rule));
        let build_ms = now_ms() - t0;
        let mut expanded = 0u64;
        for &(s, g, optimal) in &rows {
            let r = algo.run(&mut searcher, grid, table.as_ref(), s, g, rule);
            assert!(
                (r.length - optimal).abs() <= 1e-6 * optimal.max(1.0),
                "{name} {}",
                algo.name()
            );
            expanded += r.expanded as u64;
        }
        let mut pass = || {
            for &(s, g, _) in &rows {
                std::hint::black_box(algo.run(&mut searcher, grid, table.as_ref(), s, g, rule));
            }
        };
        let warm_from = now_ms();
        while now_ms() - warm_from < WARM_MS {
            pass();
        }
        let passes = (0..PASSES)
            .map(|_| {
                let t0 = now_ms();
                pass();
                (now_ms() - t0) * 1e3 / rows.len() as f64
            })
            .collect();
        console_log!(
            "| {name} | {} | {:.2} | {:.1} | {:.2} |",
            algo.name(),
            median(passes),
            expanded as f64 / rows.len() as f64,
            if table.is_some() { build_ms } else { 0.0 }
        );
    }
}

#[wasm_bindgen_test]
fn every_exact_search_in_wasm() {
    console_log!("Exact searches under `{}`", rule());
    console_log!("| map | algo | wasm us/query | mean expanded | table build ms |");
    console_log!("| --- | --- | --- | --- | --- |");
    let lost = parse_map(include_str!("../maps/losttemple.map")).unwrap();
    time_map("losttemple.map", &lost);
    let random = random_obstacles(SIDE, SIDE, DENSITY, SEED).unwrap();
    time_map("random512.map", &random);
    time_map("maze512.map", &maze(SIDE, SIDE, SEED).unwrap());
}
