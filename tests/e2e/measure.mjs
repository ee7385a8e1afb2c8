// Measures the built page in headless Chromium: frames per second while both colonies run
// (50 ants each, speed "max") on random maps, the time to draw one frame, and the wasm size.
// Usage: node tests/e2e/measure.mjs [SIDE | mazeSIDE | blocksSIDE | mudSIDE | riverSIDE | variantsSIDE ...]
// (default 100 256): a random map of that side, (`maze256`) a maze, (`blocks512`) the block
// obstacles preset, (`mud256`, `river256`) the terrain presets (seed 1), or (`variants100`)
// the four switch presets side by side on a random map of that side. Prints JSON and a
// table, with the longest frame seen, the longest main-thread task (Long Tasks API), the
// longest time a key press (Space) took to show its answer, and, for the main run, the rate
// of the same pair of colonies run natively by the CLI (`jpiaco run`, one after the other,
// on the same map, parameters and iterations) and the page's ratio to it. Where the page
// runs the colonies (workers, or `?workers=0` with WORKERS=0) is in the table. With
// ROBOT_RADIUS=R (cells) both the page and the native pair plan for a robot of that radius
// (its closed cells tinted on every frame).
import { readdirSync, statSync, readFileSync, mkdirSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { execFileSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import { mkdtempSync, existsSync } from 'node:fs';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
const dist = join(root, 'dist');
const args = process.argv.slice(2).filter((a) => /^(maze|blocks|mud|river|variants)?\d+$/.test(a));
const MAPS = (args.length ? args : ['100', '256']).map((a) => ({
  maze: a.startsWith('maze'),
  blocks: a.startsWith('blocks'),
  terrain: ['mud', 'river'].find((t) => a.startsWith(t)) || null,
  variants: a.startsWith('variants'),
  side: Number(a.replace(/^(maze|blocks|mud|river|variants)/, '')),
}));
/** The page's address query: `?workers=0` steps the colonies on the page's thread. */
const QUERY = process.env.WORKERS === '0' ? '?workers=0' : '';
/** `robotRadius` of every run, in cells (ROBOT_RADIUS; 0, a point, by default). */
const ROBOT_RADIUS = Number(process.env.ROBOT_RADIUS || 0);
/** The CLI that runs the native pair (built by `cargo build --release` when missing). */
const BIN = process.env.JPIACO_BIN || join(root, 'target', 'release', 'jpiaco');
/** Native runs per length, the fastest kept (a shared machine's noise). */
const NATIVE_RUNS = 3;
/** The page's targets against the native pair, by map side (issue 35), and its other bounds in ms. */
const RATIO_TARGETS = { 256: 0.8, 512: 0.7 };
const LONG_TASK_TARGET_MS = 50;
const KEY_TARGET_MS = 100;
/** The seed of the terrain maps measured. */
const TERRAIN_SEED = 1;
const WARM_MS = 1500;
const MEASURE_MS = 5000;
const DENSITY = 0.2;
/** The run's iterations on the page (K: the Pau schedule's length); the CLI runs a share of the same run (`--stop-after`). */
const RUN_ITERATIONS = 1000000;
/** Space presses timed per map (pause, play, ...: an even count leaves the run going). */
const KEY_PRESSES = 6;

const wasmFile = readdirSync(dist).find((f) => f.endsWith('.wasm'));
const wasmBytes = statSync(join(dist, wasmFile)).size;
const wasmGzip = gzipSync(readFileSync(join(dist, wasmFile))).length;

const { server, url } = await serve(dist);
const ctx = await launch();
const results = [];
/** Seconds `jpiaco run` takes for `iters` iterations of both colonies on map file `file`, the fastest of NATIVE_RUNS. */
function nativeSeconds(file, from, to, iters) {
  let best = Infinity;
  for (let k = 0; k < NATIVE_RUNS; k++) {
    const t0 = process.hrtime.bigint();
    execFileSync(BIN, ['run', file, '--from', from.join(','), '--to', to.join(','), '--iters', String(RUN_ITERATIONS), '--stop-after', String(iters), '--robot-radius', String(ROBOT_RADIUS), '--report', join(dirname(file), 'run.json'), '--json'], { encoding: 'utf8' });
    best = Math.min(best, Number(process.hrtime.bigint() - t0) / 1e9);
  }
  return best;
}

/**
 * The native pair's iterations per second over iterations `it0 + 1 ..= it1` of the page's run:
 * the CLI's time for `it1` iterations less its time for `it0` (the load and the exact
 * search cancel), on the page's map and endpoints (the page runs the defaults, as the CLI).
 */
function nativeRate(mapText, from, to, it0, it1) {
  if (!existsSync(BIN)) execFileSync('cargo', ['build', '--release', '--quiet', '--bin', 'jpiaco'], { cwd: root, stdio: 'inherit' });
  const dir = mkdtempSync(join(tmpdir(), 'jpiaco-measure-'));
  const file = join(dir, 'map.map');
  writeFileSync(file, mapText);
  const dt = nativeSeconds(file, from, to, it1) - nativeSeconds(file, from, to, Math.max(1, it0));
  return (it1 - it0) / dt;
}

for (const { maze, blocks, terrain, variants, side } of MAPS) {
  const page = await ctx.newPage();
  await page.goto(url + QUERY);
  await page.waitForSelector('body[data-ready=true]');
  let seed = null;
  const loadStart = Date.now();
  if (maze) {
    // The maze preset (a fresh seed; every maze joins its corners).
    await page.fill('#map-w', String(side));
    await page.fill('#map-h', String(side));
    await page.selectOption('[data-testid=preset]', 'maze');
    await page.waitForFunction((n) => jpiacoPage.world.width() === n, side);
  } else if (blocks) {
    seed = 1;
    await page.evaluate(({ side, seed }) => jpiacoPage.loadBlocks(side, side, 0.2, seed), { side, seed });
  } else if (terrain) {
    seed = TERRAIN_SEED;
    await page.evaluate(({ terrain, side, seed }) => {
      if (terrain === 'mud') jpiacoPage.loadMud(side, side, seed);
      else jpiacoPage.loadRiver(side, side, seed);
      if (jpiacoPage.world.optimal() == null || !jpiacoPage.world.costs()) throw new Error(`the ${terrain} map has no path or no terrain`);
    }, { terrain, side, seed });
  } else {
    // A seed whose random map joins the corners.
    seed = await page.evaluate(({ side, d }) => {
      for (let s = 1; s < 200; s++) {
        jpiacoPage.loadRandom(side, side, d, s);
        if (jpiacoPage.world.optimal() != null) return s;
      }
      throw new Error('no connected random map');
    }, { side, d: DENSITY });
  }
  // The map's load (generation and the exact search on the page's thread; a random map's
  // seed search may load more than one).
  const loadMs = Date.now() - loadStart;
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  await page.fill('#param-iterations', String(RUN_ITERATIONS));
  await page.dispatchEvent('#param-iterations', 'change');
  if (ROBOT_RADIUS > 0) {
    await page.fill('#param-robotRadius', String(ROBOT_RADIUS));
    await page.dispatchEvent('#param-robotRadius', 'change');
    // Start and goal on the open cells nearest their corners (the robot may not stand where a point did).
    await page.evaluate(() => {
      const w = jpiacoPage.world;
      const closed = w.planner.closedCells();
      const cells = w.cells();
      const W = w.width();
      const open = (i) => !cells[i] && !closed[i];
      const nearest = (x0, y0) => {
        for (let r = 0; r < W; r++) {
          for (let y = Math.max(0, y0 - r); y <= Math.min(w.height() - 1, y0 + r); y++) {
            for (let x = Math.max(0, x0 - r); x <= Math.min(W - 1, x0 + r); x++) if (open(y * W + x)) return [x, y];
          }
        }
        throw new Error('no open cell');
      };
      const [s, g] = [nearest(0, 0), nearest(W - 1, w.height() - 1)];
      w.setStart(...s);
      w.setGoal(...g);
    });
    // A field's change tells the page the state changed (a fresh exact search and run).
    await page.dispatchEvent('#param-robotRadius', 'change');
    if (await page.evaluate(() => jpiacoPage.world.optimal()) == null) throw new Error(`a robot of radius ${ROBOT_RADIUS} cells has no path on this map`);
  }
  // The main run, or (`variantsSIDE`) the four switch presets side by side.
  await page.click(variants ? '[data-testid=variants-run]' : '[data-testid=play]');
  await page.evaluate((variants) => {
    const v = jpiacoPage.variants;
    window.__measured = variants
      ? { iteration: () => v.iteration(), drawMs: () => v.drawMs, stepMs: () => v.stepMs, state: () => $state(v) }
      : { iteration: () => jpiacoPage.world.iteration(), drawMs: jpiacoPage.drawMs, stepMs: jpiacoPage.stepMs, state: () => jpiacoPage.machine.state };
    function $state(v) { return document.getElementById('variants').dataset.state; }
  }, variants);
  await page.waitForTimeout(WARM_MS);
  const m = await page.evaluate((ms) => new Promise((resolve) => {
    const M = window.__measured;
    let longTask = 0;
    const observer = new PerformanceObserver((list) => {
      for (const e of list.getEntries()) longTask = Math.max(longTask, e.duration);
    });
    observer.observe({ type: 'longtask' });
    const it0 = M.iteration();
    let frames = 0;
    let draw = 0;
    let step = 0;
    let worst = 0;
    const t0 = performance.now();
    let last = t0;
    const tick = (now) => {
      frames++;
      worst = Math.max(worst, now - last);
      last = now;
      draw += M.drawMs();
      step += M.stepMs();
      if (now - t0 < ms) requestAnimationFrame(tick);
      else {
        observer.disconnect();
        const it1 = M.iteration();
        resolve({ fps: (frames * 1000) / (now - t0), itPerS: ((it1 - it0) * 1000) / (now - t0), it0, it1, drawMs: draw / frames, stepMs: step / frames, worstFrameMs: worst, longTaskMs: longTask, state: M.state() });
      }
    };
    requestAnimationFrame(tick);
  }), MEASURE_MS);
  // Key presses while running: Space pauses, Space again plays on. Each press is timed from
  // the key event's time stamp to the first frame drawn with the new state (the answer a
  // user sees); the longest of KEY_PRESSES presses is reported.
  await page.focus('body');
  let keyMs = 0;
  for (let k = 0; k < (variants ? 0 : KEY_PRESSES); k++) {
    const want = k % 2 === 0 ? 'paused' : 'running';
    await page.evaluate((want) => {
      window.__keyAnswer = new Promise((resolve) => {
        document.addEventListener('keydown', (ev) => {
          const t0 = ev.timeStamp;
          const poll = () => {
            if (jpiacoPage.machine.state === want) requestAnimationFrame(() => resolve(performance.now() - t0));
            else requestAnimationFrame(poll);
          };
          poll();
        }, { once: true, capture: true });
      });
    }, want);
    await page.keyboard.press('Space');
    keyMs = Math.max(keyMs, await page.evaluate(() => window.__keyAnswer));
    await page.waitForTimeout(150 + 50 * k);
  }
  m.keyMs = variants ? null : keyMs;
  if (!variants && m.state === 'running' && (await page.evaluate(() => jpiacoPage.machine.state)) !== 'running') throw new Error('the key presses left the run paused');
  // Both boards show a best length once the run is past 100 iterations.
  const best = await page.evaluate((variants) => (variants
    ? {
      iterations: jpiacoPage.variants.iteration(),
      ...Object.fromEntries(jpiacoPage.variants.names.map((n) => [n, document.querySelector(`[data-testid=variant-best-${n}]`).textContent.replace('best ', '')])),
    }
    : {
      iterations: jpiacoPage.world.iteration(),
      aco: document.querySelector('[data-testid=best-length-aco]').textContent,
      jpiaco: document.querySelector('[data-testid=best-length-jpiaco]').textContent,
    }), variants);
  const ground = maze ? `${side}x${side} maze`
    : blocks ? `${side}x${side} block obstacles (20%, seed ${seed})`
    : terrain ? `${side}x${side} terrain: ${terrain === 'mud' ? 'mud patches' : 'river with fords'} (seed ${seed})`
    : `${side}x${side} random (${DENSITY * 100}% walls, seed ${seed})`;
  const robot = ROBOT_RADIUS > 0 ? `, robot radius ${ROBOT_RADIUS} cells` : '';
  const map = variants ? `${ground}, four variants side by side${robot}` : `${ground}${robot}`;
  const colonies = await page.evaluate(() => document.body.dataset.colonies);
  // Each board's own time per iteration (the last 20, `world.msPerIteration`): in its worker, or its share of a step.
  const msPerBoard = variants ? null : await page.evaluate(() => Object.fromEntries(jpiacoPage.world.names.map((n) => [n, jpiacoPage.world.msPerIteration(n)])));
  const mapText = variants ? null : await page.evaluate(() => ({ text: jpiacoPage.world.toMapText('movingai'), from: jpiacoPage.world.start(), to: jpiacoPage.world.goal() }));
  // Closed before the native pair runs: a page still playing would take the CLI's CPU.
  await page.close();
  const native = mapText ? nativeRate(mapText.text, mapText.from, mapText.to, m.it0, m.it1) : null;
  results.push({ map, side, variants, colonies, loadMs, msPerBoard, ants: 50, ...m, nativePairItPerS: native, ratio: native ? m.itPerS / native : null, best });
}
await ctx.close();
server.close();

const out = { wasm: { file: wasmFile, bytes: wasmBytes, gzip_bytes: wasmGzip }, page: results };
mkdirSync(join(root, 'bench-out'), { recursive: true });
writeFileSync(join(root, 'bench-out', 'page.json'), JSON.stringify(out, null, 2));
console.log(JSON.stringify(out, null, 2));
console.log('\n| map | colonies in | fps (speed max) | iterations/s per colony | native pair, iterations/s | page / native | step ms/frame | draw ms/frame | longest frame ms | longest task ms | longest key answer ms | best lengths (iteration) |');
console.log('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |');
const f = (v, d = 0) => (v == null ? '-' : v.toFixed(d));
for (const r of results) console.log(`| ${r.map} | ${r.colonies} | ${r.fps.toFixed(1)} | ${f(r.itPerS, 1)} | ${f(r.nativePairItPerS, 1)} | ${f(r.ratio, 2)} | ${r.stepMs.toFixed(2)} | ${r.drawMs.toFixed(2)} | ${r.worstFrameMs.toFixed(0)} | ${r.longTaskMs.toFixed(0)} | ${f(r.keyMs)} | ${Object.entries(r.best).filter(([k]) => k !== 'iterations').map(([k, v]) => `${k} ${v}`).join(', ')} (${r.best.iterations}) |`);
// The targets (issue 35): held by this benchmark, not by a timed test.
console.log('\ntargets:');
for (const r of results) {
  const checks = [];
  if (!r.variants && RATIO_TARGETS[r.side]) checks.push([`page / native >= ${RATIO_TARGETS[r.side]}`, r.ratio >= RATIO_TARGETS[r.side]]);
  if (!r.variants && r.side >= 256) checks.push([`longest task <= ${LONG_TASK_TARGET_MS} ms`, r.longTaskMs <= LONG_TASK_TARGET_MS], [`key answer <= ${KEY_TARGET_MS} ms`, r.keyMs <= KEY_TARGET_MS]);
  if (r.variants && r.side === 256) checks.push(['fps >= 30', r.fps >= 30]);
  for (const [what, ok] of checks) console.log(`  ${r.map}: ${what}: ${ok ? 'met' : 'MISSED'}`);
}
for (const r of results) if (r.msPerBoard) console.log(`${r.map}: load ${r.loadMs} ms; ms per iteration ${Object.entries(r.msPerBoard).map(([k, v]) => `${k} ${v == null ? '-' : v.toFixed(1)}`).join(', ')}`);
console.log(`\nwasm: ${wasmBytes} bytes (${wasmGzip} gzipped)`);
