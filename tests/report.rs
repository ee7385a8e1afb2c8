//! Run reports (`src/session/report.rs`): a run with changes during it, written, read back and
//! replayed, gives the same run; bad reports are refused with a message naming the part.

use jpiaco::grid::generate;
use jpiaco::session::report::{RunReport, MAX_REPORT_BYTES};
use jpiaco::session::{Boards, Session};
use jpiaco::Params;

/// A comparison run on a random 40x40 map with two changes during it (a wall, then a moved
/// goal), 40 iterations.
fn edited_run() -> Session {
    edited_run_on(Boards::Comparison)
}

/// [`edited_run`] on `boards`.
fn edited_run_on(boards: Boards) -> Session {
    let mut p = Session::comparison(40, 40).unwrap();
    p.set_boards(boards);
    p.load_connected(generate::random_obstacles(40, 40, 0.2, 3).unwrap());
    p.set_params(Params {
        ants: 15,
        iterations: 40,
        seed: 11,
        ..Params::default()
    })
    .unwrap();
    for _ in 0..12 {
        p.step_boards().unwrap();
    }
    p.paint_line(20, 0, 20, 30, true).unwrap();
    p.apply_edits().unwrap();
    for _ in 0..10 {
        p.step_boards().unwrap();
    }
    p.set_cell(20, 10, false).unwrap();
    let g = p.grid().nearest_free(35, 20).unwrap();
    p.set_goal(g.0, g.1).unwrap();
    while p.iteration() < 40 {
        p.step_boards().unwrap();
    }
    p
}

#[test]
fn a_report_read_back_and_replayed_is_the_same_run() {
    let p = edited_run();
    let report = p.run_report().unwrap();
    assert_eq!(report.iterations.len(), 40);
    assert_eq!(report.events.len(), 2);
    assert_eq!(report.boards, ["aco", "jpiaco"]);
    let text = report.to_json();
    let read = RunReport::parse(&text).unwrap();
    assert!(
        read == report,
        "JSON round trip, every number bit for bit: {:?}",
        report.first_difference(&read)
    );
    let again = Session::replay_report(&read).unwrap();
    let replayed = again.run_report().unwrap();
    assert_eq!(report.first_difference(&replayed), None);
    assert!(replayed == report);
    assert_eq!(again.grid(), p.grid());
    // A changed number is found and named.
    let mut other = report.clone();
    other.iterations[17].boards[1].arrived += 1;
    let diff = report.first_difference(&other).unwrap();
    assert!(
        diff.contains("iteration 18") && diff.contains("jpiaco"),
        "{diff}"
    );
    // A lone planner's run round-trips too.
    let mut lone = Session::new(12, 12).unwrap();
    lone.step_many(5).unwrap();
    let r = lone.run_report().unwrap();
    assert_eq!(r.boards, ["colony"]);
    let back = Session::replay_report(&RunReport::parse(&r.to_json()).unwrap()).unwrap();
    assert_eq!(back.boards(), Boards::Single);
    assert!(back.run_report().unwrap() == r);
}

#[test]
fn no_report_without_a_run_or_past_its_iterations() {
    let mut p = Session::comparison(10, 10).unwrap();
    assert_eq!(p.run_report().unwrap_err().kind(), "report");
    p.set_params(Params {
        iterations: 3,
        ..Params::default()
    })
    .unwrap();
    p.step_many(3).unwrap();
    assert!(p.run_report().is_ok());
    p.step().unwrap();
    let e = p.run_report().unwrap_err();
    assert!(e.to_string().contains("past its 3 iterations"), "{e}");
}

/// `text` is refused as a report, with a message that contains `says`.
fn refused(text: &str, says: &str) {
    let e = RunReport::parse(text).unwrap_err();
    assert_eq!(e.kind(), "report", "{e}");
    assert!(e.to_string().contains(says), "{says:?} not in: {e}");
}

