//! Exact search over scenario files (MovingAI `.scen`, or rows drawn at random): every row
//! solved by a named exact search, checked against its known length, and timed.

use std::fmt;
use std::time::Instant;

use crate::formats::map::{Scenario, SCEN_BUCKET_LENGTH};
use crate::grid::{Grid, Rule};
use crate::rng::Rng;
use crate::search::jps_plus::JumpTable;
use crate::search::landmarks::Landmarks;
use crate::search::{Exact, Searcher};

/// The length each `(start, goal, strict optimal)` row must have under `rule`, for timing
/// the exact searches under either rule against known answers: the row's own under
/// `strict` (MovingAI lengths are `strict` ones), A*'s under `cut`.
pub fn reference_rows(
    searcher: &mut Searcher,
    grid: &Grid,
    rows: &[(u32, u32, f64)],
    rule: Rule,
) -> Vec<(u32, u32, f64)> {
    match rule {
        Rule::Strict => rows.to_vec(),
        Rule::Cut | Rule::Four | Rule::One => rows
            .iter()
            .map(|&(s, g, _)| (s, g, searcher.astar(grid, s, g, rule).length))
            .collect(),
    }
}

/// One algorithm's totals over a scenario file.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenSummary {
    /// The algorithm, as [`Exact::name`].
    pub name: &'static str,
    /// Scenario rows run.
    pub rows: usize,
    /// Rows where a path was found.
    pub solved: usize,
    /// Largest `|length - optimal| / optimal` over solved rows (absolute when optimal is 0).
    pub max_rel_error: f64,
    /// Mean wall time of one query in microseconds on a warm searcher (after one untimed
    /// pass over the rows; endpoint checks excluded).
    pub us_per_query: f64,
    /// Mean nodes expanded per query: the work measure that does not depend on the machine.
    pub mean_expanded: f64,
    /// Mean nodes generated per query ([`crate::SearchResult::generated`]: pushed, or
    /// expanded on the way along a followed corridor, each counted once): beside the
    /// expansions, how many nodes were paid for and never expanded.
    pub mean_generated: f64,
    /// Milliseconds of preprocessing before the queries (the JPS+ table, the landmarks;
    /// 0 when there is neither), each built once per [`ScenarioRun`].
    pub preprocess_ms: f64,
    /// Landmarks that bounded the heuristic ([`crate::search::landmarks`]; 0: octile alone).
    pub landmarks: usize,
}

/// Solves every scenario row with `algo`, its heuristic bounded by `landmarks` landmarks
/// when that is not 0 (built before the queries, with the JPS+ table). Rows whose points
/// fall outside the map or on a wall are an error naming the row, as is a landmark count
/// out of range. To run several searches or passes over one file, build a
/// [`ScenarioRun`] once: this builds its preprocessing anew on every call.
pub fn run_scenarios(
    grid: &Grid,
    rows: &[Scenario],
    algo: Exact,
    rule: Rule,
    landmarks: usize,
) -> Result<ScenSummary, String> {
    Ok(ScenarioRun::new(grid, rows, rule, landmarks)?.run(algo))
}

/// A scenario file on one map under one rule, ready to run with any exact search: the
/// rows checked, the landmarks built (if asked for) and the JPS+ table built on the first
/// search that needs one, each once, however many searches and passes follow.
pub struct ScenarioRun<'a> {
    grid: &'a Grid,
    rule: Rule,
    /// Per row: start, goal and the optimal length.
    queries: Vec<(u32, u32, f64)>,
    searcher: Searcher,
    /// Milliseconds the landmarks took to build (0 without).
    landmarks_ms: f64,
    /// The jump table and the milliseconds it took to build, once a search needed it.
    table: Option<(JumpTable, f64)>,
}

