//! The colony's parameters as one validated struct, each declared once with its row of the
//! parameter table.

use crate::colony::schema::{auto, int, one_of, real, word, FieldValue};
pub use crate::colony::schema::{Group, Kind, Spec, Value};
pub use crate::error::ParamError;
use crate::grid::clearance::{Inflation, MAX_COST_SCALING, MAX_RADIUS_CELLS};
use crate::grid::Rule;
pub use crate::rng::MAX_JS_SEED;
use crate::search::turn_limited::TurnLimit;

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
    /// Every policy, in the table's order.
    pub const ALL: [DeadEnd; 2] = [DeadEnd::Die, DeadEnd::Backtrack];
    /// The policies' names, in the table's order.
    pub const NAMES: [&'static str; 2] = [DeadEnd::Die.name(), DeadEnd::Backtrack.name()];

    /// The policy's name in the CLI, links and the page (`die` or `backtrack`).
    pub const fn name(self) -> &'static str {
        match self {
            DeadEnd::Die => "die",
            DeadEnd::Backtrack => "backtrack",
        }
    }
    /// Reads a name written by [`DeadEnd::name`]; the error lists the accepted names.
    pub fn parse(s: &str) -> Result<Self, String> {
        let found = DeadEnd::ALL.into_iter().find(|d| d.name() == s);
        found.ok_or_else(|| format!("must be {}, got {s:?}", one_of(&DeadEnd::NAMES)))
    }
}

impl FieldValue for TurnLimit {
    fn read(v: &Value) -> Result<TurnLimit, String> {
        let deg = match v {
            Value::Num(x) => *x,
            _ => f64::NAN,
        };
        TurnLimit::from_degrees(deg as u32)
            .ok()
            .filter(|_| deg.fract() == 0.0)
            .ok_or_else(|| format!("must be 45, 90, 135 or 180 degrees, got {deg}"))
    }
    fn value(&self) -> Value {
        Value::Num(self.degrees() as f64)
    }
}

impl FieldValue for DeadEnd {
    fn read(v: &Value) -> Result<DeadEnd, String> {
        DeadEnd::parse(word(v))
    }
    fn value(&self) -> Value {
        Value::Str(self.name().into())
    }
}

/// Which cells JPS seeding raises. Its default is [`DEFAULT_SEED_MODE`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeedMode {
    /// The jump points of the JPS path (the paper's form).
    JumpPoints,
    /// Every cell of the JPS path.
    Path,
}

impl Default for SeedMode {
    fn default() -> SeedMode {
        DEFAULT_SEED_MODE
    }
}

impl SeedMode {
    /// Every mode, in declaration order (the order a parse error lists them in).
    pub const ALL: [SeedMode; 2] = [SeedMode::JumpPoints, SeedMode::Path];
    /// The modes' names in the table's order: the default first.
    pub const NAMES: [&'static str; 2] = [SeedMode::Path.name(), SeedMode::JumpPoints.name()];

    /// The mode's name in the CLI, links and the page (`jumpPoints` or `path`).
    pub const fn name(self) -> &'static str {
        match self {
            SeedMode::JumpPoints => "jumpPoints",
            SeedMode::Path => "path",
        }
    }
    /// Reads a name written by [`SeedMode::name`] (also `jump-points`, `jump_points`).
    pub fn parse(s: &str) -> Result<Self, String> {
        if matches!(s, "jump-points" | "jump_points") {
            return Ok(SeedMode::JumpPoints);
        }
        let found = SeedMode::ALL.into_iter().find(|m| m.name() == s);
        found.ok_or_else(|| {
            let names = SeedMode::ALL.map(SeedMode::name);
            format!("must be {}, got {s:?}", one_of(&names))
        })
    }
}

impl FieldValue for SeedMode {
    fn read(v: &Value) -> Result<SeedMode, String> {
        SeedMode::parse(word(v))
    }
    fn value(&self) -> Value {
        Value::Str(self.name().into())
    }
}

