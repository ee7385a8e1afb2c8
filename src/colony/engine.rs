//! One engine for the classic ant colony and JPIACO (docs/algorithm.md), stepped one
//! iteration at a time.
//!
//! The hot loop (one ant step) reads three precomputed tables and allocates nothing:
//! the allowed-move mask of each cell, `tau^alpha` per cell (refreshed once per iteration,
//! since pheromone only changes between iterations), and `eta^beta` per cell and turn.

use crate::colony::params::{
    DeadEnd, Heuristic, Params, MOVE_BUDGET_CAP_PER_CELL, MOVE_BUDGET_FACTOR,
};
use crate::colony::power::pow;
use crate::colony::walk::{
    erase_loops, walk_ant, AntScratch, FieldScore, ProductScore, TableScore, Terrain, Unwatched,
    Watch, TURNS_FIELD, TURNS_NONE, TURNS_OWN, TURN_CLASSES,
};
use crate::error::Error;
pub use crate::error::MAX_COLONY_CELLS;
use crate::grid::clearance::Clearance;
use crate::grid::field::{distance_field_to, turns_to_goal};
use crate::grid::metrics::{validate_path, PathMetrics};
use crate::grid::{euclid, octile, Grid};
use crate::rng::Rng;
use crate::search::fewest_turns::fewest_turn_path;
use crate::search::turn_limited::{within_limit, TurnLimit};
use crate::search::{SearchResult, Searcher};

/// What one iteration reports.
#[derive(Clone, Debug, PartialEq)]
pub struct StepStats {
    /// 1-based number of the iteration just run.
    pub iteration: u32,
    /// Ants of this iteration that reached the goal.
    pub arrived: u32,
    /// Ants of this iteration that stopped short of the goal (dead end or move budget);
    /// `arrived + lost` is the colony size.
    pub lost: u32,
    /// Shortest length among this iteration's arrived ants (`None` when none arrived).
    pub iter_best: Option<f64>,
    /// Mean length of this iteration's arrived ants (`None` when none arrived).
    pub iter_mean: Option<f64>,
    /// Longest length among this iteration's arrived ants (`None` when none arrived).
    pub iter_worst: Option<f64>,
    /// The best path so far (length, turns, turn angles), if any ant has arrived yet.
    pub best: Option<PathMetrics>,
    /// Whether this iteration found a new best path.
    pub improved: bool,
    /// `Pau(k)` used this iteration (0 when reward and punishment is off).
    pub pau: f64,
    /// Smallest pheromone on a free cell after the update.
    pub tau_min: f64,
    /// Largest pheromone on a free cell after the update (the top of the drawn scale).
    pub tau_max: f64,
    /// The iteration in which the best path last improved.
    pub stabilized_at: Option<u32>,
}