impl<'a> ScenarioRun<'a> {
    /// Checks every row (a point outside the map or on a wall is an error naming the
    /// row) and builds `landmarks` landmarks when that is not 0 (an error for a count out
    /// of range).
    pub fn new(
        grid: &'a Grid,
        rows: &[Scenario],
        rule: Rule,
        landmarks: usize,
    ) -> Result<ScenarioRun<'a>, String> {
        let mut queries = Vec::with_capacity(rows.len());
        for (k, r) in rows.iter().enumerate() {
            let s = grid
                .check_endpoint("start", r.sx as i64, r.sy as i64)
                .map_err(|e| format!("scenario row {}: {e}", k + 1))?;
            let g = grid
                .check_endpoint("goal", r.gx as i64, r.gy as i64)
                .map_err(|e| format!("scenario row {}: {e}", k + 1))?;
            queries.push((s, g, r.optimal));
        }
        let mut searcher = Searcher::new();
        let mut landmarks_ms = 0.0;
        if landmarks > 0 {
            let t0 = Instant::now();
            searcher.set_landmarks(Some(Landmarks::build(grid, rule, landmarks)?));
            landmarks_ms = t0.elapsed().as_secs_f64() * 1e3;
        }
        Ok(ScenarioRun {
            grid,
            rule,
            queries,
            searcher,
            landmarks_ms,
            table: None,
        })
    }

    /// One pass of `algo` over every row, after an untimed one.
    pub fn run(&mut self, algo: Exact) -> ScenSummary {
        let (grid, rule) = (self.grid, self.rule);
        // Under `4` and `one` a jump point search runs as A*, and the summary says so.
        let algo = algo.under(grid, rule);
        if algo.needs_table() && self.table.is_none() {
            let t0 = Instant::now();
            let table = JumpTable::build(grid, rule);
            self.table = Some((table, t0.elapsed().as_secs_f64() * 1e3));
        }
        let table = self.table.as_ref().filter(|_| algo.needs_table());
        let preprocess_ms = self.landmarks_ms + table.map_or(0.0, |t| t.1);
        let table = table.map(|t| &t.0);
        let searcher = &mut self.searcher;
        // One untimed pass first: the timed pass then measures what a program that queries
        // one map many times pays per query (a warm node store and open list), not the
        // first touch of the searcher's memory.
        for &(s, g, _) in &self.queries {
            std::hint::black_box(algo.run(searcher, grid, table, s, g, rule));
        }
        let mut solved = 0;
        let mut max_rel_error: f64 = 0.0;
        let (mut expanded, mut generated) = (0u64, 0u64);
        let t0 = Instant::now();
        for &(s, g, optimal) in &self.queries {
            let r = algo.run(searcher, grid, table, s, g, rule);
            expanded += r.expanded as u64;
            generated += r.generated.len() as u64;
            if r.found {
                solved += 1;
                let err = (r.length - optimal).abs() / if optimal > 0.0 { optimal } else { 1.0 };
                max_rel_error = max_rel_error.max(err);
            }
        }
        let elapsed = t0.elapsed().as_secs_f64();
        let n = self.queries.len().max(1) as f64;
        ScenSummary {
            name: algo.name(),
            rows: self.queries.len(),
            solved,
            max_rel_error,
            us_per_query: elapsed * 1e6 / n,
            mean_expanded: expanded as f64 / n,
            mean_generated: generated as f64 / n,
            preprocess_ms,
            landmarks: searcher.landmarks().map_or(0, |l| l.cells().len()),
        }
    }
}

/// Random draws allowed per wanted pair (and at least `MIN_QUERY_TRIES` in all) before
/// `random_scenarios` gives up: on a map of mostly disconnected pockets it would
/// otherwise draw forever.
pub const QUERY_TRIES_PER_PAIR: u32 = 100;
/// The fewest draws `random_scenarios` allows in all, so a small `n` on a patchy map
/// still gets a fair chance.
pub const MIN_QUERY_TRIES: u32 = 1000;

/// Why `random_scenarios` made fewer rows than asked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ScenarioError {
    /// A pair needs two distinct free cells.
    TooFewFreeCells,
    /// The draws ran out (see `QUERY_TRIES_PER_PAIR`) with only `found` connected pairs.
    TooFewPairs {
        /// Connected pairs found before the draws ran out.
        found: u32,
        /// Draws made.
        tries: u32,
    },
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScenarioError::TooFewFreeCells => f.write_str("fewer than two free cells"),
            ScenarioError::TooFewPairs { found, tries } => {
                write!(f, "found only {found} connected pairs in {tries} tries")
            }
        }
    }
}

impl std::error::Error for ScenarioError {}

