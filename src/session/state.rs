//! The editing session: a map being painted, its endpoints, parameters and the run on them.
//!
//! The WebAssembly `Planner` class is a thin wrapper over this, so every rule of editing
//! (what is refused, what restarts a run) is plain Rust, tested natively.
//!
//! A session runs one board (the colony its parameters describe) or the comparison the
//! page shows ([`Boards::Comparison`]: classic ACO and JPIACO side by side, from
//! [`crate::colony::comparison`]). The boards share the map, the endpoints, the
//! parameters and one exact search per change.

use std::fmt;

use crate::colony::params::Params;
#[cfg(doc)]
use crate::colony::CUSTOM;
use crate::colony::{comparison, preset_variants, variant_names, Variant};
use crate::colony::{Colony, StepStats};
use crate::error::Error;
use crate::formats::link::{self, LinkState};
use crate::formats::map::{self, MapError, MapFormat};
use crate::formats::script::{Change, Event};
use crate::grid::Grid;
use crate::search::jps_plus::JumpTable;
use crate::search::Exact;
use crate::search::{SearchResult, Searcher};
use crate::session::report::{
    params_json, BoardBest, BoardStats, IterationRow, ReportEvent, RunReport, REPORT_FORMAT,
    REPORT_VERSION,
};

pub use crate::grid::metrics::RECOVERY_FACTOR;

/// The exact search the session shows the optimum with ([`Session::exact`]): JPS+, over a
/// table updated locally after each painted cell, far cheaper than a rebuild; exact under
/// both diagonal rules, the fastest variant per query on random maps and level with the
/// fastest on mazes (JPS2+, on the same table, wins on rooms: docs/bench/performance.md,
/// "Exact search").
/// The colonies are seeded by online JPS, whose tie-breaking the determinism fixtures
/// record.
pub const SESSION_EXACT: Exact = Exact::JpsPlus;

/// Which colonies a session runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Boards {
    /// One board, named [`SINGLE_BOARD`], running the parameters as set.
    Single,
    /// The classic colony and JPIACO on one map, as [`crate::colony::comparison`] says.
    Comparison,
    /// One board of the comparison, `0` the classic colony and `1` JPIACO, named and run as
    /// there: the page steps each board in a worker of its own, and the boards' reports put
    /// side by side ([`RunReport::merge`]) are the comparison's. Made by
    /// [`Boards::of_comparison`].
    OfComparison(u8),
    /// Switch presets side by side (the page's variants view), and perhaps the custom
    /// variant (the parameters as set, [`CUSTOM`]): one board per variant of the set, in
    /// [`variant_names`] order, each named by its variant and run on the session's shared
    /// settings. Made by [`Boards::presets`].
    Presets(PresetSet),
}

/// A non-empty set of the variants of [`variant_names`] (bit `i` for its `i`th name); only
/// [`Boards::presets`] makes one, so a session always has a board.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PresetSet(u8);

/// The name of the one board of a [`Boards::Single`] session.
pub const SINGLE_BOARD: &str = "colony";

impl Boards {
    /// The boards' names and parameters for the session's parameters `base`.
    pub fn variants(self, base: &Params) -> Vec<Variant> {
        match self {
            Boards::Single => vec![Variant {
                name: SINGLE_BOARD,
                params: base.clone(),
            }],
            Boards::Comparison => comparison(base).to_vec(),
            Boards::OfComparison(i) => vec![comparison(base)[i as usize].clone()],
            Boards::Presets(PresetSet(set)) => {
                let names: Vec<&str> = variant_names()
                    .enumerate()
                    .filter(|(i, _)| set & (1 << i) != 0)
                    .map(|(_, name)| name)
                    .collect();
                preset_variants(&names, base).expect("a preset set names known variants once")
            }
        }
    }

    /// The boards of the variants called `names` (presets and [`CUSTOM`], at most one
    /// board each, shown in [`variant_names`] order), or an error naming the variants there
    /// are.
    pub fn presets<S: AsRef<str>>(names: &[S]) -> Result<Boards, Error> {
        let variants =
            preset_variants(names, &Params::default()).map_err(|m| Error::argument("boards", m))?;
        let set = variants.iter().fold(0u8, |set, v| {
            let i = variant_names()
                .position(|name| name == v.name)
                .expect("a variant name");
            set | 1 << i
        });
        Ok(Boards::Presets(PresetSet(set)))
    }

    /// The comparison's board called `name` alone, or an error naming the boards there are.
    pub fn of_comparison(name: &str) -> Result<Boards, Error> {
        let names = Boards::Comparison.names();
        let i = names.iter().position(|&n| n == name).ok_or_else(|| {
            Error::argument(
                "board",
                format!(
                    "no board \"{name}\" in the comparison; its boards are {}",
                    names.join(", ")
                ),
            )
        })?;
        Ok(Boards::OfComparison(i as u8))
    }

