//! The quality suite: both colonies, default parameters, on maps of every kind the page
//! offers and every size from 20 to 512 cells wide, the same maps for a robot with a radius
//! or a turn limit ([`ROBOTS`]), plus the MovingAI maps in `maps/`.
//!
//! Why a suite: a default tuned on one map (classic20) is how the colonies once came to
//! fail on every map bigger than a textbook figure. Colony quality is judged here, over
//! all kinds and sizes at once, against targets written down in [`Targets`].

use crate::colony::params::Params;
use crate::colony::Variant;
use crate::error::Error;
use crate::experiment::{
    ablation_variants, compare_with_threads, suite_variants, Ablation, CompareRow,
};
use crate::formats::map::parse_map;
use crate::grid::clearance::Clearance;
use crate::grid::field::distance_field;
use crate::grid::generate;
use crate::grid::{Grid, Rule};
use crate::search::turn_limited::TurnLimit;

/// The map kinds of the page's presets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Scattered single-cell walls, each cell blocked with the given percentage.
    Noise(u32),
    /// Square rooms joined by doors ([`generate::rooms`]).
    Rooms,
    /// Random wall rectangles ([`generate::blocks`]).
    Blocks,
    /// A perfect maze of one-cell corridors ([`generate::maze`]).
    Maze,
    /// Terrain: scattered walls and patches of mud of costs 2 to 9 ([`generate::mud`]).
    Mud,
    /// Terrain: scattered walls and a river of cost 9 with fords ([`generate::river`]).
    River,
}

impl Kind {
    /// The kind's name in map names and the report (`noise20`, `rooms`, ...).
    pub fn name(self) -> String {
        match self {
            Kind::Noise(p) => format!("noise{p}"),
            Kind::Rooms => "rooms".into(),
            Kind::Blocks => "blocks".into(),
            Kind::Maze => "maze".into(),
            Kind::Mud => "mud".into(),
            Kind::River => "river".into(),
        }
    }
}

/// Every generated kind, in table order: the uniform maps, then the terrain.
pub const KINDS: [Kind; 8] = [
    Kind::Noise(10),
    Kind::Noise(20),
    Kind::Noise(30),
    Kind::Rooms,
    Kind::Blocks,
    Kind::Maze,
    Kind::Mud,
    Kind::River,
];
/// Map sides of the full suite.
pub const SIDES: [u32; 5] = [20, 50, 100, 256, 512];
/// Share of wall cells of the blocks kind.
pub const BLOCK_DENSITY: f64 = 0.25;
/// Every map of the suite is generated from this seed (colony seeds are 1..=N).
pub const MAP_SEED: u64 = 2026;

/// One map of the suite with its query.
#[derive(Clone, Debug)]
pub struct SuiteMap {
    /// The generator's kind (`None` for the MovingAI maps).
    pub kind: Option<Kind>,
    /// The map's name in the report (`rooms_256`, `arena`, ...).
    pub name: String,
    /// Map side (the larger of width and height).
    pub side: u32,
    /// The map.
    pub grid: Grid,
    /// Start cell index.
    pub start: u32,
    /// Goal cell index.
    pub goal: u32,
    /// Walls the generator's map lost to connect start and goal.
    pub carved: u32,
    /// The turn limit the row's colonies and optimum keep to ([`TurnLimit::NONE`] but on
    /// the robot rows).
    pub max_turn: TurnLimit,
}

/// The robots of the suite's robot rows, each on one kind at every side: a radius in cells
/// (0: a point; the row's map is the generated map with its closed cells blocked) and a turn
/// limit in degrees (180: none).
pub const ROBOTS: [(Kind, f64, u32); 3] = [
    (Kind::Blocks, 1.5, 180),
    (Kind::Rooms, 0.0, 90),
    (Kind::Blocks, 1.0, 90),
];

