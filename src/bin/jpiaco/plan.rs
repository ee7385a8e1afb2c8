//! The map commands: `scen`, `path`, `gen`, `queries` and `convert`.
//!
//! `scen` runs a .scen's rows with the exact searches, `path` plans one path with any
//! planner, `gen` writes a generated map and `queries` a .scen of random pairs.

use jpiaco::experiment::random_scenarios;
use jpiaco::experiment::ScenarioRun;
use jpiaco::formats::map::{parse_scen, write_map, write_scen, MapFormat};
use jpiaco::grid::clearance::Clearance;
use jpiaco::grid::generate;
use jpiaco::search::jps_plus::JumpTable;
use jpiaco::search::turn_limited::turn_limited;
use jpiaco::{Colony, Params, SearchResult, Searcher};

use crate::args::{ConvertArgs, GenArgs, GenKind, PathAlgo, PathArgs, QueriesArgs, ScenArgs};
use crate::report::{self, json_line, Work};
use crate::{load_map, load_placed_map, read_text, Fail};

pub(crate) fn cmd_scen(a: ScenArgs) -> Result<String, Fail> {
    let grid = load_map(&a.map)?;
    let rows =
        parse_scen(&read_text(&a.scen)?).map_err(|e| Fail::BadInput(format!("{}: {e}", a.scen)))?;
    let mut sums = Vec::new();
    // The landmarks and the jump table are built once, for every search and pass.
    let mut run = ScenarioRun::new(&grid, &rows, a.rule.rule, a.landmarks as usize)
        .map_err(Fail::BadInput)?;
    for search in a.algo.searches() {
        // The median pass (by time) of `repeat` passes over all rows.
        let mut passes: Vec<_> = (0..a.repeat).map(|_| run.run(search)).collect();
        passes.sort_by(|x, y| x.us_per_query.total_cmp(&y.us_per_query));
        sums.push(passes.swap_remove(passes.len() / 2));
    }
    Ok(if a.json {
        json_line(&report::ScenJson {
            map: &a.map,
            rule: a.rule.rule.name(),
            landmarks: sums.first().map_or(0, |s| s.landmarks),
            rows: rows.len(),
            algorithms: sums.iter().map(Into::into).collect(),
        })
    } else {
        report::scen_text(&a.map, &grid, rows.len(), a.rule.rule, &sums)
    })
}

pub(crate) fn cmd_path(a: PathArgs) -> Result<String, Fail> {
    let map = load_placed_map(&a.map)?;
    let rule = a.rule.rule;
    let base = if a.algo == PathAlgo::Aco {
        Params::classic()
    } else {
        Params::default()
    };
    let mut params = a.colony.params(base, rule).map_err(Fail::BadInput)?;
    let radius_m = map.robot_in_cells(&mut params, &a.colony)?;
    let limit = params.max_turn;
    let (start, goal) = a.ends.cells(&map.grid)?;
    // Every planner runs on the cells the robot's centre may take (the colonies close
    // them themselves, from the same parameter).
    let clearance = Clearance::with_margin(&map.grid, params.robot_radius, params.inflation())?;
    clearance.check_endpoint(&map.grid, "start", start)?;
    clearance.check_endpoint(&map.grid, "goal", goal)?;
    let grid = clearance.open_grid(&map.grid);
    let robot = (params.robot() || !limit.is_none()).then(|| report::RobotJson {
        radius_cells: clearance.radius(),
        radius_m,
        closed_cells: clearance.count(),
        max_turn_deg: limit.degrees(),
        inflation: (params.inflation_radius > 0.0).then_some(report::InflationJson {
            radius_cells: params.inflation_radius,
            cost_scaling_per_cell: params.cost_scaling,
        }),
    });
    let (found, path, metrics, work) = match a.algo.exact() {
        Some(exact) => {
            let r: SearchResult = if limit.is_none() {
                let table =
                    (exact.under(&grid, rule).needs_table()).then(|| JumpTable::build(&grid, rule));
                exact.run(
                    &mut Searcher::new(),
                    &grid,
                    table.as_ref(),
                    start,
                    goal,
                    rule,
                )
            } else {
                turn_limited(&grid, start, goal, rule, limit)
            };
            let work = Work::Search {
                expanded: r.expanded,
                generated: r.generated.len(),
                jump_points: report::xy(&grid, &r.jump_points),
            };
            (r.found, r.path, r.metrics, work)
        }
        None => {
            let iterations = params.iterations;
            let mut colony = Colony::new(map.grid.clone(), start, goal, params)?;
            colony.step_many(iterations);
            let work = Work::Colony {
                iterations,
                stabilized_at: colony.stabilized_at(),
                optimal: colony.jps().length,
            };
            let best = colony.best_metrics();
            (
                best.is_some(),
                colony.best_path().to_vec(),
                best.unwrap_or_default(),
                work,
            )
        }
    };
    // The search that ran: a jump point search under `4` or `one` runs as A*, a turn
    // limit runs the search over (cell, heading).
    let algo = match a.algo.exact() {
        Some(_) if !limit.is_none() => "turn-limited",
        Some(e) => e.under(&grid, rule).name(),
        None => a.algo.name(),
    };
    if !found {
        let why = match a.algo.exact() {
            Some(_) => format!(
                "{} under rule {rule}{}",
                jpiaco::Error::Unreachable { start, goal },
                report::robot_text(robot.as_ref()),
            ),
            None => {
                "no ant reached the goal; try more iterations or --dead-end backtrack".to_string()
            }
        };
        if a.json {
            print!(
                "{}",
                json_line(&report::PathJson {
                    found: false,
                    algo,
                    rule: rule.name(),
                    robot,
                    result: None,
                })
            );
        }
        return Err(Fail::NoPath(why));
    }
    let smoothed = a.smooth.then(|| {
        // On the open cells: a shortcut keeps the robot's clearance as the cells do.
        let waypoints = jpiaco::search::smooth::smooth(&grid, &path, rule);
        report::SmoothedJson {
            length: jpiaco::search::smooth::waypoint_length(&grid, &waypoints),
            waypoints: report::xy(&grid, &waypoints),
        }
    });
    let world = map.ros.as_ref().map(|m| m.placement().poses(&grid, &path));
    Ok(if a.json {
        let mut result = report::FoundPath::new(&grid, &path, &metrics, work);
        result.smoothed = smoothed;
        result.world = world;
        json_line(&report::PathJson {
            found: true,
            algo,
            rule: rule.name(),
            robot,
            result: Some(result),
        })
    } else {
        let mut out = report::path_text(algo, rule, &grid, &path, &metrics);
        if robot.is_some() {
            let said = report::robot_text(robot.as_ref());
            out += &format!("robot: {}\n", said.trim_start_matches(", "));
        }
        if let Some(s) = smoothed {
            let pts: Vec<String> = s
                .waypoints
                .iter()
                .map(|[x, y]| format!("({x},{y})"))
                .collect();
            out += &format!(
                "smoothed length {:.4}, waypoints (cell centres): {}\n",
                s.length,
                pts.join(" ")
            );
        }
        if let Some(poses) = world {
            let pts: Vec<String> = poses
                .iter()
                .map(|[x, y, yaw]| format!("({x:.3},{y:.3},{yaw:.3})"))
                .collect();
            out += &format!("world (x m, y m, yaw rad): {}\n", pts.join(" "));
        }
        out
    })
}

