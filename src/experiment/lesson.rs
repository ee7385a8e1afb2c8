//! A lesson's claims decided: the one place that reads a step's run (its run report, every
//! iteration of both boards) and says whether each claim held, with the value measured.
//! The page calls [`evaluate`] on its own run through wasm; `jpiaco lesson check` runs
//! every step natively ([`run_step`]) for each seed and counts ([`check`]), so both give
//! the same verdict for the same seed.

use crate::error::Error;
use crate::experiment::dynamic::trace;
use crate::experiment::run_parallel;
use crate::formats::lesson::{Claim, Lesson, LessonStep};
use crate::session::report::RunReport;
use crate::session::{Boards, Session, RECOVERY_FACTOR};

/// A path counts as optimal when its length is within this share of L (lengths are sums
/// of 1 and √2, so an optimal path and JPS's differ by rounding at most).
pub const OPTIMAL_TOLERANCE: f64 = 1e-9;

/// A claim passes `lesson check` when it holds on at least this share of the seeds (8 of 10).
pub const PASS_SHARE: f64 = 0.8;

/// One claim on one run: whether it held, the value measured (an iteration, best/L, a
/// count of turns; `None` when there was nothing to measure) and the measurement in words.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    /// Whether the claim held.
    pub holds: bool,
    /// The measured value.
    pub value: Option<f64>,
    /// What was measured, in words ("reached L at iteration 3").
    pub measured: String,
}

/// The optimal length at iteration `i` (1-based): the run's first, or that of the last
/// change made before `i`.
fn optimal_at(run: &RunReport, i: u32) -> f64 {
    run.events
        .iter()
        .rev()
        .find(|e| e.iteration < i)
        .map_or(run.optimal, |e| e.optimal)
}

/// Board `b`'s best length at iteration `i` over L then (`None`: no path yet).
fn ratio_at(run: &RunReport, b: usize, i: u32) -> Option<f64> {
    let row = run.iterations.get(i as usize - 1)?;
    Some(row.boards[b].best_length? / optimal_at(run, i))
}

/// The iteration board `b`'s best last changed at, as the page's "Stabilized at" counts
/// it: the last iteration whose best (length and turns) is not the one before it.
pub fn stabilized_at(run: &RunReport, b: usize) -> Option<u32> {
    let best = |k: usize| {
        let s = &run.iterations[k].boards[b];
        s.best_length.map(|l| (l, s.best_turns))
    };
    let last = run.iterations.len().checked_sub(1)?;
    best(last)?;
    (0..=last)
        .rev()
        .find(|&k| k == 0 || best(k) != best(k - 1))
        .map(|k| k as u32 + 1)
}

/// Board `b`'s best turns at the end of the run.
fn final_turns(run: &RunReport, b: usize) -> Option<u32> {
    run.iterations.last()?.boards[b].best_turns
}

/// Whether `claim` held on `run` (a comparison run of the step), and what was measured.
/// `before` is the step before's run with the same seed (for `stabilizesEarlier`).
pub fn evaluate(claim: &Claim, run: &RunReport, before: Option<&RunReport>) -> Verdict {
    let b = claim.board_index();
    let n = run.iterations.len() as u32;
    let verdict = |holds: bool, value: Option<f64>, measured: String| Verdict {
        holds,
        value,
        measured,
    };
    match claim {
        Claim::ReachesOptimum { by, .. } => {
            let first = (1..=n)
                .find(|&i| ratio_at(run, b, i).is_some_and(|r| r <= 1.0 + OPTIMAL_TOLERANCE));
            match first {
                Some(i) => verdict(
                    i <= *by,
                    Some(i as f64),
                    format!("reached L at iteration {i}"),
                ),
                None => verdict(
                    false,
                    None,
                    match ratio_at(run, b, n) {
                        Some(r) => {
                            format!("did not reach L in {n} iterations (best/L {r:.4} at the end)")
                        }
                        None => format!("no ant arrived in {n} iterations"),
                    },
                ),
            }
        }
        Claim::BestWithin { after, ratio, .. } | Claim::BestAbove { after, ratio, .. } => {
            let within = matches!(claim, Claim::BestWithin { .. });
            match ratio_at(run, b, *after) {
                Some(r) => {
                    let holds = if within {
                        r <= ratio + OPTIMAL_TOLERANCE
                    } else {
                        r > ratio + OPTIMAL_TOLERANCE
                    };
                    verdict(
                        holds,
                        Some(r),
                        format!("best/L {r:.4} after {after} iterations"),
                    )
                }
                None => verdict(
                    !within,
                    None,
                    format!("no ant arrived by iteration {after}"),
                ),
            }
        }
        Claim::StabilizesEarlier { .. } => {
            let now = stabilized_at(run, b);
            let then = before.and_then(|r| stabilized_at(r, b));
            let name = |k: Option<u32>| k.map_or("never".to_string(), |k| k.to_string());
            verdict(
                matches!((now, then), (Some(a), Some(z)) if a < z),
                now.map(f64::from),
                format!(
                    "stabilized at {} (the step before: {})",
                    name(now),
                    name(then)
                ),
            )
        }
        Claim::FewerTurns { .. } => {
            let (mine, other) = (final_turns(run, b), final_turns(run, 1 - b));
            let name = |t: Option<u32>| t.map_or("no path".to_string(), |t| format!("{t} turns"));
            verdict(
                matches!((mine, other), (Some(m), Some(o)) if m < o),
                mine.map(f64::from),
                format!("{} (the other board: {})", name(mine), name(other)),
            )
        }
        Claim::Recovers { within, .. } => {
            let back = format!(
                "back within {:.0}% of the new L",
                (RECOVERY_FACTOR - 1.0) * 100.0
            );
            let mut at: Vec<u32> = run.events.iter().map(|e| e.iteration + 1).collect();
            at.dedup();
            if at.is_empty() {
                return verdict(false, None, "no change was made during the run".into());
            }
            let (per_change, _) = trace(run, &at);
            let slowest = per_change
                .iter()
                .map(|boards| boards[b].0)
                .try_fold(0, |m, r| r.map(|r| m.max(r)));
            match slowest {
                Some(k) => verdict(
                    k <= *within,
                    Some(k as f64),
                    format!(
                        "{back} {k} iteration{} after the change at iteration {}",
                        if k == 1 { "" } else { "s" },
                        at.iter().map(u32::to_string).collect::<Vec<_>>().join(", ")
                    ),
                ),
                None => verdict(false, None, format!("not {back} before the run ended")),
            }
        }
    }
}

