//! The editing session: its map, endpoints, parameters and boards, edited and searched.
//!
//! The WebAssembly `Planner` class is a thin wrapper over this, so every rule of editing
//! (what is refused, what restarts a run) is plain Rust, tested natively.
//!
//! A session runs one board (the colony its parameters describe) or the comparison the
//! page shows ([`Boards::Comparison`]: classic ACO and JPIACO side by side, from
//! [`crate::colony::comparison`]). The boards share the map, the endpoints, the
//! parameters and one exact search per change. The session's run (stepping the boards,
//! taking edits) is `session::run`; its change scripts `session::script`; its run reports
//! `session::replay`.

use crate::colony::params::Params;
use crate::colony::Variant;
use crate::colony::{Colony, StepStats};
use crate::error::Error;
use crate::formats::link::{self, LinkState};
use crate::formats::map::{self, MapError, MapFormat};
use crate::formats::ros::{parse_pgm, parse_ros_yaml, ros_map, Placement, Unknown};
use crate::grid::clearance::{Clearance, RobotMap};
use crate::grid::Grid;
use crate::search::jps_plus::JumpTable;
use crate::search::Exact;
use crate::search::{SearchResult, Searcher};
use crate::session::boards::Boards;
use crate::session::report::IterationRow;

/// The exact search the session shows the optimum with ([`Session::exact`]): JPS+, over a
/// table updated locally after each painted cell, far cheaper than a rebuild; exact under
/// both diagonal rules, the fastest variant per query on random maps and level with the
/// fastest on mazes (JPS2+, on the same table, wins on rooms: docs/bench/performance.md,
/// "Exact search").
/// The colonies are seeded by online JPS, whose tie-breaking the determinism fixtures
/// record.
pub(crate) const SESSION_EXACT: Exact = Exact::JpsPlus;

/// A change of map or endpoints that a run took on, and how each board recovered from it.
#[derive(Clone, Debug, PartialEq)]
pub struct EditRecord {
    /// The iteration the run had reached; the changed map applies from the next.
    pub iteration: u32,
    /// The optimal length on the changed map.
    pub optimal: f64,
    /// Per board: iterations after the change until its best was within
    /// [`RECOVERY_FACTOR`](crate::session::RECOVERY_FACTOR) of `optimal` (`None`: not yet,
    /// or not before the next change).
    pub recovery: Vec<Option<u32>>,
    /// Cells the change freed (indices).
    pub freed: Vec<u32>,
    /// Cells it blocked.
    pub blocked: Vec<u32>,
    /// Free cells whose traversal cost it changed, with the new cost (a freed cell is here
    /// when its cost is not 1).
    pub costs: Vec<(u32, u8)>,
    /// Start and goal after it.
    pub ends: ((u32, u32), (u32, u32)),
}

/// What a run report needs of the current run besides its changes: its first state and
/// every iteration's stats, for the first `iterations` iterations (a run stepped on past
/// them keeps a bounded log).
pub(super) struct RunLog {
    pub(super) start_link: String,
    pub(super) optimal: f64,
    pub(super) rows: Vec<IterationRow>,
}

/// One editing session: what the page shows and edits. Painting and moving the endpoints
/// during a run keep the run going: the colonies take the changed map at their next step
/// (`Colony::edit`), or at once with [`Session::apply_edits`]. Loading another map or
/// changing the parameters drops the run.
pub struct Session {
    pub(super) grid: Grid,
    pub(super) start: (u32, u32),
    pub(super) goal: (u32, u32),
    pub(super) params: Params,
    pub(super) boards: Boards,
    /// One colony per board while a run is on; empty when there is none.
    pub(super) colonies: Vec<Colony>,
    /// The changes the current run took on, in order.
    pub(super) edits: Vec<EditRecord>,
    /// The current run's first state and stats (`None` when no run is on).
    pub(super) log: Option<RunLog>,
    /// Every board's stats of the run's last iteration (empty before the first).
    pub(super) last: Vec<StepStats>,
    /// The JPS+ table of the map under the current rule, for [`Session::exact`]: built at
    /// the first query, then kept in step cell by cell while the map is painted.
    jump_table: Option<JumpTable>,
    /// The map or the endpoints changed since the colonies last took them.
    pub(super) edited: bool,
    /// The milliseconds each board has spent on the round under way
    /// ([`Session::step_boards_until`]); empty when no round is under way.
    pub(super) round_ms: Vec<f64>,
    pub(super) searcher: Searcher,
    /// Where a ROS map puts its cells in the world (its YAML's resolution and origin), until
    /// another map is loaded; a share link carries it.
    placement: Option<Placement>,
    /// The robot's closed cells and the map it plans on, kept in step with every painted
    /// cell; `None` for a point robot with no safety margin.
    robot: Option<RobotMap>,
    /// All 0, one per cell: [`Session::closed_cells`] of a point robot.
    none_closed: Vec<u8>,
    /// The map as painted when the colonies last took it (the run's start or last edit):
    /// what an edit record's changes are counted against.
    pub(super) taken: Grid,
}

