//! `jpiaco`: the planner from the command line.
//!
//! Exit codes: 0 success, 1 no path exists (or no ant found one), 2 bad input.

use std::fmt::Write as _;
use std::process::ExitCode;

use jpiaco::experiment::{
    compare, run_scenarios, table2_variants, CompareReport, CompareRow, Exact,
};
use jpiaco::generate;
use jpiaco::grid::{paper_number, Grid, Rule};
use jpiaco::mapfmt::{parse_map, parse_scen, write_map, MapFormat};
use jpiaco::metrics::PathMetrics;
use jpiaco::params::Value;
use jpiaco::suite;
use jpiaco::{Colony, ColonyError, Params, SearchResult, Searcher};

const USAGE: &str = "\
usage:
  jpiaco scen MAP SCEN [--algo jps|astar|both] [--rule strict|cut] [--repeat R] [--json]
  jpiaco gen random|rooms|maze --size WxH [--density D] [--room N] [--seed N] [--format movingai|matrix]
  jpiaco queries MAP [--n 100] [--seed N] [--rule R]   (a .scen of connected random pairs, Dijkstra lengths)
  jpiaco path MAP --from X,Y --to X,Y [--algo jps|astar|aco|jpiaco] [--rule R] [--seed N] [--json]
  jpiaco compare MAP --from X,Y --to X,Y [--seeds 20] [--iters K] [--ants M] [--rule R] [--json] [--curve FILE.csv]
  jpiaco suite [--sides 20,50,100,256,512] [--seeds 10] [--rules strict,cut] [--maps NAME,..] [--no-movingai] [--json] [--check]
              (both colonies on generated maps of every kind and size and the MovingAI maps)
colony options (path, compare, suite): --iters K --ants M --alpha A --beta B --rho R --q Q --tau0 T
  --eta-goal E --gau G --seed-mode jumpPoints|path --turn-weight W --pau-max P --pau-min P
  --dead-end die|backtrack --max-steps N --max-backtracks N
  switches (on|off; compare and suite set them per row): --jps-seed --turn-heuristic
  --reward-punish --max-min --field-heuristic --seed-fewest-turns --turn-tie-break --elite-deposit
MAP is a MovingAI .map or a matrix text file.";

/// A failure and its exit code.
enum Fail {
    NoPath(String),
    BadInput(String),
}

impl From<ColonyError> for Fail {
    fn from(e: ColonyError) -> Fail {
        match e {
            ColonyError::Unreachable { .. } => Fail::NoPath(e.to_string()),
            _ => Fail::BadInput(e.to_string()),
        }
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(Fail::NoPath(msg)) => {
            eprintln!("jpiaco: {msg}");
            ExitCode::from(1)
        }
        Err(Fail::BadInput(msg)) => {
            eprintln!("jpiaco: {msg}");
            ExitCode::from(2)
        }
    }
}

/// Flags and positional arguments after the subcommand.
struct Args {
    positional: Vec<String>,
    flags: Vec<(String, Option<String>)>,
}

const SWITCHES: &[&str] = &["--json", "--help", "--no-movingai", "--check"];

impl Args {
    fn parse(raw: &[String]) -> Result<Args, Fail> {
        let mut positional = Vec::new();
        let mut flags = Vec::new();
        let mut it = raw.iter();
        while let Some(a) = it.next() {
            if let Some(stripped) = a.strip_prefix("--") {
                if let Some((k, v)) = stripped.split_once('=') {
                    flags.push((format!("--{k}"), Some(v.to_string())));
                } else if SWITCHES.contains(&a.as_str()) {
                    flags.push((a.clone(), None));
                } else {
                    let v = it
                        .next()
                        .ok_or_else(|| Fail::BadInput(format!("{a} needs a value")))?;
                    flags.push((a.clone(), Some(v.clone())));
                }
            } else {
                positional.push(a.clone());
            }
        }
        Ok(Args { positional, flags })
    }

    fn has(&self, name: &str) -> bool {
        self.flags.iter().any(|(k, _)| k == name)
    }

