//! `jpiaco`: the planner from the command line.
//!
//! Exit codes: 0 success, 1 no path exists (or no ant found one), 2 bad input (clap's
//! code for a usage error, so a bad flag and a bad map read the same to a script).

mod colony_opts;
mod lesson;
mod report;
mod shard;

use std::ops::RangeInclusive;
use std::process::ExitCode;
use std::sync::OnceLock;

use clap::builder::PossibleValue;
use clap::{Parser, Subcommand, ValueEnum};
use jpiaco::colony::{preset_variants, Variant, CUSTOM};
use jpiaco::experiment::dynamic;
use jpiaco::experiment::random_scenarios;
use jpiaco::experiment::suite;
use jpiaco::experiment::{compare, default_threads, table2_variants, ScenarioRun};
use jpiaco::formats::map::{parse_map, parse_scen, write_map, write_scen, MapFormat};
use jpiaco::formats::script::parse_events;
use jpiaco::grid::generate;
use jpiaco::grid::{Grid, Rule};
use jpiaco::search::jps_plus::JumpTable;
use jpiaco::search::Exact;
use jpiaco::session::report::{RunReport, MAX_REPORT_BYTES};
use jpiaco::session::{Boards, Session};
use jpiaco::{Colony, Params, SearchResult, Searcher};

use colony_opts::ColonyArgs;
use report::{json_line, json_pretty, Timings, Work};

/// The planner on grid maps: exact searches (JPS, A*), the classic ant colony and JPIACO.
#[derive(Parser)]
#[command(
    name = "jpiaco",
    version,
    // A missing subcommand is an error that says so, not the help.
    arg_required_else_help = false,
    after_help = "MAP is a MovingAI .map or a matrix text file.\n\
                  Exit codes: 0 success, 1 no path (or no ant found one), 2 bad input."
)]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

/// Every subcommand sets `args_override_self`: a flag given twice takes its last value,
/// as the first, hand-written parser did (clap would refuse it).
#[derive(Subcommand)]
enum Cmd {
    /// Runs a MovingAI .scen with JPS and/or A*, against each row's optimal length.
    #[command(args_override_self = true)]
    Scen(ScenArgs),
    /// Writes a generated map (random obstacles, rooms or a maze).
    #[command(args_override_self = true)]
    Gen(GenArgs),
    /// Writes a .scen of connected random start/goal pairs with Dijkstra lengths.
    #[command(args_override_self = true)]
    Queries(QueriesArgs),
    /// Plans one path with JPS, A*, the classic colony or JPIACO.
    #[command(
        args_override_self = true,
        after_help = "The colony options apply to --algo aco and jpiaco. The defaults shown are \
                      JPIACO's; --algo aco starts with every switch off."
    )]
    Path(PathArgs),
    /// Runs every row of the comparison (classic ACO, JPIACO, each improvement alone, the
    /// ablations) for seeds 1..=N.
    #[command(
        args_override_self = true,
        after_help = "The colony options are shared by every row; the switches are set per row \
                      (aco: all off, jpiaco: all on, then one change each)."
    )]
    Compare(CompareArgs),
    /// Runs both colonies on generated maps of every kind and size and on the MovingAI
    /// maps, against the quality targets.
    #[command(
        args_override_self = true,
        args_conflicts_with_subcommands = true,
        after_help = "The colony options are shared by both colonies; the switches are set per \
                      colony (aco: all off, jpiaco: all on).\n\
                      On a cluster: each job runs `jpiaco suite ... --shard K/N > shard-K.json` \
                      (K = 1..=N, the same arguments), then `jpiaco suite merge shard-*.json` \
                      prints the table (or --json) of one whole run."
    )]
    Suite(SuiteArgs),
    /// Replays a change script (walls dropped or removed, start or goal moved during the
    /// run) on both colonies over seeds, and says how fast each got back within 1% of the
    /// new optimum.
    #[command(
        args_override_self = true,
        after_help = "Event lines: `ITER block X0,Y0 X1,Y1`, `ITER free X0,Y0 X1,Y1` (inclusive \
                      rectangles), `ITER cost X0,Y0 X1,Y1 C` (terrain of cost C in 1..=9 on the \
                      rectangle's free cells), `ITER start X,Y`, `ITER goal X,Y`; an event applies before \
                      iteration ITER runs; `#` starts a comment."
    )]
    Dynamic(DynamicArgs),
    /// Runs both colonies side by side as the page does (one seed, the run's iterations),
    /// optionally with a change script, and writes the run report the page opens.
    #[command(
        args_override_self = true,
        after_help = "The colony options are shared; the classic colony has every switch off. \
                      The report is JSON (format jpiaco-run-report, version 1): `jpiaco replay` \
                      and the page's \"Open run report\" run it again."
    )]
    Run(RunArgs),
    /// Runs a run report (the page's or `jpiaco run`'s) again from its first state and
    /// checks that every iteration and best path is the same: exit 0 if so, 1 with the
    /// first difference if not, 2 for a report that cannot be read.
    #[command(args_override_self = true)]
    Replay(ReplayArgs),
    /// Lesson files: `lesson check FILE` runs every step and decides its claims over seeds.
    #[command(subcommand)]
    Lesson(lesson::LessonCmd),
    /// Prints the colony's parameter table (names, flags, defaults, ranges, meanings) as
    /// Markdown, the table of docs/algorithm.md.
    Params,
}