    /// The boards' names, in order.
    pub fn names(self) -> Vec<&'static str> {
        self.variants(&Params::default())
            .into_iter()
            .map(|v| v.name)
            .collect()
    }
}

/// A change of map or endpoints that a run took on, and how each board recovered from it.
#[derive(Clone, Debug, PartialEq)]
pub struct EditRecord {
    /// The iteration the run had reached; the changed map applies from the next.
    pub iteration: u32,
    /// The optimal length on the changed map.
    pub optimal: f64,
    /// Per board: iterations after the change until its best was within
    /// [`RECOVERY_FACTOR`] of `optimal` (`None`: not yet, or not before the next change).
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
struct RunLog {
    start_link: String,
    optimal: f64,
    rows: Vec<IterationRow>,
}

/// One editing session: what the page shows and edits. Painting and moving the endpoints
/// during a run keep the run going: the colonies take the changed map at their next step
/// (`Colony::edit`), or at once with [`Session::apply_edits`]. Loading another map or
/// changing the parameters drops the run.
pub struct Session {
    grid: Grid,
    start: (u32, u32),
    goal: (u32, u32),
    params: Params,
    boards: Boards,
    /// One colony per board while a run is on; empty when there is none.
    colonies: Vec<Colony>,
    /// The changes the current run took on, in order.
    edits: Vec<EditRecord>,
    /// The current run's first state and stats (`None` when no run is on).
    log: Option<RunLog>,
    /// Every board's stats of the run's last iteration (empty before the first).
    last: Vec<StepStats>,
    /// The JPS+ table of the map under the current rule, for [`Session::exact`]: built at
    /// the first query, then kept in step cell by cell while the map is painted.
    jump_table: Option<JumpTable>,
    /// The map or the endpoints changed since the colonies last took them.
    edited: bool,
    /// The milliseconds each board has spent on the round under way
    /// ([`Session::step_boards_until`]); empty when no round is under way.
    round_ms: Vec<f64>,
    searcher: Searcher,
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
        Session {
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
        }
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
    fn drop_run(&mut self) {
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
        self.drop_run();
    }

