// Both colonies of the page (a comparison session, default parameters, 50 ants) on the
// 256x256 presets the page benchmark runs: the random map (20% walls, seed 1) and the two
// terrain maps (seed 1). Per map: milliseconds per iteration of both colonies in wasm under
// Node (after 5 warm-up iterations, the mean of 30), and how many cells a classic ant walked
// in the last of them (its trail is what a classic iteration costs).
// Usage: scripts/package.sh nodejs, then node benches/node/terrain-rounds.mjs [PKG_DIR]
//   (PKG_DIR: a package built by scripts/package.sh nodejs; default pkg/nodejs).
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const require = createRequire(import.meta.url);
const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const pkg = resolve(process.argv[2] || join(root, 'pkg', 'nodejs'));
const { Planner } = require(join(pkg, 'jpiaco.js'));

const SIDE = 256;
const SEED = 1;
const WARM = 5;
const TIMED = 30;
const MAPS = {
  random: (p) => p.loadRandom(SIDE, SIDE, 0.2, SEED),
  mud: (p) => p.loadMud(SIDE, SIDE, SEED),
  river: (p) => p.loadRiver(SIDE, SIDE, SEED),
};

console.log('| map | ms per iteration (both colonies) | cells per classic ant | classic ants arrived |');
console.log('| --- | --- | --- | --- |');
for (const [name, load] of Object.entries(MAPS)) {
  const p = Planner.comparison(SIDE, SIDE);
  // As the page loads a preset: the endpoints on the corners, then the map joined.
  p.loadEmpty(SIDE, SIDE);
  p.resetEndpoints();
  load(p);
  p.setParams({ iterations: WARM + TIMED });
  for (let i = 0; i < WARM; i++) p.stepBoards();
  const t0 = performance.now();
  for (let i = 0; i < TIMED; i++) p.stepBoards();
  const ms = (performance.now() - t0) / TIMED;
  const ants = p.antPaths('aco');
  const n = ants.arrived.length;
  const arrived = Array.from(ants.arrived).filter(Boolean).length;
  console.log(`| ${name} | ${ms.toFixed(2)} | ${(ants.cells.length / n).toFixed(0)} | ${arrived} / ${n} |`);
  p.free();
}
