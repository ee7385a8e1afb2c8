//! The quality suite on many machines: the shard files and their merge.
//!
//! `jpiaco suite --shard K/N` prints a shard file (one shard's rows, with everything a merge
//! must check) and `jpiaco suite merge` puts the shards back together into the rows of one
//! whole run.
//!
//! A shard file carries each row's results in full (every field the table, the JSON and
//! the ablation's summaries read; not the per-iteration curves, which neither prints), so
//! the merge prints with the same code as a whole run and its output is that run's, byte
//! for byte when timings are hidden.

use jpiaco::colony::params::Value as ParamValue;
use jpiaco::experiment::suite::{AblationRow, Shard, SuiteMap, SuiteRow, ABLATION_VARIANT};
use jpiaco::experiment::{ablation_variants, suite_variants, Ablation, CompareRow, Timings};
use jpiaco::session::report::params_json;
use jpiaco::{Params, Rule};
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

/// The `format` field of every shard file.
pub const SHARD_FORMAT: &str = "jpiaco-suite-shard";
/// The shard format version this build writes and reads.
pub const SHARD_VERSION: u32 = 1;

/// Which run a shard is part of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShardKind {
    /// `jpiaco suite`.
    Suite,
    /// `jpiaco suite --ablate`.
    Ablation,
}

impl ShardKind {
    fn name(self) -> &'static str {
        match self {
            ShardKind::Suite => "the suite",
            ShardKind::Ablation => "the ablation (--ablate)",
        }
    }
}

/// What decides a run's rows and their results: shards merge only when these are equal.
/// The maps are the names the run covers (after `--sides`, `--maps` and `--no-movingai`),
/// so two command lines that pick the same maps merge.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunArgs {
    /// The maps, in table order.
    pub maps: Vec<String>,
    /// The rules, in table order.
    pub rules: Vec<String>,
    /// Runs per colony and row (seeds 1..=N).
    pub seeds: u32,
    /// The base parameters (the colony options), field by field as a run report has them.
    pub params: Map<String, Value>,
}

impl RunArgs {
    pub fn new(maps: &[SuiteMap], rules: &[Rule], seeds: u32, base: &Params) -> RunArgs {
        RunArgs {
            maps: maps.iter().map(|m| m.name.clone()).collect(),
            rules: rules.iter().map(|r| r.name().to_string()).collect(),
            seeds,
            params: params_json(base),
        }
    }

    /// The first argument in which `self` and `other` differ, in words (`None`: equal).
    fn difference(&self, other: &RunArgs) -> Option<String> {
        if self.maps != other.maps {
            return Some(format!(
                "maps {} vs {}",
                self.maps.join(","),
                other.maps.join(",")
            ));
        }
        if self.rules != other.rules {
            return Some(format!(
                "--rules {} vs {}",
                self.rules.join(","),
                other.rules.join(",")
            ));
        }
        if self.seeds != other.seeds {
            return Some(format!("--seeds {} vs {}", self.seeds, other.seeds));
        }
        let keys = self.params.keys().chain(other.params.keys());
        for k in keys {
            let (a, b) = (self.params.get(k), other.params.get(k));
            if a != b {
                let v = |x: Option<&Value>| x.map_or("absent".to_string(), Value::to_string);
                return Some(format!("parameter {k} {} vs {}", v(a), v(b)));
            }
        }
        None
    }

    /// The base parameters back from their JSON form.
    fn base(&self) -> Result<Params, String> {
        let mut fields = Vec::new();
        for (k, v) in &self.params {
            let v = match v {
                Value::Number(n) => ParamValue::Num(n.as_f64().unwrap_or(f64::NAN)),
                Value::String(s) => ParamValue::Str(s.clone()),
                Value::Bool(b) => ParamValue::Bool(*b),
                Value::Null => ParamValue::Null,
                Value::Array(_) | Value::Object(_) => {
                    return Err(format!(
                        "parameter {k}: must be a number, word, switch or null"
                    ))
                }
            };
            fields.push((k.as_str(), v));
        }
        Params::default()
            .with_fields(fields)
            .map_err(|e| format!("parameter {}: {}", e.field, e.message))
    }
}

