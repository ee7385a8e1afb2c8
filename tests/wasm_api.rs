//! The JavaScript API, run in wasm by `wasm-pack test --node` and in headless Chrome
//! (`WASM_BINDGEN_USE_BROWSER=1 wasm-pack test --headless --chrome`).
#![cfg(target_arch = "wasm32")]

#[path = "common/fixture.rs"]
mod fixture;

use jpiaco::wasm::Planner;
use js_sys::{Array, Error, Object, Reflect, Uint32Array};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn n(v: f64) -> JsValue {
    JsValue::from_f64(v)
}

fn get(o: &Object, k: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(k)).unwrap()
}

fn obj(pairs: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in pairs {
        Reflect::set(&o, &JsValue::from_str(k), v).unwrap();
    }
    o.into()
}

/// The message of the `Error` a call threw.
#[track_caller]
fn message<T>(r: Result<T, JsValue>) -> String {
    match r {
        Ok(_) => panic!("expected an error"),
        Err(v) => {
            assert!(v.is_instance_of::<Error>(), "not an Error");
            assert!(get(v.unchecked_ref(), "kind").is_string(), "no kind");
            String::from(v.unchecked_into::<Error>().message())
        }
    }
}

/// The `kind` and `field` of a refusal (`field` "" when it has none).
fn kind_field<T>(r: Result<T, JsValue>) -> (String, String) {
    let e: Object = r.err().expect("expected an error").unchecked_into();
    (
        get(&e, "kind").as_string().unwrap(),
        get(&e, "field").as_string().unwrap_or_default(),
    )
}

/// Copies a view into a Vec without the hazard of `to_vec` (allocating first may grow
/// wasm memory and detach the view): allocate, then take a fresh view and copy.
fn copy_u32(view: impl Fn() -> Uint32Array) -> Vec<u32> {
    let mut v = vec![0; view().length() as usize];
    view().copy_to(&mut v);
    v
}

/// Sets `fields` and every switch `on` (JPIACO) or off (the classic colony).
fn set_with_switches(p: &mut Planner, mut fields: Vec<(String, JsValue)>, on: bool) {
    for name in Planner::switches().iter() {
        fields.push((name.as_string().unwrap(), JsValue::from_bool(on)));
    }
    let refs: Vec<(&str, JsValue)> = fields
        .iter()
        .map(|(k, v)| (k.as_str(), v.clone()))
        .collect();
    p.set_params(obj(&refs)).unwrap();
}

fn classic20() -> Planner {
    Planner::from_map_text(JsValue::from_str(fixture::CLASSIC20)).unwrap()
}

#[wasm_bindgen_test]
fn stepping_advances_and_views_change() {
    let mut p = classic20();
    assert_eq!((p.width(), p.height()), (20, 20));
    assert_eq!(p.cells().length(), 400);
    p.reset().unwrap();
    assert!(p.seed_cells(JsValue::UNDEFINED).unwrap().length() > 0);
    // JPIACO's seed path is already the best on classic20 and sits at tau_max, every other
    // cell at tau_min: its first update changes no cell. JPS seeding off, the field moves.
    p.set_params(obj(&[("jpsSeed", JsValue::FALSE)])).unwrap();
    p.reset().unwrap();
    let before: Vec<f32> = p.pheromone(JsValue::UNDEFINED).unwrap().to_vec();
    assert_eq!(before.len(), 400);
    let s1 = p.step().unwrap();
    assert_eq!(get(&s1, "iteration").as_f64(), Some(1.0));
    let after: Vec<f32> = p.pheromone(JsValue::UNDEFINED).unwrap().to_vec();
    assert_ne!(before, after, "pheromone did not change");
    let ants = p.ant_paths(JsValue::UNDEFINED).unwrap();
    let offsets: Uint32Array = get(&ants, "offsets").unchecked_into();
    assert_eq!(offsets.length(), 51);
    let cells: Uint32Array = get(&ants, "cells").unchecked_into();
    assert_eq!(cells.length(), offsets.get_index(50));
    let s = p.step_many(n(9.0)).unwrap();
    assert_eq!(get(&s, "iteration").as_f64(), Some(10.0));
    assert_eq!(p.iteration(), 10);
    let best = get(&s, "bestLength").as_f64().unwrap();
    let jps = p.jps().unwrap();
    let optimal = get(&jps, "length").as_f64().unwrap();
    assert!((optimal - 37.8995).abs() < 1e-4);
    assert!(best >= optimal - 1e-9);
    assert!(p.best_path(JsValue::UNDEFINED).unwrap().length() > 1);
    let jp: Uint32Array = get(&jps, "jumpPoints").unchecked_into();
    assert_eq!(jp.get_index(0), 0);
    assert!(get(&jps, "expanded").as_f64().unwrap() > 0.0);
    for k in [
        "arrived",
        "lost",
        "pau",
        "tauMin",
        "tauMax",
        "stabilizedAt",
        "bestTurns",
    ] {
        assert!(get(&s, k).as_f64().is_some(), "{k}");
    }
}

#[wasm_bindgen_test]
fn views_are_views_not_copies() {
    let mut p = Planner::new(n(8.0), n(8.0)).unwrap();
    let view = p.cells();
    assert_eq!(view.get_index(9), 0);
    p.set_cell(n(1.0), n(1.0), JsValue::TRUE).unwrap();
    // The same view sees the change (no memory growth happened in between).
    assert_eq!(view.get_index(9), 1);
}

#[wasm_bindgen_test]
fn bad_input_throws_and_leaves_the_planner_usable() {
    let mut p = classic20();
    let cases: Vec<(String, &str)> = vec![
        (message(Planner::new(n(0.0), n(5.0))), "width"),
        (
            message(Planner::new(JsValue::from_str("10"), n(5.0))),
            "width",
        ),
        (message(Planner::new(n(10.0), n(f64::NAN))), "height"),
        (
            message(Planner::from_map_text(JsValue::from_str("00\n0x\n"))),
            "line 2",
        ),
        (
            message(p.set_cell(n(20.0), n(0.0), JsValue::TRUE)),
            "x must be an integer in 0..=19",
        ),
        (message(p.set_cell(n(-1.0), n(0.0), JsValue::TRUE)), "x"),
        (message(p.set_cell(n(1.5), n(0.0), JsValue::TRUE)), "x"),
        (message(p.set_cell(n(1.0), n(0.0), n(1.0))), "blocked"),
        (
            message(p.paint_line(n(0.0), n(0.0), n(1e9), n(0.0), JsValue::TRUE)),
            "x",
        ),
        (message(p.set_start(n(6.0), n(0.0))), "wall"),
        (message(p.set_goal(JsValue::UNDEFINED, n(0.0))), "undefined"),
        (message(p.set_params(obj(&[("alpha", n(-1.0))]))), "alpha"),
        (
            message(p.set_params(obj(&[("rho", n(1.0))]))),
            "rho: must be a number in (0, 1)",
        ),
        (message(p.set_params(obj(&[("ants", n(0.0))]))), "ants"),
        (
            message(p.set_params(obj(&[("bogus", n(1.0))]))),
            "unknown parameter",
        ),
        (
            message(p.set_params(obj(&[("rule", JsValue::from_str("diag"))]))),
            "rule",
        ),
        (
            message(p.set_params(obj(&[("jpsSeed", n(1.0))]))),
            "jpsSeed",
        ),
        (message(p.set_params(JsValue::from_str("ants=5"))), "object"),
        (message(p.step_many(n(0.0))), "n must be"),
        (message(p.to_map_text(JsValue::from_str("png"))), "movingai"),
        (message(p.load_link(JsValue::from_str("v1;broken"))), "link"),
        (
            message(p.load_random(n(10.0), n(10.0), n(2.0), n(1.0))),
            "density",
        ),
    ];
    for (msg, needle) in &cases {
        assert!(msg.contains(needle), "{msg:?} lacks {needle:?}");
    }
    // Nothing changed, and the planner still works.
    assert_eq!(get(&p.params(), "alpha").as_f64(), Some(1.0));
    assert_eq!(get(&p.params(), "ants").as_f64(), Some(50.0));
    assert_eq!((p.width(), p.height()), (20, 20));
    let s = p.step().unwrap();
    assert_eq!(get(&s, "iteration").as_f64(), Some(1.0));
    // An all-or-nothing update: one bad field keeps the good ones out too.
    let _ = p.set_params(obj(&[("ants", n(5.0)), ("beta", n(-2.0))]));
    assert_eq!(get(&p.params(), "ants").as_f64(), Some(50.0));
    p.set_params(obj(&[("ants", n(5.0)), ("maxSteps", JsValue::NULL)]))
        .unwrap();
    assert_eq!(get(&p.params(), "ants").as_f64(), Some(5.0));
}

#[wasm_bindgen_test]
fn unreachable_goal_is_reported_not_hung() {
    let mut p = Planner::new(n(6.0), n(6.0)).unwrap();
    p.paint_line(n(0.0), n(3.0), n(5.0), n(3.0), JsValue::TRUE)
        .unwrap();
    let m = message(p.step());
    assert!(m.contains("unreachable"), "{m}");
    let jps = p.jps().unwrap();
    assert_eq!(get(&jps, "found").as_bool(), Some(false));
    p.set_cell(n(2.0), n(3.0), JsValue::FALSE).unwrap();
    assert!(p.step().is_ok());
}