/// A colony on one map, from one start to one goal, with one set of parameters.
///
/// ```rust
/// use jpiaco::{grid::generate, Colony, Params};
///
/// let mut grid = generate::random_obstacles(20, 20, 0.25, 3).unwrap();
/// let ((sx, sy), (gx, gy), _) = generate::connect_corners(&mut grid);
/// let (start, goal) = (grid.index(sx, sy), grid.index(gx, gy));
/// let mut colony = Colony::new(grid, start, goal, Params::default()).unwrap();
/// while !colony.finished() {
///     colony.step();
/// }
/// // The best path found is as short as the optimum JPS gave when the colony was built.
/// assert_eq!(colony.best_metrics().unwrap().length, colony.jps().length);
/// ```
pub struct Colony {
    pub(super) grid: Grid,
    pub(super) params: Params,
    pub(super) start: u32,
    pub(super) goal: u32,
    /// The move budget the next iteration's ants get (see `Params::max_steps`).
    pub(super) max_steps: u32,
    /// The budget at iteration 0, and how far it may grow (equal when it is fixed).
    pub(super) initial_max_steps: u32,
    pub(super) max_steps_cap: u32,
    pub(super) max_backtracks: u32,
    pub(super) masks: Vec<u8>,
    /// Mean allowed moves per free cell (the `avg` of the `p_best` bounds).
    pub(super) mean_moves: f64,
    pub(super) offsets: [i64; 8],
    pub(super) jps: SearchResult,
    /// The fewest-turn optimal path, when seeding uses it (else JPS's path is seeded).
    pub(super) seed_path: Option<Vec<u32>>,
    pub(super) seed_cells: Vec<u32>,
    /// Pheromone after the last update: what the ants of the next iteration see.
    pub(super) tau: Vec<f64>,
    /// `tau` already evaporated: the next update deposits onto it. Keeping it lets one pass
    /// per iteration do clamping, `tau^alpha`, the f32 view, the range and evaporation.
    pub(super) base: Vec<f64>,
    pub(super) tau_view: Vec<f32>,
    /// `tau^alpha`, kept only when alpha is not 1 (else the ants read `tau`).
    pub(super) tau_alpha: Vec<f64>,
    /// `tau` and `tau_alpha` as the last iteration's ants saw them, for a replay of those
    /// ants (`crate::colony::explain`). Each update swaps buffers instead of copying, so keeping
    /// them costs memory, not time.
    pub(super) tau_seen: Vec<f64>,
    pub(super) tau_alpha_seen: Vec<f64>,
    pub(super) eta_beta: Vec<f64>,
    pub(super) eta_stride: usize,
    /// `tau^alpha * eta^beta` per cell for the iteration under way, with the paper's
    /// heuristic without turns (the classic colony): an ant then reads one table per
    /// candidate instead of two, the same products. Empty with any other heuristic.
    pub(super) weights: Vec<f64>,
    /// Distance from each cell to the goal that the regret forms read: exact (field
    /// heuristic) or octile (detour heuristic); empty for the paper's form.
    pub(super) field: Vec<f64>,
    /// Fewest turns to the goal per cell and arrival heading (`field::turns_to_goal`;
    /// field and turn heuristics both on, else empty).
    pub(super) turn_field: Vec<u32>,
    pub(super) rng: Rng,
    pub(super) iteration: u32,
    pub(super) best_path: Vec<u32>,
    pub(super) best_metrics: Option<PathMetrics>,
    pub(super) stabilized_at: Option<u32>,
    // Buffers reused across ants and iterations.
    pub(super) ant: AntScratch,
    /// The last iteration's ants (what the views show and a replay walks again).
    pub(super) ants: AntLog,
    /// The move budget the last iteration's ants had: with `tau_seen` and each ant's
    /// random stream, all a replay of one ant needs.
    pub(super) ants_budget: u32,
    /// The ants of an iteration under way ([`Colony::walk_until`]): they walk in parts, so a
    /// page can spread one iteration over frames, and nothing of the colony changes until
    /// the last ant has walked ([`Colony::finish_walk`]).
    pub(super) walking: AntLog,
    /// The random stream after the ants in `walking` (`None`: no iteration is under way).
    pub(super) walk_rng: Option<Rng>,
}

/// The ants of one iteration, flat: ant `a` walked `cells[offsets[a]..offsets[a + 1]]`.
#[derive(Clone, Default)]
pub(super) struct AntLog {
    pub(super) cells: Vec<u32>,
    pub(super) offsets: Vec<u32>,
    pub(super) lengths: Vec<f64>,
    pub(super) arrived: Vec<u8>,
    /// The random stream at each ant's start.
    pub(super) rngs: Vec<Rng>,
}

impl AntLog {
    fn new() -> AntLog {
        AntLog {
            offsets: vec![0],
            ..AntLog::default()
        }
    }

    fn clear(&mut self) {
        self.cells.clear();
        self.offsets.clear();
        self.offsets.push(0);
        self.lengths.clear();
        self.arrived.clear();
        self.rngs.clear();
    }

    /// Ants logged.
    pub(super) fn len(&self) -> usize {
        self.lengths.len()
    }

    pub(super) fn path(&self, a: usize) -> &[u32] {
        &self.cells[self.offsets[a] as usize..self.offsets[a + 1] as usize]
    }
}

/// The path seeding raises when it seeds the fewest-turn optimum (`seedFewestTurns`): the
/// fewest-turn optimum, or under a turn limit the limited optimum's own path, which is
/// already the one with the fewest turns among the shortest.
fn fewest_turn_seed(
    grid: &Grid,
    start: u32,
    goal: u32,
    p: &Params,
    optimum: &SearchResult,
) -> Option<Vec<u32>> {
    if !(p.jps_seed && p.seed_fewest_turns) {
        return None;
    }
    if p.max_turn.is_none() {
        fewest_turn_path(grid, start, goal, p.rule)
    } else {
        optimum.found.then(|| optimum.path.clone())
    }
}