/// One colony's results on one row, every field of [`CompareRow`] but its name and curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ShardColony {
    label: String,
    runs_found: u32,
    runs: u32,
    mean_best: Option<f64>,
    best: Option<f64>,
    ratio: Option<f64>,
    mean_turns: Option<f64>,
    mean_max_turn_deg: Option<f64>,
    mean_total_turn_deg: Option<f64>,
    mean_stabilized: Option<f64>,
    arrival_rate: f64,
    final_arrival_rate: f64,
    /// `null` when the shard ran with `--no-timings`.
    ms_per_iter: Option<f64>,
}

impl ShardColony {
    fn new(c: &CompareRow, timings: Timings) -> ShardColony {
        ShardColony {
            label: c.label.clone(),
            runs_found: c.runs_found,
            runs: c.runs,
            mean_best: c.mean_best,
            best: c.best,
            ratio: c.ratio,
            mean_turns: c.mean_turns,
            mean_max_turn_deg: c.mean_max_turn_deg,
            mean_total_turn_deg: c.mean_total_turn_deg,
            mean_stabilized: c.mean_stabilized,
            arrival_rate: c.arrival_rate,
            final_arrival_rate: c.final_arrival_rate,
            ms_per_iter: timings.ms(c.ms_per_iter),
        }
    }

    /// The row again, named `name`; a hidden time reads 0 (the merge hides it too).
    fn row(self, name: &'static str) -> CompareRow {
        CompareRow {
            name,
            label: self.label,
            runs_found: self.runs_found,
            runs: self.runs,
            mean_best: self.mean_best,
            best: self.best,
            ratio: self.ratio,
            mean_turns: self.mean_turns,
            mean_max_turn_deg: self.mean_max_turn_deg,
            mean_total_turn_deg: self.mean_total_turn_deg,
            mean_stabilized: self.mean_stabilized,
            arrival_rate: self.arrival_rate,
            final_arrival_rate: self.final_arrival_rate,
            ms_per_iter: self.ms_per_iter.unwrap_or(0.0),
            curve: Vec::new(),
        }
    }
}

/// One row (map and rule) of a shard.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ShardRow {
    /// The row's index in the whole run's table (0-based).
    index: usize,
    map: String,
    side: u32,
    rule: String,
    optimal: f64,
    optimal_turns: u32,
    /// The suite's rows only: walls carved to connect start and goal.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    carved: Option<u32>,
    /// The colonies, in the order of the suite's (or the ablation's) colonies.
    colonies: Vec<ShardColony>,
    /// The suite's rows only: the targets the row misses.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    misses: Option<Vec<String>>,
}

/// A shard file (see the module doc).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShardFile {
    /// Always [`SHARD_FORMAT`].
    format: String,
    /// [`SHARD_VERSION`] of the build that wrote it.
    version: u32,
    /// The program and version that wrote it (for people; not checked).
    generator: String,
    kind: ShardKind,
    /// `K/N`.
    shard: String,
    args: RunArgs,
    /// Rows of the whole run, over all shards.
    total_rows: usize,
    /// Whether the shard's times were kept (false: it ran with `--no-timings`).
    timings: bool,
    rows: Vec<ShardRow>,
}

impl ShardFile {
    fn new(
        kind: ShardKind,
        shard: Shard,
        args: RunArgs,
        total_rows: usize,
        timings: Timings,
        rows: Vec<ShardRow>,
    ) -> ShardFile {
        ShardFile {
            format: SHARD_FORMAT.into(),
            version: SHARD_VERSION,
            generator: format!("jpiaco {}", env!("CARGO_PKG_VERSION")),
            kind,
            shard: shard.to_string(),
            args,
            total_rows,
            timings: timings == Timings::Shown,
            rows,
        }
    }

    /// The shard of a suite run.
    pub fn suite(
        shard: Shard,
        args: RunArgs,
        total_rows: usize,
        timings: Timings,
        rows: &[(usize, SuiteRow)],
    ) -> ShardFile {
        let rows = rows
            .iter()
            .map(|(index, r)| ShardRow {
                index: *index,
                map: r.map.clone(),
                side: r.side,
                rule: r.rule.name().into(),
                optimal: r.optimal,
                optimal_turns: r.optimal_turns,
                carved: Some(r.carved),
                colonies: [&r.aco, &r.jpiaco, &r.no_seed, &r.paper, &r.oracle]
                    .into_iter()
                    .map(|c| ShardColony::new(c, timings))
                    .collect(),
                misses: Some(r.misses.clone()),
            })
            .collect();
        ShardFile::new(ShardKind::Suite, shard, args, total_rows, timings, rows)
    }