    fn get(&self, name: &str) -> Option<&str> {
        self.flags
            .iter()
            .rev()
            .find(|(k, _)| k == name)
            .and_then(|(_, v)| v.as_deref())
    }

    /// Refuses flags this command does not take.
    fn only(&self, allowed: &[&str]) -> Result<(), Fail> {
        for (k, _) in &self.flags {
            if !allowed.contains(&k.as_str()) {
                return Err(Fail::BadInput(format!("unknown option {k}\n{USAGE}")));
            }
        }
        Ok(())
    }

    fn num<T: std::str::FromStr>(&self, name: &str, what: &str) -> Result<Option<T>, Fail> {
        match self.get(name) {
            None => Ok(None),
            Some(v) => v
                .parse::<T>()
                .map(Some)
                .map_err(|_| Fail::BadInput(format!("{name} must be {what}, got {v:?}"))),
        }
    }
}

fn run(raw: &[String]) -> Result<String, Fail> {
    let Some(cmd) = raw.first() else {
        return Err(Fail::BadInput(format!("no command given\n{USAGE}")));
    };
    let args = Args::parse(&raw[1..])?;
    match cmd.as_str() {
        "scen" => cmd_scen(&args),
        "path" => cmd_path(&args),
        "compare" => cmd_compare(&args),
        "gen" => cmd_gen(&args),
        "queries" => cmd_queries(&args),
        "suite" => cmd_suite(&args),
        "help" | "--help" | "-h" => Ok(format!("{USAGE}\n")),
        other => Err(Fail::BadInput(format!(
            "unknown command {other:?}: expected scen, path, compare, suite, gen or queries\n{USAGE}"
        ))),
    }
}

fn read_text(path: &str) -> Result<String, Fail> {
    std::fs::read_to_string(path).map_err(|e| Fail::BadInput(format!("cannot read {path}: {e}")))
}

fn load_map(path: &str) -> Result<Grid, Fail> {
    parse_map(&read_text(path)?).map_err(|e| Fail::BadInput(format!("{path}: {e}")))
}

fn rule_of(args: &Args) -> Result<Rule, Fail> {
    args.get("--rule")
        .map_or(Ok(Rule::Strict), Rule::parse)
        .map_err(|e| Fail::BadInput(format!("--rule: {e}")))
}

fn point(args: &Args, flag: &str, what: &str, grid: &Grid) -> Result<u32, Fail> {
    let v = args
        .get(flag)
        .ok_or_else(|| Fail::BadInput(format!("{flag} X,Y is required")))?;
    let parsed = v
        .split_once(',')
        .and_then(|(x, y)| Some((x.trim().parse::<i64>().ok()?, y.trim().parse::<i64>().ok()?)));
    let (x, y) = parsed.ok_or_else(|| {
        Fail::BadInput(format!(
            "{flag} must be X,Y with integer X and Y, got {v:?}"
        ))
    })?;
    grid.check_endpoint(what, x, y).map_err(Fail::BadInput)
}

fn one_positional<'a>(args: &'a Args, n: usize, names: &str) -> Result<&'a [String], Fail> {
    if args.positional.len() != n {
        return Err(Fail::BadInput(format!(
            "expected {names}, got {} argument(s)\n{USAGE}",
            args.positional.len()
        )));
    }
    Ok(&args.positional)
}

