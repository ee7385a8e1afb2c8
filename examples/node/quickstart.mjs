// Quickstart: JPS and the colony on classic20 from Node (build first: scripts/package.sh nodejs).
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';

const { Planner } = createRequire(import.meta.url)('../../pkg/nodejs/jpiaco.js');
const text = readFileSync(new URL('../../maps/classic20.txt', import.meta.url), 'utf8');
const planner = Planner.fromMapText(text); // start top-left, goal bottom-right

const jps = planner.jps(); // the optimal path: {found, length, turns, path, ...}
planner.reset(); // a fresh colony, seeded by JPS
const s = planner.stepMany(100); // 100 iterations; the stats of the last
console.log(`optimal length ${jps.length.toFixed(4)} (${jps.turns} turns)`);
console.log(`colony best ${s.bestLength.toFixed(4)}, ${s.bestTurns} turns, after ${s.iteration} iterations`);
planner.free();