    /// Loads a generated map as [`Session::load_grid`] does, then unblocks the fewest walls
    /// that join start and goal ([`crate::grid::generate::carve_passage`]), so the goal is
    /// reachable under either diagonal rule. Returns the number of walls unblocked (0 when
    /// the map already joined them).
    pub fn load_connected(&mut self, grid: Grid) -> u32 {
        self.load_grid(grid);
        crate::grid::generate::carve_passage(&mut self.grid, self.start, self.goal)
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

    /// The state as a share link (see `linkfmt`).
    pub fn to_link(&self) -> String {
        link::encode(&LinkState {
            grid: self.grid.clone(),
            start: self.start,
            goal: self.goal,
            params: self.params.clone(),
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
            self.params = params;
            self.drop_run();
        }
        Ok(())
    }

    /// The start and goal cells, or why one cannot be an endpoint.
    pub fn endpoints(&self) -> Result<(u32, u32), Error> {
        Ok((
            endpoint(&self.grid, "start", self.start)?,
            endpoint(&self.grid, "goal", self.goal)?,
        ))
    }

    /// JPS on the current map, start and goal, under the current rule.
    pub fn jps(&mut self) -> Result<SearchResult, Error> {
        let (s, g) = self.endpoints()?;
        Ok(self.searcher.jps(&self.grid, s, g, self.params.rule))
    }

    /// The optimal path on the current map, start and goal, under the current rule, by
    /// [`SESSION_EXACT`] (JPS+; its table is built at the first call after a new map or
    /// rule, and kept in step with every painted cell after that).
    pub fn exact(&mut self) -> Result<SearchResult, Error> {
        let (s, g) = self.endpoints()?;
        let rule = self.params.rule;
        if self.exact_search().needs_table() {
            let fresh = |t: &JumpTable| t.rule() == rule && t.fits(&self.grid);
            if !self.jump_table.as_ref().is_some_and(fresh) {
                self.jump_table = Some(JumpTable::build(&self.grid, rule));
            }
        }
        let table = self.jump_table.as_ref();
        Ok(SESSION_EXACT.run(&mut self.searcher, &self.grid, table, s, g, rule))
    }

    /// The search [`Session::exact`] runs under the current rule: [`SESSION_EXACT`] where
    /// it is defined, else A* ([`Exact::under`]).
    pub fn exact_search(&self) -> Exact {
        SESSION_EXACT.under(&self.grid, self.params.rule)
    }

    /// A* on the current map, start and goal, under the current rule: the baseline JPS
    /// is measured against.
    pub fn astar(&mut self) -> Result<SearchResult, Error> {
        let (s, g) = self.endpoints()?;
        Ok(self.searcher.astar(&self.grid, s, g, self.params.rule))
    }

    /// The optimal path with the fewest turns (`fewest_turns`): the T of "optimal length L,
    /// fewest turns T". Not found when the goal is unreachable.
    pub fn fewest_turns(&self) -> Result<SearchResult, Error> {
        let (s, g) = self.endpoints()?;
        let path =
            crate::search::fewest_turns::fewest_turn_path(&self.grid, s, g, self.params.rule)
                .unwrap_or_default();
        Ok(SearchResult::finish(&self.grid, path, Vec::new(), 0))
    }

    /// One exact query between any two cells (for batch use, e.g. benchmarks), leaving the
    /// planner's own start and goal alone.
    pub fn query(
        &mut self,
        algo: crate::search::Exact,
        from: (u32, u32),
        to: (u32, u32),
    ) -> Result<SearchResult, Error> {
        let s = endpoint(&self.grid, "start", from)?;
        let g = endpoint(&self.grid, "goal", to)?;
        let rule = self.params.rule;
        // The JPS+ table is built per query here (a pass over the whole map): the
        // session keeps none for these queries; a caller that queries one map often holds
        // a `jps_plus::JpsPlus` and updates it per edit instead.
        let table = (algo.under(&self.grid, rule).needs_table())
            .then(|| crate::search::jps_plus::JumpTable::build(&self.grid, rule));
        Ok(algo.run(&mut self.searcher, &self.grid, table.as_ref(), s, g, rule))
    }

    /// A fresh run on the current state: one exact search, then every board's colony
    /// seeded from it, iteration 0.
    pub fn reset(&mut self) -> Result<(), Error> {
        let (s, g) = self.endpoints()?;
        self.drop_run();
        let jps = self.searcher.jps(&self.grid, s, g, self.params.rule);
        let mut colonies = Vec::new();
        for v in self.board_variants() {
            colonies.push(Colony::with_search(
                self.grid.clone(),
                s,
                g,
                v.params,
                jps.clone(),
            )?);
        }
        self.colonies = colonies;
        self.log = Some(RunLog {
            start_link: self.to_link(),
            optimal: jps.length,
            rows: Vec::new(),
        });
        self.edited = false;
        Ok(())
    }

    /// Hands a change of map or endpoints to a run now instead of at its next step: one
    /// exact search, then every colony takes the changed map (`Colony::edit`), and the
    /// change is recorded (`edits`). Returns the record, or `None` when no run is on or
    /// nothing changed. If the change leaves the goal unreachable it is refused and the
    /// run waits, whole, for an edit that joins them again.
    pub fn apply_edits(&mut self) -> Result<Option<&EditRecord>, Error> {
        if self.colonies.is_empty() || !self.edited {
            return Ok(None);
        }
        let (s, g) = self.endpoints()?;
        let jps = self.searcher.jps(&self.grid, s, g, self.params.rule);
        if !jps.found {
            return Err(Error::Unreachable { start: s, goal: g });
        }
        let old = self.colonies[0].grid();
        let changed = |now_free: bool| -> Vec<u32> {
            (0..self.grid.len() as u32)
                .filter(|&i| old.free_index(i) != now_free && self.grid.free_index(i) == now_free)
                .collect()
        };
        let record = EditRecord {
            iteration: self.iteration(),
            optimal: jps.length,
            recovery: vec![None; self.colonies.len()],
            freed: changed(true),
            blocked: changed(false),
            costs: (0..self.grid.len() as u32)
                .filter(|&i| {
                    let was = if old.free_index(i) { old.cost(i) } else { 1 };
                    self.grid.free_index(i) && self.grid.cost(i) != was
                })
                .map(|i| (i, self.grid.cost(i)))
                .collect(),
            ends: (self.start, self.goal),
        };
        for c in &mut self.colonies {
            c.edit_with_search(self.grid.clone(), s, g, jps.clone())?;
        }
        // The colonies dropped the ants under way: they walked the old map.
        self.round_ms.clear();
        self.edited = false;
        self.edits.push(record);
        Ok(self.edits.last())
    }

    /// One iteration of every board, in board order (a run starts if none is on). After
    /// painting or moving an endpoint, the run goes on on the changed map
    /// ([`Session::apply_edits`]); if the change leaves the goal unreachable the step is
    /// refused and the run waits, whole. After a new map or new parameters the run starts
    /// from iteration 1.
    pub fn step_boards(&mut self) -> Result<Vec<StepStats>, Error> {
        let timed = self.step_boards_timed(|| 0.0)?;
        Ok(timed.into_iter().map(|(st, _)| st).collect())
    }

    /// As [`Session::step_boards`], with the time each board's iteration took on `clock`
    /// (milliseconds; the core has no clock of its own, as wasm has none without the host).
    pub fn step_boards_timed(
        &mut self,
        clock: impl FnMut() -> f64,
    ) -> Result<Vec<(StepStats, f64)>, Error> {
        Ok(self
            .step_boards_until(clock, f64::INFINITY)?
            .expect("a round without a deadline ends"))
    }

    /// One round of [`Session::step_boards_timed`], walked until `clock` reaches
    /// `deadline`: every board's ants walk on (at least one ant per board per call), and
    /// when the last board's last ant has walked, every board ends its iteration and the
    /// stats come back, with the time each board spent over all the calls. Until then
    /// `None`, and nothing of the run has changed: a page spreads a big map's iteration over
    /// frames this way and stays responsive, with the same run as whole steps give. An edit
    /// is taken at the start of a round; an edit applied now ([`Session::apply_edits`]), a
    /// reset or new parameters drop the round under way.
    pub fn step_boards_until(
        &mut self,
        mut clock: impl FnMut() -> f64,
        deadline: f64,
    ) -> Result<Option<Vec<(StepStats, f64)>>, Error> {
        if self.colonies.is_empty() {
            self.reset()?;
        }
        if self.round_ms.is_empty() {
            self.apply_edits()?;
            self.round_ms = vec![0.0; self.colonies.len()];
        }
        let mut walked = true;
        for (c, ms) in self.colonies.iter_mut().zip(&mut self.round_ms) {
            if c.ants_walked() == c.params().ants {
                continue;
            }
            let t0 = clock();
            walked &= c.walk_until(|| clock() >= deadline);
            *ms += clock() - t0;
        }
        if !walked {
            return Ok(None);
        }
        let out: Vec<(StepStats, f64)> = self
            .colonies
            .iter_mut()
            .zip(std::mem::take(&mut self.round_ms))
            .map(|(c, ms)| {
                let t0 = clock();
                let st = c.finish_walk();
                (st, ms + clock() - t0)
            })
            .collect();
        self.record_round(&out);
        Ok(Some(out))
    }

    /// Whether a round is under way: some ants of the next iteration have walked
    /// ([`Session::step_boards_until`]) and the iteration has not ended.
    pub fn round_under_way(&self) -> bool {
        !self.round_ms.is_empty()
    }

    /// The bookkeeping of a round that ended: the last stats, the run log's row, and the
    /// recovery of each board after the last edit.
    fn record_round(&mut self, out: &[(StepStats, f64)]) {
        self.last = out.iter().map(|(st, _)| st.clone()).collect();
        if let Some(log) = &mut self.log {
            if log.rows.len() < self.params.iterations as usize {
                log.rows.push(IterationRow {
                    iteration: out[0].0.iteration,
                    boards: out.iter().map(|(st, _)| BoardStats::from(st)).collect(),
                });
            }
        }
        if let Some(last) = self.edits.last_mut() {
            for (rec, (st, _)) in last.recovery.iter_mut().zip(out) {
                let back = st
                    .best
                    .is_some_and(|b| b.length <= last.optimal * RECOVERY_FACTOR);
                if rec.is_none() && back {
                    *rec = Some(st.iteration - last.iteration);
                }
            }
        }
    }

    /// One iteration of every board; the stats of the last (see [`Session::colony`]).
    pub fn step(&mut self) -> Result<StepStats, Error> {
        Ok(self
            .step_boards()?
            .pop()
            .expect("a session has at least one board"))
    }

    /// `n` iterations (at least one); the stats of the last board's last.
    pub fn step_many(&mut self, n: u32) -> Result<StepStats, Error> {
        let mut last = self.step()?;
        for _ in 1..n {
            last = self.step()?;
        }
        Ok(last)
    }
}

impl Session {
    /// The current run as a report (`runreport`): its first state, its changes, every
    /// iteration's stats and each board's best. Refused without a run, or once the run has
    /// gone past its `iterations` (the report covers those).
    pub fn run_report(&self) -> Result<RunReport, Error> {
        let refuse = |m: &str| Error::Report {
            line: None,
            message: m.to_string(),
        };
        let log = self
            .log
            .as_ref()
            .ok_or_else(|| refuse("no run to report: start one first"))?;
        if self.iteration() as usize != log.rows.len() {
            return Err(refuse(&format!(
                "the run went on past its {} iterations; a report covers a run of at most that many",
                log.rows.len()
            )));
        }
        let g = &self.grid;
        let xy = |i: u32| {
            let (x, y) = g.coords(i);
            [x, y]
        };
        let first = link::decode(&log.start_link).expect("the planner wrote this link");
        Ok(RunReport {
            format: REPORT_FORMAT.to_string(),
            version: REPORT_VERSION,
            generator: format!("jpiaco {}", env!("CARGO_PKG_VERSION")),
            link: log.start_link.clone(),
            width: g.width(),
            height: g.height(),
            start: [first.start.0, first.start.1],
            goal: [first.goal.0, first.goal.1],
            params: params_json(&first.params),
            boards: self.boards.names().iter().map(|n| n.to_string()).collect(),
            optimal: log.optimal,
            events: self
                .edits
                .iter()
                .map(|e| ReportEvent {
                    iteration: e.iteration,
                    freed: e.freed.iter().map(|&i| xy(i)).collect(),
                    blocked: e.blocked.iter().map(|&i| xy(i)).collect(),
                    costs: e
                        .costs
                        .iter()
                        .map(|&(i, c)| {
                            let [x, y] = xy(i);
                            [x, y, c as u32]
                        })
                        .collect(),
                    start: [e.ends.0 .0, e.ends.0 .1],
                    goal: [e.ends.1 .0, e.ends.1 .1],
                    optimal: e.optimal,
                })
                .collect(),
            iterations: log.rows.clone(),
            best: self
                .boards
                .names()
                .iter()
                .zip(&self.colonies)
                .map(|(name, c)| BoardBest {
                    board: name.to_string(),
                    length: c.best_metrics().map(|m| m.length),
                    path: c.best_path().iter().map(|&i| xy(i)).collect(),
                })
                .collect(),
        })
    }

    /// Runs `report`'s run again from its first state, with its changes at their
    /// iterations: the session as it ends, for comparing (`RunReport::first_difference`)
    /// and showing. Boards named other than a session's are refused.
    pub fn replay_report(report: &RunReport) -> Result<Session, Error> {
        let mut p = Session::new(1, 1)?;
        p.load_link(&report.link)?;
        let boards = [Boards::Single, Boards::Comparison]
            .into_iter()
            .chain((0..Boards::Comparison.names().len() as u8).map(Boards::OfComparison))
            .chain(Boards::presets(&report.boards).ok())
            .find(|b| b.names() == report.boards)
            .ok_or_else(|| Error::Report {
                line: None,
                message: format!(
                    "boards {:?}: a session runs [\"{SINGLE_BOARD}\"], [\"aco\", \"jpiaco\"] or variants in the order {:?}",
                    report.boards,
                    variant_names().collect::<Vec<_>>()
                ),
            })?;
        p.set_boards(boards);
        p.reset()?;
        // Each recorded change is taken whole, at the iteration it was made at.
        let mut done = 0;
        for (n, change) in report.events.iter().enumerate() {
            let steps = change.iteration.saturating_sub(done);
            p.run_script(&[], steps).map_err(|e| e.error)?;
            done = done.max(change.iteration);
            p.run_script(&script_of(n, change), 0)
                .map_err(|e| e.error)?;
        }
        let left = (report.iterations.len() as u32).saturating_sub(done);
        p.run_script(&[], left).map_err(|e| e.error)?;
        Ok(p)
    }
}

impl RunReport {
    /// Runs the report again from its first state ([`Session::replay_report`]) and
    /// compares the two: the session as the replay ends, and where the runs first differ
    /// (`None` when the run is reproduced). `jpiaco replay` and the page's "Open run
    /// report" both check a report here.
    pub fn verify(&self) -> Result<(Session, Option<String>), Error> {
        let session = Session::replay_report(self)?;
        let difference = self.first_difference(&session.run_report()?);
        Ok((session, difference))
    }
}

/// Recorded change `n` of a report as change script events, as the page restores a
/// snapshot: free, move the endpoints, block, then the costs, taken before the iteration
/// after the one it was made at. Each event's line is the change's 1-based number.
fn script_of(n: usize, e: &ReportEvent) -> Vec<Event> {
    let event = |change| Event {
        iteration: e.iteration + 1,
        change,
        line: n + 1,
    };
    let freed = e
        .freed
        .iter()
        .map(|&[x, y]| event(Change::Free((x, y), (x, y))));
    let ends = [
        event(Change::Start(e.start[0], e.start[1])),
        event(Change::Goal(e.goal[0], e.goal[1])),
    ];
    let blocked = e
        .blocked
        .iter()
        .map(|&[x, y]| event(Change::Block((x, y), (x, y))));
    let costs = e
        .costs
        .iter()
        .map(|&[x, y, c]| event(Change::Cost((x, y), (x, y), c as u8)));
    freed.chain(ends).chain(blocked).chain(costs).collect()
}

/// An event of a change script that a session refused: its line in the script (none for a
/// failure not tied to one event), and why.
#[derive(Clone, Debug, PartialEq)]
pub struct ScriptError {
    /// The event's 1-based line in the script.
    pub line: Option<usize>,
    /// Why it was refused.
    pub error: Error,
}

impl fmt::Display for ScriptError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "line {l}: {}", self.error),
            None => write!(f, "{}", self.error),
        }
    }
}

