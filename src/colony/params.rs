//! The colony's parameters as one validated struct.

use std::fmt;

pub use crate::error::ParamError;
use crate::grid::Rule;
pub use crate::rng::MAX_JS_SEED;

/// What an ant does when it has no allowed neighbour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DeadEnd {
    /// The classic ant dies and deposits nothing.
    Die,
    /// The ant steps back, keeps the dead cell taboo, and gives up after `max_backtracks`
    /// back-steps or `max_steps` moves. The default for both colonies: on maps past toy
    /// size almost every dying ant dies (no ant of the classic colony arrives on a 100x100
    /// random map), so the colony never learns.
    #[default]
    Backtrack,
}

impl DeadEnd {
    /// The policy's name in the CLI, links and the page (`die` or `backtrack`).
    pub fn name(self) -> &'static str {
        match self {
            DeadEnd::Die => "die",
            DeadEnd::Backtrack => "backtrack",
        }
    }
    /// Reads a name written by [`DeadEnd::name`]; the error lists the accepted names.
    pub fn parse(s: &str) -> Result<Self, String> {
        match s {
            "die" => Ok(DeadEnd::Die),
            "backtrack" => Ok(DeadEnd::Backtrack),
            _ => Err(format!("must be \"die\" or \"backtrack\", got {s:?}")),
        }
    }
}

/// Which cells JPS seeding raises.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SeedMode {
    /// The jump points of the JPS path (the paper's form).
    #[default]
    JumpPoints,
    /// Every cell of the JPS path.
    Path,
}

impl SeedMode {
    /// The mode's name in the CLI, links and the page (`jumpPoints` or `path`).
    pub fn name(self) -> &'static str {
        match self {
            SeedMode::JumpPoints => "jumpPoints",
            SeedMode::Path => "path",
        }
    }
    /// Reads a name written by [`SeedMode::name`] (also `jump-points`, `jump_points`).
    pub fn parse(s: &str) -> Result<Self, String> {
        match s {
            "jumpPoints" | "jump-points" | "jump_points" => Ok(SeedMode::JumpPoints),
            "path" => Ok(SeedMode::Path),
            _ => Err(format!("must be \"jumpPoints\" or \"path\", got {s:?}")),
        }
    }
}

/// Every setting of a run. `Params::default()` is JPIACO with all four improvements on;
/// `Params::classic()` is the classic ACO of docs/algorithm.md.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// Ants per iteration, `m`.
    pub ants: u32,
    /// Pheromone exponent.
    pub alpha: f64,
    /// Heuristic exponent.
    pub beta: f64,
    /// Evaporation rate, in (0, 1).
    pub rho: f64,
    /// Deposit constant `Q`.
    pub q: f64,
    /// Iterations of a run, `K` (also the length of the `Pau` schedule).
    pub iterations: u32,
    /// Uniform initial pheromone of the classic colony.
    pub tau0: f64,
    /// Heuristic value of a step onto the goal.
    pub eta_goal: f64,
    /// The diagonal rule the ants, JPS and the optimum all share.
    pub rule: Rule,
    /// What an ant with no allowed neighbour does (both colonies).
    pub dead_end: DeadEnd,
    /// Moves (forward and back) before an ant gives up; `None` means
    /// `max(MOVE_BUDGET_FACTOR * steps of the optimal path, W + H)`, multiplied by
    /// `MOVE_BUDGET_GROWTH` after each iteration until the first ant arrives, up to
    /// `MOVE_BUDGET_CAP_PER_CELL` moves per free cell.
    pub max_steps: Option<u32>,
    /// Back-steps before a backtracking ant gives up; `None` means no bound of its own
    /// (the move budget still ends every walk).
    pub max_backtracks: Option<u32>,
    /// 64-bit seed of the run's random stream.
    pub seed: u64,

    /// Improvement 1: JPS seeding of the initial pheromone.
    pub jps_seed: bool,
    /// Seed cells get `gau` times the base pheromone.
    pub gau: f64,
    /// Which cells of the seeded path get the raised pheromone.
    pub seed_mode: SeedMode,
    /// Improvement 2: turn-aware heuristic.
    pub turn_heuristic: bool,
    /// Weight of one 45-degree turn, in cells of distance.
    pub turn_weight: f64,
    /// Improvement 3: adaptive reward and punishment.
    pub reward_punish: bool,
    /// `Pau` in the first iteration.
    pub pau_max: f64,
    /// `Pau` in the last iteration.
    pub pau_min: f64,
    /// Improvement 4: Max-Min pheromone bounds.
    pub max_min: bool,
    /// Beyond the paper: the heuristic reads the exact distance-to-goal field (one
    /// Dijkstra from the goal) and scores a step by the distance it gives away.
    pub field_heuristic: bool,
    /// Beyond the paper: seed the optimal path with the fewest turns (an exact search)
    /// instead of the path JPS happens to return.
    pub seed_fewest_turns: bool,
    /// Beyond the paper: a path as short as the best so far (to the last bit) but with
    /// fewer turns replaces it, and the iteration's best ant is chosen the same way.
    pub turn_tie_break: bool,
    /// Beyond the paper: only the iteration's best ant and the best path so far deposit
    /// (the Max-Min ant system's rule) instead of every arrived ant.
    pub elite_deposit: bool,
    /// Beyond the paper: after a map edit during a run (`Colony::edit`), the new seed path
    /// is raised again.
    pub reseed_on_edit: bool,
    /// Beyond the paper: a step is scored by the detour it adds against the octile
    /// distance to the goal (`1 + regret`), which tells neighbours apart at any distance
    /// from the goal and knows no walls, instead of the paper's `1 / d(j, G)`.
    pub detour_heuristic: bool,
    /// Cost of one cell of detour in the detour heuristic, in cells: below 1 the
    /// heuristic leans less on a map it cannot see, and the pheromone (the seed) more.
    pub detour_weight: f64,
    /// Beyond the paper: with Max-Min bounds, JPS seeding lays `tau_max` on the seed cells
    /// and `tau_min` on every other free cell, so the seed keeps its lead after the first
    /// clamp (which levels `gau x tau_max` down to `tau_max`).
    pub seed_at_bounds: bool,
    /// Beyond the paper: an arrived ant's path loses every loop, where it came back next
    /// to a cell it had passed (one allowed move joins them), before it deposits.
    pub loop_erasure: bool,
    /// Beyond the paper (Stutzle and Hoos, 2000): Max-Min's `tau_min` is set so that an ant
    /// on a field at the bounds walks the best path with probability `p_best`, from that
    /// path's steps and the map's mean number of moves, instead of `tau_max / (2 max(W, H))`.
    pub p_best_bounds: bool,
    /// The probability `p_best_bounds` aims at.
    pub p_best: f64,
}

