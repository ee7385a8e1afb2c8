//! Explain a move: one ant of the last iteration walked again, move by move.
//!
//! Each move gives every candidate step's factors, its chance, the random number drawn and
//! the step it picked (the page's "Explain a move").
//!
//! The numbers are not computed again here: `Colony::replay` (crate-private) runs the
//! colony's own walk (the same scoring and the same roulette) from the random stream and
//! the pheromone that ant had, with a watcher that records what the walk tells it. So the
//! explained choice is the move the colony made (`tests/colony.rs` checks every move of
//! every ant).
//!
//! Every ant's walk is a list of moves numbered from 0: each is a roulette choice
//! ([`MoveKind::Step`]) or a step back from a dead end ([`MoveKind::Backtrack`]), and the
//! last one says how the walk ended ([`MoveKind::Arrived`], [`MoveKind::OutOfMoves`],
//! [`MoveKind::DeadEnd`]).
//!
//! ```rust
//! use jpiaco::{colony::explain, Colony, Grid, Params};
//!
//! let grid = Grid::new(5, 5).unwrap();
//! let mut colony = Colony::new(grid, 0, 24, Params::default()).unwrap();
//! colony.step();
//! let first = explain::explain_move(&colony, 0, 0).unwrap();
//! // From the corner (0,0) three cells are open: east, south-east and south.
//! assert_eq!(first.candidates.len(), 3);
//! let total: f64 = first.candidates.iter().map(|c| c.p).sum();
//! assert!((total - 1.0).abs() < 1e-12);
//! // The picked candidate is the second cell of the ant's recorded path.
//! let ant = &colony.ant_cells()[..colony.ant_offsets()[1] as usize];
//! assert_eq!(first.next, Some(ant[1]));
//! ```

use std::fmt::Write as _;

pub use crate::colony::DeadEndCause;

pub use crate::colony::params::Heuristic;

use crate::colony::params::DeadEnd;
use crate::colony::params::Params;
use crate::colony::{chance, At, Choice, Factors, Outcome, Watch};
use crate::error::Error;
use crate::grid::{step_cost, turn_units, Rule};
use crate::Colony;

/// One step open to the ant, in the order the roulette wheel lays them out (clockwise
/// from east), so the running sum of `p` gives each one's slice of the wheel.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    /// Cell index, `y * width + x`.
    pub cell: u32,
    /// Column.
    pub x: u32,
    /// Row.
    pub y: u32,
    /// The heading of the step, 0..8 clockwise from east (`grid::DX`, `grid::DY`).
    pub heading: u8,
    /// The traversal cost of the cell (1..=9; 1 on a map without terrain).
    pub cost: u8,
    /// What the step adds to the ant's path: its length (1 or sqrt 2) times `cost`.
    pub step_cost: f64,
    /// `tau_j`, the pheromone the ant saw on the cell.
    pub tau: f64,
    /// `tau_j^alpha`.
    pub tau_alpha: f64,
    /// `eta_ij^beta`.
    pub eta_beta: f64,
    /// The step's heading change against the heading the ant entered its cell by, in
    /// units of 45 degrees (0..=4), whatever the heuristic; `None` on the start cell.
    pub heading_change: Option<u32>,
    /// The turn term inside `eta`, with the turn-aware heuristic only: the heading change
    /// `theta_ij / 45deg` (0..=4) with the distance heuristic, `extra_ij` with the detour
    /// and field heuristics (the turns the step costs beyond the allowed step costing
    /// fewest, so 0 for every step when all of them turn). `None` when turns do not count.
    pub turn: Option<u32>,
    /// `regret_ij` or `detour_ij`, the length the step gives away against the exact
    /// distance (field heuristic) or the octile distance (detour heuristic); else `None`.
    pub regret: Option<f64>,
    /// The weight `tau_j^alpha * eta_ij^beta`.
    pub weight: f64,
    /// `p(i->j)`: the weight over the sum of weights (`1 / n` on a wheel with no weight).
    pub p: f64,
    /// Whether the roulette picked this step.
    pub picked: bool,
}

