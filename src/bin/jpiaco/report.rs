//! What the subcommands print: the `--json` documents and the text tables.
//!
//! The documents are serde types whose field names are the CLI's output format.

use std::fmt::Write as _;

use jpiaco::colony::CUSTOM;
use jpiaco::experiment::suite::{ablation_summary, AblationRow, SuiteRow};
use jpiaco::experiment::Ablation;
pub use jpiaco::experiment::{CompareJson, Timings};
use jpiaco::experiment::{CompareReport, CompareRow, ScenSummary};
use jpiaco::grid::metrics::PathMetrics;
use jpiaco::grid::{paper_number, Grid, Rule};
use serde::Serialize;

/// One JSON document and a newline. Non-finite numbers become `null`.
pub fn json_line<T: Serialize>(doc: &T) -> String {
    let mut out = serde_json::to_string(doc).expect("output documents have string keys");
    out.push('\n');
    out
}

/// The same, indented over many lines: for the suite, whose committed output
/// (`docs/suite/suite.json`) is read in diffs.
pub fn json_pretty<T: Serialize>(doc: &T) -> String {
    let mut out = serde_json::to_string_pretty(doc).expect("output documents have string keys");
    out.push('\n');
    out
}

/// `v` with `p` decimals, or "-" when there is none.
fn fixed(v: Option<f64>, p: usize) -> String {
    v.map_or("-".to_string(), |x| format!("{x:.p$}"))
}

#[derive(Serialize)]
pub struct ScenJson<'a> {
    pub map: &'a str,
    pub rule: &'static str,
    /// Landmarks that bounded the heuristic (`--landmarks`, fewer on a map with fewer
    /// reachable cells; 0: none).
    pub landmarks: usize,
    pub rows: usize,
    pub algorithms: Vec<ScenAlgoJson>,
}

#[derive(Serialize)]
pub struct ScenAlgoJson {
    name: &'static str,
    rows: usize,
    solved: usize,
    max_rel_error: f64,
    us_per_query: f64,
    mean_expanded: f64,
    preprocess_ms: f64,
    mean_generated: f64,
}

impl From<&ScenSummary> for ScenAlgoJson {
    fn from(s: &ScenSummary) -> Self {
        ScenAlgoJson {
            name: s.name,
            rows: s.rows,
            solved: s.solved,
            max_rel_error: s.max_rel_error,
            us_per_query: s.us_per_query,
            mean_expanded: s.mean_expanded,
            preprocess_ms: s.preprocess_ms,
            mean_generated: s.mean_generated,
        }
    }
}

pub fn scen_text(map: &str, grid: &Grid, rows: usize, rule: Rule, sums: &[ScenSummary]) -> String {
    let mut out = String::new();
    let landmarks = sums.first().map_or(0, |s| s.landmarks);
    let bound = if landmarks > 0 {
        format!(", {landmarks} landmarks")
    } else {
        String::new()
    };
    writeln!(
        out,
        "{map} ({}x{}), {rows} scenarios, rule {rule}{bound}",
        grid.width(),
        grid.height(),
    )
    .unwrap();
    writeln!(
        out,
        "{:<8} {:>8} {:>14} {:>12} {:>14} {:>10} {:>15}",
        "algo", "solved", "max rel error", "us/query", "mean expanded", "prep ms", "mean generated"
    )
    .unwrap();
    for s in sums {
        writeln!(
            out,
            "{:<8} {:>8} {:>14.3e} {:>12.2} {:>14.1} {:>10.2} {:>15.1}",
            s.name,
            format!("{}/{}", s.solved, s.rows),
            s.max_rel_error,
            s.us_per_query,
            s.mean_expanded,
            s.preprocess_ms,
            s.mean_generated
        )
        .unwrap();
    }
    out
}

/// `jpiaco path --json`: `found`, the algorithm and rule, then (when found) the metrics,
/// the path and what the algorithm reports of its work.
#[derive(Serialize)]
pub struct PathJson {
    pub found: bool,
    pub algo: &'static str,
    pub rule: &'static str,
    /// With `--robot-radius` or `--max-turn`: the robot planned for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub robot: Option<RobotJson>,
    #[serde(flatten)]
    pub result: Option<FoundPath>,
}

#[derive(Serialize)]
pub struct FoundPath {
    #[serde(flatten)]
    pub metrics: MetricsJson,
    /// `[x, y]` of every cell.
    pub path: Vec<[u32; 2]>,
    /// The paper's 1-based cell numbers.
    pub cells: Vec<u32>,
    #[serde(flatten)]
    pub work: Work,
    /// With `--smooth`: the any-angle shortcut of the path.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub smoothed: Option<SmoothedJson>,
    /// On a ROS map: `[x, y, yaw]` of every cell of `path`, metres and radians
    /// (`RosMapMeta::poses`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub world: Option<Vec<[f64; 3]>>,
}

