// The Node half of scripts/bench.sh: in one process, our JPS in WebAssembly and
// PathFinding.js 0.4.18 (JumpPointFinder, AStarFinder, DiagonalMovement.OnlyWhenNoObstacles)
// on the same queries; and the colony in wasm on the same runs the native bench times.
// Usage: node benches/node/node-bench.mjs OUT.json [--quick] [--exact-only]
// --exact-only: our exact searches alone (jps, jps2, astar per query; jpsplus per findPath
// call, which builds the JPS+ table for that call), without PathFinding.js or the colony.
import { createRequire } from 'node:module';
import { readFileSync, writeFileSync, existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const require = createRequire(import.meta.url);
const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
const wasm = require(join(root, 'target', 'pkg-node', 'jpiaco.js'));
const out = process.argv[2] || join(root, 'bench-out', 'node.json');
const quick = process.argv.includes('--quick');
const colonyOnly = process.argv.includes('--colony-only');
const exactOnly = process.argv.includes('--exact-only');
const PF = exactOnly ? null : require('pathfinding');
// The colony protocol and maps of benches/core.rs.
const native = exactOnly ? null : JSON.parse(readFileSync(join(root, 'bench-out', 'native.json'), 'utf8'));
const { warm_iterations: WARM, timed_iterations: TIMED, random_density: DENSITY } = exactOnly ? {} : native.protocol;

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const SQRT2 = Math.SQRT2;
/** Length of a path given as waypoints joined by straight or diagonal segments. */
function polylineLength(points) {
  let len = 0;
  for (let k = 1; k < points.length; k++) {
    const dx = Math.abs(points[k][0] - points[k - 1][0]);
    const dy = Math.abs(points[k][1] - points[k - 1][1]);
    len += Math.max(dx, dy) + (SQRT2 - 1) * Math.min(dx, dy);
  }
  return len;
}

function loadSet(name, mapPath, scenPath) {
  const text = readFileSync(mapPath, 'utf8');
  const planner = wasm.Planner.fromMapText(text);
  const w = planner.width;
  const h = planner.height;
  const cells = Array.from(planner.cells());
  const matrix = [];
  for (let y = 0; y < h; y++) matrix.push(cells.slice(y * w, (y + 1) * w));
  const rows = readFileSync(scenPath, 'utf8').split('\n').slice(1).filter((l) => l.trim())
    .map((l) => {
      const f = l.trim().split(/\s+/);
      const n = f.length;
      return { sx: +f[n - 5], sy: +f[n - 4], gx: +f[n - 3], gy: +f[n - 2], optimal: +f[n - 1] };
    });
  return { name, planner, matrix, w, h, rows };
}

const shared = join(root, 'maps');
const mapsDir = join(root, 'bench-out', 'maps');
const sets = [loadSet('arena', join(shared, 'arena.map'), join(shared, 'arena.map.scen'))];
for (const name of ['losttemple', 'random512', 'rooms512', 'maze512']) {
  const m = join(mapsDir, `${name}.map`);
  if (existsSync(m)) sets.push(loadSet(name, m, join(mapsDir, `${name}.scen`)));
}

/** Times one algorithm over all queries, `reps` passes; returns median µs/query and the largest relative error. */
function timeOurs(set, algo, reps) {
  let err = 0;
  for (const q of set.rows) {
    const r = set.planner.findPath(q.sx, q.sy, q.gx, q.gy, algo);
    if (!r.found) throw new Error(`${set.name}: ours found no path`);
    err = Math.max(err, Math.abs(r.length - q.optimal) / Math.max(q.optimal, 1));
  }
  const passes = [];
  for (let k = 0; k < reps; k++) {
    const t0 = performance.now();
    for (const q of set.rows) set.planner.findPath(q.sx, q.sy, q.gx, q.gy, algo);
    passes.push(((performance.now() - t0) * 1000) / set.rows.length);
  }
  return { us: median(passes), maxRelError: err };
}

/**
 * PathFinding.js: each query needs a fresh grid (its finders write into the nodes). The
 * clone is made before the timer starts and timed separately: the search alone is timed.
 */
function timePF(set, makeFinder, reps) {
  const base = new PF.Grid(set.w, set.h, set.matrix);
  const finder = makeFinder();
  let err = 0;
  let failed = 0;
  const passes = [];
  const clones = [];
  for (let k = 0; k < reps; k++) {
    let search = 0;
    let clone = 0;
    for (const q of set.rows) {
      const c0 = performance.now();
      const grid = base.clone();
      const t0 = performance.now();
      const path = finder.findPath(q.sx, q.sy, q.gx, q.gy, grid);
      const t1 = performance.now();
      clone += t0 - c0;
      search += t1 - t0;
      if (k === 0) {
        if (!path.length) failed++;
        else err = Math.max(err, Math.abs(polylineLength(path) - q.optimal) / Math.max(q.optimal, 1));
      }
    }
    passes.push((search * 1000) / set.rows.length);
    clones.push((clone * 1000) / set.rows.length);
  }
  return { us: median(passes), cloneUs: median(clones), maxRelError: err, failed };
}

/**
 * V8 first runs wasm from a baseline compiler and tiers hot functions up later: run
 * `work` until `ms` have passed so the timed runs see the optimized code.
 */
function warmUp(ms, work) {
  const t0 = performance.now();
  while (performance.now() - t0 < ms) work();
}
const WARM_MS = quick ? 300 : 2000;

const search = [];
warmUp(WARM_MS, () => {
  const s = sets[0];
  for (const q of s.rows) s.planner.findPath(q.sx, q.sy, q.gx, q.gy, 'jps');
});
for (const set of colonyOnly ? [] : sets) {
  const big = set.w * set.h > 10000;
  const reps = quick ? 1 : big ? 3 : 15;
  const jps = timeOurs(set, 'jps', reps);
  const astar = timeOurs(set, 'astar', reps);
  const jps2 = timeOurs(set, 'jps2', reps);
  // findPath('jpsplus') builds the table in each call: this is build + one query.
  const jpsplus = timeOurs(set, 'jpsplus', 1);
  if (exactOnly) {
    search.push({
      map: set.name, queries: set.rows.length,
      wasm_jps_us: jps.us, wasm_jps2_us: jps2.us, wasm_astar_us: astar.us,
      wasm_jpsplus_build_and_query_us: jpsplus.us,
      max_rel_error: Math.max(jps.maxRelError, jps2.maxRelError, astar.maxRelError, jpsplus.maxRelError),
    });
    console.error(`${set.name}: wasm JPS ${jps.us.toFixed(1)} us, JPS2 ${jps2.us.toFixed(1)} us, A* ${astar.us.toFixed(1)} us, JPS+ build + query ${(jpsplus.us / 1000).toFixed(2)} ms`);
    continue;
  }
  const dm = PF.DiagonalMovement.OnlyWhenNoObstacles;
  const pfJps = timePF(set, () => new PF.JumpPointFinder({ diagonalMovement: dm, heuristic: PF.Heuristic.octile }), reps);
  const pfJpsDefault = timePF(set, () => new PF.JumpPointFinder({ diagonalMovement: dm }), big ? 1 : reps);
  const pfAstar = timePF(set, () => new PF.AStarFinder({ diagonalMovement: dm }), big ? 1 : reps);
  const row = {
    map: set.name, queries: set.rows.length,
    wasm_jps_us: jps.us, wasm_jps_max_rel_error: jps.maxRelError,
    wasm_astar_us: astar.us, wasm_jps2_us: jps2.us,
    wasm_jpsplus_build_and_query_us: jpsplus.us,
    pf_jps_us: pfJps.us, pf_jps_max_rel_error: pfJps.maxRelError, pf_jps_failed: pfJps.failed,
    pf_jps_default_heuristic_us: pfJpsDefault.us, pf_jps_default_heuristic_max_rel_error: pfJpsDefault.maxRelError,
    pf_astar_us: pfAstar.us, pf_astar_max_rel_error: pfAstar.maxRelError,
    pf_clone_us: pfJps.cloneUs,
    speedup_vs_pf_jps: pfJps.us / jps.us, speedup_vs_pf_astar: pfAstar.us / jps.us,
  };
  search.push(row);
  console.error(`${set.name}: wasm JPS ${jps.us.toFixed(1)} us, PF JPS ${pfJps.us.toFixed(1)} us (x${row.speedup_vs_pf_jps.toFixed(1)}), PF A* ${pfAstar.us.toFixed(1)} us`);
}

// ---- the colony in wasm: the native bench's runs ----
function colonyMs(planner, reps) {
  const t = [];
  for (let k = 0; k < reps; k++) {
    planner.reset();
    planner.stepMany(WARM);
    const t0 = performance.now();
    planner.stepMany(TIMED);
    t.push((performance.now() - t0) / TIMED);
  }
  return median(t);
}
// The classic colony: every switch off, the switch list from Rust (params::SWITCHES).
const CLASSIC = Object.fromEntries(Array.from(wasm.Planner.switches(), (k) => [k, false]));
const colony = [];
const reps = quick ? 1 : 7;
if (exactOnly) {
  writeFileSync(out, JSON.stringify({ node: process.version, search, colony }, null, 2));
  console.error(`wrote ${out}`);
  process.exit(0);
}
{
  const warm = new wasm.Planner(100, 100);
  warm.loadRandom(100, 100, DENSITY, 1);
  warm.resetEndpoints();
  warmUp(WARM_MS, () => { try { warm.stepMany(10); } catch { /* unreachable map: still warms */ } });
}
for (const row of native.colony) {
  const m = row.run.match(/^(\w+) (classic20|random(\d+)|noise(\d+)_(\d+))(?: ants(\d+))?$/);
  const [, variant, mapName, side, noise, noiseSide] = m;
  let planner;
  if (mapName === 'classic20') {
    planner = wasm.Planner.fromMapText(readFileSync(join(shared, 'classic20.txt'), 'utf8'));
  } else if (noise) {
    // The suite's map: the same generator, seed and carved passage as src/experiment/suite.rs.
    planner = new wasm.Planner(+noiseSide, +noiseSide);
    planner.loadRandom(+noiseSide, +noiseSide, +noise / 100, row.map_seed);
    planner.resetEndpoints();
  } else {
    planner = new wasm.Planner(+side, +side);
    planner.loadRandom(+side, +side, DENSITY, row.map_seed);
    planner.resetEndpoints();
  }
  planner.setParams({ ants: row.ants, ...(variant === 'aco' ? CLASSIC : {}) });
  const ms = colonyMs(planner, mapName === 'classic20' ? reps * 3 : reps);
  colony.push({ run: row.run, side: row.side, ants: row.ants, wasm_ms_per_iter: ms, native_ms_per_iter: row.ms_per_iter, wasm_over_native: ms / row.ms_per_iter });
  console.error(`${row.run}: wasm ${ms.toFixed(3)} ms, native ${row.ms_per_iter.toFixed(3)} ms (x${(ms / row.ms_per_iter).toFixed(2)})`);
}

writeFileSync(out, JSON.stringify({ node: process.version, search, colony }, null, 2));
console.error(`wrote ${out}`);