impl Params {
    /// The classic ACO: every improvement off, the common grid defaults.
    pub fn classic() -> Params {
        Params::default().with_switches(false)
    }

    /// These settings with every JPIACO switch (`switches()`) set to `on`: `false` gives the
    /// classic colony with the same shared settings, `true` full JPIACO.
    pub fn with_switches(&self, on: bool) -> Params {
        let mut p = self.clone();
        for name in switches() {
            p.set_field(name, &Value::Bool(on))
                .expect("every switch is a boolean parameter");
        }
        p
    }

    /// What a share link or a run report starts from before its own fields are applied:
    /// the defaults, with every switch added since links began ([`ADDED_SWITCHES`]) off,
    /// so a link or report written before a switch existed replays as it ran.
    pub fn link_base() -> Params {
        let mut p = Params::default();
        for name in ADDED_SWITCHES {
            p.set_field(name, &Value::Bool(false))
                .expect("every added switch is a boolean parameter");
        }
        p
    }

    /// These settings with every switch as the defaults have it (JPIACO), the rest kept.
    pub fn with_default_switches(&self) -> Params {
        self.with_defaults_where(|s| s.kind == Kind::Switch)
    }

    /// These settings with every field of `group` as the defaults have it, the rest kept
    /// (`Group::Jpiaco`: the switches and the settings only they read, so what makes the
    /// colony JPIACO is the defaults' and the shared settings are these).
    pub fn with_defaults_of(&self, group: Group) -> Params {
        self.with_defaults_where(|s| s.group == group)
    }

    /// These settings with the fields whose spec `take` picks as the defaults have them.
    fn with_defaults_where(&self, take: impl Fn(&Spec) -> bool) -> Params {
        let mut p = self.clone();
        for (name, v) in Params::default().fields() {
            if spec_of(name).is_some_and(&take) {
                p.set_field(name, &v)
                    .expect("a default value is valid for its own field");
            }
        }
        p
    }

    /// The switches these settings turn on, in table order.
    pub fn switches_on(&self) -> Vec<&'static str> {
        self.fields()
            .into_iter()
            .filter(|(_, v)| *v == Value::Bool(true))
            .map(|(n, _)| n)
            .collect()
    }

    /// Whether every switch is off (the run is then the classic ACO).
    pub fn is_classic(&self) -> bool {
        *self == self.with_switches(false)
    }

    /// Checks every field against its `Spec` in `PARAMS` (and `pauMin <= pauMax`); the error
    /// names the field and what is allowed.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, v) in self.fields() {
            let kind = spec_of(name).expect("every field has a spec").kind;
            if !kind.admits(&v) {
                return Err(ParamError::new(
                    name,
                    format!("must be {}, got {v}", kind.allowed()),
                ));
            }
        }
        if self.pau_min > self.pau_max {
            return Err(ParamError::new(
                "pauMin",
                format!(
                    "must be a number in [0, pauMax = {}], got {}",
                    self.pau_max, self.pau_min
                ),
            ));
        }
        Ok(())
    }

    /// `Pau(k)` for iteration `k` (1-based): linear from `pau_max` at 1 to `pau_min` at `K`,
    /// then held at `pau_min`.
    pub fn pau(&self, k: u32) -> f64 {
        if self.iterations <= 1 || k <= 1 {
            return self.pau_max;
        }
        let t = ((k - 1) as f64 / (self.iterations - 1) as f64).min(1.0);
        self.pau_max + (self.pau_min - self.pau_max) * t
    }
}