    /// The shard of an ablation run.
    pub fn ablation(
        shard: Shard,
        args: RunArgs,
        total_rows: usize,
        timings: Timings,
        rows: &[(usize, AblationRow)],
    ) -> ShardFile {
        let rows = rows
            .iter()
            .map(|(index, r)| ShardRow {
                index: *index,
                map: r.map.clone(),
                side: r.side,
                rule: r.rule.name().into(),
                optimal: r.optimal,
                optimal_turns: r.optimal_turns,
                carved: None,
                colonies: r
                    .colonies
                    .iter()
                    .map(|c| ShardColony::new(c, timings))
                    .collect(),
                misses: None,
            })
            .collect();
        ShardFile::new(ShardKind::Ablation, shard, args, total_rows, timings, rows)
    }
}

/// The fields read before the rest, so that another file or version is named as such.
#[derive(Deserialize)]
struct Header {
    format: Option<String>,
    version: Option<u32>,
}

/// A shard file read and checked on its own.
struct Read {
    path: String,
    file: ShardFile,
    shard: Shard,
}

fn read(path: &str, text: &str) -> Result<Read, String> {
    let header: Header = serde_json::from_str(text)
        .map_err(|e| format!("{path}: not a suite shard (not a JSON object: {e})"))?;
    if header.format.as_deref() != Some(SHARD_FORMAT) {
        return Err(format!(
            "{path}: not a suite shard ({}, a shard's is {SHARD_FORMAT:?}); shards are what \
             `jpiaco suite --shard K/N` prints",
            header
                .format
                .map_or("no format field".into(), |f| format!("format {f:?}"))
        ));
    }
    if header.version != Some(SHARD_VERSION) {
        return Err(format!(
            "{path}: shard format version {}; this jpiaco reads version {SHARD_VERSION}",
            header.version.map_or("absent".into(), |v| v.to_string())
        ));
    }
    let file: ShardFile = serde_json::from_str(text).map_err(|e| format!("{path}: {e}"))?;
    let shard = Shard::parse(&file.shard).map_err(|e| format!("{path}: shard: {e}"))?;
    Ok(Read {
        path: path.to_string(),
        file,
        shard,
    })
}

/// The merged rows of every shard, in table order.
pub enum Merged {
    Suite {
        rows: Vec<SuiteRow>,
        seeds: u32,
        iterations: u32,
        timings: Timings,
    },
    Ablation {
        colonies: Vec<Ablation>,
        rows: Vec<AblationRow>,
        seeds: u32,
        iterations: u32,
        timings: Timings,
    },
}

