//! The native half of the determinism check: replays every fixture case and compares the
//! outputs with the checked-in ones (`UPDATE_FIXTURES=1` rewrites them).
#![cfg(not(target_arch = "wasm32"))]

#[path = "common/fixture.rs"]
mod fixture;

use jpiaco::colony::params::Value;
use jpiaco::formats::map::parse_map;
use jpiaco::grid::generate;
use jpiaco::session::{Boards, Session};
use jpiaco::Params;

const PATH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/determinism.txt"
);

/// The case's run, on a lone planner or as its board of the comparison session (the other
/// board runs beside it and must not disturb it).
fn run(case: &fixture::Case, boards: Boards) -> String {
    let parts: Vec<&str> = case.map.split(':').collect();
    let grid = match parts[0] {
        "classic20" => parse_map(fixture::CLASSIC20).unwrap(),
        "random" => generate::random_obstacles(
            parts[1].parse().unwrap(),
            parts[2].parse().unwrap(),
            parts[3].parse().unwrap(),
            parts[4].parse().unwrap(),
        )
        .unwrap(),
        "maze" => generate::maze(
            parts[1].parse().unwrap(),
            parts[2].parse().unwrap(),
            parts[3].parse().unwrap(),
        )
        .unwrap(),
        other => panic!("unknown map {other}"),
    };
    let base = if case.variant == "aco" {
        Params::classic()
    } else {
        Params::default()
    };
    // As the wasm half does: start from classic20, then load the case's map (which keeps
    // start and goal on the free cells nearest their old places).
    let mut p = Session::from_grid(parse_map(fixture::CLASSIC20).unwrap(), base.clone());
    p.load_grid(grid);
    let params = base
        .with_fields([
            ("rule", Value::Str(case.rule.clone())),
            ("seed", Value::Num(case.seed as f64)),
            ("deadEnd", Value::Str(case.dead_end.clone())),
        ])
        .unwrap();
    p.set_params(params).unwrap();
    p.set_boards(boards);
    let b = match boards {
        Boards::Single => 0,
        _ => p.board_index(&case.variant).unwrap(),
    };
    let mut last = None;
    for k in 1..=case.iters {
        if let Some((at, [x0, y0, x1, y1])) = case.edit {
            if at + 1 == k {
                p.paint_line(x0, y0, x1, y1, true).unwrap();
            }
        }
        last = Some(p.step_boards().unwrap().swap_remove(b));
    }
    let st = last.expect("at least one iteration");
    let c = &p.colonies()[b];
    fixture::outputs(
        st.best.map(|m| m.length),
        st.stabilized_at,
        c.ant_cells(),
        c.best_path(),
    )
}

#[test]
fn native_runs_match_the_fixture() {
    let text = std::fs::read_to_string(PATH).unwrap();
    let cases = fixture::parse(&text);
    assert!(cases.len() >= 6);
    let mut out: Vec<String> = text
        .lines()
        .filter(|l| l.starts_with('#'))
        .map(String::from)
        .collect();
    let mut mismatches = Vec::new();
    for case in &cases {
        let got = run(case, Boards::Single);
        if run(case, Boards::Comparison) != got {
            mismatches.push(format!("{} (as a board of the comparison)", case.inputs()));
        }
        let want = format!(
            "length={} stabilized={} ants={} path={}",
            case.length_bits.as_deref().unwrap_or("?"),
            case.stabilized.as_deref().unwrap_or("?"),
            case.ants.as_deref().unwrap_or("?"),
            case.path.as_deref().unwrap_or("?")
        );
        if got != want {
            mismatches.push(case.inputs());
        }
        out.push(format!("{} {got}", case.inputs()));
    }
    if std::env::var_os("UPDATE_FIXTURES").is_some() {
        std::fs::write(PATH, out.join("\n") + "\n").unwrap();
        return;
    }
    assert!(
        mismatches.is_empty(),
        "runs differ from tests/fixtures/determinism.txt (rerun with UPDATE_FIXTURES=1 only if the change is intended): {mismatches:#?}"
    );
}