impl Default for Params {
    fn default() -> Params {
        Params {
            ants: 50,
            alpha: 1.0,
            beta: 7.0,
            rho: 0.3,
            q: 1.0,
            iterations: 100,
            tau0: 1.0,
            eta_goal: 100.0,
            rule: Rule::Strict,
            dead_end: DeadEnd::Backtrack,
            max_steps: None,
            max_backtracks: None,
            seed: 1,
            jps_seed: true,
            gau: DEFAULT_GAU,
            seed_mode: DEFAULT_SEED_MODE,
            turn_heuristic: true,
            turn_weight: DEFAULT_TURN_WEIGHT,
            reward_punish: true,
            pau_max: DEFAULT_PAU_MAX,
            pau_min: DEFAULT_PAU_MIN,
            max_min: true,
            field_heuristic: false,
            seed_fewest_turns: true,
            turn_tie_break: true,
            elite_deposit: true,
            reseed_on_edit: true,
            detour_heuristic: true,
            detour_weight: DEFAULT_DETOUR_WEIGHT,
            seed_at_bounds: true,
            loop_erasure: true,
            p_best_bounds: true,
            p_best: DEFAULT_P_BEST,
        }
    }
}

/// Defaults of the improvements, chosen with `scripts/tune.sh` (a grid of `jpiaco compare`
/// runs; see docs/colony-quality.md). Seeding the whole JPS path is this project's change
/// to the paper's jump-point seeding: it brings the colony's mean best length closer to the
/// optimum (docs/colony-quality.md, Table 2 on classic20).
pub const DEFAULT_SEED_MODE: SeedMode = SeedMode::Path;
/// Default `gau`: seed cells start with ten times the base pheromone (tuned, see above).
pub const DEFAULT_GAU: f64 = 10.0;
/// Default `turn_weight`, the cost of the step's own turn beside the detour heuristic's
/// (see `PAPER_TURN_WEIGHT` for the paper's form).
pub const DEFAULT_TURN_WEIGHT: f64 = 0.3;
/// The turn weight tuned for the paper's form (Euclidean heuristic) on classic20.
pub const PAPER_TURN_WEIGHT: f64 = 1.0;
/// Default `detour_weight` (see docs/algorithm.md, item 10).
pub const DEFAULT_DETOUR_WEIGHT: f64 = 0.25;
/// Default `p_best`, the value Stutzle and Hoos (2000) recommend.
pub const DEFAULT_P_BEST: f64 = 0.05;
/// Default `pau_max`, `Pau` in the first iteration (tuned, see above).
pub const DEFAULT_PAU_MAX: f64 = 30.0;
/// Default `pau_min`, `Pau` in the last iteration (tuned, see above).
pub const DEFAULT_PAU_MIN: f64 = 1.0;

/// The default move budget of an ant, in multiples of the optimal path's step count
/// (see `max_steps`). Measured with `jpiaco suite`: the classic colony needs about 20 on
/// 256x256 rooms maps to arrive at all, and an iteration's cost grows linearly with it.
pub const MOVE_BUDGET_FACTOR: u32 = 20;

/// With the default budget, each iteration that ends with no ant arrived yet multiplies the
/// budget by this, up to `MOVE_BUDGET_CAP_PER_CELL` moves per free cell; once an ant has
/// arrived the budget stays. Measured with `jpiaco suite`: on 512x512 rooms maps the
/// classic colony needs about twice the 20x budget to arrive at all, and a fixed budget
/// that large would double its cost on every map where ants already arrive.
pub const MOVE_BUDGET_GROWTH: u32 = 2;

/// The budget's ceiling, in moves per free cell. A backtracking ant is a depth-first
/// search: it enters each cell at most once and leaves it back at most once, so within
/// two moves per reachable cell it always arrives.
pub const MOVE_BUDGET_CAP_PER_CELL: u32 = 2;

