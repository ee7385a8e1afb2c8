//! The command line's shape: the clap types of `jpiaco` and its subcommands.
//!
//! With them the bounds of the flags that set how much work a command does, and the value
//! parsers of the flags clap cannot parse alone.

use std::ops::RangeInclusive;
use std::sync::OnceLock;

use clap::builder::PossibleValue;
use clap::{Parser, Subcommand, ValueEnum};
use jpiaco::experiment::suite;
use jpiaco::formats::map::MapFormat;
use jpiaco::formats::ros::Unknown;
use jpiaco::grid::generate;
use jpiaco::grid::{Grid, Rule};
use jpiaco::search::Exact;

use crate::colony_opts::ColonyArgs;
use crate::lesson;
use crate::report::Timings;
use crate::Fail;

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
pub(crate) struct Cli {
    #[command(subcommand)]
    pub(crate) command: Cmd,
    /// What the unknown cells of a ROS map (MAP.yaml) are: walls or free.
    #[arg(long, global = true, value_name = "blocked|free", default_value = "blocked", value_parser = Unknown::parse)]
    pub(crate) unknown: Unknown,
}

/// Every subcommand sets `args_override_self`: a flag given twice takes its last value,
/// as the first, hand-written parser did (clap would refuse it).
#[derive(Subcommand)]
pub(crate) enum Cmd {
    /// Runs a MovingAI .scen with JPS and/or A*, against each row's optimal length.
    #[command(args_override_self = true)]
    Scen(ScenArgs),
    /// Writes a generated map (random obstacles, rooms or a maze).
    #[command(args_override_self = true)]
    Gen(GenArgs),
    /// Writes a .scen of connected random start/goal pairs with Dijkstra lengths.
    #[command(args_override_self = true)]
    Queries(QueriesArgs),
    /// Write a map in another form: a ROS map (OUT.yaml, with OUT.pgm beside it), MovingAI
    /// (OUT.map) or matrix text (any other name).
    #[command(args_override_self = true)]
    Convert(ConvertArgs),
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
pub(crate) const SCEN_REPEATS: RangeInclusive<u32> = 1..=1000;
pub(crate) const COMPARE_SEEDS: RangeInclusive<u32> = 1..=10_000;
pub(crate) const SUITE_SEEDS: RangeInclusive<u32> = 1..=1000;
/// Sides of the suite's generated maps.
pub(crate) const SUITE_SIDES: RangeInclusive<u32> = 4..=2048;

/// clap's ranged integer parsers take `i64` bounds.
pub(crate) const fn range_i64(r: RangeInclusive<u32>) -> RangeInclusive<i64> {
    *r.start() as i64..=*r.end() as i64
}

/// `--rule`, shared by the subcommands that plan under one rule.
#[derive(clap::Args)]
pub(crate) struct RuleArg {
    /// Movement rule: strict (diagonals only past two free corners), cut (past any corner),
    /// 4 (no diagonals) or one (past at most one blocked corner).
    #[arg(long, default_value = "strict", value_parser = Rule::parse)]
    pub(crate) rule: Rule,
}

/// `--no-timings` of the experiments.
#[derive(clap::Args)]
pub(crate) struct TimingsArg {
    /// Print wall-clock fields (ms_per_iter) as null (JSON) or - (text), so that runs
    /// compare byte for byte.
    #[arg(long)]
    pub(crate) no_timings: bool,
}

impl TimingsArg {
    pub(crate) fn timings(&self) -> Timings {
        if self.no_timings {
            Timings::Hidden
        } else {
            Timings::Shown
        }
    }
}

#[derive(clap::Args)]
pub(crate) struct ScenArgs {
    /// The map the scenarios are on: MovingAI .map or matrix text.
    pub(crate) map: String,
    /// The MovingAI .scen file.
    pub(crate) scen: String,
    /// The searches to run.
    #[arg(long, value_enum, default_value_t = ScenAlgo::Both)]
    pub(crate) algo: ScenAlgo,
    #[command(flatten)]
    pub(crate) rule: RuleArg,
    /// Passes over all rows; the median one (by time) is reported.
    #[arg(long, value_name = "R", default_value_t = 1,
          value_parser = clap::value_parser!(u32).range(range_i64(SCEN_REPEATS)))]
    pub(crate) repeat: u32,
    /// Landmarks (ALT) that bound every search's heuristic, built before the queries
    /// (their time is in "prep ms"); 0: octile distance alone. Every length stays exact.
    #[arg(long, value_name = "K", default_value_t = 0,
          value_parser = clap::value_parser!(u32).range(0..=jpiaco::search::landmarks::MAX_LANDMARKS as i64))]
    pub(crate) landmarks: u32,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub(crate) json: bool,
}