/// Generated maps always join start and goal: `loadRandom` at 100x100 and 25% walls cuts
/// a corner off for some seeds, and then carves the fewest walls and says how many.
#[wasm_bindgen_test]
fn generated_maps_always_reach_the_goal() {
    let found = |p: &mut Planner| get(&p.jps().unwrap(), "found").as_bool();
    let mut carved_any = false;
    for seed in 0..12 {
        let mut p = Planner::new(n(100.0), n(100.0)).unwrap();
        let carved = p
            .load_random(n(100.0), n(100.0), n(0.25), n(seed as f64))
            .unwrap();
        carved_any |= carved > 0;
        // The generator's map, with exactly `carved` walls unblocked.
        let raw = jpiaco::grid::generate::random_obstacles(100, 100, 0.25, seed).unwrap();
        let cells = copy_u8(|| p.cells());
        let opened = raw.cells().iter().zip(&cells).filter(|(a, b)| a != b);
        assert!(opened.clone().all(|(&a, &b)| (a, b) == (1, 0)));
        assert_eq!(opened.count() as u32, carved, "seed {seed}");
        assert_eq!(found(&mut p), Some(true), "random, seed {seed}");
        // Under the cut rule as well: the passage is 4-connected.
        p.set_params(obj(&[("rule", JsValue::from_str("cut"))]))
            .unwrap();
        assert_eq!(found(&mut p), Some(true), "random cut, seed {seed}");
        // Start and goal on the corners (or the free cells nearest them).
        let (s, g): (Array, Array) = (p.start(), p.goal());
        assert!(s.get(0).as_f64().unwrap() + s.get(1).as_f64().unwrap() <= 4.0);
        assert!(g.get(0).as_f64().unwrap() + g.get(1).as_f64().unwrap() >= 194.0);
        p.load_blocks(n(100.0), n(100.0), n(0.4), n(seed as f64))
            .unwrap();
        assert_eq!(found(&mut p), Some(true), "blocks, seed {seed}");
        assert_eq!(p.load_rooms(n(100.0), n(100.0), n(seed as f64)).unwrap(), 0);
        assert_eq!(found(&mut p), Some(true), "rooms, seed {seed}");
        // The terrain presets: the generator's costs, searched by A*.
        p.load_mud(n(60.0), n(60.0), n(seed as f64)).unwrap();
        let mud = jpiaco::grid::generate::mud(60, 60, seed).unwrap();
        assert_eq!(copy_u8(|| p.costs().unchecked_into()), mud.costs().unwrap());
        p.load_river(n(60.0), n(60.0), n(seed as f64)).unwrap();
        let r = p.exact().unwrap();
        assert_eq!(get(&r, "found").as_bool(), Some(true), "river, seed {seed}");
        assert_eq!(get(&r, "algo").as_string().as_deref(), Some("astar"));
        p.step().unwrap();
    }
    assert!(
        carved_any,
        "no seed needed a passage: the test tests nothing"
    );
    // Deterministic for a seed.
    let mut a = Planner::new(n(100.0), n(100.0)).unwrap();
    let mut b = Planner::new(n(100.0), n(100.0)).unwrap();
    a.load_blocks(n(100.0), n(100.0), n(0.45), n(7.0)).unwrap();
    b.load_blocks(n(100.0), n(100.0), n(0.45), n(7.0)).unwrap();
    assert_eq!(a.cells().to_vec(), b.cells().to_vec());
}

#[wasm_bindgen_test]
fn map_text_and_links_round_trip() {
    let mut p = classic20();
    p.set_goal(n(18.0), n(19.0)).unwrap();
    let text = p.to_map_text(JsValue::from_str("movingai")).unwrap();
    let q = Planner::from_map_text(JsValue::from_str(&text)).unwrap();
    assert_eq!(q.cells().to_vec(), p.cells().to_vec());
    let link = p.to_link();
    let mut r = Planner::new(n(3.0), n(3.0)).unwrap();
    r.load_link(JsValue::from_str(&link)).unwrap();
    assert_eq!(r.cells().to_vec(), p.cells().to_vec());
    let goal: Array = r.goal();
    assert_eq!(goal.get(0).as_f64(), Some(18.0));
}

/// The same seed gives, through the JS API in wasm, exactly the run the native build
/// recorded in tests/fixtures/determinism.txt (which a native test regenerates and checks).
#[wasm_bindgen_test]
fn same_seed_same_run_as_native() {
    let cases = fixture::parse(include_str!("fixtures/determinism.txt"));
    assert!(cases.len() >= 6);
    // Through a lone planner, and through the comparison session (the board named like the
    // case's variant: its other board runs beside it and must not disturb it).
    for (case, comparison) in cases.iter().flat_map(|c| [(c, false), (c, true)]) {
        let parts: Vec<&str> = case.map.split(':').collect();
        let mut p = classic20();
        if comparison {
            let mut q = Planner::comparison(n(20.0), n(20.0)).unwrap();
            q.load_map_text(JsValue::from_str(fixture::CLASSIC20))
                .unwrap();
            q.reset_endpoints();
            p = q;
        }
        let board = if comparison {
            JsValue::from_str(&case.variant)
        } else {
            JsValue::UNDEFINED
        };
        match parts[0] {
            "classic20" => {}
            // The native half loads the generator's map as it is: joined already, so
            // nothing may be carved here.
            "random" => assert_eq!(
                p.load_random(
                    n(parts[1].parse().unwrap()),
                    n(parts[2].parse().unwrap()),
                    n(parts[3].parse().unwrap()),
                    n(parts[4].parse().unwrap()),
                )
                .unwrap(),
                0,
                "{}",
                case.map
            ),
            "maze" => p
                .load_maze(
                    n(parts[1].parse().unwrap()),
                    n(parts[2].parse().unwrap()),
                    n(parts[3].parse().unwrap()),
                )
                .unwrap(),
            other => panic!("unknown map {other}"),
        }
        // classic20 loads with start (0,0) and goal (19,19), as natively. JPIACO runs with
        // the default switches (as the native half's `Params::default()`), the classic
        // colony with every switch off.
        let fields = vec![
            ("rule".to_string(), JsValue::from_str(&case.rule)),
            ("seed".to_string(), n(case.seed as f64)),
            ("deadEnd".to_string(), JsValue::from_str(&case.dead_end)),
        ];
        if case.variant == "aco" {
            set_with_switches(&mut p, fields, false);
        } else {
            p.set_params(jpiaco_defaults()).unwrap();
            let refs: Vec<(&str, JsValue)> = fields
                .iter()
                .map(|(k, v)| (k.as_str(), v.clone()))
                .collect();
            p.set_params(obj(&refs)).unwrap();
        }
        let bi = if comparison {
            let names: Vec<String> = p.boards().iter().filter_map(|v| v.as_string()).collect();
            names.iter().position(|b| *b == case.variant).unwrap()
        } else {
            0
        };
        let mut last = JsValue::NULL;
        for k in 1..=case.iters {
            if case.edit.is_some_and(|(at, _)| at + 1 == k) {
                let [x0, y0, x1, y1] = case.edit.unwrap().1.map(|v| n(v as f64));
                p.paint_line(x0, y0, x1, y1, JsValue::TRUE).unwrap();
            }
            last = p.step_boards().unwrap().get(bi as u32);
        }
        let s: Object = last.unchecked_into();
        let ants = copy_u32(|| get(&p.ant_paths(board.clone()).unwrap(), "cells").unchecked_into());
        let best = copy_u32(|| p.best_path(board.clone()).unwrap());
        let got = fixture::outputs(
            get(&s, "bestLength").as_f64(),
            get(&s, "stabilizedAt").as_f64().map(|k| k as u32),
            &ants,
            &best,
        );
        let want = format!(
            "length={} stabilized={} ants={} path={}",
            case.length_bits.as_deref().unwrap(),
            case.stabilized.as_deref().unwrap(),
            case.ants.as_deref().unwrap(),
            case.path.as_deref().unwrap()
        );
        assert_eq!(got, want, "{} (comparison: {comparison})", case.inputs());
    }
}

/// Values of the wrong type or out of every range.
fn hostile_numbers() -> Vec<JsValue> {
    vec![
        n(f64::NAN),
        n(-1.0),
        n(1e300),
        n(f64::INFINITY),
        n(1.5),
        JsValue::from_str("3"),
        JsValue::UNDEFINED,
        JsValue::NULL,
        Object::new().into(),
        JsValue::TRUE,
    ]
}

fn hostile_texts() -> Vec<JsValue> {
    vec![
        n(5.0),
        JsValue::UNDEFINED,
        JsValue::NULL,
        Object::new().into(),
        JsValue::TRUE,
    ]
}