fn cmd_scen(args: &Args) -> Result<String, Fail> {
    args.only(&["--algo", "--rule", "--json", "--repeat"])?;
    let pos = one_positional(args, 2, "MAP SCEN")?;
    let grid = load_map(&pos[0])?;
    let rows =
        parse_scen(&read_text(&pos[1])?).map_err(|e| Fail::BadInput(format!("{}: {e}", pos[1])))?;
    let rule = rule_of(args)?;
    let algos = match args.get("--algo").unwrap_or("both") {
        "jps" => vec![Exact::Jps],
        "astar" => vec![Exact::Astar],
        "both" => vec![Exact::Jps, Exact::Astar],
        other => {
            return Err(Fail::BadInput(format!(
                "--algo must be jps, astar or both, got {other:?}"
            )))
        }
    };
    let repeat = args
        .num::<u32>("--repeat", "a positive integer")?
        .unwrap_or(1);
    if !(1..=1000).contains(&repeat) {
        return Err(Fail::BadInput(format!(
            "--repeat must be an integer in 1..=1000, got {repeat}"
        )));
    }
    let mut sums = Vec::new();
    for a in algos {
        // The median pass (by time) of `repeat` passes over all rows.
        let mut passes = Vec::new();
        for _ in 0..repeat {
            passes.push(run_scenarios(&grid, &rows, a, rule).map_err(Fail::BadInput)?);
        }
        passes.sort_by(|x, y| x.us_per_query.total_cmp(&y.us_per_query));
        sums.push(passes.swap_remove(passes.len() / 2));
    }
    let mut out = String::new();
    if args.has("--json") {
        let algos: Vec<String> = sums
            .iter()
            .map(|s| {
                format!(
                    "{{\"name\": \"{}\", \"rows\": {}, \"solved\": {}, \"max_rel_error\": {}, \"us_per_query\": {}, \"mean_expanded\": {}}}",
                    s.name, s.rows, s.solved, num(s.max_rel_error), num(s.us_per_query), num(s.mean_expanded)
                )
            })
            .collect();
        writeln!(
            out,
            "{{\"map\": {}, \"rule\": \"{rule}\", \"rows\": {}, \"algorithms\": [{}]}}",
            jstr(&pos[0]),
            rows.len(),
            algos.join(", ")
        )
        .unwrap();
    } else {
        writeln!(
            out,
            "{} ({}x{}), {} scenarios, rule {rule}",
            pos[0],
            grid.width(),
            grid.height(),
            rows.len()
        )
        .unwrap();
        writeln!(
            out,
            "{:<8} {:>8} {:>14} {:>12} {:>14}",
            "algo", "solved", "max rel error", "us/query", "mean expanded"
        )
        .unwrap();
        for s in &sums {
            writeln!(
                out,
                "{:<8} {:>8} {:>14.3e} {:>12.2} {:>14.1}",
                s.name,
                format!("{}/{}", s.solved, s.rows),
                s.max_rel_error,
                s.us_per_query,
                s.mean_expanded
            )
            .unwrap();
        }
    }
    Ok(out)
}

/// The colony flags and the parameter each sets (by its user-facing name, see
/// `Params::set_field`, which checks types; `validate` checks ranges).
const COLONY_FLAGS: &[(&str, &str)] = &[
    ("--iters", "iterations"),
    ("--ants", "ants"),
    ("--alpha", "alpha"),
    ("--beta", "beta"),
    ("--rho", "rho"),
    ("--q", "q"),
    ("--tau0", "tau0"),
    ("--eta-goal", "etaGoal"),
    ("--gau", "gau"),
    ("--turn-weight", "turnWeight"),
    ("--pau-max", "pauMax"),
    ("--pau-min", "pauMin"),
    ("--max-steps", "maxSteps"),
    ("--max-backtracks", "maxBacktracks"),
    ("--dead-end", "deadEnd"),
    ("--seed-mode", "seedMode"),
    ("--seed", "seed"),
    ("--jps-seed", "jpsSeed"),
    ("--turn-heuristic", "turnHeuristic"),
    ("--reward-punish", "rewardPunish"),
    ("--max-min", "maxMin"),
    ("--field-heuristic", "fieldHeuristic"),
    ("--seed-fewest-turns", "seedFewestTurns"),
    ("--turn-tie-break", "turnTieBreak"),
    ("--elite-deposit", "eliteDeposit"),
];

use jpiaco::params::SWITCHES as SWITCH_FIELDS;

/// Parameters whose values are words, not numbers.
const WORD_FIELDS: &[&str] = &["deadEnd", "seedMode"];

