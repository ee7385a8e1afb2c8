//! One engine for the classic ant colony and JPIACO (docs/algorithm.md), stepped one
//! iteration at a time.
//!
//! The hot loop (one ant step) reads three precomputed tables and allocates nothing:
//! the allowed-move mask of each cell, `tau^alpha` per cell (refreshed once per iteration,
//! since pheromone only changes between iterations), and `eta^beta` per cell and turn.

use crate::colony::params::{
    DeadEnd, Params, SeedMode, MOVE_BUDGET_CAP_PER_CELL, MOVE_BUDGET_FACTOR, MOVE_BUDGET_GROWTH,
};
use crate::colony::power::pow;
use crate::error::Error;
pub use crate::error::MAX_COLONY_CELLS;
use crate::grid::field::{distance_field_to, turns_to_goal};
use crate::grid::metrics::{
    length_of_counts, path_metrics, turning_points, validate_path, PathMetrics,
};
use crate::grid::{euclid, is_diagonal, octile, step_cost, turn_units, Grid};
use crate::rng::Rng;
use crate::search::fewest_turns::fewest_turn_path;
use crate::search::{SearchResult, Searcher};

/// A new best path must be shorter by more than this to count as an improvement,
/// so paths equal up to rounding do not move "stabilized at".
pub const IMPROVEMENT_EPS: f64 = 1e-9;

/// Deposits and bounds divide by a length no smaller than one step, so the degenerate
/// run with start = goal (length 0) stays finite.
pub const MIN_DEPOSIT_LENGTH: f64 = 1.0;

/// Max-Min's `tau_max / tau_min`, per cell of the map's longer side: the span grows with
/// the map, as the paths that must stay likely grow longer.
pub const MAX_MIN_SPAN_PER_SIDE: f64 = 2.0;

/// The least mean number of moves per cell the `p_best` bounds use: a path has at least
/// one way on and one back, and `avg - 1` divides.
const MIN_MEAN_MOVES: f64 = 2.0;

/// Heading changes a step can make, in units of 45 degrees: 0, 45, 90, 135 and 180 degrees.
const TURN_CLASSES: usize = 5;

/// The turn term of the regret forms (`FieldScore`): none, the step's own turn, or its own
/// turn plus the fewest turns left after it (the turn field, an exact search: oracle only).
const TURNS_NONE: u8 = 0;
const TURNS_OWN: u8 = 1;
const TURNS_FIELD: u8 = 2;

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
    grid: Grid,
    params: Params,
    start: u32,
    goal: u32,
    /// The move budget the next iteration's ants get (see `Params::max_steps`).
    max_steps: u32,
    /// The budget at iteration 0, and how far it may grow (equal when it is fixed).
    initial_max_steps: u32,
    max_steps_cap: u32,
    max_backtracks: u32,
    masks: Vec<u8>,
    /// Mean allowed moves per free cell (the `avg` of the `p_best` bounds).
    mean_moves: f64,
    offsets: [i64; 8],
    jps: SearchResult,
    /// The fewest-turn optimal path, when seeding uses it (else JPS's path is seeded).
    seed_path: Option<Vec<u32>>,
    seed_cells: Vec<u32>,
    /// Pheromone after the last update: what the ants of the next iteration see.
    tau: Vec<f64>,
    /// `tau` already evaporated: the next update deposits onto it. Keeping it lets one pass
    /// per iteration do clamping, `tau^alpha`, the f32 view, the range and evaporation.
    base: Vec<f64>,
    tau_view: Vec<f32>,
    /// `tau^alpha`, kept only when alpha is not 1 (else the ants read `tau`).
    tau_alpha: Vec<f64>,
    /// `tau` and `tau_alpha` as the last iteration's ants saw them, for a replay of those
    /// ants (`crate::colony::explain`). Each update swaps buffers instead of copying, so keeping
    /// them costs memory, not time.
    tau_seen: Vec<f64>,
    tau_alpha_seen: Vec<f64>,
    eta_beta: Vec<f64>,
    eta_stride: usize,
    /// `tau^alpha * eta^beta` per cell for the iteration under way, with the paper's
    /// heuristic without turns (the classic colony): an ant then reads one table per
    /// candidate instead of two, the same products. Empty with any other heuristic.
    weights: Vec<f64>,
    /// Distance from each cell to the goal that the regret forms read: exact (field
    /// heuristic) or octile (detour heuristic); empty for the paper's form.
    field: Vec<f64>,
    /// Fewest turns to the goal per cell and arrival heading (`field::turns_to_goal`;
    /// field and turn heuristics both on, else empty).
    turn_field: Vec<u32>,
    rng: Rng,
    iteration: u32,
    best_path: Vec<u32>,
    best_metrics: Option<PathMetrics>,
    stabilized_at: Option<u32>,
    // Buffers reused across ants and iterations.
    ant: AntScratch,
    /// The last iteration's ants (what the views show and a replay walks again).
    ants: AntLog,
    /// The move budget the last iteration's ants had: with `tau_seen` and each ant's
    /// random stream, all a replay of one ant needs.
    ants_budget: u32,
    /// The ants of an iteration under way ([`Colony::walk_until`]): they walk in parts, so a
    /// page can spread one iteration over frames, and nothing of the colony changes until
    /// the last ant has walked ([`Colony::finish_walk`]).
    walking: AntLog,
    /// The random stream after the ants in `walking` (`None`: no iteration is under way).
    walk_rng: Option<Rng>,
}