/// `path --robot-radius`, `--max-turn`: the radius in cells (and metres on a ROS map), the
/// free cells it closed, the turn limit (180: none).
#[derive(Serialize)]
pub struct RobotJson {
    pub radius_cells: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    pub closed_cells: usize,
    pub max_turn_deg: u32,
    /// With `--inflation-radius`: nav2's safety margin, in cells.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inflation: Option<InflationJson>,
}

/// nav2's inflation layer as planned with, in cells.
#[derive(Serialize)]
pub struct InflationJson {
    pub radius_cells: f64,
    pub cost_scaling_per_cell: f64,
}

/// The robot in words, after a comma (empty for none).
pub fn robot_text(robot: Option<&RobotJson>) -> String {
    let Some(r) = robot else {
        return String::new();
    };
    let metres = r.radius_m.map_or(String::new(), |m| format!(" ({m} m)"));
    let margin = r.inflation.as_ref().map_or(String::new(), |m| {
        format!(
            ", inflation radius {:.2} cells (cost scaling {} per cell)",
            m.radius_cells, m.cost_scaling_per_cell
        )
    });
    format!(
        ", robot radius {:.2} cells{metres} ({} free cells closed){margin}, turns of at most {} deg",
        r.radius_cells, r.closed_cells, r.max_turn_deg
    )
}

/// `path --smooth`: the smoothed path's length and its waypoints (cell centres, as `[x, y]`).
#[derive(Serialize)]
pub struct SmoothedJson {
    pub length: f64,
    pub waypoints: Vec<[u32; 2]>,
}

impl FoundPath {
    pub fn new(grid: &Grid, path: &[u32], metrics: &PathMetrics, work: Work) -> Self {
        FoundPath {
            metrics: MetricsJson::from(metrics),
            path: xy(grid, path),
            cells: path.iter().map(|&c| paper_number(c)).collect(),
            work,
            smoothed: None,
            world: None,
        }
    }
}

#[derive(Serialize)]
pub struct MetricsJson {
    length: f64,
    turns: u32,
    total_turn_deg: u32,
    max_turn_deg: u32,
}

impl From<&PathMetrics> for MetricsJson {
    fn from(m: &PathMetrics) -> Self {
        MetricsJson {
            length: m.length,
            turns: m.turns,
            total_turn_deg: m.total_turn_deg,
            max_turn_deg: m.max_turn_deg,
        }
    }
}

/// The work behind a path: an exact search's counts, or a colony's run.
#[derive(Serialize)]
#[serde(untagged)]
pub enum Work {
    Search {
        expanded: u32,
        generated: usize,
        jump_points: Vec<[u32; 2]>,
    },
    Colony {
        iterations: u32,
        stabilized_at: Option<u32>,
        /// The JPS length (`null` when there is none).
        optimal: f64,
    },
}

pub fn xy(grid: &Grid, cells: &[u32]) -> Vec<[u32; 2]> {
    cells
        .iter()
        .map(|&c| {
            let (x, y) = grid.coords(c);
            [x, y]
        })
        .collect()
}

pub fn path_text(
    algo: &str,
    rule: Rule,
    grid: &Grid,
    path: &[u32],
    metrics: &PathMetrics,
) -> String {
    let mut out = String::new();
    writeln!(out, "algorithm {algo}, rule {rule}").unwrap();
    writeln!(
        out,
        "length {:.4}, turns {}, total turn {} deg, largest turn {} deg",
        metrics.length, metrics.turns, metrics.total_turn_deg, metrics.max_turn_deg
    )
    .unwrap();
    let xy: Vec<String> = xy(grid, path)
        .iter()
        .map(|[x, y]| format!("({x},{y})"))
        .collect();
    writeln!(out, "path (x,y): {}", xy.join(" ")).unwrap();
    let nums: Vec<String> = path.iter().map(|&c| paper_number(c).to_string()).collect();
    writeln!(out, "cells (paper numbers): {}", nums.join(" ")).unwrap();
    out
}