/// Which `eta` the ants use (docs/algorithm.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Heuristic {
    /// `eta_ij = 1 / d(j, G)` (classic).
    Distance,
    /// `eta_ij = 1 / (d(j, G) + turnWeight * theta_ij / 45deg)` (improvement 2).
    DistanceTurns,
    /// `eta_ij = 1 / (1 + detourWeight * detour_ij)` (the detour heuristic).
    Detour,
    /// `eta_ij = 1 / (1 + detourWeight * detour_ij + turnWeight * extra_ij)` (detour and
    /// the step's own turn).
    DetourTurns,
    /// `eta_ij = 1 / (1 + regret_ij)` (the field heuristic, the oracle).
    Field,
    /// `eta_ij = 1 / (1 + regret_ij + turnWeight * extra_ij)` (field and turns).
    FieldTurns,
}

impl Heuristic {
    /// The name JavaScript sees: `distance`, `distanceTurns`, `detour`, `detourTurns`,
    /// `field`, `fieldTurns`.
    pub fn name(self) -> &'static str {
        match self {
            Heuristic::Distance => "distance",
            Heuristic::DistanceTurns => "distanceTurns",
            Heuristic::Detour => "detour",
            Heuristic::DetourTurns => "detourTurns",
            Heuristic::Field => "field",
            Heuristic::FieldTurns => "fieldTurns",
        }
    }
}

