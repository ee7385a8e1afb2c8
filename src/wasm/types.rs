//! The TypeScript declarations of the objects the API takes and returns.
//!
//! They are added to the package's `.d.ts` (`tests/ts` type-checks an example against
//! them).

use wasm_bindgen::prelude::*;

// The TypeScript types of the objects the API takes and returns, named by the
// `unchecked_param_type` / `unchecked_return_type` attributes below (tests/ts compiles an
// example against them). The fields follow `stats_object`, `search_object`, `find_path`,
// `ant_paths`, `param_schema` and `Params::fields()`.
#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &str = r#"
/** The movement rule: `"strict"` (diagonals only past two free corners), `"cut"` (past any
 * corner), `"4"` (no diagonals) or `"one"` (past at most one blocked corner). */
export type Rule = "strict" | "cut" | "4" | "one";
/** What an ant with no allowed neighbour does. */
export type DeadEnd = "die" | "backtrack";
/** Which cells JPS seeding raises. */
export type SeedMode = "path" | "jumpPoints";
/** Map text formats of `toMapText` (`"map"` and `"txt"` are other names of the two). */
export type MapFormat = "movingai" | "matrix" | "map" | "txt";
/** The exact search of `findPath`. */
export type Algo = "jps" | "astar" | "jps2" | "jpsplus" | "jps2plus";

/** Every parameter by its name (`params()`; `setParams` takes a part of it). */
export interface Params {
    ants: number;
    alpha: number;
    beta: number;
    rho: number;
    q: number;
    iterations: number;
    tau0: number;
    etaGoal: number;
    rule: Rule;
    deadEnd: DeadEnd;
    /** `null`: auto. */
    maxSteps: number | null;
    /** `null`: auto (no bound of its own). */
    maxBacktracks: number | null;
    seed: number;
    jpsSeed: boolean;
    gau: number;
    seedMode: SeedMode;
    turnHeuristic: boolean;
    turnWeight: number;
    rewardPunish: boolean;
    pauMax: number;
    pauMin: number;
    maxMin: boolean;
    fieldHeuristic: boolean;
    seedFewestTurns: boolean;
    turnTieBreak: boolean;
    eliteDeposit: boolean;
    reseedOnEdit: boolean;
    detourHeuristic: boolean;
    detourWeight: number;
    seedAtBounds: boolean;
    loopErasure: boolean;
    pBestBounds: boolean;
    pBest: number;
}

/** The name of a switch (a boolean parameter), as `switches()` lists them. */
export type SwitchName = {
    [K in keyof Params]-?: Params[K] extends boolean ? K : never;
}[keyof Params];

/** Where a form groups a parameter. */
export type ParamGroup = "colony" | "jpiaco" | "limits";

/** What every entry of `paramSchema()` has. */
export interface ParamSpecBase {
    name: keyof Params;
    /** The CLI flag, e.g. `"--ants"`. */
    flag: `--${string}`;
    label: string;
    group: ParamGroup;
    meaning: string;
    /** What the parameter takes, in words. */
    allowed: string;
}
/** An integer parameter in `min..=max`; with `auto`, `null` too. */
export interface IntParamSpec extends ParamSpecBase {
    kind: "int";
    min: number;
    max: number;
    auto: boolean;
    default: number | null;
}
/** A number parameter from `min` to `max`; `minOpen` / `maxOpen` leave that end out. */
export interface RealParamSpec extends ParamSpecBase {
    kind: "real";
    min: number;
    max: number;
    minOpen: boolean;
    maxOpen: boolean;
    default: number;
}
/** A parameter that takes one of `choices`. */
export interface ChoiceParamSpec extends ParamSpecBase {
    kind: "choice";
    choices: string[];
    default: string;
}
/** A switch: on or off. */
export interface SwitchParamSpec extends ParamSpecBase {
    kind: "switch";
    default: boolean;
}
/** One entry of `paramSchema()`, told apart by `kind`. */
export type ParamSpec = IntParamSpec | RealParamSpec | ChoiceParamSpec | SwitchParamSpec;

/** The result of `jps()`, `astar()` and `fewestTurns()`; cells are indices (`y * width + x`). */
export interface SearchResult {
    found: boolean;
    length: number;
    turns: number;
    totalTurnDeg: number;
    maxTurnDeg: number;
    path: Uint32Array;
    jumpPoints: Uint32Array;
    generated: Uint32Array;
    expanded: number;
}