/// The ants of one iteration, flat: ant `a` walked `cells[offsets[a]..offsets[a + 1]]`.
#[derive(Clone, Default)]
struct AntLog {
    cells: Vec<u32>,
    offsets: Vec<u32>,
    lengths: Vec<f64>,
    arrived: Vec<u8>,
    /// The random stream at each ant's start.
    rngs: Vec<Rng>,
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
    fn len(&self) -> usize {
        self.lengths.len()
    }

    fn path(&self, a: usize) -> &[u32] {
        &self.cells[self.offsets[a] as usize..self.offsets[a + 1] as usize]
    }
}

impl Colony {
    /// Validates everything, runs JPS once (for seeding and as the optimal reference)
    /// and lays the initial pheromone. Start and goal are cell indices.
    pub fn new(grid: Grid, start: u32, goal: u32, params: Params) -> Result<Colony, Error> {
        params.validate().map_err(Error::Param)?;
        check_endpoints(&grid, start, goal)?;
        let jps = Searcher::new().jps(&grid, start, goal, params.rule);
        Colony::with_search(grid, start, goal, params, jps)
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
            seed_path: (params.jps_seed && params.seed_fewest_turns)
                .then(|| fewest_turn_path(&grid, start, goal, params.rule))
                .flatten(),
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

    /// `eta^beta` for every cell (and, with the turn-aware heuristic, every turn class).
    fn build_heuristic(&mut self) {
        let p = &self.params;
        if p.field_heuristic {
            let dist = distance_field_to(&self.grid, self.goal, p.rule);
            if p.turn_heuristic {
                self.turn_field = turns_to_goal(&self.grid, &dist, self.goal, p.rule);
            }
            self.field = dist.iter().map(|c| c.length()).collect();
            self.eta_beta = Vec::new();
            self.eta_stride = 0;
            return;
        }
        self.turn_field = Vec::new();
        if p.detour_heuristic {
            let (gx, gy) = self.grid.coords(self.goal);
            self.field = (0..self.grid.len() as u32)
                .map(|i| {
                    let (x, y) = self.grid.coords(i);
                    octile(x, y, gx, gy)
                })
                .collect();
            self.eta_beta = Vec::new();
            self.eta_stride = 0;
            return;
        }
        self.field = Vec::new();
        let stride = if p.turn_heuristic { TURN_CLASSES } else { 1 };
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

    /// Back to iteration 0: fresh random stream, fresh (seeded) pheromone, no best path.
    pub fn reset(&mut self) {
        let p = &self.params;
        self.rng = Rng::new(p.seed);
        self.iteration = 0;
        self.max_steps = self.initial_max_steps;
        self.forget_best();
        self.clear_ants();
        let tau_base = self.tau_base();
        for (i, t) in self.base.iter_mut().enumerate() {
            *t = if self.grid.free_index(i as u32) {
                tau_base
            } else {
                0.0
            };
        }
        self.seed_cells = self.seed_cells_now();
        let seeded = self.seed_level();
        for &c in &self.seed_cells {
            self.base[c as usize] = seeded;
        }
        self.settle(None);
    }

    /// The pheromone a free cell starts with: under Max-Min with seeding, `tau_min` of the
    /// optimum when seeding at the bounds, else its `tau_max`; without them `tau0`.
    fn tau_base(&self) -> f64 {
        let p = &self.params;
        match (p.jps_seed && p.max_min, p.seed_at_bounds) {
            (true, true) => self.bounds_for(&self.jps.metrics).0,
            (true, false) => tau_max_for(p, self.jps.length),
            (false, _) => p.tau0,
        }
    }

    /// The pheromone JPS seeding lays on a seed cell: `tau_max` of the optimum when
    /// seeding at the Max-Min bounds, else `gau` times the base.
    fn seed_level(&self) -> f64 {
        let p = &self.params;
        if p.jps_seed && p.max_min && p.seed_at_bounds {
            self.bounds_for(&self.jps.metrics).1
        } else {
            p.gau * self.tau_base()
        }
    }

    /// The Max-Min bounds `(tau_min, tau_max)` for a best path of `m`'s length and steps.
    /// With `p_best_bounds`, Stutzle and Hoos's `tau_min = tau_max (1 - p_dec) / ((avg - 1)
    /// p_dec)`, `p_dec = p_best^(1 / steps)`: an ant with `avg` choices a step picks the best
    /// one with `p_dec`, so the whole path with `p_best`; the span grows with the path.
    fn bounds_for(&self, m: &PathMetrics) -> (f64, f64) {
        let p = &self.params;
        let hi = tau_max_for(p, m.length);
        if !p.p_best_bounds {
            let side = self.grid.width().max(self.grid.height());
            return (hi / (MAX_MIN_SPAN_PER_SIDE * side as f64), hi);
        }
        let steps = (m.straight_steps + m.diagonal_steps).max(1);
        let p_dec = pow(p.p_best, 1.0 / steps as f64);
        let avg = self.mean_moves.max(MIN_MEAN_MOVES);
        (hi * (1.0 - p_dec) / ((avg - 1.0) * p_dec), hi)
    }

    /// The cells JPS seeding raises on the current map (none without seeding).
    fn seed_cells_now(&self) -> Vec<u32> {
        let p = &self.params;
        if !p.jps_seed {
            return Vec::new();
        }
        let path = self.seed_path.as_deref().unwrap_or(&self.jps.path);
        match p.seed_mode {
            SeedMode::JumpPoints => turning_points(&self.grid, path),
            SeedMode::Path => path.to_vec(),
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
        check_endpoints(&grid, start, goal)?;
        let jps = Searcher::new().jps(&grid, start, goal, self.params.rule);
        self.edit_with_search(grid, start, goal, jps)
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
        check_endpoints(&grid, start, goal)?;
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
        self.jps = jps;
        let p = &self.params;
        self.seed_path = (p.jps_seed && p.seed_fewest_turns)
            .then(|| fewest_turn_path(&self.grid, start, goal, rule))
            .flatten();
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
    fn forget_best(&mut self) {
        self.best_path.clear();
        self.best_metrics = None;
        self.stabilized_at = None;
    }

    /// No ants of a last iteration, and none under way.
    fn clear_ants(&mut self) {
        self.ants.clear();
        self.walking.clear();
        self.walk_rng = None;
    }

    /// Sets the pheromone of cell `i` as the next iteration's ants see it (and its
    /// evaporated copy, which the next update deposits onto).
    fn set_tau(&mut self, i: usize, t: f64) {
        self.tau[i] = t;
        self.tau_view[i] = t as f32;
        self.base[i] = t * (1.0 - self.params.rho);
        if self.params.alpha != 1.0 {
            self.tau_alpha[i] = pow(t, self.params.alpha);
        }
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
        let p = &self.params;
        !p.field_heuristic && !p.detour_heuristic && !p.turn_heuristic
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
        let terrain = Terrain {
            masks: &self.masks,
            costs: self.grid.costs().unwrap_or(&[]),
            offsets: self.offsets,
            start: self.start,
            goal: self.goal,
            max_steps,
            max_backtracks: self.max_backtracks,
            backtrack: p.dead_end == DeadEnd::Backtrack,
        };
        macro_rules! field {
            ($turns:expr) => {
                FieldScore::<{ $turns }> {
                    tau_alpha,
                    field: &self.field,
                    turn_field: &self.turn_field,
                    costs: self.grid.costs().unwrap_or(&[]),
                    regret_weight: if p.field_heuristic {
                        1.0
                    } else {
                        p.detour_weight
                    },
                    turn_weight: p.turn_weight,
                    beta: p.beta,
                }
            };
        }
        let eta_beta = &self.eta_beta;
        let first = path.len();
        let length = match (p.field_heuristic, p.detour_heuristic, p.turn_heuristic) {
            (true, _, true) => walk_ant(&terrain, &field!(TURNS_FIELD), ant, path, rng, watch),
            (true, _, false) | (false, true, false) => {
                walk_ant(&terrain, &field!(TURNS_NONE), ant, path, rng, watch)
            }
            (false, true, true) => walk_ant(&terrain, &field!(TURNS_OWN), ant, path, rng, watch),
            (false, false, true) => {
                let score = TableScore::<TURN_CLASSES> {
                    tau_alpha,
                    eta_beta,
                };
                walk_ant(&terrain, &score, ant, path, rng, watch)
            }
            (false, false, false) => match weights {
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
                Some(erase_loops(&terrain, ant, path, first))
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

    /// The pheromone the last iteration's ants saw (what [`Colony::pheromone_f64`] was
    /// before that iteration's update).
    pub fn seen_pheromone(&self) -> &[f64] {
        &self.tau_seen
    }

    /// The move budget the last iteration's ants had (the budget may have grown since).
    pub fn seen_move_budget(&self) -> u32 {
        self.ants_budget
    }

    /// The global update, reward and punishment, Max-Min bounds, and the stats.
    fn update(&mut self, k: u32) -> StepStats {
        let p = &self.params;
        // `base` is the pheromone already evaporated (see `settle`).
        let mut arrived = 0u32;
        let mut sum = 0.0;
        let mut best_ant: Option<usize> = None;
        // Turns of `best_ant`, once a tie has asked for them.
        let mut best_turns: Option<u32> = None;
        let mut worst_ant: Option<usize> = None;
        for a in 0..self.ants.len() {
            if self.ants.arrived[a] == 0 {
                continue;
            }
            let len = self.ants.lengths[a];
            arrived += 1;
            sum += len;
            let better = match best_ant {
                None => true,
                Some(b) if len < self.ants.lengths[b] => {
                    best_turns = None;
                    true
                }
                Some(b) if p.turn_tie_break && len == self.ants.lengths[b] => {
                    let bt = *best_turns.get_or_insert_with(|| self.ant_turns(b));
                    let at = self.ant_turns(a);
                    best_turns = Some(at.min(bt));
                    at < bt
                }
                Some(_) => false,
            };
            if better {
                best_ant = Some(a);
            }
            if worst_ant.is_none_or(|w| len > self.ants.lengths[w]) {
                worst_ant = Some(a);
            }
            if p.elite_deposit {
                continue;
            }
            let deposit = p.q / len.max(MIN_DEPOSIT_LENGTH);
            for &c in self.ants.path(a) {
                self.base[c as usize] += deposit;
            }
        }

        let mut improved = false;
        if let Some(b) = best_ant {
            let len = self.ants.lengths[b];
            let metrics = path_metrics(&self.grid, self.ant_path(b));
            let better = self.best_metrics.is_none_or(|m| {
                len < m.length - IMPROVEMENT_EPS
                    || (p.turn_tie_break
                        && len <= m.length + IMPROVEMENT_EPS
                        && metrics.turns < m.turns)
            });
            if better {
                let path = self.ant_path(b).to_vec();
                self.best_metrics = Some(metrics);
                self.best_path = path;
                self.stabilized_at = Some(k);
                improved = true;
            }
        }

        let p = &self.params;
        if let (true, Some(b)) = (p.elite_deposit, best_ant) {
            // The Max-Min ant system's rule: only the iteration's best ant and the best
            // path so far lay pheromone, so the field keeps a shape when every ant arrives.
            let ib = p.q / self.ants.lengths[b].max(MIN_DEPOSIT_LENGTH);
            for &c in self.ants.path(b) {
                self.base[c as usize] += ib;
            }
            if let Some(m) = self.best_metrics {
                let gb = p.q / m.length.max(MIN_DEPOSIT_LENGTH);
                for &c in &self.best_path {
                    self.base[c as usize] += gb;
                }
            }
        }
        let pau = if p.reward_punish { p.pau(k) } else { 0.0 };
        if let (true, Some(b), Some(w)) = (p.reward_punish, best_ant, worst_ant) {
            let reward = pau * p.q / self.ants.lengths[b].max(MIN_DEPOSIT_LENGTH);
            let punish = pau * p.q / self.ants.lengths[w].max(MIN_DEPOSIT_LENGTH);
            // Mark the best path with a fresh visit stamp to test "not on the best path".
            let mark = self.ant.fresh_stamp();
            for &c in self.ants.path(b) {
                self.base[c as usize] += reward;
                self.ant.visited[c as usize] = mark;
            }
            if w != b {
                for &c in self.ants.path(w) {
                    if self.ant.visited[c as usize] != mark {
                        let t = &mut self.base[c as usize];
                        *t = (*t - punish).max(0.0);
                    }
                }
            }
        }

        let bounds = match (p.max_min, self.best_metrics) {
            (true, Some(m)) => Some(self.bounds_for(&m)),
            _ => None,
        };
        let (tau_min, tau_max) = self.settle(bounds);

        if self.best_metrics.is_none() {
            self.max_steps = self
                .max_steps
                .saturating_mul(MOVE_BUDGET_GROWTH)
                .min(self.max_steps_cap);
        }
        let lost = self.params.ants - arrived;
        StepStats {
            iteration: k,
            arrived,
            lost,
            iter_best: best_ant.map(|b| self.ants.lengths[b]),
            iter_mean: (arrived > 0).then(|| sum / arrived as f64),
            iter_worst: worst_ant.map(|w| self.ants.lengths[w]),
            best: self.best_metrics,
            improved,
            pau,
            tau_min,
            tau_max,
            stabilized_at: self.stabilized_at,
        }
    }

    /// The one pass over all cells per iteration: clamps free cells to `bounds` (Max-Min),
    /// publishes the result as `tau` (with `tau^alpha` and the f32 view), evaporates it into
    /// `base` for the next update, and returns the range over free cells.
    fn settle(&mut self, bounds: Option<(f64, f64)>) -> (f64, f64) {
        let evaporation = 1.0 - self.params.rho;
        let alpha = self.params.alpha;
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        // What the ants saw stays for a replay; the loop below overwrites every cell.
        std::mem::swap(&mut self.tau, &mut self.tau_seen);
        std::mem::swap(&mut self.tau_alpha, &mut self.tau_alpha_seen);
        // Without bounds the clamp is to (-inf, inf): a no-op, so one loop serves both.
        let (min, max) = bounds.unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
        let cells = self.grid.cells();
        let lanes = self
            .tau
            .iter_mut()
            .zip(self.tau_view.iter_mut())
            .zip(self.base.iter_mut())
            .zip(cells);
        for (((tau, view), base), &cell) in lanes {
            // Selects, not branches, so the loop vectorizes. Walls hold 0 and stay 0.
            let mut t = *base;
            t = if t < min { min } else { t };
            t = if t > max { max } else { t };
            t = if cell == 0 { t } else { 0.0 };
            *tau = t;
            *view = t as f32;
            *base = t * evaporation;
        }
        // The range over free cells, in a second pass that keeps the first one vectorizable.
        for (&t, &cell) in self.tau.iter().zip(cells) {
            let free = cell == 0;
            lo = if free && t < lo { t } else { lo };
            hi = if free && t > hi { t } else { hi };
        }
        if alpha != 1.0 {
            for (ta, &t) in self.tau_alpha.iter_mut().zip(&self.tau) {
                *ta = pow(t, alpha);
            }
        }
        (lo, hi)
    }

    /// Turns of ant `a`'s path (only asked for on ties, so not kept per ant).
    fn ant_turns(&self, a: usize) -> u32 {
        path_metrics(&self.grid, self.ant_path(a)).turns
    }

    fn ant_path(&self, a: usize) -> &[u32] {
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
    /// The cells whose initial pheromone was raised by `gau` (empty without JPS seeding),
    /// so a view can mark what the colony started from.
    pub fn seed_cells(&self) -> &[u32] {
        &self.seed_cells
    }
    /// Pheromone per cell (0 on walls), as f32 for drawing.
    pub fn pheromone(&self) -> &[f32] {
        &self.tau_view
    }
    /// Pheromone per cell at full precision.
    pub fn pheromone_f64(&self) -> &[f64] {
        &self.tau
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

/// What every ant of an iteration shares: the moves the map allows and the walk's limits.
struct Terrain<'a> {
    masks: &'a [u8],
    /// The cells' costs, empty on a uniform map.
    costs: &'a [u8],
    offsets: [i64; 8],
    start: u32,
    goal: u32,
    max_steps: u32,
    max_backtracks: u32,
    backtrack: bool,
}

/// An ant's scratch, reused by every ant: visit stamps (a cell is taboo while it holds
/// the current stamp, so nothing is cleared between ants) and the headings walked so far.
#[derive(Default)]
struct AntScratch {
    visited: Vec<u32>,
    stamp: u32,
    dirs: Vec<u8>,
    /// Where each cell stands in the path loop erasure is building (valid while the cell
    /// holds that pass's stamp).
    pos: Vec<u32>,
}

impl AntScratch {
    fn new(cells: usize) -> AntScratch {
        AntScratch {
            visited: vec![0; cells],
            stamp: 0,
            dirs: Vec::new(),
            pos: vec![0; cells],
        }
    }

    /// A stamp no cell holds yet.
    fn fresh_stamp(&mut self) -> u32 {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.visited.fill(0);
            self.stamp = 1;
        }
        self.stamp
    }
}

/// The factors of one candidate's weight `tau^alpha * eta^beta`, as the walk computed
/// them (a replay reports them; the colony's run multiplies them and drops them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Factors {
    /// `tau_j^alpha`.
    pub tau_alpha: f64,
    /// `eta_ij^beta`.
    pub eta_beta: f64,
    /// The turn term inside `eta` (turn-aware heuristic only): with the distance
    /// heuristic the heading change `theta_ij / 45deg`, with the field heuristic the
    /// extra turns `extra_ij`.
    pub turn: Option<u32>,
    /// `regret_ij` (field heuristic only).
    pub regret: Option<f64>,
}

/// What a roulette-wheel spin drew.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Spin {
    /// The candidate chosen.
    pub pick: usize,
    /// The point on the wheel: `r * total` (`r * n` when the choice was uniform).
    pub target: f64,
    /// Every weight was zero (or the total not finite), so each candidate had `1 / n`.
    pub uniform: bool,
}

/// A roulette choice as the walk made it: the candidates (cells reached by headings
/// `dirs`), their weights summing to `total`, the random number `r` and what it drew.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Choice<'a> {
    pub cells: &'a [u32],
    pub dirs: &'a [u8],
    pub weights: &'a [f64],
    pub total: f64,
    pub r: f64,
    pub spin: Spin,
}

/// Where an ant stands when it moves or stops.
#[derive(Clone, Copy, Debug)]
pub(crate) struct At<'a> {
    /// The cell it is on.
    pub cell: u32,
    /// The heading it entered the cell by (`None` at the start).
    pub heading: Option<u8>,
    /// Back steps made so far.
    pub back_steps: u32,
    /// Its path so far, start to `cell`.
    pub path: &'a [u32],
}

/// How an ant's walk ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Outcome {
    /// It reached the goal.
    Arrived,
    /// Its move budget ran out before the goal.
    OutOfMoves,
    /// A dead end it does not step back from.
    DeadEnd(DeadEndCause),
}

/// Why an ant at a dead end died rather than stepped back.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeadEndCause {
    /// The dead-end policy is `die`.
    Policy,
    /// It has made its `max_backtracks` back steps.
    BacktrackLimit,
    /// It is back at the start: there is no cell to step back to.
    AtStart,
}

/// Told what an ant does, move by move. Every method is a no-op by default, so the
/// colony's run ([`Unwatched`]) compiles to the walk alone.
pub(crate) trait Watch {
    /// Candidate `c` of the coming choice weighs `factors()` (worked out only for a watch
    /// that asks: the colony's run never reads them).
    #[inline(always)]
    fn weighed(&mut self, _c: usize, _factors: impl FnOnce() -> Factors) {}
    /// The ant at `at` made `choice`.
    #[inline(always)]
    fn chose(&mut self, _at: &At, _choice: &Choice) {}
    /// The ant at the dead end `at` stepped back to `to`.
    #[inline(always)]
    fn backtracked(&mut self, _at: &At, _to: u32) {}
    /// The ant's walk ended at `at`.
    #[inline(always)]
    fn ended(&mut self, _at: &At, _end: Outcome) {}
}

/// The colony's own run: nobody watches.
pub(crate) struct Unwatched;

impl Watch for Unwatched {}

/// How an ant weighs the steps open to it: `tau^alpha * eta^beta` per candidate.
trait Score {
    /// Writes the weight of each candidate (cell `cells[c]`, reached by heading `dirs[c]`)
    /// from `cur`, which the ant entered by heading `last`, tells `watch` its factors, and
    /// returns their sum.
    fn weigh<W: Watch>(
        &self,
        cur: u32,
        last: Option<u8>,
        cells: &[u32],
        dirs: &[u8],
        weights: &mut [f64],
        watch: &mut W,
    ) -> f64;
}

/// The paper's heuristic from a table: `eta^beta` per cell, and per turn class when
/// `STRIDE` is `TURN_CLASSES` (the turn-aware heuristic), else per cell only.
struct TableScore<'a, const STRIDE: usize> {
    tau_alpha: &'a [f64],
    eta_beta: &'a [f64],
}

impl<const STRIDE: usize> Score for TableScore<'_, STRIDE> {
    #[inline]
    fn weigh<W: Watch>(
        &self,
        _: u32,
        last: Option<u8>,
        cells: &[u32],
        dirs: &[u8],
        weights: &mut [f64],
        watch: &mut W,
    ) -> f64 {
        let mut total = 0.0;
        for (c, ((&j, &d), w)) in cells.iter().zip(dirs).zip(weights.iter_mut()).enumerate() {
            let t = match last {
                Some(l) if STRIDE > 1 => turn_units(l, d) as usize,
                _ => 0,
            };
            let tau_alpha = self.tau_alpha[j as usize];
            let eta_beta = self.eta_beta[j as usize * STRIDE + t];
            *w = tau_alpha * eta_beta;
            total += *w;
            let turn = (STRIDE > 1).then_some(t as u32);
            watch.weighed(c, || Factors {
                tau_alpha,
                eta_beta,
                turn,
                regret: None,
            });
        }
        total
    }
}

