//! `jpiaco`: the planner from the command line.
//!
//! Exit codes: 0 success, 1 the answer is no (no path exists or no ant found one, a run
//! report that does not reproduce, a suite target or lesson claim missed), 2 bad input
//! (clap's code for a usage error, so a bad flag and a bad map read the same to a script).

mod args;
mod colony_opts;
mod experiments;
mod lesson;
mod plan;
mod report;
mod run;
mod shard;

use std::process::ExitCode;

use std::sync::OnceLock;

use clap::Parser;
use jpiaco::formats::map::parse_map;
use jpiaco::formats::ros::{RosMapMeta, Unknown};
use jpiaco::grid::Grid;

use args::{Cli, Cmd};

/// Exit code 1: the answer is no (no path, no reproduction, a target or claim missed).
const EXIT_NO: u8 = 1;
/// Exit code 2: bad input (also clap's, for a usage error).
const EXIT_BAD_INPUT: u8 = 2;

/// A failure after parsing, and its exit code.
enum Fail {
    /// No path exists, or no ant found one ([`EXIT_NO`]).
    NoPath(String),
    /// [`EXIT_BAD_INPUT`].
    BadInput(String),
    /// `replay`: the run came out otherwise than its report; `lesson check`: a claim held
    /// on too few seeds; `suite --check`: a row missed its targets ([`EXIT_NO`]).
    Differs(String),
}

impl From<jpiaco::Error> for Fail {
    fn from(e: jpiaco::Error) -> Fail {
        match e {
            jpiaco::Error::Unreachable { .. } => Fail::NoPath(e.to_string()),
            _ => Fail::BadInput(e.to_string()),
        }
    }
}

/// `--unknown`, a setting of the whole command line, read wherever a ROS map is loaded.
static UNKNOWN: OnceLock<Unknown> = OnceLock::new();