/// Runs lesson step `step` natively as the page runs it: its map preset loaded, its
/// parameters with run seed `seed`, both boards, its scripted changes taken before the
/// iterations they name; the run's report.
pub fn run_step(step: &LessonStep, seed: u64) -> Result<RunReport, Error> {
    let m = &step.map;
    let mut s = Session::new(1, 1)?;
    s.set_boards(Boards::Comparison);
    // A lesson fills in a generated preset's size and density (`LessonMap::filled`); a
    // step without claims may leave the map's seed to chance, as the page does.
    s.load_preset(
        &m.preset,
        m.width.unwrap_or(1),
        m.height.unwrap_or(1),
        m.density.unwrap_or(0.0),
        m.seed.unwrap_or(0),
    )?;
    let mut params = step.params.clone();
    params.seed = seed;
    let iterations = params.iterations;
    s.set_params(params)?;
    s.reset()?;
    s.run_script(&step.events, iterations)
        .map_err(|e| Error::argument("events", e.to_string()))?;
    s.run_report()
}

/// Every claim of a step over the seeds.
#[derive(Clone, Debug, PartialEq)]
pub struct ClaimRecord {
    /// The claim and its sentence.
    pub claim: Claim,
    /// The sentence.
    pub text: String,
    /// Per seed, in the order asked: the seed and the verdict.
    pub runs: Vec<(u64, Verdict)>,
}

impl ClaimRecord {
    /// Seeds it held on.
    pub fn held(&self) -> usize {
        self.runs.iter().filter(|(_, v)| v.holds).count()
    }

    /// The share of seeds it held on.
    pub fn rate(&self) -> f64 {
        self.held() as f64 / self.runs.len().max(1) as f64
    }

    /// Whether it passes: held on at least [`PASS_SHARE`] of the seeds.
    pub fn passes(&self) -> bool {
        self.rate() >= PASS_SHARE - OPTIMAL_TOLERANCE
    }
}

/// A step's claims over the seeds.
#[derive(Clone, Debug, PartialEq)]
pub struct StepRecord {
    /// The step's title.
    pub title: String,
    /// Its claims, in the file's order.
    pub claims: Vec<ClaimRecord>,
}