/// Declares every parameter once, its field (doc, type, default) and its row of `PARAMS`
/// (name, flag, label, group, kind, switch sets, meaning): out of that come the struct, its
/// defaults, the table, the setter by name and `Params::fields`.
macro_rules! parameters {
    ($(
        $(#[doc = $doc:literal])*
        $field:ident: $ty:ty = $default:expr;
        $name:literal, $flag:literal, $label:literal, $group:ident, $kind:expr, $sets:expr,
        $meaning:literal;
    )*) => {
        /// Every setting of a run. `Params::default()` is JPIACO with all four improvements
        /// on; `Params::classic()` is the classic ACO of docs/algorithm.md.
        #[derive(Clone, Debug, PartialEq)]
        pub struct Params {
            $($(#[doc = $doc])* pub $field: $ty,)*
        }

        impl Default for Params {
            fn default() -> Params {
                Params { $($field: $default,)* }
            }
        }

        /// Every parameter a user can set, in display order.
        pub const PARAMS: &[Spec] = &[$(Spec {
            name: $name,
            flag: $flag,
            label: $label,
            group: Group::$group,
            kind: $kind,
            meaning: $meaning,
        },)*];

        /// Each parameter's name with the switch sets it belongs to, in table order.
        const SETS: &[(&str, u8)] = &[$(($name, $sets),)*];

        impl Params {
            /// Stores an admitted value in the field called `name` (a parameter of
            /// `PARAMS`); the error is a word's own.
            fn store(&mut self, name: &str, v: &Value) -> Result<(), String> {
                match name {
                    $($name => self.$field = FieldValue::read(v)?,)*
                    _ => unreachable!("every parameter of PARAMS is handled"),
                }
                Ok(())
            }

            /// Every field by its user-facing name.
            pub fn fields(&self) -> Vec<(&'static str, Value)> {
                vec![$(($name, self.$field.value()),)*]
            }
        }
    };
}

/// The switch sets (bits of `SETS`): the paper's four improvements ([`PAPER_SWITCHES`]),
/// the switches newer than links ([`ADDED_SWITCHES`]), those that act on map edits only
/// ([`EDIT_SWITCHES`]) or on seeding only ([`SEED_SWITCHES`]), and the Max-Min ant
/// system's update ([`MMAS_UPDATE`]).
const PAPER: u8 = 1;
const ADDED: u8 = 2;
const EDIT: u8 = 4;
const SEED: u8 = 8;
const MMAS: u8 = 16;

parameters! {
    /// Ants per iteration, `m`.
    ants: u32 = 50;
    "ants", "ants", "ants m", Colony, int(1, MAX_ANTS as u64), 0,
    "ants per iteration";
    /// Pheromone exponent.
    alpha: f64 = 1.0;
    "alpha", "alpha", "alpha", Colony, real(0.0, MAX_EXPONENT, false, false), 0,
    "pheromone exponent";
    /// Heuristic exponent.
    beta: f64 = 7.0;
    "beta", "beta", "beta", Colony, real(0.0, MAX_EXPONENT, false, false), 0,
    "heuristic exponent";
    /// Evaporation rate, in (0, 1).
    rho: f64 = 0.3;
    "rho", "rho", "rho (evaporation)", Colony, real(0.0, 1.0, true, true), 0,
    "evaporation rate";
    /// Deposit constant `Q`.
    q: f64 = 1.0;
    "q", "q", "Q", Colony, real(0.0, MAX_SCALE, true, false), 0,
    "deposit constant Q";
    /// Iterations of a run, `K` (also the length of the `Pau` schedule).
    iterations: u32 = 100;
    "iterations", "iters", "iterations K", Limits, int(1, MAX_ITERATIONS as u64), 0,
    "iterations of a run (K; also the length of the Pau schedule)";
    /// Uniform initial pheromone of the classic colony.
    tau0: f64 = 1.0;
    "tau0", "tau0", "tau0", Colony, real(0.0, MAX_SCALE, true, false), 0,
    "uniform initial pheromone";
    /// Heuristic value of a step onto the goal.
    eta_goal: f64 = 100.0;
    "etaGoal", "eta-goal", "eta at goal", Colony, real(0.0, MAX_SCALE, true, false), 0,
    "heuristic value of a step onto the goal";
    /// The diagonal rule the ants, JPS and the optimum all share.
    rule: Rule = Rule::Strict;
    "rule", "rule", "movement rule", Colony, Kind::Choice(&Rule::NAMES), 0,
    "movement rule: strict (diagonals only past two free corners), cut (past any corner), 4 (no diagonals) or one (past at most one blocked corner)";
    /// The sharpest turn one step may make: the exact optimum, the seed and both colonies'
    /// ants keep to it (a robot that cannot turn on the spot).
    max_turn: TurnLimit = TurnLimit::NONE;
    "maxTurn", "max-turn", "turn limit (deg)", Colony, int(45, 180), 0,
    "the sharpest turn one step may make, in degrees: 45, 90, 135 or 180 (no limit); the exact optimum and both colonies keep to it";
    /// The robot's radius in cells: a free cell with a wall cell's centre within it is
    /// closed, and every search and both colonies plan on the open cells
    /// ([`crate::grid::clearance`]).
    robot_radius: f64 = 0.0;
    "robotRadius", "robot-radius", "robot radius (cells)", Colony, real(0.0, MAX_RADIUS_CELLS, false, false), 0,
    "the robot's radius in cells (the CLI takes metres on a ROS map): a free cell with a wall cell's centre within it is closed to the robot; every search and both colonies plan on the open cells";
    /// nav2's `inflation_radius`, in cells: free cells this near a wall cost more, by
    /// nav2's exponential decay, so paths keep off walls where they can
    /// ([`crate::grid::clearance::Inflation`]); 0 for no margin.
    inflation_radius: f64 = 0.0;
    "inflationRadius", "inflation-radius", "inflation radius (cells)", Colony, real(0.0, MAX_RADIUS_CELLS, false, false), 0,
    "nav2's inflation_radius in cells (the CLI takes metres on a ROS map): free cells within it of a wall cost more, decaying with the distance, so paths keep off walls where they can; 0 for none";
    /// nav2's `cost_scaling_factor`, per cell: how fast the margin's cost decays.
    cost_scaling: f64 = DEFAULT_COST_SCALING;
    "costScaling", "cost-scaling", "cost scaling (per cell)", Colony, real(0.0, MAX_COST_SCALING, true, false), 0,
    "nav2's cost_scaling_factor per cell (the CLI takes it per metre on a ROS map; nav2's default 10 per metre at 5 cm a cell is 0.5): how fast the inflation cost decays away from a wall";
    /// What an ant with no allowed neighbour does (both colonies).
    dead_end: DeadEnd = DeadEnd::default();
    "deadEnd", "dead-end", "dead end", Limits, Kind::Choice(&DeadEnd::NAMES), 0,
    "what an ant with no allowed neighbour does (both colonies)";
    /// Moves (forward and back) before an ant gives up; `None` means
    /// `max(MOVE_BUDGET_FACTOR * steps of the optimal path, W + H)`, multiplied by
    /// `MOVE_BUDGET_GROWTH` after each iteration until the first ant arrives, up to
    /// `MOVE_BUDGET_CAP_PER_CELL` moves per free cell.
    max_steps: Option<u32> = None;
    "maxSteps", "max-steps", "max steps", Limits, auto(1), 0,
    "moves (forward and back) before an ant gives up; auto: 20x the optimal path's steps, doubled after each iteration with no path yet";
    /// Back-steps before a backtracking ant gives up; `None` means no bound of its own
    /// (the move budget still ends every walk).
    max_backtracks: Option<u32> = None;
    "maxBacktracks", "max-backtracks", "max back-steps", Limits, auto(0), 0,
    "back-steps before a backtracking ant gives up; auto: no bound of its own";
    /// 64-bit seed of the run's random stream.
    seed: u64 = 1;
    "seed", "seed", "seed", Limits, int(0, MAX_JS_SEED), 0,
    "seed of the run's random stream";
    /// Improvement 1: JPS seeding of the initial pheromone.
    jps_seed: bool = true;
    "jpsSeed", "jps-seed", "JPS seeding", Jpiaco, Kind::Switch, PAPER | SEED,
    "improvement 1: JPS seeds the initial pheromone";
    /// Seed cells get `gau` times the base pheromone.
    gau: f64 = DEFAULT_GAU;
    "gau", "gau", "Gau (seed factor)", Jpiaco, real(1.0, MAX_SCALE, false, false), 0,
    "seed cells get this many times the base pheromone";
    /// Which cells of the seeded path get the raised pheromone.
    seed_mode: SeedMode = DEFAULT_SEED_MODE;
    "seedMode", "seed-mode", "seed cells", Jpiaco, Kind::Choice(&SeedMode::NAMES), 0,
    "which cells JPS seeding raises";
    /// Improvement 2: turn-aware heuristic.
    turn_heuristic: bool = true;
    "turnHeuristic", "turn-heuristic", "Turn-aware heuristic", Jpiaco, Kind::Switch, PAPER,
    "improvement 2: the heuristic counts turns";
    /// Weight of one 45-degree turn, in cells of distance.
    turn_weight: f64 = DEFAULT_TURN_WEIGHT;
    "turnWeight", "turn-weight", "turn weight", Jpiaco, real(0.0, MAX_SCALE, false, false), 0,
    "cost of one turn (field form) or of 45 degrees (paper form), in cells";
    /// Improvement 3: adaptive reward and punishment.
    reward_punish: bool = true;
    "rewardPunish", "reward-punish", "Reward and punishment", Jpiaco, Kind::Switch, PAPER,
    "improvement 3: adaptive reward of the best and punishment of the worst ant";
    /// `Pau` in the first iteration.
    pau_max: f64 = DEFAULT_PAU_MAX;
    "pauMax", "pau-max", "Pau max", Jpiaco, real(0.0, MAX_SCALE, false, false), 0,
    "reward and punishment factor Pau in the first iteration";
    /// `Pau` in the last iteration.
    pau_min: f64 = DEFAULT_PAU_MIN;
    "pauMin", "pau-min", "Pau min", Jpiaco, real(0.0, MAX_SCALE, false, false), 0,
    "Pau in the last iteration (at most pauMax)";
    /// Improvement 4: Max-Min pheromone bounds.
    max_min: bool = true;
    "maxMin", "max-min", "Max-Min bounds", Jpiaco, Kind::Switch, PAPER,
    "improvement 4: Max-Min pheromone bounds";
    /// Beyond the paper: the heuristic reads the exact distance-to-goal field (one
    /// Dijkstra from the goal) and scores a step by the distance it gives away.
    field_heuristic: bool = false;
    "fieldHeuristic", "field-heuristic", "Oracle: exact distance field (not JPIACO)", Jpiaco, Kind::Switch, 0,
    "oracle, off by default: the heuristic reads the exact distance-to-goal field, which hands the colony the answer (a reference row, not JPIACO)";
    /// Beyond the paper: seed the optimal path with the fewest turns (an exact search)
    /// instead of the path JPS happens to return.
    seed_fewest_turns: bool = true;
    "seedFewestTurns", "seed-fewest-turns", "Seed the fewest-turn optimal path (ours)", Jpiaco, Kind::Switch, SEED,
    "ours: seed the optimal path with the fewest turns";
    /// Beyond the paper: a path as short as the best so far (to the last bit) but with
    /// fewer turns replaces it, and the iteration's best ant is chosen the same way.
    turn_tie_break: bool = true;
    "turnTieBreak", "turn-tie-break", "Fewer turns break length ties (ours)", Jpiaco, Kind::Switch, 0,
    "ours: an equally short path with fewer turns replaces the best";
    /// Beyond the paper: only the iteration's best ant and the best path so far deposit
    /// (the Max-Min ant system's rule) instead of every arrived ant.
    elite_deposit: bool = true;
    "eliteDeposit", "elite-deposit", "Elitist deposit (Max-Min ant system)", Jpiaco, Kind::Switch, MMAS,
    "the Max-Min ant system's update: only the iteration's best ant and the best so far deposit (the paper's form runs it with maxMin)";
    /// Beyond the paper: after a map edit during a run (`Colony::edit`), the new seed path
    /// is raised again.
    reseed_on_edit: bool = true;
    "reseedOnEdit", "reseed-on-edit", "Re-seed after an edit (ours)", Jpiaco, Kind::Switch, EDIT,
    "ours: after a map edit during a run, JPS seeds its new path again";
    /// Beyond the paper: a step is scored by the detour it adds against the octile
    /// distance to the goal (`1 + regret`), which tells neighbours apart at any distance
    /// from the goal and knows no walls, instead of the paper's `1 / d(j, G)`.
    detour_heuristic: bool = true;
    "detourHeuristic", "detour-heuristic", "Detour heuristic (ours)", Jpiaco, Kind::Switch, ADDED,
    "ours: a step is scored by the detour it adds against the octile distance to the goal";
    /// Cost of one cell of detour in the detour heuristic, in cells: below 1 the
    /// heuristic leans less on a map it cannot see, and the pheromone (the seed) more.
    detour_weight: f64 = DEFAULT_DETOUR_WEIGHT;
    "detourWeight", "detour-weight", "detour weight", Jpiaco, real(0.0, MAX_SCALE, false, false), 0,
    "cost of one cell of detour in the detour heuristic, in cells";
    /// Beyond the paper: with Max-Min bounds, JPS seeding lays `tau_max` on the seed cells
    /// and `tau_min` on every other free cell, so the seed keeps its lead after the first
    /// clamp (which levels `gau x tau_max` down to `tau_max`).
    seed_at_bounds: bool = true;
    "seedAtBounds", "seed-at-bounds", "Seed at the Max-Min bounds (ours)", Jpiaco, Kind::Switch, ADDED | SEED,
    "ours: with Max-Min, seed cells start at tau_max, every other cell at tau_min";
    /// Beyond the paper: an arrived ant's path loses every loop, where it came back next
    /// to a cell it had passed (one allowed move joins them), before it deposits.
    loop_erasure: bool = true;
    "loopErasure", "loop-erasure", "Loop erasure (ours)", Jpiaco, Kind::Switch, ADDED,
    "ours: an arrived ant's path loses its loops before it deposits";
    /// Beyond the paper (Stutzle and Hoos, 2000): Max-Min's `tau_min` is set so that an ant
    /// on a field at the bounds walks the best path with probability `p_best`, from that
    /// path's steps and the map's mean number of moves, instead of `tau_max / (2 max(W, H))`.
    p_best_bounds: bool = true;
    "pBestBounds", "p-best-bounds", "Max-Min bounds from pBest (ours)", Jpiaco, Kind::Switch, ADDED,
    "ours: tau_min from pBest, the best path's steps and the map's moves (Stutzle and Hoos)";
    /// The probability `p_best_bounds` aims at.
    p_best: f64 = DEFAULT_P_BEST;
    "pBest", "p-best", "pBest", Jpiaco, real(0.0, 1.0, true, true), 0,
    "chance of an ant on a field at the bounds walking the best path";
}

impl Params {
    /// Which `eta` the ants use, from the three heuristic switches: the field heuristic
    /// overrides the detour heuristic, and the turn-aware switch adds each form's turn term.
    pub fn heuristic(&self) -> Heuristic {
        match (
            self.field_heuristic,
            self.detour_heuristic,
            self.turn_heuristic,
        ) {
            (false, false, false) => Heuristic::Distance,
            (false, false, true) => Heuristic::DistanceTurns,
            (false, true, false) => Heuristic::Detour,
            (false, true, true) => Heuristic::DetourTurns,
            (true, _, false) => Heuristic::Field,
            (true, _, true) => Heuristic::FieldTurns,
        }
    }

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

    /// The safety margin these parameters ask for.
    pub fn inflation(&self) -> Inflation {
        Inflation {
            radius: self.inflation_radius,
            scaling: self.cost_scaling,
        }
    }

    /// Whether the map a colony plans on differs from the painted one: a robot with a
    /// radius or a safety margin.
    pub fn robot(&self) -> bool {
        self.robot_radius > 0.0 || self.inflation_radius > 0.0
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

/// Defaults of the improvements, chosen with `scripts/tune.sh` (a grid of `jpiaco compare`
/// runs; see docs/colony-quality.md). Seeding the whole JPS path is this project's change
/// to the paper's jump-point seeding: it brings the colony's mean best length closer to the
/// optimum (docs/colony-quality.md, Table 2 on classic20).
pub const DEFAULT_SEED_MODE: SeedMode = SeedMode::Path;
/// Default `costScaling`: nav2's default `cost_scaling_factor` (10 per metre) at the usual
/// 5 cm a cell.
pub const DEFAULT_COST_SCALING: f64 = 0.5;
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
/// (see `max_steps`; docs/algorithm.md says why this many). An iteration's cost grows
/// linearly with it.
pub const MOVE_BUDGET_FACTOR: u32 = 20;

/// With the default budget, each iteration that ends with no ant arrived yet multiplies the
/// budget by this, up to `MOVE_BUDGET_CAP_PER_CELL` moves per free cell; once an ant has
/// arrived the budget stays, so a map where ants arrive early keeps the small budget.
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

/// How many parameters belong to switch set `set`.
const fn count_in(set: u8) -> usize {
    let (mut i, mut n) = (0, 0);
    while i < SETS.len() {
        n += (SETS[i].1 & set != 0) as usize;
        i += 1;
    }
    n
}

/// The names of the `N` parameters in switch set `set`, in table order.
const fn names_in<const N: usize>(set: u8) -> [&'static str; N] {
    let mut out = [""; N];
    let (mut i, mut n) = (0, 0);
    while i < SETS.len() {
        if SETS[i].1 & set != 0 {
            out[n] = SETS[i].0;
            n += 1;
        }
        i += 1;
    }
    out
}

/// The paper's four improvements; every other switch is a change of this project's.
pub const PAPER_SWITCHES: &[&str] = &names_in::<{ count_in(PAPER) }>(PAPER);

/// The Max-Min ant system's own update rule (Stutzle and Hoos, 2000): only the
/// iteration's best ant and the best path so far deposit. The paper's improvement 4 takes
/// the Max-Min ant system; its form runs the bounds with this update, as that system
/// does. With every ant depositing, each cell many ants cross reaches `tau_max` and the
/// bounds flatten the field (docs/algorithm.md, item 8).
pub const MMAS_UPDATE: &str = names_in::<1>(MMAS)[0];

/// The switches newer than the share link and run report formats, each inert when off: a
/// link or report that does not name one ran without it.
pub const ADDED_SWITCHES: &[&str] = &names_in::<{ count_in(ADDED) }>(ADDED);

/// The switches that act only when the map changes during a run: on a fixed map their
/// ablation is the defaults, so the suite's ablation leaves them out.
pub const EDIT_SWITCHES: &[&str] = &names_in::<{ count_in(EDIT) }>(EDIT);

/// The switches that change how JPS seeds and nothing else: with seeding off their
/// ablation is the seedless defaults.
pub const SEED_SWITCHES: &[&str] = &names_in::<{ count_in(SEED) }>(SEED);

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
        // `admits` has checked the type and range, so the field reads the value as it is.
        self.store(field, v).map_err(|m| ParamError::new(field, m))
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
}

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

    #[test]
    fn switch_sets_and_names_come_from_one_place() {
        let paper = "jpsSeed turnHeuristic rewardPunish maxMin";
        assert_eq!(PAPER_SWITCHES.join(" "), paper);
        let added = "detourHeuristic seedAtBounds loopErasure pBestBounds";
        assert_eq!(ADDED_SWITCHES.join(" "), added);
        assert_eq!(EDIT_SWITCHES.join(" "), "reseedOnEdit");
        let seed = "jpsSeed seedFewestTurns seedAtBounds";
        assert_eq!(SEED_SWITCHES.join(" "), seed);
        assert_eq!(MMAS_UPDATE, "eliteDeposit");
        assert_eq!(SeedMode::default(), Params::default().seed_mode);
        let e = SeedMode::parse("x").unwrap_err();
        assert_eq!(e, r#"must be "jumpPoints" or "path", got "x""#);
        let e = DeadEnd::parse("x").unwrap_err();
        assert_eq!(e, r#"must be "die" or "backtrack", got "x""#);
    }
}