/// A robot row's map: the generated map as the robot of `radius` cells sees it (closed
/// cells blocked), its corners joined again on that map, and the turn limit of `max_turn`
/// degrees. Named `KIND_SIDE_rR` and/or `_tDEG` (`blocks_100_r1.5`, `rooms_100_t90`).
pub fn robot(
    kind: Kind,
    side: u32,
    radius: f64,
    max_turn: u32,
    seed: u64,
) -> Result<SuiteMap, crate::Error> {
    let mut m = generated(kind, side, seed)?;
    let limit = TurnLimit::from_degrees(max_turn)?;
    if radius > 0.0 {
        let mut open = Clearance::new(&m.grid, radius)?.open_grid(&m.grid);
        let (s, g, carved) = generate::connect_corners(&mut open);
        m.start = open.index(s.0, s.1);
        m.goal = open.index(g.0, g.1);
        m.carved += carved;
        m.grid = open;
        m.name += &format!("_r{radius}");
    }
    if !limit.is_none() {
        m.name += &format!("_t{max_turn}");
    }
    m.max_turn = limit;
    Ok(m)
}

/// A generated map: start and goal on the free cells nearest the top-left and bottom-right
/// corners, joined by carving the fewest walls if the map left them apart (as the page
/// does for its presets).
pub fn generated(kind: Kind, side: u32, seed: u64) -> Result<SuiteMap, crate::Error> {
    let mut grid = match kind {
        Kind::Noise(p) => generate::random_obstacles(side, side, p as f64 / 100.0, seed)?,
        Kind::Rooms => generate::rooms(
            side,
            side,
            generate::ROOM_SIDE,
            generate::ROOM_EXTRA_DOORS,
            seed,
        )?,
        Kind::Blocks => generate::blocks(side, side, BLOCK_DENSITY, seed)?,
        Kind::Maze => generate::maze(side, side, seed)?,
        Kind::Mud => generate::mud(side, side, seed)?,
        Kind::River => generate::river(side, side, seed)?,
    };
    let (s, g, carved) = generate::connect_corners(&mut grid);
    Ok(SuiteMap {
        kind: Some(kind),
        name: format!("{}_{side}", kind.name()),
        side,
        start: grid.index(s.0, s.1),
        goal: grid.index(g.0, g.1),
        grid,
        carved,
        max_turn: TurnLimit::NONE,
    })
}

/// A fixed map: start on the free cell nearest the top-left corner, goal the free cell
/// farthest from it (the longest query the map has from there).
pub fn fixed(name: &str, text: &str) -> Result<SuiteMap, String> {
    let grid = parse_map(text).map_err(|e| format!("{name}: {e}"))?;
    let (sx, sy) = grid
        .nearest_free(0, 0)
        .ok_or_else(|| format!("{name}: no free cell"))?;
    let start = grid.index(sx, sy);
    let field = distance_field(&grid, start, Rule::Strict);
    let goal = (0..grid.len())
        .filter(|&i| field[i].reached())
        .max_by(|&a, &b| {
            field[a]
                .length()
                .total_cmp(&field[b].length())
                .then(b.cmp(&a))
        })
        .unwrap_or(start as usize) as u32;
    Ok(SuiteMap {
        kind: None,
        name: name.to_string(),
        side: grid.width().max(grid.height()),
        grid,
        start,
        goal,
        carved: 0,
        max_turn: TurnLimit::NONE,
    })
}

/// The MovingAI maps the repository carries: name and text.
const MOVINGAI: [(&str, &str); 2] = [
    ("arena", include_str!("../../maps/arena.map")),
    ("losttemple", include_str!("../../maps/losttemple.map")),
];

/// The MovingAI maps the repository carries.
pub fn movingai_maps() -> Vec<SuiteMap> {
    MOVINGAI
        .iter()
        .map(|(n, t)| fixed(n, t).expect("the repository's maps parse"))
        .collect()
}

/// The names `--maps` takes, in words: every kind's name and the MovingAI maps.
pub fn map_names_help() -> String {
    let kinds: Vec<String> = KINDS.iter().map(|k| k.name()).collect();
    let fixed: Vec<&str> = MOVINGAI.iter().map(|(n, _)| *n).collect();
    format!(
        "names are KIND_SIDE ({}; e.g. blocks_256), the robot rows' KIND_SIDE_rRADIUS and _tDEG (e.g. blocks_100_r1.5, rooms_100_t90) and {}",
        kinds.join(", "),
        fixed.join(", ")
    )
}

