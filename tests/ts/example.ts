// The JavaScript API as TypeScript sees it: this file only has to type-check
// (tests/e2e/node_modules/.bin/tsc -p tests/ts, part of scripts/test.sh) against the
// declarations wasm-bindgen writes from src/wasm.rs. The `@ts-expect-error` lines prove
// that wrong types are rejected: tsc fails if one of them stops being an error.
import {
  Planner,
  type AntPaths,
  type BoardName,
  type EditRecord,
  type ExactResult,
  type ExplainCandidate,
  type ExplainedMove,
  type ExplainFormula,
  type MoveKind,
  type Params,
  type ParamSpec,
  type PathQuery,
  type Rule,
  type SearchResult,
  type StepStats,
  type SwitchName,
} from '../../pkg/nodejs/jpiaco';

const planner = new Planner(64, 48);
const opened: number = planner.loadRandom(64, 48, 0.25, 7);
const size: number = planner.width * planner.height + opened;

// Exact searches.
const jps: SearchResult = planner.jps();
const fastest: ExactResult = planner.exact();
const fastestName: 'jps' | 'astar' | 'jps2' | 'jpsplus' | 'jps2plus' = fastest.algo;
const optimal: number = jps.length;
const jumpPoints: Uint32Array = jps.jumpPoints;
const expanded: number = planner.astar().expanded - jps.expanded;
const turns: number = planner.fewestTurns().turns;
const [sx, sy]: [number, number] = planner.start();
const [gx, gy] = planner.goal();
const query: PathQuery = planner.findPath(sx, sy, gx, gy);
const viaAstar: PathQuery = planner.findPath(sx, sy, gx, gy, 'astar');
const viaJpsPlus: PathQuery = planner.findPath(sx, sy, gx, gy, 'jpsplus');
const viaJps2Plus: PathQuery = planner.findPath(sx, sy, gx, gy, 'jps2plus');
const queryCells: Uint32Array = query.path;

// Parameters: a part of Params, checked name by name.
planner.setParams({ ants: 30, rule: 'cut', deadEnd: 'backtrack', maxSteps: null, seedMode: 'jumpPoints' });
planner.setParams({ jpsSeed: false, turnWeight: 0.5, maxBacktracks: 100 });
const params: Params = planner.params();
const ants: number = params.ants;
const maxSteps: number | null = params.maxSteps;
const rule: Rule = params.rule;
// The four movement rules.
const rules: Rule[] = ['strict', 'cut', '4', 'one'];
planner.setParams({ rule: rules[2] });
// @ts-expect-error: no rule "diag"
planner.setParams({ rule: 'diag' });

// The schema, narrowed by kind.
const schema: ParamSpec[] = Planner.paramSchema();
const described: string[] = schema.map((spec) => {
  switch (spec.kind) {
    case 'int':
      return `${spec.name} ${spec.flag}: ${spec.min}..=${spec.max}${spec.auto ? ' or auto' : ''}, default ${spec.default ?? 'auto'}`;
    case 'real':
      return `${spec.label}: ${spec.minOpen ? '(' : '['}${spec.min}, ${spec.max}${spec.maxOpen ? ')' : ']'} (${spec.group})`;
    case 'choice':
      return `${spec.name}: ${spec.choices.join(' | ')}, default ${spec.default}`;
    case 'switch':
      return `${spec.name}: ${spec.default ? 'on' : 'off'} (${spec.meaning}; ${spec.allowed})`;
  }
});

// Every switch off: the classic colony.
const switches: SwitchName[] = Planner.switches();
const classic: Partial<Params> = {};
for (const name of switches) classic[name] = false;
planner.setParams(classic);

// The colony.
planner.reset();
const first: StepStats = planner.step();
const arrivedFirst: number = first.arrived + first.lost;
const last: StepStats = planner.stepMany(50);
const best: number | null = last.bestLength;
const bestOrOptimal: number = last.bestLength ?? optimal;
const stable: number | null = last.stabilizedAt;
const tau: number = last.tauMax - last.tauMin + last.pau;
const improved: boolean = last.improved;
const pheromone: Float32Array = planner.pheromone();
const ants_: AntPaths = planner.antPaths();
const firstAnt: Uint32Array = ants_.cells.subarray(ants_.offsets[0], ants_.offsets[1]);
const arrived: Uint8Array = ants_.arrived;
const bestPath: Uint32Array = planner.bestPath();
const seeds: Uint32Array = planner.seedCells();
const cells: Uint8Array = planner.cells();
const iteration: number = planner.iteration;
const ready: boolean = planner.hasColony;