/// Every exported function, called with every kind of bad argument, throws an `Error` with
/// a message, changes nothing, and leaves the planner working.
#[wasm_bindgen_test]
fn every_function_refuses_bad_arguments() {
    let mut p = classic20();
    let cells_before = copy_u8(|| p.cells());
    let ok = JsValue::from_f64;
    let t = JsValue::TRUE;
    let mut thrown = 0;
    let mut check = |msg: String, what: &str, p: &mut Planner| {
        assert!(!msg.is_empty(), "{what}: empty message");
        thrown += 1;
        let s = p.step().unwrap();
        assert!(
            get(&s, "iteration").as_f64().unwrap() >= 1.0,
            "{what}: planner broken"
        );
    };
    for bad in hostile_numbers() {
        let b = || bad.clone();
        // Numbers: every numeric argument position of every function.
        check(message(Planner::new(b(), ok(5.0))), "new w", &mut p);
        check(message(Planner::new(ok(5.0), b())), "new h", &mut p);
        check(
            message(p.load_random(b(), ok(10.0), ok(0.2), ok(1.0))),
            "loadRandom w",
            &mut p,
        );
        check(
            message(p.load_random(ok(10.0), b(), ok(0.2), ok(1.0))),
            "loadRandom h",
            &mut p,
        );
        check(
            message(p.load_random(ok(10.0), ok(10.0), ok(0.2), b())),
            "loadRandom seed",
            &mut p,
        );
        check(
            message(p.load_maze(b(), ok(10.0), ok(1.0))),
            "loadMaze w",
            &mut p,
        );
        check(
            message(p.load_rooms(ok(30.0), b(), ok(1.0))),
            "loadRooms h",
            &mut p,
        );
        check(
            message(p.load_rooms(ok(30.0), ok(30.0), b())),
            "loadRooms seed",
            &mut p,
        );
        check(
            message(p.load_mud(b(), ok(30.0), ok(1.0))),
            "loadMud w",
            &mut p,
        );
        check(
            message(p.load_river(ok(30.0), ok(30.0), b())),
            "loadRiver seed",
            &mut p,
        );
        check(
            message(p.load_blocks(b(), ok(10.0), ok(0.2), ok(1.0))),
            "loadBlocks w",
            &mut p,
        );
        check(
            message(p.load_blocks(ok(10.0), ok(10.0), ok(0.2), b())),
            "loadBlocks seed",
            &mut p,
        );
        check(
            message(p.load_maze(ok(10.0), ok(10.0), b())),
            "loadMaze seed",
            &mut p,
        );
        check(message(p.load_empty(ok(10.0), b())), "loadEmpty h", &mut p);
        check(
            message(p.set_cell(b(), ok(0.0), t.clone())),
            "setCell x",
            &mut p,
        );
        check(
            message(p.set_cell(ok(1.0), b(), t.clone())),
            "setCell y",
            &mut p,
        );
        check(
            message(p.paint_line(ok(0.0), ok(0.0), b(), ok(0.0), t.clone())),
            "paintLine x1",
            &mut p,
        );
        check(
            message(p.paint_line(ok(0.0), b(), ok(1.0), ok(0.0), t.clone())),
            "paintLine y0",
            &mut p,
        );
        check(
            message(p.paint_cost_line(ok(0.0), ok(0.0), ok(3.0), ok(0.0), b())),
            "paintCostLine cost",
            &mut p,
        );
        check(
            message(p.paint_cost_line(ok(0.0), b(), ok(3.0), ok(0.0), ok(5.0))),
            "paintCostLine y0",
            &mut p,
        );
        check(message(p.set_start(b(), ok(0.0))), "setStart x", &mut p);
        check(message(p.set_goal(ok(19.0), b())), "setGoal y", &mut p);
        check(message(p.step_many(b())), "stepMany n", &mut p);
        if bad.as_f64().is_none_or(|v| !(0.0..=1.0).contains(&v)) {
            check(
                message(p.load_random(ok(10.0), ok(10.0), b(), ok(1.0))),
                "loadRandom density",
                &mut p,
            );
            check(
                message(p.load_blocks(ok(10.0), ok(10.0), b(), ok(1.0))),
                "loadBlocks density",
                &mut p,
            );
        }
        if bad.as_bool().is_none() {
            check(
                message(p.set_cell(ok(1.0), ok(0.0), b())),
                "setCell blocked",
                &mut p,
            );
            check(
                message(p.paint_line(ok(0.0), ok(0.0), ok(1.0), ok(0.0), b())),
                "paintLine blocked",
                &mut p,
            );
        }
        // Every parameter, with every bad value.
        for (name, _) in jpiaco::colony::params::Params::default().fields() {
            if (name == "maxSteps" || name == "maxBacktracks") && bad.is_null() {
                continue; // null means "auto" there
            }
            let r = p.set_params(obj(&[(name, b())]));
            // 1.5 is a fine alpha and true a fine switch; nothing else in the list is fine anywhere.
            if r.is_ok() {
                let real = [
                    "alpha",
                    "beta",
                    "q",
                    "tau0",
                    "etaGoal",
                    "gau",
                    "turnWeight",
                    "pauMax",
                    "pauMin",
                    "detourWeight",
                    "robotRadius",
                    "inflationRadius",
                    "costScaling",
                ];
                let switches: Vec<String> = Planner::switches()
                    .iter()
                    .map(|s| s.as_string().unwrap())
                    .collect();
                let fine = (matches!(bad.as_f64(), Some(v) if v == 1.5) && real.contains(&name))
                    || (bad.as_bool().is_some() && switches.iter().any(|s| s == name));
                assert!(fine, "setParams({{{name}: {bad:?}}}) was accepted");
                p.set_params(jpiaco_defaults()).unwrap();
                continue;
            }
            let msg = message(r);
            assert!(msg.contains(name), "{name}: {msg}");
            check(msg, name, &mut p);
        }
        check(
            message(p.explain_move(b(), ok(0.0), JsValue::UNDEFINED)),
            "explainMove ant",
            &mut p,
        );
        check(
            message(p.explain_move(ok(0.0), b(), JsValue::UNDEFINED)),
            "explainMove move",
            &mut p,
        );
        check(
            message(p.explain_at(b(), ok(0.0), ok(0.0), JsValue::UNDEFINED)),
            "explainAt ant",
            &mut p,
        );
        check(
            message(p.explain_at(ok(0.0), b(), ok(0.0), JsValue::UNDEFINED)),
            "explainAt x",
            &mut p,
        );
    }
    for bad in hostile_texts() {
        let b = || bad.clone();
        check(message(Planner::from_map_text(b())), "fromMapText", &mut p);
        check(message(p.load_map_text(b())), "loadMapText", &mut p);
        check(message(p.to_map_text(b())), "toMapText", &mut p);
        check(message(p.load_link(b())), "loadLink", &mut p);
        if !bad.is_object() {
            // (An empty object is a valid, empty update.)
            check(message(p.set_params(b())), "setParams", &mut p);
        }
    }
    check(
        message(p.set_params(Array::new().into())),
        "setParams array",
        &mut p,
    );
    assert!(thrown > 200, "only {thrown} refusals checked");
    // Nothing changed.
    assert_eq!(copy_u8(|| p.cells()), cells_before);
    assert_eq!((p.width(), p.height()), (20, 20));
    assert_eq!(get(&p.params(), "ants").as_f64(), Some(50.0));
}

fn jpiaco_defaults() -> JsValue {
    let o = Object::new();
    for (k, v) in jpiaco::colony::params::Params::default().fields() {
        let js = match v {
            jpiaco::colony::params::Value::Num(x) => JsValue::from_f64(x),
            jpiaco::colony::params::Value::Str(s) => JsValue::from_str(&s),
            jpiaco::colony::params::Value::Bool(b) => JsValue::from_bool(b),
            jpiaco::colony::params::Value::Null => JsValue::NULL,
        };
        Reflect::set(&o, &JsValue::from_str(k), &js).unwrap();
    }
    o.into()
}

fn copy_u8(view: impl Fn() -> js_sys::Uint8Array) -> Vec<u8> {
    let mut v = vec![0; view().length() as usize];
    view().copy_to(&mut v);
    v
}

#[wasm_bindgen_test]
fn degenerate_maps_finish_with_documented_results() {
    // 1x1: start = goal, length 0.
    let mut p = Planner::new(n(1.0), n(1.0)).unwrap();
    let s = p.step_many(n(5.0)).unwrap();
    assert_eq!(get(&s, "bestLength").as_f64(), Some(0.0));
    // A 1xN corridor.
    let mut p = Planner::new(n(1.0), n(30.0)).unwrap();
    let s = p.step_many(n(5.0)).unwrap();
    assert_eq!(get(&s, "bestLength").as_f64(), Some(29.0));
    // All walls: start on a wall is reported.
    let mut p = Planner::from_map_text(JsValue::from_str("111\n111\n")).unwrap();
    assert!(message(p.step()).contains("wall"));
    assert!(message(p.reset()).contains("wall"));
    // Goal walled in.
    let mut p = Planner::from_map_text(JsValue::from_str("00000\n00000\n00011\n00010\n")).unwrap();
    p.set_goal(n(4.0), n(3.0)).unwrap();
    assert!(message(p.step()).contains("unreachable"));
    // Every ant gives up: a run of empty iterations, all reported.
    let mut p = Planner::new(n(40.0), n(3.0)).unwrap();
    p.set_params(obj(&[("maxSteps", n(3.0))])).unwrap();
    let s = p.step_many(n(200.0)).unwrap();
    assert_eq!(get(&s, "arrived").as_f64(), Some(0.0));
    assert!(get(&s, "bestLength").is_null());
    assert!(get(&s, "stabilizedAt").is_null());
    // Edited during a run: the run goes on on the new map; new walls hold no pheromone and
    // no ant or best path crosses them.
    let mut p = Planner::new(n(20.0), n(20.0)).unwrap();
    p.step_many(n(5.0)).unwrap();
    p.paint_line(n(0.0), n(10.0), n(18.0), n(10.0), JsValue::TRUE)
        .unwrap();
    assert!(p.has_colony());
    let s = p.step().unwrap();
    assert_eq!(get(&s, "iteration").as_f64(), Some(6.0));
    let cells = copy_u8(|| p.cells());
    let tau = p.pheromone(JsValue::UNDEFINED).unwrap().to_vec();
    let ants = p.ant_paths(JsValue::UNDEFINED).unwrap();
    let ant_cells = Uint32Array::from(get(&ants, "cells")).to_vec();
    for i in 0..cells.len() {
        if cells[i] != 0 {
            assert_eq!(tau[i], 0.0, "cell {i}: a new wall lost its pheromone");
        }
    }
    assert!(
        ant_cells.iter().all(|&c| cells[c as usize] == 0),
        "an ant crossed a wall"
    );
    let best = p.best_path(JsValue::UNDEFINED).unwrap().to_vec();
    assert!(
        best.iter().all(|&c| cells[c as usize] == 0),
        "the best crosses a wall"
    );
    // Too big for a colony: refused before allocating.
    let mut p = Planner::new(n(2049.0), n(2048.0)).unwrap();
    assert!(message(p.reset()).contains("2048 x 2048"));
}