/// The paper's heuristic without turns from the colony's table of products
/// `tau^alpha * eta^beta` ([`Colony::walk_until`] fills it once an iteration): one read per
/// candidate. The factors are read apart only for a watch that asks for them.
struct ProductScore<'a> {
    weights: &'a [f64],
    tau_alpha: &'a [f64],
    eta_beta: &'a [f64],
}

impl Score for ProductScore<'_> {
    #[inline]
    fn weigh<W: Watch>(
        &self,
        _: u32,
        _: Option<u8>,
        cells: &[u32],
        _: &[u8],
        weights: &mut [f64],
        watch: &mut W,
    ) -> f64 {
        let mut total = 0.0;
        for (c, (&j, w)) in cells.iter().zip(weights.iter_mut()).enumerate() {
            *w = self.weights[j as usize];
            total += *w;
            watch.weighed(c, || Factors {
                tau_alpha: self.tau_alpha[j as usize],
                eta_beta: self.eta_beta[j as usize],
                turn: None,
                regret: None,
            });
        }
        total
    }
}

/// The field heuristic: `eta = 1 / (1 + regret + turn_weight * extra_turns)`, where regret
/// is the distance a step gives away against the best step from `cur` (0 on an optimal
/// move) and, when `TURNS`, extra_turns the turns it leaves beyond the candidate leaving
/// the fewest (its own turn plus the fewest after it, from the turn field).
struct FieldScore<'a, const TURNS: u8> {
    tau_alpha: &'a [f64],
    field: &'a [f64],
    turn_field: &'a [u32],
    /// The cells' costs (a step's cost is its length times the entered cell's), empty on a
    /// uniform map.
    costs: &'a [u8],
    regret_weight: f64,
    turn_weight: f64,
    beta: f64,
}