// Explain a move: ant 0 of the last iteration, move by move, and a click on a path cell.
let move: ExplainedMove = planner.explainMove(0, 0);
const walked: number[] = [];
while (!move.last) {
  const picked: ExplainCandidate | undefined = move.candidates.find((c) => c.picked);
  const total: number = move.candidates.reduce((sum, c) => sum + c.p, 0);
  const drawn: number = move.draw === null ? 0 : move.draw.r * total;
  const turn: number = picked?.turn ?? 0;
  walked.push(move.next ?? move.cell, drawn + turn + (picked?.tauAlpha ?? 0) * (picked?.etaBeta ?? 0));
  move = planner.explainMove(move.ant, move.index + 1);
}
const ended: MoveKind = move.kind;
const soFar: Uint32Array = move.path;
const clicked: ExplainedMove | null = planner.explainAt(0, sx, sy);
const formula: ExplainFormula = planner.explainFormula();
const classicMove: ExplainedMove = Planner.comparison(8, 8).explainMove(0, 0, 'aco');
const shown: string = `${formula.text} (alpha ${formula.alpha}, beta ${formula.beta}, ${formula.heuristic}, budget ${formula.moveBudget})`;

// Editing and text.
const changed: boolean = planner.setCell(1, 1, true);
const painted: number = planner.paintLine(0, 5, 10, 5, false);
planner.setStart(0, 0);
planner.setGoal(gx, gy);
const text: string = planner.toMapText('movingai');
const matrix: string = planner.toMapText('matrix');
const link: string = planner.toLink();
planner.loadLink(link);
planner.loadMapText(matrix);
planner.loadBlocks(32, 32, 0.2, 1);
planner.loadRooms(64, 64, 2);
const carved: number = planner.loadMud(64, 64, 2) + planner.loadRiver(64, 64, 2);
planner.loadMaze(31, 31, 3);
planner.loadEmpty(10, 10);
planner.resetEndpoints();
planner.clear();
const copy: Planner = Planner.fromMapText(text);
copy.free();

// Both colonies in one session.
const session = Planner.comparison(30, 30);
const names: BoardName[] = session.boards();
const both: StepStats[] = session.stepBoards();
const acoMs: number | undefined = both[0].ms;
const round: StepStats[] | null = session.stepBoardsFor(8);
const under: boolean = session.roundUnderWay();
session.setVariants(['classic', 'paper', 'jpiaco', 'oracle']);
session.setVariants(['jpiaco', 'custom']);
const whatChanged: string = Planner.describeChange({ jpsSeed: true }, { jpsSeed: false });
const table: string = session.compareBoards(3);
// @ts-expect-error: no preset "pso"
session.setVariants(['pso']);
const acoTau: Float32Array = session.pheromone('aco');
const jpBest: Uint32Array = session.bestPath('jpiaco');
const firstBoard: AntPaths = session.antPaths(0);
const classicParams: Params = session.boardParams('aco');
session.paintLine(15, 0, 15, 20, true);
const record: EditRecord | null = session.applyEdits();
const recovered: (number | null)[] = session.edits().map((e) => e.recovery[1]);
session.free();

// Wrong types are rejected.
// @ts-expect-error: no board "pso"
session.pheromone('pso');
// @ts-expect-error: ants is a number
planner.setParams({ ants: 'many' });
// @ts-expect-error: rule is "strict" or "cut"
planner.setParams({ rule: 'diagonal' });
// @ts-expect-error: no such parameter
planner.setParams({ antz: 10 });
// @ts-expect-error: a switch is a boolean
planner.setParams({ maxMin: 1 });
// @ts-expect-error: StepStats has no field `best`
planner.step().best;
// @ts-expect-error: bestLength is null before an ant arrives
const sure: number = last.bestLength;
// @ts-expect-error: width is a number
planner.loadEmpty('10', 10);
// @ts-expect-error: blocked is a boolean
planner.setCell(1, 1, 1);
// @ts-expect-error: algo is "jps", "astar", "jps2", "jpsplus" or "jps2plus"
planner.findPath(0, 0, 1, 1, 'dijkstra');
// @ts-expect-error: the format is "movingai" or "matrix"
planner.toMapText('png');
// @ts-expect-error: only a real parameter has minOpen
schema[0].minOpen;
// @ts-expect-error: start() is a pair
const [, , z] = planner.start();
// @ts-expect-error: switches are parameter names
const notASwitch: SwitchName = 'ants';
// @ts-expect-error: the path is a Uint32Array, not an array of numbers
const asArray: number[] = planner.jps().path;

// @ts-expect-error: a move may have no draw (back steps and ends)
const sureDraw: number = planner.explainMove(0, 0).draw.r;
// @ts-expect-error: the kind is one of five names
const badKind: MoveKind = 'jump';

planner.free();

export const used = [
  walked, ended, soFar, clicked, shown, sureDraw, badKind, classicMove,
  size, optimal, jumpPoints, expanded, turns, viaAstar, viaJpsPlus, viaJps2Plus, queryCells, ants, maxSteps, rule,
  described, first, arrivedFirst, best, bestOrOptimal, stable, tau, improved, pheromone,
  firstAnt, arrived, bestPath, seeds, cells, iteration, ready, changed, painted, sure, z,
  notASwitch, asArray, names, both, acoMs, acoTau, jpBest, firstBoard, classicParams, record,
  recovered, fastestName, round, under, table, rules, carved, whatChanged,
];
