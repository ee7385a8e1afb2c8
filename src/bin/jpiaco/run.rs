//! The page's run from the command line: `run` writes a run report, `replay` checks one.
//!
//! `run` runs both colonies side by side as the page does; `replay` runs a report again
//! from its first state and says whether every iteration came out the same.

use jpiaco::formats::script::parse_events;
use jpiaco::session::report::{RunReport, MAX_REPORT_BYTES};
use jpiaco::session::{Boards, Session};

use crate::args::{ReplayArgs, RunArgs};
use crate::experiments::experiment_inputs;
use crate::report::{self, json_line};
use crate::{read_text, Fail};

pub(crate) fn cmd_run(a: RunArgs) -> Result<String, Fail> {
    let (grid, start, goal, base, placement) =
        experiment_inputs(&a.map, &a.ends, a.rule.rule, &a.colony)?;
    let events = match &a.events {
        Some(path) => {
            parse_events(&read_text(path)?).map_err(|e| Fail::BadInput(format!("{path}: {e}")))?
        }
        None => Vec::new(),
    };
    let mut p = Session::from_grid(grid, base);
    // On a ROS map the report carries its placement and each best path in metres.
    p.set_placement(placement);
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

pub(crate) fn cmd_replay(a: ReplayArgs) -> Result<String, Fail> {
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
