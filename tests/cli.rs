#![cfg(not(target_arch = "wasm32"))]
//! The `jpiaco` binary: outputs, JSON fields, exit codes and messages.

mod common;

use std::process::{Command, Output};
use std::time::{Duration, Instant};

use serde_json::Value;

fn jpiaco(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_jpiaco"))
        .args(args)
        .output()
        .expect("run jpiaco")
}

fn map(name: &str) -> String {
    common::map_path(name).to_string_lossy().into_owned()
}

fn json(out: &Output) -> Value {
    assert!(
        out.status.success(),
        "exit {:?}: {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON object")
}

/// Runs and expects `code` with a one-line message on stderr containing `needle`.
fn fails(args: &[&str], code: i32, needle: &str) {
    let out = jpiaco(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(code), "{args:?}: {err}");
    assert!(err.contains(needle), "{args:?}: {err:?} lacks {needle:?}");
    assert!(!err.contains("panicked"), "{err}");
}

fn tmp_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("jpiaco-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn scen_on_arena_is_exact_for_both() {
    let v = json(&jpiaco(&[
        "scen",
        &map("arena.map"),
        &map("arena.map.scen"),
        "--json",
    ]));
    let algos = v["algorithms"].as_array().unwrap();
    assert_eq!(algos.len(), 2);
    for a in algos {
        assert_eq!(a["solved"], 160, "{a}");
        assert!(a["max_rel_error"].as_f64().unwrap() <= 1e-5, "{a}");
        assert!(a["us_per_query"].as_f64().unwrap() > 0.0);
        assert!(a["mean_expanded"].as_f64().unwrap() > 0.0);
    }
    assert_eq!(algos[0]["name"], "jps");
    assert_eq!(algos[1]["name"], "astar");
    let text = jpiaco(&[
        "scen",
        &map("arena.map"),
        &map("arena.map.scen"),
        "--algo",
        "jps",
    ]);
    assert!(text.status.success());
    assert!(String::from_utf8_lossy(&text.stdout).contains("160/160"));
}

#[test]
fn path_reports_length_turns_and_cells() {
    for (algo, rule, want) in [
        ("jps", "strict", Some(37.8995)),
        ("astar", "cut", Some(34.3848)),
        ("jpiaco", "strict", None),
        ("aco", "cut", None),
    ] {
        let v = json(&jpiaco(&[
            "path",
            &map("classic20.txt"),
            "--from",
            "0,0",
            "--to",
            "19,19",
            "--algo",
            algo,
            "--rule",
            rule,
            "--seed",
            "4",
            "--iters",
            "30",
            "--json",
        ]));
        assert_eq!(v["found"], true);
        let len = v["length"].as_f64().unwrap();
        if let Some(w) = want {
            assert!((len - w).abs() < 1e-4, "{algo}: {len}");
        } else {
            let optimal = v["optimal"].as_f64().unwrap();
            assert!(len >= optimal - 1e-9);
        }
        let path = v["path"].as_array().unwrap();
        assert_eq!(path[0], serde_json::json!([0, 0]));
        assert_eq!(path.last().unwrap(), &serde_json::json!([19, 19]));
        assert_eq!(v["cells"][0], 1);
        assert_eq!(
            v["cells"].as_array().unwrap().last().unwrap(),
            &serde_json::json!(400)
        );
        assert!(v["turns"].as_u64().is_some() && v["max_turn_deg"].as_u64().is_some());
    }
}

fn f64_of(r: &Value, k: &str) -> f64 {
    r[k].as_f64()
        .unwrap_or_else(|| panic!("{k} missing in {r}"))
}