/// 10,000 iterations on a 100x100 map: wasm memory stops growing after warm-up and the
/// results stay valid.
#[wasm_bindgen_test]
fn long_run_memory_is_flat() {
    let mut p = Planner::new(n(100.0), n(100.0)).unwrap();
    p.load_random(n(100.0), n(100.0), n(0.2), n(1.0)).unwrap();
    let jps = p.jps().unwrap();
    assert_eq!(get(&jps, "found").as_bool(), Some(true));
    let optimal = get(&jps, "length").as_f64().unwrap();
    let bytes = || {
        let mem = wasm_bindgen::memory();
        let buf = Reflect::get(&mem, &JsValue::from_str("buffer")).unwrap();
        Reflect::get(&buf, &JsValue::from_str("byteLength"))
            .unwrap()
            .as_f64()
            .unwrap()
    };
    p.step_many(n(1000.0)).unwrap();
    let warm = bytes();
    let s = p.step_many(n(9000.0)).unwrap();
    assert_eq!(get(&s, "iteration").as_f64(), Some(10_000.0));
    assert_eq!(bytes(), warm, "wasm memory grew after warm-up");
    let best = get(&s, "bestLength").as_f64().unwrap();
    assert!(
        best >= optimal - 1e-9 && best.is_finite(),
        "best {best} vs optimal {optimal}"
    );
    let tmin = get(&s, "tauMin").as_f64().unwrap();
    let tmax = get(&s, "tauMax").as_f64().unwrap();
    assert!(tmin > 0.0 && tmin <= tmax && tmax.is_finite());
    let path = copy_u32(|| p.best_path(JsValue::UNDEFINED).unwrap());
    let cells = copy_u8(|| p.cells());
    assert_eq!(path[0], 0);
    assert_eq!(*path.last().unwrap(), 100 * 100 - 1);
    // A legal walk: free cells, unit steps, no corner cut (strict), length as reported.
    let mut length = 0.0;
    for w in path.windows(2) {
        let (ax, ay) = ((w[0] % 100) as i64, (w[0] / 100) as i64);
        let (bx, by) = ((w[1] % 100) as i64, (w[1] / 100) as i64);
        let (dx, dy) = (bx - ax, by - ay);
        assert!(
            dx.abs() <= 1 && dy.abs() <= 1 && (dx, dy) != (0, 0),
            "{w:?} not a step"
        );
        assert_eq!(cells[w[1] as usize], 0, "{} is a wall", w[1]);
        if dx != 0 && dy != 0 {
            assert_eq!(cells[(ay * 100 + bx) as usize], 0, "corner cut at {w:?}");
            assert_eq!(cells[(by * 100 + ax) as usize], 0, "corner cut at {w:?}");
            length += std::f64::consts::SQRT_2;
        } else {
            length += 1.0;
        }
    }
    assert!(
        (length - best).abs() < 1e-6,
        "path length {length} vs reported {best}"
    );
}

#[wasm_bindgen_test]
fn fewest_turns_is_t_and_switches_come_from_rust() {
    let mut p = classic20();
    let f = p.fewest_turns().unwrap();
    assert_eq!(get(&f, "turns").as_f64(), Some(7.0));
    let jps = p.jps().unwrap();
    assert_eq!(get(&f, "length").as_f64(), get(&jps, "length").as_f64());
    let names: Vec<String> = Planner::switches()
        .iter()
        .map(|s| s.as_string().unwrap())
        .collect();
    let from_table: Vec<String> = jpiaco::colony::params::switches()
        .map(String::from)
        .collect();
    assert_eq!(
        names, from_table,
        "the switch list is the parameter table's"
    );
    assert!(names.iter().any(|n| n == "fieldHeuristic"));
}

#[wasm_bindgen_test]
fn param_schema_lists_every_parameter_with_its_default_and_range() {
    let p = Planner::new(n(20.0), n(20.0)).unwrap();
    let params = p.params();
    let schema = Planner::param_schema();
    let names: Vec<String> = schema
        .iter()
        .map(|s| get(&s.unchecked_into(), "name").as_string().unwrap())
        .collect();
    let keys: Vec<String> = Object::keys(&params)
        .iter()
        .map(|k| k.as_string().unwrap())
        .collect();
    assert_eq!(names, keys, "the schema lists exactly params(), in order");
    let switches: Vec<String> = Planner::switches()
        .iter()
        .map(|s| s.as_string().unwrap())
        .collect();
    for entry in schema.iter() {
        let e: Object = entry.unchecked_into();
        let name = get(&e, "name").as_string().unwrap();
        // The default is the value a fresh planner has.
        let default = get(&e, "default");
        assert_eq!(default, get(&params, &name), "{name} default");
        let kind = get(&e, "kind").as_string().unwrap();
        assert_eq!(kind == "switch", switches.contains(&name), "{name}");
        assert!(!get(&e, "meaning").as_string().unwrap().is_empty());
        assert!(get(&e, "flag").as_string().unwrap().starts_with("--"));
        match kind.as_str() {
            "int" | "real" => {
                let (lo, hi) = (
                    get(&e, "min").as_f64().unwrap(),
                    get(&e, "max").as_f64().unwrap(),
                );
                assert!(lo <= hi, "{name}");
                // Just past the top is refused, with the schema's words in the message.
                let over = if hi < 1e15 {
                    hi * 2.0 + 1.0
                } else {
                    f64::INFINITY
                };
                let mut fresh = Planner::new(n(20.0), n(20.0)).unwrap();
                let msg = message(fresh.set_params(obj(&[(&name, n(over))])));
                let allowed = get(&e, "allowed").as_string().unwrap();
                assert!(
                    msg.contains(allowed.split(',').next().unwrap()),
                    "{name}: {msg}"
                );
            }
            "choice" => {
                let words = Array::from(&get(&e, "choices"));
                assert!(words.includes(&default, 0), "{name}");
            }
            "switch" => assert!(default.as_bool().is_some()),
            other => panic!("{name}: unknown kind {other}"),
        }
    }
}

#[wasm_bindgen_test]
fn refusals_carry_kind_and_field() {
    let mut p = Planner::new(n(10.0), n(10.0)).unwrap();
    let kf = |k: &str, f: &str| (k.to_string(), f.to_string());
    assert_eq!(
        kind_field(p.set_cell(n(12.0), n(1.0), JsValue::TRUE)),
        kf("argument", "x")
    );
    assert_eq!(
        kind_field(p.set_cell(n(1.5), n(1.0), JsValue::TRUE)),
        kf("argument", "x")
    );
    assert_eq!(
        kind_field(p.set_params(obj(&[("rho", n(2.0))]))),
        kf("param", "rho")
    );
    assert_eq!(
        kind_field(p.set_params(obj(&[("bogus", n(1.0))]))),
        kf("param", "params")
    );
    assert_eq!(
        kind_field(p.set_params(obj(&[("ants", Object::new().into())]))),
        kf("param", "ants")
    );
    p.set_cell(n(4.0), n(4.0), JsValue::TRUE).unwrap();
    assert_eq!(
        kind_field(p.set_goal(n(4.0), n(4.0))),
        kf("endpoint", "goal")
    );
    let bad_map = "type octile\nheight 1\nwidth 2\nmap\n.\n";
    let e: Object = p
        .load_map_text(JsValue::from_str(bad_map))
        .err()
        .unwrap()
        .unchecked_into();
    assert_eq!(get(&e, "kind").as_string().as_deref(), Some("map"));
    assert!(
        get(&e, "line").as_f64().is_some(),
        "a map error has its line"
    );
    assert_eq!(
        kind_field(p.to_map_text(JsValue::from_str("png"))),
        kf("argument", "format")
    );
    assert_eq!(
        kind_field(p.smooth_path(JsValue::from_str("x"))),
        kf("argument", "path")
    );
    let outside = Uint32Array::from(&[0u32, 1000][..]);
    assert_eq!(
        kind_field(p.smooth_path(outside.into())),
        kf("argument", "path")
    );
    let line = Uint32Array::from(&[0u32, 1, 2, 3][..]);
    let sm: Object = p.smooth_path(line.into()).unwrap().unchecked_into();
    assert_eq!(get(&sm, "length").as_f64(), Some(3.0));
    // A wall across the map: the goal is unreachable.
    for y in 0..10 {
        p.set_cell(n(5.0), n(y as f64), JsValue::TRUE).unwrap();
    }
    assert_eq!(kind_field(p.reset()), kf("unreachable", ""));
}