/// Bounds of the flags that set how much work a command does, so that a typo cannot
/// start a run of days.
const SCEN_REPEATS: RangeInclusive<u32> = 1..=1000;
const COMPARE_SEEDS: RangeInclusive<u32> = 1..=10_000;
const SUITE_SEEDS: RangeInclusive<u32> = 1..=1000;
/// Sides of the suite's generated maps.
const SUITE_SIDES: RangeInclusive<u32> = 4..=2048;

/// clap's ranged integer parsers take `i64` bounds.
const fn range_i64(r: RangeInclusive<u32>) -> RangeInclusive<i64> {
    *r.start() as i64..=*r.end() as i64
}

/// `--rule`, shared by the subcommands that plan under one rule.
#[derive(clap::Args)]
struct RuleArg {
    /// Movement rule: strict (diagonals only past two free corners), cut (past any corner),
    /// 4 (no diagonals) or one (past at most one blocked corner).
    #[arg(long, default_value = "strict", value_parser = Rule::parse)]
    rule: Rule,
}

/// `--no-timings` of the experiments.
#[derive(clap::Args)]
struct TimingsArg {
    /// Print wall-clock fields (ms_per_iter) as null (JSON) or - (text), so that runs
    /// compare byte for byte.
    #[arg(long)]
    no_timings: bool,
}

impl TimingsArg {
    fn timings(&self) -> Timings {
        if self.no_timings {
            Timings::Hidden
        } else {
            Timings::Shown
        }
    }
}

#[derive(clap::Args)]
struct ScenArgs {
    /// The map the scenarios are on: MovingAI .map or matrix text.
    map: String,
    /// The MovingAI .scen file.
    scen: String,
    /// The searches to run.
    #[arg(long, value_enum, default_value_t = ScenAlgo::Both)]
    algo: ScenAlgo,
    #[command(flatten)]
    rule: RuleArg,
    /// Passes over all rows; the median one (by time) is reported.
    #[arg(long, value_name = "R", default_value_t = 1,
          value_parser = clap::value_parser!(u32).range(range_i64(SCEN_REPEATS)))]
    repeat: u32,
    /// Landmarks (ALT) that bound every search's heuristic, built before the queries
    /// (their time is in "prep ms"); 0: octile distance alone. Every length stays exact.
    #[arg(long, value_name = "K", default_value_t = 0,
          value_parser = clap::value_parser!(u32).range(0..=jpiaco::search::landmarks::MAX_LANDMARKS as i64))]
    landmarks: u32,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// `scen --algo`: one exact search by its name ([`Exact::ALL`]), `both` or `all`.
#[derive(Clone, Copy)]
enum ScenAlgo {
    One(Exact),
    /// jps, then astar.
    Both,
    /// Every exact search.
    All,
}

impl ValueEnum for ScenAlgo {
    fn value_variants<'a>() -> &'a [Self] {
        static ALL: OnceLock<Vec<ScenAlgo>> = OnceLock::new();
        ALL.get_or_init(|| {
            let one = Exact::ALL.into_iter().map(ScenAlgo::One);
            one.chain([ScenAlgo::Both, ScenAlgo::All]).collect()
        })
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(match self {
            ScenAlgo::One(e) => PossibleValue::new(e.name()).help(e.summary()),
            ScenAlgo::Both => PossibleValue::new("both").help("jps, then astar"),
            ScenAlgo::All => PossibleValue::new("all").help("Every exact search, in this order"),
        })
    }
}

impl ScenAlgo {
    fn searches(self) -> Vec<Exact> {
        match self {
            ScenAlgo::One(e) => vec![e],
            ScenAlgo::Both => vec![Exact::Jps, Exact::Astar],
            ScenAlgo::All => Exact::ALL.to_vec(),
        }
    }
}

#[derive(clap::Args)]
struct GenArgs {
    /// The kind of map.
    #[arg(value_enum)]
    kind: GenKind,
    /// Width and height in cells.
    #[arg(long, value_name = "WxH", default_value = "64x64", value_parser = parse_size)]
    size: (u32, u32),
    /// Share of blocked cells (random and blocks maps).
    #[arg(long, value_name = "D", default_value_t = 0.2, value_parser = parse_share)]
    density: f64,
    /// Side of a room in cells (rooms maps).
    #[arg(long, value_name = "N", default_value_t = generate::ROOM_SIDE)]
    room: u32,
    /// Seed of the map's random stream.
    #[arg(long, value_name = "N", default_value_t = 1)]
    seed: u64,
    /// Output format: movingai (.map) or matrix (rows of 0 and 1; digits 2 to 9 are costs).
    #[arg(long, default_value = "movingai", value_parser = MapFormat::parse)]
    format: MapFormat,
    /// Join the free cells nearest the top-left and bottom-right corners by unblocking the
    /// fewest walls, as the page's presets do (the count goes to stderr).
    #[arg(long)]
    connect: bool,
}