/// The roulette-wheel draw of a [`MoveKind::Step`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Draw {
    /// The random number drawn, uniform in [0, 1): where the wheel stopped, as a fraction.
    pub r: f64,
    /// The same point on the wheel of the weights: `r * total` (`r * n` when uniform).
    pub target: f64,
    /// The sum of the candidates' weights.
    pub total: f64,
    /// Every weight was zero, so each candidate had `1 / n`.
    pub uniform: bool,
    /// Index of the picked candidate in [`Move::candidates`].
    pub pick: usize,
}

/// What a move was.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MoveKind {
    /// A roulette choice among the candidates.
    Step,
    /// A dead end: the ant steps back one cell (the dead cell stays taboo for it).
    Backtrack,
    /// A dead end the ant dies at, and why: the walk ends here.
    DeadEnd(DeadEndCause),
    /// The move budget ran out: the walk ends here.
    OutOfMoves,
    /// The ant is on the goal: the walk ends here.
    Arrived,
}

impl MoveKind {
    /// The name JavaScript sees: `step`, `backtrack`, `deadEnd`, `outOfMoves`, `arrived`.
    pub fn name(self) -> &'static str {
        match self {
            MoveKind::Step => "step",
            MoveKind::Backtrack => "backtrack",
            MoveKind::DeadEnd(_) => "deadEnd",
            MoveKind::OutOfMoves => "outOfMoves",
            MoveKind::Arrived => "arrived",
        }
    }

    /// Whether the walk ends with this move (no move follows it).
    pub fn is_last(self) -> bool {
        !matches!(self, MoveKind::Step | MoveKind::Backtrack)
    }
}

impl DeadEndCause {
    /// The name JavaScript sees: `policy` (`deadEnd = die`), `maxBacktracks`, `atStart`.
    pub fn name(self) -> &'static str {
        match self {
            DeadEndCause::Policy => "policy",
            DeadEndCause::BacktrackLimit => "maxBacktracks",
            DeadEndCause::AtStart => "atStart",
        }
    }
}

/// One move of one ant, explained.
#[derive(Clone, Debug, PartialEq)]
pub struct Move {
    /// The ant, 0-based in the last iteration.
    pub ant: u32,
    /// The move's number in the ant's walk, from 0: also the moves made before it, forward
    /// and back, which is what the move budget counts.
    pub index: u32,
    /// What the move was.
    pub kind: MoveKind,
    /// The cell the ant is on, index.
    pub cell: u32,
    /// Its column.
    pub x: u32,
    /// Its row.
    pub y: u32,
    /// The heading the ant entered the cell by (`None` on the start cell).
    pub heading: Option<u8>,
    /// Back steps made before this one.
    pub back_steps: u32,
    /// The ant's path so far, start to `cell` (back steps undone).
    pub path: Vec<u32>,
    /// The steps open to the ant (empty at a dead end and when the walk ended).
    pub candidates: Vec<Candidate>,
    /// The roulette draw ([`MoveKind::Step`] only).
    pub draw: Option<Draw>,
    /// The cell the ant moves to: the picked candidate, or the cell it steps back to.
    pub next: Option<u32>,
    /// What a reader of the numbers would otherwise miss, in words (see [`notes`]).
    pub notes: Vec<String>,
}

/// Which moves a replay keeps.
#[derive(Clone, Copy)]
enum Want {
    /// Move number `k`.
    Index(u32),
    /// The last move made on this cell.
    LastAt(u32),
    /// Every move.
    All,
}

/// The watcher of a replay: numbers the moves and keeps the wanted ones.
struct Recorder<'a> {
    colony: &'a Colony,
    ant: u32,
    want: Want,
    /// Moves seen so far: the number of the next one.
    index: u32,
    /// The factors of the current move's candidates, as the walk weighed them.
    factors: [Option<Factors>; 8],
    kept: Vec<Move>,
}