/// For each heading (8: none, at the start) the directions a step may take after it.
fn turn_masks(limit: TurnLimit) -> [u8; 9] {
    std::array::from_fn(|a| {
        (0..8u8)
            .filter(|&d| limit.allows((a < 8).then_some(a as u8), d))
            .fold(0, |m, d| m | 1 << d)
    })
}

impl Colony {
    /// Validates everything, runs JPS once (for seeding and as the optimal reference)
    /// and lays the initial pheromone. Start and goal are cell indices.
    pub fn new(grid: Grid, start: u32, goal: u32, params: Params) -> Result<Colony, Error> {
        params.validate().map_err(Error::Param)?;
        let open = robot_grid(grid, start, goal, &params)?;
        let jps = Searcher::new().optimum(&open, start, goal, params.rule, params.max_turn);
        Colony::on_open(open, start, goal, params, jps)
    }

    /// As [`Colony::new`], with the exact search already run on this map, endpoints and
    /// rule: a session that runs several colonies on one map searches once for all.
    pub fn with_search(
        grid: Grid,
        start: u32,
        goal: u32,
        params: Params,
        jps: SearchResult,
    ) -> Result<Colony, Error> {
        params.validate().map_err(Error::Param)?;
        let open = robot_grid(grid, start, goal, &params)?;
        Colony::on_open(open, start, goal, params, jps)
    }

    /// [`Colony::with_search`] on the map the robot sees already (`robot_grid`'s, or a
    /// session's kept [`crate::grid::clearance::RobotMap`]); its endpoints are checked on it.
    pub(crate) fn on_open(
        grid: Grid,
        start: u32,
        goal: u32,
        params: Params,
        jps: SearchResult,
    ) -> Result<Colony, Error> {
        params.validate().map_err(Error::Param)?;
        if grid.len() > MAX_COLONY_CELLS {
            return Err(Error::TooLarge { cells: grid.len() });
        }
        check_endpoints(&grid, start, goal)?;
        if !jps.found {
            return Err(Error::Unreachable { start, goal });
        }
        let n = grid.len();
        let offsets = std::array::from_fn(|d| grid.offset(d as u8));
        let mut colony = Colony {
            masks: grid.move_masks(params.rule),
            mean_moves: 0.0,
            max_steps: 0,
            initial_max_steps: 0,
            max_steps_cap: 0,
            max_backtracks: params.max_backtracks.unwrap_or(u32::MAX),
            offsets,
            seed_path: fewest_turn_seed(&grid, start, goal, &params, &jps),
            seed_cells: Vec::new(),
            tau: vec![0.0; n],
            tau_view: vec![0.0; n],
            base: vec![0.0; n],
            tau_alpha: if params.alpha == 1.0 {
                Vec::new()
            } else {
                vec![0.0; n]
            },
            tau_seen: vec![0.0; n],
            tau_alpha_seen: if params.alpha == 1.0 {
                Vec::new()
            } else {
                vec![0.0; n]
            },
            eta_beta: Vec::new(),
            eta_stride: 1,
            weights: Vec::new(),
            field: Vec::new(),
            turn_field: Vec::new(),
            rng: Rng::new(params.seed),
            iteration: 0,
            best_path: Vec::new(),
            best_metrics: None,
            stabilized_at: None,
            ant: AntScratch::new(n),
            ants: AntLog::new(),
            ants_budget: 0,
            walking: AntLog::new(),
            walk_rng: None,
            jps,
            grid,
            params,
            start,
            goal,
        };
        colony.set_move_budget();
        colony.mean_moves = mean_moves(&colony.grid, &colony.masks);
        colony.build_heuristic();
        colony.reset();
        Ok(colony)
    }