/// Bounds that keep a run finite and its numbers representable: the most ants per
/// iteration.
pub const MAX_ANTS: u32 = 10_000;
/// The most iterations of a run.
pub const MAX_ITERATIONS: u32 = 1_000_000;
/// The largest `alpha` and `beta`, so `tau^alpha` and `eta^beta` stay finite.
pub const MAX_EXPONENT: f64 = 20.0;
/// The largest constant (`q`, `tau0`, `eta_goal`, `gau`, `turn_weight`, `Pau`), so
/// products of them stay finite.
pub const MAX_SCALE: f64 = 1e6;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        Params::default().validate().unwrap();
        Params::classic().validate().unwrap();
        assert!(Params::classic().is_classic());
        assert!(!Params::default().is_classic());
    }

    #[test]
    fn bad_values_name_the_field() {
        let cases: Vec<(Params, &str)> = vec![
            (
                Params {
                    alpha: -1.0,
                    ..Params::default()
                },
                "alpha",
            ),
            (
                Params {
                    rho: 1.0,
                    ..Params::default()
                },
                "rho",
            ),
            (
                Params {
                    rho: 0.0,
                    ..Params::default()
                },
                "rho",
            ),
            (
                Params {
                    ants: 0,
                    ..Params::default()
                },
                "ants",
            ),
            (
                Params {
                    beta: f64::NAN,
                    ..Params::default()
                },
                "beta",
            ),
            (
                Params {
                    q: 0.0,
                    ..Params::default()
                },
                "q",
            ),
            (
                Params {
                    pau_min: DEFAULT_PAU_MAX + 1.0,
                    ..Params::default()
                },
                "pauMin",
            ),
            (
                Params {
                    gau: 0.5,
                    ..Params::default()
                },
                "gau",
            ),
        ];
        for (p, field) in cases {
            let e = p.validate().unwrap_err();
            assert_eq!(e.field, field);
            assert!(e.to_string().starts_with(field), "{e}");
            assert!(e.message.contains("must be"), "{e}");
        }
    }

    #[test]
    fn pau_schedule_is_linear() {
        let p = Params {
            iterations: 11,
            pau_max: 10.0,
            pau_min: 0.0,
            ..Params::default()
        };
        assert_eq!(p.pau(1), 10.0);
        assert!((p.pau(6) - 5.0).abs() < 1e-12);
        assert_eq!(p.pau(11), 0.0);
        assert_eq!(p.pau(50), 0.0);
    }
}

/// A parameter value as it comes from outside (JavaScript, a link): the one place that
/// maps the user-facing names (`ants`, `turnWeight`, ...) onto the struct.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A number; integer fields take it only when it is whole.
    Num(f64),
    /// A word (`rule`, `deadEnd`, `seedMode`).
    Str(String),
    /// A switch.
    Bool(bool),
    /// Unset: an auto field (`maxSteps`, `maxBacktracks`) picks its value by rule.
    Null,
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Num(v) => write!(f, "{v}"),
            Value::Str(s) => write!(f, "{s:?}"),
            Value::Bool(b) => write!(f, "{b}"),
            Value::Null => f.write_str("null"),
        }
    }
}

/// Where a parameter belongs, for grouping it in a form: the colony's own settings, what
/// only JPIACO reads (the switches and their settings), and the limits of a walk or a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// Settings every colony reads (ants, exponents, evaporation, ...).
    Colony,
    /// The JPIACO switches and the settings only they read.
    Jpiaco,
    /// Limits of a walk or a run (iterations, move budget, seed).
    Limits,
}

impl Group {
    /// The group's name in `Planner.paramSchema()`, which the page's form groups by.
    pub fn name(self) -> &'static str {
        match self {
            Group::Colony => "colony",
            Group::Jpiaco => "jpiaco",
            Group::Limits => "limits",
        }
    }
}

/// The values a parameter takes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// An integer in `lo..=hi`; with `auto`, also unset (`null`: a documented rule picks it).
    Int {
        /// Smallest value.
        lo: u64,
        /// Largest value.
        hi: u64,
        /// Whether `null` (auto) is allowed too.
        auto: bool,
    },
    /// A finite number from `lo` to `hi`; `open_lo` / `open_hi` leave that end out.
    Real {
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
        /// Whether `lo` itself is left out.
        open_lo: bool,
        /// Whether `hi` itself is left out.
        open_hi: bool,
    },
    /// One of these words.
    Choice(&'static [&'static str]),
    /// On or off: a switch that makes JPIACO of the classic colony (the classic board has
    /// every switch off).
    Switch,
}