impl Recorder<'_> {
    fn wants(&self, cell: u32) -> bool {
        match self.want {
            Want::Index(k) => self.index == k,
            Want::LastAt(c) => cell == c,
            Want::All => true,
        }
    }

    /// Keeps move `kind` at `at` if it is wanted, and counts it.
    fn record(
        &mut self,
        at: &At,
        kind: MoveKind,
        next: Option<u32>,
        choice: Option<(Vec<Candidate>, Draw)>,
    ) {
        if self.wants(at.cell) {
            let (x, y) = self.colony.grid().coords(at.cell);
            let (candidates, draw) = match choice {
                Some((c, d)) => (c, Some(d)),
                None => (Vec::new(), None),
            };
            let m = Move {
                ant: self.ant,
                index: self.index,
                kind,
                cell: at.cell,
                x,
                y,
                heading: at.heading,
                back_steps: at.back_steps,
                path: at.path.to_vec(),
                notes: notes(self.colony.params(), at.heading.is_some(), &candidates),
                candidates,
                draw,
                next,
            };
            if matches!(self.want, Want::LastAt(_)) {
                self.kept.clear();
            }
            self.kept.push(m);
        }
        self.index += 1;
    }
}

impl Watch for Recorder<'_> {
    fn weighed(&mut self, c: usize, factors: impl FnOnce() -> Factors) {
        self.factors[c] = Some(factors());
    }

    fn chose(&mut self, at: &At, choice: &Choice) {
        let &Choice {
            cells,
            dirs,
            weights,
            total,
            r,
            spin,
        } = choice;
        let next = cells[spin.pick];
        if !self.wants(at.cell) {
            return self.record(at, MoveKind::Step, Some(next), None);
        }
        let grid = self.colony.grid();
        let tau = self.colony.seen_pheromone();
        let n = cells.len();
        let candidates = (0..n)
            .map(|c| {
                let f = self.factors[c].expect("the walk weighs every candidate");
                let (x, y) = grid.coords(cells[c]);
                Candidate {
                    cell: cells[c],
                    x,
                    y,
                    heading: dirs[c],
                    cost: grid.cost(cells[c]),
                    step_cost: step_cost(dirs[c]) * grid.cost(cells[c]) as f64,
                    tau: tau[cells[c] as usize],
                    tau_alpha: f.tau_alpha,
                    eta_beta: f.eta_beta,
                    heading_change: at.heading.map(|l| u32::from(turn_units(l, dirs[c]))),
                    turn: f.turn,
                    regret: f.regret,
                    weight: weights[c],
                    p: chance(weights[c], total, n),
                    picked: c == spin.pick,
                }
            })
            .collect();
        let draw = Draw {
            r,
            target: spin.target,
            total,
            uniform: spin.uniform,
            pick: spin.pick,
        };
        self.record(at, MoveKind::Step, Some(next), Some((candidates, draw)));
    }

    fn backtracked(&mut self, at: &At, to: u32) {
        self.record(at, MoveKind::Backtrack, Some(to), None);
    }

    fn ended(&mut self, at: &At, end: Outcome) {
        let kind = match end {
            Outcome::Arrived => MoveKind::Arrived,
            Outcome::OutOfMoves => MoveKind::OutOfMoves,
            Outcome::DeadEnd(cause) => MoveKind::DeadEnd(cause),
        };
        self.record(at, kind, None, None);
    }
}

/// Replays `ant` keeping the moves `want` asks for; refuses an ant the last iteration
/// does not have.
fn replay(colony: &Colony, ant: u32, want: Want) -> Result<(Vec<Move>, u32), Error> {
    let mut rec = Recorder {
        colony,
        ant,
        want,
        index: 0,
        factors: [None; 8],
        kept: Vec::new(),
    };
    let ants = colony.ant_arrived().len();
    let Some((path, length)) = colony.replay(ant as usize, &mut rec) else {
        return Err(Error::argument(
            "ant",
            if ants == 0 {
                "no ants to explain: run an iteration first (its ants are explained)".into()
            } else {
                format!("ant must be an integer in 0..={}, got {ant}", ants - 1)
            },
        ));
    };
    debug_assert_eq!(
        (&path[..], length.is_some()),
        (
            ant_path(colony, ant),
            colony.ant_arrived()[ant as usize] == 1
        ),
        "a replay walks the recorded path"
    );
    Ok((rec.kept, rec.index))
}

/// The recorded path of `ant` in the last iteration.
fn ant_path(colony: &Colony, ant: u32) -> &[u32] {
    let o = colony.ant_offsets();
    &colony.ant_cells()[o[ant as usize] as usize..o[ant as usize + 1] as usize]
}

