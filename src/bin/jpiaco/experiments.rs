//! The experiments over seeds: `compare`, `dynamic` and `suite`.
//!
//! `compare` runs the comparison's rows on one map, `dynamic` a change script on both
//! colonies, `suite` the quality suite, its ablation, its shards and their merge.

use jpiaco::colony::{preset_variants, robot_grid, Variant, CUSTOM};
use jpiaco::experiment::dynamic;
use jpiaco::experiment::suite;
use jpiaco::experiment::{compare, default_threads, table2_variants};
use jpiaco::formats::ros::Placement;
use jpiaco::formats::script::parse_events;
use jpiaco::grid::{Grid, Rule};
use jpiaco::{Params, Searcher};

use crate::args::{CompareArgs, DynamicArgs, Endpoints, MergeArgs, SuiteArgs, SuiteCmd};
use crate::colony_opts::ColonyArgs;
use crate::report::{self, json_line, json_pretty, Timings};
use crate::{load_placed_map, read_text, shard, Fail};

/// What `compare` and `dynamic` start from: the map, start and goal cells, and the base
/// parameters; an unreachable goal is refused before any colony work.
pub(crate) fn experiment_inputs(
    map: &str,
    ends: &Endpoints,
    rule: Rule,
    colony: &ColonyArgs,
) -> Result<(Grid, u32, u32, Params, Option<Placement>), Fail> {
    let placed = load_placed_map(map)?;
    let (start, goal) = ends.cells(&placed.grid)?;
    let mut base = colony
        .params(Params::default(), rule)
        .map_err(Fail::BadInput)?;
    placed.robot_in_cells(&mut base, colony)?;
    // The robot's map (its closed cells blocked), with its endpoints checked on it; the
    // colonies take the map as painted and close the same cells themselves.
    let open = robot_grid(placed.grid.clone(), start, goal, &base)?;
    if !Searcher::new()
        .optimum(&open, start, goal, rule, base.max_turn)
        .found
    {
        return Err(Fail::from(jpiaco::Error::Unreachable { start, goal }));
    }
    let placement = placed.ros.map(|m| m.placement());
    Ok((placed.grid, start, goal, base, placement))
}

/// The rows of `compare` on `base`: `--variants` as named, else the Table 2 rows.
fn compare_rows(names: &[String], base: &Params) -> Result<Vec<Variant>, Fail> {
    if names.is_empty() {
        Ok(table2_variants(base))
    } else {
        preset_variants(names, base).map_err(|m| Fail::BadInput(format!("--variants: {m}")))
    }
}

pub(crate) fn cmd_compare(a: CompareArgs) -> Result<String, Fail> {
    let rule = a.rule.rule;
    let (grid, start, goal, base, _) = experiment_inputs(&a.map, &a.ends, rule, &a.colony)?;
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

pub(crate) fn cmd_dynamic(a: DynamicArgs) -> Result<String, Fail> {
    let (grid, start, goal, base, _) = experiment_inputs(&a.map, &a.ends, a.rule.rule, &a.colony)?;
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

pub(crate) fn cmd_suite(a: SuiteArgs) -> Result<String, Fail> {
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
        return Err(Fail::Differs(format!(
            "{missed} suite rows miss their targets"
        )));
    }
    Ok(out)
}

pub(crate) fn cmd_suite_merge(a: MergeArgs) -> Result<String, Fail> {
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
