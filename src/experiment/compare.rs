//! The experiments the CLI prints: exact search over a scenario file, and the paper's
//! Table 2 (classic ACO, JPIACO and each improvement alone) on one map.

use serde::Serialize;

use crate::colony::params::{Params, Value};
use crate::colony::{comparison, describe, oracle, paper_form, Colony, Variant};
use crate::error::Error;
use crate::grid::metrics::path_metrics;
use crate::grid::{Grid, Rule};
use crate::search::fewest_turns::fewest_turn_path;

/// The colonies of the quality suite, in its column order: classic ACO, JPIACO (`base`
/// as given), JPIACO with JPS seeding off (what the seed is worth), the paper's form, and
/// the oracle (JPIACO reading the exact distance-to-goal field, which hands it the answer:
/// a reference, not JPIACO).
pub fn suite_variants(base: &Params) -> [Variant; 5] {
    let [aco, jpiaco] = comparison(base);
    [
        aco,
        jpiaco,
        Variant {
            name: "jpiaco_no_seed",
            params: Params {
                jps_seed: false,
                ..base.clone()
            },
        },
        Variant {
            name: "jpiaco_paper",
            params: paper_form(base),
        },
        Variant {
            name: "oracle",
            params: oracle(base),
        },
    ]
}

/// The rows of the comparison, all from `base`'s shared settings (ants, iterations,
/// rule, dead-end policy, move budget):
/// - `aco`: the classic colony (every switch off);
/// - `jpiaco`: the default switches;
/// - the paper's four improvements and the field heuristic, each alone on the classic colony;
/// - `jpiaco_paper`: the paper's form ([`paper_form`]);
/// - `oracle`: `jpiaco` with the distance-field heuristic, which reads the exact
///   cost-to-go (a reference, not JPIACO);
/// - `jpiaco_no_*`: JPIACO with one switch off (its ablation); `jpiaco_no_field` equals
///   `jpiaco`, whose field is off by default, and stays for the scripts that read it.
pub fn table2_variants(base: &Params) -> Vec<Variant> {
    let classic = base.with_switches(false);
    let jpiaco = base.with_default_switches();
    let alone = |name, f: fn(&mut Params)| {
        let mut p = classic.clone();
        f(&mut p);
        Variant { name, params: p }
    };
    let without = |name, f: fn(&mut Params)| {
        let mut p = jpiaco.clone();
        f(&mut p);
        Variant { name, params: p }
    };
    vec![
        Variant {
            name: "aco",
            params: classic.clone(),
        },
        Variant {
            name: "jpiaco",
            params: jpiaco.clone(),
        },
        alone("jps_seed", |p| p.jps_seed = true),
        alone("turn_heuristic", |p| p.turn_heuristic = true),
        alone("reward_punish", |p| p.reward_punish = true),
        alone("max_min", |p| p.max_min = true),
        alone("field_heuristic", |p| p.field_heuristic = true),
        Variant {
            name: "jpiaco_paper",
            params: paper_form(&jpiaco),
        },
        without("jpiaco_no_field", |p| p.field_heuristic = false),
        without("jpiaco_no_fewest_seed", |p| p.seed_fewest_turns = false),
        without("jpiaco_no_tie_break", |p| p.turn_tie_break = false),
        without("jpiaco_no_elite", |p| p.elite_deposit = false),
        without("oracle", |p| p.field_heuristic = true),
        without("jpiaco_no_seed", |p| p.jps_seed = false),
        without("jpiaco_no_detour", |p| p.detour_heuristic = false),
        without("jpiaco_no_bounds_seed", |p| p.seed_at_bounds = false),
        without("jpiaco_no_loop_erasure", |p| p.loop_erasure = false),
        without("jpiaco_no_p_best", |p| p.p_best_bounds = false),
    ]
}

/// One colony of the suite's ablation: JPIACO with JPS seeding on or off and at most one
/// other switch turned off.
#[derive(Clone, Debug)]
pub struct Ablation {
    /// The switch turned off (its parameter name), `None` for the defaults.
    pub off: Option<&'static str>,
    /// Whether JPS seeding is on.
    pub seeded: bool,
    /// The colony's parameters.
    pub params: Params,
}