/// Colony parameters from the shared flags, on top of `base`.
fn colony_params(args: &Args, base: Params, rule: Rule) -> Result<Params, Fail> {
    let flag_of = |field: &str| {
        COLONY_FLAGS
            .iter()
            .find(|(_, f)| *f == field)
            .map_or(field.to_string(), |(flag, _)| flag.to_string())
    };
    let mut p = Params { rule, ..base };
    for &(flag, field) in COLONY_FLAGS {
        let Some(text) = args.get(flag) else {
            continue;
        };
        let value =
            if SWITCH_FIELDS.contains(&field) {
                match text {
                    "on" | "true" => Value::Bool(true),
                    "off" | "false" => Value::Bool(false),
                    _ => {
                        return Err(Fail::BadInput(format!(
                            "{flag} must be on or off, got {text:?}"
                        )))
                    }
                }
            } else if WORD_FIELDS.contains(&field) {
                Value::Str(text.to_string())
            } else {
                Value::Num(text.parse::<f64>().map_err(|_| {
                    Fail::BadInput(format!("{flag} must be a number, got {text:?}"))
                })?)
            };
        p.set_field(field, &value)
            .map_err(|e| Fail::BadInput(format!("{flag}: {}", e.message)))?;
    }
    p.validate().map_err(|e| {
        Fail::BadInput(format!("{} ({}): {}", flag_of(e.field), e.field, e.message))
    })?;
    Ok(p)
}