/// The compare claim of the planner-core issue, for both diagonal rules.
#[test]
fn compare_jpiaco_beats_classic_on_classic20() {
    for (rule, optimal) in [("strict", 37.8995), ("cut", 34.3848)] {
        let curve = tmp_file(&format!("curve-{rule}.csv"), "");
        let v = json(&jpiaco(&[
            "compare",
            &map("classic20.txt"),
            "--from",
            "0,0",
            "--to",
            "19,19",
            "--seeds",
            "20",
            "--rule",
            rule,
            "--json",
            "--curve",
            &curve,
        ]));
        assert!((v["optimal"].as_f64().unwrap() - optimal).abs() < 1e-4);
        let rows = v["rows"].as_array().unwrap();
        let names: Vec<&str> = rows.iter().map(|r| r["name"].as_str().unwrap()).collect();
        assert_eq!(
            names,
            [
                "aco",
                "jpiaco",
                "jps_seed",
                "turn_heuristic",
                "reward_punish",
                "max_min",
                "field_heuristic",
                "jpiaco_paper",
                "jpiaco_no_field",
                "jpiaco_no_fewest_seed",
                "jpiaco_no_tie_break",
                "jpiaco_no_elite"
            ]
        );
        // The fewest turns of any optimal path (DESIGN 8: 7 under strict).
        if rule == "strict" {
            assert_eq!(v["optimal_turns"], 7, "{v}");
        }
        for r in rows {
            let a = r["final_arrival_rate"].as_f64().unwrap();
            assert!((0.0..=1.0).contains(&a), "{r}");
        }
        assert!(f64_of(&rows[1], "final_arrival_rate") >= 0.5, "{}", rows[1]);
        let (aco, jp) = (&rows[0], &rows[1]);
        let f = |r: &Value, k: &str| r[k].as_f64().unwrap();
        assert!(f(jp, "mean_best") <= optimal * 1.01, "{rule}: {jp}");
        assert!(
            f(jp, "mean_turns") < f(aco, "mean_turns"),
            "{rule}: {jp} vs {aco}"
        );
        assert!(
            f(jp, "mean_stabilized") < f(aco, "mean_stabilized"),
            "{rule}"
        );
        for r in rows {
            assert!(
                f(r, "best") >= optimal - 1e-4 && f(r, "ratio") >= 1.0 - 1e-6,
                "{r}"
            );
            assert!(f(r, "ms_per_iter") > 0.0);
        }
        let csv = std::fs::read_to_string(&curve).unwrap();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 101);
        assert!(lines[0].starts_with("iteration,aco,jpiaco"));
        // Best-so-far curves never rise.
        let col = |k: usize| -> Vec<f64> {
            lines[1..]
                .iter()
                .filter_map(|l| l.split(',').nth(k)?.parse().ok())
                .collect()
        };
        for k in 1..=6 {
            let c = col(k);
            assert!(
                c.windows(2).all(|w| w[1] <= w[0] + 1e-9),
                "column {k} rises"
            );
        }
    }
}

#[test]
fn unreachable_goal_exits_1_quickly() {
    let walled = tmp_file("walled.txt", "00100\n00100\n00100\n00100\n00100\n");
    for cmd in ["path", "compare"] {
        let t0 = Instant::now();
        fails(
            &[cmd, &walled, "--from", "0,0", "--to", "4,4"],
            1,
            "unreachable",
        );
        assert!(
            t0.elapsed() < Duration::from_secs(1),
            "{cmd} took {:?}",
            t0.elapsed()
        );
    }
    fails(
        &[
            "path", &walled, "--from", "0,0", "--to", "4,4", "--algo", "astar",
        ],
        1,
        "unreachable",
    );
    fails(
        &[
            "path", &walled, "--from", "0,0", "--to", "4,4", "--algo", "jpiaco",
        ],
        1,
        "unreachable",
    );
}

#[test]
fn bad_input_exits_2_with_a_message() {
    let m = map("classic20.txt");
    let bad_map = tmp_file("bad.map", "type octile\nheight 2\nwidth 2\nmap\n..\n.X\n");
    let ragged = tmp_file("ragged.txt", "000\n00\n");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["path", &m, "--from", "6,0", "--to", "19,19"], "wall"),
        (
            vec!["path", &m, "--from", "0,0", "--to", "20,19"],
            "outside",
        ),
        (
            vec!["path", &m, "--from", "-1,0", "--to", "19,19"],
            "outside",
        ),
        (vec!["path", &m, "--from", "0;0", "--to", "19,19"], "X,Y"),
        (
            vec!["path", &bad_map, "--from", "0,0", "--to", "1,0"],
            "line 6",
        ),
        (
            vec!["path", &ragged, "--from", "0,0", "--to", "1,0"],
            "line 2",
        ),
        (
            vec!["path", "/nonexistent.map", "--from", "0,0", "--to", "1,0"],
            "cannot read",
        ),
        (
            vec![
                "compare", &m, "--from", "0,0", "--to", "19,19", "--alpha", "-1",
            ],
            "alpha",
        ),
        (
            vec![
                "compare", &m, "--from", "0,0", "--to", "19,19", "--rho", "1.5",
            ],
            "rho",
        ),
        (
            vec![
                "compare", &m, "--from", "0,0", "--to", "19,19", "--rho", "0",
            ],
            "rho",
        ),
        (
            vec![
                "compare", &m, "--from", "0,0", "--to", "19,19", "--ants", "0",
            ],
            "ants",
        ),
        (
            vec![
                "compare", &m, "--from", "0,0", "--to", "19,19", "--ants", "-3",
            ],
            "--ants",
        ),
        (
            vec![
                "compare", &m, "--from", "0,0", "--to", "19,19", "--seeds", "0",
            ],
            "--seeds",
        ),
        (
            vec![
                "path", &m, "--from", "0,0", "--to", "19,19", "--rule", "diag",
            ],
            "strict",
        ),
        (
            vec![
                "path", &m, "--from", "0,0", "--to", "19,19", "--algo", "dfs",
            ],
            "--algo",
        ),
        (
            vec!["path", &m, "--from", "0,0", "--to", "19,19", "--bogus", "1"],
            "unknown option",
        ),
        (vec!["scen", &m], "MAP SCEN"),
        (vec!["fly"], "unknown command"),
        (vec![], "no command"),
    ];
    for (args, needle) in cases {
        fails(&args, 2, needle);
    }
}