fn main() -> ExitCode {
    let cli = Cli::parse();
    UNKNOWN.set(cli.unknown).expect("set once, here");
    let result = match cli.command {
        Cmd::Scen(a) => plan::cmd_scen(a),
        Cmd::Gen(a) => plan::cmd_gen(a),
        Cmd::Queries(a) => plan::cmd_queries(a),
        Cmd::Convert(a) => plan::cmd_convert(a),
        Cmd::Path(a) => plan::cmd_path(a),
        Cmd::Compare(a) => experiments::cmd_compare(a),
        Cmd::Suite(a) => experiments::cmd_suite(a),
        Cmd::Dynamic(a) => experiments::cmd_dynamic(a),
        Cmd::Run(a) => run::cmd_run(a),
        Cmd::Replay(a) => run::cmd_replay(a),
        Cmd::Lesson(c) => lesson::cmd_lesson(c),
        Cmd::Params => Ok(jpiaco::colony::params::markdown_table()),
    };
    match result {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(Fail::NoPath(msg) | Fail::Differs(msg)) => {
            eprintln!("jpiaco: {msg}");
            ExitCode::from(EXIT_NO)
        }
        Err(Fail::BadInput(msg)) => {
            eprintln!("jpiaco: {msg}");
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}

fn read_text(path: &str) -> Result<String, Fail> {
    std::fs::read_to_string(path).map_err(|e| Fail::BadInput(format!("cannot read {path}: {e}")))
}

/// A map file: MovingAI or matrix text, or a ROS `map_server` YAML (`.yaml`, `.yml`) and the
/// image it names, relative to the YAML's folder (unknown cells as `--unknown` says).
fn load_map(path: &str) -> Result<Grid, Fail> {
    Ok(load_placed_map(path)?.grid)
}

/// A map read, and for a ROS map the YAML that places it in the world (in metres).
struct PlacedMap {
    grid: Grid,
    ros: Option<RosMapMeta>,
}

impl PlacedMap {
    /// Reads the robot's lengths as the command line gives them: on a ROS map
    /// `--robot-radius` and `--inflation-radius` in metres (divided by its resolution,
    /// rounded to 1e-9 cell so that 0.3 m at 0.05 m is 6 cells) and `--cost-scaling` per
    /// metre (times the resolution; nav2's default, 10 per metre, when not given); cells on
    /// any other. Returns the radius in metres on a ROS map; a value out of range after the
    /// conversion is refused, naming both.
    fn robot_in_cells(
        &self,
        p: &mut jpiaco::Params,
        given: &colony_opts::ColonyArgs,
    ) -> Result<Option<f64>, Fail> {
        use jpiaco::grid::clearance::{check_radius, check_scaling};
        let Some(m) = &self.ros else {
            return Ok(None);
        };
        let r = m.resolution;
        let cells = |metres: f64| (metres / r * 1e9).round() / 1e9;
        let refused = |flag: &str, metres: f64, cells: f64, e: jpiaco::Error| {
            Fail::BadInput(format!(
                "--{flag} {metres} m is {cells} cells at {r} m a cell: {e}"
            ))
        };
        let metres = p.robot_radius;
        p.robot_radius = cells(metres);
        check_radius(p.robot_radius)
            .map_err(|e| refused("robot-radius", metres, p.robot_radius, e))?;
        let margin = p.inflation_radius;
        p.inflation_radius = cells(margin);
        check_radius(p.inflation_radius)
            .map_err(|e| refused("inflation-radius", margin, p.inflation_radius, e))?;
        let per_metre = if given.given().any(|f| f == "costScaling") {
            p.cost_scaling
        } else {
            NAV2_COST_SCALING_PER_M
        };
        p.cost_scaling = per_metre * r;
        check_scaling(p.cost_scaling).map_err(|e| {
            Fail::BadInput(format!(
                "--cost-scaling {per_metre} per metre is {} per cell at {r} m a cell: {e}",
                p.cost_scaling
            ))
        })?;
        Ok(Some(metres))
    }
}

/// nav2's default `cost_scaling_factor`, per metre: `--cost-scaling` on a ROS map when not given.
const NAV2_COST_SCALING_PER_M: f64 = 10.0;

/// [`load_map`], keeping a ROS map's YAML.
fn load_placed_map(path: &str) -> Result<PlacedMap, Fail> {
    if path.ends_with(".yaml") || path.ends_with(".yml") {
        return load_ros_map(path);
    }
    let grid = parse_map(&read_text(path)?).map_err(|e| Fail::BadInput(format!("{path}: {e}")))?;
    Ok(PlacedMap { grid, ros: None })
}

/// The largest ROS map image read, in bytes: a 4096x4096 image of 16-bit pixels and its header.
const MAX_IMAGE_BYTES: u64 = 4096 * 4096 * 2 + 4096;

fn load_ros_map(path: &str) -> Result<PlacedMap, Fail> {
    use jpiaco::formats::ros::{parse_pgm, parse_ros_yaml, ros_map};
    let meta =
        parse_ros_yaml(&read_text(path)?).map_err(|e| Fail::BadInput(format!("{path}: {e}")))?;
    let image = std::path::Path::new(path)
        .parent()
        .unwrap_or(std::path::Path::new(""))
        .join(&meta.image);
    let shown = image.display().to_string();
    let size = std::fs::metadata(&image)
        .map_err(|e| Fail::BadInput(format!("cannot read {shown} (the image {path} names): {e}")))?
        .len();
    if size > MAX_IMAGE_BYTES {
        return Err(Fail::BadInput(format!(
            "{shown}: the image is {size} bytes; the largest read is {MAX_IMAGE_BYTES} (4096x4096, 16 bits)"
        )));
    }
    let bytes =
        std::fs::read(&image).map_err(|e| Fail::BadInput(format!("cannot read {shown}: {e}")))?;
    let image = parse_pgm(&bytes).map_err(|e| Fail::BadInput(format!("{shown}: {e}")))?;
    let unknown = UNKNOWN.get().copied().unwrap_or_default();
    let map = ros_map(meta, &image, unknown).map_err(|e| Fail::BadInput(format!("{path}: {e}")))?;
    Ok(PlacedMap {
        grid: map.grid,
        ros: Some(map.meta),
    })
}