fn allowed(extra: &[&'static str]) -> Vec<&'static str> {
    COLONY_FLAGS
        .iter()
        .map(|(flag, _)| *flag)
        .chain(extra.iter().copied())
        .collect()
}

fn cmd_path(args: &Args) -> Result<String, Fail> {
    args.only(&allowed(&["--from", "--to", "--algo", "--rule", "--json"]))?;
    let pos = one_positional(args, 1, "MAP")?;
    let grid = load_map(&pos[0])?;
    let start = point(args, "--from", "start", &grid)?;
    let goal = point(args, "--to", "goal", &grid)?;
    let rule = rule_of(args)?;
    let algo = args.get("--algo").unwrap_or("jps");
    let json = args.has("--json");
    let (found, path, metrics, extra) = match algo {
        "jps" | "astar" => {
            let r: SearchResult = if algo == "jps" {
                Searcher::new().jps(&grid, start, goal, rule)
            } else {
                Searcher::new().astar(&grid, start, goal, rule)
            };
            let extra = format!(
                "\"expanded\": {}, \"generated\": {}, \"jump_points\": {}",
                r.expanded,
                r.generated.len(),
                cells_xy(&grid, &r.jump_points)
            );
            (r.found, r.path, r.metrics, extra)
        }
        "aco" | "jpiaco" => {
            let base = if algo == "aco" {
                Params::classic()
            } else {
                Params::default()
            };
            let p = colony_params(args, base, rule)?;
            let iters = p.iterations;
            let mut colony = Colony::new(grid.clone(), start, goal, p)?;
            colony.step_many(iters);
            let extra = format!(
                "\"iterations\": {iters}, \"stabilized_at\": {}, \"optimal\": {}",
                opt(colony.stabilized_at().map(|v| v as f64)),
                num(colony.jps().length)
            );
            let m = colony.best_metrics().unwrap_or_default();
            (
                colony.best_metrics().is_some(),
                colony.best_path().to_vec(),
                m,
                extra,
            )
        }
        other => {
            return Err(Fail::BadInput(format!(
                "--algo must be jps, astar, aco or jpiaco, got {other:?}"
            )))
        }
    };
    if !found {
        let why = if matches!(algo, "jps" | "astar") {
            format!(
                "{} under rule {rule}",
                ColonyError::Unreachable { start, goal }
            )
        } else {
            "no ant reached the goal; try more iterations or --dead-end backtrack".to_string()
        };
        if json {
            println!("{{\"found\": false, \"algo\": \"{algo}\", \"rule\": \"{rule}\"}}");
        }
        return Err(Fail::NoPath(why));
    }
    Ok(if json {
        format!(
            "{{\"found\": true, \"algo\": \"{algo}\", \"rule\": \"{rule}\", {}, \"path\": {}, \"cells\": [{}], {extra}}}\n",
            metrics_json(&metrics),
            cells_xy(&grid, &path),
            path.iter().map(|&c| paper_number(c).to_string()).collect::<Vec<_>>().join(", ")
        )
    } else {
        let mut out = String::new();
        writeln!(out, "algorithm {algo}, rule {rule}").unwrap();
        writeln!(
            out,
            "length {:.4}, turns {}, total turn {} deg, largest turn {} deg",
            metrics.length, metrics.turns, metrics.total_turn_deg, metrics.max_turn_deg
        )
        .unwrap();
        let xy: Vec<String> = path
            .iter()
            .map(|&c| {
                let (x, y) = grid.coords(c);
                format!("({x},{y})")
            })
            .collect();
        writeln!(out, "path (x,y): {}", xy.join(" ")).unwrap();
        let nums: Vec<String> = path.iter().map(|&c| paper_number(c).to_string()).collect();
        writeln!(out, "cells (paper numbers): {}", nums.join(" ")).unwrap();
        out
    })
}

fn cmd_gen(args: &Args) -> Result<String, Fail> {
    args.only(&["--size", "--density", "--room", "--seed", "--format"])?;
    let pos = one_positional(args, 1, "random, rooms or maze")?;
    let size = args.get("--size").unwrap_or("64x64");
    let (w, h) = size
        .split_once('x')
        .and_then(|(a, b)| Some((a.parse::<u32>().ok()?, b.parse::<u32>().ok()?)))
        .ok_or_else(|| Fail::BadInput(format!("--size must be WxH, got {size:?}")))?;
    let seed = args
        .num::<u64>("--seed", "an unsigned integer")?
        .unwrap_or(1);
    let density = args.num::<f64>("--density", "a number")?.unwrap_or(0.2);
    if !(0.0..=1.0).contains(&density) {
        return Err(Fail::BadInput(format!(
            "--density must be in [0, 1], got {density}"
        )));
    }
    let room = args
        .num::<u32>("--room", "a positive integer")?
        .unwrap_or(15);
    let grid = match pos[0].as_str() {
        "random" => generate::random_obstacles(w, h, density, seed),
        "rooms" => generate::rooms(w, h, room, 0.25, seed),
        "maze" => generate::maze(w, h, seed),
        other => {
            return Err(Fail::BadInput(format!(
                "gen makes random, rooms or maze maps, not {other:?}"
            )))
        }
    }
    .map_err(Fail::BadInput)?;
    let format = args
        .get("--format")
        .map_or(Ok(MapFormat::MovingAi), MapFormat::parse)
        .map_err(Fail::BadInput)?;
    Ok(write_map(&grid, format))
}

fn cmd_queries(args: &Args) -> Result<String, Fail> {
    args.only(&["--n", "--seed", "--rule"])?;
    let pos = one_positional(args, 1, "MAP")?;
    let grid = load_map(&pos[0])?;
    let rule = rule_of(args)?;
    let n = args.num::<u32>("--n", "a positive integer")?.unwrap_or(100);
    let seed = args
        .num::<u64>("--seed", "an unsigned integer")?
        .unwrap_or(1);
    let free: Vec<u32> = (0..grid.len() as u32)
        .filter(|&i| grid.free_index(i))
        .collect();
    if free.len() < 2 {
        return Err(Fail::NoPath(format!(
            "{}: fewer than two free cells",
            pos[0]
        )));
    }
    let mut rng = jpiaco::rng::Rng::new(seed);
    let mut searcher = Searcher::new();
    let mut out = String::from("version 1\n");
    let (mut made, mut tries) = (0, 0u32);
    while made < n {
        tries += 1;
        if tries > n.saturating_mul(100).max(1000) {
            return Err(Fail::NoPath(format!(
                "found only {made} connected pairs in {} tries",
                tries - 1
            )));
        }
        let s = free[rng.below(free.len() as u32) as usize];
        let g = free[rng.below(free.len() as u32) as usize];
        if s == g {
            continue;
        }
        let r = searcher.dijkstra(&grid, s, g, rule);
        if !r.found {
            continue;
        }
        let (sx, sy) = grid.coords(s);
        let (gx, gy) = grid.coords(g);
        writeln!(
            out,
            "{}\t{}\t{}\t{}\t{sx}\t{sy}\t{gx}\t{gy}\t{:.8}",
            (r.length / 4.0) as u32,
            pos[0],
            grid.width(),
            grid.height(),
            r.length
        )
        .unwrap();
        made += 1;
    }
    Ok(out)
}

fn cmd_compare(args: &Args) -> Result<String, Fail> {
    args.only(&allowed(&[
        "--from", "--to", "--rule", "--seeds", "--json", "--curve",
    ]))?;
    let pos = one_positional(args, 1, "MAP")?;
    let grid = load_map(&pos[0])?;
    let start = point(args, "--from", "start", &grid)?;
    let goal = point(args, "--to", "goal", &grid)?;
    let rule = rule_of(args)?;
    let base = colony_params(args, Params::default(), rule)?;
    let seeds = args
        .num::<u32>("--seeds", "a positive integer")?
        .unwrap_or(20);
    if !(1..=10_000).contains(&seeds) {
        return Err(Fail::BadInput(format!(
            "--seeds must be an integer in 1..=10000, got {seeds}"
        )));
    }
    // Refuse an unreachable goal before any colony work.
    if !Searcher::new().jps(&grid, start, goal, rule).found {
        return Err(Fail::from(ColonyError::Unreachable { start, goal }));
    }
    let report = compare(&grid, start, goal, &table2_variants(&base), seeds)?;
    if let Some(path) = args.get("--curve") {
        std::fs::write(path, curve_csv(&report))
            .map_err(|e| Fail::BadInput(format!("cannot write {path}: {e}")))?;
    }
    Ok(if args.has("--json") {
        compare_json(&report, rule)
    } else {
        compare_text(&report, rule, &pos[0])
    })
}

fn cmd_suite(args: &Args) -> Result<String, Fail> {
    args.only(&allowed(&[
        "--sides",
        "--seeds",
        "--rules",
        "--no-movingai",
        "--json",
        "--check",
        "--maps",
    ]))?;
    one_positional(args, 0, "no positional argument")?;
    let base = colony_params(args, Params::default(), Rule::Strict)?;
    let list = |flag: &str, default: &str| -> Vec<String> {
        args.get(flag)
            .unwrap_or(default)
            .split(',')
            .map(|s| s.trim().to_string())
            .collect()
    };
    let mut sides = Vec::new();
    for s in list("--sides", "20,50,100,256,512") {
        match s.parse::<u32>() {
            Ok(v) if (4..=2048).contains(&v) => sides.push(v),
            _ => {
                return Err(Fail::BadInput(format!(
                    "--sides must be a comma-separated list of integers in 4..=2048, got {s:?}"
                )))
            }
        }
    }
    let mut rules = Vec::new();
    for r in list("--rules", "strict,cut") {
        rules.push(Rule::parse(&r).map_err(|e| Fail::BadInput(format!("--rules: {e}")))?);
    }
    let seeds = args
        .num::<u32>("--seeds", "a positive integer")?
        .unwrap_or(10);
    if !(1..=1000).contains(&seeds) {
        return Err(Fail::BadInput(format!(
            "--seeds must be an integer in 1..=1000, got {seeds}"
        )));
    }
    let mut maps = suite::maps(&sides, !args.has("--no-movingai"));
    if let Some(only) = args.get("--maps") {
        let names: Vec<&str> = only.split(',').map(str::trim).collect();
        maps.retain(|m| names.contains(&m.name.as_str()));
        if maps.is_empty() {
            return Err(Fail::BadInput(format!(
                "--maps {only:?} names no suite map; names are KIND_SIDE (noise10, noise20, noise30, rooms, blocks, maze; e.g. blocks_256) and arena, losttemple"
            )));
        }
    }
    let json = args.has("--json");
    let threads = jpiaco::experiment::default_threads();
    if !json {
        eprintln!(
            "suite: {} maps x {} rules x {seeds} seeds x 2 colonies, {} iterations, {threads} threads",
            maps.len(),
            rules.len(),
            base.iterations
        );
    }
    let rows = suite::run(&maps, &rules, &base, seeds, threads, |r| {
        eprintln!(
            "  {:<14} {:<6} aco {} jpiaco {}{}",
            r.map,
            r.rule.name(),
            r.aco.ratio.map_or("-".into(), |x| format!("{x:.3}")),
            r.jpiaco.ratio.map_or("-".into(), |x| format!("{x:.4}")),
            if r.misses.is_empty() {
                String::new()
            } else {
                format!("  MISSES: {}", r.misses.join("; "))
            }
        )
    })?;
    let missed = rows.iter().filter(|r| !r.misses.is_empty()).count();
    let out = if json {
        suite_json(&rows, seeds, base.iterations)
    } else {
        suite_text(&rows, seeds)
    };
    if args.has("--check") && missed > 0 {
        print!("{out}");
        return Err(Fail::NoPath(format!(
            "{missed} suite rows miss their targets"
        )));
    }
    Ok(out)
}

fn suite_text(rows: &[suite::SuiteRow], seeds: u32) -> String {
    let mut out = String::new();
    let f = |v: Option<f64>, p: usize| v.map_or("-".to_string(), |x| format!("{x:.p$}"));
    writeln!(out, "| map | rule | optimal L | fewest turns T | colony | mean best / L | mean turns | final arrival | found | stabilized at | ms / iter |").unwrap();
    writeln!(
        out,
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
    )
    .unwrap();
    for r in rows {
        for (name, c) in [("aco", &r.aco), ("jpiaco", &r.jpiaco)] {
            writeln!(
                out,
                "| {} | {} | {:.2} | {} | {name} | {} | {} | {:.0}% | {}/{} | {} | {:.3} |",
                r.map,
                r.rule.name(),
                r.optimal,
                r.optimal_turns,
                f(c.ratio, 4),
                f(c.mean_turns, 1),
                c.final_arrival_rate * 100.0,
                c.runs_found,
                c.runs,
                f(c.mean_stabilized, 1),
                c.ms_per_iter
            )
            .unwrap();
        }
    }
    let missed: Vec<_> = rows.iter().filter(|r| !r.misses.is_empty()).collect();
    writeln!(out).unwrap();
    if missed.is_empty() {
        writeln!(
            out,
            "targets: all {} rows met ({seeds} seeds each)",
            rows.len()
        )
        .unwrap();
    } else {
        for r in missed {
            writeln!(
                out,
                "MISSED {} {}: {}",
                r.map,
                r.rule.name(),
                r.misses.join("; ")
            )
            .unwrap();
        }
    }
    out
}

fn suite_json(rows: &[suite::SuiteRow], seeds: u32, iterations: u32) -> String {
    let colony = |c: &CompareRow| {
        format!(
            "{{\"ratio\": {}, \"mean_best\": {}, \"mean_turns\": {}, \"final_arrival_rate\": {}, \"arrival_rate\": {}, \"mean_stabilized\": {}, \"runs_found\": {}, \"runs\": {}, \"ms_per_iter\": {}}}",
            opt(c.ratio),
            opt(c.mean_best),
            opt(c.mean_turns),
            num(c.final_arrival_rate),
            num(c.arrival_rate),
            opt(c.mean_stabilized),
            c.runs_found,
            c.runs,
            num(c.ms_per_iter)
        )
    };
    let items: Vec<String> = rows
        .iter()
        .map(|r| {
            let misses: Vec<String> = r.misses.iter().map(|m| jstr(m)).collect();
            format!(
                "{{\"map\": {}, \"side\": {}, \"rule\": \"{}\", \"optimal\": {}, \"optimal_turns\": {}, \"carved\": {}, \"aco\": {}, \"jpiaco\": {}, \"misses\": [{}]}}",
                jstr(&r.map),
                r.side,
                r.rule.name(),
                num(r.optimal),
                r.optimal_turns,
                r.carved,
                colony(&r.aco),
                colony(&r.jpiaco),
                misses.join(", ")
            )
        })
        .collect();
    format!(
        "{{\"seeds\": {seeds}, \"iterations\": {iterations}, \"rows\": [\n{}\n]}}\n",
        items.join(",\n")
    )
}

fn compare_text(r: &CompareReport, rule: Rule, map: &str) -> String {
    let mut out = String::new();
    writeln!(
        out,
        "{map}, rule {rule}: optimal length L {:.4}, fewest turns T {}; {} seeds x {} iterations",
        r.optimal, r.optimal_turns, r.seeds, r.iterations
    )
    .unwrap();
    writeln!(
        out,
        "{:<15} {:>9} {:>9} {:>9} {:>7} {:>6} {:>7} {:>7} {:>7} {:>8}",
        "row",
        "mean best",
        "best",
        "/optimal",
        "turns",
        "max°",
        "stab.",
        "arrive",
        "found",
        "ms/iter"
    )
    .unwrap();
    let f = |v: Option<f64>, p: usize| v.map_or("-".to_string(), |x| format!("{x:.p$}"));
    for row in &r.rows {
        writeln!(
            out,
            "{:<15} {:>9} {:>9} {:>9} {:>7} {:>6} {:>7} {:>6.1}% {:>7} {:>8.3}",
            row.name,
            f(row.mean_best, 4),
            f(row.best, 4),
            f(row.ratio, 4),
            f(row.mean_turns, 2),
            f(row.mean_max_turn_deg, 0),
            f(row.mean_stabilized, 1),
            row.arrival_rate * 100.0,
            format!("{}/{}", row.runs_found, row.runs),
            row.ms_per_iter
        )
        .unwrap();
    }
    out
}

fn compare_json(r: &CompareReport, rule: Rule) -> String {
    let rows: Vec<String> = r
        .rows
        .iter()
        .map(|row| {
            format!(
                "{{\"name\": \"{}\", \"mean_best\": {}, \"best\": {}, \"ratio\": {}, \"mean_turns\": {}, \"mean_max_turn_deg\": {}, \"mean_total_turn_deg\": {}, \"mean_stabilized\": {}, \"ms_per_iter\": {}, \"arrival_rate\": {}, \"final_arrival_rate\": {}, \"runs_found\": {}, \"runs\": {}}}",
                row.name,
                opt(row.mean_best),
                opt(row.best),
                opt(row.ratio),
                opt(row.mean_turns),
                opt(row.mean_max_turn_deg),
                opt(row.mean_total_turn_deg),
                opt(row.mean_stabilized),
                num(row.ms_per_iter),
                num(row.arrival_rate),
                num(row.final_arrival_rate),
                row.runs_found,
                row.runs
            )
        })
        .collect();
    format!(
        "{{\"optimal\": {}, \"optimal_turns\": {}, \"rule\": \"{rule}\", \"seeds\": {}, \"iterations\": {}, \"rows\": [{}]}}\n",
        num(r.optimal),
        r.optimal_turns,
        r.seeds,
        r.iterations,
        rows.join(", ")
    )
}

fn curve_csv(r: &CompareReport) -> String {
    let mut out = String::from("iteration");
    for row in &r.rows {
        out.push(',');
        out.push_str(row.name);
    }
    out.push_str(",optimal\n");
    for k in 0..r.iterations as usize {
        write!(out, "{}", k + 1).unwrap();
        for row in &r.rows {
            out.push(',');
            if let Some(v) = row.curve.get(k).copied().flatten() {
                write!(out, "{v:.6}").unwrap();
            }
        }
        writeln!(out, ",{:.6}", r.optimal).unwrap();
    }
    out
}

fn metrics_json(m: &PathMetrics) -> String {
    format!(
        "\"length\": {}, \"turns\": {}, \"total_turn_deg\": {}, \"max_turn_deg\": {}",
        num(m.length),
        m.turns,
        m.total_turn_deg,
        m.max_turn_deg
    )
}

fn cells_xy(grid: &Grid, cells: &[u32]) -> String {
    let v: Vec<String> = cells
        .iter()
        .map(|&c| {
            let (x, y) = grid.coords(c);
            format!("[{x}, {y}]")
        })
        .collect();
    format!("[{}]", v.join(", "))
}

/// A JSON number (null when not finite).
fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        "null".to_string()
    }
}

fn opt(v: Option<f64>) -> String {
    v.map_or("null".to_string(), num)
}

fn jstr(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => write!(out, "\\u{:04x}", c as u32).unwrap(),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}