/// The cell index of endpoint `which` at `(x, y)`, or why it cannot be one.
fn endpoint(grid: &Grid, which: &'static str, (x, y): (u32, u32)) -> Result<u32, Error> {
    grid.check_endpoint(which, x as i64, y as i64)
}

impl Session {
    /// An empty map with start top-left and goal bottom-right.
    pub fn new(width: u32, height: u32) -> Result<Session, Error> {
        let grid = Grid::new(width, height)?;
        Ok(Session::from_grid(grid, Params::default()))
    }

    /// A map with start and goal on the free cells nearest its top-left and bottom-right
    /// corners (a map with no free cell keeps them at the corners; running then reports it).
    pub fn from_grid(grid: Grid, params: Params) -> Session {
        let start = grid.nearest_free(0, 0).unwrap_or((0, 0));
        let corner = (grid.width() - 1, grid.height() - 1);
        let goal = grid.nearest_free(corner.0, corner.1).unwrap_or(corner);
        let mut s = Session {
            grid,
            start,
            goal,
            params,
            boards: Boards::Single,
            colonies: Vec::new(),
            round_ms: Vec::new(),
            edits: Vec::new(),
            log: None,
            last: Vec::new(),
            jump_table: None,
            edited: false,
            searcher: Searcher::new(),
            placement: None,
            robot: None,
            none_closed: Vec::new(),
            // Set when a run starts.
            taken: Grid::new(1, 1).expect("a 1x1 map"),
        };
        s.map_replaced();
        s
    }

    /// After the whole map (or the radius or margin) changed: the robot's view is computed afresh.
    fn map_replaced(&mut self) {
        // The session's parameters are validated when set: a radius out of range never
        // reaches here, and would count as a point robot rather than panic.
        let p = &self.params;
        self.robot = p
            .robot()
            .then(|| RobotMap::new(&self.grid, p.robot_radius, p.inflation()).ok())
            .flatten();
    }

    /// An empty map, as [`Session::new`], running the comparison's two boards.
    pub fn comparison(width: u32, height: u32) -> Result<Session, Error> {
        let mut p = Session::new(width, height)?;
        p.set_boards(Boards::Comparison);
        Ok(p)
    }

    /// Chooses the boards; a change drops the run.
    pub fn set_boards(&mut self, boards: Boards) {
        if boards != self.boards {
            self.boards = boards;
            self.drop_run();
        }
    }

    /// Which boards the session runs.
    pub fn boards(&self) -> Boards {
        self.boards
    }

    /// The boards' names and the parameters each runs with.
    pub fn board_variants(&self) -> Vec<Variant> {
        self.boards.variants(&self.params)
    }

    /// The index of the board called `name`, or an error listing the names there are.
    pub fn board_index(&self, name: &str) -> Result<usize, Error> {
        let names = self.boards.names();
        names.iter().position(|&n| n == name).ok_or_else(|| {
            Error::argument(
                "board",
                format!(
                    "no board \"{name}\" in this session; its boards are {}",
                    names.join(", ")
                ),
            )
        })
    }

    /// Ends the run, if one is on: the colonies, their pheromone, paths and edit records are
    /// dropped, so every view shows the map alone and the next step starts a fresh run. A
    /// caller whose run is over when the map changes (a page after a finished run) ends it
    /// here, or the views would show the old run on the new map.
    pub fn end_run(&mut self) {
        self.drop_run();
    }