impl<const TURNS: u8> Score for FieldScore<'_, TURNS> {
    #[inline]
    fn weigh<W: Watch>(
        &self,
        cur: u32,
        last: Option<u8>,
        cells: &[u32],
        dirs: &[u8],
        weights: &mut [f64],
        watch: &mut W,
    ) -> f64 {
        let mut turns = [0u32; 8];
        let mut fewest = u32::MAX;
        if TURNS != TURNS_NONE {
            for ((&j, &d), t) in cells.iter().zip(dirs).zip(turns.iter_mut()) {
                let own = last.is_some_and(|l| l != d) as u32;
                *t = if TURNS == TURNS_FIELD {
                    own.saturating_add(self.turn_field[j as usize * 8 + d as usize])
                } else {
                    own
                };
                fewest = fewest.min(*t);
            }
        }
        let here = self.field[cur as usize];
        let mut total = 0.0;
        let lanes = cells.iter().zip(dirs).zip(weights.iter_mut()).zip(&turns);
        for (c, (((&j, &d), w), &t)) in lanes.enumerate() {
            let step = if self.costs.is_empty() {
                step_cost(d)
            } else {
                step_cost(d) * self.costs[j as usize] as f64
            };
            let regret = (step + self.field[j as usize] - here).max(0.0);
            let mut cost = 1.0 + self.regret_weight * regret;
            let extra = t.saturating_sub(fewest);
            if TURNS != TURNS_NONE {
                cost += self.turn_weight * extra as f64;
            }
            let tau_alpha = self.tau_alpha[j as usize];
            let eta_beta = pow(1.0 / cost, self.beta);
            *w = tau_alpha * eta_beta;
            total += *w;
            watch.weighed(c, || Factors {
                tau_alpha,
                eta_beta,
                turn: (TURNS != TURNS_NONE).then_some(extra),
                regret: Some(regret),
            });
        }
        total
    }
}