/** The result of `exact()`: a search result and the exact search that gave it. */
export interface ExactResult extends SearchResult {
    algo: Algo;
}

/** The result of `findPath()`. */
export interface PathQuery {
    found: boolean;
    length: number;
    path: Uint32Array;
}

/** The stats of one iteration (`step()`, `stepMany()`); `null` where there is no value yet. */
export interface StepStats {
    iteration: number;
    arrived: number;
    lost: number;
    iterBest: number | null;
    iterMean: number | null;
    iterWorst: number | null;
    bestLength: number | null;
    bestTurns: number | null;
    bestTotalTurnDeg: number | null;
    bestMaxTurnDeg: number | null;
    improved: boolean;
    pau: number;
    tauMin: number;
    tauMax: number;
    stabilizedAt: number | null;
    /** `stepBoards()` and `stepBoardsFor()` only: the time this board's iteration took, in ms. */
    ms?: number;
}

/** Views of the last iteration's ants (`antPaths()`). */
export interface AntPaths {
    cells: Uint32Array;
    offsets: Uint32Array;
    arrived: Uint8Array;
}

/** A board of a session: `"colony"` alone, `"aco"` and `"jpiaco"` in a comparison, or
 * variants side by side (`setVariants()`). */
export type BoardName = "colony" | "aco" | VariantName;

/** A variant of the variants view (`setVariants()`): a switch preset, or `"custom"`, the
 * parameters as set. */
export type VariantName = SwitchPresetName | "custom";

/** A switch preset's name (`switchPresets()`). */
export type SwitchPresetName = "classic" | "paper" | "jpiaco" | "oracle";

/** A change of map or endpoints a run took on (`applyEdits()`, `edits()`). */
export interface EditRecord {
    /** The iteration the run had reached; the changed map applies from the next. */
    iteration: number;
    /** The optimal length on the changed map. */
    optimal: number;
    /** Per board, in `boards()` order: iterations until its best was within 1% of `optimal`; `null` not yet. */
    recovery: (number | null)[];
}

/** What `openReport()` found when it ran a report again. */
export interface ReportCheck {
    iterations: number;
    events: number;
    /** Every iteration's stats and each best path are the report's. */
    reproduced: boolean;
    /** Where the rerun first differs, in words; `null` when reproduced. */
    difference: string | null;
}

/** The any-angle smoothed form of a path (`smoothPath()`): waypoints at cell centres. */
export interface Smoothed {
    length: number;
    waypoints: Uint32Array;
}

/** What an explained move was; the last three end the ant's walk. */
export type MoveKind = "step" | "backtrack" | "deadEnd" | "outOfMoves" | "arrived";
/** Why an ant died at a dead end: `deadEnd = die`, its back steps used up, or back at the start. */
export type DeadEndCause = "policy" | "maxBacktracks" | "atStart";
/** Which `eta` the ants use (`explainFormula()`). */
export type Heuristic = "distance" | "distanceTurns" | "detour" | "detourTurns" | "field" | "fieldTurns";

/** One step open to the ant, in the roulette wheel's order (clockwise from east). */
export interface ExplainCandidate {
    cell: number;
    x: number;
    y: number;
    /** The step's heading, 0..7 clockwise from east. */
    heading: number;
    /** The cell's traversal cost, 1 to 9 (1 on a map without terrain). */
    cost: number;
    /** What the step adds to the path: its length (1 or sqrt 2) times `cost`. */
    stepCost: number;
    /** The pheromone the ant saw on the cell. */
    tau: number;
    tauAlpha: number;
    etaBeta: number;
    /** The step's heading change against the heading the ant came by, in 45-degree units (0..4); null on the start cell. */
    headingChange: number | null;
    /** The turn term in eta (turn-aware heuristic only): theta / 45deg with the distance heuristic, extra (the turns beyond the allowed step turning least) with the detour and field heuristics. */
    turn: number | null;
    /** The length the step gives away (field heuristic only). */
    regret: number | null;
    /** tauAlpha * etaBeta. */
    weight: number;
    /** p(i->j): weight / total (1 / n when every weight is zero). */
    p: number;
    picked: boolean;
}