/// `scen --algo`: one exact search by its name ([`Exact::ALL`]), `both` or `all`.
#[derive(Clone, Copy)]
pub(crate) enum ScenAlgo {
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
    pub(crate) fn searches(self) -> Vec<Exact> {
        match self {
            ScenAlgo::One(e) => vec![e],
            ScenAlgo::Both => vec![Exact::Jps, Exact::Astar],
            ScenAlgo::All => Exact::ALL.to_vec(),
        }
    }
}

#[derive(clap::Args)]
pub(crate) struct GenArgs {
    /// The kind of map.
    #[arg(value_enum)]
    pub(crate) kind: GenKind,
    /// Width and height in cells.
    #[arg(long, value_name = "WxH", default_value = "64x64", value_parser = parse_size)]
    pub(crate) size: (u32, u32),
    /// Share of blocked cells (random and blocks maps).
    #[arg(long, value_name = "D", default_value_t = 0.2, value_parser = parse_share)]
    pub(crate) density: f64,
    /// Side of a room in cells (rooms maps).
    #[arg(long, value_name = "N", default_value_t = generate::ROOM_SIDE)]
    pub(crate) room: u32,
    /// Seed of the map's random stream.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub(crate) seed: u64,
    /// Output format: movingai (.map) or matrix (rows of 0 and 1; digits 2 to 9 are costs).
    #[arg(long, default_value = "movingai", value_parser = MapFormat::parse)]
    pub(crate) format: MapFormat,
    /// Join the free cells nearest the top-left and bottom-right corners by unblocking the
    /// fewest walls, as the page's presets do (the count goes to stderr).
    #[arg(long)]
    pub(crate) connect: bool,
}

#[derive(Clone, Copy, ValueEnum)]
pub(crate) enum GenKind {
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

pub(crate) fn parse_size(s: &str) -> Result<(u32, u32), String> {
    s.split_once('x')
        .and_then(|(w, h)| Some((w.parse().ok()?, h.parse().ok()?)))
        .ok_or_else(|| "must be WxH, e.g. 64x64".to_string())
}

pub(crate) fn parse_share(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (0.0..=1.0).contains(&v) => Ok(v),
        _ => Err("must be a number in [0, 1]".to_string()),
    }
}

#[derive(clap::Args)]
pub(crate) struct ConvertArgs {
    /// The map to read: MovingAI .map, matrix text or a ROS map's YAML.
    pub(crate) map: String,
    /// The file to write; its ending picks the form (.yaml/.yml, .map, anything else matrix).
    pub(crate) out: String,
    /// Metres per cell of a ROS map written [default: the input's, or 0.05]
    #[arg(long, value_name = "M")]
    pub(crate) resolution: Option<f64>,
    /// The pose of the image's bottom-left pixel, `x,y,yaw` in metres and radians
    /// [default: the input's, or 0,0,0]
    #[arg(long, value_name = "X,Y,YAW", allow_hyphen_values = true, value_parser = parse_pose)]
    pub(crate) origin: Option<[f64; 3]>,
}

pub(crate) fn parse_pose(s: &str) -> Result<[f64; 3], String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| "must be X,Y,YAW, three numbers".to_string())?;
    match v[..] {
        [x, y, yaw] if v.iter().all(|p| p.is_finite()) => Ok([x, y, yaw]),
        _ => Err("must be X,Y,YAW, three finite numbers".to_string()),
    }
}

#[derive(clap::Args)]
pub(crate) struct QueriesArgs {
    /// The map: MovingAI .map or matrix text.
    pub(crate) map: String,
    /// Pairs to write.
    #[arg(long, value_name = "N", default_value_t = 100)]
    pub(crate) n: u32,
    /// Seed of the pair draws.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub(crate) seed: u64,
    #[command(flatten)]
    pub(crate) rule: RuleArg,
}

/// `--from` and `--to`. Hyphen values are taken so that `-1,0` is reported as outside
/// the map rather than as an unknown flag.
#[derive(clap::Args)]
pub(crate) struct Endpoints {
    /// Start cell.
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true, value_parser = parse_xy)]
    pub(crate) from: (i64, i64),
    /// Goal cell.
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true, value_parser = parse_xy)]
    pub(crate) to: (i64, i64),
}