    /// No run: the next step starts one.
    pub(super) fn drop_run(&mut self) {
        self.colonies.clear();
        self.round_ms.clear();
        self.edits.clear();
        self.log = None;
        self.last.clear();
    }

    /// Parses map text (MovingAI or matrix); on error nothing changes.
    pub fn from_map_text(text: &str) -> Result<Session, Error> {
        Ok(Session::from_grid(map::parse_map(text)?, Params::default()))
    }

    /// Puts start and goal on the free cells nearest the top-left and bottom-right corners.
    pub fn reset_endpoints(&mut self) {
        let fresh = Session::from_grid(self.grid.clone(), Params::default());
        self.start = fresh.start;
        self.goal = fresh.goal;
        self.drop_run();
    }

    /// Replaces the map, keeping start and goal where they are still inside and free,
    /// else moving each to the nearest free cell.
    pub fn load_grid(&mut self, grid: Grid) {
        let fit = |p: (u32, u32), g: &Grid| {
            let p = (p.0.min(g.width() - 1), p.1.min(g.height() - 1));
            g.nearest_free(p.0, p.1).unwrap_or(p)
        };
        self.start = fit(self.start, &grid);
        self.goal = fit(self.goal, &grid);
        self.grid = grid;
        self.jump_table = None;
        self.placement = None;
        self.map_replaced();
        self.drop_run();
    }

    /// Loads a ROS `map_server` map, its YAML's text and the bytes of the PGM image it
    /// names, as [`Session::load_grid`] does (unknown cells as `unknown` says), and keeps its
    /// placement for [`Session::world_poses`]; on error the current map stays. Returns how
    /// many cells were unknown.
    pub fn load_ros_map(
        &mut self,
        yaml: &str,
        image: &[u8],
        unknown: Unknown,
    ) -> Result<usize, Error> {
        let meta = parse_ros_yaml(yaml).map_err(|e| MapError::whole(format!("the YAML: {e}")))?;
        let name = meta.image.clone();
        let img = parse_pgm(image).map_err(|e| MapError::whole(format!("{name}: {e}")))?;
        let map = ros_map(meta, &img, unknown)?;
        self.load_grid(map.grid);
        self.placement = Some(map.meta.placement());
        Ok(map.unknown_cells)
    }

    /// Where the map's cells sit in the world (a ROS map's resolution and origin, or a link's
    /// that carried one), or `None` for a map in cells only.
    pub fn placement(&self) -> Option<&Placement> {
        self.placement.as_ref()
    }

    /// Places the map's cells in the world, or (`None`) takes them out; the map is unchanged.
    pub fn set_placement(&mut self, placement: Option<Placement>) {
        self.placement = placement;
    }

    /// `[x, y, yaw]` of each cell of `path` in metres and radians
    /// ([`Placement::poses`]), or `None` when the map has no placement.
    pub fn world_poses(&self, path: &[u32]) -> Option<Vec<[f64; 3]>> {
        self.placement.as_ref().map(|m| m.poses(&self.grid, path))
    }

    /// Loads a generated map as [`Session::load_grid`] does, then unblocks the fewest walls
    /// that join start and goal ([`crate::grid::generate::carve_passage`]), so the goal is
    /// reachable under either diagonal rule. Returns the number of walls unblocked (0 when
    /// the map already joined them).
    pub fn load_connected(&mut self, grid: Grid) -> u32 {
        self.load_grid(grid);
        let carved = crate::grid::generate::carve_passage(&mut self.grid, self.start, self.goal);
        self.map_replaced();
        carved
    }

    /// Parses and loads map text; on error the current map stays.
    pub fn load_map_text(&mut self, text: &str) -> Result<(), Error> {
        let grid = map::parse_map(text)?;
        self.load_grid(grid);
        Ok(())
    }

    /// The map as text in `format`, for saving or copying.
    pub fn to_map_text(&self, format: MapFormat) -> String {
        map::write_map(&self.grid, format)
    }