/** The roulette-wheel draw of a `"step"`. */
export interface ExplainDraw {
    /** The random number drawn, in [0, 1): where the wheel stopped, as a fraction. */
    r: number;
    /** r * total (r * n when uniform). */
    target: number;
    /** The sum of the candidates' weights. */
    total: number;
    /** Every weight was zero: each candidate had 1 / n. */
    uniform: boolean;
    /** Index of the picked candidate in `candidates`. */
    pick: number;
}

/** One move of one ant of the last iteration (`explainMove()`, `explainAt()`). */
export interface ExplainedMove {
    ant: number;
    /** The move's number in the ant's walk, from 0: also the moves made before it, forward and back (what the move budget counts). */
    index: number;
    kind: MoveKind;
    /** Set when `kind` is `"deadEnd"`. */
    deadEnd: DeadEndCause | null;
    cell: number;
    x: number;
    y: number;
    /** The heading the ant entered the cell by (`null` on the start cell). */
    heading: number | null;
    backSteps: number;
    /** The path so far, start to `cell`. */
    path: Uint32Array;
    /** Empty unless `kind` is `"step"`. */
    candidates: ExplainCandidate[];
    draw: ExplainDraw | null;
    /** The cell the ant moves to (the picked candidate, or the cell a back step returns to). */
    next: number | null;
    /** Whether the walk ends with this move. */
    last: boolean;
    /** What the numbers would not say on their own, in words: a factor tiny on every candidate because of its exponent, every allowed step turning. */
    notes: string[];
}

/** The choice rule with the colony's values (`explainFormula()`). */
export interface ExplainFormula {
    heuristic: Heuristic;
    alpha: number;
    beta: number;
    turnWeight: number;
    etaGoal: number;
    rule: Rule;
    deadEnd: DeadEnd;
    /** The moves each ant of the last iteration had. */
    moveBudget: number;
    /** `null`: no bound of its own. */
    maxBacktracks: number | null;
    /** The formulas with the values filled in, one a line. */
    text: string;
    /** The same formulas typeset: one MathML `math` element each (shown as blocks): the choice
     * rule, the heuristic, and the detour or regret it is made of where there is one. */
    mathml: MathNode[];
    /** Every term of `text` with its MathML (a `math` element) and what it means, in the
     * order the text first uses them. */
    terms: { term: string; mathml: MathNode | null; meaning: string }[];
}
/** A MathML element as `[tag, ...children]`, a child a node or a text: built into elements
 * one by one (`document.createElementNS`), never parsed as markup. */
export type MathNode = [string, ...(MathNode | string)[]];
/** A switch preset (`Planner.switchPresets()`). */
export interface SwitchPreset {
    name: SwitchPresetName;
    /** A button's text. */
    short: string;
    /** What it is, in words. */
    label: string;
}
/** The map a lesson step loads, as the page's map form does. */
export interface LessonMap {
    /** A preset of the page: `classic20`, `arena`, `empty`, `random`, `blocks`, `rooms`, `maze`. */
    preset: string;
    width: number | null;
    height: number | null;
    /** Wall share of the random and block presets, in [0, 0.6]. */
    density: number | null;
    seed: number | null;
}
/** One step of a lesson, checked. */
export interface LessonStep {
    title: string;
    /** What to watch and why. */
    text: string;
    map: LessonMap;
    /** The switch preset the step starts from. */
    preset: string;
    /** Every parameter of the step's run. */
    params: Params;
    /** The change script run during the step (may be empty). */
    events: string;
    eventCount: number;
    /** The iterations the script's events come before, ascending. */
    eventIterations: Uint32Array;
    /** What the step says its run will show, as data (`formats::lesson::Claim`). */
    claims: LessonClaim[];
}
/** A claim of a lesson step: its `kind`, the board it names, its fields and its sentence. */
export interface LessonClaim {
    kind: "reachesOptimum" | "bestWithin" | "bestAbove" | "stabilizesEarlier" | "fewerTurns" | "recovers";
    board: "aco" | "jpiaco";
    /** The claim in words, each board named by the colony it runs in the step. */
    text: string;
    by?: number;
    after?: number;
    ratio?: number;
    within?: number;
}
/** Whether a claim held on a run (`lessonVerdicts`), the value measured and what was measured in words. */
export interface ClaimVerdict {
    holds: boolean;
    value: number | null;
    measured: string;
}
/** A lesson (`Planner.parseLesson`). */
export interface Lesson {
    title: string;
    steps: LessonStep[];
}
"#;
