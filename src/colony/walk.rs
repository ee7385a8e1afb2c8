//! One ant's walk: the scratch it reuses, how it weighs the steps open to it (the `Score`
//! forms), the roulette wheel, loop erasure, and the `Watch` a replay hears it through.

use crate::colony::power::pow;
use crate::grid::metrics::length_of_counts;
use crate::grid::{is_diagonal, step_cost, turn_units};
use crate::rng::Rng;

/// Heading changes a step can make, in units of 45 degrees: 0, 45, 90, 135 and 180 degrees.
pub(super) const TURN_CLASSES: usize = 5;

/// The turn term of the regret forms (`FieldScore`): none, the step's own turn, or its own
/// turn plus the fewest turns left after it (the turn field, an exact search: oracle only).
pub(super) const TURNS_NONE: u8 = 0;
pub(super) const TURNS_OWN: u8 = 1;
pub(super) const TURNS_FIELD: u8 = 2;

/// What every ant of an iteration shares: the moves the map allows and the walk's limits.
pub(super) struct Terrain<'a> {
    pub(super) masks: &'a [u8],
    /// The cells' costs, empty on a uniform map.
    pub(super) costs: &'a [u8],
    pub(super) offsets: [i64; 8],
    pub(super) start: u32,
    pub(super) goal: u32,
    pub(super) max_steps: u32,
    pub(super) max_backtracks: u32,
    pub(super) backtrack: bool,
    /// The directions a step may take after each heading (index 8: the first step), under
    /// the turn limit (all eight without one).
    pub(super) after: [u8; 9],
}

/// An ant's scratch, reused by every ant: visit stamps (a cell is taboo while it holds
/// the current stamp, so nothing is cleared between ants) and the headings walked so far.
#[derive(Default)]
pub(super) struct AntScratch {
    pub(super) visited: Vec<u32>,
    pub(super) stamp: u32,
    pub(super) dirs: Vec<u8>,
    /// Where each cell stands in the path loop erasure is building (valid while the cell
    /// holds that pass's stamp).
    pub(super) pos: Vec<u32>,
}

impl AntScratch {
    pub(super) fn new(cells: usize) -> AntScratch {
        AntScratch {
            visited: vec![0; cells],
            stamp: 0,
            dirs: Vec::new(),
            pos: vec![0; cells],
        }
    }

    /// A stamp no cell holds yet.
    pub(super) fn fresh_stamp(&mut self) -> u32 {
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
pub(super) trait Score {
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
pub(super) struct TableScore<'a, const STRIDE: usize> {
    pub(super) tau_alpha: &'a [f64],
    pub(super) eta_beta: &'a [f64],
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
/// `tau^alpha * eta^beta` (`Colony::walk_until` fills it once an iteration): one read per
/// candidate. The factors are read apart only for a watch that asks for them.
pub(super) struct ProductScore<'a> {
    pub(super) weights: &'a [f64],
    pub(super) tau_alpha: &'a [f64],
    pub(super) eta_beta: &'a [f64],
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
pub(super) struct FieldScore<'a, const TURNS: u8> {
    pub(super) tau_alpha: &'a [f64],
    pub(super) field: &'a [f64],
    pub(super) turn_field: &'a [u32],
    /// The cells' costs (a step's cost is its length times the entered cell's), empty on a
    /// uniform map.
    pub(super) costs: &'a [u8],
    pub(super) regret_weight: f64,
    pub(super) turn_weight: f64,
    pub(super) beta: f64,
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
pub(super) fn walk_ant<S: Score, W: Watch>(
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
        let heading = ant.dirs.last().map_or(8, |&d| d as usize);
        let mask = terrain.masks[cur as usize] & terrain.after[heading];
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
pub(super) fn erase_loops(
    terrain: &Terrain,
    ant: &mut AntScratch,
    path: &mut Vec<u32>,
    first: usize,
) -> f64 {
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
}