/// Move `index` of ant `ant` of the colony's last iteration. One call walks the ant from
/// its start again (about as long as the ant's walk took), so a page stepping "next move"
/// calls it once per move.
///
/// # Errors
///
/// [`Error::Argument`] `ant` when the last iteration has no such ant (or no iteration has
/// run since the colony was built, reset or edited), `move` when the ant made fewer moves.
pub fn explain_move(colony: &Colony, ant: u32, index: u32) -> Result<Move, Error> {
    let (mut kept, count) = replay(colony, ant, Want::Index(index))?;
    kept.pop().ok_or_else(|| {
        Error::argument(
            "move",
            format!(
                "ant {ant} made moves 0..={} (the last one ends its walk), got {index}",
                count - 1
            ),
        )
    })
}

/// The last move ant `ant` made on cell `cell` (a cell index): for a cell of its recorded
/// path, the choice that led on along that path (or, on the path's last cell, how the walk
/// ended), which a click on a drawn ant path opens. `None` when the ant never stood there.
///
/// # Errors
///
/// [`Error::Argument`] `ant` as for [`explain_move`].
pub fn explain_at(colony: &Colony, ant: u32, cell: u32) -> Result<Option<Move>, Error> {
    let (mut kept, _) = replay(colony, ant, Want::LastAt(cell))?;
    Ok(kept.pop())
}

/// Every move of ant `ant`, in order (the last one ends the walk). Each move holds its path
/// so far, so the memory grows with the square of the walk (a lost classic ant makes its
/// whole move budget of moves): this is for small maps and tests; a page asks for one move
/// at a time with [`explain_move`].
///
/// # Errors
///
/// [`Error::Argument`] `ant` as for [`explain_move`].
pub fn explain_ant(colony: &Colony, ant: u32) -> Result<Vec<Move>, Error> {
    Ok(replay(colony, ant, Want::All)?.0)
}

/// A factor of a weight whose largest value among a move's candidates is below this is
/// called tiny in the move's notes (the page shows such numbers as powers of ten).
pub const TINY_FACTOR: f64 = 1e-3;

/// The notes of a move with `candidates`, for ants weighing by `params` (`entered`: the ant
/// came into its cell by a step, so steps can turn): a factor that is tiny on every
/// candidate because an exponent above 1 raises a number below 1 (`eta^beta` with the
/// paper's `beta = 7`), which cancels in the chances; and, with the detour heuristic's turn
/// term, a cell where every allowed step turns, so none is charged for it.
pub fn notes(params: &Params, entered: bool, candidates: &[Candidate]) -> Vec<String> {
    let mut out = Vec::new();
    let largest = |f: fn(&Candidate) -> f64| candidates.iter().map(f).fold(0.0, f64::max);
    let factors = [
        ("η^β", "η", "β", params.beta, largest(|c| c.eta_beta)),
        ("τ^α", "τ", "α", params.alpha, largest(|c| c.tau_alpha)),
    ];
    for (factor, base, exponent, value, top) in factors {
        if !candidates.is_empty() && value > 1.0 && top > 0.0 && top < TINY_FACTOR {
            out.push(format!(
                "Every {factor} here is tiny (at most {top:.2e}) because {base}, below 1, is raised \
                 to {exponent} = {value}: the tiny scale cancels, since each chance is a weight over \
                 the sum of the weights."
            ));
        }
    }
    if params.heuristic() == Heuristic::DetourTurns
        && entered
        && !candidates.is_empty()
        && candidates
            .iter()
            .all(|c| c.heading_change.is_some_and(|t| t > 0))
    {
        out.push(
            "Every allowed step turns here (none goes on in the ant's heading), so none is \
             charged for its turn: extra_ij is 0 for each."
                .into(),
        );
    }
    out
}