impl Endpoints {
    pub(crate) fn cells(&self, grid: &Grid) -> Result<(u32, u32), Fail> {
        let cell = |what, (x, y)| grid.check_endpoint(what, x, y).map_err(Fail::from);
        Ok((cell("start", self.from)?, cell("goal", self.to)?))
    }
}

pub(crate) fn parse_xy(s: &str) -> Result<(i64, i64), String> {
    s.split_once(',')
        .and_then(|(x, y)| Some((x.trim().parse().ok()?, y.trim().parse().ok()?)))
        .ok_or_else(|| "must be X,Y with integer X and Y".to_string())
}

#[derive(clap::Args)]
pub(crate) struct PathArgs {
    /// The map: MovingAI .map or matrix text.
    pub(crate) map: String,
    #[command(flatten)]
    pub(crate) ends: Endpoints,
    /// The exact searches, the classic colony (aco) or JPIACO.
    #[arg(long, value_enum, default_value_t = PathAlgo::Exact(Exact::Jps))]
    pub(crate) algo: PathAlgo,
    #[command(flatten)]
    pub(crate) rule: RuleArg,
    /// Print JSON instead of text.
    #[arg(long)]
    pub(crate) json: bool,
    /// Also give the any-angle smoothed path: straight shortcuts between path cells in
    /// line of sight under the rule (waypoints at cell centres).
    #[arg(long)]
    pub(crate) smooth: bool,
    #[command(flatten)]
    pub(crate) colony: ColonyArgs,
}

/// `path --algo`: an exact search by its name ([`Exact::ALL`]) or one of the colonies.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum PathAlgo {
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
    pub(crate) fn name(self) -> &'static str {
        match self {
            PathAlgo::Exact(e) => e.name(),
            PathAlgo::Aco => "aco",
            PathAlgo::Jpiaco => "jpiaco",
        }
    }

    /// The exact search this is, if it is one.
    pub(crate) fn exact(self) -> Option<Exact> {
        match self {
            PathAlgo::Exact(e) => Some(e),
            PathAlgo::Aco | PathAlgo::Jpiaco => None,
        }
    }
}

#[derive(clap::Args)]
pub(crate) struct CompareArgs {
    /// The map: MovingAI .map or matrix text.
    pub(crate) map: String,
    #[command(flatten)]
    pub(crate) ends: Endpoints,
    #[command(flatten)]
    pub(crate) rule: RuleArg,
    /// Runs per row (seeds 1..=N).
    #[arg(long, value_name = "N", default_value_t = 20,
          value_parser = clap::value_parser!(u32).range(range_i64(COMPARE_SEEDS)))]
    pub(crate) seeds: u32,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub(crate) json: bool,
    /// Also write every row's mean best-so-far length per iteration to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    pub(crate) curve: Option<String>,
    /// Only these variants, one row each, in the order classic, paper, jpiaco, oracle,
    /// custom (the page's variants view and its Table 2): a switch preset by its name, or
    /// `custom`, the switches and parameters given here (named by how they differ from the
    /// defaults); default: the Table 2 rows.
    #[arg(long, value_delimiter = ',', value_name = "PRESET,...")]
    pub(crate) variants: Vec<String>,
    #[command(flatten)]
    pub(crate) timings: TimingsArg,
    #[command(flatten)]
    pub(crate) colony: ColonyArgs,
}

#[derive(clap::Args)]
pub(crate) struct DynamicArgs {
    /// The map: MovingAI .map or matrix text.
    pub(crate) map: String,
    #[command(flatten)]
    pub(crate) ends: Endpoints,
    /// The change script.
    #[arg(long, value_name = "FILE")]
    pub(crate) events: String,
    #[command(flatten)]
    pub(crate) rule: RuleArg,
    /// Runs per colony (seeds 1..=N).
    #[arg(long, value_name = "N", default_value_t = 10,
          value_parser = clap::value_parser!(u32).range(range_i64(COMPARE_SEEDS)))]
    pub(crate) seeds: u32,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub(crate) json: bool,
    #[command(flatten)]
    pub(crate) colony: ColonyArgs,
}