pub fn compare_text(r: &CompareReport, rule: Rule, map: &str, timings: Timings) -> String {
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
    for row in &r.rows {
        writeln!(
            out,
            "{:<15} {:>9} {:>9} {:>9} {:>7} {:>6} {:>7} {:>6.1}% {:>7} {:>8}",
            row.name,
            fixed(row.mean_best, 4),
            fixed(row.best, 4),
            fixed(row.ratio, 4),
            fixed(row.mean_turns, 2),
            fixed(row.mean_max_turn_deg, 0),
            fixed(row.mean_stabilized, 1),
            row.arrival_rate * 100.0,
            format!("{}/{}", row.runs_found, row.runs),
            fixed(timings.ms(row.ms_per_iter), 3)
        )
        .unwrap();
    }
    // The custom row's name says only that it is one: what colony it is, in words.
    for row in r.rows.iter().filter(|row| row.name == CUSTOM) {
        writeln!(out, "{}: {}", row.name, row.label).unwrap();
    }
    out
}

/// The best-so-far curve of every row, one line per iteration, for plotting.
pub fn curve_csv(r: &CompareReport) -> String {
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

/// `jpiaco suite --json`.
#[derive(Serialize)]
pub struct SuiteJson<'a> {
    seeds: u32,
    iterations: u32,
    rows: Vec<SuiteRowJson<'a>>,
}

#[derive(Serialize)]
struct SuiteRowJson<'a> {
    map: &'a str,
    side: u32,
    rule: &'static str,
    optimal: f64,
    optimal_turns: u32,
    carved: u32,
    aco: SuiteColonyJson,
    jpiaco: SuiteColonyJson,
    jpiaco_no_seed: SuiteColonyJson,
    jpiaco_paper: SuiteColonyJson,
    oracle: SuiteColonyJson,
    misses: &'a [String],
}

#[derive(Serialize)]
struct SuiteColonyJson {
    ratio: Option<f64>,
    mean_best: Option<f64>,
    mean_turns: Option<f64>,
    final_arrival_rate: f64,
    arrival_rate: f64,
    mean_stabilized: Option<f64>,
    runs_found: u32,
    runs: u32,
    ms_per_iter: Option<f64>,
}

impl SuiteColonyJson {
    fn new(c: &CompareRow, timings: Timings) -> Self {
        SuiteColonyJson {
            ratio: c.ratio,
            mean_best: c.mean_best,
            mean_turns: c.mean_turns,
            final_arrival_rate: c.final_arrival_rate,
            arrival_rate: c.arrival_rate,
            mean_stabilized: c.mean_stabilized,
            runs_found: c.runs_found,
            runs: c.runs,
            ms_per_iter: timings.ms(c.ms_per_iter),
        }
    }
}

impl<'a> SuiteJson<'a> {
    pub fn new(rows: &'a [SuiteRow], seeds: u32, iterations: u32, timings: Timings) -> Self {
        let rows = rows
            .iter()
            .map(|r| SuiteRowJson {
                map: &r.map,
                side: r.side,
                rule: r.rule.name(),
                optimal: r.optimal,
                optimal_turns: r.optimal_turns,
                carved: r.carved,
                aco: SuiteColonyJson::new(&r.aco, timings),
                jpiaco: SuiteColonyJson::new(&r.jpiaco, timings),
                jpiaco_no_seed: SuiteColonyJson::new(&r.no_seed, timings),
                jpiaco_paper: SuiteColonyJson::new(&r.paper, timings),
                oracle: SuiteColonyJson::new(&r.oracle, timings),
                misses: &r.misses,
            })
            .collect();
        SuiteJson {
            seeds,
            iterations,
            rows,
        }
    }
}

/// One progress line of the suite, on stderr while it runs.
pub fn suite_progress(r: &SuiteRow) -> String {
    format!(
        "  {:<14} {:<6} aco {} jpiaco {} (no seed {}, paper {}, oracle {}){}",
        r.map,
        r.rule.name(),
        fixed(r.aco.ratio, 3),
        fixed(r.jpiaco.ratio, 4),
        fixed(r.no_seed.ratio, 4),
        fixed(r.paper.ratio, 3),
        fixed(r.oracle.ratio, 4),
        if r.misses.is_empty() {
            String::new()
        } else {
            format!("  MISSES: {}", r.misses.join("; "))
        }
    )
}

