//! Degenerate maps and runs: each finishes or reports within a second, with the behaviour
//! docs/limits.md documents.
#![cfg(not(target_arch = "wasm32"))]

use std::time::{Duration, Instant};

use jpiaco::colony::MAX_COLONY_CELLS;
use jpiaco::grid::metrics::validate_path;
use jpiaco::grid::Grid;
use jpiaco::session::Session;
use jpiaco::{Params, Rule};

/// Runs `f` and checks it took under a second.
fn quick<T>(what: &str, f: impl FnOnce() -> T) -> T {
    let t0 = Instant::now();
    let r = f();
    assert!(
        t0.elapsed() < Duration::from_secs(1),
        "{what} took {:?}",
        t0.elapsed()
    );
    r
}

fn walls(w: u32, h: u32) -> Grid {
    Grid::from_cells(w, h, vec![1; (w * h) as usize]).unwrap()
}

#[test]
fn one_cell_map_is_start_and_goal() {
    let mut p = Session::new(1, 1).unwrap();
    assert_eq!((p.start(), p.goal()), ((0, 0), (0, 0)));
    let st = quick("1x1", || p.step_many(20).unwrap());
    assert_eq!(st.arrived, 50);
    assert_eq!(st.best.unwrap().length, 0.0);
    assert_eq!(st.stabilized_at, Some(1));
    assert!(p.jps().unwrap().found);
}

#[test]
fn start_equal_to_goal_on_a_big_map() {
    let mut p = Session::new(300, 300).unwrap();
    p.set_goal(0, 0).unwrap();
    let st = quick("start = goal", || p.step_many(5).unwrap());
    assert_eq!(st.best.unwrap().length, 0.0);
    assert_eq!(p.colony().unwrap().best_path(), &[0]);
}

#[test]
fn corridors_one_cell_wide() {
    for (w, h) in [(40, 1), (1, 40)] {
        let mut p = Session::new(w, h).unwrap();
        let st = quick("corridor", || p.step_many(10).unwrap());
        assert_eq!(st.best.unwrap().length, 39.0, "{w}x{h}");
        assert_eq!(st.best.unwrap().turns, 0);
        assert_eq!(st.arrived, 50, "no ant can go wrong in a corridor");
    }
}

#[test]
fn all_walls_is_refused_with_a_message() {
    let mut p = Session::from_grid(walls(10, 10), Params::default());
    let e = quick("all walls", || p.step().unwrap_err());
    assert!(
        e.to_string().contains("start (0,0)") && e.to_string().contains("wall"),
        "{e}"
    );
    assert!(p.jps().is_err());
}

#[test]
fn walled_in_goal_and_start_are_unreachable() {
    for (block_around, what) in [((250u32, 250u32), "goal"), ((1, 1), "start")] {
        let mut p = Session::new(256, 256).unwrap();
        let (cx, cy) = block_around;
        for dy in -1i32..=1 {
            for dx in -1i32..=1 {
                if dx != 0 || dy != 0 {
                    p.set_cell((cx as i32 + dx) as u32, (cy as i32 + dy) as u32, true)
                        .unwrap();
                }
            }
        }
        if what == "goal" {
            p.set_goal(cx, cy).unwrap();
        } else {
            p.set_start(cx, cy).unwrap();
        }
        let e = quick(what, || p.step().unwrap_err());
        assert!(
            matches!(e, jpiaco::Error::Unreachable { .. }),
            "{what}: {e}"
        );
        assert!(e.to_string().contains("unreachable"));
        for rule in [Rule::Strict, Rule::Cut] {
            p.set_params(Params {
                rule,
                ..Params::default()
            })
            .unwrap();
            assert!(!p.jps().unwrap().found);
        }
    }
}

#[test]
fn every_ant_lost_still_reports() {
    // The goal is 30 steps away but every ant gives up after 5: no ant ever arrives.
    let mut p = Session::new(31, 5).unwrap();
    p.set_params(Params {
        max_steps: Some(5),
        ..Params::default()
    })
    .unwrap();
    let st = quick("every ant lost", || p.step_many(300).unwrap());
    assert_eq!((st.arrived, st.lost), (0, 50));
    assert_eq!(st.best, None);
    assert_eq!(st.iter_best, None);
    assert_eq!(st.stabilized_at, None);
    assert!(st.tau_min >= 0.0 && st.tau_max.is_finite());
    // Classic ants dying in dead ends: a comb of pockets along the way.
    let mut q = Session::new(41, 9).unwrap();
    for x in (2..40).step_by(2) {
        q.paint_line(x, 1, x, 7, true).unwrap();
    }
    q.set_params(Params::classic()).unwrap();
    let st = quick("comb", || q.step_many(100).unwrap());
    assert_eq!(st.arrived + st.lost, 50);
}

#[test]
fn editing_during_a_run_goes_on_on_the_new_map() {
    let mut p = Session::new(30, 30).unwrap();
    p.step_many(10).unwrap();
    p.paint_line(0, 15, 28, 15, true).unwrap();
    let st = p.step().unwrap();
    assert_eq!(st.iteration, 11, "the run goes on");
    let c = p.colony().unwrap();
    assert_eq!(c.grid(), p.grid(), "the colony runs on the edited map");
    if st.best.is_some() {
        validate_path(c.grid(), c.best_path(), c.start(), c.goal(), Rule::Strict).unwrap();
        assert!(c.best_path().iter().all(|&i| c.grid().free_index(i)));
    }
    // An endpoint moved onto the wall is refused; the run is unaffected.
    assert!(p.set_goal(5, 15).is_err());
}

#[test]
fn big_maps_step_promptly_and_too_big_is_refused() {
    let mut p = Session::new(512, 512).unwrap();
    quick("512x512 iteration", || p.step().unwrap());
    let mut huge = Session::new(2049, 2048).unwrap();
    let e = quick("too big", || huge.step().unwrap_err());
    assert!(
        matches!(e, jpiaco::Error::TooLarge { cells } if cells > MAX_COLONY_CELLS),
        "{e}"
    );
    assert!(e.to_string().contains("2048 x 2048"));
    // Exact search still runs on it.
    assert!(quick("JPS on 2049x2048", || huge.jps().unwrap().found));
}
