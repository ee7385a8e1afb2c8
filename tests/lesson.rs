#![cfg(not(target_arch = "wasm32"))]
//! `jpiaco lesson check`: the shipped lesson's every claim holds on at least 8 of 10 seeds,
//! and a lesson with a false claim exits 1, naming it.

use std::process::{Command, Output};

use serde_json::Value;

const PAPER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/www/lessons/paper.json");

fn jpiaco(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_jpiaco"))
        .args(args)
        .output()
        .expect("run jpiaco")
}

#[test]
fn every_claim_of_the_shipped_lesson_holds_on_8_of_10_seeds() {
    let out = jpiaco(&["lesson", "check", PAPER, "--seeds", "10", "--json"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    let v: Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    assert_eq!(v["passes"], true);
    assert_eq!(v["passShare"], 0.8);
    assert_eq!(v["seeds"].as_array().unwrap().len(), 10);
    let steps = v["steps"].as_array().unwrap();
    assert!(steps.len() >= 8, "{} steps", steps.len());
    for s in steps {
        let claims = s["claims"].as_array().unwrap();
        assert!(
            !claims.is_empty(),
            "step {} says nothing checkable",
            s["step"]
        );
        for c in claims {
            assert!(c["held"].as_u64().unwrap() >= 8, "{c}");
            assert_eq!(c["runs"], 10);
            let seeds = c["seeds"].as_array().unwrap();
            assert_eq!(seeds.len(), 10);
            assert!(seeds
                .iter()
                .all(|r| r["measured"].as_str().is_some_and(|m| !m.is_empty())));
        }
    }
    // No doubled step numbers: the page numbers the steps ("step 1 of 10").
    for s in steps {
        let title = s["title"].as_str().unwrap();
        assert!(!title.starts_with(|c: char| c.is_ascii_digit()), "{title}");
    }
    // The text table says the same, one line per claim with its rate.
    let text = jpiaco(&["lesson", "check", PAPER, "--seeds", "2"]);
    assert_eq!(text.status.code(), Some(0));
    let t = String::from_utf8_lossy(&text.stdout);
    assert!(t.starts_with("lesson check "), "{t}");
    assert!(t.contains("100% (2/2)"), "{t}");
}

#[test]
fn a_false_claim_exits_1_naming_it() {
    let text = std::fs::read_to_string(PAPER).unwrap();
    // Step 1's classic colony does not reach L in its first iteration.
    let lesson: Value = serde_json::from_str(&text).unwrap();
    let mut lesson = lesson;
    lesson["steps"][0]["claims"] =
        serde_json::json!([{"kind": "reachesOptimum", "board": "jpiaco", "by": 1}]);
    lesson["steps"].as_array_mut().unwrap().truncate(2);
    let dir = std::env::temp_dir().join(format!("jpiaco-lesson-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("false.json");
    std::fs::write(&path, lesson.to_string()).unwrap();
    let path = path.to_string_lossy().into_owned();
    let out = jpiaco(&["lesson", "check", &path, "--seeds", "3"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("held on fewer than 80% of the seeds"), "{err}");
    assert!(err.contains("step 1: \"Classic ACO (right board) reaches the optimal length L by iteration 1.\" held on 0 of 3 seeds"), "{err}");
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(table.contains("FAIL   0% (0/3)"), "{table}");
    // One seed, as the page runs a step: the same verdicts in JSON.
    let one = jpiaco(&["lesson", "check", &path, "--seed", "2", "--json"]);
    assert_eq!(one.status.code(), Some(1));
    let v: Value = serde_json::from_slice(&one.stdout).unwrap();
    assert_eq!(v["passes"], false);
    assert_eq!(v["steps"][0]["claims"][0]["seeds"][0]["seed"], 2);
    assert_eq!(v["steps"][0]["claims"][0]["seeds"][0]["holds"], false);
    // A lesson that cannot be read is bad input (2), naming the claim.
    lesson["steps"][0]["claims"] = serde_json::json!([{"kind": "stabilizesEarlier"}]);
    std::fs::write(&path, lesson.to_string()).unwrap();
    let bad = jpiaco(&["lesson", "check", &path]);
    let err = String::from_utf8_lossy(&bad.stderr);
    assert_eq!(bad.status.code(), Some(2), "{err}");
    assert!(
        err.contains("claims[0]: stabilizesEarlier: the first step has no step before"),
        "{err}"
    );
}