#[wasm_bindgen_test]
fn a_run_with_an_edit_is_the_same_through_the_js_api_as_natively() {
    // Natively: the colony stepped, edited (a wall with a gap), stepped again.
    let g = jpiaco::Grid::new(24, 24).unwrap();
    let mut walled = g.clone();
    for y in 0..20 {
        walled.set_blocked(12, y, true);
    }
    let mut c =
        jpiaco::Colony::new(g.clone(), 0, g.len() as u32 - 1, jpiaco::Params::default()).unwrap();
    c.step_many(6);
    c.edit(walled, 0, g.len() as u32 - 1).unwrap();
    let native = c.step_many(6).unwrap();
    // Through the JS API: the same map, painted during the run.
    let mut p = Planner::new(n(24.0), n(24.0)).unwrap();
    p.step_many(n(6.0)).unwrap();
    p.paint_line(n(12.0), n(0.0), n(12.0), n(19.0), JsValue::TRUE)
        .unwrap();
    let s = p.step_many(n(6.0)).unwrap();
    assert_eq!(get(&s, "iteration").as_f64(), Some(12.0));
    assert_eq!(
        get(&s, "bestLength").as_f64(),
        native.best.map(|b| b.length)
    );
    assert_eq!(
        p.best_path(JsValue::UNDEFINED).unwrap().to_vec(),
        c.best_path()
    );
    assert_eq!(
        p.pheromone(JsValue::UNDEFINED).unwrap().to_vec(),
        c.pheromone()
    );
}

/// `stepBoardsFor` with no time to spare walks one ant per board per call, returns null
/// until the round ends, and then the stats `stepBoards` gives; a bad budget is refused.
#[wasm_bindgen_test]
fn rounds_spread_over_calls_are_the_rounds_of_whole_steps() {
    let mut whole = Planner::comparison(n(24.0), n(24.0)).unwrap();
    let mut parts = Planner::comparison(n(24.0), n(24.0)).unwrap();
    let fields = [
        "iteration",
        "arrived",
        "iterBest",
        "iterMean",
        "bestLength",
        "tauMax",
    ];
    let mut calls = 0;
    for k in 1..=5 {
        let a = whole.step_boards().unwrap();
        let b: Array = loop {
            calls += 1;
            let r = parts.step_boards_for(n(0.0)).unwrap();
            if !r.is_null() {
                break r.unchecked_into();
            }
            assert_eq!(
                parts.iteration(),
                k - 1,
                "nothing moves before the round ends"
            );
        };
        for i in 0..2 {
            let (sa, sb): (Object, Object) = (a.get(i).unchecked_into(), b.get(i).unchecked_into());
            for f in fields {
                assert_eq!(get(&sa, f), get(&sb, f), "round {k}, board {i}: {f}");
            }
            assert!(get(&sb, "ms").as_f64().unwrap() >= 0.0);
        }
    }
    let ants = get(&parts.params(), "ants").as_f64().unwrap() as i32;
    assert!(
        calls >= 5 * ants,
        "{calls} calls for 5 rounds of {ants} ants"
    );
    for bad in [
        n(-1.0),
        n(f64::NAN),
        JsValue::from_str("5"),
        JsValue::UNDEFINED,
    ] {
        let (kind, field) = kind_field(parts.step_boards_for(bad));
        assert_eq!((kind.as_str(), field.as_str()), ("argument", "budgetMs"));
    }
    assert_eq!(parts.iteration(), 5, "a refused budget walks nothing");
}

/// `setVariants` makes the boards switch presets, in preset order, and refuses names that
/// are not presets, changing nothing; `compareBoards` gives one row per board.
#[wasm_bindgen_test]
fn switch_presets_run_side_by_side_and_compare_by_board() {
    let mut p = classic20();
    let names =
        |p: &Planner| -> Vec<String> { p.boards().iter().filter_map(|v| v.as_string()).collect() };
    let before = names(&p);
    for bad in [
        Array::of1(&JsValue::from_str("pso")).into(),
        Array::of2(&JsValue::from_str("paper"), &JsValue::from_str("paper")).into(),
        Array::new().into(),
        JsValue::from_str("classic"),
        Array::of1(&n(1.0)).into(),
    ] {
        let (kind, field) = kind_field(p.set_variants(bad));
        assert_eq!((kind.as_str(), field.as_str()), ("argument", "boards"));
        assert_eq!(names(&p), before, "a refused list changes nothing");
    }
    let list = Array::of2(&JsValue::from_str("oracle"), &JsValue::from_str("classic"));
    p.set_variants(list.into()).unwrap();
    assert_eq!(names(&p), ["classic", "oracle"]);
    assert_eq!(p.step_boards().unwrap().length(), 2);
    p.set_params(obj(&[("iterations", n(5.0)), ("ants", n(8.0))]))
        .unwrap();
    let doc = js_sys::JSON::parse(&p.compare_boards(n(2.0)).unwrap()).unwrap();
    let rows: Array = Reflect::get(&doc, &"rows".into()).unwrap().unchecked_into();
    let row_names: Vec<String> = rows
        .iter()
        .map(|r| {
            Reflect::get(&r, &"name".into())
                .unwrap()
                .as_string()
                .unwrap()
        })
        .collect();
    assert_eq!(row_names, ["classic", "oracle"]);
    assert_eq!(
        Reflect::get(&doc, &"seeds".into()).unwrap().as_f64(),
        Some(2.0)
    );
    for bad in [n(0.0), n(101.0), n(1.5), JsValue::UNDEFINED] {
        let (kind, field) = kind_field(p.compare_boards(bad));
        assert_eq!((kind.as_str(), field.as_str()), ("argument", "seeds"));
    }
    // The custom variant is the parameters as set, after the presets.
    p.set_params(obj(&[("jpsSeed", JsValue::FALSE)])).unwrap();
    let list = Array::of2(&JsValue::from_str("custom"), &JsValue::from_str("jpiaco"));
    p.set_variants(list.into()).unwrap();
    assert_eq!(names(&p), ["jpiaco", "custom"]);
    let seeded = |board: &str| {
        let params = p.board_params(JsValue::from_str(board)).unwrap();
        Reflect::get(&params, &"jpsSeed".into()).unwrap().as_bool()
    };
    assert_eq!(
        (seeded("jpiaco"), seeded("custom")),
        (Some(true), Some(false))
    );
}

/// `describeChange` names what changed between two parameter sets, laid over the defaults.
#[wasm_bindgen_test]
fn describe_change_names_the_settings_that_changed() {
    let off = obj(&[("jpsSeed", JsValue::FALSE)]);
    assert_eq!(
        Planner::describe_change(obj(&[]), off.clone()).unwrap(),
        "JPS seeding off"
    );
    assert_eq!(Planner::describe_change(off.clone(), off).unwrap(), "");
    let (kind, field) = kind_field(Planner::describe_change(
        obj(&[("beta", n(-1.0))]),
        obj(&[]),
    ));
    assert_eq!((kind.as_str(), field.as_str()), ("param", "beta"));
}

#[wasm_bindgen_test]
fn a_comparison_session_runs_both_colonies_and_takes_edits_during_the_run() {
    let mut p = Planner::comparison(n(24.0), n(24.0)).unwrap();
    let names: Vec<String> = p.boards().iter().filter_map(|v| v.as_string()).collect();
    assert_eq!(names, ["aco", "jpiaco"]);
    // The classic board has every switch off; JPIACO runs the parameters as set.
    let aco = p.board_params(JsValue::from_str("aco")).unwrap();
    let jp = p.board_params(JsValue::UNDEFINED).unwrap();
    for sw in Planner::switches().iter() {
        let k = sw.as_string().unwrap();
        assert_eq!(get(&aco, &k).as_bool(), Some(false), "{k}");
        assert_eq!(get(&jp, &k), get(&p.params(), &k), "{k}");
    }
    p.set_params(obj(&[("turnHeuristic", JsValue::FALSE)]))
        .unwrap();
    assert_eq!(
        get(&p.board_params(n(1.0)).unwrap(), "turnHeuristic").as_bool(),
        Some(false)
    );
    for _ in 0..6 {
        let both = p.step_boards().unwrap();
        assert_eq!(both.length(), 2);
    }
    assert!(p.apply_edits().unwrap().is_null(), "nothing to apply");
    // A wall with a gap at the bottom, painted during the run.
    p.paint_line(n(12.0), n(0.0), n(12.0), n(20.0), JsValue::TRUE)
        .unwrap();
    let rec: Object = p.apply_edits().unwrap().unchecked_into();
    assert_eq!(get(&rec, "iteration").as_f64(), Some(6.0));
    let optimal = get(&rec, "optimal").as_f64().unwrap();
    let opt_now = get(&p.jps().unwrap(), "length").as_f64().unwrap();
    assert_eq!(optimal, opt_now);
    for _ in 0..30 {
        let both = p.step_boards().unwrap();
        for b in 0..2 {
            let s: Object = both.get(b).unchecked_into();
            assert!(get(&s, "iteration").as_f64().unwrap() > 6.0);
            let board = JsValue::from_str(&names[b as usize]);
            let tau = p.pheromone(board.clone()).unwrap().to_vec();
            let cells = copy_u8(|| p.cells());
            for y in 0..=20 {
                assert_eq!(
                    tau[y * 24 + 12],
                    0.0,
                    "{}: wall cell has pheromone",
                    names[b as usize]
                );
            }
            let ants =
                copy_u32(|| get(&p.ant_paths(board.clone()).unwrap(), "cells").unchecked_into());
            let best = copy_u32(|| p.best_path(board.clone()).unwrap());
            assert!(ants.iter().chain(&best).all(|&c| cells[c as usize] == 0));
        }
    }
    assert_eq!(p.iteration(), 36);
    let edits = p.edits();
    assert_eq!(edits.length(), 1);
    let rec: Object = edits.get(0).unchecked_into();
    let recovery: Array = get(&rec, "recovery").unchecked_into();
    assert_eq!(recovery.length(), 2);
    assert!(recovery.get(1).as_f64().is_some(), "JPIACO recovered");
    // A board that is not there is refused, naming the boards there are.
    let (kind, field) = kind_field(p.pheromone(JsValue::from_str("pso")));
    assert_eq!((kind.as_str(), field.as_str()), ("argument", "board"));
    assert!(message(p.best_path(n(2.0))).contains("board"));
    // A lone planner has one board.
    let lone = Planner::new(n(5.0), n(5.0)).unwrap();
    assert_eq!(lone.boards().length(), 1);
}