#[derive(clap::Args)]
pub(crate) struct RunArgs {
    /// The map: MovingAI .map or matrix text.
    pub(crate) map: String,
    #[command(flatten)]
    pub(crate) ends: Endpoints,
    /// A change script (as `jpiaco dynamic` reads it), applied during the run.
    #[arg(long, value_name = "FILE")]
    pub(crate) events: Option<String>,
    /// Where to write the run report (JSON).
    #[arg(long, value_name = "FILE.json")]
    pub(crate) report: String,
    /// Runs only the first N of the run's `--iters` iterations (the schedules keep their
    /// length): the share of a long run a benchmark times; the report covers those N.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub(crate) stop_after: Option<u32>,
    #[command(flatten)]
    pub(crate) rule: RuleArg,
    /// Print JSON instead of a summary.
    #[arg(long)]
    pub(crate) json: bool,
    #[command(flatten)]
    pub(crate) colony: ColonyArgs,
}

#[derive(clap::Args)]
pub(crate) struct ReplayArgs {
    /// The run report (JSON).
    pub(crate) report: String,
    /// Print JSON instead of a sentence.
    #[arg(long)]
    pub(crate) json: bool,
}

/// The lists are fully qualified `Vec`s: to clap that is one value holding the whole
/// comma-separated list (`--sides 20,50`), not a flag that repeats.
#[derive(clap::Args)]
pub(crate) struct SuiteArgs {
    /// Sides of the generated maps, comma-separated.
    #[arg(long, value_name = "N,..", default_value = "20,50,100,256,512",
          value_parser = parse_sides)]
    pub(crate) sides: ::std::vec::Vec<u32>,
    /// Runs per colony and map (seeds 1..=N).
    #[arg(long, value_name = "N", default_value_t = 10,
          value_parser = clap::value_parser!(u32).range(range_i64(SUITE_SEEDS)))]
    pub(crate) seeds: u32,
    /// Movement rules, comma-separated (strict, cut, 4, one).
    #[arg(long, value_name = "RULE,..", default_value = "strict,cut", value_parser = parse_rules)]
    pub(crate) rules: ::std::vec::Vec<Rule>,
    /// Only these maps (KIND_SIDE such as blocks_256, or arena, losttemple), comma-separated.
    #[arg(long, value_name = "NAME,..", value_parser = parse_names)]
    pub(crate) maps: Option<::std::vec::Vec<String>>,
    /// Leave out the MovingAI maps.
    #[arg(long)]
    pub(crate) no_movingai: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub(crate) json: bool,
    /// Exit 1 when a row misses its targets.
    #[arg(long)]
    pub(crate) check: bool,
    /// Run the ablation instead: JPIACO with each switch the defaults turn on switched off
    /// in turn, with JPS seeding on and off, summed over the maps.
    #[arg(long, conflicts_with = "check")]
    pub(crate) ablate: bool,
    /// Run only shard K of N (1 <= K <= N): the rows (map and rule, in table order) whose
    /// index i has i % N = K - 1. Prints a shard file (JSON, whatever --json says) for
    /// `jpiaco suite merge`.
    #[arg(long, value_name = "K/N", value_parser = suite::Shard::parse)]
    pub(crate) shard: Option<suite::Shard>,
    #[command(flatten)]
    pub(crate) timings: TimingsArg,
    #[command(flatten)]
    pub(crate) colony: ColonyArgs,
    #[command(subcommand)]
    pub(crate) merge: Option<SuiteCmd>,
}

/// `suite`'s subcommand.
#[derive(Subcommand)]
pub(crate) enum SuiteCmd {
    /// Merges the shard files of one `jpiaco suite ... --shard K/N` command line (every K of
    /// 1..=N once) and prints what the whole run prints: its table, or with --json its JSON.
    #[command(args_override_self = true)]
    Merge(MergeArgs),
}

#[derive(clap::Args)]
pub(crate) struct MergeArgs {
    /// The shard files, in any order.
    #[arg(value_name = "SHARD.json", required = true)]
    pub(crate) files: Vec<String>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub(crate) json: bool,
    /// Exit 1 when a row misses its targets (the suite's shards, not the ablation's).
    #[arg(long)]
    pub(crate) check: bool,
    #[command(flatten)]
    pub(crate) timings: TimingsArg,
}

pub(crate) fn list(s: &str) -> impl Iterator<Item = &str> {
    s.split(',').map(str::trim)
}

pub(crate) fn parse_sides(s: &str) -> Result<Vec<u32>, String> {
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

pub(crate) fn parse_rules(s: &str) -> Result<Vec<Rule>, String> {
    list(s).map(Rule::parse).collect()
}

pub(crate) fn parse_names(s: &str) -> Result<Vec<String>, String> {
    Ok(list(s).map(String::from).collect())
}