pub fn suite_text(rows: &[SuiteRow], seeds: u32, timings: Timings) -> String {
    let mut out = String::new();
    writeln!(out, "| map | rule | optimal L | fewest turns T | colony | mean best / L | mean turns | final arrival | found | stabilized at | ms / iter |").unwrap();
    writeln!(
        out,
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
    )
    .unwrap();
    for r in rows {
        for (name, c) in [
            ("aco", &r.aco),
            ("jpiaco", &r.jpiaco),
            ("jpiaco_no_seed", &r.no_seed),
            ("jpiaco_paper", &r.paper),
            ("oracle", &r.oracle),
        ] {
            writeln!(
                out,
                "| {} | {} | {:.2} | {} | {name} | {} | {} | {:.0}% | {}/{} | {} | {} |",
                r.map,
                r.rule.name(),
                r.optimal,
                r.optimal_turns,
                fixed(c.ratio, 4),
                fixed(c.mean_turns, 1),
                c.final_arrival_rate * 100.0,
                c.runs_found,
                c.runs,
                fixed(c.mean_stabilized, 1),
                fixed(timings.ms(c.ms_per_iter), 3)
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

/// `jpiaco suite --ablate --json`: the colonies, their summaries and every row.
#[derive(Serialize)]
pub struct AblationJson<'a> {
    seeds: u32,
    iterations: u32,
    colonies: Vec<AblationColonyJson>,
    rows: Vec<AblationRowJson<'a>>,
}

#[derive(Serialize)]
struct AblationColonyJson {
    label: String,
    off: Option<&'static str>,
    jps_seed: bool,
    rows: usize,
    mean_ratio: f64,
    worst_ratio: f64,
    within_target: usize,
    mean_stabilized: f64,
    extra_turns: f64,
    final_arrival: f64,
    ms_per_iter: Option<f64>,
}

#[derive(Serialize)]
struct AblationRowJson<'a> {
    map: &'a str,
    side: u32,
    rule: &'static str,
    optimal: f64,
    optimal_turns: u32,
    colonies: Vec<SuiteColonyJson>,
}

impl<'a> AblationJson<'a> {
    pub fn new(
        colonies: &[Ablation],
        rows: &'a [AblationRow],
        seeds: u32,
        iterations: u32,
        timings: Timings,
    ) -> Self {
        AblationJson {
            seeds,
            iterations,
            colonies: colonies
                .iter()
                .enumerate()
                .map(|(k, a)| {
                    let s = ablation_summary(rows, k);
                    AblationColonyJson {
                        label: a.label(),
                        off: a.off,
                        jps_seed: a.seeded,
                        rows: s.rows,
                        mean_ratio: s.mean_ratio,
                        worst_ratio: s.worst_ratio,
                        within_target: s.within_target,
                        mean_stabilized: s.mean_stabilized,
                        extra_turns: s.extra_turns,
                        final_arrival: s.final_arrival,
                        ms_per_iter: timings.ms(s.ms_per_iter),
                    }
                })
                .collect(),
            rows: rows
                .iter()
                .map(|r| AblationRowJson {
                    map: &r.map,
                    side: r.side,
                    rule: r.rule.name(),
                    optimal: r.optimal,
                    optimal_turns: r.optimal_turns,
                    colonies: r
                        .colonies
                        .iter()
                        .map(|c| SuiteColonyJson::new(c, timings))
                        .collect(),
                })
                .collect(),
        }
    }
}

/// One progress line of the ablation: per colony, mean best / L, mean turns, stabilized at
/// and ms per iteration on the row.
pub fn ablation_progress(colonies: &[Ablation], r: &AblationRow) -> String {
    let cells: Vec<String> = colonies
        .iter()
        .zip(&r.colonies)
        .map(|(a, c)| {
            format!(
                "{} {} t{} s{} {:.2}ms",
                a.label(),
                fixed(c.ratio, 4),
                fixed(c.mean_turns, 1),
                fixed(c.mean_stabilized, 1),
                c.ms_per_iter
            )
        })
        .collect();
    format!(
        "  {:<14} {:<6} L {:.2} T {}: {}",
        r.map,
        r.rule.name(),
        r.optimal,
        r.optimal_turns,
        cells.join(", ")
    )
}

/// The ablation's summary table (Markdown): one line per colony over every row.
pub fn ablation_text(
    colonies: &[Ablation],
    rows: &[AblationRow],
    seeds: u32,
    timings: Timings,
) -> String {
    let mut out = String::new();
    writeln!(out, "| JPIACO | mean best / L | worst row | rows within target | turns beyond T | stabilized at | final arrival | ms / iter |").unwrap();
    writeln!(out, "| --- | --- | --- | --- | --- | --- | --- | --- |").unwrap();
    for (k, a) in colonies.iter().enumerate() {
        let s = ablation_summary(rows, k);
        writeln!(
            out,
            "| {} | {:.4} | {:.4} | {}/{} | {:.1} | {:.1} | {:.0}% | {} |",
            a.label(),
            s.mean_ratio,
            s.worst_ratio,
            s.within_target,
            s.rows,
            s.extra_turns,
            s.mean_stabilized,
            s.final_arrival * 100.0,
            fixed(timings.ms(s.ms_per_iter), 2)
        )
        .unwrap();
    }
    writeln!(out).unwrap();
    writeln!(
        out,
        "{} rows (maps x rules), {seeds} seeds each",
        rows.len()
    )
    .unwrap();
    out
}

/// `dynamic --json`: per change, the new optimum and each colony's recovery.
#[derive(Serialize)]
pub struct DynamicJson<'a> {
    events: Vec<DynamicEventJson<'a>>,
}

#[derive(Serialize)]
struct DynamicEventJson<'a> {
    iteration: u32,
    optimal: f64,
    rows: Vec<DynamicRowJson<'a>>,
}