#[wasm_bindgen_test]
fn a_run_report_reopened_reproduces_the_run_and_a_bad_one_changes_nothing() {
    let mut p = Planner::comparison(n(24.0), n(24.0)).unwrap();
    p.set_params(obj(&[("iterations", n(30.0)), ("ants", n(12.0))]))
        .unwrap();
    for _ in 0..10 {
        p.step_boards().unwrap();
    }
    p.paint_line(n(12.0), n(0.0), n(12.0), n(20.0), JsValue::TRUE)
        .unwrap();
    for _ in 0..20 {
        p.step_boards().unwrap();
    }
    let text = p.run_report().unwrap();
    let mut q = Planner::new(n(5.0), n(5.0)).unwrap();
    let check = q.open_report(JsValue::from_str(&text)).unwrap();
    assert_eq!(get(&check, "reproduced").as_bool(), Some(true));
    assert_eq!(get(&check, "iterations").as_f64(), Some(30.0));
    assert_eq!(get(&check, "events").as_f64(), Some(1.0));
    assert_eq!(q.iteration(), 30);
    assert_eq!(q.boards().length(), 2);
    assert_eq!(copy_u8(|| q.cells()), copy_u8(|| p.cells()));
    for b in ["aco", "jpiaco"] {
        let board = || JsValue::from_str(b);
        assert_eq!(
            copy_u32(|| q.best_path(board()).unwrap()),
            copy_u32(|| p.best_path(board()).unwrap()),
            "{b}"
        );
    }
    let last: Object = q.last_stats().get(1).unchecked_into();
    assert_eq!(get(&last, "iteration").as_f64(), Some(30.0));
    // Bad reports: refused with kind "report", and the planner keeps its run.
    for bad in [
        text[..text.len() / 2].to_string(),
        text.replace("\"version\": 1", "\"version\": 7"),
        "{}".to_string(),
        text.replace("\"width\": 24", "\"width\": 1e300"),
    ] {
        let (kind, _) = kind_field(q.open_report(JsValue::from_str(&bad)));
        assert_eq!(kind, "report", "{}", &bad[..bad.len().min(80)]);
        assert_eq!(q.iteration(), 30);
    }
    assert!(message(q.open_report(n(3.0))).contains("text"));
    assert_eq!(
        kind_field(Planner::new(n(4.0), n(4.0)).unwrap().run_report()).0,
        "report"
    );
}

/// The explained moves through the JS API, as natively (tests/explain.rs) on classic20:
/// for every ant of an iteration, walked "next move" by "next move" with `explainMove`,
/// the pick is the ant's next cell, the chances sum to 1, every candidate is a legal move
/// and every legal move a candidate; a click on a path cell (`explainAt`) opens the move
/// that led on along the path.
#[wasm_bindgen_test]
fn explained_moves_are_the_moves_the_colony_made() {
    use jpiaco::grid::{DX, DY};
    use std::collections::HashSet;

    const SUM_TOLERANCE: f64 = 1e-6;
    const ANTS: f64 = 8.0;
    let grid = jpiaco::formats::map::parse_map(fixture::CLASSIC20).unwrap();
    let mut p = classic20();
    let (kind, field) = kind_field(p.explain_move(n(0.0), n(0.0), JsValue::UNDEFINED));
    assert_eq!((kind.as_str(), field.as_str()), ("argument", "ant"));
    let mut kinds = HashSet::new();
    for rule in ["strict", "cut"] {
        for on in [false, true] {
            for dead_end in ["backtrack", "die"] {
                for alpha in [1.0, 1.5] {
                    let fields = vec![
                        ("rule".to_string(), JsValue::from_str(rule)),
                        ("deadEnd".to_string(), JsValue::from_str(dead_end)),
                        ("alpha".to_string(), n(alpha)),
                        ("ants".to_string(), n(ANTS)),
                    ];
                    set_with_switches(&mut p, fields, on);
                    p.step_many(n(3.0)).unwrap();
                    let what = format!("{rule} switches {on} {dead_end} alpha {alpha}");
                    let formula = p.explain_formula(JsValue::UNDEFINED).unwrap();
                    assert_eq!(get(&formula, "alpha").as_f64(), Some(alpha), "{what}");
                    assert_eq!(get(&formula, "rule").as_string().unwrap(), rule);
                    let heuristic = get(&formula, "heuristic").as_string().unwrap();
                    assert_eq!(heuristic == "fieldTurns", on, "{what}: {heuristic}");
                    let r = if rule == "strict" {
                        jpiaco::Rule::Strict
                    } else {
                        jpiaco::Rule::Cut
                    };
                    let ant_cells = copy_u32(|| {
                        get(&p.ant_paths(JsValue::UNDEFINED).unwrap(), "cells").unchecked_into()
                    });
                    let offsets = copy_u32(|| {
                        get(&p.ant_paths(JsValue::UNDEFINED).unwrap(), "offsets").unchecked_into()
                    });
                    for a in 0..ANTS as usize {
                        let recorded = &ant_cells[offsets[a] as usize..offsets[a + 1] as usize];
                        let mut stack = vec![0u32];
                        let mut visited = HashSet::from([0u32]);
                        for k in 0.. {
                            let what = format!("{what}, ant {a}, move {k}");
                            let m = p
                                .explain_move(n(a as f64), n(k as f64), JsValue::UNDEFINED)
                                .unwrap();
                            let path: Uint32Array = get(&m, "path").unchecked_into();
                            assert_eq!(path.to_vec(), stack, "{what}");
                            let cell = get(&m, "cell").as_f64().unwrap() as u32;
                            assert_eq!(cell, *stack.last().unwrap(), "{what}");
                            let (x, y) = grid.coords(cell);
                            let legal: Vec<u32> = (0..8u8)
                                .filter(|&d| grid.can_step(x as i32, y as i32, d, r))
                                .map(|d| {
                                    let (nx, ny) =
                                        (x as i32 + DX[d as usize], y as i32 + DY[d as usize]);
                                    grid.index(nx as u32, ny as u32)
                                })
                                .filter(|j| !visited.contains(j))
                                .collect();
                            let kind = get(&m, "kind").as_string().unwrap();
                            assert!(Array::is_array(&get(&m, "notes")), "{what}: notes");
                            let candidates: Array = get(&m, "candidates").unchecked_into();
                            let next = get(&m, "next").as_f64().map(|c| c as u32);
                            match kind.as_str() {
                                "step" => {
                                    let mut sum = 0.0;
                                    let mut cells = Vec::new();
                                    let mut picked = Vec::new();
                                    for c in candidates.iter() {
                                        let c: Object = c.unchecked_into();
                                        let cx = get(&c, "x").as_f64().unwrap() as u32;
                                        let cy = get(&c, "y").as_f64().unwrap() as u32;
                                        cells.push(grid.index(cx, cy));
                                        sum += get(&c, "p").as_f64().unwrap();
                                        let w = get(&c, "weight").as_f64().unwrap();
                                        let ta = get(&c, "tauAlpha").as_f64().unwrap();
                                        let eb = get(&c, "etaBeta").as_f64().unwrap();
                                        assert_eq!(w, ta * eb, "{what}");
                                        assert_eq!(get(&c, "turn").is_null(), !on, "{what}");
                                        // The heading change is there once the ant has entered a cell by a step.
                                        assert_eq!(
                                            get(&c, "headingChange").is_null(),
                                            stack.len() == 1,
                                            "{what}"
                                        );
                                        if get(&c, "picked").as_bool().unwrap() {
                                            picked.push(grid.index(cx, cy));
                                        }
                                    }
                                    assert_eq!(cells, legal, "{what}: candidates are legal moves");
                                    assert!((sum - 1.0).abs() < SUM_TOLERANCE, "{what}: sum {sum}");
                                    assert_eq!(picked.len(), 1, "{what}");
                                    assert_eq!(next, Some(picked[0]), "{what}");
                                    let draw: Object = get(&m, "draw").unchecked_into();
                                    let pick = get(&draw, "pick").as_f64().unwrap() as u32;
                                    assert_eq!(cells[pick as usize], picked[0], "{what}");
                                    let rr = get(&draw, "r").as_f64().unwrap();
                                    assert!((0.0..1.0).contains(&rr), "{what}");
                                    stack.push(picked[0]);
                                    visited.insert(picked[0]);
                                }
                                "backtrack" => {
                                    assert!(legal.is_empty(), "{what}");
                                    assert_eq!(next, Some(stack[stack.len() - 2]), "{what}");
                                    stack.pop();
                                }
                                "deadEnd" => {
                                    assert!(legal.is_empty(), "{what}");
                                    assert!(get(&m, "deadEnd").is_string(), "{what}");
                                }
                                "outOfMoves" | "arrived" => {}
                                other => panic!("{what}: kind {other}"),
                            }
                            kinds.insert(kind.clone());
                            if get(&m, "last").as_bool().unwrap() {
                                assert_eq!(kind == "arrived", cell == 399, "{what}");
                                let (kf, field) = kind_field(p.explain_move(
                                    n(a as f64),
                                    n(k as f64 + 1.0),
                                    JsValue::UNDEFINED,
                                ));
                                assert_eq!((kf.as_str(), field.as_str()), ("argument", "move"));
                                break;
                            }
                        }
                        assert_eq!(stack, recorded, "{what}, ant {a}: the recorded path");
                        // A click on each cell of the drawn path.
                        for (i, &c) in recorded.iter().enumerate() {
                            let (x, y) = grid.coords(c);
                            let m: Object = p
                                .explain_at(
                                    n(a as f64),
                                    n(x as f64),
                                    n(y as f64),
                                    JsValue::UNDEFINED,
                                )
                                .unwrap()
                                .unchecked_into();
                            let next = get(&m, "next").as_f64().map(|c| c as u32);
                            assert_eq!(
                                next,
                                recorded.get(i + 1).copied(),
                                "{what}, ant {a}, cell {c}"
                            );
                        }
                    }
                    // No ant stands on a wall.
                    let wall = (0..grid.len() as u32)
                        .find(|&c| !grid.free_index(c))
                        .unwrap();
                    let (wx, wy) = grid.coords(wall);
                    let at_wall = p
                        .explain_at(n(0.0), n(wx as f64), n(wy as f64), JsValue::UNDEFINED)
                        .unwrap();
                    assert!(at_wall.is_null(), "{what}");
                    let (kf, field) =
                        kind_field(p.explain_move(n(ANTS), n(0.0), JsValue::UNDEFINED));
                    assert_eq!((kf.as_str(), field.as_str()), ("argument", "ant"));
                }
            }
        }
    }
    for k in ["step", "backtrack", "deadEnd", "arrived"] {
        assert!(kinds.contains(k), "no {k} move checked");
    }
}