/// Runs every step of `lesson` for each of `seeds` (the seeds spread over `threads`),
/// each step's claims decided on its run and the step before's with the same seed.
pub fn check(lesson: &Lesson, seeds: &[u64], threads: usize) -> Result<Vec<StepRecord>, Error> {
    let runs = run_parallel(seeds.to_vec(), threads, |seed| {
        let mut before: Option<RunReport> = None;
        let mut verdicts = Vec::new();
        for (k, step) in lesson.steps.iter().enumerate() {
            let run = run_step(step, seed).map_err(|e| {
                Error::argument("lesson", format!("step {} ({:?}): {e}", k + 1, step.title))
            })?;
            let v: Vec<Verdict> = step
                .claims
                .iter()
                .map(|c| evaluate(&c.claim, &run, before.as_ref()))
                .collect();
            verdicts.push(v);
            before = Some(run);
        }
        Ok::<_, Error>(verdicts)
    });
    let mut steps: Vec<StepRecord> = lesson
        .steps
        .iter()
        .map(|s| StepRecord {
            title: s.title.clone(),
            claims: s
                .claims
                .iter()
                .map(|c| ClaimRecord {
                    claim: c.claim.clone(),
                    text: c.text.clone(),
                    runs: Vec::new(),
                })
                .collect(),
        })
        .collect();
    for (&seed, run) in seeds.iter().zip(runs) {
        for (step, verdicts) in steps.iter_mut().zip(run?) {
            for (claim, v) in step.claims.iter_mut().zip(verdicts) {
                claim.runs.push((seed, v));
            }
        }
    }
    Ok(steps)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::lesson::parse_lesson;

    fn lesson(claims: &str, preset: &str) -> Lesson {
        parse_lesson(&format!(
            r#"{{"format": "jpiaco-lesson", "version": 1, "title": "t", "steps": [
                {{"title": "a", "text": "x", "map": {{"preset": "classic20"}}, "preset": "classic", "params": {{"iterations": 40}}}},
                {{"title": "b", "text": "y", "map": {{"preset": "classic20"}}, "preset": "{preset}",
                  "params": {{"iterations": 40}}, "events": "20 block 10,2 10,9\n", "claims": [{claims}]}}]}}"#
        ))
        .unwrap()
    }

    #[test]
    fn the_record_gives_the_stats_the_page_shows() {
        let l = lesson("", "jpiaco");
        let run = run_step(&l.steps[0], 3).unwrap();
        let mut s = Session::new(1, 1).unwrap();
        s.set_boards(Boards::Comparison);
        s.load_preset("classic20", 1, 1, 0.0, 0).unwrap();
        s.set_params(crate::Params {
            seed: 3,
            ..l.steps[0].params.clone()
        })
        .unwrap();
        s.reset().unwrap();
        s.step_many(40).unwrap();
        for (b, c) in s.colonies().iter().enumerate() {
            assert_eq!(stabilized_at(&run, b), c.stabilized_at(), "board {b}");
        }
        assert_eq!(run.iterations.len(), 40);
    }

    #[test]
    fn claims_are_decided_from_the_run() {
        let l = lesson(
            r#"{"kind": "reachesOptimum", "by": 40}, {"kind": "bestWithin", "after": 40, "ratio": 1.0},
               {"kind": "bestAbove", "board": "aco", "after": 40, "ratio": 1.0},
               {"kind": "fewerTurns"}, {"kind": "recovers", "within": 20},
               {"kind": "stabilizesEarlier"}, {"kind": "reachesOptimum", "board": "aco", "by": 1}"#,
            "jpiaco",
        );
        let before = run_step(&l.steps[0], 1).unwrap();
        let run = run_step(&l.steps[1], 1).unwrap();
        assert_eq!(run.events.len(), 1);
        assert_eq!(
            run.events[0].iteration, 19,
            "the wall falls before iteration 20"
        );
        let v: Vec<Verdict> = l.steps[1]
            .claims
            .iter()
            .map(|c| evaluate(&c.claim, &run, Some(&before)))
            .collect();
        // JPIACO is seeded with the optimal path: optimal from iteration 1, and again
        // right after the wall (it seeds the new optimum).
        assert!(v[0].holds && v[0].value == Some(1.0), "{v:?}");
        assert!(v[1].holds, "{v:?}");
        assert!(v[4].holds && v[4].value.unwrap() <= 2.0, "{v:?}");
        assert!(v[4].measured.contains("at iteration 20"), "{v:?}");
        // The classic colony does not find L in its first iteration.
        assert!(!v[6].holds, "{v:?}");
        for x in &v {
            assert!(!x.measured.is_empty());
        }
        let texts: Vec<&str> = l.steps[1].claims.iter().map(|c| c.text.as_str()).collect();
        assert!(
            texts[0].starts_with("JPIACO (right board) reaches"),
            "{texts:?}"
        );
        assert!(
            texts[2].starts_with("After 40 iterations, Classic ACO (left board)"),
            "{texts:?}"
        );
    }

    #[test]
    fn check_counts_each_claim_over_the_seeds() {
        let l = lesson(
            r#"{"kind": "reachesOptimum", "by": 1}, {"kind": "reachesOptimum", "board": "aco", "by": 1}"#,
            "jpiaco",
        );
        let steps = check(&l, &[1, 2, 3], 2).unwrap();
        assert!(steps[0].claims.is_empty());
        let [true_one, false_one] = &steps[1].claims[..] else {
            panic!("two claims")
        };
        assert_eq!((true_one.held(), true_one.passes()), (3, true));
        assert_eq!((false_one.held(), false_one.passes()), (0, false));
        assert_eq!(
            true_one.runs.iter().map(|(s, _)| *s).collect::<Vec<_>>(),
            [1, 2, 3]
        );
    }
}