impl Ablation {
    /// The colony's label: `defaults`, `-detourHeuristic`, `no seed -loopErasure`, ...
    pub fn label(&self) -> String {
        let off = self.off.map_or("defaults".to_string(), |s| format!("-{s}"));
        if self.seeded {
            off
        } else {
            format!("no seed {off}")
        }
    }
}

/// The suite's ablation on `base`'s shared settings: JPIACO's default switches, then
/// each switch the defaults turn on switched off alone; then the same with JPS seeding off,
/// which shows what each change does when the colony must search on its own (seeded, the
/// seed may decide the result before a change can). Switches that act only on map edits
/// ([`EDIT_SWITCHES`](crate::colony::params::EDIT_SWITCHES)) are left out, and so are, without
/// seeding, those that act only on it ([`SEED_SWITCHES`](crate::colony::params::SEED_SWITCHES)).
pub fn ablation_variants(base: &Params) -> Vec<Ablation> {
    let jpiaco = base.with_default_switches();
    let mut on = Params::default().switches_on();
    on.retain(|s| !crate::colony::params::EDIT_SWITCHES.contains(s));
    let mut out = Vec::new();
    for seeded in [true, false] {
        let mut root = jpiaco.clone();
        root.jps_seed = seeded;
        out.push(Ablation {
            off: None,
            seeded,
            params: root.clone(),
        });
        for &name in on
            .iter()
            .filter(|&s| seeded || !crate::colony::params::SEED_SWITCHES.contains(s))
        {
            let mut p = root.clone();
            p.set_field(name, &Value::Bool(false))
                .expect("every switch is a boolean parameter");
            out.push(Ablation {
                off: Some(name),
                seeded,
                params: p,
            });
        }
    }
    out
}

/// One row of the comparison, over all seeds.
#[derive(Clone, Debug, PartialEq)]
pub struct CompareRow {
    /// The variant's name.
    pub name: &'static str,
    /// The colony by how it differs from the defaults ([`describe`]): `"JPIACO, JPS
    /// seeding off"`.
    pub label: String,
    /// Runs (seeds) in which some ant reached the goal.
    pub runs_found: u32,
    /// Runs (seeds) in all.
    pub runs: u32,
    /// Mean over found runs of the final best length.
    pub mean_best: Option<f64>,
    /// Shortest final best length of any run.
    pub best: Option<f64>,
    /// `mean_best / optimal`.
    pub ratio: Option<f64>,
    /// Mean over found runs of the final best path's turns.
    pub mean_turns: Option<f64>,
    /// Mean over found runs of the final best path's sharpest turn, in degrees.
    pub mean_max_turn_deg: Option<f64>,
    /// Mean over found runs of the final best path's summed turn angles, in degrees.
    pub mean_total_turn_deg: Option<f64>,
    /// Mean over found runs of the iteration the best path last improved in.
    pub mean_stabilized: Option<f64>,
    /// Fraction of all ants over all iterations and runs that arrived.
    pub arrival_rate: f64,
    /// Fraction of the ants of the last iteration that arrived, mean over runs.
    pub final_arrival_rate: f64,
    /// Wall time of one iteration in milliseconds, mean over runs (per core when the
    /// runs share threads).
    pub ms_per_iter: f64,
    /// Mean over runs of the best length so far after each iteration (None before any run found one).
    pub curve: Vec<Option<f64>>,
}

/// The comparison on one map.
#[derive(Clone, Debug, PartialEq)]
pub struct CompareReport {
    /// The JPS optimum the rows' lengths are measured against.
    pub optimal: f64,
    /// The fewest turns of any optimal path (exact, `fewest_turns`).
    pub optimal_turns: u32,
    /// Runs per variant (seeds `1..=seeds`).
    pub seeds: u32,
    /// Iterations per run, as the last variant sets them (the variants of
    /// [`table2_variants`] all share one count).
    pub iterations: u32,
    /// One row per variant, in the order given.
    pub rows: Vec<CompareRow>,
}