/// In a comparison, each board's ants are explained by board name, each with its own rule.
#[wasm_bindgen_test]
fn a_comparison_explains_each_board() {
    let mut p = Planner::comparison(n(24.0), n(24.0)).unwrap();
    p.step_many(n(2.0)).unwrap();
    for (board, heuristic) in [("aco", "distance"), ("jpiaco", "detourTurns")] {
        let b = || JsValue::from_str(board);
        let f = p.explain_formula(b()).unwrap();
        assert_eq!(get(&f, "heuristic").as_string().unwrap(), heuristic);
        let ants = p.ant_paths(b()).unwrap();
        let cells = copy_u32(|| get(&ants, "cells").unchecked_into());
        let m = p.explain_move(n(0.0), n(0.0), b()).unwrap();
        assert_eq!(get(&m, "next").as_f64(), Some(cells[1] as f64), "{board}");
    }
    let (kind, field) = kind_field(p.explain_move(n(0.0), n(0.0), JsValue::from_str("x")));
    assert_eq!(kind, "argument", "{field}");
}

#[wasm_bindgen_test]
fn find_path_takes_every_exact_search_by_name_and_they_agree() {
    let mut p =
        Planner::from_map_text(JsValue::from_str("000000\n011110\n000010\n010000\n")).unwrap();
    let ends = [n(0.0), n(0.0), n(5.0), n(3.0)];
    let length = |p: &mut Planner, algo: JsValue| {
        let r = p
            .find_path(
                ends[0].clone(),
                ends[1].clone(),
                ends[2].clone(),
                ends[3].clone(),
                algo,
            )
            .unwrap();
        assert_eq!(get(&r, "found"), JsValue::TRUE);
        get(&r, "length").as_f64().unwrap()
    };
    let default = length(&mut p, JsValue::UNDEFINED);
    for algo in jpiaco::search::Exact::ALL {
        let l = length(&mut p, JsValue::from_str(algo.name()));
        assert!(
            (l - default).abs() < 1e-9,
            "{} {l} vs {default}",
            algo.name()
        );
    }
    let err = message(p.find_path(
        n(0.0),
        n(0.0),
        n(5.0),
        n(3.0),
        JsValue::from_str("dijkstra"),
    ));
    assert!(
        err.contains("jps2plus") && err.contains("dijkstra"),
        "{err}"
    );
}

#[wasm_bindgen_test]
fn switch_presets_lessons_and_scripted_events_come_from_rust() {
    // The presets by name, each a whole parameter set on the current shared settings.
    let names: Vec<String> = Planner::switch_presets()
        .iter()
        .map(|o| get(o.unchecked_ref(), "name").as_string().unwrap())
        .collect();
    assert_eq!(names, ["classic", "paper", "jpiaco", "oracle"]);
    let mut p = Planner::new(n(20.0), n(20.0)).unwrap();
    p.set_params(obj(&[("ants", n(7.0))])).unwrap();
    let classic = p.preset_params(JsValue::from_str("classic")).unwrap();
    assert_eq!(get(&classic, "jpsSeed"), JsValue::FALSE);
    assert_eq!(get(&classic, "ants"), n(7.0), "shared settings stay");
    let oracle = p.preset_params(JsValue::from_str("oracle")).unwrap();
    assert_eq!(get(&oracle, "fieldHeuristic"), JsValue::TRUE);
    p.set_params(oracle.into()).unwrap();
    assert_eq!(
        kind_field(p.preset_params(JsValue::from_str("fast"))),
        ("argument".to_string(), "name".to_string())
    );

    // The repository's lesson reads; a bad field is refused naming the step and field.
    let lesson =
        Planner::parse_lesson(JsValue::from_str(include_str!("../www/lessons/paper.json")))
            .unwrap();
    let steps: Array = get(&lesson, "steps").unchecked_into();
    assert!(steps.length() >= 6);
    let first: Object = steps.get(0).unchecked_into();
    let params: Object = get(&first, "params").unchecked_into();
    assert_eq!(
        get(&params, "jpsSeed"),
        JsValue::FALSE,
        "step 1 is the classic colony"
    );
    let bad = include_str!("../www/lessons/paper.json").replacen(
        "\"preset\": \"classic\"",
        "\"preset\": \"classic\", \"params\": {\"rho\": 2}",
        1,
    );
    let e = Planner::parse_lesson(JsValue::from_str(&bad));
    let m = message(Planner::parse_lesson(JsValue::from_str(&bad)));
    assert!(m.starts_with("step 1 (") && m.contains("params.rho"), "{m}");
    assert_eq!(
        kind_field(e),
        ("argument".to_string(), "lesson".to_string())
    );

    // A script's events for one iteration are taken as `jpiaco run` takes them.
    let mut q = Planner::new(n(20.0), n(20.0)).unwrap();
    q.step().unwrap();
    let script = JsValue::from_str("2 block 5,0 5,3\n3 free 5,0 5,0\n");
    assert_eq!(q.take_events(script.clone(), n(2.0)).unwrap(), 1);
    let cells = q.cells().to_vec();
    assert!(
        (0..4).all(|y| cells[y * 20 + 5] == 1),
        "the rectangle is walled"
    );
    q.step().unwrap();
    assert_eq!(q.edits().length(), 1, "the run took the change as an edit");
    assert!(message(q.take_events(JsValue::from_str("2 fly"), n(2.0))).contains("line 1"));
}

#[wasm_bindgen_test]
fn a_lesson_step_is_decided_on_the_run_as_lesson_check_decides_it() {
    use jpiaco::experiment::lesson::{evaluate, run_step};
    use jpiaco::formats::lesson::parse_lesson;
    let text = include_str!("../www/lessons/paper.json");
    let lesson = parse_lesson(text).unwrap();
    let mut p = Planner::comparison(n(5.0), n(5.0)).unwrap();
    // The page's presets, made in Rust: classic20 is built in (the size is not read for it).
    assert_eq!(
        p.load_preset(
            JsValue::from_str("classic20"),
            JsValue::UNDEFINED,
            JsValue::UNDEFINED,
            JsValue::UNDEFINED,
            JsValue::UNDEFINED
        )
        .unwrap(),
        0
    );
    assert_eq!(p.width(), 20);
    let titles = |p: &Planner| -> Vec<String> {
        p.board_titles()
            .iter()
            .map(|t| t.as_string().unwrap())
            .collect()
    };
    assert_eq!(titles(&p), ["Classic ACO", "JPIACO"]);
    assert!(message(p.load_preset(
        JsValue::from_str("forest"),
        n(40.0),
        n(40.0),
        n(0.25),
        n(1.0)
    ))
    .contains("the presets are classic20, arena"));
    let parsed = Planner::parse_lesson(JsValue::from_str(text)).unwrap();
    let steps: Array = get(&parsed, "steps").unchecked_into();
    // Step 2 compares with step 1, run here with the same seed.
    for k in [0usize, 1] {
        let step: Object = steps.get(k as u32).unchecked_into();
        let claims: Array = get(&step, "claims").unchecked_into();
        assert_eq!(claims.length() as usize, lesson.steps[k].claims.len());
        let first: Object = claims.get(0).unchecked_into();
        assert_eq!(
            get(&first, "text").as_string().unwrap(),
            lesson.steps[k].claims[0].text
        );
        p.set_params(get(&step, "params")).unwrap();
        p.set_params(obj(&[("seed", n(4.0))])).unwrap();
        if k == 0 {
            assert_eq!(
                titles(&p),
                ["Classic ACO", "Classic ACO"],
                "step 1: both classic"
            );
            assert!(message(p.lesson_verdicts(JsValue::from_str(text), n(0.0))).contains("no run"));
        }
        p.reset().unwrap();
        p.step_many(n(100.0)).unwrap();
        let got = p
            .lesson_verdicts(JsValue::from_str(text), n(k as f64))
            .unwrap();
        let run = run_step(&lesson.steps[k], 4).unwrap();
        let before = (k > 0).then(|| run_step(&lesson.steps[k - 1], 4).unwrap());
        for (c, v) in lesson.steps[k].claims.iter().zip(got.iter()) {
            let v: Object = v.unchecked_into();
            let want = evaluate(&c.claim, &run, before.as_ref());
            assert_eq!(get(&v, "holds").as_bool(), Some(want.holds), "{}", c.text);
            assert_eq!(get(&v, "measured").as_string().unwrap(), want.measured);
        }
    }
    assert!(message(p.lesson_verdicts(JsValue::from_str(text), n(99.0))).contains("step"));
}