#[derive(Clone, Copy, ValueEnum)]
enum GenKind {
    Random,
    /// Random rectangles of walls (the page's "Block obstacles").
    Blocks,
    Rooms,
    Maze,
    /// Terrain: scattered walls and patches of mud of costs 2 to 9 (matrix form only).
    Mud,
    /// Terrain: scattered walls and a river of cost 9 with fords of cost 2 (matrix form only).
    River,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    s.split_once('x')
        .and_then(|(w, h)| Some((w.parse().ok()?, h.parse().ok()?)))
        .ok_or_else(|| "must be WxH, e.g. 64x64".to_string())
}

fn parse_share(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (0.0..=1.0).contains(&v) => Ok(v),
        _ => Err("must be a number in [0, 1]".to_string()),
    }
}

#[derive(clap::Args)]
struct QueriesArgs {
    /// The map: MovingAI .map or matrix text.
    map: String,
    /// Pairs to write.
    #[arg(long, value_name = "N", default_value_t = 100)]
    n: u32,
    /// Seed of the pair draws.
    #[arg(long, value_name = "N", default_value_t = 1)]
    seed: u64,
    #[command(flatten)]
    rule: RuleArg,
}

/// `--from` and `--to`. Hyphen values are taken so that `-1,0` is reported as outside
/// the map rather than as an unknown flag.
#[derive(clap::Args)]
struct Endpoints {
    /// Start cell.
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true, value_parser = parse_xy)]
    from: (i64, i64),
    /// Goal cell.
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true, value_parser = parse_xy)]
    to: (i64, i64),
}

impl Endpoints {
    fn cells(&self, grid: &Grid) -> Result<(u32, u32), Fail> {
        let cell = |what, (x, y)| grid.check_endpoint(what, x, y).map_err(Fail::from);
        Ok((cell("start", self.from)?, cell("goal", self.to)?))
    }
}

fn parse_xy(s: &str) -> Result<(i64, i64), String> {
    s.split_once(',')
        .and_then(|(x, y)| Some((x.trim().parse().ok()?, y.trim().parse().ok()?)))
        .ok_or_else(|| "must be X,Y with integer X and Y".to_string())
}

#[derive(clap::Args)]
struct PathArgs {
    /// The map: MovingAI .map or matrix text.
    map: String,
    #[command(flatten)]
    ends: Endpoints,
    /// The exact searches, the classic colony (aco) or JPIACO.
    #[arg(long, value_enum, default_value_t = PathAlgo::Exact(Exact::Jps))]
    algo: PathAlgo,
    #[command(flatten)]
    rule: RuleArg,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    /// Also give the any-angle smoothed path: straight shortcuts between path cells in
    /// line of sight under the rule (waypoints at cell centres).
    #[arg(long)]
    smooth: bool,
    #[command(flatten)]
    colony: ColonyArgs,
}

/// `path --algo`: an exact search by its name ([`Exact::ALL`]) or one of the colonies.
#[derive(Clone, Copy, PartialEq, Eq)]
enum PathAlgo {
    Exact(Exact),
    /// The classic colony.
    Aco,
    /// JPIACO.
    Jpiaco,
}

impl ValueEnum for PathAlgo {
    fn value_variants<'a>() -> &'a [Self] {
        static ALL: OnceLock<Vec<PathAlgo>> = OnceLock::new();
        ALL.get_or_init(|| {
            let exact = Exact::ALL.into_iter().map(PathAlgo::Exact);
            exact.chain([PathAlgo::Aco, PathAlgo::Jpiaco]).collect()
        })
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.name()).help(match self {
            PathAlgo::Exact(e) => e.summary(),
            PathAlgo::Aco => "The classic colony",
            PathAlgo::Jpiaco => "JPIACO",
        }))
    }
}

impl PathAlgo {
    fn name(self) -> &'static str {
        match self {
            PathAlgo::Exact(e) => e.name(),
            PathAlgo::Aco => "aco",
            PathAlgo::Jpiaco => "jpiaco",
        }
    }

    /// The exact search this is, if it is one.
    fn exact(self) -> Option<Exact> {
        match self {
            PathAlgo::Exact(e) => Some(e),
            PathAlgo::Aco | PathAlgo::Jpiaco => None,
        }
    }
}

#[derive(clap::Args)]
struct CompareArgs {
    /// The map: MovingAI .map or matrix text.
    map: String,
    #[command(flatten)]
    ends: Endpoints,
    #[command(flatten)]
    rule: RuleArg,
    /// Runs per row (seeds 1..=N).
    #[arg(long, value_name = "N", default_value_t = 20,
          value_parser = clap::value_parser!(u32).range(range_i64(COMPARE_SEEDS)))]
    seeds: u32,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Also write every row's mean best-so-far length per iteration to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    curve: Option<String>,
    /// Only these variants, one row each, in the order classic, paper, jpiaco, oracle,
    /// custom (the page's variants view and its Table 2): a switch preset by its name, or
    /// `custom`, the switches and parameters given here (named by how they differ from the
    /// defaults); default: the Table 2 rows.
    #[arg(long, value_delimiter = ',', value_name = "PRESET,...")]
    variants: Vec<String>,
    #[command(flatten)]
    timings: TimingsArg,
    #[command(flatten)]
    colony: ColonyArgs,
}