impl Kind {
    /// What the kind allows, in words: "an integer in 1..=10000", "a number in (0, 1)".
    pub fn allowed(&self) -> String {
        match *self {
            Kind::Int { lo, hi, auto } => {
                let unset = if auto { ", or unset (auto)" } else { "" };
                format!("an integer in {lo}..={hi}{unset}")
            }
            Kind::Real {
                lo,
                hi,
                open_lo,
                open_hi,
            } => format!(
                "a number in {}{lo}, {hi}{}",
                if open_lo { '(' } else { '[' },
                if open_hi { ')' } else { ']' }
            ),
            Kind::Choice(words) => {
                // `"a" or "b"`; `"a", "b", "c" or "d"`.
                let quoted: Vec<String> = words.iter().map(|w| format!("{w:?}")).collect();
                match quoted.split_last() {
                    Some((last, rest)) if !rest.is_empty() => {
                        format!("{} or {last}", rest.join(", "))
                    }
                    _ => quoted.concat(),
                }
            }
            Kind::Switch => "true or false".into(),
        }
    }

    /// Whether `v` is a value of this kind (words are checked by their own parsers).
    fn admits(&self, v: &Value) -> bool {
        match (*self, v) {
            (Kind::Int { auto: true, .. }, Value::Null) => true,
            (Kind::Int { lo, hi, .. }, Value::Num(x)) => {
                x.is_finite() && x.fract() == 0.0 && *x >= lo as f64 && *x <= hi as f64
            }
            (
                Kind::Real {
                    lo,
                    hi,
                    open_lo,
                    open_hi,
                },
                Value::Num(x),
            ) => {
                x.is_finite()
                    && (if open_lo { *x > lo } else { *x >= lo })
                    && (if open_hi { *x < hi } else { *x <= hi })
            }
            (Kind::Choice(_), Value::Str(_)) | (Kind::Switch, Value::Bool(_)) => true,
            _ => false,
        }
    }
}

/// One parameter: its names, what it takes, where it belongs and what it means. `PARAMS`
/// lists them all; the setters by name, the CLI's flags, the page's form
/// (`Planner.paramSchema()`) and the table in docs/algorithm.md all come from it.
#[derive(Clone, Copy, Debug)]
pub struct Spec {
    /// The name in `setParams`, links and JSON.
    pub name: &'static str,
    /// The CLI flag, without `--`.
    pub flag: &'static str,
    /// A short label for a form.
    pub label: &'static str,
    /// Where a form groups it.
    pub group: Group,
    /// The values it takes, checked by the setters.
    pub kind: Kind,
    /// One line on what it does.
    pub meaning: &'static str,
}

const fn int(lo: u64, hi: u64) -> Kind {
    Kind::Int {
        lo,
        hi,
        auto: false,
    }
}

const fn real(lo: f64, hi: f64, open_lo: bool, open_hi: bool) -> Kind {
    Kind::Real {
        lo,
        hi,
        open_lo,
        open_hi,
    }
}

const fn spec(
    name: &'static str,
    flag: &'static str,
    label: &'static str,
    group: Group,
    kind: Kind,
    meaning: &'static str,
) -> Spec {
    Spec {
        name,
        flag,
        label,
        group,
        kind,
        meaning,
    }
}