    /// The state as a share link (see [`crate::formats::link`]).
    pub fn to_link(&self) -> String {
        link::encode(&LinkState {
            grid: self.grid.clone(),
            start: self.start,
            goal: self.goal,
            params: self.params.clone(),
            placement: self.placement,
        })
    }

    /// Loads a share link; on error nothing changes. Start or goal on a wall is refused.
    pub fn load_link(&mut self, text: &str) -> Result<(), Error> {
        let s = link::decode(text)?;
        for (what, (x, y)) in [("start", s.start), ("goal", s.goal)] {
            s.grid
                .check_endpoint(what, x as i64, y as i64)
                .map_err(|m| MapError::whole(format!("link: {m}")))?;
        }
        self.grid = s.grid;
        self.start = s.start;
        self.goal = s.goal;
        self.params = s.params;
        self.jump_table = None;
        self.map_replaced();
        self.placement = s.placement;
        self.drop_run();
        Ok(())
    }

    /// The current map.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }
    /// The current (validated) parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }
    /// Start (x, y).
    pub fn start(&self) -> (u32, u32) {
        self.start
    }
    /// Goal (x, y).
    pub fn goal(&self) -> (u32, u32) {
        self.goal
    }
    /// The colony of the last board (the session's own colony; JPIACO in a comparison),
    /// if a run has been started since the last change of map or parameters.
    pub fn colony(&self) -> Option<&Colony> {
        self.colonies.last()
    }

    /// Every board's colony, in board order (empty when no run is on).
    pub fn colonies(&self) -> &[Colony] {
        &self.colonies
    }

    /// The changes of map or endpoints the current run took on.
    pub fn edits(&self) -> &[EditRecord] {
        &self.edits
    }

    /// Every board's stats of the run's last iteration, in board order (empty before the
    /// first iteration of a run).
    pub fn last_stats(&self) -> &[StepStats] {
        &self.last
    }

    /// The iteration the run has reached (0 when none is on).
    pub fn iteration(&self) -> u32 {
        self.colony().map_or(0, Colony::iteration)
    }

    fn check_xy(&self, x: u32, y: u32) -> Result<(), Error> {
        let (w, h) = (self.grid.width(), self.grid.height());
        if x >= w || y >= h {
            return Err(Error::argument(
                if x >= w { "x" } else { "y" },
                format!("cell ({x},{y}) is outside the {w}x{h} map"),
            ));
        }
        Ok(())
    }

    /// Sets one cell. Start and goal cells are never blocked (returns false, nothing
    /// changes). Returns whether the cell changed; a running colony takes the change at its
    /// next step.
    pub fn set_cell(&mut self, x: u32, y: u32, blocked: bool) -> Result<bool, Error> {
        self.check_xy(x, y)?;
        if blocked && ((x, y) == self.start || (x, y) == self.goal) {
            return Ok(false);
        }
        let was = !self.grid.free(x as i32, y as i32);
        if was == blocked {
            return Ok(false);
        }
        self.grid.set_blocked(x, y, blocked);
        if let Some(t) = &mut self.jump_table {
            t.update_cell(&self.grid, x, y);
        }
        if let Some(r) = &mut self.robot {
            r.update(&self.grid, x, y);
        }
        self.edited = true;
        Ok(true)
    }

    /// Sets the traversal cost of free cell (x, y) to `cost` (1..=[`crate::grid::MAX_COST`]; 1 is plain
    /// ground): terrain is painted on free cells, so a wall stays a wall (returns false).
    /// Returns whether the cost changed; a running colony takes it at its next step.
    pub fn set_cell_cost(&mut self, x: u32, y: u32, cost: u8) -> Result<bool, Error> {
        self.check_xy(x, y)?;
        Grid::check_cost(cost)?;
        let i = self.grid.index(x, y);
        if !self.grid.free_index(i) || self.grid.cost(i) == cost {
            return Ok(false);
        }
        self.grid.set_cost(x, y, cost)?;
        if let Some(r) = &mut self.robot {
            r.update(&self.grid, x, y);
        }
        self.edited = true;
        Ok(true)
    }