/// The suite's maps: every kind at every side in `sides`, then the robot rows' maps at that
/// side ([`ROBOTS`]), then (when `movingai`) the MovingAI maps.
pub fn maps(sides: &[u32], movingai: bool) -> Vec<SuiteMap> {
    let mut out = Vec::new();
    for &side in sides {
        for kind in KINDS {
            out.push(generated(kind, side, MAP_SEED).expect("suite sides are valid"));
        }
        for (kind, radius, turn) in ROBOTS {
            out.push(
                robot(kind, side, radius, turn, MAP_SEED).expect("the suite's robots are valid"),
            );
        }
    }
    if movingai {
        out.extend(movingai_maps());
    }
    out
}

/// What the suite holds each colony to (docs/colony-quality.md, the quality suite).
#[derive(Clone, Copy, Debug)]
pub struct Targets {
    /// JPIACO's mean best / optimum allowed on maps up to `large_side` wide.
    pub ratio: f64,
    /// The mean best / optimum allowed on maps wider than `large_side`.
    pub ratio_large: f64,
    /// The side above which `ratio_large` applies.
    pub large_side: u32,
    /// JPIACO's mean turns at most `turns_factor * T + turns_extra`.
    pub turns_factor: f64,
    /// The turns allowed beyond `turns_factor * T`, so a short path may take one more.
    pub turns_extra: f64,
    /// Share of JPIACO's ants arriving in the last iteration, at least.
    pub final_arrival: f64,
    /// JPS seeding does the work: on the noise, rooms, blocks and terrain maps at least
    /// `seed_min_side` wide, JPIACO with seeding off has a mean best at least
    /// `seedless_ratio` x L, or stabilizes at least `seedless_slowdown` x later.
    pub seed_min_side: u32,
    /// See `seed_min_side`.
    pub seedless_ratio: f64,
    /// See `seed_min_side`.
    pub seedless_slowdown: f64,
    /// On maps up to this wide (the paper's sizes), the paper's form has a mean best at or
    /// below classic ACO's.
    pub paper_max_side: u32,
}

impl Targets {
    /// JPIACO's largest mean best / optimum allowed on a map `side` cells wide.
    pub fn max_ratio(&self, side: u32) -> f64 {
        if side > self.large_side {
            self.ratio_large
        } else {
            self.ratio
        }
    }
}

/// The targets the suite checks (`jpiaco suite` reports every miss).
pub const TARGETS: Targets = Targets {
    ratio: 1.01,
    ratio_large: 1.02,
    large_side: 256,
    turns_factor: 1.1,
    turns_extra: 1.0,
    final_arrival: 0.5,
    seed_min_side: 50,
    seedless_ratio: 1.05,
    seedless_slowdown: 3.0,
    paper_max_side: 50,
};

/// One map, one rule: the optimum and both colonies' rows.
#[derive(Clone, Debug)]
pub struct SuiteRow {
    /// The map's name.
    pub map: String,
    /// The map's side, which picks the ratio target.
    pub side: u32,
    /// The diagonal rule of this row.
    pub rule: Rule,
    /// The JPS optimum.
    pub optimal: f64,
    /// The fewest turns of any optimal path, the `T` of the turns target.
    pub optimal_turns: u32,
    /// Walls carved to connect start and goal (0 for fixed maps).
    pub carved: u32,
    /// The classic colony's row.
    pub aco: CompareRow,
    /// JPIACO's row.
    pub jpiaco: CompareRow,
    /// JPIACO with JPS seeding off.
    pub no_seed: CompareRow,
    /// The paper's form.
    pub paper: CompareRow,
    /// JPIACO with the exact distance field (a reference: it is handed the answer).
    pub oracle: CompareRow,
    /// The targets this row misses, in words (empty when all hold).
    pub misses: Vec<String>,
}

/// The colonies of one suite row, in the order of [`suite_variants`].
#[derive(Clone, Copy, Debug)]
pub struct RowColonies<'a> {
    /// Classic ACO.
    pub aco: &'a CompareRow,
    /// JPIACO.
    pub jpiaco: &'a CompareRow,
    /// JPIACO with JPS seeding off.
    pub no_seed: &'a CompareRow,
    /// The paper's form.
    pub paper: &'a CompareRow,
}

/// Whether JPS seeding must show its worth on `map` (the seeding target): the noise,
/// rooms, blocks and terrain kinds at least `seed_min_side` wide (a maze has one way
/// through).
pub fn seeding_applies(t: &Targets, map: &SuiteMap) -> bool {
    matches!(
        map.kind,
        Some(Kind::Noise(_) | Kind::Rooms | Kind::Blocks | Kind::Mud | Kind::River)
    ) && map.side >= t.seed_min_side
}