pub(crate) fn cmd_gen(a: GenArgs) -> Result<String, Fail> {
    let (w, h) = a.size;
    let mut grid = match a.kind {
        GenKind::Random => generate::random_obstacles(w, h, a.density, a.seed),
        GenKind::Blocks => generate::blocks(w, h, a.density, a.seed),
        GenKind::Rooms => generate::rooms(w, h, a.room, generate::ROOM_EXTRA_DOORS, a.seed),
        GenKind::Maze => generate::maze(w, h, a.seed),
        GenKind::Mud => generate::mud(w, h, a.seed),
        GenKind::River => generate::river(w, h, a.seed),
    }
    .map_err(|e| Fail::BadInput(e.to_string()))?;
    if !grid.uniform() && a.format == MapFormat::MovingAi {
        return Err(Fail::BadInput(
            "this map has terrain costs, which the MovingAI .map form cannot carry; use --format matrix".into(),
        ));
    }
    if a.connect {
        let (s, g, carved) = generate::connect_corners(&mut grid);
        eprintln!(
            "jpiaco: unblocked {carved} walls to join ({},{}) and ({},{})",
            s.0, s.1, g.0, g.1
        );
    }
    Ok(write_map(&grid, a.format))
}

pub(crate) fn cmd_queries(a: QueriesArgs) -> Result<String, Fail> {
    let grid = load_map(&a.map)?;
    let rows = random_scenarios(&grid, &a.map, a.n, a.seed, a.rule.rule)
        .map_err(|e| Fail::NoPath(format!("{}: {e}", a.map)))?;
    Ok(write_scen(&rows))
}

pub(crate) fn cmd_convert(a: ConvertArgs) -> Result<String, Fail> {
    use jpiaco::formats::ros::{write_pgm, write_ros_yaml, DEFAULT_RESOLUTION_M};
    let map = load_placed_map(&a.map)?;
    let grid = &map.grid;
    let ros_out = a.out.ends_with(".yaml") || a.out.ends_with(".yml");
    let format = if a.out.ends_with(".map") {
        MapFormat::MovingAi
    } else {
        MapFormat::Matrix
    };
    if !grid.uniform() && (ros_out || format == MapFormat::MovingAi) {
        return Err(Fail::BadInput(format!(
            "{}: this map has terrain costs, which a ROS map or a MovingAI .map cannot carry; write matrix text",
            a.map
        )));
    }
    let write = |path: &str, bytes: &[u8]| {
        std::fs::write(path, bytes).map_err(|e| Fail::BadInput(format!("cannot write {path}: {e}")))
    };
    if !ros_out {
        write(&a.out, write_map(grid, format).as_bytes())?;
        return Ok(format!(
            "wrote {} ({}x{} cells)\n",
            a.out,
            grid.width(),
            grid.height()
        ));
    }
    let resolution = a
        .resolution
        .or(map.ros.as_ref().map(|m| m.resolution))
        .unwrap_or(DEFAULT_RESOLUTION_M);
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(Fail::BadInput(format!(
            "--resolution {resolution}: metres per cell must be above 0"
        )));
    }
    let origin = a
        .origin
        .or(map.ros.as_ref().map(|m| m.origin))
        .unwrap_or([0.0; 3]);
    let out = std::path::Path::new(&a.out);
    let image = out.with_extension("pgm");
    let image_name = image
        .file_name()
        .expect("a file name")
        .to_string_lossy()
        .to_string();
    write(&image.display().to_string(), &write_pgm(grid))?;
    write(
        &a.out,
        write_ros_yaml(&image_name, resolution, origin).as_bytes(),
    )?;
    Ok(format!(
        "wrote {} and {} ({}x{} cells, {resolution} m a cell)\n",
        a.out,
        image.display(),
        grid.width(),
        grid.height()
    ))
}