impl std::error::Error for ScriptError {}

impl Session {
    /// Runs the current run (started with `reset`) `iterations` more, taking each event
    /// before the iteration it names, as a painter would: a rectangle cell by cell (start
    /// and goal stay free), an endpoint moved (refused on a wall); the boards take one
    /// iteration's changes at once ([`Session::apply_edits`]). An event at `iterations + 1`
    /// comes after the last iteration; a later one is refused before anything runs, as is
    /// a change that leaves the goal unreachable, each naming its line. `jpiaco run`,
    /// `jpiaco dynamic` and a run report's replay all run through here.
    pub fn run_script(&mut self, events: &[Event], iterations: u32) -> Result<(), ScriptError> {
        let first = self.iteration();
        if let Some(e) = events.iter().find(|e| e.iteration > first + iterations + 1) {
            return Err(ScriptError {
                line: Some(e.line),
                error: Error::argument(
                    "events",
                    format!(
                        "iteration {} is after the run's last ({})",
                        e.iteration,
                        first + iterations
                    ),
                ),
            });
        }
        let mut events = events.iter().peekable();
        for k in first + 1..=first + iterations + 1 {
            let mut line = None;
            while let Some(e) = events.next_if(|e| e.iteration <= k) {
                let at = |error| ScriptError {
                    line: Some(e.line),
                    error,
                };
                self.take_event(e).map_err(at)?;
                line = line.or(Some(e.line));
            }
            if let Some(line) = line {
                self.apply_edits().map_err(|error| ScriptError {
                    line: Some(line),
                    error,
                })?;
            }
            if k <= first + iterations {
                self.step_boards()
                    .map_err(|error| ScriptError { line: None, error })?;
            }
        }
        Ok(())
    }