/// What one run (one variant, one seed) leaves for its row.
struct RunResult {
    best: Option<crate::grid::metrics::PathMetrics>,
    stabilized: u32,
    arrived: u64,
    final_arrival: f64,
    seconds: f64,
    curve: Vec<Option<f64>>,
}

/// Wall time of a run natively; in WebAssembly, where `std::time::Instant` panics and the
/// core has no host clock, always 0 (the page reports no timings of its Table 2).
struct Stopwatch(#[cfg(not(target_arch = "wasm32"))] std::time::Instant);

impl Stopwatch {
    fn start() -> Stopwatch {
        Stopwatch(
            #[cfg(not(target_arch = "wasm32"))]
            std::time::Instant::now(),
        )
    }

    fn seconds(&self) -> f64 {
        #[cfg(not(target_arch = "wasm32"))]
        return self.0.elapsed().as_secs_f64();
        #[cfg(target_arch = "wasm32")]
        return 0.0;
    }
}

fn run_one(grid: &Grid, start: u32, goal: u32, params: Params) -> Result<RunResult, Error> {
    let k = params.iterations;
    let ants = params.ants;
    let mut colony = Colony::new(grid.clone(), start, goal, params)?;
    let mut arrived = 0u64;
    let mut final_arrival = 0.0;
    let mut curve = Vec::with_capacity(k as usize);
    let t0 = Stopwatch::start();
    for _ in 0..k {
        let st = colony.step();
        arrived += st.arrived as u64;
        final_arrival = st.arrived as f64 / ants as f64;
        curve.push(st.best.map(|b| b.length));
    }
    Ok(RunResult {
        best: colony.best_metrics(),
        stabilized: colony.stabilized_at().unwrap_or(0),
        arrived,
        final_arrival,
        seconds: t0.seconds(),
        curve,
    })
}

/// Runs `jobs` on a rayon pool of `threads` threads, results in job order (so the output
/// does not depend on the thread count: every run is deterministic for its seed).
#[cfg(not(target_arch = "wasm32"))]
pub fn run_parallel<T: Send, R: Send>(
    jobs: Vec<T>,
    threads: usize,
    f: impl Fn(T) -> R + Sync + Send,
) -> Vec<R> {
    use rayon::prelude::*;
    match rayon::ThreadPoolBuilder::new()
        .num_threads(threads.max(1))
        .build()
    {
        // One job per task, so the last runs spread over the threads too.
        Ok(pool) => pool.install(|| jobs.into_par_iter().with_max_len(1).map(f).collect()),
        // No threads to be had: the same runs, one after another.
        Err(_) => jobs.into_iter().map(f).collect(),
    }
}

/// In WebAssembly (no threads) the runs go one after another.
#[cfg(target_arch = "wasm32")]
pub fn run_parallel<T: Send, R: Send>(
    jobs: Vec<T>,
    _threads: usize,
    f: impl Fn(T) -> R + Sync + Send,
) -> Vec<R> {
    jobs.into_iter().map(f).collect()
}

/// Threads for experiments: `JPIACO_THREADS` if set (the older name), else rayon's count,
/// which is `RAYON_NUM_THREADS` if set, else the machine's cores.
pub fn default_threads() -> usize {
    let set = std::env::var("JPIACO_THREADS")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|&n: &usize| n > 0);
    #[cfg(not(target_arch = "wasm32"))]
    let cores = rayon::current_num_threads();
    #[cfg(target_arch = "wasm32")]
    let cores = 1;
    set.unwrap_or(cores)
}

/// Runs every variant for seeds `1..=seeds`, `iterations` each, runs spread over
/// `default_threads()` threads (timings per iteration are then per core).
pub fn compare(
    grid: &Grid,
    start: u32,
    goal: u32,
    variants: &[Variant],
    seeds: u32,
) -> Result<CompareReport, Error> {
    compare_with_threads(grid, start, goal, variants, seeds, default_threads())
}