#[derive(clap::Args)]
struct DynamicArgs {
    /// The map: MovingAI .map or matrix text.
    map: String,
    #[command(flatten)]
    ends: Endpoints,
    /// The change script.
    #[arg(long, value_name = "FILE")]
    events: String,
    #[command(flatten)]
    rule: RuleArg,
    /// Runs per colony (seeds 1..=N).
    #[arg(long, value_name = "N", default_value_t = 10,
          value_parser = clap::value_parser!(u32).range(range_i64(COMPARE_SEEDS)))]
    seeds: u32,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    colony: ColonyArgs,
}

#[derive(clap::Args)]
struct RunArgs {
    /// The map: MovingAI .map or matrix text.
    map: String,
    #[command(flatten)]
    ends: Endpoints,
    /// A change script (as `jpiaco dynamic` reads it), applied during the run.
    #[arg(long, value_name = "FILE")]
    events: Option<String>,
    /// Where to write the run report (JSON).
    #[arg(long, value_name = "FILE.json")]
    report: String,
    /// Runs only the first N of the run's `--iters` iterations (the schedules keep their
    /// length): the share of a long run a benchmark times; the report covers those N.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    stop_after: Option<u32>,
    #[command(flatten)]
    rule: RuleArg,
    /// Print JSON instead of a summary.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    colony: ColonyArgs,
}

#[derive(clap::Args)]
struct ReplayArgs {
    /// The run report (JSON).
    report: String,
    /// Print JSON instead of a sentence.
    #[arg(long)]
    json: bool,
}

/// The lists are fully qualified `Vec`s: to clap that is one value holding the whole
/// comma-separated list (`--sides 20,50`), not a flag that repeats.
#[derive(clap::Args)]
struct SuiteArgs {
    /// Sides of the generated maps, comma-separated.
    #[arg(long, value_name = "N,..", default_value = "20,50,100,256,512",
          value_parser = parse_sides)]
    sides: ::std::vec::Vec<u32>,
    /// Runs per colony and map (seeds 1..=N).
    #[arg(long, value_name = "N", default_value_t = 10,
          value_parser = clap::value_parser!(u32).range(range_i64(SUITE_SEEDS)))]
    seeds: u32,
    /// Movement rules, comma-separated (strict, cut, 4, one).
    #[arg(long, value_name = "RULE,..", default_value = "strict,cut", value_parser = parse_rules)]
    rules: ::std::vec::Vec<Rule>,
    /// Only these maps (KIND_SIDE such as blocks_256, or arena, losttemple), comma-separated.
    #[arg(long, value_name = "NAME,..", value_parser = parse_names)]
    maps: Option<::std::vec::Vec<String>>,
    /// Leave out the MovingAI maps.
    #[arg(long)]
    no_movingai: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Exit 1 when a row misses its targets.
    #[arg(long)]
    check: bool,
    /// Run the ablation instead: JPIACO with each switch the defaults turn on switched off
    /// in turn, with JPS seeding on and off, summed over the maps.
    #[arg(long, conflicts_with = "check")]
    ablate: bool,
    /// Run only shard K of N (1 <= K <= N): the rows (map and rule, in table order) whose
    /// index i has i % N = K - 1. Prints a shard file (JSON, whatever --json says) for
    /// `jpiaco suite merge`.
    #[arg(long, value_name = "K/N", value_parser = suite::Shard::parse)]
    shard: Option<suite::Shard>,
    #[command(flatten)]
    timings: TimingsArg,
    #[command(flatten)]
    colony: ColonyArgs,
    #[command(subcommand)]
    merge: Option<SuiteCmd>,
}

/// `suite`'s subcommand.
#[derive(Subcommand)]
enum SuiteCmd {
    /// Merges the shard files of one `jpiaco suite ... --shard K/N` command line (every K of
    /// 1..=N once) and prints what the whole run prints: its table, or with --json its JSON.
    #[command(args_override_self = true)]
    Merge(MergeArgs),
}

#[derive(clap::Args)]
struct MergeArgs {
    /// The shard files, in any order.
    #[arg(value_name = "SHARD.json", required = true)]
    files: Vec<String>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Exit 1 when a row misses its targets (the suite's shards, not the ablation's).
    #[arg(long)]
    check: bool,
    #[command(flatten)]
    timings: TimingsArg,
}

fn list(s: &str) -> impl Iterator<Item = &str> {
    s.split(',').map(str::trim)
}

fn parse_sides(s: &str) -> Result<Vec<u32>, String> {
    list(s)
        .map(|side| match side.parse::<u32>() {
            Ok(v) if SUITE_SIDES.contains(&v) => Ok(v),
            _ => Err(format!(
                "must be a comma-separated list of integers in {}..={}, got {side:?}",
                SUITE_SIDES.start(),
                SUITE_SIDES.end()
            )),
        })
        .collect()
}