    /// Sets every cell on a 4-connected line from (x0, y0) to (x1, y1), so a fast drag
    /// leaves a wall with no diagonal gap. Returns the number of cells changed.
    pub fn paint_line(
        &mut self,
        x0: u32,
        y0: u32,
        x1: u32,
        y1: u32,
        blocked: bool,
    ) -> Result<u32, Error> {
        self.each_on_line((x0, y0), (x1, y1), |s, x, y| s.set_cell(x, y, blocked))
    }

    /// Paints terrain of `cost` ([`Session::set_cell_cost`]) on every free cell of a
    /// 4-connected line from (x0, y0) to (x1, y1). Returns the number of cells changed.
    pub fn paint_cost_line(
        &mut self,
        x0: u32,
        y0: u32,
        x1: u32,
        y1: u32,
        cost: u8,
    ) -> Result<u32, Error> {
        Grid::check_cost(cost)?;
        self.each_on_line((x0, y0), (x1, y1), |s, x, y| s.set_cell_cost(x, y, cost))
    }

    /// Calls `set` on every cell of the 4-connected line from `a` to `b` (both checked
    /// first, so a line off the map changes nothing); returns how many it changed.
    fn each_on_line(
        &mut self,
        (x0, y0): (u32, u32),
        (x1, y1): (u32, u32),
        mut set: impl FnMut(&mut Self, u32, u32) -> Result<bool, Error>,
    ) -> Result<u32, Error> {
        self.check_xy(x0, y0)?;
        self.check_xy(x1, y1)?;
        let (mut x, mut y) = (x0 as i64, y0 as i64);
        let dx = (x1 as i64 - x).abs();
        let dy = (y1 as i64 - y).abs();
        let sx = (x1 as i64 - x).signum();
        let sy = (y1 as i64 - y).signum();
        let mut changed = set(self, x0, y0)? as u32;
        let (mut ix, mut iy) = (0i64, 0i64);
        while ix < dx || iy < dy {
            // Step along x or y, never both, towards whichever the ideal line crosses
            // first: the line stays 4-connected.
            if (1 + 2 * ix) * dy < (1 + 2 * iy) * dx {
                x += sx;
                ix += 1;
            } else {
                y += sy;
                iy += 1;
            }
            changed += set(self, x as u32, y as u32)? as u32;
        }
        Ok(changed)
    }

    /// Frees every cell (start and goal stay); a running colony takes it at its next step.
    pub fn clear(&mut self) {
        self.grid.clear();
        self.jump_table = None;
        self.map_replaced();
        self.edited = true;
    }

    fn set_endpoint(&mut self, what: &'static str, x: u32, y: u32) -> Result<(), Error> {
        let i = endpoint(&self.grid, what, (x, y))?;
        let p = self.grid.coords(i);
        if what == "start" {
            self.start = p;
        } else {
            self.goal = p;
        }
        self.edited = true;
        Ok(())
    }

    /// Moves the start; refused (with the reason) outside the map or on a wall.
    pub fn set_start(&mut self, x: u32, y: u32) -> Result<(), Error> {
        self.set_endpoint("start", x, y)
    }

    /// Moves the goal; refused (with the reason) outside the map or on a wall.
    pub fn set_goal(&mut self, x: u32, y: u32) -> Result<(), Error> {
        self.set_endpoint("goal", x, y)
    }

    /// Replaces the parameters (validated); a change stops the colony.
    pub fn set_params(&mut self, params: Params) -> Result<(), Error> {
        params.validate()?;
        if params != self.params {
            let radius_changed = (params.robot_radius, params.inflation())
                != (self.params.robot_radius, self.params.inflation());
            self.params = params;
            if radius_changed {
                self.map_replaced();
            }
            self.drop_run();
        }
        Ok(())
    }

    /// The start and goal cells, or why one cannot be an endpoint (off the map, on a wall,
    /// or closed to the robot, naming the wall that closes it).
    pub fn endpoints(&self) -> Result<(u32, u32), Error> {
        self.check_ends(self.start, self.goal)
    }