    /// The move budget from the optimal path and the map (`Params::max_steps`).
    fn set_move_budget(&mut self) {
        let (initial, cap) = match self.params.max_steps {
            Some(fixed) => (fixed, fixed),
            None => {
                let m = &self.jps.metrics;
                let steps = m.straight_steps + m.diagonal_steps;
                let initial = steps
                    .saturating_mul(MOVE_BUDGET_FACTOR)
                    .max(self.grid.width() + self.grid.height());
                let free = self.grid.cells().iter().filter(|&&c| c == 0).count() as u32;
                (
                    initial,
                    initial.max(free.saturating_mul(MOVE_BUDGET_CAP_PER_CELL)),
                )
            }
        };
        self.initial_max_steps = initial;
        self.max_steps_cap = cap;
    }

    /// `eta^beta` for every cell (and, with the turn-aware heuristic, every turn class), or
    /// the distance to the goal the regret forms read.
    fn build_heuristic(&mut self) {
        let p = &self.params;
        let heuristic = p.heuristic();
        self.turn_field = Vec::new();
        self.field = Vec::new();
        self.eta_beta = Vec::new();
        self.eta_stride = 0;
        match heuristic {
            Heuristic::Field | Heuristic::FieldTurns => {
                let dist = distance_field_to(&self.grid, self.goal, p.rule);
                if heuristic == Heuristic::FieldTurns {
                    self.turn_field = turns_to_goal(&self.grid, &dist, self.goal, p.rule);
                }
                self.field = dist.iter().map(|c| c.length()).collect();
            }
            Heuristic::Detour | Heuristic::DetourTurns => {
                let (gx, gy) = self.grid.coords(self.goal);
                self.field = (0..self.grid.len() as u32)
                    .map(|i| {
                        let (x, y) = self.grid.coords(i);
                        octile(x, y, gx, gy)
                    })
                    .collect();
            }
            Heuristic::Distance | Heuristic::DistanceTurns => {
                let stride = if heuristic == Heuristic::DistanceTurns {
                    TURN_CLASSES
                } else {
                    1
                };
                let (gx, gy) = self.grid.coords(self.goal);
                let goal_value = pow(p.eta_goal, p.beta);
                let mut table = vec![0.0; self.grid.len() * stride];
                for i in 0..self.grid.len() as u32 {
                    let (x, y) = self.grid.coords(i);
                    let d = euclid(x, y, gx, gy);
                    for t in 0..stride {
                        table[i as usize * stride + t] = if i == self.goal {
                            goal_value
                        } else {
                            pow(1.0 / (d + p.turn_weight * t as f64), p.beta)
                        };
                    }
                }
                self.eta_beta = table;
                self.eta_stride = stride;
            }
        }
    }

    /// Changes the map (same size) and the endpoints in the middle of a run. The iteration
    /// count, the random stream and the pheromone of cells that stay free go on: a newly
    /// blocked cell loses its pheromone (no ant can step on it), a newly freed one gets the
    /// starting level, the exact search reruns (the new optimum), and a best path that
    /// crosses a wall of the new map, or joins other endpoints, is dropped, so the best is
    /// then the best found on the current map. With `reseed_on_edit` (and `jps_seed`) the
    /// new seed path is raised again, to at least `gau` times the starting level. The move
    /// budget starts again from its first value. On error (an endpoint outside the map or
    /// on a wall, an unreachable goal, another size) nothing changes.
    pub fn edit(&mut self, grid: Grid, start: u32, goal: u32) -> Result<(), Error> {
        self.check_same_size(&grid)?;
        let open = robot_grid(grid, start, goal, &self.params)?;
        let p = &self.params;
        let jps = Searcher::new().optimum(&open, start, goal, p.rule, p.max_turn);
        self.edit_open(open, start, goal, jps)
    }

    fn check_same_size(&self, grid: &Grid) -> Result<(), Error> {
        if (grid.width(), grid.height()) != (self.grid.width(), self.grid.height()) {
            return Err(Error::argument(
                "map",
                format!(
                    "an edit cannot change the map's size ({}x{} to {}x{}): start a new run",
                    self.grid.width(),
                    self.grid.height(),
                    grid.width(),
                    grid.height()
                ),
            ));
        }
        Ok(())
    }

    /// As [`Colony::edit`], with the exact search already run on the new map, endpoints and
    /// this colony's rule (see [`Colony::with_search`]).
    pub fn edit_with_search(
        &mut self,
        grid: Grid,
        start: u32,
        goal: u32,
        jps: SearchResult,
    ) -> Result<(), Error> {
        self.check_same_size(&grid)?;
        let open = robot_grid(grid, start, goal, &self.params)?;
        self.edit_open(open, start, goal, jps)
    }

