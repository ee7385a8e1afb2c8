// Measures the built page in headless Chromium: frames per second while both colonies run
// (50 ants each, speed "max") on random maps, the time to draw one frame, and the wasm size.
// Usage: node tests/e2e/measure.mjs [SIDE | mazeSIDE | mudSIDE | riverSIDE | variantsSIDE ...]   (default 100 256):
// a random map of that side, (`maze256`) a maze, (`mud256`, `river256`) the terrain presets
// (seed 1), or (`variants100`) the four switch presets side by side on a random map of that side. Prints JSON and a table, with the longest frame seen and
// the longest time a key press (Space) took to show its answer.
import { readdirSync, statSync, readFileSync, mkdirSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
const dist = join(root, 'dist');
const args = process.argv.slice(2).filter((a) => /^(maze|mud|river|variants)?\d+$/.test(a));
const MAPS = (args.length ? args : ['100', '256']).map((a) => ({
  maze: a.startsWith('maze'),
  terrain: ['mud', 'river'].find((t) => a.startsWith(t)) || null,
  variants: a.startsWith('variants'),
  side: Number(a.replace(/^(maze|mud|river|variants)/, '')),
}));
/** The seed of the terrain maps measured. */
const TERRAIN_SEED = 1;
const WARM_MS = 1500;
const MEASURE_MS = 5000;
const DENSITY = 0.2;
/** Space presses timed per map (pause, play, ...: an even count leaves the run going). */
const KEY_PRESSES = 6;

const wasmFile = readdirSync(dist).find((f) => f.endsWith('.wasm'));
const wasmBytes = statSync(join(dist, wasmFile)).size;
const wasmGzip = gzipSync(readFileSync(join(dist, wasmFile))).length;

const { server, url } = await serve(dist);
const ctx = await launch();
const results = [];
for (const { maze, terrain, variants, side } of MAPS) {
  const page = await ctx.newPage();
  await page.goto(url);
  await page.waitForSelector('body[data-ready=true]');
  let seed = null;
  if (maze) {
    // The maze preset (a fresh seed; every maze joins its corners).
    await page.fill('#map-w', String(side));
    await page.fill('#map-h', String(side));
    await page.selectOption('[data-testid=preset]', 'maze');
    await page.waitForFunction((n) => jpiacoPage.world.width() === n, side);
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
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  await page.fill('#param-iterations', '1000000');
  await page.dispatchEvent('#param-iterations', 'change');
  // The main run, or (`variantsSIDE`) the four switch presets side by side.
  await page.click(variants ? '[data-testid=variants-run]' : '[data-testid=play]');
  await page.evaluate((variants) => {
    const v = jpiacoPage.variants;
    window.__measured = variants
      ? { iteration: () => v.planner.iteration, drawMs: () => v.drawMs, stepMs: () => v.stepMs, state: () => $state(v) }
      : { iteration: () => jpiacoPage.world.iteration(), drawMs: jpiacoPage.drawMs, stepMs: jpiacoPage.stepMs, state: () => jpiacoPage.machine.state };
    function $state(v) { return document.getElementById('variants').dataset.state; }
  }, variants);
  await page.waitForTimeout(WARM_MS);
  const m = await page.evaluate((ms) => new Promise((resolve) => {
    const M = window.__measured;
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
      else resolve({ fps: (frames * 1000) / (now - t0), itPerS: ((M.iteration() - it0) * 1000) / (now - t0), drawMs: draw / frames, stepMs: step / frames, worstFrameMs: worst, state: M.state() });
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
      iterations: jpiacoPage.variants.planner.iteration,
      ...Object.fromEntries(jpiacoPage.variants.names.map((n) => [n, document.querySelector(`[data-testid=variant-best-${n}]`).textContent.replace('best ', '')])),
    }
    : {
      iterations: jpiacoPage.world.iteration(),
      aco: document.querySelector('[data-testid=best-length-aco]').textContent,
      jpiaco: document.querySelector('[data-testid=best-length-jpiaco]').textContent,
    }), variants);
  const ground = maze ? `${side}x${side} maze`
    : terrain ? `${side}x${side} terrain: ${terrain === 'mud' ? 'mud patches' : 'river with fords'} (seed ${seed})`
    : `${side}x${side} random (${DENSITY * 100}% walls, seed ${seed})`;
  const map = variants ? `${ground}, four variants side by side` : ground;
  results.push({ map, ants: 50, ...m, best });
  await page.close();
}
await ctx.close();
server.close();

const out = { wasm: { file: wasmFile, bytes: wasmBytes, gzip_bytes: wasmGzip }, page: results };
mkdirSync(join(root, 'bench-out'), { recursive: true });
writeFileSync(join(root, 'bench-out', 'page.json'), JSON.stringify(out, null, 2));
console.log(JSON.stringify(out, null, 2));
console.log('\n| map | fps (speed max) | iterations/s per colony | step ms/frame | draw ms/frame | longest frame ms | longest key answer ms | best lengths (iteration) |');
console.log('| --- | --- | --- | --- | --- | --- | --- | --- |');
for (const r of results) console.log(`| ${r.map} | ${r.fps.toFixed(1)} | ${r.itPerS.toFixed(0)} | ${r.stepMs.toFixed(2)} | ${r.drawMs.toFixed(2)} | ${r.worstFrameMs.toFixed(0)} | ${r.keyMs == null ? '-' : r.keyMs.toFixed(0)} | ${Object.entries(r.best).filter(([k]) => k !== 'iterations').map(([k, v]) => `${k} ${v}`).join(', ')} (${r.best.iterations}) |`);
console.log(`\nwasm: ${wasmBytes} bytes (${wasmGzip} gzipped)`);