#[test]
fn bad_reports_are_refused_naming_what_is_wrong() {
    let p = edited_run();
    let good = p.run_report().unwrap().to_json();
    let with = |f: &dyn Fn(&mut serde_json::Value)| {
        let mut v: serde_json::Value = serde_json::from_str(&good).unwrap();
        f(&mut v);
        v.to_string()
    };
    refused(&good[..good.len() / 2], "cut short");
    refused(
        "{\"format\": \"jpiaco-run-report\", \"version\": 1,,}",
        "line 1",
    );
    refused("[1, 2, 3]", "not a run report");
    refused("", "cut short");
    refused(&with(&|v| v["format"] = "csv".into()), "not a run report");
    refused(&with(&|v| v["version"] = 2.into()), "version 2");
    refused(&with(&|v| v["version"] = 1e300.into()), "version");
    refused(
        &with(&|v| v["iterations"][3]["boards"][0]["arrived"] = 1e300.into()),
        "not valid",
    );
    refused(&with(&|v| v["width"] = 4_000_000_000u64.into()), "width");
    refused(&with(&|v| v["params"]["ants"] = 7.into()), "params.ants");
    refused(&with(&|v| v["params"]["antz"] = 7.into()), "params.antz");
    refused(
        &with(&|v| v["link"] = "<script>alert(1)</script>".into()),
        "link",
    );
    refused(
        &with(&|v| v["best"][1]["path"][0] = serde_json::json!([400, 2])),
        "outside the 40x40 map",
    );
    refused(
        &with(&|v| v["events"][0]["iteration"] = 99.into()),
        "events[0]",
    );
    refused(
        &with(&|v| v["iterations"][5]["iteration"] = 9.into()),
        "iterations[5]",
    );
    refused(&with(&|v| v["surprise"] = true.into()), "unknown field");
    refused(&with(&|v| v["boards"] = serde_json::json!([])), "empty");
    refused(
        &" ".repeat(MAX_REPORT_BYTES + 1),
        "the largest accepted is 16 MB",
    );
    // Markup in a free-text field is kept as text (the page shows it as text).
    let r = RunReport::parse(&with(&|v| v["generator"] = "<b>x</b>".into())).unwrap();
    assert_eq!(r.generator, "<b>x</b>");
    // Boards that are no session's cannot be replayed.
    let mut odd = r.clone();
    odd.boards = vec!["pso".into(), "jpiaco".into()];
    odd.best[0].board = "pso".into();
    let e = Session::replay_report(&odd).err().unwrap();
    assert!(e.to_string().contains("a session runs"), "{e}");
}

/// A report written when the default JPIACO read the distance field (`jpiaco run
/// maps/classic20.txt --from 0,0 --to 19,19 --events maps/events/classic20-wall.txt --iters
/// 40` at commit 3c20372): it still opens, its link keeps the
/// parameters it recorded (the field on, the switches added since off), and it replays
/// exactly.
#[test]
fn a_report_made_before_the_new_defaults_replays_under_its_own_parameters() {
    let text = include_str!("fixtures/report-field-heuristic-defaults.json");
    let report = RunReport::parse(text).unwrap();
    let link = jpiaco::formats::link::decode(&report.link).unwrap();
    let p = &link.params;
    assert!(p.field_heuristic && p.jps_seed);
    for name in jpiaco::colony::params::ADDED_SWITCHES {
        let on = p.fields().into_iter().find(|(n, _)| n == name).unwrap().1;
        assert_eq!(on, jpiaco::colony::params::Value::Bool(false), "{name}");
    }
    assert_ne!(p, &Params::default(), "the defaults have changed since");
    let replayed = Session::replay_report(&report)
        .unwrap()
        .run_report()
        .unwrap();
    assert_eq!(report.first_difference(&replayed), None);
}