/// `n` scenario rows on `grid` (named `map` in the rows): start and goal drawn uniformly
/// from the free cells with the seeded stream, kept when distinct and connected under
/// `rule`, with the Dijkstra length as the optimum. The same seed gives the same rows.
pub fn random_scenarios(
    grid: &Grid,
    map: &str,
    n: u32,
    seed: u64,
    rule: Rule,
) -> Result<Vec<Scenario>, ScenarioError> {
    let free: Vec<u32> = (0..grid.len() as u32)
        .filter(|&i| grid.free_index(i))
        .collect();
    if free.len() < 2 {
        return Err(ScenarioError::TooFewFreeCells);
    }
    let max_tries = n.saturating_mul(QUERY_TRIES_PER_PAIR).max(MIN_QUERY_TRIES);
    let mut rng = Rng::new(seed);
    let mut searcher = Searcher::new();
    let mut rows = Vec::with_capacity(n as usize);
    let mut tries = 0u32;
    while rows.len() < n as usize {
        if tries == max_tries {
            return Err(ScenarioError::TooFewPairs {
                found: rows.len() as u32,
                tries,
            });
        }
        tries += 1;
        let s = free[rng.below(free.len() as u32) as usize];
        let g = free[rng.below(free.len() as u32) as usize];
        if s == g {
            continue;
        }
        let r = searcher.dijkstra(grid, s, g, rule);
        if !r.found {
            continue;
        }
        let (sx, sy) = grid.coords(s);
        let (gx, gy) = grid.coords(g);
        rows.push(Scenario {
            bucket: (r.length / SCEN_BUCKET_LENGTH) as u32,
            map: map.to_string(),
            width: grid.width(),
            height: grid.height(),
            sx,
            sy,
            gx,
            gy,
            optimal: r.length,
        });
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::map::{
        parse_map, parse_matrix, parse_scen, write_scen, SCEN_LENGTH_DECIMALS,
    };
    use crate::search::landmarks::MAX_LANDMARKS;

    #[test]
    fn one_scenario_run_builds_its_preprocessing_once_for_every_search() {
        let grid = parse_map(include_str!("../../maps/arena.map")).unwrap();
        let rows = parse_scen(include_str!("../../maps/arena.map.scen")).unwrap();
        let mut run = ScenarioRun::new(&grid, &rows, Rule::Strict, 4).unwrap();
        let sums: Vec<ScenSummary> = Exact::ALL.iter().map(|&a| run.run(a)).collect();
        // The landmarks' time is the same in every row, the table's only in the rows of
        // the searches that read it, and the same in both.
        let lm = sums[0].preprocess_ms;
        assert!(lm > 0.0);
        for s in &sums {
            if Exact::parse(s.name).unwrap().needs_table() {
                assert!(s.preprocess_ms > lm, "{s:?}");
            } else {
                assert_eq!(s.preprocess_ms, lm, "{s:?}");
            }
            assert_eq!(s.landmarks, 4);
        }
        assert_eq!(sums[2].preprocess_ms, sums[3].preprocess_ms);
        // A second pass finds what a fresh run finds.
        for (&a, s) in Exact::ALL.iter().zip(&sums) {
            let again = run.run(a);
            let fresh = run_scenarios(&grid, &rows, a, Rule::Strict, 4).unwrap();
            for t in [&again, &fresh] {
                assert_eq!(
                    (t.solved, t.mean_expanded, t.max_rel_error),
                    (s.solved, s.mean_expanded, s.max_rel_error),
                    "{}",
                    s.name
                );
            }
        }
        assert!(ScenarioRun::new(&grid, &rows, Rule::Strict, MAX_LANDMARKS + 1).is_err());
    }

    #[test]
    fn random_scenarios_are_connected_and_round_trip() {
        let g = parse_matrix("00000\n01110\n00010\n11010\n00000\n").unwrap();
        let rows = random_scenarios(&g, "maps/my map.txt", 30, 7, Rule::Strict).unwrap();
        assert_eq!(rows.len(), 30);
        assert_eq!(
            rows,
            random_scenarios(&g, "maps/my map.txt", 30, 7, Rule::Strict).unwrap()
        );
        for r in &rows {
            let (s, goal) = (g.index(r.sx, r.sy), g.index(r.gx, r.gy));
            assert!(s != goal && g.free_index(s) && g.free_index(goal), "{r:?}");
            let d = Searcher::new().dijkstra(&g, s, goal, Rule::Strict);
            assert_eq!(d.length, r.optimal, "{r:?}");
            assert_eq!(r.bucket, (r.optimal / SCEN_BUCKET_LENGTH) as u32);
        }
        // The written lengths keep `SCEN_LENGTH_DECIMALS` decimals; everything else is exact.
        let half_ulp_of_text = 0.5 * 10f64.powi(-(SCEN_LENGTH_DECIMALS as i32));
        let back = parse_scen(&write_scen(&rows)).unwrap();
        assert_eq!(back.len(), rows.len());
        for (b, r) in back.iter().zip(&rows) {
            assert!(
                (b.optimal - r.optimal).abs() <= half_ulp_of_text,
                "{b:?} vs {r:?}"
            );
            let exact = Scenario {
                optimal: r.optimal,
                ..b.clone()
            };
            assert_eq!(&exact, r);
        }
    }

    #[test]
    fn random_scenarios_report_why_they_fall_short() {
        let one_free = parse_matrix("01\n11\n").unwrap();
        assert_eq!(
            random_scenarios(&one_free, "m", 1, 1, Rule::Strict),
            Err(ScenarioError::TooFewFreeCells)
        );
        // Two free cells in different corners: never connected.
        let split = parse_matrix("01\n10\n").unwrap();
        assert_eq!(
            random_scenarios(&split, "m", 1, 1, Rule::Strict),
            Err(ScenarioError::TooFewPairs {
                found: 0,
                tries: MIN_QUERY_TRIES
            })
        );
        assert_eq!(
            random_scenarios(&split, "m", 0, 1, Rule::Strict),
            Ok(vec![])
        );
    }
}
