#![cfg(not(target_arch = "wasm32"))]
//! Colony quality over the suite, as a test: every generated kind (terrain included) at
//! 20, 50 and 100 cells wide, the 256x256 random preset of the page and both terrain maps
//! at 256, `strict` and `cut` (and `4` and `one` at 20, 50 and 256), default parameters. The
//! full suite (to 512 and the MovingAI maps, 10 seeds) is `jpiaco suite`, in docs/colony-quality.md.

use jpiaco::experiment::default_threads;
use jpiaco::experiment::suite::{self, Kind};
use jpiaco::{Params, Rule};

fn check(maps: &[suite::SuiteMap], rules: &[Rule], seeds: u32) {
    let rows = suite::run(
        maps,
        rules,
        &Params::default(),
        seeds,
        default_threads(),
        |_| {},
    )
    .unwrap();
    let missed: Vec<String> = rows
        .iter()
        .filter(|r| !r.misses.is_empty())
        .map(|r| format!("{} {}: {}", r.map, r.rule, r.misses.join("; ")))
        .collect();
    assert!(missed.is_empty(), "{missed:#?}");
    for r in &rows {
        // JPIACO is never worse than classic ACO, and classic ACO's best is a real path.
        assert!(
            r.jpiaco.ratio.unwrap() <= r.aco.ratio.unwrap() + 1e-9,
            "{}",
            r.map
        );
        assert!(r.aco.ratio.unwrap() >= 1.0 - 1e-9, "{}", r.map);
    }
}

#[test]
fn small_and_mid_suite_maps_meet_the_targets() {
    check(
        &suite::maps(&[20, 50, 100], false),
        &[Rule::Strict, Rule::Cut],
        4,
    );
}

/// The same targets under the four-connected rule and "at most one blocked corner", seeded
/// by the exact search of each (the four-connected JPS, A*), at 20 and 50 cells and the
/// page's 256 preset (`jpiaco suite --rules 4,one` runs more).
#[test]
fn the_suite_meets_the_targets_under_4_and_one() {
    let rules = [Rule::Four, Rule::One];
    check(&suite::maps(&[20, 50], false), &rules, 3);
    check(
        &[suite::generated(Kind::Noise(25), 256, 1).unwrap()],
        &rules,
        2,
    );
}

#[test]
fn the_pages_random_preset_at_256_meets_the_targets() {
    let m = suite::generated(Kind::Noise(25), 256, 1).unwrap();
    check(&[m], &[Rule::Strict, Rule::Cut], 2);
}

/// Terrain at 256: JPIACO within 1% of the exact cost (A*'s, which seeds it) round the mud
/// and over the river's fords, under every rule.
#[test]
fn the_terrain_maps_at_256_meet_the_targets() {
    let maps = [
        suite::generated(Kind::Mud, 256, suite::MAP_SEED).unwrap(),
        suite::generated(Kind::River, 256, suite::MAP_SEED).unwrap(),
    ];
    assert!(maps.iter().all(|m| !m.grid.uniform()));
    check(&maps, &Rule::ALL, 2);
}