/// Merges shard files (`(path, text)`), refusing shards that do not make one run: another
/// kind, other arguments or another N, a shard missing or given twice, a row missing or
/// out of place. `timings` is the merge's `--no-timings`; times are also hidden when any
/// shard ran without them.
pub fn merge(files: &[(String, String)], timings: Timings) -> Result<Merged, String> {
    let shards = files
        .iter()
        .map(|(p, t)| read(p, t))
        .collect::<Result<Vec<_>, _>>()?;
    let Some(first) = shards.first() else {
        return Err("no shard file to merge".into());
    };
    let n = first.shard.n();
    let mut by_k: Vec<Option<&Read>> = vec![None; n as usize];
    for s in &shards {
        if s.file.kind != first.file.kind {
            return Err(format!(
                "{} is a shard of {}, {} of {}; a merge takes the shards of one run",
                s.path,
                s.file.kind.name(),
                first.path,
                first.file.kind.name()
            ));
        }
        if let Some(d) = first.file.args.difference(&s.file.args) {
            return Err(format!(
                "{} and {} ran with other suite arguments ({d}); a merge takes the shards of \
                 one command line",
                first.path, s.path
            ));
        }
        if s.shard.n() != n {
            return Err(format!(
                "{} is shard {} but {} is shard {}; a merge takes the shards of one N",
                s.path, s.shard, first.path, first.shard
            ));
        }
        if s.file.total_rows != first.file.total_rows {
            return Err(format!(
                "{} has {} rows in all but {} has {}; a merge takes the shards of one run",
                s.path, s.file.total_rows, first.path, first.file.total_rows
            ));
        }
        let slot = &mut by_k[(s.shard.k() - 1) as usize];
        if let Some(other) = slot {
            return Err(format!(
                "{} and {} are both shard {}; a merge takes every shard K/{n} once",
                other.path, s.path, s.shard
            ));
        }
        *slot = Some(s);
    }
    let missing: Vec<String> = (1..=n)
        .filter(|&k| by_k[(k - 1) as usize].is_none())
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "shard {} missing; a merge takes every shard K/{n} for K in 1..={n} once",
            missing.join(", ")
        ));
    }
    let total = first.file.total_rows;
    let mut rows: Vec<Option<(&Read, &ShardRow)>> = vec![None; total];
    for s in &shards {
        for r in &s.file.rows {
            if r.index >= total || !s.shard.holds(r.index) {
                return Err(format!(
                    "{}: row {} is not shard {}'s (of {total} rows, it holds every {n}th from \
                     row {})",
                    s.path,
                    r.index,
                    s.shard,
                    s.shard.k() - 1
                ));
            }
            if rows[r.index].replace((s, r)).is_some() {
                return Err(format!("{}: row {} given twice", s.path, r.index));
            }
        }
    }
    if let Some(i) = rows.iter().position(Option::is_none) {
        let owner = by_k[i % n as usize].map_or("", |s| s.path.as_str());
        return Err(format!(
            "{owner}: row {i} (of {total}) missing; is the file cut short?"
        ));
    }
    let args = &first.file.args;
    let base = args.base().map_err(|e| format!("{}: {e}", first.path))?;
    let timings = if shards.iter().all(|s| s.file.timings) {
        timings
    } else {
        Timings::Hidden
    };
    let rows = rows.into_iter().flatten();
    Ok(match first.file.kind {
        ShardKind::Suite => {
            let names = suite_variants(&base).map(|v| v.name);
            let rows = rows
                .map(|(s, r)| suite_row(r, &names).map_err(|e| format!("{}: {e}", s.path)))
                .collect::<Result<_, _>>()?;
            Merged::Suite {
                rows,
                seeds: args.seeds,
                iterations: base.iterations,
                timings,
            }
        }
        ShardKind::Ablation => {
            let colonies = ablation_variants(&base);
            let rows = rows
                .map(|(s, r)| {
                    ablation_row(r, colonies.len()).map_err(|e| format!("{}: {e}", s.path))
                })
                .collect::<Result<_, _>>()?;
            Merged::Ablation {
                colonies,
                rows,
                seeds: args.seeds,
                iterations: base.iterations,
                timings,
            }
        }
    })
}

fn rule_of(r: &ShardRow) -> Result<Rule, String> {
    Rule::parse(&r.rule).map_err(|e| format!("row {}: rule: {e}", r.index))
}

fn suite_row(r: &ShardRow, names: &[&'static str; 5]) -> Result<SuiteRow, String> {
    let rule = rule_of(r)?;
    let (Some(carved), Some(misses)) = (r.carved, r.misses.clone()) else {
        return Err(format!(
            "row {}: a suite row has carved and misses",
            r.index
        ));
    };
    let colonies: [&ShardColony; 5] =
        r.colonies
            .iter()
            .collect::<Vec<_>>()
            .try_into()
            .map_err(|_| {
                format!(
                    "row {}: {} colonies, a suite row has {}",
                    r.index,
                    r.colonies.len(),
                    names.len()
                )
            })?;
    let [aco, jpiaco, no_seed, paper, oracle] =
        std::array::from_fn(|i| colonies[i].clone().row(names[i]));
    Ok(SuiteRow {
        map: r.map.clone(),
        side: r.side,
        rule,
        optimal: r.optimal,
        optimal_turns: r.optimal_turns,
        carved,
        aco,
        jpiaco,
        no_seed,
        paper,
        oracle,
        misses,
    })
}

fn ablation_row(r: &ShardRow, colonies: usize) -> Result<AblationRow, String> {
    if r.colonies.len() != colonies {
        return Err(format!(
            "row {}: {} colonies, the ablation of these parameters has {colonies}",
            r.index,
            r.colonies.len()
        ));
    }
    Ok(AblationRow {
        map: r.map.clone(),
        side: r.side,
        rule: rule_of(r)?,
        optimal: r.optimal,
        optimal_turns: r.optimal_turns,
        colonies: r
            .colonies
            .iter()
            .map(|c| c.clone().row(ABLATION_VARIANT))
            .collect(),
    })
}
