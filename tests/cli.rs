#![cfg(not(target_arch = "wasm32"))]
//! The `jpiaco` binary: outputs, JSON fields, exit codes and messages.

mod common;

use std::ffi::OsString;
use std::os::unix::ffi::OsStringExt;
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
        let expanded = a["mean_expanded"].as_f64().unwrap();
        assert!(expanded > 0.0);
        let generated = a["mean_generated"].as_f64().unwrap();
        assert!(generated > 0.0, "{a}");
        // A* expands a node at most once, after generating it, and ends with nodes still
        // open (a jump search may expand a followed node again, so it has no such bound).
        if a["name"] == "astar" {
            assert!(generated > expanded, "{a}");
        }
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
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(text.contains("160/160"));
    assert!(text.contains("mean generated"), "{text}");
}

#[test]
fn scen_all_runs_every_exact_search_exactly() {
    let v = json(&jpiaco(&[
        "scen",
        &map("arena.map"),
        &map("arena.map.scen"),
        "--algo",
        "all",
        "--json",
    ]));
    let algos = v["algorithms"].as_array().unwrap();
    let names: Vec<&str> = algos.iter().map(|a| a["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["jps", "jps2", "jpsplus", "jps2plus", "astar"]);
    for a in algos {
        assert_eq!(a["solved"], 160, "{a}");
        assert!(a["max_rel_error"].as_f64().unwrap() <= 1e-5, "{a}");
        let prep = a["preprocess_ms"].as_f64().unwrap();
        let with_table = a["name"] == "jpsplus" || a["name"] == "jps2plus";
        assert_eq!(prep > 0.0, with_table, "{a}");
        assert!(a["mean_generated"].as_f64().unwrap() > 0.0, "{a}");
    }
}

#[test]
fn scen_with_landmarks_stays_exact_and_expands_fewer_nodes() {
    let (m, s) = (map("arena.map"), map("arena.map.scen"));
    let run = |extra: &[&str]| {
        let mut args = vec!["scen", m.as_str(), s.as_str(), "--algo", "all", "--json"];
        args.extend_from_slice(extra);
        json(&jpiaco(&args))
    };
    let plain = run(&[]);
    let bounded = run(&["--landmarks", "4"]);
    assert_eq!(plain["landmarks"], 0);
    assert_eq!(bounded["landmarks"], 4);
    let (p, b) = (
        plain["algorithms"].as_array().unwrap(),
        bounded["algorithms"].as_array().unwrap(),
    );
    for (p, b) in p.iter().zip(b) {
        assert_eq!(b["solved"], 160, "{b}");
        assert!(b["max_rel_error"].as_f64().unwrap() <= 1e-5, "{b}");
        // The landmarks are built before the queries, for every search.
        assert!(b["preprocess_ms"].as_f64().unwrap() > 0.0, "{b}");
        let (pe, be) = (
            p["mean_expanded"].as_f64().unwrap(),
            b["mean_expanded"].as_f64().unwrap(),
        );
        assert!(
            be <= pe,
            "{}: {be} expansions with landmarks, {pe} without",
            b["name"]
        );
    }
    // A* has the most to gain: 32.1 expansions per query without, 31.1 with 4 landmarks
    // (arena is open: octile distance is close, and its ties are broken by depth).
    assert!(b_exp(b, "astar") < b_exp(p, "astar"));
    fails(
        &[
            "scen",
            &map("arena.map"),
            &map("arena.map.scen"),
            "--landmarks",
            "65",
        ],
        2,
        "0..=64",
    );
}

/// The mean expansions of search `name` in a `scen --json` list.
fn b_exp(algos: &[Value], name: &str) -> f64 {
    algos
        .iter()
        .find(|a| a["name"] == name)
        .and_then(|a| a["mean_expanded"].as_f64())
        .unwrap()
}

#[test]
fn path_reports_length_turns_and_cells() {
    for (algo, rule, want) in [
        ("jps", "strict", Some(37.8995)),
        ("astar", "cut", Some(34.3848)),
        ("jps2", "strict", Some(37.8995)),
        ("jps2", "cut", Some(34.3848)),
        ("jpsplus", "strict", Some(37.8995)),
        ("jpsplus", "cut", Some(34.3848)),
        ("jps2plus", "strict", Some(37.8995)),
        ("jps2plus", "cut", Some(34.3848)),
        ("jpiaco", "strict", None),
        ("aco", "cut", None),
        // Four-connected: every jump point search runs as the four-connected JPS; "at most
        // one blocked corner": no JPS is defined and they run as A*. The output names it.
        ("jps", "4", Some(42.0)),
        ("jpsplus", "4", Some(42.0)),
        ("astar", "4", Some(42.0)),
        ("jps2", "one", Some(34.3848)),
        ("jps2plus", "one", Some(34.3848)),
        ("jpiaco", "4", None),
        ("aco", "one", None),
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
        assert_eq!(v["rule"], rule);
        let ran = match (rule, algo) {
            (_, "astar" | "jpiaco" | "aco") | ("strict" | "cut", _) => algo,
            ("4", _) => "jps",
            _ => "astar",
        };
        assert_eq!(v["algo"], ran, "{algo} under {rule}");
        let len = v["length"].as_f64().unwrap();
        if let Some(w) = want {
            assert!((len - w).abs() < 1e-4, "{algo} under {rule}: {len}");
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
                "jpiaco_no_elite",
                "oracle",
                "jpiaco_no_seed",
                "jpiaco_no_detour",
                "jpiaco_no_bounds_seed",
                "jpiaco_no_loop_erasure",
                "jpiaco_no_p_best"
            ]
        );
        // The fewest turns of any optimal path (7 under strict).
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
    let out = jpiaco(&["path", &walled, "--from", "0,0", "--to", "4,4", "--json"]);
    assert_eq!(out.status.code(), Some(1));
    let v: Value = serde_json::from_slice(&out.stdout).expect("stdout is one JSON object");
    assert_eq!(
        v,
        serde_json::json!({"found": false, "algo": "jps", "rule": "strict"})
    );
    fails(
        &[
            "path", &walled, "--from", "0,0", "--to", "4,4", "--algo", "jpiaco",
        ],
        1,
        "unreachable",
    );
}

/// A ROS `map_server` map (its YAML and the PGM it names, beside it) plans as the same map in
/// matrix text; a cut image, or a YAML whose image is missing, is bad input naming the file.
#[test]
fn ros_maps_plan_as_the_same_map_in_text() {
    let matrix = "00100\n00100\n00000\n01110\n00000\n";
    let txt = tmp_file("ros-same.txt", matrix);
    // map_saver's colours: 0 a wall, 254 free.
    let pixels: String = matrix
        .lines()
        .map(|l| {
            l.chars()
                .map(|c| if c == '1' { "0 " } else { "254 " })
                .collect::<String>()
                + "\n"
        })
        .collect();
    tmp_file("ros-same.pgm", &format!("P2\n5 5\n255\n{pixels}"));
    let yaml_of = |image: &str| {
        format!("image: {image}\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    };
    let yaml = tmp_file("ros-same.yaml", &yaml_of("ros-same.pgm"));
    let plan = |m: &str| {
        json(&jpiaco(&[
            "path", m, "--from", "0,0", "--to", "4,4", "--json",
        ]))
    };
    // The same path; the ROS map's JSON adds where each cell is in metres.
    let mut placed = plan(&yaml);
    let world = placed
        .as_object_mut()
        .unwrap()
        .remove("world")
        .expect("a world field");
    assert_eq!(placed, plan(&txt));
    assert_eq!(
        world.as_array().unwrap().len(),
        placed["path"].as_array().unwrap().len()
    );
    // (0,0) is the top-left cell; the path leaves it south-east (down the image).
    let q = std::f64::consts::FRAC_PI_4;
    assert_eq!(world[0], serde_json::json!([0.025, 0.225, -q]));
    tmp_file("ros-cut.pgm", "P2\n5 5\n255\n0 254\n");
    let cut = tmp_file("ros-cut.yaml", &yaml_of("ros-cut.pgm"));
    fails(
        &["path", &cut, "--from", "0,0", "--to", "4,4"],
        2,
        "ros-cut.pgm: the PGM's raster is cut short: 2 of its 25 pixels",
    );
    let lost = tmp_file("ros-lost.yml", &yaml_of("nowhere.pgm"));
    fails(
        &["path", &lost, "--from", "0,0", "--to", "4,4"],
        2,
        "nowhere.pgm (the image",
    );
    let bad = tmp_file(
        "ros-bad.yaml",
        &yaml_of("ros-same.pgm").replace("negate: 0", "negate: 5"),
    );
    fails(
        &["path", &bad, "--from", "0,0", "--to", "4,4"],
        2,
        "line 4: negate: must be 0 or 1",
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
            "unexpected argument '--bogus'",
        ),
        (vec!["scen", &m], "<SCEN>"),
        (vec!["fly"], "unrecognized subcommand 'fly'"),
        (vec![], "requires a subcommand"),
    ];
    for (args, needle) in cases {
        fails(&args, 2, needle);
    }
}

#[test]
fn help_exits_0_for_every_subcommand() {
    // The subcommands as clap lists them under "Commands:" in the top-level help, so a new
    // one is covered without editing this test.
    let top = jpiaco(&["--help"]);
    assert_eq!(top.status.code(), Some(0));
    let top = String::from_utf8_lossy(&top.stdout).into_owned();
    let commands: Vec<&str> = top
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|&c| c != "help")
        .collect();
    for c in [
        "scen", "gen", "queries", "path", "compare", "suite", "dynamic", "run", "replay", "params",
    ] {
        assert!(commands.contains(&c), "{c} missing from {commands:?}");
    }
    let mut calls = vec![vec!["help"], vec!["help", "compare"], vec!["suite", "-h"]];
    calls.extend(commands.iter().map(|&c| vec![c, "--help"]));
    for args in calls {
        let out = jpiaco(&args);
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        let help = String::from_utf8_lossy(&out.stdout);
        assert!(help.contains("Usage: jpiaco"), "{args:?}: {help}");
    }
}

/// Every colony flag the CLI has always taken (the switches are `params::SWITCHES`).
const COLONY_FLAGS: &[&str] = &[
    "--iters",
    "--ants",
    "--alpha",
    "--beta",
    "--rho",
    "--q",
    "--tau0",
    "--eta-goal",
    "--gau",
    "--turn-weight",
    "--pau-max",
    "--pau-min",
    "--max-steps",
    "--max-backtracks",
    "--dead-end",
    "--seed-mode",
    "--seed",
    "--jps-seed",
    "--turn-heuristic",
    "--reward-punish",
    "--max-min",
    "--field-heuristic",
    "--seed-fewest-turns",
    "--turn-tie-break",
    "--elite-deposit",
];

/// The help text of `flag` in `help`: its line and, when clap wraps it, the next one.
fn help_of<'a>(help: &'a str, flag: &str) -> String {
    let lines: Vec<&'a str> = help.lines().collect();
    let at = lines
        .iter()
        .position(|l| l.trim_start().starts_with(&format!("{flag} ")))
        .unwrap_or_else(|| panic!("help lacks {flag}:\n{help}"));
    lines[at..lines.len().min(at + 2)].join(" ")
}

#[test]
fn compare_help_lists_every_colony_option_with_default_and_range() {
    let out = jpiaco(&["compare", "--help"]);
    assert_eq!(out.status.code(), Some(0));
    let help = String::from_utf8_lossy(&out.stdout);
    for flag in COLONY_FLAGS {
        let text = help_of(&help, flag);
        assert!(text.contains("[default: "), "{flag}: {text}");
    }
    for flag in ["--jps-seed", "--elite-deposit"] {
        assert!(help_of(&help, flag).contains("<on|off>"), "{help}");
    }
    // The ranges are the validation's: a value below every range is refused with the
    // range the help states.
    let m = map("classic20.txt");
    for flag in COLONY_FLAGS {
        let text = help_of(&help, flag);
        if text.contains("<on|off>") || text.contains("\" or \"") {
            continue;
        }
        let out = jpiaco(&[
            "compare", &m, "--from", "0,0", "--to", "19,19", flag, "-1e300",
        ]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{flag}: {err}");
        let range = err
            .split_once("must be ")
            .and_then(|(_, r)| r.split_once(", got"))
            .map(|(r, _)| r)
            .unwrap_or_else(|| panic!("{flag}: {err}"));
        assert!(
            text.contains(range),
            "{flag}: help {text:?} lacks {range:?}"
        );
    }
    assert!(help_of(&help, "--rho").contains("(0, 1)"));
    assert!(help_of(&help, "--ants").contains("1..=10000"));
    for own in [
        "--from",
        "--to",
        "--rule",
        "--seeds",
        "--json",
        "--curve",
        "--no-timings",
    ] {
        help_of(&help, own);
    }
}

#[test]
fn non_utf8_argument_is_a_usage_error() {
    let bad = || OsString::from_vec(vec![b'm', 0xff, 0xfe, b'.', b'm', b'a', b'p']);
    let m = OsString::from(map("classic20.txt"));
    let cases: Vec<Vec<OsString>> = vec![
        vec![
            "path".into(),
            bad(),
            "--from".into(),
            "0,0".into(),
            "--to".into(),
            "1,1".into(),
        ],
        vec![
            "path".into(),
            m.clone(),
            "--from".into(),
            bad(),
            "--to".into(),
            "1,1".into(),
        ],
        vec![
            "compare".into(),
            m,
            "--from".into(),
            "0,0".into(),
            "--to".into(),
            "1,1".into(),
            "--ants".into(),
            bad(),
        ],
        vec![bad()],
    ];
    for args in cases {
        let out = Command::new(env!("CARGO_BIN_EXE_jpiaco"))
            .args(&args)
            .output()
            .expect("run jpiaco");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn unknown_flag_is_a_usage_error() {
    let m = map("classic20.txt");
    fails(
        &["compare", &m, "--from", "0,0", "--to", "19,19", "--nope"],
        2,
        "unexpected argument '--nope'",
    );
    // A flag of another subcommand is unknown here too.
    fails(
        &["gen", "maze", "--json"],
        2,
        "unexpected argument '--json'",
    );
}

/// `jpiaco compare` on the given thread count (`None`: rayon's default, the cores).
fn compare_on_threads(threads: Option<&str>, extra: &[&str]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_jpiaco"));
    cmd.args([
        "compare",
        &map("classic20.txt"),
        "--from",
        "0,0",
        "--to",
        "19,19",
        "--seeds",
        "20",
        "--no-timings",
    ])
    .args(extra)
    .env_remove("JPIACO_THREADS")
    .env_remove("RAYON_NUM_THREADS");
    if let Some(n) = threads {
        cmd.env("RAYON_NUM_THREADS", n);
    }
    cmd.output().expect("run jpiaco")
}

#[test]
fn compare_without_timings_does_not_depend_on_the_thread_count() {
    let one = compare_on_threads(Some("1"), &["--json"]);
    let all = compare_on_threads(None, &["--json"]);
    let v = json(&one);
    assert!(all.status.success());
    assert_eq!(
        String::from_utf8_lossy(&one.stdout),
        String::from_utf8_lossy(&all.stdout)
    );
    for r in v["rows"].as_array().unwrap() {
        assert!(r["ms_per_iter"].is_null(), "{r}");
        assert!(r["mean_best"].as_f64().is_some(), "{r}");
    }
    let text = compare_on_threads(Some("1"), &["--iters", "5"]);
    assert!(text.status.success());
    let text = String::from_utf8_lossy(&text.stdout);
    for row in text.lines().skip(2) {
        assert!(row.ends_with(" -"), "{row:?}");
    }
}

#[test]
fn queries_make_a_scen_that_scen_solves() {
    let m = map("classic20.txt");
    let out = jpiaco(&["queries", &m, "--n", "25", "--seed", "3"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let rows = jpiaco::formats::map::parse_scen(&text).unwrap();
    assert_eq!(rows.len(), 25);
    let scen = tmp_file("queries.scen", &text);
    let v = json(&jpiaco(&["scen", &m, &scen, "--json"]));
    for a in v["algorithms"].as_array().unwrap() {
        assert_eq!(a["solved"], 25, "{a}");
        assert!(a["max_rel_error"].as_f64().unwrap() <= 1e-8, "{a}");
    }
}

#[test]
fn gen_blocks_with_connect_joins_the_corners() {
    // Dense blocks leave the corners apart for this seed without --connect.
    let args = [
        "gen",
        "blocks",
        "--size",
        "60x60",
        "--density",
        "0.6",
        "--seed",
        "3",
    ];
    let plain = jpiaco(&args);
    assert!(plain.status.success());
    let joined = jpiaco(&[&args[..], &["--connect"]].concat());
    assert!(joined.status.success());
    let note = String::from_utf8_lossy(&joined.stderr);
    assert!(note.contains("unblocked"), "{note}");
    let route = |text: &[u8]| {
        let f = tmp_file("blocks.map", &String::from_utf8_lossy(text));
        let g = jpiaco::formats::map::parse_map(&std::fs::read_to_string(&f).unwrap()).unwrap();
        let s = g.nearest_free(0, 0).unwrap();
        let t = g.nearest_free(59, 59).unwrap();
        jpiaco::Searcher::new()
            .jps(
                &g,
                g.index(s.0, s.1),
                g.index(t.0, t.1),
                jpiaco::Rule::Strict,
            )
            .found
    };
    assert!(route(&joined.stdout), "--connect joins the corners");
    let carved: u32 = note
        .split_whitespace()
        .nth(2)
        .and_then(|n| n.parse().ok())
        .expect("the count of walls unblocked");
    assert_eq!(carved > 0, !route(&plain.stdout), "{note}");
}

#[test]
fn the_readme_parameter_table_is_the_schema() {
    let out = jpiaco(&["params"]);
    assert!(out.status.success());
    let table = String::from_utf8(out.stdout).unwrap();
    assert_eq!(table, jpiaco::colony::params::markdown_table());
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/algorithm.md")).unwrap();
    let begin = readme
        .find("<!-- params:begin")
        .expect("docs/algorithm.md has the params block");
    let body = &readme[begin..];
    let body = &body[body.find('\n').unwrap() + 1..body.find("<!-- params:end -->").unwrap()];
    assert_eq!(
        body, table,
        "docs/algorithm.md's parameter table differs from `jpiaco params`: paste its output"
    );
    // Every parameter is in it, by its setParams name and its flag.
    for spec in jpiaco::colony::params::PARAMS {
        assert!(table.contains(&format!("`{}` / `--{}`", spec.name, spec.flag)));
    }
}

#[test]
fn seed_random_says_the_seed_it_drew_and_that_seed_repeats_the_run() {
    let base = [
        "path",
        &map("classic20.txt"),
        "--from",
        "0,0",
        "--to",
        "19,19",
        "--algo",
        "aco",
        "--json",
    ]
    .map(String::from);
    let args = |seed: &str| {
        let mut a: Vec<String> = base.to_vec();
        a.extend(["--seed".to_string(), seed.to_string()]);
        a
    };
    let drawn = Command::new(env!("CARGO_BIN_EXE_jpiaco"))
        .args(args("random"))
        .output()
        .unwrap();
    assert!(drawn.status.success());
    let note = String::from_utf8_lossy(&drawn.stderr);
    let seed = note
        .rsplit("drew ")
        .next()
        .and_then(|s| s.trim().parse::<u64>().ok())
        .unwrap_or_else(|| panic!("no seed in {note:?}"));
    assert!(seed <= jpiaco::colony::params::MAX_JS_SEED);
    let again = Command::new(env!("CARGO_BIN_EXE_jpiaco"))
        .args(args(&seed.to_string()))
        .output()
        .unwrap();
    assert_eq!(drawn.stdout, again.stdout, "--seed {seed} repeats the run");
    fails(
        &args("soon").iter().map(String::as_str).collect::<Vec<_>>(),
        2,
        "random",
    );
}

#[test]
fn dynamic_replays_a_wall_across_the_best_path_and_jpiaco_recovers() {
    let events = map("events/classic20-wall.txt");
    let out = jpiaco(&[
        "dynamic",
        &map("classic20.txt"),
        "--from",
        "0,0",
        "--to",
        "19,19",
        "--events",
        &events,
        "--seeds",
        "5",
        "--json",
    ]);
    let v = json(&out);
    let ev = &v["events"][0];
    assert_eq!(ev["iteration"], 30);
    let optimal = ev["optimal"].as_f64().unwrap();
    assert!(optimal > 37.9, "the wall lengthens the optimum: {optimal}");
    let rows = ev["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0]["name"], "aco");
    let jp = &rows[1];
    assert_eq!(jp["name"], "jpiaco");
    assert_eq!(jp["recovered_runs"], 5, "{jp}");
    assert_eq!(jp["runs"], 5);
    assert!(jp["mean_recovery"].as_f64().unwrap() >= 1.0);
    assert!(jp["mean_best_after"].as_f64().unwrap() <= optimal * 1.01);
    // A bad line is refused with its number; an event that cuts the goal off names its line.
    for (name, script, needle) in [
        ("bad-events.txt", "# ok\n30 block 1,1\n", "line 2"),
        ("cut-events.txt", "10 block 0,10 19,10\n", "line 1"),
        (
            "late-events.txt",
            "500 free 0,0 1,1\n",
            "after the run's last",
        ),
    ] {
        let events = tmp_file(name, script);
        let m = map("classic20.txt");
        let args = [
            "dynamic", &m, "--from", "0,0", "--to", "19,19", "--events", &events,
        ];
        fails(&args, 2, needle);
    }
}

#[test]
fn path_smooth_adds_the_shortcut_path() {
    let v = json(&jpiaco(&[
        "path",
        &map("classic20.txt"),
        "--from",
        "0,0",
        "--to",
        "19,19",
        "--smooth",
        "--json",
    ]));
    let s = &v["smoothed"];
    let length = s["length"].as_f64().unwrap();
    assert!(length <= v["length"].as_f64().unwrap() + 1e-9);
    let w = s["waypoints"].as_array().unwrap();
    assert_eq!(w.first().unwrap(), &serde_json::json!([0, 0]));
    assert_eq!(w.last().unwrap(), &serde_json::json!([19, 19]));
    // On an empty map the smoothed path is the straight line.
    let text = (0..7)
        .map(|_| "0".repeat(12))
        .collect::<Vec<_>>()
        .join("\n");
    let empty = tmp_file("empty.txt", &text);
    let v = json(&jpiaco(&[
        "path", &empty, "--from", "0,0", "--to", "11,6", "--smooth", "--json",
    ]));
    assert_eq!(
        v["smoothed"]["waypoints"],
        serde_json::json!([[0, 0], [11, 6]])
    );
    assert!((v["smoothed"]["length"].as_f64().unwrap() - (121f64 + 36.0).sqrt()).abs() < 1e-9);
    // Without --smooth there is no such field.
    let plain = json(&jpiaco(&[
        "path", &empty, "--from", "0,0", "--to", "11,6", "--json",
    ]));
    assert!(plain.get("smoothed").is_none());
}

#[test]
fn run_writes_a_report_that_replay_reproduces_and_a_changed_one_does_not() {
    let out_path = tmp_file("run.json", "");
    let events = map("events/classic20-wall.txt");
    let classic = map("classic20.txt");
    let args = [
        "run", &classic, "--from", "0,0", "--to", "19,19", "--events", &events, "--report",
        &out_path, "--iters", "60", "--json",
    ];
    let summary = json(&jpiaco(&args));
    assert_eq!(summary["iterations"], 60);
    assert_eq!(summary["events"], 1);
    assert_eq!(summary["boards"][0]["name"], "aco");
    assert_eq!(summary["boards"][1]["name"], "jpiaco");
    let report: Value = serde_json::from_str(&std::fs::read_to_string(&out_path).unwrap()).unwrap();
    assert_eq!(report["format"], "jpiaco-run-report");
    assert_eq!(
        report["events"][0]["iteration"], 29,
        "the wall comes before iteration 30"
    );
    assert_eq!(report["iterations"].as_array().unwrap().len(), 60);
    let check = json(&jpiaco(&["replay", &out_path, "--json"]));
    assert_eq!(check["reproduced"], true);
    let text = jpiaco(&["replay", &out_path]);
    assert!(String::from_utf8_lossy(&text.stdout).contains("reproduced exactly"));
    // One number changed: exit 1, naming the iteration, board and field.
    let mut changed = report.clone();
    changed["iterations"][44]["boards"][0]["arrived"] = 999.into();
    let bad = tmp_file("changed.json", &changed.to_string());
    fails(&["replay", &bad], 1, "iteration 45, board aco: arrived 999");
    // Cut short, another version, not a report: exit 2 with what is wrong.
    let text = std::fs::read_to_string(&out_path).unwrap();
    fails(
        &["replay", &tmp_file("cut.json", &text[..text.len() / 3])],
        2,
        "cut short",
    );
    let mut v2 = report.clone();
    v2["version"] = 2.into();
    fails(
        &["replay", &tmp_file("v2.json", &v2.to_string())],
        2,
        "version 2",
    );
    fails(&["replay", &classic], 2, "run report");
    fails(&["replay", "/nonexistent/r.json"], 2, "cannot read");
    // An event after the run's last iteration, or a bad event line, is refused.
    let late = tmp_file("late.txt", "500 block 1,1 2,2\n");
    fails(
        &[
            "run", &classic, "--from", "0,0", "--to", "19,19", "--events", &late, "--report",
            &out_path,
        ],
        2,
        "after the run's last",
    );
}

/// `run --stop-after N`: the first N iterations of the run of `--iters` (its schedules as
/// long), as a benchmark times a share of a long run; more than `--iters` is refused.
#[test]
fn run_stops_after_the_iterations_asked_for() {
    let classic = map("classic20.txt");
    let report_of = |extra: &[&str]| -> Value {
        let out_path = tmp_file(&format!("stop{}.json", extra.len()), "");
        let mut args = vec![
            "run", &classic, "--from", "0,0", "--to", "19,19", "--iters", "200", "--report",
            &out_path,
        ];
        args.extend_from_slice(extra);
        let out = jpiaco(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_str(&std::fs::read_to_string(&out_path).unwrap()).unwrap()
    };
    let whole = report_of(&[]);
    let first = report_of(&["--stop-after", "30"]);
    let rows = first["iterations"].as_array().unwrap();
    assert_eq!(rows.len(), 30);
    assert_eq!(rows[..], whole["iterations"].as_array().unwrap()[..30]);
    assert_eq!(first["params"]["iterations"], 200.0);
    let out_path = tmp_file("stop-bad.json", "");
    fails(
        &[
            "run",
            &classic,
            "--from",
            "0,0",
            "--to",
            "19,19",
            "--iters",
            "20",
            "--stop-after",
            "21",
            "--report",
            &out_path,
        ],
        2,
        "--stop-after 21 is past the run's last iteration: it must be at most --iters (20)",
    );
    fails(
        &[
            "run",
            &classic,
            "--from",
            "0,0",
            "--to",
            "19,19",
            "--stop-after",
            "0",
            "--report",
            &out_path,
        ],
        2,
        "--stop-after",
    );
}

/// A matrix with terrain (digits 2 to 9): every exact search runs as A* and says so, the
/// cost is the same whichever was asked for, and the path goes round the dear cells.
#[test]
fn path_on_a_map_with_costs_runs_astar_and_goes_round_the_mud() {
    let rows: Vec<String> = (0..9)
        .map(|y| {
            (0..15)
                .map(|x| {
                    if (5..10).contains(&x) && (1..8).contains(&y) {
                        '9'
                    } else {
                        '0'
                    }
                })
                .collect()
        })
        .collect();
    let file = tmp_file("mud.txt", &(rows.join("\n") + "\n"));
    let mut lengths = Vec::new();
    for algo in ["jps", "jpsplus", "astar"] {
        let v = json(&jpiaco(&[
            "path", &file, "--from", "0,4", "--to", "14,4", "--algo", algo, "--json",
        ]));
        assert_eq!(v["algo"], "astar", "{algo}");
        lengths.push(v["length"].as_f64().unwrap());
        for xy in v["path"].as_array().unwrap() {
            let (x, y) = (xy[0].as_u64().unwrap(), xy[1].as_u64().unwrap());
            assert!(
                !((5..10).contains(&x) && (1..8).contains(&y)),
                "{algo} crosses the mud at ({x},{y})"
            );
        }
    }
    assert!(lengths.windows(2).all(|w| w[0] == w[1]), "{lengths:?}");
    assert!(lengths[0] < 14.0 + 8.0 * 5.0, "{lengths:?}");
}

#[test]
fn gen_terrain_writes_costs_in_the_matrix_form_and_refuses_the_map_form() {
    let out = jpiaco(&[
        "gen", "river", "--size", "40x30", "--seed", "2", "--format", "matrix",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    let g = jpiaco::formats::map::parse_map(&text).unwrap();
    assert_eq!(g, jpiaco::grid::generate::river(40, 30, 2).unwrap());
    assert!(text.contains('9') && text.contains('2'), "river and fords");
    // The .map form has no costs: refused, naming the way that keeps them.
    let bad = jpiaco(&["gen", "mud", "--size", "40x30"]);
    assert_eq!(bad.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&bad.stderr);
    assert!(msg.contains("--format matrix"), "{msg}");
    assert!(bad.stdout.is_empty());
}

/// A switch flag `compare` would ignore (its rows set the switches) is refused, saying how
/// to get the row; with the custom variant it is that row, named as the page names it, and
/// runs the colony Table 2's row with the same switch does.
#[test]
fn compare_refuses_a_switch_it_would_ignore_and_runs_it_as_the_custom_variant() {
    let m = map("classic20.txt");
    let base = [
        "compare",
        &m,
        "--from",
        "0,0",
        "--to",
        "19,19",
        "--seeds",
        "3",
        "--iters",
        "30",
        "--no-timings",
        "--json",
    ];
    fn with<'a>(base: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
        [base, extra].concat()
    }
    fails(&with(&base, &["--jps-seed", "off"]), 2, "--variants custom");
    fails(
        &with(&base, &["--variants", "jpiaco", "--turn-weight", "1"]),
        2,
        "--turn-weight: compare sets the switches of its rows (each preset's)",
    );
    // A setting every row takes is no switch of theirs: still allowed.
    assert!(
        jpiaco(&with(&base, &["--variants", "jpiaco", "--beta", "2"]))
            .status
            .success()
    );
    let v = json(&jpiaco(&with(
        &base,
        &["--variants", "custom,jpiaco", "--jps-seed", "off"],
    )));
    let rows = v["rows"].as_array().unwrap();
    let names: Vec<&str> = rows.iter().map(|r| r["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["jpiaco", "custom"]);
    assert_eq!(rows[1]["label"], "JPIACO, JPS seeding off");
    assert_eq!(rows[0]["label"], "JPIACO");
    let table2 = json(&jpiaco(&base));
    let no_seed = table2["rows"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["name"] == "jpiaco_no_seed")
        .unwrap()
        .clone();
    let strip = |r: &Value| {
        let mut r = r.clone();
        let o = r.as_object_mut().unwrap();
        o.remove("name");
        o.remove("label");
        r
    };
    assert_eq!(strip(&rows[1]), strip(&no_seed));
    // The text table names the custom row's colony under it.
    let out = jpiaco(&[
        "compare",
        &m,
        "--from",
        "0,0",
        "--to",
        "19,19",
        "--seeds",
        "1",
        "--iters",
        "5",
        "--variants",
        "custom",
        "--jps-seed",
        "off",
    ]);
    assert!(String::from_utf8_lossy(&out.stdout).ends_with("custom: JPIACO, JPS seeding off\n"));
}

/// The smallest suite there is: four 20x20 maps under both rules (8 rows), one seed, a few
/// iterations; `--shard` and `merge` are what is under test, not the colonies.
const SMALL_SUITE: &[&str] = &[
    "suite",
    "--sides",
    "20",
    "--no-movingai",
    "--maps",
    "noise10_20,rooms_20,maze_20,mud_20",
    "--seeds",
    "1",
    "--iters",
    "5",
];

/// Shards of the small suite (`extra` added to its arguments), written to files; their paths.
fn shard_files(name: &str, extra: &[&str], n: u32) -> Vec<String> {
    (1..=n)
        .map(|k| {
            let shard = format!("{k}/{n}");
            let args = [SMALL_SUITE, extra, &["--shard", &shard]].concat();
            let out = jpiaco(&args);
            assert!(
                out.status.success(),
                "{args:?}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            tmp_file(
                &format!("{name}-{k}-of-{n}.json"),
                &String::from_utf8(out.stdout).unwrap(),
            )
        })
        .collect()
}

/// `jpiaco suite merge` of `files` with `extra`: its stdout, which must be a success.
fn merged(files: &[String], extra: &[&str]) -> String {
    let mut args = vec!["suite", "merge"];
    args.extend(files.iter().map(String::as_str));
    args.extend(extra);
    let out = jpiaco(&args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The whole small suite's stdout with `extra`.
fn whole(extra: &[&str]) -> String {
    let out = jpiaco(&[SMALL_SUITE, extra].concat());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Three shards of the suite, merged in any order, print what one whole run prints, byte
/// for byte without timings: the table and the JSON. The same for the ablation.
#[test]
fn suite_shards_merge_into_the_whole_run_byte_for_byte() {
    let files = shard_files("suite", &[], 3);
    let shard: Value = serde_json::from_str(&std::fs::read_to_string(&files[0]).unwrap()).unwrap();
    assert_eq!(shard["format"], "jpiaco-suite-shard");
    assert_eq!(shard["shard"], "1/3");
    assert_eq!(shard["total_rows"], 8);
    let indices: Vec<u64> = shard["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["index"].as_u64().unwrap())
        .collect();
    assert_eq!(indices, [0, 3, 6]);
    let reversed: Vec<String> = files.iter().rev().cloned().collect();
    let timings = ["--no-timings"];
    assert_eq!(merged(&reversed, &timings), whole(&timings));
    let json = ["--json", "--no-timings"];
    assert_eq!(merged(&files, &json), whole(&json));
    // With timings the merge shows the shards' times.
    let v: Value = serde_json::from_str(&merged(&files, &["--json"])).unwrap();
    assert_eq!(v["rows"].as_array().unwrap().len(), 8);
    assert!(v["rows"][0]["jpiaco"]["ms_per_iter"].as_f64().is_some());
    // A shard run without timings leaves them out of the merge too.
    let blind = shard_files("suite-blind", &["--no-timings"], 2);
    assert_eq!(merged(&blind, &["--json"]), whole(&json));

    let ablate = ["--ablate", "--maps", "noise10_20,maze_20"];
    let files = shard_files("ablation", &ablate, 3);
    for out in [&["--no-timings"][..], &["--no-timings", "--json"]] {
        assert_eq!(merged(&files, out), whole(&[&ablate[..], out].concat()));
    }
}

/// `merge` with `args` fails with exit 2 and `needle` on stderr.
fn merge_fails(files: &[&str], extra: &[&str], needle: &str) {
    let args = [&["suite", "merge"][..], files, extra].concat();
    fails(&args, 2, needle);
}

#[test]
fn suite_shards_that_do_not_make_one_run_are_refused() {
    for (bad, says) in [
        ("0/3", "K (this shard) must be in 1..=3"),
        ("4/3", "K (this shard) must be in 1..=3"),
        ("1/0", "N (the number of shards) must be at least 1"),
        ("3", "must be K/N with 1 <= K <= N"),
        ("x/3", "K must be a whole number"),
    ] {
        fails(&[SMALL_SUITE, &["--shard", bad]].concat(), 2, says);
    }
    let files = shard_files("refused", &[], 3);
    let [one, two, three] = [0, 1, 2].map(|k| files[k].as_str());
    merge_fails(
        &[one, three],
        &[],
        "shard 2/3 missing; a merge takes every shard K/3",
    );
    merge_fails(&[one, two, two, three], &[], "are both shard 2/3");
    let other_seeds = shard_files("seeds", &["--seeds", "2"], 3);
    merge_fails(&[one, &other_seeds[1], three], &[], "(--seeds 1 vs 2)");
    let other_param = shard_files("beta", &["--beta", "6"], 3);
    merge_fails(
        &[one, two, &other_param[2]],
        &[],
        "parameter beta 7.0 vs 6.0",
    );
    let halves = shard_files("halves", &[], 2);
    merge_fails(&[one, &halves[1]], &[], "is shard 2/2 but");
    let ablation = shard_files("ablation-mixed", &["--ablate"], 3);
    merge_fails(
        &[one, two, &ablation[2]],
        &[],
        "is a shard of the ablation (--ablate)",
    );
    let ablation: Vec<&str> = ablation.iter().map(String::as_str).collect();
    merge_fails(&ablation, &["--check"], "--check takes the suite's shards");
    // Files that are not shards, or not whole ones.
    merge_fails(
        &["no-such-shard.json"],
        &[],
        "cannot read no-such-shard.json",
    );
    let table = tmp_file("table.json", &whole(&["--json", "--no-timings"]));
    merge_fails(&[&table], &[], "not a suite shard (no format field");
    let mut doc: Value = serde_json::from_str(&std::fs::read_to_string(two).unwrap()).unwrap();
    doc["version"] = 2.into();
    let newer = tmp_file("newer.json", &doc.to_string());
    merge_fails(
        &[one, &newer, three],
        &[],
        "shard format version 2; this jpiaco reads version 1",
    );
    doc["version"] = 1.into();
    doc["rows"].as_array_mut().unwrap().pop();
    let cut = tmp_file("cut.json", &doc.to_string());
    merge_fails(&[one, &cut, three], &[], "row 7 (of 8) missing");
    // A merge takes no run arguments.
    fails(
        &["suite", "--sides", "20", "merge", one],
        2,
        "cannot be used with",
    );
}

/// The shipped ROS map, `maps/lab.yaml`: a robot of radius 20 cm that turns at most 90 degrees.
#[test]
fn a_robot_with_a_radius_and_a_turn_limit_plans_in_metres_on_the_shipped_ros_map() {
    use jpiaco::formats::ros::{parse_pgm, parse_ros_yaml, ros_map, Unknown};
    use jpiaco::grid::clearance::Clearance;
    let lab = map("lab.yaml");
    let args = |extra: &[&str]| {
        let mut a = vec![
            "path",
            lab.as_str(),
            "--from",
            "20,30",
            "--to",
            "80,80",
            "--json",
        ];
        a.extend_from_slice(extra);
        json(&jpiaco(&a))
    };
    let point = args(&[]);
    let robot = args(&["--robot-radius", "0.2", "--max-turn", "90"]);
    assert_eq!(robot["algo"], "turn-limited");
    assert_eq!(
        robot["robot"]["radius_cells"], 4.0,
        "0.2 m at 0.05 m a cell"
    );
    assert_eq!(robot["robot"]["radius_m"], 0.2);
    assert_eq!(robot["robot"]["max_turn_deg"], 90);
    assert!(robot["max_turn_deg"].as_u64().unwrap() <= 90);
    assert!(
        robot["length"].as_f64().unwrap() > point["length"].as_f64().unwrap(),
        "the robot keeps off the walls"
    );
    // No cell of the path is closed to the robot (the library's closure of the same map).
    let meta = parse_ros_yaml(&std::fs::read_to_string(&lab).unwrap()).unwrap();
    let image = parse_pgm(&std::fs::read(map("lab.pgm")).unwrap()).unwrap();
    let grid = ros_map(meta, &image, Unknown::Blocked).unwrap().grid;
    let closed = Clearance::new(&grid, 4.0).unwrap();
    let path = robot["path"].as_array().unwrap();
    assert_eq!(robot["robot"]["closed_cells"], closed.count());
    for xy in path {
        let (x, y) = (
            xy[0].as_u64().unwrap() as u32,
            xy[1].as_u64().unwrap() as u32,
        );
        assert!(
            !closed.is_closed(grid.index(x, y)) && grid.free(x as i32, y as i32),
            "({x},{y})"
        );
    }
    // One pose per cell: the first is (20,30)'s centre, origin (-1.0, -0.5), 100 rows:
    // (-1.0 + 20.5 * 0.05, -0.5 + (99 - 30 + 0.5) * 0.05).
    let world = robot["world"].as_array().unwrap();
    assert_eq!(world.len(), path.len());
    let first: Vec<f64> = world[0]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert!(
        (first[0] - 0.025).abs() < 1e-9 && (first[1] - 2.975).abs() < 1e-9,
        "{first:?}"
    );

    // nav2's safety margin (0.4 m, its default decay of 10 per metre): the path keeps off
    // the walls where it can, so fewer of its cells lie within 0.3 m of one.
    let near_wall = Clearance::new(&grid, 6.0).unwrap();
    let near = |v: &Value| {
        v["path"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|xy| {
                let (x, y) = (
                    xy[0].as_u64().unwrap() as u32,
                    xy[1].as_u64().unwrap() as u32,
                );
                near_wall.is_closed(grid.index(x, y))
            })
            .count()
    };
    let plain = args(&["--robot-radius", "0.1"]);
    let kept = args(&["--robot-radius", "0.1", "--inflation-radius", "0.4"]);
    assert_eq!(
        kept["algo"], "astar",
        "the margin's costs make the map a costed one"
    );
    assert_eq!(kept["robot"]["inflation"]["radius_cells"], 8.0);
    assert_eq!(kept["robot"]["inflation"]["cost_scaling_per_cell"], 0.5);
    assert!(
        near(&kept) * 2 < near(&plain),
        "{} cells near a wall with the margin, {} without",
        near(&kept),
        near(&plain)
    );
    // Per metre on a ROS map: 20 per metre is 1 per cell at 5 cm.
    let steep = args(&["--inflation-radius", "0.4", "--cost-scaling", "20"]);
    assert_eq!(steep["robot"]["inflation"]["cost_scaling_per_cell"], 1.0);

    // A start the robot cannot stand on, a limit not allowed, a radius out of range.
    fails(&["path", &lab, "--from", "7,30", "--to", "80,80", "--robot-radius", "0.2"], 2, "start (7,30) is free, but a robot of radius 4.00 cells cannot stand on it: the wall at (5,30) is 2.00 cells away");
    fails(
        &[
            "path",
            &lab,
            "--from",
            "20,30",
            "--to",
            "80,80",
            "--max-turn",
            "60",
        ],
        2,
        "must be 45, 90, 135 or 180 degrees",
    );
    fails(
        &[
            "path",
            &lab,
            "--from",
            "20,30",
            "--to",
            "80,80",
            "--robot-radius",
            "-1",
        ],
        2,
        "--robot-radius: must be a number in [0, 128], got -1",
    );
    // Both colonies keep to the radius and the limit.
    for algo in ["aco", "jpiaco"] {
        let v = args(&[
            "--robot-radius",
            "0.2",
            "--max-turn",
            "45",
            "--algo",
            algo,
            "--iters",
            "30",
        ]);
        assert!(v["max_turn_deg"].as_u64().unwrap() <= 45, "{algo}");
        for xy in v["path"].as_array().unwrap() {
            let (x, y) = (
                xy[0].as_u64().unwrap() as u32,
                xy[1].as_u64().unwrap() as u32,
            );
            assert!(!closed.is_closed(grid.index(x, y)), "{algo}: ({x},{y})");
        }
    }
    // Too wide for every door: no path, exit 1, naming the robot.
    fails(
        &[
            "path",
            &lab,
            "--from",
            "20,30",
            "--to",
            "80,85",
            "--robot-radius",
            "0.3",
        ],
        1,
        "robot radius 6.00 cells (0.3 m)",
    );
    // The room never seen is unknown: walls by default, free with --unknown free.
    fails(
        &["path", &lab, "--from", "20,30", "--to", "130,80"],
        2,
        "goal (130,80)",
    );
    let seen = json(&jpiaco(&[
        "path",
        &lab,
        "--from",
        "20,30",
        "--to",
        "130,80",
        "--unknown",
        "free",
        "--json",
    ]));
    assert_eq!(seen["found"], true);

    // A run on the ROS map: its report carries the placement and each best path in
    // metres, and replays exactly.
    let out_path = tmp_file("lab-run.json", "");
    let summary = json(&jpiaco(&[
        "run",
        &lab,
        "--from",
        "20,30",
        "--to",
        "80,80",
        "--robot-radius",
        "0.1",
        "--iters",
        "4",
        "--report",
        &out_path,
        "--json",
    ]));
    assert_eq!(summary["iterations"], 4);
    let report: Value = serde_json::from_str(&std::fs::read_to_string(&out_path).unwrap()).unwrap();
    assert_eq!(report["placement"]["resolution"], 0.05);
    assert_eq!(
        report["placement"]["origin"],
        serde_json::json!([-1.0, -0.5, 0.0])
    );
    for best in report["best"].as_array().unwrap() {
        let world = best["world"].as_array().unwrap();
        assert_eq!(world.len(), best["path"].as_array().unwrap().len());
        assert!(!world.is_empty());
    }
    assert!(report["link"]
        .as_str()
        .unwrap()
        .contains(";o=0.05,-1,-0.5,0;"));
    assert_eq!(
        json(&jpiaco(&["replay", &out_path, "--json"]))["reproduced"],
        true
    );
}

/// `convert` writes a map in each form, and each reads back as the same map.
#[test]
fn convert_writes_a_ros_map_matrix_text_and_movingai_that_read_back_the_same() {
    let lab = map("lab.yaml");
    let dir = std::env::temp_dir().join(format!("jpiaco-convert-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = |name: &str| dir.join(name).to_string_lossy().into_owned();
    let plan = |m: &str| {
        let v = json(&jpiaco(&[
            "path", m, "--from", "20,30", "--to", "80,80", "--json",
        ]));
        (v["length"].clone(), v["path"].clone())
    };
    let want = plan(&lab);
    for name in ["lab.txt", "lab.map", "lab-again.yaml"] {
        let o = jpiaco(&["convert", &lab, &out(name)]);
        assert!(
            o.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert_eq!(plan(&out(name)), want, "{name}");
    }
    // A ROS map written keeps the input's placement; a text map gets the one asked for.
    let yaml = std::fs::read_to_string(out("lab-again.yaml")).unwrap();
    assert!(
        yaml.contains("image: lab-again.pgm") && yaml.contains("origin: [-1.0, -0.5, 0.0]"),
        "{yaml}"
    );
    let o = jpiaco(&[
        "convert",
        &out("lab.txt"),
        &out("placed.yaml"),
        "--resolution",
        "0.1",
        "--origin",
        "2,-3,0.5",
    ]);
    assert!(o.status.success());
    let yaml = std::fs::read_to_string(out("placed.yaml")).unwrap();
    assert!(
        yaml.contains("resolution: 0.1") && yaml.contains("origin: [2.0, -3.0, 0.5]"),
        "{yaml}"
    );
    fails(
        &["convert", &lab, &out("bad.yaml"), "--resolution", "0"],
        2,
        "metres per cell must be above 0",
    );
    fails(
        &["convert", &lab, &out("bad.yaml"), "--origin", "1,2"],
        2,
        "X,Y,YAW",
    );
    let mud = out("mud.txt");
    assert!(
        jpiaco(&["gen", "mud", "--size", "8x8", "--format", "matrix"])
            .status
            .success()
    );
    std::fs::write(
        &mud,
        jpiaco(&["gen", "mud", "--size", "8x8", "--format", "matrix"]).stdout,
    )
    .unwrap();
    fails(&["convert", &mud, &out("mud.yaml")], 2, "terrain costs");
}