/// The choice rule with the colony's parameter values, for showing beside a move.
#[derive(Clone, Debug, PartialEq)]
pub struct Formula {
    /// Which `eta`.
    pub heuristic: Heuristic,
    /// The pheromone exponent.
    pub alpha: f64,
    /// The heuristic exponent.
    pub beta: f64,
    /// The weight of a turn in `eta` (used by the turn-aware forms only).
    pub turn_weight: f64,
    /// The weight of a cell of detour in `eta` (the detour forms only).
    pub detour_weight: f64,
    /// `eta` of a step onto the goal (distance forms only).
    pub eta_goal: f64,
    /// The diagonal rule that decides which neighbours are candidates.
    pub rule: Rule,
    /// What an ant at a dead end does.
    pub dead_end: DeadEnd,
    /// The moves (forward and back) each ant of the last iteration had.
    pub move_budget: u32,
    /// The back steps a backtracking ant may make (`None`: no bound of its own).
    pub max_backtracks: Option<u32>,
    /// The rule in words with the values filled in, one formula a line.
    pub text: String,
    /// Every term of `text`, with what it means (in the order the text first uses them).
    pub terms: Vec<(&'static str, &'static str)>,
}

/// The choice rule of `colony`'s ants with its current values.
pub fn formula(colony: &Colony) -> Formula {
    let p = colony.params();
    let heuristic = p.heuristic();
    let (a, b, w) = (p.alpha, p.beta, p.turn_weight);
    let mut text = format!(
        "p(i->j) = tau_j^{a} * eta_ij^{b} / sum over s in A(i) of tau_s^{a} * eta_is^{b}\n"
    );
    let goal = format!("(eta = {} when j = G)", p.eta_goal);
    let regret = "regret_ij = c(i, j) + D(j) - D(i)";
    let dw = p.detour_weight;
    let detour = "detour_ij = c(i, j) + h(j) - h(i), h the octile distance to G";
    let extra_own = "extra_ij = turn_ij - min over s in A(i) of turn_is";
    let extra_field = "extra_ij = turn_ij + Tn(j) - min over s in A(i) of (turn_is + Tn(s))";
    // Writing to a String cannot fail.
    let _ = match heuristic {
        Heuristic::Distance => write!(text, "eta_ij = 1 / d(j, G) {goal}"),
        Heuristic::DistanceTurns => write!(
            text,
            "eta_ij = 1 / (d(j, G) + {w} * theta_ij / 45deg) {goal}"
        ),
        Heuristic::Detour => write!(text, "eta_ij = 1 / (1 + {dw} * detour_ij), {detour}"),
        Heuristic::DetourTurns => write!(
            text,
            "eta_ij = 1 / (1 + {dw} * detour_ij + {w} * extra_ij), {detour}, {extra_own}"
        ),
        Heuristic::Field => write!(text, "eta_ij = 1 / (1 + regret_ij), {regret}"),
        Heuristic::FieldTurns => write!(
            text,
            "eta_ij = 1 / (1 + regret_ij + {w} * extra_ij), {regret}, {extra_field}"
        ),
    };
    Formula {
        heuristic,
        alpha: a,
        beta: b,
        turn_weight: w,
        detour_weight: dw,
        eta_goal: p.eta_goal,
        rule: p.rule,
        dead_end: p.dead_end,
        move_budget: colony.seen_move_budget(),
        max_backtracks: p.max_backtracks,
        terms: terms_of(&text),
        text,
    }
}

/// The terms the formulas use, each with what it means, for a reader who has not seen them.
const TERMS: [(&str, &str); 15] = [
    ("p(i->j)", "the chance that the ant on cell i steps to cell j"),
    ("tau_j", "the pheromone on cell j (raised to alpha, the pheromone exponent)"),
    ("eta_ij", "the heuristic of the step from i to j: how good it looks before any pheromone (raised to beta)"),
    ("A(i)", "the cells the ant on i may step to: free, not yet on its path, allowed by the diagonal rule"),
    ("d(j, G)", "the straight-line distance from j to the goal G"),
    ("G", "the goal cell"),
    ("theta_ij", "the turn the step makes against the ant's heading, in degrees"),
    ("detour_ij", "what the step adds to the way to G against the octile distance (0 on a straight way there)"),
    ("c(i, j)", "the step's length: 1 straight, sqrt 2 diagonal"),
    ("h(j)", "the octile distance from j to G, which ignores walls"),
    ("extra_ij", "the turns the step costs beyond the allowed step that costs fewest: 0 for every step when all of them turn"),
    ("turn_ij", "1 when the step changes the ant's heading, else 0 (0 on the first step)"),
    ("Tn(j)", "the fewest turns left from j to the goal along shortest moves, arriving by this step (the oracle)"),
    ("regret_ij", "what the step gives away against a shortest path, read from the exact distance field (the oracle)"),
    ("D(j)", "the exact distance from j to G round the walls: an exact search's result (the oracle)"),
];