/// Checks one row against the targets; `seeding` says whether the seeding target applies
/// ([`seeding_applies`]).
pub fn misses(
    t: &Targets,
    side: u32,
    optimal_turns: u32,
    seeding: bool,
    c: RowColonies,
) -> Vec<String> {
    let mut out = Vec::new();
    let jp = c.jpiaco;
    let max_ratio = t.max_ratio(side);
    match jp.ratio {
        Some(r) if r <= max_ratio && jp.runs_found == jp.runs => {}
        r => out.push(format!(
            "jpiaco mean best / optimum {} (found {}/{}), target <= {max_ratio}",
            r.map_or("-".into(), |r| format!("{r:.4}")),
            jp.runs_found,
            jp.runs
        )),
    }
    let max_turns = t.turns_factor * optimal_turns as f64 + t.turns_extra;
    if jp.mean_turns.is_none_or(|m| m > max_turns) {
        out.push(format!(
            "jpiaco mean turns {:?}, target <= {max_turns:.1}",
            jp.mean_turns
        ));
    }
    if jp.final_arrival_rate < t.final_arrival {
        out.push(format!(
            "jpiaco final arrival {:.2}, target >= {}",
            jp.final_arrival_rate, t.final_arrival
        ));
    }
    if c.aco.runs_found < c.aco.runs {
        out.push(format!(
            "classic ACO found a path in {}/{} runs, target all",
            c.aco.runs_found, c.aco.runs
        ));
    }
    if seeding && !seeding_shows(t, c.jpiaco, c.no_seed) {
        out.push(format!(
            "with JPS seeding off, mean best / optimum {} and stabilized at {} (seeded: {}), target >= {} or >= {}x later",
            fmt_opt(c.no_seed.ratio, 4),
            fmt_opt(c.no_seed.mean_stabilized, 1),
            fmt_opt(jp.mean_stabilized, 1),
            t.seedless_ratio,
            t.seedless_slowdown
        ));
    }
    if side <= t.paper_max_side {
        let at_most_classic = match (c.paper.ratio, c.aco.ratio) {
            (Some(p), Some(a)) => p <= a + crate::colony::IMPROVEMENT_EPS,
            (Some(_), None) => true,
            (None, _) => false,
        };
        if !at_most_classic || c.paper.runs_found < c.paper.runs {
            out.push(format!(
                "the paper's form mean best / optimum {} (found {}/{}), target <= classic ACO's {}",
                fmt_opt(c.paper.ratio, 4),
                c.paper.runs_found,
                c.paper.runs,
                fmt_opt(c.aco.ratio, 4)
            ));
        }
    }
    out
}

/// The seeding target: without the seed (`no_seed`) the colony ends worse than `seeded`'s
/// target allows, or gets there later.
pub fn seeding_shows(t: &Targets, seeded: &CompareRow, no_seed: &CompareRow) -> bool {
    let worse = no_seed.ratio.is_none_or(|r| r >= t.seedless_ratio);
    let later = match (no_seed.mean_stabilized, seeded.mean_stabilized) {
        (Some(off), Some(on)) => off >= t.seedless_slowdown * on,
        (None, _) => true,
        (Some(_), None) => false,
    };
    worse || later
}

fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".into(), |v| format!("{v:.digits$}"))
}

/// One part of the suite's rows, for a run spread over machines (`jpiaco suite --shard
/// K/N`): shard `k` of `n` takes the rows (map and rule, in table order) whose index `i` has
/// `i % n == k - 1`. A row's result depends on its map, rule, parameters and seeds only, so
/// the shards' rows together are exactly one whole run's; taking every `n`-th row spreads
/// the slow wide maps over all shards.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    k: u32,
    n: u32,
}

impl Shard {
    /// The whole suite: one shard of one.
    pub const WHOLE: Shard = Shard { k: 1, n: 1 };

    /// Shard `k` of `n`; refused unless `1 <= k <= n`.
    pub fn new(k: u32, n: u32) -> Result<Shard, String> {
        if n == 0 {
            return Err("N (the number of shards) must be at least 1".into());
        }
        if !(1..=n).contains(&k) {
            return Err(format!(
                "K (this shard) must be in 1..={n}, as there are N = {n} shards; got {k}"
            ));
        }
        Ok(Shard { k, n })
    }