    /// `from` and `to` as cell indices, checked as endpoints of the robot.
    fn check_ends(&self, from: (u32, u32), to: (u32, u32)) -> Result<(u32, u32), Error> {
        let ends = (
            endpoint(&self.grid, "start", from)?,
            endpoint(&self.grid, "goal", to)?,
        );
        if let Some(r) = &self.robot {
            r.clearance().check_endpoint(&self.grid, "start", ends.0)?;
            r.clearance().check_endpoint(&self.grid, "goal", ends.1)?;
        }
        Ok(ends)
    }

    /// The robot's closed cells on the current map, or `None` for a point robot
    /// (`robotRadius` 0). Kept in step with every painted cell.
    pub fn clearance(&self) -> Option<&Clearance> {
        self.robot.as_ref().map(RobotMap::clearance)
    }

    /// One byte per cell, 1 where the robot cannot stand (a free cell closed by its radius):
    /// what the page tints. All 0 for a point robot. Allocates nothing once the map and the
    /// radius are set (a page may hold a view of it while it reads others).
    pub fn closed_cells(&mut self) -> &[u8] {
        if let Some(r) = &self.robot {
            return r.clearance().closed_bytes();
        }
        self.none_closed.resize(self.grid.len(), 0);
        &self.none_closed
    }

    /// The map the robot's centre plans on: the map with the closed cells blocked (the map
    /// itself for a point robot).
    pub fn planning_grid(&self) -> &Grid {
        planning_grid(&self.grid, &self.robot)
    }

    /// The exact optimum on the current map, start and goal, under the current rule: JPS,
    /// or under a turn limit the search over (cell, heading).
    pub fn jps(&mut self) -> Result<SearchResult, Error> {
        let (s, g) = self.endpoints()?;
        let (rule, limit) = (self.params.rule, self.params.max_turn);
        let grid = planning_grid(&self.grid, &self.robot);
        Ok(self.searcher.optimum(grid, s, g, rule, limit))
    }

    /// The optimal path on the current map, start and goal, under the current rule, by the
    /// session's exact search (`SESSION_EXACT`: JPS+; its table is built at the first call
    /// after a new map or rule, and kept in step with every painted cell after that).
    /// Under a turn limit it is the search over (cell, heading) instead.
    /// With a robot radius it is JPS on the map the robot sees (no table is kept for it).
    pub fn exact(&mut self) -> Result<SearchResult, Error> {
        let (s, g) = self.endpoints()?;
        let rule = self.params.rule;
        let limit = self.params.max_turn;
        if let Some(r) = &self.robot {
            return Ok(self.searcher.optimum(r.open(), s, g, rule, limit));
        }
        if !limit.is_none() {
            return Ok(crate::search::turn_limited::turn_limited(
                &self.grid, s, g, rule, limit,
            ));
        }
        if self.exact_search().needs_table() {
            let fresh = |t: &JumpTable| t.rule() == rule && t.fits(&self.grid);
            if !self.jump_table.as_ref().is_some_and(fresh) {
                self.jump_table = Some(JumpTable::build(&self.grid, rule));
            }
        }
        let table = self.jump_table.as_ref();
        Ok(SESSION_EXACT.run(&mut self.searcher, &self.grid, table, s, g, rule))
    }

    /// The search [`Session::exact`] runs under the current rule for a point robot: JPS+
    /// (`SESSION_EXACT`) where it is defined, else A* ([`Exact::under`]).
    pub fn exact_search(&self) -> Exact {
        SESSION_EXACT.under(&self.grid, self.params.rule)
    }