/// The terms of [`TERMS`] that `text` uses, in the order it first uses them.
fn terms_of(text: &str) -> Vec<(&'static str, &'static str)> {
    let mut found: Vec<(usize, (&str, &str))> = TERMS
        .iter()
        .filter_map(|&(t, m)| text.find(t).map(|at| (at, (t, m))))
        .collect();
    found.sort_by_key(|&(at, _)| at);
    found.into_iter().map(|(_, t)| t).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Grid, Params};

    fn colony(params: Params) -> Colony {
        let mut g = Grid::new(8, 8).unwrap();
        for y in 0..6 {
            g.set_blocked(4, y, true);
        }
        let mut c = Colony::new(g, 0, 63, params).unwrap();
        c.step();
        c
    }

    #[test]
    fn refusals_name_the_argument() {
        let g = Grid::new(4, 4).unwrap();
        let c = Colony::new(g, 0, 15, Params::default()).unwrap();
        let e = explain_move(&c, 0, 0).unwrap_err();
        assert_eq!(e.field(), Some("ant"));
        assert!(e.to_string().contains("run an iteration first"), "{e}");
        let c = colony(Params::default());
        let e = explain_move(&c, 50, 0).unwrap_err();
        assert!(e.to_string().contains("0..=49"), "{e}");
        let moves = explain_ant(&c, 3).unwrap().len() as u32;
        let e = explain_move(&c, 3, moves).unwrap_err();
        assert_eq!(e.field(), Some("move"));
        assert!(e.to_string().contains(&format!("0..={}", moves - 1)), "{e}");
    }

    #[test]
    fn one_move_and_a_cell_agree_with_the_whole_walk() {
        let c = colony(Params::classic());
        let all = explain_ant(&c, 7).unwrap();
        assert!(all.last().unwrap().kind.is_last());
        assert!(all[..all.len() - 1].iter().all(|m| !m.kind.is_last()));
        for (k, m) in all.iter().enumerate() {
            assert_eq!(&explain_move(&c, 7, k as u32).unwrap(), m);
        }
        let last_at_start = all.iter().rev().find(|m| m.cell == 0).unwrap();
        assert_eq!(explain_at(&c, 7, 0).unwrap().as_ref(), Some(last_at_start));
        assert_eq!(explain_at(&c, 7, 4).unwrap(), None, "a wall");
    }

    #[test]
    fn the_formula_names_its_form_and_values() {
        let f = formula(&colony(Params::classic()));
        assert_eq!(f.heuristic, Heuristic::Distance);
        assert!(f.text.contains("tau_j^1 * eta_ij^7"), "{}", f.text);
        let named: Vec<&str> = f.terms.iter().map(|t| t.0).collect();
        for t in ["p(i->j)", "tau_j", "eta_ij", "A(i)"] {
            assert!(named.contains(&t), "{t} undefined: {named:?}");
        }
        assert!(f.text.contains("eta = 100 when j = G"), "{}", f.text);
        let f = formula(&colony(Params::default()));
        assert_eq!(f.heuristic, Heuristic::DetourTurns);
        assert!(
            f.text.contains("0.25 * detour_ij + 0.3 * extra_ij"),
            "{}",
            f.text
        );
        let oracle = Params {
            field_heuristic: true,
            ..Params::default()
        };
        assert_eq!(formula(&colony(oracle)).heuristic, Heuristic::FieldTurns);
        let paper = Params {
            detour_heuristic: false,
            ..Params::default()
        };
        let f = formula(&colony(paper));
        assert_eq!(f.heuristic.name(), "distanceTurns");
        assert!(f.text.contains("0.3 * theta_ij / 45deg"), "{}", f.text);
    }
}