    /// `K/N`, as `--shard` takes it (`3/8`).
    pub fn parse(s: &str) -> Result<Shard, String> {
        let (k, n) = s
            .split_once('/')
            .ok_or_else(|| format!("must be K/N with 1 <= K <= N, e.g. 3/8; got {s:?}"))?;
        let number = |what: &str, v: &str| {
            v.trim().parse::<u32>().map_err(|_| {
                format!("{what} must be a whole number, K/N with 1 <= K <= N (e.g. 3/8); got {s:?}")
            })
        };
        Shard::new(number("K", k)?, number("N", n)?)
    }

    /// This shard's number, 1..=[`Shard::n`].
    pub fn k(self) -> u32 {
        self.k
    }

    /// The number of shards.
    pub fn n(self) -> u32 {
        self.n
    }

    /// Whether row `index` (0-based, in table order) is this shard's.
    pub fn holds(self, index: usize) -> bool {
        index % self.n as usize == (self.k - 1) as usize
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

/// A row of a shard and its index in the whole run's table (0-based), which a merge puts
/// it back at.
pub type Indexed<T> = (usize, T);

/// The suite's rows in table order, each map under each rule, with their indices; only
/// those `shard` holds.
fn shard_rows<'a>(
    maps: &'a [SuiteMap],
    rules: &'a [Rule],
    shard: Shard,
) -> impl Iterator<Item = (usize, &'a SuiteMap, Rule)> + 'a {
    maps.iter()
        .flat_map(move |m| rules.iter().map(move |&r| (m, r)))
        .enumerate()
        .filter(move |(i, _)| shard.holds(*i))
        .map(|(i, (m, r))| (i, m, r))
}

/// A row's turn limit: a robot row's own, else the one of `base` (the command line's).
fn row_turn_limit(m: &SuiteMap, base: &Params) -> TurnLimit {
    if m.max_turn.is_none() {
        base.max_turn
    } else {
        m.max_turn
    }
}

/// Runs the suite's colonies ([`suite_variants`] of `base`: classic ACO, JPIACO as `base`
/// has it, the defaults unless a flag changed them, JPIACO without seeding, the paper's
/// form and the oracle) for seeds `1..=seeds` on every map under every rule; `progress`
/// hears of each row.
pub fn run(
    maps: &[SuiteMap],
    rules: &[Rule],
    base: &Params,
    seeds: u32,
    threads: usize,
    progress: impl FnMut(&SuiteRow),
) -> Result<Vec<SuiteRow>, Error> {
    let rows = run_shard(maps, rules, base, seeds, threads, Shard::WHOLE, progress)?;
    Ok(rows.into_iter().map(|(_, r)| r).collect())
}

/// [`run`] on the rows `shard` holds only, each with its index in the whole run's table.
pub fn run_shard(
    maps: &[SuiteMap],
    rules: &[Rule],
    base: &Params,
    seeds: u32,
    threads: usize,
    shard: Shard,
    mut progress: impl FnMut(&SuiteRow),
) -> Result<Vec<Indexed<SuiteRow>>, Error> {
    let mut rows = Vec::new();
    for (index, m, rule) in shard_rows(maps, rules, shard) {
        let p = Params {
            rule,
            max_turn: row_turn_limit(m, base),
            ..base.clone()
        };
        let variants = suite_variants(&p);
        let r = compare_with_threads(&m.grid, m.start, m.goal, &variants, seeds, threads)?;
        let [aco, jpiaco, no_seed, paper, oracle]: [CompareRow; 5] =
            r.rows.try_into().expect("one row per suite colony");
        let colonies = RowColonies {
            aco: &aco,
            jpiaco: &jpiaco,
            no_seed: &no_seed,
            paper: &paper,
        };
        let row = SuiteRow {
            misses: misses(
                &TARGETS,
                m.side,
                r.optimal_turns,
                seeding_applies(&TARGETS, m),
                colonies,
            ),
            map: m.name.clone(),
            side: m.side,
            rule,
            optimal: r.optimal,
            optimal_turns: r.optimal_turns,
            carved: m.carved,
            aco,
            jpiaco,
            no_seed,
            paper,
            oracle,
        };
        progress(&row);
        rows.push((index, row));
    }
    Ok(rows)
}

/// One map, one rule of the ablation: every colony of [`ablation_variants`].
#[derive(Clone, Debug)]
pub struct AblationRow {
    /// The map's name.
    pub map: String,
    /// The map's side, which picks the ratio target.
    pub side: u32,
    /// The diagonal rule of this row.
    pub rule: Rule,
    /// The JPS optimum.
    pub optimal: f64,
    /// The fewest turns of any optimal path.
    pub optimal_turns: u32,
    /// One result per colony, in the order of [`ablation_variants`].
    pub colonies: Vec<CompareRow>,
}

/// Runs the ablation ([`ablation_variants`] of `base`) for seeds `1..=seeds` on every map
/// under every rule; returns the colonies and the rows in their order.
pub fn ablate(
    maps: &[SuiteMap],
    rules: &[Rule],
    base: &Params,
    seeds: u32,
    threads: usize,
    progress: impl FnMut(&[Ablation], &AblationRow),
) -> Result<(Vec<Ablation>, Vec<AblationRow>), Error> {
    let (colonies, rows) = ablate_shard(maps, rules, base, seeds, threads, Shard::WHOLE, progress)?;
    Ok((colonies, rows.into_iter().map(|(_, r)| r).collect()))
}

/// [`ablate`] on the rows `shard` holds only, each with its index in the whole run's table.
pub fn ablate_shard(
    maps: &[SuiteMap],
    rules: &[Rule],
    base: &Params,
    seeds: u32,
    threads: usize,
    shard: Shard,
    mut progress: impl FnMut(&[Ablation], &AblationRow),
) -> Result<(Vec<Ablation>, Vec<Indexed<AblationRow>>), Error> {
    let colonies = ablation_variants(base);
    let mut rows = Vec::new();
    for (index, m, rule) in shard_rows(maps, rules, shard) {
        let variants: Vec<Variant> = colonies
            .iter()
            .map(|a| Variant {
                name: ABLATION_VARIANT,
                params: Params {
                    rule,
                    max_turn: row_turn_limit(m, &a.params),
                    ..a.params.clone()
                },
            })
            .collect();
        let r = compare_with_threads(&m.grid, m.start, m.goal, &variants, seeds, threads)?;
        let row = AblationRow {
            map: m.name.clone(),
            side: m.side,
            rule,
            optimal: r.optimal,
            optimal_turns: r.optimal_turns,
            colonies: r.rows,
        };
        progress(&colonies, &row);
        rows.push((index, row));
    }
    Ok((colonies, rows))
}

/// The variant name of every ablation colony (each is JPIACO with one change).
pub const ABLATION_VARIANT: &str = "jpiaco";

/// One ablation colony over all rows of a run: what docs/colony-quality.md's ablation table shows.
#[derive(Clone, Debug, PartialEq)]
pub struct AblationSummary {
    /// Rows (map and rule) summed over.
    pub rows: usize,
    /// Mean over rows of mean best / L (rows where a run found no path count as missing
    /// the target and are left out of the means).
    pub mean_ratio: f64,
    /// The worst row's mean best / L.
    pub worst_ratio: f64,
    /// Rows meeting the suite's ratio target ([`TARGETS`]: 1.01, 1.02 above 256 wide) with
    /// every run finding a path.
    pub within_target: usize,
    /// Mean over rows of the mean stabilized-at iteration.
    pub mean_stabilized: f64,
    /// Mean over rows of the mean turns beyond the fewest of any optimal path (`T`).
    pub extra_turns: f64,
    /// Mean over rows of the last iteration's arrival share.
    pub final_arrival: f64,
    /// Mean over rows of the milliseconds per iteration.
    pub ms_per_iter: f64,
}

/// The summary of colony `k` (an index into the colonies of [`ablate`]) over `rows`.
pub fn ablation_summary(rows: &[AblationRow], k: usize) -> AblationSummary {
    let t = &TARGETS;
    let mut s = AblationSummary {
        rows: rows.len(),
        mean_ratio: 0.0,
        worst_ratio: 0.0,
        within_target: 0,
        mean_stabilized: 0.0,
        extra_turns: 0.0,
        final_arrival: 0.0,
        ms_per_iter: 0.0,
    };
    let mut found = 0usize;
    for r in rows {
        let c = &r.colonies[k];
        let max_ratio = t.max_ratio(r.side);
        if let (Some(ratio), Some(stab)) = (c.ratio, c.mean_stabilized) {
            found += 1;
            s.mean_ratio += ratio;
            s.worst_ratio = s.worst_ratio.max(ratio);
            s.mean_stabilized += stab;
            s.extra_turns += c.mean_turns.unwrap_or(0.0) - r.optimal_turns as f64;
            if ratio <= max_ratio && c.runs_found == c.runs {
                s.within_target += 1;
            }
        }
        s.final_arrival += c.final_arrival_rate;
        s.ms_per_iter += c.ms_per_iter;
    }
    let n = rows.len().max(1) as f64;
    let f = found.max(1) as f64;
    s.mean_ratio /= f;
    s.mean_stabilized /= f;
    s.extra_turns /= f;
    s.final_arrival /= n;
    s.ms_per_iter /= n;
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(ratio: f64, stabilized: f64) -> CompareRow {
        CompareRow {
            name: "row",
            label: String::new(),
            runs_found: 4,
            runs: 4,
            mean_best: Some(ratio),
            best: Some(ratio),
            ratio: Some(ratio),
            mean_turns: Some(1.0),
            mean_max_turn_deg: Some(45.0),
            mean_total_turn_deg: Some(45.0),
            mean_stabilized: Some(stabilized),
            arrival_rate: 1.0,
            final_arrival_rate: 1.0,
            ms_per_iter: 1.0,
            curve: Vec::new(),
        }
    }

    fn paper_misses(side: u32, paper: f64, aco: f64) -> usize {
        let (aco, jp, no_seed, paper) = (
            row(aco, 50.0),
            row(1.0, 1.0),
            row(1.1, 1.0),
            row(paper, 9.0),
        );
        let c = RowColonies {
            aco: &aco,
            jpiaco: &jp,
            no_seed: &no_seed,
            paper: &paper,
        };
        misses(&TARGETS, side, 1, true, c)
            .iter()
            .filter(|m| m.contains("paper's form"))
            .count()
    }

    #[test]
    fn the_paper_target_holds_the_papers_sizes_only() {
        assert_eq!(paper_misses(20, 1.2, 1.1), 1);
        assert_eq!(paper_misses(50, 1.1, 1.1), 0);
        assert_eq!(paper_misses(50, 1.05, 1.1), 0);
        assert_eq!(
            paper_misses(100, 1.2, 1.1),
            0,
            "reported as it comes out above 50"
        );
    }

    #[test]
    fn shards_parse_k_of_n_and_refuse_anything_else() {
        assert_eq!(Shard::parse("3/8"), Shard::new(3, 8));
        assert_eq!(Shard::parse("1/1"), Ok(Shard::WHOLE));
        assert_eq!(Shard::parse("2/8").unwrap().to_string(), "2/8");
        for (bad, says) in [
            ("0/8", "K (this shard) must be in 1..=8"),
            ("9/8", "K (this shard) must be in 1..=8"),
            ("1/0", "N (the number of shards) must be at least 1"),
            ("3", "must be K/N"),
            ("a/8", "K must be a whole number"),
            ("1/-2", "N must be a whole number"),
        ] {
            let e = Shard::parse(bad).unwrap_err();
            assert!(e.contains(says), "{bad}: {e}");
        }
    }

    #[test]
    fn the_shards_of_n_take_every_row_once() {
        let n = 3;
        let shards: Vec<Shard> = (1..=n).map(|k| Shard::new(k, n).unwrap()).collect();
        for i in 0..20 {
            assert_eq!(shards.iter().filter(|s| s.holds(i)).count(), 1, "row {i}");
        }
        assert!(Shard::WHOLE.holds(7));
    }

    #[test]
    fn every_suite_map_is_connected() {
        for m in maps(&[20, 50], true) {
            for rule in [Rule::Strict, Rule::Cut] {
                let f = distance_field(&m.grid, m.start, rule);
                assert!(f[m.goal as usize].reached(), "{} {rule}", m.name);
                let limited = crate::search::turn_limited::turn_limited(
                    &m.grid, m.start, m.goal, rule, m.max_turn,
                );
                assert!(limited.found, "{} {rule} under its turn limit", m.name);
            }
            assert_ne!(m.start, m.goal, "{}", m.name);
        }
    }
}