/// The page's workers: a planner per board (`keepBoard`) on the comparison's link, with the
/// same change at the same iteration, gives the comparison's run: `mergeReports` puts the
/// two reports together into the comparison's.
#[wasm_bindgen_test]
fn boards_kept_apart_and_merged_are_the_comparison() {
    let run = |board: Option<&str>| -> String {
        let mut p = Planner::comparison(n(24.0), n(24.0)).unwrap();
        p.set_params(obj(&[("iterations", n(20.0)), ("ants", n(12.0))]))
            .unwrap();
        if let Some(b) = board {
            let link = p.to_link();
            p.keep_board(JsValue::from_str(b)).unwrap();
            p.load_link(JsValue::from_str(&link)).unwrap();
            assert_eq!(p.boards().length(), 1);
        }
        for _ in 0..8 {
            p.step_boards().unwrap();
        }
        p.paint_line(n(12.0), n(0.0), n(12.0), n(20.0), JsValue::TRUE)
            .unwrap();
        p.apply_edits().unwrap();
        for _ in 0..12 {
            p.step_boards().unwrap();
        }
        p.run_report().unwrap()
    };
    let whole = run(None);
    let parts = Array::of2(
        &JsValue::from_str(&run(Some("aco"))),
        &JsValue::from_str(&run(Some("jpiaco"))),
    );
    assert_eq!(Planner::merge_reports(parts.into()).unwrap(), whole);
    // Taken apart again (a report opened on the page goes on in the workers), each part
    // opens on a planner of its board alone and is reproduced there.
    for b in ["aco", "jpiaco"] {
        let part = Planner::report_part(JsValue::from_str(&whole), JsValue::from_str(b)).unwrap();
        assert_eq!(part, run(Some(b)));
        let mut p = Planner::comparison(n(1.0), n(1.0)).unwrap();
        p.keep_board(JsValue::from_str(b)).unwrap();
        let check = p.open_report(JsValue::from_str(&part)).unwrap();
        assert_eq!(get(&check, "reproduced"), JsValue::TRUE);
        assert_eq!(p.iteration(), 20);
    }
    assert!(message(Planner::report_part(
        JsValue::from_str(&whole),
        JsValue::from_str("colony")
    ))
    .contains("no board \"colony\""));
    let twice = Array::of2(
        &JsValue::from_str(&run(Some("aco"))),
        &JsValue::from_str(&run(Some("aco"))),
    );
    assert!(message(Planner::merge_reports(twice.into())).contains("runs board \"aco\" again"));
    assert!(
        message(Planner::merge_reports(JsValue::from_str("x"))).contains("parts must be an array")
    );
    let mut p = Planner::comparison(n(5.0), n(5.0)).unwrap();
    assert!(
        message(p.keep_board(JsValue::from_str("colony"))).contains("its boards are aco, jpiaco")
    );
}

/// A ROS map opens from its YAML and image bytes, keeps its placement (dropped by any other
/// load), gives poses in metres and saves back; bad input throws naming it, the map kept.
#[wasm_bindgen_test]
fn a_ros_map_opens_places_its_cells_in_metres_and_saves_back() {
    use js_sys::{Float64Array, Uint8Array};
    let yaml = "image: m.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    // 3x2: a wall, then free; the bottom row free but one unknown cell (205).
    let pgm = Uint8Array::from(&b"P2\n3 2\n255\n0 254 254\n254 205 254\n"[..]);
    let mut p = Planner::new(n(5.0), n(5.0)).unwrap();
    assert_eq!(p.placement(), JsValue::NULL);
    assert_eq!(
        Planner::ros_image_name(JsValue::from_str(yaml)).unwrap(),
        "m.pgm"
    );
    let unknown = p
        .load_ros_map(
            JsValue::from_str(yaml),
            pgm.clone().into(),
            JsValue::from_str("blocked"),
        )
        .unwrap();
    assert_eq!(unknown, 1);
    assert_eq!(p.width(), 3);
    let placed: Object = p.placement().unchecked_into();
    assert_eq!(get(&placed, "resolution"), n(0.5));
    // The bottom-left cell (0,1) east to (1,1) is blocked (unknown): take (0,1) -> (1,0).
    let path = Uint32Array::from(&[3u32, 1][..]);
    let poses: Float64Array = p.world_poses(path.into()).unwrap().unchecked_into();
    let q = std::f64::consts::FRAC_PI_4;
    assert_eq!(poses.to_vec(), vec![-0.75, 2.25, q, -0.25, 2.75, q]);
    let saved: Object = p
        .to_ros_map(JsValue::from_str("out.pgm"))
        .unwrap()
        .unchecked_into();
    assert!(get(&saved, "yaml")
        .as_string()
        .unwrap()
        .contains("image: out.pgm\n"));
    assert!(get(&saved, "pgm").is_instance_of::<Uint8Array>());

    // Bad input: named, and the map stays.
    let cut = Uint8Array::from(&b"P2\n3 2\n255\n0 254\n"[..]);
    assert!(message(p.load_ros_map(
        JsValue::from_str(yaml),
        cut.into(),
        JsValue::from_str("blocked")
    ))
    .contains("m.pgm: "));
    assert_eq!(
        kind_field(p.load_ros_map(
            JsValue::from_str(yaml),
            n(1.0),
            JsValue::from_str("blocked")
        ))
        .1,
        "image"
    );
    assert_eq!(
        kind_field(p.load_ros_map(
            JsValue::from_str(yaml),
            pgm.into(),
            JsValue::from_str("maybe")
        ))
        .1,
        "unknown"
    );
    assert!(
        message(Planner::ros_image_name(JsValue::from_str("image: m.pgm\n")))
            .contains("resolution")
    );
    assert_eq!(p.width(), 3, "the map stays");
    assert_eq!(
        kind_field(p.world_poses(Uint32Array::from(&[99u32][..]).into())).1,
        "path"
    );

    // A share link carries the placement: the map keeps its metres when reopened.
    let link = p.to_link();
    assert!(link.contains(";o=0.5,-1,2,0;"), "{link}");
    p.load_map_text(JsValue::from_str("000\n000\n")).unwrap();
    assert_eq!(
        p.placement(),
        JsValue::NULL,
        "another map drops the placement"
    );
    p.load_link(JsValue::from_str(&link)).unwrap();
    let placed: Object = p.placement().unchecked_into();
    assert_eq!(get(&placed, "resolution"), n(0.5));

    // Another map drops the placement.
    p.load_map_text(JsValue::from_str("000\n000\n")).unwrap();
    assert_eq!(p.placement(), JsValue::NULL);
    assert_eq!(
        p.world_poses(Uint32Array::from(&[0u32][..]).into())
            .unwrap(),
        JsValue::NULL
    );
}

/// The any-angle smoothing keeps the robot's clearance: with a radius, its lines of sight
/// cross open cells only, so it goes round the closed ring of a lone wall, where a point
/// robot's shortcut grazes the wall.
#[wasm_bindgen_test]
fn smoothing_keeps_the_robots_clearance() {
    // 9x7, one wall at the centre (4,3): a robot of radius 1.5 cannot stand on the 3x3 block
    // around it, so from (0,3) to (8,3) it passes row 1 or 5.
    let mut p = Planner::from_map_text(JsValue::from_str(
        "000000000\n000000000\n000000000\n000010000\n000000000\n000000000\n000000000\n",
    ))
    .unwrap();
    p.set_start(n(0.0), n(3.0)).unwrap();
    p.set_goal(n(8.0), n(3.0)).unwrap();
    let smoothed = |p: &mut Planner| -> (f64, Vec<u32>) {
        let jps: Object = p.jps().unwrap();
        let s: Object = p.smooth_path(get(&jps, "path")).unwrap().unchecked_into();
        let w: Uint32Array = get(&s, "waypoints").unchecked_into();
        (get(&s, "length").as_f64().unwrap(), w.to_vec())
    };
    let (point, _) = smoothed(&mut p);
    p.set_params(obj(&[("robotRadius", n(1.5))])).unwrap();
    let (robot, waypoints) = smoothed(&mut p);
    let closed = p.closed_cells().to_vec();
    // Every point of every segment (sampled off the cell edges) lies in an open cell; on the
    // map as painted, the shortcut (0,3)-(6,1) would cross the closed (3,2).
    for pair in waypoints.windows(2) {
        let ((ax, ay), (bx, by)) = ((pair[0] % 9, pair[0] / 9), (pair[1] % 9, pair[1] / 9));
        for k in 0..997 {
            let t = (k as f64 + 0.5) / 997.0;
            let x = (ax as f64 + t * (bx as f64 - ax as f64) + 0.5).floor() as usize;
            let y = (ay as f64 + t * (by as f64 - ay as f64) + 0.5).floor() as usize;
            assert_eq!(closed[y * 9 + x], 0, "({x},{y}) on {pair:?} is closed");
        }
    }
    // Round the ring: it crosses column 4 above row 2 (y <= 1.5 against the start's 3), so
    // at least 2 * sqrt(4^2 + 1.5^2) = 8.54; the point's shortcut grazes the wall itself.
    assert!(
        robot >= 2.0 * (16.0f64 + 2.25).sqrt() - 1e-9,
        "robot {robot}"
    );
    assert!(point < robot - 0.25, "point {point}, robot {robot}");
}