    /// The name of the search [`Session::exact`] runs: [`Session::exact_search`]'s, or
    /// `turn-limited` under a turn limit (the CLI's name for it).
    pub fn exact_search_name(&self) -> &'static str {
        if !self.params.max_turn.is_none() {
            "turn-limited"
        } else if self.params.robot() {
            Exact::Jps
                .under(self.planning_grid(), self.params.rule)
                .name()
        } else {
            self.exact_search().name()
        }
    }

    /// A* on the current map, start and goal, under the current rule: the baseline JPS
    /// is measured against.
    pub fn astar(&mut self) -> Result<SearchResult, Error> {
        let (s, g) = self.endpoints()?;
        let grid = planning_grid(&self.grid, &self.robot);
        Ok(self.searcher.astar(grid, s, g, self.params.rule))
    }

    /// The optimal path with the fewest turns (`fewest_turns`; under a turn limit, the
    /// limited one's): the T of "optimal length L, fewest turns T". Not found when the goal
    /// is unreachable.
    pub fn fewest_turns(&self) -> Result<SearchResult, Error> {
        let (s, g) = self.endpoints()?;
        let grid = self.planning_grid();
        let (rule, limit) = (self.params.rule, self.params.max_turn);
        if !limit.is_none() {
            // The limited optimum is already the one with the fewest turns among the shortest.
            return Ok(crate::search::turn_limited::turn_limited(
                grid, s, g, rule, limit,
            ));
        }
        let path =
            crate::search::fewest_turns::fewest_turn_path(grid, s, g, rule).unwrap_or_default();
        Ok(SearchResult::finish(grid, path, Vec::new(), 0))
    }

    /// One exact query between any two cells (for batch use, e.g. benchmarks), leaving the
    /// planner's own start and goal alone; on the map the robot sees.
    pub fn query(
        &mut self,
        algo: crate::search::Exact,
        from: (u32, u32),
        to: (u32, u32),
    ) -> Result<SearchResult, Error> {
        let (s, g) = self.check_ends(from, to)?;
        let rule = self.params.rule;
        let grid = planning_grid(&self.grid, &self.robot);
        // The JPS+ table is built per query here (a pass over the whole map): the
        // session keeps none for these queries; a caller that queries one map often holds
        // a `jps_plus::JpsPlus` and updates it per edit instead.
        let table = (algo.under(grid, rule).needs_table())
            .then(|| crate::search::jps_plus::JumpTable::build(grid, rule));
        Ok(algo.run(&mut self.searcher, grid, table.as_ref(), s, g, rule))
    }
}