/// Every parameter a user can set, in display order.
pub const PARAMS: &[Spec] = &[
    spec("ants", "ants", "ants m", Group::Colony, int(1, MAX_ANTS as u64), "ants per iteration"),
    spec("alpha", "alpha", "alpha", Group::Colony, real(0.0, MAX_EXPONENT, false, false), "pheromone exponent"),
    spec("beta", "beta", "beta", Group::Colony, real(0.0, MAX_EXPONENT, false, false), "heuristic exponent"),
    spec("rho", "rho", "rho (evaporation)", Group::Colony, real(0.0, 1.0, true, true), "evaporation rate"),
    spec("q", "q", "Q", Group::Colony, real(0.0, MAX_SCALE, true, false), "deposit constant Q"),
    spec("iterations", "iters", "iterations K", Group::Limits, int(1, MAX_ITERATIONS as u64), "iterations of a run (K; also the length of the Pau schedule)"),
    spec("tau0", "tau0", "tau0", Group::Colony, real(0.0, MAX_SCALE, true, false), "uniform initial pheromone"),
    spec("etaGoal", "eta-goal", "eta at goal", Group::Colony, real(0.0, MAX_SCALE, true, false), "heuristic value of a step onto the goal"),
    spec("rule", "rule", "movement rule", Group::Colony, Kind::Choice(&Rule::NAMES), "movement rule: strict (diagonals only past two free corners), cut (past any corner), 4 (no diagonals) or one (past at most one blocked corner)"),
    spec("deadEnd", "dead-end", "dead end", Group::Limits, Kind::Choice(&["die", "backtrack"]), "what an ant with no allowed neighbour does (both colonies)"),
    spec("maxSteps", "max-steps", "max steps", Group::Limits, Kind::Int { lo: 1, hi: u32::MAX as u64, auto: true }, "moves (forward and back) before an ant gives up; auto: 20x the optimal path's steps, doubled after each iteration with no path yet"),
    spec("maxBacktracks", "max-backtracks", "max back-steps", Group::Limits, Kind::Int { lo: 0, hi: u32::MAX as u64, auto: true }, "back-steps before a backtracking ant gives up; auto: no bound of its own"),
    spec("seed", "seed", "seed", Group::Limits, int(0, MAX_JS_SEED), "seed of the run's random stream"),
    spec("jpsSeed", "jps-seed", "JPS seeding", Group::Jpiaco, Kind::Switch, "improvement 1: JPS seeds the initial pheromone"),
    spec("gau", "gau", "Gau (seed factor)", Group::Jpiaco, real(1.0, MAX_SCALE, false, false), "seed cells get this many times the base pheromone"),
    spec("seedMode", "seed-mode", "seed cells", Group::Jpiaco, Kind::Choice(&["path", "jumpPoints"]), "which cells JPS seeding raises"),
    spec("turnHeuristic", "turn-heuristic", "Turn-aware heuristic", Group::Jpiaco, Kind::Switch, "improvement 2: the heuristic counts turns"),
    spec("turnWeight", "turn-weight", "turn weight", Group::Jpiaco, real(0.0, MAX_SCALE, false, false), "cost of one turn (field form) or of 45 degrees (paper form), in cells"),
    spec("rewardPunish", "reward-punish", "Reward and punishment", Group::Jpiaco, Kind::Switch, "improvement 3: adaptive reward of the best and punishment of the worst ant"),
    spec("pauMax", "pau-max", "Pau max", Group::Jpiaco, real(0.0, MAX_SCALE, false, false), "reward and punishment factor Pau in the first iteration"),
    spec("pauMin", "pau-min", "Pau min", Group::Jpiaco, real(0.0, MAX_SCALE, false, false), "Pau in the last iteration (at most pauMax)"),
    spec("maxMin", "max-min", "Max-Min bounds", Group::Jpiaco, Kind::Switch, "improvement 4: Max-Min pheromone bounds"),
    spec("fieldHeuristic", "field-heuristic", "Oracle: exact distance field (not JPIACO)", Group::Jpiaco, Kind::Switch, "oracle, off by default: the heuristic reads the exact distance-to-goal field, which hands the colony the answer (a reference row, not JPIACO)"),
    spec("seedFewestTurns", "seed-fewest-turns", "Seed the fewest-turn optimal path (ours)", Group::Jpiaco, Kind::Switch, "ours: seed the optimal path with the fewest turns"),
    spec("turnTieBreak", "turn-tie-break", "Fewer turns break length ties (ours)", Group::Jpiaco, Kind::Switch, "ours: an equally short path with fewer turns replaces the best"),
    spec("eliteDeposit", "elite-deposit", "Elitist deposit (Max-Min ant system)", Group::Jpiaco, Kind::Switch, "the Max-Min ant system's update: only the iteration's best ant and the best so far deposit (the paper's form runs it with maxMin)"),
    spec("reseedOnEdit", "reseed-on-edit", "Re-seed after an edit (ours)", Group::Jpiaco, Kind::Switch, "ours: after a map edit during a run, JPS seeds its new path again"),
    spec("detourHeuristic", "detour-heuristic", "Detour heuristic (ours)", Group::Jpiaco, Kind::Switch, "ours: a step is scored by the detour it adds against the octile distance to the goal"),
    spec("detourWeight", "detour-weight", "detour weight", Group::Jpiaco, real(0.0, MAX_SCALE, false, false), "cost of one cell of detour in the detour heuristic, in cells"),
    spec("seedAtBounds", "seed-at-bounds", "Seed at the Max-Min bounds (ours)", Group::Jpiaco, Kind::Switch, "ours: with Max-Min, seed cells start at tau_max, every other cell at tau_min"),
    spec("loopErasure", "loop-erasure", "Loop erasure (ours)", Group::Jpiaco, Kind::Switch, "ours: an arrived ant's path loses its loops before it deposits"),
    spec("pBestBounds", "p-best-bounds", "Max-Min bounds from pBest (ours)", Group::Jpiaco, Kind::Switch, "ours: tau_min from pBest, the best path's steps and the map's moves (Stutzle and Hoos)"),
    spec("pBest", "p-best", "pBest", Group::Jpiaco, real(0.0, 1.0, true, true), "chance of an ant on a field at the bounds walking the best path"),
];

/// The parameter called `name`, if there is one.
pub fn spec_of(name: &str) -> Option<&'static Spec> {
    PARAMS.iter().find(|s| s.name == name)
}