    /// [`Colony::edit_with_search`] on the map the robot sees already (see
    /// [`Colony::on_open`]).
    pub(crate) fn edit_open(
        &mut self,
        grid: Grid,
        start: u32,
        goal: u32,
        jps: SearchResult,
    ) -> Result<(), Error> {
        let rule = self.params.rule;
        if !jps.found {
            return Err(Error::Unreachable { start, goal });
        }
        let moved = (start, goal) != (self.start, self.goal);
        let old = std::mem::replace(&mut self.grid, grid);
        self.start = start;
        self.goal = goal;
        self.masks = self.grid.move_masks(rule);
        self.mean_moves = mean_moves(&self.grid, &self.masks);
        self.seed_path = fewest_turn_seed(&self.grid, start, goal, &self.params, &jps);
        self.jps = jps;
        self.set_move_budget();
        self.max_steps = self.initial_max_steps;
        self.build_heuristic();
        let tau_base = self.tau_base();
        for i in 0..self.grid.len() {
            match (old.free_index(i as u32), self.grid.free_index(i as u32)) {
                (true, false) => self.set_tau(i, 0.0),
                (false, true) => self.set_tau(i, tau_base),
                _ => {}
            }
        }
        if self.params.jps_seed && self.params.reseed_on_edit {
            self.seed_cells = self.seed_cells_now();
            let seeded = self.seed_level();
            for k in 0..self.seed_cells.len() {
                let c = self.seed_cells[k] as usize;
                self.set_tau(c, self.tau[c].max(seeded));
            }
        }
        let still_a_path = validate_path(&self.grid, &self.best_path, start, goal, rule).is_ok();
        if moved || !still_a_path {
            self.forget_best();
        }
        // The last iteration's ants walked the old map: nothing of them is shown any more.
        self.clear_ants();
        Ok(())
    }

    /// No best path yet (nor an iteration it stabilized at).
    pub(super) fn forget_best(&mut self) {
        self.best_path.clear();
        self.best_metrics = None;
        self.stabilized_at = None;
    }

    /// No ants of a last iteration, and none under way.
    pub(super) fn clear_ants(&mut self) {
        self.ants.clear();
        self.walking.clear();
        self.walk_rng = None;
    }

    /// Runs one iteration: every ant walks, then the pheromone is updated.
    pub fn step(&mut self) -> StepStats {
        self.walk_until(|| false);
        self.finish_walk()
    }

    /// Walks the ants of the next iteration, one after another, until all have walked
    /// (returns true) or `out_of_time` says to stop after an ant (returns false; the next
    /// call goes on from the next ant). At least one ant walks per call. The walk reads the
    /// colony and changes nothing of it, so the ants walk exactly as in [`Colony::step`],
    /// however the iteration is cut; [`Colony::finish_walk`] then updates the pheromone. A
    /// change of map or a reset drops the ants under way.
    pub fn walk_until(&mut self, mut out_of_time: impl FnMut() -> bool) -> bool {
        let mut rng = match self.walk_rng.take() {
            Some(rng) => rng,
            None => {
                self.walking.clear();
                // A new iteration: the weights its ants read, when one table holds them.
                self.weights.clear();
                if self.weighs_by_table() {
                    let tau_alpha = tau_alpha_of(&self.params, &self.tau, &self.tau_alpha);
                    let products = tau_alpha.iter().zip(&self.eta_beta).map(|(t, e)| t * e);
                    self.weights.extend(products);
                }
                self.rng.clone()
            }
        };
        // Out of `self` while the ants walk, so that the walk can borrow the rest.
        let mut ant = std::mem::take(&mut self.ant);
        let mut log = std::mem::take(&mut self.walking);
        let tau_alpha = tau_alpha_of(&self.params, &self.tau, &self.tau_alpha);
        let ants = self.params.ants as usize;
        while log.len() < ants {
            log.rngs.push(rng.clone());
            let length = self.walk(
                &mut ant,
                &mut log.cells,
                &mut rng,
                tau_alpha,
                Some(&self.weights),
                self.max_steps,
                &mut Unwatched,
            );
            log.offsets.push(log.cells.len() as u32);
            log.arrived.push(length.is_some() as u8);
            log.lengths.push(length.unwrap_or(f64::NAN));
            if log.len() < ants && out_of_time() {
                break;
            }
        }
        let done = log.len() == ants;
        self.ant = ant;
        self.walking = log;
        self.walk_rng = Some(rng);
        done
    }