/// The map a session plans on: the robot's open map, or the painted one for a point robot
/// (a function of the two fields, so a caller can borrow the searcher beside it).
fn planning_grid<'a>(grid: &'a Grid, robot: &'a Option<RobotMap>) -> &'a Grid {
    robot.as_ref().map_or(grid, RobotMap::open)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_session_optimum_stays_exact_while_the_map_is_painted() {
        let mut rng = crate::rng::Rng::new(5);
        for rule in [crate::Rule::Strict, crate::Rule::Cut] {
            let mut p = Session::comparison(40, 30).unwrap();
            p.load_connected(crate::grid::generate::random_obstacles(40, 30, 0.25, 9).unwrap());
            p.set_params(Params {
                rule,
                ..Params::default()
            })
            .unwrap();
            for k in 0..60 {
                let (x, y) = (rng.below(40), rng.below(30));
                p.set_cell(x, y, rng.next_f64() < 0.6).unwrap();
                if k % 20 == 19 {
                    p.paint_line(rng.below(40), 0, rng.below(40), 29, false)
                        .unwrap();
                }
                let got = p.exact().unwrap();
                let want = p.astar().unwrap();
                assert_eq!(got.found, want.found, "{rule:?} edit {k}");
                assert!((got.length - want.length).abs() < 1e-9, "{rule:?} edit {k}");
            }
            // A new map or rule rebuilds the table.
            p.clear();
            assert!((p.exact().unwrap().length - p.astar().unwrap().length).abs() < 1e-9);
        }
    }

    #[test]
    fn paint_line_is_four_connected() {
        let mut p = Session::new(12, 12).unwrap();
        let n = p.paint_line(1, 1, 9, 6, true).unwrap();
        let g = p.grid();
        let blocked: Vec<(u32, u32)> = (0..g.len() as u32)
            .filter(|&i| !g.free_index(i))
            .map(|i| g.coords(i))
            .collect();
        assert_eq!(blocked.len() as u32, n);
        assert!(blocked.contains(&(1, 1)) && blocked.contains(&(9, 6)));
        // 4-connected: |dx| + |dy| = cells - 1.
        assert_eq!(n, 8 + 5 + 1);
        // No diagonal gap: under the cut rule a wall from edge to edge blocks.
        let mut q = Session::new(8, 8).unwrap();
        q.paint_line(0, 7, 7, 0, true).unwrap();
        q.set_params(Params {
            rule: crate::Rule::Cut,
            ..Params::default()
        })
        .unwrap();
        q.set_start(0, 0).unwrap();
        q.set_goal(7, 7).unwrap();
        assert!(!q.jps().unwrap().found);
        for (a, b) in [((3, 3), (3, 3)), ((0, 5), (6, 5)), ((4, 0), (4, 7))] {
            let mut r = Session::new(8, 8).unwrap();
            let n = r.paint_line(a.0, a.1, b.0, b.1, true).unwrap();
            let expect = a.0.abs_diff(b.0) + a.1.abs_diff(b.1) + 1;
            let ends = [(0, 0), (7, 7)];
            let on_ends = ends
                .iter()
                .filter(|e| {
                    (a.0.min(b.0)..=a.0.max(b.0)).contains(&e.0)
                        && (a.1.min(b.1)..=a.1.max(b.1)).contains(&e.1)
                })
                .count() as u32;
            assert!(n + on_ends >= expect && n <= expect, "{a:?}-{b:?}: {n}");
        }
    }

    #[test]
    fn endpoints_on_walls_are_refused() {
        let mut p = Session::new(5, 5).unwrap();
        p.set_cell(2, 2, true).unwrap();
        let e = p.set_start(2, 2).unwrap_err();
        assert!(e.to_string().contains("wall"), "{e}");
        assert_eq!(p.start(), (0, 0));
        assert!(p
            .set_goal(5, 1)
            .unwrap_err()
            .to_string()
            .contains("outside"));
    }

    #[test]
    fn bad_map_text_keeps_the_map() {
        let mut p = Session::new(5, 5).unwrap();
        p.set_cell(1, 1, true).unwrap();
        let before = p.grid().clone();
        assert!(p.load_map_text("00\n0x\n").is_err());
        assert_eq!(p.grid(), &before);
        p.load_map_text("0000\n0110\n0000\n").unwrap();
        assert_eq!((p.grid().width(), p.grid().height()), (4, 3));
        assert_eq!(p.goal(), (3, 2));
    }

    #[test]
    fn links_round_trip_and_bad_links_change_nothing() {
        let mut p = Session::new(9, 7).unwrap();
        p.paint_line(0, 3, 6, 3, true).unwrap();
        p.set_goal(8, 6).unwrap();
        let link = p.to_link();
        let mut q = Session::new(3, 3).unwrap();
        q.load_link(&link).unwrap();
        assert_eq!(q.grid(), p.grid());
        assert_eq!((q.start(), q.goal()), (p.start(), p.goal()));
        let before = q.grid().clone();
        assert!(q.load_link(&link[..link.len() / 2]).is_err());
        assert_eq!(q.grid(), &before);
    }

    #[test]
    fn generated_maps_load_connected() {
        // Walled off: the goal corner is enclosed by a ring of walls.
        let mut g = Grid::new(30, 20).unwrap();
        for x in 25..30 {
            g.set_blocked(x, 15, true);
        }
        for y in 15..20 {
            g.set_blocked(25, y, true);
        }
        let mut p = Session::new(30, 20).unwrap();
        p.step().unwrap();
        assert_eq!(p.load_connected(g.clone()), 1);
        assert!(p.colony().is_none());
        assert_eq!((p.start(), p.goal()), ((0, 0), (29, 19)));
        for rule in [crate::Rule::Strict, crate::Rule::Cut] {
            p.set_params(Params {
                rule,
                ..Params::default()
            })
            .unwrap();
            assert!(p.jps().unwrap().found);
        }
        // Endpoints are kept where they are free, and the carve joins those.
        p.set_goal(10, 10).unwrap();
        assert_eq!(p.load_connected(g), 0);
        assert_eq!(p.goal(), (10, 10));
        // A random map at a density that often cuts the corners off: always joined.
        for seed in 0..30 {
            let g = crate::grid::generate::random_obstacles(100, 100, 0.3, seed).unwrap();
            let mut p = Session::new(100, 100).unwrap();
            p.load_connected(g);
            assert!(p.jps().unwrap().found, "seed {seed}");
            p.reset().unwrap();
        }
    }
}