/// [`compare`] on exactly `threads` threads, so tests and benchmarks can pin the count.
pub fn compare_with_threads(
    grid: &Grid,
    start: u32,
    goal: u32,
    variants: &[Variant],
    seeds: u32,
    threads: usize,
) -> Result<CompareReport, Error> {
    let Some(first) = variants.first() else {
        return Err(Error::Param(crate::colony::params::ParamError::new(
            "variants",
            "no variant to run".into(),
        )));
    };
    // Validates everything (and finds the optimum) once, before any run.
    let probe = Colony::new(grid.clone(), start, goal, first.params.clone())?;
    let optimal = probe.jps().length;
    // Under a turn limit the optimum's own path has the fewest turns among the shortest.
    let optimal_turns = if first.params.max_turn.is_none() {
        fewest_turn_path(grid, start, goal, first.params.rule)
            .map_or(probe.jps().metrics.turns, |p| path_metrics(grid, &p).turns)
    } else {
        probe.jps().metrics.turns
    };
    drop(probe);
    let jobs: Vec<(usize, Params)> = variants
        .iter()
        .enumerate()
        .flat_map(|(v, var)| {
            (1..=seeds).map(move |s| {
                (
                    v,
                    Params {
                        seed: s as u64,
                        ..var.params.clone()
                    },
                )
            })
        })
        .collect();
    let results = run_parallel(jobs, threads, |(v, p)| (v, run_one(grid, start, goal, p)));
    let mut rows = Vec::new();
    let mut iterations = 0;
    for (vi, v) in variants.iter().enumerate() {
        let k = v.params.iterations;
        iterations = k;
        let mut bests = Vec::new();
        let mut turns = Vec::new();
        let mut max_turn = Vec::new();
        let mut total_turn = Vec::new();
        let mut stabilized = Vec::new();
        let mut curve_sum = vec![0.0; k as usize];
        let mut curve_n = vec![0u32; k as usize];
        let mut arrived = 0u64;
        let mut final_arrival = 0.0;
        let mut seconds = 0.0;
        for (_, r) in results.iter().filter(|(i, _)| *i == vi) {
            let r = r.as_ref().map_err(|e| e.clone())?;
            arrived += r.arrived;
            final_arrival += r.final_arrival;
            seconds += r.seconds;
            for (it, b) in r.curve.iter().enumerate() {
                if let Some(b) = b {
                    curve_sum[it] += b;
                    curve_n[it] += 1;
                }
            }
            if let Some(m) = r.best {
                bests.push(m.length);
                turns.push(m.turns as f64);
                max_turn.push(m.max_turn_deg as f64);
                total_turn.push(m.total_turn_deg as f64);
                stabilized.push(r.stabilized as f64);
            }
        }
        let mean_best = mean(&bests);
        rows.push(CompareRow {
            name: v.name,
            label: describe(&v.params),
            runs_found: bests.len() as u32,
            runs: seeds,
            mean_best,
            best: bests.iter().copied().reduce(f64::min),
            ratio: mean_best.map(|m| m / optimal.max(f64::MIN_POSITIVE)),
            mean_turns: mean(&turns),
            mean_max_turn_deg: mean(&max_turn),
            mean_total_turn_deg: mean(&total_turn),
            mean_stabilized: mean(&stabilized),
            arrival_rate: arrived as f64 / (seeds as f64 * k as f64 * v.params.ants as f64),
            final_arrival_rate: final_arrival / seeds as f64,
            ms_per_iter: seconds * 1e3 / (seeds as f64 * k as f64).max(1.0),
            curve: curve_sum
                .iter()
                .zip(&curve_n)
                .map(|(&s, &n)| (n > 0).then(|| s / n as f64))
                .collect(),
        });
    }
    Ok(CompareReport {
        optimal,
        optimal_turns,
        seeds,
        iterations,
        rows,
    })
}