    /// Ants of the iteration under way that have walked (0 when none is under way).
    pub fn ants_walked(&self) -> u32 {
        if self.walk_rng.is_some() {
            self.walking.len() as u32
        } else {
            0
        }
    }

    /// Ends the iteration whose ants [`Colony::walk_until`] walked (walking the rest first):
    /// they become the last iteration's ants, and the pheromone is updated.
    pub fn finish_walk(&mut self) -> StepStats {
        if self.ants_walked() < self.params.ants {
            self.walk_until(|| false);
        }
        self.rng = self.walk_rng.take().expect("walk_until left the stream");
        std::mem::swap(&mut self.ants, &mut self.walking);
        self.ants_budget = self.max_steps;
        self.iteration += 1;
        self.update(self.iteration)
    }

    /// Runs `n` iterations and returns the stats of the last (None when `n` is 0).
    pub fn step_many(&mut self, n: u32) -> Option<StepStats> {
        let mut last = None;
        for _ in 0..n {
            last = Some(self.step());
        }
        last
    }

    /// Whether the ants weigh by the paper's heuristic without turns, whose weight per cell
    /// the colony keeps in one table an iteration (`weights`).
    fn weighs_by_table(&self) -> bool {
        self.params.heuristic() == Heuristic::Distance
    }

    /// One ant from start: appends its cells to `path`, returns its length if it reached
    /// the goal. Picks the scoring rule once, so each rule gets its own loop. `tau_alpha`
    /// and `max_steps` are what the ants of the iteration see, `weights` their products
    /// with `eta^beta` where the colony keeps them ([`Colony::weighs_by_table`]; `None` in a
    /// replay, which multiplies as it goes: the same numbers); `watch` is told every
    /// weighing and choice (a no-op in a run, the explanation in a replay).
    #[allow(clippy::too_many_arguments)]
    fn walk<W: Watch>(
        &self,
        ant: &mut AntScratch,
        path: &mut Vec<u32>,
        rng: &mut Rng,
        tau_alpha: &[f64],
        weights: Option<&[f64]>,
        max_steps: u32,
        watch: &mut W,
    ) -> Option<f64> {
        let p = &self.params;
        let heuristic = p.heuristic();
        let terrain = Terrain {
            masks: &self.masks,
            costs: self.grid.costs().unwrap_or(&[]),
            offsets: self.offsets,
            start: self.start,
            goal: self.goal,
            max_steps,
            max_backtracks: self.max_backtracks,
            backtrack: p.dead_end == DeadEnd::Backtrack,
            after: turn_masks(p.max_turn),
        };
        macro_rules! field {
            ($turns:expr) => {
                FieldScore::<{ $turns }> {
                    tau_alpha,
                    field: &self.field,
                    turn_field: &self.turn_field,
                    costs: self.grid.costs().unwrap_or(&[]),
                    regret_weight: match heuristic {
                        Heuristic::Field | Heuristic::FieldTurns => 1.0,
                        _ => p.detour_weight,
                    },
                    turn_weight: p.turn_weight,
                    beta: p.beta,
                }
            };
        }
        let eta_beta = &self.eta_beta;
        let first = path.len();
        let length = match heuristic {
            Heuristic::FieldTurns => {
                walk_ant(&terrain, &field!(TURNS_FIELD), ant, path, rng, watch)
            }
            Heuristic::Field | Heuristic::Detour => {
                walk_ant(&terrain, &field!(TURNS_NONE), ant, path, rng, watch)
            }
            Heuristic::DetourTurns => walk_ant(&terrain, &field!(TURNS_OWN), ant, path, rng, watch),
            Heuristic::DistanceTurns => {
                let score = TableScore::<TURN_CLASSES> {
                    tau_alpha,
                    eta_beta,
                };
                walk_ant(&terrain, &score, ant, path, rng, watch)
            }
            Heuristic::Distance => match weights {
                Some(weights) if !weights.is_empty() => {
                    let score = ProductScore {
                        weights,
                        tau_alpha,
                        eta_beta,
                    };
                    walk_ant(&terrain, &score, ant, path, rng, watch)
                }
                _ => {
                    let score = TableScore::<1> {
                        tau_alpha,
                        eta_beta,
                    };
                    walk_ant(&terrain, &score, ant, path, rng, watch)
                }
            },
        };
        match length {
            // With cell costs a loop's two ends joined by one move can cost more than the
            // loop (a diagonal into dear terrain): loop erasure runs on uniform maps only.
            Some(_) if p.loop_erasure && self.grid.uniform() => {
                if p.max_turn.is_none() {
                    Some(erase_loops(&terrain, ant, path, first))
                } else {
                    // A joined loop makes a new step, which may turn past the limit: the
                    // ant keeps its loops then.
                    let walked = path[first..].to_vec();
                    let erased = erase_loops(&terrain, ant, path, first);
                    if within_limit(&self.grid, &path[first..], p.max_turn) {
                        Some(erased)
                    } else {
                        path.truncate(first);
                        path.extend_from_slice(&walked);
                        length
                    }
                }
            }
            other => other,
        }
    }