/// Terrain painted during a run (mud on a river map, then mud cleared and a wall on it):
/// the changes carry their costs, the report replays them exactly, and a run without
/// terrain changes writes no `costs` at all (its reports are what they always were).
#[test]
fn terrain_painted_during_a_run_is_in_the_report_and_replays() {
    let mut p = Session::comparison(40, 40).unwrap();
    p.load_connected(generate::river(40, 40, 5).unwrap());
    p.set_params(Params {
        ants: 15,
        iterations: 30,
        seed: 4,
        ..Params::default()
    })
    .unwrap();
    let before = p.grid().costs().unwrap().to_vec();
    for _ in 0..8 {
        p.step_boards().unwrap();
    }
    assert!(p.paint_cost_line(2, 5, 30, 5, 7).unwrap() > 0);
    let record = p.apply_edits().unwrap().unwrap();
    assert!(!record.costs.is_empty() && record.costs.iter().all(|&(_, c)| c == 7));
    assert!(record.freed.is_empty() && record.blocked.is_empty());
    for _ in 0..6 {
        p.step_boards().unwrap();
    }
    // Back to plain ground on half of it, and a wall over a muddy cell: the wall is a
    // block, not a cost; the plain cells are costs of 1.
    p.paint_cost_line(2, 5, 15, 5, 1).unwrap();
    let wy = 5;
    let wx = (16..=30)
        .find(|&x| p.grid().cost(p.grid().index(x, wy)) == 7)
        .unwrap();
    assert!(p.set_cell(wx, wy, true).unwrap());
    while p.iteration() < 30 {
        p.step_boards().unwrap();
    }
    let report = p.run_report().unwrap();
    assert_eq!(report.events.len(), 2);
    let second = &report.events[1];
    assert!(second.costs.iter().all(|&[_, _, c]| c == 1));
    assert_eq!(second.blocked, [[wx, wy]]);
    assert!(!second.costs.iter().any(|&[x, y, _]| (x, y) == (wx, wy)));
    let text = report.to_json();
    assert!(text.contains("\"costs\""));
    let read = RunReport::parse(&text).unwrap();
    assert!(read == report);
    let again = Session::replay_report(&read).unwrap();
    assert_eq!(report.first_difference(&again.run_report().unwrap()), None);
    assert_eq!(again.grid(), p.grid());
    assert_ne!(p.grid().costs().unwrap(), &before[..]);
    // A bad cost is refused naming the event.
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["events"][0]["costs"][0][2] = 12.into();
    refused(&v.to_string(), "events[0]");
    // No terrain change: no "costs" in the JSON.
    let plain = edited_run().run_report().unwrap().to_json();
    assert!(
        !plain.contains("costs"),
        "a run without terrain changes writes no costs"
    );
}

/// The page steps each board of the comparison in a worker of its own: each board run alone
/// with the same map, parameters and changes at the same iterations is that board of the
/// comparison, bit for bit, and the boards' reports merged are the comparison's report.
#[test]
fn the_boards_run_apart_and_merged_are_the_comparison() {
    let whole = edited_run().run_report().unwrap();
    let parts: Vec<RunReport> = ["aco", "jpiaco"]
        .iter()
        .map(|b| {
            let p = edited_run_on(Boards::of_comparison(b).unwrap());
            assert_eq!(p.boards().names(), [*b]);
            p.run_report().unwrap()
        })
        .collect();
    assert_eq!(parts[0].boards, ["aco"]);
    let merged = RunReport::merge(&parts).unwrap();
    assert_eq!(whole.first_difference(&merged), None);
    assert_eq!(merged.to_json(), whole.to_json());
    // A part's report replays alone, as the board it ran.
    let again = Session::replay_report(&parts[1]).unwrap();
    assert_eq!(
        parts[1].first_difference(&again.run_report().unwrap()),
        None
    );
    // The comparison's report taken apart is the boards' reports (the page's workers go on
    // from their board's part of a report opened on the page), and merges back.
    for (b, part) in ["aco", "jpiaco"].iter().zip(&parts) {
        assert_eq!(
            whole.part(b).unwrap().to_json(),
            part.to_json(),
            "board {b}"
        );
    }
    let apart: Vec<RunReport> = ["jpiaco", "aco"]
        .iter()
        .map(|b| whole.part(b).unwrap())
        .collect();
    assert_eq!(RunReport::merge(&apart).unwrap().boards, ["jpiaco", "aco"]);
    let e = whole.part("colony").unwrap_err().to_string();
    assert!(
        e.contains("no board \"colony\": its boards are [\"aco\", \"jpiaco\"]"),
        "{e}"
    );
}

#[test]
fn reports_of_other_runs_are_not_merged() {
    let part = |b: &str| {
        edited_run_on(Boards::of_comparison(b).unwrap())
            .run_report()
            .unwrap()
    };
    let (aco, jpiaco) = (part("aco"), part("jpiaco"));
    let says = |parts: &[RunReport], what: &str| {
        let e = RunReport::merge(parts).unwrap_err().to_string();
        assert!(e.contains(what), "{e:?} should say {what:?}");
    };
    says(&[], "no reports to merge");
    says(&[aco.clone(), aco.clone()], "runs board \"aco\" again");
    let mut other = jpiaco.clone();
    other.events.pop();
    says(
        &[aco.clone(), other],
        "report 2 of 2 is of another run than report 1: its changes",
    );
    let mut shorter = jpiaco.clone();
    shorter.iterations.pop();
    says(&[aco.clone(), shorter], "its iterations differ");
    let e = Boards::of_comparison("colony").unwrap_err().to_string();
    assert!(e.contains("its boards are aco, jpiaco"), "{e}");
}