/// One ant from `terrain.start`: appends its cells to `path`, returns its length if it
/// reached the goal within the move budget. `watch` is told each choice, back step and
/// the end.
fn walk_ant<S: Score, W: Watch>(
    terrain: &Terrain,
    score: &S,
    ant: &mut AntScratch,
    path: &mut Vec<u32>,
    rng: &mut Rng,
    watch: &mut W,
) -> Option<f64> {
    let stamp = ant.fresh_stamp();
    let first = path.len();
    let mut cur = terrain.start;
    ant.visited[cur as usize] = stamp;
    path.push(cur);
    ant.dirs.clear();
    let mut moves = 0u32;
    let mut back_steps = 0u32;
    let mut cells = [0u32; 8];
    let mut dirs = [0u8; 8];
    let mut weights = [0f64; 8];
    // Where the ant stands, for `watch` (never built in the colony's own run).
    macro_rules! at {
        () => {
            At {
                cell: cur,
                heading: ant.dirs.last().copied(),
                back_steps,
                path: path.get(first..).unwrap_or_default(),
            }
        };
    }
    while cur != terrain.goal {
        if moves >= terrain.max_steps {
            watch.ended(&at!(), Outcome::OutOfMoves);
            return None;
        }
        let mask = terrain.masks[cur as usize];
        // Branch-free: a direction the mask forbids points back at `cur`, which is
        // always visited, so one test drops it along with visited cells.
        let mut n = 0usize;
        for d in 0..8u8 {
            let j = if (mask >> d) & 1 != 0 {
                (cur as i64 + terrain.offsets[d as usize]) as u32
            } else {
                cur
            };
            cells[n] = j;
            dirs[n] = d;
            n += (ant.visited[j as usize] != stamp) as usize;
        }
        if n == 0 {
            // Dead end. The dead cell stays marked visited: taboo for this ant.
            let can_back = path.len() > first + 1;
            if terrain.backtrack && back_steps < terrain.max_backtracks && can_back {
                let to = path[path.len() - 2];
                watch.backtracked(&at!(), to);
                moves += 1;
                path.pop();
                ant.dirs.pop();
                cur = to;
                back_steps += 1;
                continue;
            }
            let cause = if !terrain.backtrack {
                DeadEndCause::Policy
            } else if can_back {
                DeadEndCause::BacktrackLimit
            } else {
                DeadEndCause::AtStart
            };
            watch.ended(&at!(), Outcome::DeadEnd(cause));
            return None;
        }
        let last = ant.dirs.last().copied();
        let total = score.weigh(cur, last, &cells[..n], &dirs[..n], &mut weights[..n], watch);
        let r = rng.next_f64();
        let spin = roulette(&weights[..n], total, r);
        let choice = Choice {
            cells: &cells[..n],
            dirs: &dirs[..n],
            weights: &weights[..n],
            total,
            r,
            spin,
        };
        watch.chose(&at!(), &choice);
        moves += 1;
        cur = cells[spin.pick];
        ant.visited[cur as usize] = stamp;
        path.push(cur);
        ant.dirs.push(dirs[spin.pick]);
    }
    watch.ended(&at!(), Outcome::Arrived);
    if terrain.costs.is_empty() {
        let diagonal = ant.dirs.iter().filter(|&&d| is_diagonal(d)).count() as u32;
        let straight = ant.dirs.len() as u32 - diagonal;
        return Some(length_of_counts(straight, diagonal));
    }
    // Each step costs its length times the cost of the cell it entered.
    let (mut straight, mut diagonal) = (0u32, 0u32);
    for (k, &d) in ant.dirs.iter().enumerate() {
        let cost = terrain.costs[path[first + k + 1] as usize] as u32;
        if is_diagonal(d) {
            diagonal += cost;
        } else {
            straight += cost;
        }
    }
    Some(length_of_counts(straight, diagonal))
}