    /// Walks ant `a` of the last iteration again, from the random stream and the pheromone
    /// it had, through the same walk as the colony's, telling `watch` every weighing and
    /// choice. Returns its path and its length if it arrived (exactly what it recorded),
    /// or `None` when the last iteration has no ant `a`.
    pub(crate) fn replay<W: Watch>(
        &self,
        a: usize,
        watch: &mut W,
    ) -> Option<(Vec<u32>, Option<f64>)> {
        let mut rng = self.ants.rngs.get(a)?.clone();
        let tau_alpha = tau_alpha_of(&self.params, &self.tau_seen, &self.tau_alpha_seen);
        let mut ant = AntScratch::new(self.grid.len());
        let mut path = Vec::new();
        let length = self.walk(
            &mut ant,
            &mut path,
            &mut rng,
            tau_alpha,
            None,
            self.ants_budget,
            watch,
        );
        Some((path, length))
    }

    /// The move budget the last iteration's ants had (the budget may have grown since).
    pub fn seen_move_budget(&self) -> u32 {
        self.ants_budget
    }

    pub(super) fn ant_path(&self, a: usize) -> &[u32] {
        self.ants.path(a)
    }

    /// The map the colony runs on (owned: edits need a new colony).
    pub fn grid(&self) -> &Grid {
        &self.grid
    }
    /// The validated parameters the colony was built with.
    pub fn params(&self) -> &Params {
        &self.params
    }
    /// Start cell index.
    pub fn start(&self) -> u32 {
        self.start
    }
    /// Goal cell index.
    pub fn goal(&self) -> u32 {
        self.goal
    }
    /// Iterations run since construction or the last [`Colony::reset`].
    pub fn iteration(&self) -> u32 {
        self.iteration
    }
    /// The moves each ant of the next iteration may make (see `Params::max_steps`).
    pub fn move_budget(&self) -> u32 {
        self.max_steps
    }
    /// Whether the run has done its `K` iterations (it may still be stepped further).
    pub fn finished(&self) -> bool {
        self.iteration >= self.params.iterations
    }
    /// The JPS result (the optimum, and the seeded path unless `seed_fewest_turns`).
    pub fn jps(&self) -> &SearchResult {
        &self.jps
    }
    /// The fewest-turn optimal path, when the colony seeds from it.
    pub fn seed_path(&self) -> Option<&[u32]> {
        self.seed_path.as_deref()
    }
    /// Cells of the best path so far, start to goal (empty until an ant arrives).
    pub fn best_path(&self) -> &[u32] {
        &self.best_path
    }
    /// Length, turns and turn angles of [`Colony::best_path`], if any ant has arrived.
    pub fn best_metrics(&self) -> Option<PathMetrics> {
        self.best_metrics
    }
    /// The iteration in which the best path last improved: how fast the run converged.
    pub fn stabilized_at(&self) -> Option<u32> {
        self.stabilized_at
    }
    /// The last iteration's ant paths, flat; ant `a` is `ant_cells[offsets[a]..offsets[a+1]]`.
    pub fn ant_cells(&self) -> &[u32] {
        &self.ants.cells
    }
    /// Where each ant's path starts in [`Colony::ant_cells`]; one more entry than ants.
    pub fn ant_offsets(&self) -> &[u32] {
        &self.ants.offsets
    }
    /// 1 for each ant of the last iteration that reached the goal, 0 for a lost one.
    pub fn ant_arrived(&self) -> &[u8] {
        &self.ants.arrived
    }
}

