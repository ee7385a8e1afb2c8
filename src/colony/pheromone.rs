//! The colony's pheromone: the field it starts from (JPS seeding), the update after each
//! iteration (deposits, reward and punishment, Max-Min bounds) and what the views read.

use crate::colony::engine::{Colony, StepStats};
use crate::colony::params::{Params, SeedMode, MOVE_BUDGET_GROWTH};
use crate::colony::power::pow;
use crate::grid::metrics::{path_metrics, turning_points, PathMetrics};
use crate::rng::Rng;

/// A new best path must be shorter by more than this to count as an improvement,
/// so paths equal up to rounding do not move "stabilized at".
pub(crate) const IMPROVEMENT_EPS: f64 = 1e-9;

/// Deposits and bounds divide by a length no smaller than one step, so the degenerate
/// run with start = goal (length 0) stays finite.
const MIN_DEPOSIT_LENGTH: f64 = 1.0;

/// Max-Min's `tau_max / tau_min`, per cell of the map's longer side: the span grows with
/// the map, as the paths that must stay likely grow longer.
const MAX_MIN_SPAN_PER_SIDE: f64 = 2.0;

/// The least mean number of moves per cell the `p_best` bounds use: a path has at least
/// one way on and one back, and `avg - 1` divides.
const MIN_MEAN_MOVES: f64 = 2.0;

impl Colony {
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

    /// The pheromone the last iteration's ants saw (what [`Colony::pheromone_f64`] was
    /// before that iteration's update).
    pub fn seen_pheromone(&self) -> &[f64] {
        &self.tau_seen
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

    /// The pheromone a free cell starts with: under Max-Min with seeding, `tau_min` of the
    /// optimum when seeding at the bounds, else its `tau_max`; without them `tau0`.
    pub(super) fn tau_base(&self) -> f64 {
        let p = &self.params;
        match (p.jps_seed && p.max_min, p.seed_at_bounds) {
            (true, true) => self.bounds_for(&self.jps.metrics).0,
            (true, false) => tau_max_for(p, self.jps.length),
            (false, _) => p.tau0,
        }
    }

    /// The pheromone JPS seeding lays on a seed cell: `tau_max` of the optimum when
    /// seeding at the Max-Min bounds, else `gau` times the base.
    pub(super) fn seed_level(&self) -> f64 {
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
    pub(super) fn bounds_for(&self, m: &PathMetrics) -> (f64, f64) {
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
    pub(super) fn seed_cells_now(&self) -> Vec<u32> {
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

    /// Sets the pheromone of cell `i` as the next iteration's ants see it (and its
    /// evaporated copy, which the next update deposits onto).
    pub(super) fn set_tau(&mut self, i: usize, t: f64) {
        self.tau[i] = t;
        self.tau_view[i] = t as f32;
        self.base[i] = t * (1.0 - self.params.rho);
        if self.params.alpha != 1.0 {
            self.tau_alpha[i] = pow(t, self.params.alpha);
        }
    }

    /// The global update, reward and punishment, Max-Min bounds, and the stats.
    pub(super) fn update(&mut self, k: u32) -> StepStats {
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
    pub(super) fn settle(&mut self, bounds: Option<(f64, f64)>) -> (f64, f64) {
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
    pub(super) fn ant_turns(&self, a: usize) -> u32 {
        path_metrics(&self.grid, self.ant_path(a)).turns
    }
}

/// `tau_max = Q / (rho * L)` of the Max-Min bounds.
pub(super) fn tau_max_for(p: &Params, length: f64) -> f64 {
    p.q / (p.rho * length.max(MIN_DEPOSIT_LENGTH))
}