/// Loop erasure of an arrived ant's path `path[first..]`, in place: each cell is joined to
/// the earliest kept cell one allowed move away, dropping the cells between (a loop: the
/// walk came back next to where it had been). Returns the new length. Each dropped stretch
/// of `k >= 1` cells took `k + 1` moves, now one, so the path only gets shorter.
fn erase_loops(terrain: &Terrain, ant: &mut AntScratch, path: &mut Vec<u32>, first: usize) -> f64 {
    let stamp = ant.fresh_stamp();
    let mut kept = first;
    for k in first..path.len() {
        let c = path[k];
        let mask = terrain.masks[c as usize];
        let mut join = usize::MAX;
        for d in 0..8u8 {
            if (mask >> d) & 1 != 0 {
                let j = (c as i64 + terrain.offsets[d as usize]) as usize;
                if ant.visited[j] == stamp {
                    join = join.min(ant.pos[j] as usize);
                }
            }
        }
        if join != usize::MAX {
            // Unmark the dropped cells so that no later cell joins one of them.
            for &gone in &path[join + 1..kept] {
                ant.visited[gone as usize] = 0;
            }
            kept = join + 1;
        }
        path[kept] = c;
        ant.visited[c as usize] = stamp;
        ant.pos[c as usize] = kept as u32;
        kept += 1;
    }
    path.truncate(kept);
    // A straight step moves the index by 1 or by the row width (the offset of heading 2).
    let row = terrain.offsets[2] as u32;
    let mut diagonal = 0u32;
    for w in path[first..].windows(2) {
        let step = w[0].abs_diff(w[1]);
        diagonal += (step != 1 && step != row) as u32;
    }
    let straight = (path.len() - first - 1) as u32 - diagonal;
    length_of_counts(straight, diagonal)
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

/// `tau_max = Q / (rho * L)` of the Max-Min bounds.
fn tau_max_for(p: &Params, length: f64) -> f64 {
    p.q / (p.rho * length.max(MIN_DEPOSIT_LENGTH))
}

/// What the ants read as `tau^alpha`: `tau` itself when alpha is 1 (no table is kept).
fn tau_alpha_of<'a>(p: &Params, tau: &'a [f64], tau_alpha: &'a [f64]) -> &'a [f64] {
    if p.alpha == 1.0 {
        tau
    } else {
        tau_alpha
    }
}

/// Roulette-wheel choice among `weights` summing to `total`, with `r` uniform in [0, 1).
/// When every weight is zero (pheromone evaporated to nothing) the choice is uniform.
#[inline]
pub(crate) fn roulette(weights: &[f64], total: f64, r: f64) -> Spin {
    let n = weights.len();
    if !wheel_has_weight(total) {
        let target = r * n as f64;
        return Spin {
            pick: (target as usize).min(n - 1),
            target,
            uniform: true,
        };
    }
    // The first index whose running sum passes the target is the number of running sums
    // that do not (weights are never negative): counted without a data-dependent branch.
    let target = r * total;
    let mut acc = 0.0;
    let mut below = 0usize;
    for &w in weights {
        acc += w;
        below += (acc <= target) as usize;
    }
    Spin {
        pick: below.min(n - 1),
        target,
        uniform: false,
    }
}

/// Whether a wheel of weights summing to `total` chooses by weight (else uniformly).
#[inline]
fn wheel_has_weight(total: f64) -> bool {
    total > 0.0 && total.is_finite()
}

/// The chance [`roulette`] gives a candidate of weight `w` among `n` summing to `total`:
/// `p(i->j) = w / total`, or `1 / n` when the wheel has no weight.
pub(crate) fn chance(w: f64, total: f64, n: usize) -> f64 {
    if wheel_has_weight(total) {
        w / total
    } else {
        1.0 / n as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roulette_picks_by_weight() {
        assert_eq!(roulette(&[1.0, 1.0], 2.0, 0.0).pick, 0);
        assert_eq!(roulette(&[1.0, 1.0], 2.0, 0.6).pick, 1);
        assert_eq!(roulette(&[0.0, 3.0], 3.0, 0.0).pick, 1);
        assert_eq!(roulette(&[0.0, 0.0, 0.0], 0.0, 0.7).pick, 2);
    }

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