/// The parameter table as Markdown, for docs/algorithm.md (`jpiaco params` prints it; a
/// test checks that the file carries exactly this).
pub fn markdown_table() -> String {
    let mut out = String::from(
        "| name (JS / CLI) | group | default | allowed | meaning |\n| --- | --- | --- | --- | --- |\n",
    );
    for (spec, (_, default)) in PARAMS.iter().zip(Params::default().fields()) {
        let default = match default {
            Value::Num(x) => x.to_string(),
            Value::Str(s) => s,
            Value::Bool(b) => (if b { "on" } else { "off" }).to_string(),
            Value::Null => "auto".to_string(),
        };
        let allowed = match spec.kind {
            Kind::Switch => "on, off".to_string(),
            k => k.allowed(),
        };
        out += &format!(
            "| `{}` / `--{}` | {} | {default} | {allowed} | {} |\n",
            spec.name,
            spec.flag,
            spec.group.name(),
            spec.meaning
        );
    }
    out
}

/// The switches that make JPIACO of the classic colony, in table order: the paper's four
/// improvements, then this project's changes. The classic board runs with all of them off.
pub fn switches() -> impl Iterator<Item = &'static str> {
    PARAMS
        .iter()
        .filter(|s| s.kind == Kind::Switch)
        .map(|s| s.name)
}

/// The paper's four improvements; every other switch is a change of this project's.
pub const PAPER_SWITCHES: &[&str] = &["jpsSeed", "turnHeuristic", "rewardPunish", "maxMin"];

/// The Max-Min ant system's own update rule (Stutzle and Hoos, 2000): only the
/// iteration's best ant and the best path so far deposit. The paper's improvement 4 takes
/// the Max-Min ant system; its form runs the bounds with this update, as that system
/// does. With every ant depositing, each cell many ants cross reaches `tau_max` and the
/// bounds flatten the field (docs/algorithm.md, item 8).
pub const MMAS_UPDATE: &str = "eliteDeposit";

/// The switches newer than the share link and run report formats, each inert when off: a
/// link or report that does not name one ran without it.
pub const ADDED_SWITCHES: &[&str] = &[
    "detourHeuristic",
    "seedAtBounds",
    "loopErasure",
    "pBestBounds",
];

/// The switches that act only when the map changes during a run: on a fixed map their
/// ablation is the defaults, so the suite's ablation leaves them out.
pub const EDIT_SWITCHES: &[&str] = &["reseedOnEdit"];

/// The switches that change how JPS seeds and nothing else: with seeding off their
/// ablation is the seedless defaults.
pub const SEED_SWITCHES: &[&str] = &["jpsSeed", "seedFewestTurns", "seedAtBounds"];

impl Params {
    /// Sets one field by its user-facing name, checking it against its `Spec` (type and
    /// range; `validate` adds the one rule between fields, `pauMin <= pauMax`).
    pub fn set_field(&mut self, name: &str, v: &Value) -> Result<(), ParamError> {
        let spec = spec_of(name).ok_or_else(|| {
            let known: Vec<&str> = PARAMS.iter().map(|s| s.name).collect();
            ParamError::new(
                "params",
                format!("unknown parameter {name:?}; known: {}", known.join(", ")),
            )
        })?;
        let field = spec.name;
        if !spec.kind.admits(v) {
            return Err(ParamError::new(
                field,
                format!("must be {}, got {v}", spec.kind.allowed()),
            ));
        }
        // `admits` has checked the type and range, so these read the value as it is.
        let num = match v {
            Value::Num(x) => *x,
            _ => f64::NAN,
        };
        let auto = (!matches!(v, Value::Null)).then_some(num as u32);
        let on = matches!(v, Value::Bool(true));
        let word = match v {
            Value::Str(s) => s.as_str(),
            _ => "",
        };
        let choice = |r: Result<(), String>| r.map_err(|m| ParamError::new(field, m));
        match field {
            "ants" => self.ants = num as u32,
            "alpha" => self.alpha = num,
            "beta" => self.beta = num,
            "rho" => self.rho = num,
            "q" => self.q = num,
            "iterations" => self.iterations = num as u32,
            "tau0" => self.tau0 = num,
            "etaGoal" => self.eta_goal = num,
            "rule" => choice(Rule::parse(word).map(|r| self.rule = r))?,
            "deadEnd" => choice(DeadEnd::parse(word).map(|d| self.dead_end = d))?,
            "maxSteps" => self.max_steps = auto,
            "maxBacktracks" => self.max_backtracks = auto,
            "seed" => self.seed = num as u64,
            "jpsSeed" => self.jps_seed = on,
            "gau" => self.gau = num,
            "seedMode" => choice(SeedMode::parse(word).map(|m| self.seed_mode = m))?,
            "turnHeuristic" => self.turn_heuristic = on,
            "turnWeight" => self.turn_weight = num,
            "rewardPunish" => self.reward_punish = on,
            "pauMax" => self.pau_max = num,
            "pauMin" => self.pau_min = num,
            "maxMin" => self.max_min = on,
            "fieldHeuristic" => self.field_heuristic = on,
            "seedFewestTurns" => self.seed_fewest_turns = on,
            "turnTieBreak" => self.turn_tie_break = on,
            "eliteDeposit" => self.elite_deposit = on,
            "reseedOnEdit" => self.reseed_on_edit = on,
            "detourHeuristic" => self.detour_heuristic = on,
            "detourWeight" => self.detour_weight = num,
            "seedAtBounds" => self.seed_at_bounds = on,
            "loopErasure" => self.loop_erasure = on,
            "pBestBounds" => self.p_best_bounds = on,
            "pBest" => self.p_best = num,
            _ => unreachable!("every parameter of PARAMS is handled"),
        }
        Ok(())
    }