fn parse_rules(s: &str) -> Result<Vec<Rule>, String> {
    list(s).map(Rule::parse).collect()
}

fn parse_names(s: &str) -> Result<Vec<String>, String> {
    Ok(list(s).map(String::from).collect())
}

/// Exit codes beside success (2 is also clap's, for a usage error).
const EXIT_NO_PATH: u8 = 1;
const EXIT_BAD_INPUT: u8 = 2;
/// `replay`: the report did not reproduce.
const EXIT_DIFFERS: u8 = 1;

/// A failure after parsing, and its exit code.
enum Fail {
    NoPath(String),
    BadInput(String),
    /// `replay`: the run came out otherwise than its report; `lesson check`: a claim held
    /// on too few seeds (exit 1).
    Differs(String),
}

impl From<jpiaco::Error> for Fail {
    fn from(e: jpiaco::Error) -> Fail {
        match e {
            jpiaco::Error::Unreachable { .. } => Fail::NoPath(e.to_string()),
            _ => Fail::BadInput(e.to_string()),
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Cmd::Scen(a) => cmd_scen(a),
        Cmd::Gen(a) => cmd_gen(a),
        Cmd::Queries(a) => cmd_queries(a),
        Cmd::Path(a) => cmd_path(a),
        Cmd::Compare(a) => cmd_compare(a),
        Cmd::Suite(a) => cmd_suite(a),
        Cmd::Dynamic(a) => cmd_dynamic(a),
        Cmd::Run(a) => cmd_run(a),
        Cmd::Replay(a) => cmd_replay(a),
        Cmd::Lesson(c) => lesson::cmd_lesson(c),
        Cmd::Params => Ok(jpiaco::colony::params::markdown_table()),
    };
    match result {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(Fail::NoPath(msg)) => {
            eprintln!("jpiaco: {msg}");
            ExitCode::from(EXIT_NO_PATH)
        }
        Err(Fail::Differs(msg)) => {
            eprintln!("jpiaco: {msg}");
            ExitCode::from(EXIT_DIFFERS)
        }
        Err(Fail::BadInput(msg)) => {
            eprintln!("jpiaco: {msg}");
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}

fn read_text(path: &str) -> Result<String, Fail> {
    std::fs::read_to_string(path).map_err(|e| Fail::BadInput(format!("cannot read {path}: {e}")))
}

fn load_map(path: &str) -> Result<Grid, Fail> {
    parse_map(&read_text(path)?).map_err(|e| Fail::BadInput(format!("{path}: {e}")))
}

fn cmd_scen(a: ScenArgs) -> Result<String, Fail> {
    let grid = load_map(&a.map)?;
    let rows =
        parse_scen(&read_text(&a.scen)?).map_err(|e| Fail::BadInput(format!("{}: {e}", a.scen)))?;
    let mut sums = Vec::new();
    // The landmarks and the jump table are built once, for every search and pass.
    let mut run = ScenarioRun::new(&grid, &rows, a.rule.rule, a.landmarks as usize)
        .map_err(Fail::BadInput)?;
    for search in a.algo.searches() {
        // The median pass (by time) of `repeat` passes over all rows.
        let mut passes: Vec<_> = (0..a.repeat).map(|_| run.run(search)).collect();
        passes.sort_by(|x, y| x.us_per_query.total_cmp(&y.us_per_query));
        sums.push(passes.swap_remove(passes.len() / 2));
    }
    Ok(if a.json {
        json_line(&report::ScenJson {
            map: &a.map,
            rule: a.rule.rule.name(),
            landmarks: sums.first().map_or(0, |s| s.landmarks),
            rows: rows.len(),
            algorithms: sums.iter().map(Into::into).collect(),
        })
    } else {
        report::scen_text(&a.map, &grid, rows.len(), a.rule.rule, &sums)
    })
}

fn cmd_path(a: PathArgs) -> Result<String, Fail> {
    let grid = load_map(&a.map)?;
    let (start, goal) = a.ends.cells(&grid)?;
    let rule = a.rule.rule;
    let (found, path, metrics, work) = match a.algo.exact() {
        Some(exact) => {
            let table =
                (exact.under(&grid, rule).needs_table()).then(|| JumpTable::build(&grid, rule));
            let r: SearchResult = exact.run(
                &mut Searcher::new(),
                &grid,
                table.as_ref(),
                start,
                goal,
                rule,
            );
            let work = Work::Search {
                expanded: r.expanded,
                generated: r.generated.len(),
                jump_points: report::xy(&grid, &r.jump_points),
            };
            (r.found, r.path, r.metrics, work)
        }
        None => {
            let base = if a.algo == PathAlgo::Aco {
                Params::classic()
            } else {
                Params::default()
            };
            let p = a.colony.params(base, rule).map_err(Fail::BadInput)?;
            let iterations = p.iterations;
            let mut colony = Colony::new(grid.clone(), start, goal, p)?;
            colony.step_many(iterations);
            let work = Work::Colony {
                iterations,
                stabilized_at: colony.stabilized_at(),
                optimal: colony.jps().length,
            };
            let best = colony.best_metrics();
            (
                best.is_some(),
                colony.best_path().to_vec(),
                best.unwrap_or_default(),
                work,
            )
        }
    };
    // The search that ran: a jump point search under `4` or `one` runs as A*.
    let algo = a
        .algo
        .exact()
        .map_or(a.algo.name(), |e| e.under(&grid, rule).name());
    if !found {
        let why = match a.algo.exact() {
            Some(_) => format!(
                "{} under rule {rule}",
                jpiaco::Error::Unreachable { start, goal }
            ),
            None => {
                "no ant reached the goal; try more iterations or --dead-end backtrack".to_string()
            }
        };
        if a.json {
            print!(
                "{}",
                json_line(&report::PathJson {
                    found: false,
                    algo,
                    rule: rule.name(),
                    result: None,
                })
            );
        }
        return Err(Fail::NoPath(why));
    }
    let smoothed = a.smooth.then(|| {
        let waypoints = jpiaco::search::smooth::smooth(&grid, &path, rule);
        report::SmoothedJson {
            length: jpiaco::search::smooth::waypoint_length(&grid, &waypoints),
            waypoints: report::xy(&grid, &waypoints),
        }
    });
    Ok(if a.json {
        let mut result = report::FoundPath::new(&grid, &path, &metrics, work);
        result.smoothed = smoothed;
        json_line(&report::PathJson {
            found: true,
            algo,
            rule: rule.name(),
            result: Some(result),
        })
    } else {
        let mut out = report::path_text(algo, rule, &grid, &path, &metrics);
        if let Some(s) = smoothed {
            let pts: Vec<String> = s
                .waypoints
                .iter()
                .map(|[x, y]| format!("({x},{y})"))
                .collect();
            out += &format!(
                "smoothed length {:.4}, waypoints (cell centres): {}\n",
                s.length,
                pts.join(" ")
            );
        }
        out
    })
}

fn cmd_gen(a: GenArgs) -> Result<String, Fail> {
    let (w, h) = a.size;
    let mut grid = match a.kind {
        GenKind::Random => generate::random_obstacles(w, h, a.density, a.seed),
        GenKind::Blocks => generate::blocks(w, h, a.density, a.seed),
        GenKind::Rooms => generate::rooms(w, h, a.room, generate::ROOM_EXTRA_DOORS, a.seed),
        GenKind::Maze => generate::maze(w, h, a.seed),
        GenKind::Mud => generate::mud(w, h, a.seed),
        GenKind::River => generate::river(w, h, a.seed),
    }
    .map_err(|e| Fail::BadInput(e.to_string()))?;
    if !grid.uniform() && a.format == MapFormat::MovingAi {
        return Err(Fail::BadInput(
            "this map has terrain costs, which the MovingAI .map form cannot carry; use --format matrix".into(),
        ));
    }
    if a.connect {
        let (s, g, carved) = generate::connect_corners(&mut grid);
        eprintln!(
            "jpiaco: unblocked {carved} walls to join ({},{}) and ({},{})",
            s.0, s.1, g.0, g.1
        );
    }
    Ok(write_map(&grid, a.format))
}

fn cmd_queries(a: QueriesArgs) -> Result<String, Fail> {
    let grid = load_map(&a.map)?;
    let rows = random_scenarios(&grid, &a.map, a.n, a.seed, a.rule.rule)
        .map_err(|e| Fail::NoPath(format!("{}: {e}", a.map)))?;
    Ok(write_scen(&rows))
}

/// What `compare` and `dynamic` start from: the map, start and goal cells, and the base
/// parameters; an unreachable goal is refused before any colony work.
fn experiment_inputs(
    map: &str,
    ends: &Endpoints,
    rule: Rule,
    colony: &ColonyArgs,
) -> Result<(Grid, u32, u32, Params), Fail> {
    let grid = load_map(map)?;
    let (start, goal) = ends.cells(&grid)?;
    let base = colony
        .params(Params::default(), rule)
        .map_err(Fail::BadInput)?;
    if !Searcher::new().jps(&grid, start, goal, rule).found {
        return Err(Fail::from(jpiaco::Error::Unreachable { start, goal }));
    }
    Ok((grid, start, goal, base))
}

/// The rows of `compare` on `base`: `--variants` as named, else the Table 2 rows.
fn compare_rows(names: &[String], base: &Params) -> Result<Vec<Variant>, Fail> {
    if names.is_empty() {
        Ok(table2_variants(base))
    } else {
        preset_variants(names, base).map_err(|m| Fail::BadInput(format!("--variants: {m}")))
    }
}

fn cmd_compare(a: CompareArgs) -> Result<String, Fail> {
    let rule = a.rule.rule;
    let (grid, start, goal, base) = experiment_inputs(&a.map, &a.ends, rule, &a.colony)?;
    let variants = compare_rows(&a.variants, &base)?;
    // A flag no row takes (a switch, which the rows set themselves) is refused, not
    // silently dropped: the rows it would change are the custom variant's.
    for field in a.colony.given() {
        let without = a
            .colony
            .without(field)
            .params(Params::default(), rule)
            .map_err(Fail::BadInput)?;
        let same = compare_rows(&a.variants, &without)?
            .iter()
            .zip(&variants)
            .all(|(x, y)| x.params == y.params);
        if same {
            return Err(Fail::BadInput(format!(
                "{}: compare sets the switches of its rows{}, so this changes no row; for a row \
                 with the switches and parameters given, add the custom variant: --variants {CUSTOM} \
                 (beside presets: --variants jpiaco,{CUSTOM})",
                ColonyArgs::flag(field),
                if a.variants.is_empty() { " (the Table 2 rows)" } else { " (each preset's)" },
            )));
        }
    }
    let report = compare(&grid, start, goal, &variants, a.seeds)?;
    if let Some(path) = &a.curve {
        std::fs::write(path, report::curve_csv(&report))
            .map_err(|e| Fail::BadInput(format!("cannot write {path}: {e}")))?;
    }
    let timings = a.timings.timings();
    Ok(if a.json {
        json_line(&report::CompareJson::new(&report, rule, timings))
    } else {
        report::compare_text(&report, rule, &a.map, timings)
    })
}

fn cmd_dynamic(a: DynamicArgs) -> Result<String, Fail> {
    let (grid, start, goal, base) = experiment_inputs(&a.map, &a.ends, a.rule.rule, &a.colony)?;
    let events = parse_events(&read_text(&a.events)?)
        .map_err(|e| Fail::BadInput(format!("{}: {e}", a.events)))?;
    let reports = dynamic::replay(
        &grid,
        grid.coords(start),
        grid.coords(goal),
        &events,
        &base,
        a.seeds,
        default_threads(),
    )
    .map_err(|e| Fail::BadInput(e.to_string()))?;
    Ok(if a.json {
        json_line(&report::DynamicJson::new(&reports))
    } else {
        report::dynamic_text(&reports, &a.map, a.seeds)
    })
}

fn cmd_suite(a: SuiteArgs) -> Result<String, Fail> {
    if let Some(SuiteCmd::Merge(m)) = a.merge {
        return cmd_suite_merge(m);
    }
    let base = a
        .colony
        .params(Params::default(), Rule::Strict)
        .map_err(Fail::BadInput)?;
    let mut maps = suite::maps(&a.sides, !a.no_movingai);
    if let Some(names) = &a.maps {
        maps.retain(|m| names.contains(&m.name));
        if maps.is_empty() {
            return Err(Fail::BadInput(format!(
                "--maps {:?} names no suite map; {}",
                names.join(","),
                suite::map_names_help()
            )));
        }
    }
    let seeds = a.seeds;
    let threads = default_threads();
    let timings = a.timings.timings();
    let shard = a.shard.unwrap_or(suite::Shard::WHOLE);
    let total_rows = maps.len() * a.rules.len();
    let shard_args = || shard::RunArgs::new(&maps, &a.rules, seeds, &base);
    if a.ablate {
        let (colonies, rows) =
            suite::ablate_shard(&maps, &a.rules, &base, seeds, threads, shard, |c, r| {
                eprintln!("{}", report::ablation_progress(c, r))
            })?;
        if a.shard.is_some() {
            return Ok(json_pretty(&shard::ShardFile::ablation(
                shard,
                shard_args(),
                total_rows,
                timings,
                &rows,
            )));
        }
        let rows: Vec<_> = rows.into_iter().map(|(_, r)| r).collect();
        return Ok(ablation_output(
            &colonies,
            &rows,
            seeds,
            base.iterations,
            a.json,
            timings,
        ));
    }
    if !a.json || a.shard.is_some() {
        eprintln!(
            "suite: {} maps x {} rules x {seeds} seeds x {} colonies, {} iterations, {threads} threads{}",
            maps.len(),
            a.rules.len(),
            jpiaco::experiment::suite_variants(&base).len(),
            base.iterations,
            a.shard.map_or(String::new(), |s| format!(", shard {s} of the {total_rows} rows"))
        );
    }
    let rows = suite::run_shard(&maps, &a.rules, &base, seeds, threads, shard, |r| {
        eprintln!("{}", report::suite_progress(r))
    })?;
    if a.shard.is_some() {
        let out = json_pretty(&shard::ShardFile::suite(
            shard,
            shard_args(),
            total_rows,
            timings,
            &rows,
        ));
        let rows: Vec<_> = rows.into_iter().map(|(_, r)| r).collect();
        return checked(out, &rows, a.check);
    }
    let rows: Vec<_> = rows.into_iter().map(|(_, r)| r).collect();
    let out = suite_output(&rows, seeds, base.iterations, a.json, timings);
    checked(out, &rows, a.check)
}

/// What `suite` prints for its rows: the table, or the JSON.
fn suite_output(
    rows: &[suite::SuiteRow],
    seeds: u32,
    iterations: u32,
    json: bool,
    timings: Timings,
) -> String {
    if json {
        json_pretty(&report::SuiteJson::new(rows, seeds, iterations, timings))
    } else {
        report::suite_text(rows, seeds, timings)
    }
}

/// What `suite --ablate` prints for its rows: the summary table, or the JSON.
fn ablation_output(
    colonies: &[jpiaco::experiment::Ablation],
    rows: &[suite::AblationRow],
    seeds: u32,
    iterations: u32,
    json: bool,
    timings: Timings,
) -> String {
    if json {
        json_pretty(&report::AblationJson::new(
            colonies, rows, seeds, iterations, timings,
        ))
    } else {
        report::ablation_text(colonies, rows, seeds, timings)
    }
}

/// `out`, or with `--check` and rows that miss their targets, `out` printed and exit 1.
fn checked(out: String, rows: &[suite::SuiteRow], check: bool) -> Result<String, Fail> {
    let missed = rows.iter().filter(|r| !r.misses.is_empty()).count();
    if check && missed > 0 {
        print!("{out}");
        return Err(Fail::NoPath(format!(
            "{missed} suite rows miss their targets"
        )));
    }
    Ok(out)
}

fn cmd_suite_merge(a: MergeArgs) -> Result<String, Fail> {
    let files = a
        .files
        .iter()
        .map(|p| Ok((p.clone(), read_text(p)?)))
        .collect::<Result<Vec<_>, Fail>>()?;
    match shard::merge(&files, a.timings.timings()).map_err(Fail::BadInput)? {
        shard::Merged::Suite {
            rows,
            seeds,
            iterations,
            timings,
        } => checked(
            suite_output(&rows, seeds, iterations, a.json, timings),
            &rows,
            a.check,
        ),
        shard::Merged::Ablation { .. } if a.check => Err(Fail::BadInput(
            "--check: these are shards of the ablation, which has no targets to check; \
             --check takes the suite's shards"
                .into(),
        )),
        shard::Merged::Ablation {
            colonies,
            rows,
            seeds,
            iterations,
            timings,
        } => Ok(ablation_output(
            &colonies, &rows, seeds, iterations, a.json, timings,
        )),
    }
}

fn cmd_run(a: RunArgs) -> Result<String, Fail> {
    let (grid, start, goal, base) = experiment_inputs(&a.map, &a.ends, a.rule.rule, &a.colony)?;
    let events = match &a.events {
        Some(path) => {
            parse_events(&read_text(path)?).map_err(|e| Fail::BadInput(format!("{path}: {e}")))?
        }
        None => Vec::new(),
    };
    let mut p = Session::from_grid(grid, base);
    p.set_boards(Boards::Comparison);
    let (s, g) = (p.grid().coords(start), p.grid().coords(goal));
    p.set_start(s.0, s.1)?;
    p.set_goal(g.0, g.1)?;
    p.reset()?;
    let iterations = match a.stop_after {
        Some(n) if n > p.params().iterations => {
            return Err(Fail::BadInput(format!(
            "--stop-after {n} is past the run's last iteration: it must be at most --iters ({})",
            p.params().iterations
        )))
        }
        Some(n) => n,
        None => p.params().iterations,
    };
    p.run_script(&events, iterations)
        .map_err(|e| match e.error {
            jpiaco::Error::Unreachable { .. } => Fail::NoPath(format!("events {e}")),
            _ => Fail::BadInput(format!("events {e}")),
        })?;
    let report = p.run_report()?;
    std::fs::write(&a.report, report.to_json())
        .map_err(|e| Fail::BadInput(format!("cannot write {}: {e}", a.report)))?;
    let summary = report::RunJson::new(&a.report, &report);
    Ok(if a.json {
        json_line(&summary)
    } else {
        summary.text()
    })
}

fn cmd_replay(a: ReplayArgs) -> Result<String, Fail> {
    // Refused before reading, so a huge file is not read whole first.
    let size = std::fs::metadata(&a.report)
        .map_err(|e| Fail::BadInput(format!("cannot read {}: {e}", a.report)))?
        .len();
    if size > MAX_REPORT_BYTES as u64 {
        return Err(Fail::BadInput(format!(
            "{}: {:.1} MB; the largest run report accepted is {} MB",
            a.report,
            size as f64 / 1048576.0,
            MAX_REPORT_BYTES / 1048576
        )));
    }
    let bad = |e: jpiaco::Error| Fail::BadInput(format!("{}: {e}", a.report));
    let report = RunReport::parse(&read_text(&a.report)?).map_err(bad)?;
    let (_, difference) = report.verify().map_err(bad)?;
    let check = report::ReplayJson {
        report: &a.report,
        iterations: report.iterations.len(),
        events: report.events.len(),
        reproduced: difference.is_none(),
        difference: difference.clone(),
    };
    match difference {
        Some(d) if !a.json => Err(Fail::Differs(format!(
            "{}: the run differs from its report: {d}",
            a.report
        ))),
        Some(_) => {
            print!("{}", json_line(&check));
            Err(Fail::Differs(format!(
                "{}: the run differs from its report",
                a.report
            )))
        }
        None if a.json => Ok(json_line(&check)),
        None => Ok(format!(
            "{}: reproduced exactly ({} iterations, {} changes of the map during the run)\n",
            a.report, check.iterations, check.events
        )),
    }
}
