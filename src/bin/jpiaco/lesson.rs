//! `jpiaco lesson check`: a lesson file's claims decided natively over seeds.
//!
//! Every step runs on each seed and each claim's rate is printed; exit 1 when one holds on
//! fewer than `PASS_SHARE` of them.

use std::fmt::Write as _;
use std::ops::RangeInclusive;

use jpiaco::experiment::default_threads;
use jpiaco::experiment::lesson::{check, StepRecord, PASS_SHARE};
use jpiaco::formats::lesson::parse_lesson;
use serde::Serialize;

use crate::report::json_pretty;
use crate::{read_text, Fail};

/// The seeds `--seeds` may ask for.
const LESSON_SEEDS: RangeInclusive<u32> = 1..=1000;

/// `jpiaco lesson ...`.
#[derive(clap::Subcommand)]
pub enum LessonCmd {
    /// Runs every step of a lesson file natively (its map, parameters and scripted
    /// changes, both boards, as the page runs it) for seeds 1..=N and prints each claim's
    /// rate; exit 1 when a claim holds on fewer than 80% of the seeds.
    #[command(
        args_override_self = true,
        after_help = "A step's claims are decided from its run (docs/lessons.md); \
                      stabilizesEarlier compares with the step before run with the same seed."
    )]
    Check(CheckArgs),
}

#[derive(clap::Args)]
pub struct CheckArgs {
    /// The lesson file (JSON, format jpiaco-lesson).
    file: String,
    /// Run seeds 1..=N (the `seed` parameter of every step).
    #[arg(long, value_name = "N", default_value_t = 10,
          value_parser = clap::value_parser!(u32).range(*LESSON_SEEDS.start() as i64..=*LESSON_SEEDS.end() as i64))]
    seeds: u32,
    /// Only this run seed (as the page runs a step with seed S), instead of 1..=N.
    #[arg(long, value_name = "S", conflicts_with = "seeds")]
    seed: Option<u64>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct SeedJson<'a> {
    seed: u64,
    holds: bool,
    value: Option<f64>,
    measured: &'a str,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct ClaimJson<'a> {
    kind: &'static str,
    board: &'a str,
    text: &'a str,
    held: usize,
    runs: usize,
    rate: f64,
    passes: bool,
    seeds: Vec<SeedJson<'a>>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct StepJson<'a> {
    step: usize,
    title: &'a str,
    claims: Vec<ClaimJson<'a>>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct CheckJson<'a> {
    file: &'a str,
    seeds: &'a [u64],
    pass_share: f64,
    passes: bool,
    steps: Vec<StepJson<'a>>,
}

fn json<'a>(file: &'a str, seeds: &'a [u64], steps: &'a [StepRecord]) -> CheckJson<'a> {
    CheckJson {
        file,
        seeds,
        pass_share: PASS_SHARE,
        passes: steps.iter().all(|s| s.claims.iter().all(|c| c.passes())),
        steps: steps
            .iter()
            .enumerate()
            .map(|(k, s)| StepJson {
                step: k + 1,
                title: &s.title,
                claims: s
                    .claims
                    .iter()
                    .map(|c| ClaimJson {
                        kind: c.claim.kind(),
                        board: c.claim.board(),
                        text: &c.text,
                        held: c.held(),
                        runs: c.runs.len(),
                        rate: c.rate(),
                        passes: c.passes(),
                        seeds: c
                            .runs
                            .iter()
                            .map(|(seed, v)| SeedJson {
                                seed: *seed,
                                holds: v.holds,
                                value: v.value,
                                measured: &v.measured,
                            })
                            .collect(),
                    })
                    .collect(),
            })
            .collect(),
    }
}

fn text(file: &str, seeds: &[u64], steps: &[StepRecord]) -> String {
    let mut out = String::new();
    let which = match seeds {
        [one] => format!("seed {one}"),
        _ => format!("seeds {}..{}", seeds[0], seeds[seeds.len() - 1]),
    };
    let _ = writeln!(out, "lesson check {file}: {} steps, {which}", steps.len());
    for (k, s) in steps.iter().enumerate() {
        let _ = writeln!(out, "step {}: {}", k + 1, s.title);
        if s.claims.is_empty() {
            let _ = writeln!(out, "  (no claims)");
        }
        for c in &s.claims {
            let mark = if c.passes() { "ok  " } else { "FAIL" };
            let _ = writeln!(
                out,
                "  {mark} {:>3.0}% ({}/{}) {}",
                c.rate() * 100.0,
                c.held(),
                c.runs.len(),
                c.text
            );
            // The first seed's measurement, and every seed it failed on.
            for (i, (seed, v)) in c.runs.iter().enumerate() {
                if i == 0 || !v.holds {
                    let held = if v.holds { "held" } else { "failed" };
                    let _ = writeln!(out, "         seed {seed}: {held}, {}", v.measured);
                }
            }
        }
    }
    out
}

/// `lesson check`: the table or JSON on stdout; exit 1 (with the claims that failed on
/// stderr) when a claim holds on fewer than [`PASS_SHARE`] of the seeds.
pub fn cmd_lesson(cmd: LessonCmd) -> Result<String, Fail> {
    let LessonCmd::Check(a) = cmd;
    let lesson = parse_lesson(&read_text(&a.file)?)
        .map_err(|e| Fail::BadInput(format!("{}: {e}", a.file)))?;
    let seeds: Vec<u64> = match a.seed {
        Some(s) => vec![s],
        None => (1..=a.seeds as u64).collect(),
    };
    let steps = check(&lesson, &seeds, default_threads())?;
    let out = if a.json {
        json_pretty(&json(&a.file, &seeds, &steps))
    } else {
        text(&a.file, &seeds, &steps)
    };
    let failed: Vec<String> = steps
        .iter()
        .enumerate()
        .flat_map(|(k, s)| {
            s.claims.iter().filter(|c| !c.passes()).map(move |c| {
                format!(
                    "step {}: \"{}\" held on {} of {} seeds",
                    k + 1,
                    c.text,
                    c.held(),
                    c.runs.len()
                )
            })
        })
        .collect();
    if failed.is_empty() {
        return Ok(out);
    }
    print!("{out}");
    Err(Fail::Differs(format!(
        "{} claim(s) held on fewer than {:.0}% of the seeds:\n  {}",
        failed.len(),
        PASS_SHARE * 100.0,
        failed.join("\n  ")
    )))
}