    /// Applies several fields at once: all or nothing. On error `self` is unchanged.
    pub fn with_fields<'a>(
        &self,
        fields: impl IntoIterator<Item = (&'a str, Value)>,
    ) -> Result<Params, ParamError> {
        let mut p = self.clone();
        for (k, v) in fields {
            p.set_field(k, &v)?;
        }
        p.validate()?;
        Ok(p)
    }

    /// Every field by its user-facing name.
    pub fn fields(&self) -> Vec<(&'static str, Value)> {
        let n = Value::Num;
        let opt = |o: Option<u32>| o.map_or(Value::Null, |v| Value::Num(v as f64));
        vec![
            ("ants", n(self.ants as f64)),
            ("alpha", n(self.alpha)),
            ("beta", n(self.beta)),
            ("rho", n(self.rho)),
            ("q", n(self.q)),
            ("iterations", n(self.iterations as f64)),
            ("tau0", n(self.tau0)),
            ("etaGoal", n(self.eta_goal)),
            ("rule", Value::Str(self.rule.name().into())),
            ("deadEnd", Value::Str(self.dead_end.name().into())),
            ("maxSteps", opt(self.max_steps)),
            ("maxBacktracks", opt(self.max_backtracks)),
            ("seed", n(self.seed as f64)),
            ("jpsSeed", Value::Bool(self.jps_seed)),
            ("gau", n(self.gau)),
            ("seedMode", Value::Str(self.seed_mode.name().into())),
            ("turnHeuristic", Value::Bool(self.turn_heuristic)),
            ("turnWeight", n(self.turn_weight)),
            ("rewardPunish", Value::Bool(self.reward_punish)),
            ("pauMax", n(self.pau_max)),
            ("pauMin", n(self.pau_min)),
            ("maxMin", Value::Bool(self.max_min)),
            ("fieldHeuristic", Value::Bool(self.field_heuristic)),
            ("seedFewestTurns", Value::Bool(self.seed_fewest_turns)),
            ("turnTieBreak", Value::Bool(self.turn_tie_break)),
            ("eliteDeposit", Value::Bool(self.elite_deposit)),
            ("reseedOnEdit", Value::Bool(self.reseed_on_edit)),
            ("detourHeuristic", Value::Bool(self.detour_heuristic)),
            ("detourWeight", n(self.detour_weight)),
            ("seedAtBounds", Value::Bool(self.seed_at_bounds)),
            ("loopErasure", Value::Bool(self.loop_erasure)),
            ("pBestBounds", Value::Bool(self.p_best_bounds)),
            ("pBest", n(self.p_best)),
        ]
    }
}

#[cfg(test)]
mod field_tests {
    use super::*;

    #[test]
    fn fields_round_trip() {
        let p = Params {
            ants: 7,
            rule: Rule::Cut,
            max_steps: Some(99),
            seed: 12345,
            ..Params::classic()
        };
        let back = Params::default().with_fields(p.fields()).unwrap();
        assert_eq!(back, p);
        let names: Vec<&str> = p.fields().iter().map(|(n, _)| *n).collect();
        let table: Vec<&str> = PARAMS.iter().map(|s| s.name).collect();
        assert_eq!(names, table, "fields() follows PARAMS");
    }

    #[test]
    fn bad_fields_leave_params_alone() {
        let p = Params::default();
        for (k, v, field) in [
            ("bogus", Value::Num(1.0), "params"),
            ("ants", Value::Num(2.5), "ants"),
            ("ants", Value::Num(-1.0), "ants"),
            ("ants", Value::Str("5".into()), "ants"),
            ("alpha", Value::Num(f64::NAN), "alpha"),
            ("alpha", Value::Num(-1.0), "alpha"),
            ("rule", Value::Str("diag".into()), "rule"),
            ("jpsSeed", Value::Num(1.0), "jpsSeed"),
            ("seed", Value::Num(1e300), "seed"),
        ] {
            let e = p.with_fields([(k, v)]).unwrap_err();
            assert_eq!(e.field, field, "{e}");
        }
        let e = p
            .with_fields([("ants", Value::Num(3.0)), ("rho", Value::Num(2.0))])
            .unwrap_err();
        assert_eq!(e.field, "rho");
    }
}