fn mean(v: &[f64]) -> Option<f64> {
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::params::{MMAS_UPDATE, PAPER_SWITCHES};

    #[test]
    fn the_ablation_switches_off_each_default_switch_once_seeded_and_seedless() {
        let defaults = Params::default().switches_on();
        let all = ablation_variants(&Params::default());
        for seeded in [true, false] {
            let group: Vec<&Ablation> = all.iter().filter(|a| a.seeded == seeded).collect();
            assert_eq!(group[0].off, None);
            let root = group[0].params.switches_on();
            assert_eq!(root.contains(&"jpsSeed"), seeded);
            let expect: Vec<&str> = defaults
                .iter()
                .copied()
                .filter(|s| !crate::colony::params::EDIT_SWITCHES.contains(s))
                .filter(|s| seeded || !crate::colony::params::SEED_SWITCHES.contains(s))
                .collect();
            let offs: Vec<&str> = group[1..].iter().map(|a| a.off.unwrap()).collect();
            assert_eq!(offs, expect);
            for a in &group[1..] {
                // Exactly the named switch differs from the group's defaults.
                let mut want = root.clone();
                want.retain(|s| Some(*s) != a.off);
                assert_eq!(a.params.switches_on(), want, "{}", a.label());
            }
        }
        assert_eq!(all[0].label(), "defaults");
        assert_eq!(all.last().unwrap().label(), "no seed -pBestBounds");
    }

    #[test]
    fn the_papers_form_runs_max_min_as_the_max_min_ant_system() {
        let p = paper_form(&Params::default());
        let mut want: Vec<&str> = PAPER_SWITCHES.to_vec();
        want.push(MMAS_UPDATE);
        let mut got = p.switches_on();
        got.sort();
        want.sort();
        assert_eq!(got, want);
        let no_mm = paper_form(&Params {
            max_min: false,
            ..Params::default()
        });
        assert!(!no_mm.max_min && !no_mm.elite_deposit);
    }
}

/// Whether wall-clock fields are printed (the `--no-timings` of the experiments); `Hidden` makes two runs comparable byte for byte.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Timings {
    /// Measured times are printed.
    Shown,
    /// Printed as `null` (JSON) or `-` (text).
    Hidden,
}

impl Timings {
    /// `v`, or `None` when timings are hidden.
    pub fn ms(self, v: f64) -> Option<f64> {
        (self == Timings::Shown).then_some(v)
    }
}

/// `jpiaco compare --json`, and the page's Table 2 (`Planner.compareBoards`): one
/// document for both, so that they can be compared field for field.
#[derive(Serialize)]
pub struct CompareJson {
    optimal: f64,
    optimal_turns: u32,
    rule: &'static str,
    seeds: u32,
    iterations: u32,
    rows: Vec<CompareRowJson>,
}

#[derive(Serialize)]
struct CompareRowJson {
    name: &'static str,
    /// The colony by how it differs from the defaults (`colony::describe`).
    label: String,
    mean_best: Option<f64>,
    best: Option<f64>,
    ratio: Option<f64>,
    mean_turns: Option<f64>,
    mean_max_turn_deg: Option<f64>,
    mean_total_turn_deg: Option<f64>,
    mean_stabilized: Option<f64>,
    ms_per_iter: Option<f64>,
    arrival_rate: f64,
    final_arrival_rate: f64,
    runs_found: u32,
    runs: u32,
}

impl CompareJson {
    /// The document of report `r`, run under `rule`.
    pub fn new(r: &CompareReport, rule: Rule, timings: Timings) -> Self {
        let rows = r
            .rows
            .iter()
            .map(|row| CompareRowJson {
                name: row.name,
                label: row.label.clone(),
                mean_best: row.mean_best,
                best: row.best,
                ratio: row.ratio,
                mean_turns: row.mean_turns,
                mean_max_turn_deg: row.mean_max_turn_deg,
                mean_total_turn_deg: row.mean_total_turn_deg,
                mean_stabilized: row.mean_stabilized,
                ms_per_iter: timings.ms(row.ms_per_iter),
                arrival_rate: row.arrival_rate,
                final_arrival_rate: row.final_arrival_rate,
                runs_found: row.runs_found,
                runs: row.runs,
            })
            .collect();
        CompareJson {
            optimal: r.optimal,
            optimal_turns: r.optimal_turns,
            rule: rule.name(),
            seeds: r.seeds,
            iterations: r.iterations,
            rows,
        }
    }
}