/// The map a robot of `p.robot_radius` cells moves its centre on: `grid` with its closed
/// cells blocked and its safety margin (`p.inflation()`) on the costs (`grid` itself for a
/// point with no margin), after checking the endpoints are on the map,
/// free and not closed (each refusal names the endpoint, and the wall that closes it).
/// The map a colony keeps and shows is this one; a caller passes the map as painted.
pub fn robot_grid(grid: Grid, start: u32, goal: u32, p: &Params) -> Result<Grid, Error> {
    check_endpoints(&grid, start, goal)?;
    if !p.robot() {
        return Ok(grid);
    }
    let c = Clearance::with_margin(&grid, p.robot_radius, p.inflation())?;
    c.check_endpoint(&grid, "start", start)?;
    c.check_endpoint(&grid, "goal", goal)?;
    Ok(c.open_grid(&grid))
}

/// Start and goal must be cells of `grid` and free.
fn check_endpoints(grid: &Grid, start: u32, goal: u32) -> Result<(), Error> {
    for (what, c) in [("start", start), ("goal", goal)] {
        if c as usize >= grid.len() {
            return Err(Error::Endpoint {
                which: what,
                message: format!(
                    "{what} cell {} is outside the {}x{} map",
                    c + 1,
                    grid.width(),
                    grid.height()
                ),
            });
        }
        let (x, y) = grid.coords(c);
        grid.check_endpoint(what, x as i64, y as i64)?;
    }
    Ok(())
}

/// Mean number of allowed moves over the free cells of `grid` (0 on a map with none).
fn mean_moves(grid: &Grid, masks: &[u8]) -> f64 {
    let (mut moves, mut free) = (0u64, 0u64);
    for (&m, &c) in masks.iter().zip(grid.cells()) {
        if c == 0 {
            moves += m.count_ones() as u64;
            free += 1;
        }
    }
    moves as f64 / free.max(1) as f64
}

/// What the ants read as `tau^alpha`: `tau` itself when alpha is 1 (no table is kept).
fn tau_alpha_of<'a>(p: &Params, tau: &'a [f64], tau_alpha: &'a [f64]) -> &'a [f64] {
    if p.alpha == 1.0 {
        tau
    } else {
        tau_alpha
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn open_map_converges_to_optimum() {
        let g = Grid::new(10, 10).unwrap();
        let mut c = Colony::new(g, 0, 99, Params::default()).unwrap();
        let s = c.step_many(20).unwrap();
        let best = s.best.unwrap();
        assert!((best.length - 9.0 * crate::grid::SQRT2).abs() < 1e-9);
        assert_eq!(s.iteration, 20);
        assert_eq!(s.arrived + s.lost, 50);
    }

    #[test]
    fn unreachable_and_walls_are_errors() {
        let mut g = Grid::new(5, 5).unwrap();
        for y in 0..5 {
            g.set_blocked(2, y, true);
        }
        let e = Colony::new(g.clone(), 0, 4, Params::default())
            .err()
            .unwrap();
        assert!(matches!(e, Error::Unreachable { .. }));
        assert!(e.to_string().contains("unreachable"));
        let e = Colony::new(g.clone(), 2, 0, Params::default())
            .err()
            .unwrap();
        assert!(matches!(e, Error::Endpoint { which: "start", .. }), "{e}");
        let e = Colony::new(g, 0, 99, Params::default()).err().unwrap();
        assert!(e.to_string().contains("outside"), "{e}");
    }

    #[test]
    fn start_equal_to_goal_is_trivial() {
        let g = Grid::new(3, 3).unwrap();
        let mut c = Colony::new(g, 4, 4, Params::default()).unwrap();
        let s = c.step();
        assert_eq!(s.arrived, 50);
        assert_eq!(s.best.unwrap().length, 0.0);
        assert!(s.tau_max.is_finite());
    }
}