    /// Takes the events of `events` that come before iteration `k` (those naming `k`), as
    /// [`Session::run_script`] takes them; the run takes the changes at its next step.
    /// Returns how many were taken; the first refused one stops, naming its line.
    pub fn take_events_at(&mut self, events: &[Event], k: u32) -> Result<u32, ScriptError> {
        let mut taken = 0;
        for e in events.iter().filter(|e| e.iteration == k) {
            self.take_event(e).map_err(|error| ScriptError {
                line: Some(e.line),
                error,
            })?;
            taken += 1;
        }
        Ok(taken)
    }

    /// One event's change, on the map and endpoints the run takes at its next step.
    fn take_event(&mut self, e: &Event) -> Result<(), Error> {
        e.check_inside(self.grid().width(), self.grid().height())?;
        for (x, y) in e.rectangle().into_iter().flatten() {
            match e.change {
                Change::Block(..) => self.set_cell(x, y, true)?,
                Change::Free(..) => self.set_cell(x, y, false)?,
                Change::Cost(_, _, c) => self.set_cell_cost(x, y, c)?,
                Change::Start(..) | Change::Goal(..) => false,
            };
        }
        match e.change {
            Change::Start(x, y) => self.set_start(x, y),
            Change::Goal(x, y) => self.set_goal(x, y),
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn painting_refuses_endpoints_and_keeps_runs_going() {
        let mut p = Session::new(10, 10).unwrap();
        assert_eq!(p.start(), (0, 0));
        assert_eq!(p.goal(), (9, 9));
        assert!(!p.set_cell(0, 0, true).unwrap());
        assert!(p.set_cell(5, 5, true).unwrap());
        assert!(!p.set_cell(5, 5, true).unwrap());
        assert!(p.set_cell(10, 0, true).is_err());
        p.step().unwrap();
        p.step().unwrap();
        assert_eq!(p.colony().unwrap().iteration(), 2);
        p.set_cell(6, 6, true).unwrap();
        let st = p.step().unwrap();
        assert_eq!(st.iteration, 3, "the run goes on on the changed map");
        assert_eq!(
            p.colony().unwrap().pheromone_f64()[p.grid().index(6, 6) as usize],
            0.0
        );
        // New parameters start a new run.
        p.set_params(Params {
            ants: 7,
            ..Params::default()
        })
        .unwrap();
        assert_eq!(p.step().unwrap().iteration, 1);
    }

    /// Ending a run drops what the views show (pheromone, paths, edits), keeps the map,
    /// and the next step starts a fresh run on it.
    #[test]
    fn an_ended_run_leaves_the_map_alone() {
        let mut p = Session::comparison(10, 10).unwrap();
        p.step_many(5).unwrap();
        p.set_cell(5, 5, true).unwrap();
        p.apply_edits().unwrap();
        assert!(p.colony().is_some() && !p.edits().is_empty());
        p.set_cell(4, 4, true).unwrap();
        p.end_run();
        assert!(p.colony().is_none() && p.edits().is_empty() && p.last_stats().is_empty());
        assert!(
            !p.grid().free(4, 4) && !p.grid().free(5, 5),
            "the map stays"
        );
        let st = p.step().unwrap();
        assert_eq!(st.iteration, 1, "a fresh run");
        let best = p.colony().unwrap().best_path();
        assert!(best.iter().all(|&i| p.grid().free_index(i)));
    }

    /// A map with a wall of random gaps, for the session tests.
    fn comparison_on_noise() -> Session {
        let g = crate::grid::generate::random_obstacles(30, 30, 0.2, 7).unwrap();
        let mut p = Session::comparison(30, 30).unwrap();
        p.load_connected(g);
        p.set_params(Params {
            ants: 12,
            iterations: 60,
            ..Params::default()
        })
        .unwrap();
        p
    }

    #[test]
    fn a_comparison_runs_the_classic_colony_and_jpiaco_as_lone_colonies_would() {
        let mut p = comparison_on_noise();
        assert_eq!(p.boards().names(), ["aco", "jpiaco"]);
        let (s, g) = p.endpoints().unwrap();
        let mut lone: Vec<Colony> = p
            .board_variants()
            .into_iter()
            .map(|v| Colony::new(p.grid().clone(), s, g, v.params).unwrap())
            .collect();
        for _ in 0..15 {
            let both = p.step_boards().unwrap();
            assert_eq!(both.len(), 2);
            for (st, c) in both.iter().zip(&mut lone) {
                assert_eq!(st, &c.step(), "board and lone colony differ");
            }
        }
        let [aco, jp] = p.colonies() else {
            panic!("two boards")
        };
        assert!(aco.params().is_classic());
        assert_eq!(jp.params(), p.params());
        assert_eq!(aco.jps().length, jp.jps().length, "one search for both");
        // Switching one improvement off changes JPIACO only; the classic board stays classic.
        p.set_params(Params {
            turn_heuristic: false,
            ..p.params().clone()
        })
        .unwrap();
        assert!(p.colonies().is_empty(), "new parameters drop the run");
        p.step_boards().unwrap();
        assert!(p.colonies()[0].params().is_classic());
        assert!(!p.colonies()[1].params().turn_heuristic);
        assert!(p.board_index("jpiaco").unwrap() == 1);
        let e = p.board_index("pso").unwrap_err();
        assert_eq!(e.field(), Some("board"));
        assert!(e.to_string().contains("aco, jpiaco"), "{e}");
    }

    /// A variants session runs one board per preset, in preset order, each as a lone
    /// colony with that preset's parameters would.
    #[test]
    fn presets_side_by_side_run_as_lone_colonies_would() {
        let mut p = comparison_on_noise();
        p.set_boards(Boards::presets(&["oracle", "classic", "paper"]).unwrap());
        assert_eq!(p.boards().names(), ["classic", "paper", "oracle"]);
        let (s, g) = p.endpoints().unwrap();
        let mut lone: Vec<Colony> = ["classic", "paper", "oracle"]
            .iter()
            .map(|n| {
                let params = crate::colony::preset(n, p.params()).unwrap();
                Colony::new(p.grid().clone(), s, g, params).unwrap()
            })
            .collect();
        for _ in 0..8 {
            for (st, c) in p.step_boards().unwrap().iter().zip(&mut lone) {
                assert_eq!(st, &c.step());
            }
        }
        // The custom variant is the session's parameters as set, after the presets.
        p.set_params(Params {
            jps_seed: false,
            ..p.params().clone()
        })
        .unwrap();
        p.set_boards(Boards::presets(&["custom", "jpiaco"]).unwrap());
        assert_eq!(p.boards().names(), ["jpiaco", "custom"]);
        let v = p.board_variants();
        assert!(v[0].params.jps_seed && !v[1].params.jps_seed);
        assert_eq!(&v[1].params, p.params());
        let e = Boards::presets(&["classic", "pso"]).unwrap_err();
        assert_eq!(e.field(), Some("boards"));
        assert!(
            e.to_string().contains("classic, paper, jpiaco, oracle"),
            "{e}"
        );
    }

    /// Rounds walked against a deadline (a clock that runs out after every few ants) give
    /// the run that whole steps give, row for row; an edit between rounds is taken at the
    /// next round's start, and an edit applied in the middle of a round drops it.
    #[test]
    fn rounds_walked_in_parts_are_the_rounds_of_whole_steps() {
        let mut whole = comparison_on_noise();
        let mut parts = comparison_on_noise();
        let mut t = 0.0;
        let mut calls = 0;
        for k in 1..=10u32 {
            let a = whole.step_boards().unwrap();
            // Each call of the clock is one ms; a deadline 5 ms on stops after a few ants.
            let b = loop {
                calls += 1;
                let deadline = t + 5.0;
                let mut clock = || {
                    t += 1.0;
                    t
                };
                if let Some(b) = parts.step_boards_until(&mut clock, deadline).unwrap() {
                    break b;
                }
                assert_eq!(
                    parts.iteration(),
                    k - 1,
                    "nothing moves before the round ends"
                );
            };
            let a: Vec<_> = a.into_iter().collect();
            let b: Vec<_> = b.into_iter().map(|(st, _)| st).collect();
            assert_eq!(a, b, "round {k}");
        }
        assert!(calls > 20, "the rounds were cut ({calls} calls)");
        // A round under way, then an edit applied now: the round is dropped, and both runs go
        // on alike on the new map.
        assert!(parts.step_boards_until(|| 1.0, 0.0).unwrap().is_none());
        for p in [&mut whole, &mut parts] {
            p.set_cell(15, 3, !p.grid().free(15, 3)).ok();
            p.apply_edits().unwrap();
        }
        assert_eq!(
            whole.step_boards().unwrap(),
            parts.step_boards().unwrap(),
            "the round under way was dropped"
        );
        assert_eq!(whole.run_report().unwrap(), parts.run_report().unwrap());
    }

    #[test]
    fn an_edit_during_a_comparison_keeps_both_runs_going_on_the_new_map() {
        let mut p = comparison_on_noise();
        for _ in 0..20 {
            p.step_boards().unwrap();
        }
        let before = p.colony().unwrap().jps().length;
        // A wall across the JPIACO best path (start and goal are never blocked).
        let best = p.colony().unwrap().best_path().to_vec();
        let mid = p.grid().coords(best[best.len() / 2]);
        p.paint_line(mid.0, 0, mid.0, 29, true).unwrap();
        p.set_cell(mid.0, 0, false).unwrap();
        let rec = p
            .apply_edits()
            .unwrap()
            .expect("a run took the edit")
            .clone();
        assert_eq!(rec.iteration, 20);
        assert!(rec.optimal > before, "{} vs {before}", rec.optimal);
        assert_eq!(rec.recovery, [None, None]);
        assert!(p.apply_edits().unwrap().is_none(), "nothing new to apply");
        for c in p.colonies() {
            assert_eq!(c.jps().length, rec.optimal);
            assert!(c.best_path().is_empty(), "the best crossed the new wall");
        }
        for _ in 0..40 {
            let both = p.step_boards().unwrap();
            assert!(both.iter().all(|st| st.iteration > 20));
            let grid = p.grid();
            for c in p.colonies() {
                for y in 1..30 {
                    let i = grid.index(mid.0, y) as usize;
                    assert_eq!(c.pheromone_f64()[i], 0.0);
                }
                assert!(c.ant_cells().iter().all(|&i| grid.free_index(i)));
                assert!(c.best_path().iter().all(|&i| grid.free_index(i)));
            }
        }
        assert_eq!(p.iteration(), 60);
        let rec = &p.edits()[0];
        let jp = rec.recovery[1].expect("JPIACO is back within 1% of the new optimum");
        assert!((1..=40).contains(&jp), "{jp}");
        assert!(
            p.colony().unwrap().best_metrics().unwrap().length <= rec.optimal * RECOVERY_FACTOR
        );
    }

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
    fn an_edit_that_cuts_the_goal_off_pauses_the_run_and_loses_nothing() {
        let mut p = Session::new(12, 12).unwrap();
        p.step_many(4).unwrap();
        let best = p.colony().unwrap().best_path().to_vec();
        p.paint_line(6, 0, 6, 11, true).unwrap();
        let e = p.step().unwrap_err();
        assert_eq!(e.kind(), "unreachable", "{e}");
        assert_eq!(
            p.colony().unwrap().iteration(),
            4,
            "nothing ran, nothing was lost"
        );
        assert_eq!(p.colony().unwrap().best_path(), &best[..]);
        // Undo part of the wall: the run goes on from iteration 5.
        p.set_cell(6, 11, false).unwrap();
        assert_eq!(p.step().unwrap().iteration, 5);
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

    #[test]
    fn unreachable_goal_is_reported() {
        let mut p = Session::new(5, 5).unwrap();
        p.paint_line(0, 2, 4, 2, true).unwrap();
        let e = p.step().unwrap_err();
        assert!(e.to_string().contains("unreachable"), "{e}");
        assert!(!p.jps().unwrap().found);
    }
}