#[derive(Serialize)]
struct DynamicRowJson<'a> {
    name: &'a str,
    recovered_runs: u32,
    runs: u32,
    mean_recovery: Option<f64>,
    mean_best_after: Option<f64>,
}

impl<'a> DynamicJson<'a> {
    /// The document of `reports`.
    pub fn new(reports: &'a [jpiaco::experiment::dynamic::EventReport]) -> Self {
        DynamicJson {
            events: reports
                .iter()
                .map(|r| DynamicEventJson {
                    iteration: r.iteration,
                    optimal: r.optimal,
                    rows: r
                        .rows
                        .iter()
                        .map(|row| DynamicRowJson {
                            name: row.name,
                            recovered_runs: row.recovered_runs,
                            runs: row.runs,
                            mean_recovery: row.mean_recovery,
                            mean_best_after: row.mean_best_after,
                        })
                        .collect(),
                })
                .collect(),
        }
    }
}

/// `dynamic`'s table: one line per change and colony.
pub fn dynamic_text(
    reports: &[jpiaco::experiment::dynamic::EventReport],
    map: &str,
    seeds: u32,
) -> String {
    let mut out = format!(
        "{map}: {} change(s), {seeds} seeds; recovered = best within {:.0}% of the new optimum\n\
         | before iteration | new optimum | colony | recovered | mean iterations to recover | mean best at the next change |\n\
         | --- | --- | --- | --- | --- | --- |\n",
        reports.len(),
        (jpiaco::session::RECOVERY_FACTOR - 1.0) * 100.0
    );
    for r in reports {
        for row in &r.rows {
            out += &format!(
                "| {} | {:.4} | {} | {}/{} | {} | {} |\n",
                r.iteration,
                r.optimal,
                row.name,
                row.recovered_runs,
                row.runs,
                row.mean_recovery.map_or("-".into(), |m| format!("{m:.1}")),
                row.mean_best_after
                    .map_or("-".into(), |m| format!("{m:.4}")),
            );
        }
    }
    out
}

/// `jpiaco run`'s summary: where the report went and what the run found.
#[derive(Serialize)]
pub struct RunJson<'a> {
    pub report: &'a str,
    pub iterations: usize,
    pub events: usize,
    pub optimal: f64,
    pub boards: Vec<RunBoardJson<'a>>,
}

/// One board of [`RunJson`].
#[derive(Serialize)]
pub struct RunBoardJson<'a> {
    pub name: &'a str,
    pub best_length: Option<f64>,
}

impl<'a> RunJson<'a> {
    pub fn new(path: &'a str, r: &'a jpiaco::session::report::RunReport) -> Self {
        RunJson {
            report: path,
            iterations: r.iterations.len(),
            events: r.events.len(),
            optimal: r.events.last().map_or(r.optimal, |e| e.optimal),
            boards: r
                .best
                .iter()
                .map(|b| RunBoardJson {
                    name: &b.board,
                    best_length: b.length,
                })
                .collect(),
        }
    }

    pub fn text(&self) -> String {
        let bests: Vec<String> = self
            .boards
            .iter()
            .map(|b| {
                let l = b.best_length.map_or("-".into(), |l| format!("{l:.4}"));
                format!("{} best {l}", b.name)
            })
            .collect();
        format!(
            "wrote {}: {} iterations ({} changes of the map during the run); {}; optimal {:.4}\n",
            self.report,
            self.iterations,
            self.events,
            bests.join(", "),
            self.optimal
        )
    }
}

/// `jpiaco replay --json`.
#[derive(Serialize)]
pub struct ReplayJson<'a> {
    pub report: &'a str,
    pub iterations: usize,
    pub events: usize,
    pub reproduced: bool,
    pub difference: Option<String>,
}
