// The colonies in workers (threads.js, colony-worker.js): during a run on a 256x256 map a
// stroke, an undo, a redo, an S drag and an explained move all work and the stats stay true
// to the boards; the page's run with a wall painted at iteration k is `jpiaco run` with the
// same change script, iteration by iteration, in the workers and on the page's thread
// (`?workers=0`, the fallback, which says where it runs).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';
import { opener, cellPoint, drag, loadPreset, text, LONG_RUN } from './page-kit.mjs';
import { untilSettled, untilState } from './hooks.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
/** The native CLI (`cargo test --release` builds it); JPIACO_BIN names another. */
const BIN = process.env.JPIACO_BIN || join(process.env.CARGO_TARGET_DIR || join(root, 'target'), 'release', 'jpiaco');

const at = {};
let server;

before(async () => {
  ({ server, url: at.url } = await serve(join(root, 'dist')));
  at.ctx = await launch();
});

after(async () => {
  await at.ctx?.close();
  server?.close();
});

const { open, fresh } = opener(at);

/** Loads a random map of `side` whose corners are joined; returns its seed. */
function connectedRandom(page, side) {
  return page.evaluate((n) => {
    for (let s = 1; s < 200; s++) {
      jpiacoPage.loadRandom(n, n, 0.2, s);
      if (jpiacoPage.world.optimal() != null) return s;
    }
    throw new Error('no connected random map');
  }, side);
}

/** Waits until every board has run `k` iterations more than now. */
async function iterationsOn(page, k) {
  const now = await page.evaluate(() => jpiacoPage.world.iteration());
  await page.waitForFunction((n) => jpiacoPage.world.iteration() >= n, now + k, { timeout: 60000 });
}

/**
 * What each board shows against the map: best path cells on walls, whether it joins S and
 * G, its length measured on the map against the best length shown, the iteration shown.
 */
function shown(page) {
  return page.evaluate(() => {
    const { world } = jpiacoPage;
    const cells = world.cells();
    const w = world.width();
    const [sx, sy] = world.start();
    const [gx, gy] = world.goal();
    const out = { iteration: world.iteration(), start: [sx, sy], boards: {} };
    for (const name of world.names) {
      const best = Array.from(world.views[name].bestPath());
      let length = 0;
      for (let i = 1; i < best.length; i++) {
        const dx = Math.abs((best[i] % w) - (best[i - 1] % w));
        const dy = Math.abs(Math.floor(best[i] / w) - Math.floor(best[i - 1] / w));
        length += dx && dy ? Math.SQRT2 : 1;
      }
      out.boards[name] = {
        cells: best.length,
        onWalls: best.filter((i) => cells[i]).length,
        joins: best.length === 0 || (best[0] === sy * w + sx && best[best.length - 1] === gy * w + gx),
        length,
        lengthShown: document.getElementById(`best-length-${name}`).textContent,
        iterationShown: Number(document.getElementById(`iteration-${name}`).textContent),
      };
    }
    return out;
  });
}

/** Pauses, waits for both boards to stand still, and checks the boards and stats are true to the map. */
async function assertTrueWhenPaused(page, what) {
  if ((await page.evaluate(() => jpiacoPage.machine.state)) === 'running') await page.click('[data-testid=pause]');
  await untilSettled(page);
  const s = await shown(page);
  for (const [name, b] of Object.entries(s.boards)) {
    const where = `${what}, ${name}`;
    assert.equal(b.onWalls, 0, `${where}: the best path crosses walls`);
    assert.ok(b.joins, `${where}: the best path does not join S and G`);
    assert.equal(b.iterationShown, s.iteration, `${where}: the iteration shown`);
    if (b.cells) assert.equal(b.lengthShown, b.length.toFixed(4), `${where}: the best length shown is the path's`);
    else assert.equal(b.lengthShown, '-', `${where}: a best length with no path`);
  }
  return s;
}

test('during a run on a 256x256 map: a stroke, undo, redo, an S drag and an explained move work, the stats stay true', { timeout: 240000 }, async () => {
  const page = await fresh();
  assert.equal(await page.evaluate(() => document.body.dataset.colonies), 'workers');
  await connectedRandom(page, 256);
  await page.evaluate((n) => { jpiacoPage.world.setParams({ iterations: n }); jpiacoPage.setSpeed(61); }, LONG_RUN);
  await page.click('[data-testid=play]');
  await iterationsOn(page, 3);
  assert.match(await text(page, 'status'), /each in a worker of its own/);
  const edits = () => page.evaluate(() => jpiacoPage.world.edits.length);
  // A stroke across the middle while it runs: the change goes to both boards.
  const before = await page.evaluate(() => Array.from(jpiacoPage.world.cells()));
  await drag(page, 'grid', [60, 128], [200, 128], 12);
  await page.waitForFunction(() => jpiacoPage.world.edits.length === 1);
  assert.equal(await text(page, 'state'), 'running');
  await iterationsOn(page, 2);
  await assertTrueWhenPaused(page, 'after a stroke');
  await page.click('[data-testid=play]');
  // Undo, then redo, during the run.
  await page.click('[data-testid=undo]');
  assert.deepEqual(await page.evaluate(() => Array.from(jpiacoPage.world.cells())), before, 'undo brings the map back');
  await page.waitForFunction(() => jpiacoPage.world.edits.length === 2);
  await iterationsOn(page, 2);
  await page.click('[data-testid=redo]');
  await page.waitForFunction(() => jpiacoPage.world.edits.length === 3);
  await iterationsOn(page, 2);
  await assertTrueWhenPaused(page, 'after undo and redo');
  await page.click('[data-testid=play]');
  // S dragged to a free cell nearby.
  const to = await page.evaluate(() => {
    const { world } = jpiacoPage;
    const [sx, sy] = world.start();
    const cells = world.cells();
    for (let d = 6; d < 40; d++) if (!cells[(sy + d) * world.width() + sx + d]) return [sx + d, sy + d];
    throw new Error('no free cell near S');
  });
  const from = await page.evaluate(() => jpiacoPage.world.start());
  await drag(page, 'grid', from, to, 6);
  await page.waitForFunction(() => jpiacoPage.world.edits.length === 4);
  assert.deepEqual(await page.evaluate(() => jpiacoPage.world.start()), to, 'S is where it was put down');
  await iterationsOn(page, 3);
  const s = await assertTrueWhenPaused(page, 'after an S drag');
  assert.deepEqual(s.start, to);
  // An explained move, from the board's worker.
  await page.click('[data-testid=explain]');
  await page.waitForSelector('[data-testid=explain-panel]:not([hidden]):not([data-busy])', { timeout: 30000 });
  const p = await page.locator('[data-testid=explain-candidate]').evaluateAll((trs) => trs.reduce((a, r) => a + Number(r.dataset.p), 0));
  assert.ok(Math.abs(p - 1) < 1e-6, `the candidates' chances sum to ${p}`);
  await page.click('[data-testid=explain-next]');
  await page.waitForSelector('[data-testid=explain-panel][data-move="1"]:not([data-busy])');
  assert.deepEqual(page.errors, []);
  await page.close();
});

/**
 * The page's run on the classic map with a wall painted after iteration `k`, to the run's
 * end (`iterations`): its run report (the page's own, through the workers or not).
 */
async function pageRunWithWall(page, k, iterations, cell) {
  await page.evaluate((n) => jpiacoPage.world.setParams({ iterations: n }), iterations);
  const map = await page.evaluate(() => ({ text: jpiacoPage.world.toMapText('movingai'), from: jpiacoPage.world.start(), to: jpiacoPage.world.goal() }));
  for (let i = 0; i < k; i++) await page.click('[data-testid=step]');
  await untilSettled(page);
  const [px, py] = await cellPoint(page, 'grid', ...cell);
  await page.mouse.click(px, py);
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  await page.click('[data-testid=play]');
  await untilState(page, 'finished', 60000);
  await untilSettled(page);
  const report = JSON.parse(await page.evaluate(() => jpiacoPage.world.runReport()));
  const shownBest = await page.evaluate(() => jpiacoPage.world.names.map((n) => document.getElementById(`best-length-${n}`).textContent));
  return { map, report, shownBest };
}

test('a wall painted at iteration k: the page\'s run is `jpiaco run` with the same change script, in the workers and on the page\'s thread', { timeout: 180000 }, async () => {
  assert.ok(existsSync(BIN), `${BIN}: build it with cargo build --release (or set JPIACO_BIN)`);
  const K = 12;
  const N = 40;
  const CELL = [10, 4];
  const runs = {};
  for (const [mode, path] of [['workers', ''], ['page', '?workers=0']]) {
    const page = await open(path);
    await loadPreset(page, 'classic20');
    assert.equal(await page.evaluate(() => document.body.dataset.colonies), mode);
    runs[mode] = await pageRunWithWall(page, K, N, CELL);
    assert.deepEqual(page.errors, []);
    await page.close();
  }
  const { map, report } = runs.workers;
  assert.equal(report.events.length, 1);
  assert.equal(report.events[0].iteration, K, 'the wall came after iteration k');
  // The same run natively: the wall before iteration k + 1, as a change script.
  const dir = mkdtempSync(join(tmpdir(), 'jpiaco-threads-'));
  writeFileSync(join(dir, 'map.map'), map.text);
  writeFileSync(join(dir, 'wall.txt'), `${K + 1} block ${CELL.join(',')} ${CELL.join(',')}\n`);
  execFileSync(BIN, ['run', join(dir, 'map.map'), '--from', map.from.join(','), '--to', map.to.join(','), '--iters', String(N), '--events', join(dir, 'wall.txt'), '--report', join(dir, 'run.json')]);
  const cli = JSON.parse(readFileSync(join(dir, 'run.json'), 'utf8'));
  assert.deepEqual(report.params, cli.params, 'the page runs the CLI\'s defaults');
  assert.equal(report.link, cli.link, 'the same map, endpoints and parameters');
  assert.deepEqual(report.iterations, cli.iterations, 'every iteration of both boards as the CLI ran it');
  assert.deepEqual(report.events, cli.events);
  assert.deepEqual(report.best, cli.best);
  // The page's thread gives the same run, and each page shows the CLI's last bests.
  assert.deepEqual(runs.page.report.params, cli.params);
  assert.equal(runs.page.report.link, cli.link);
  assert.deepEqual(runs.page.report.iterations, cli.iterations);
  const last = cli.iterations[N - 1].boards.map((b) => b.bestLength.toFixed(4));
  assert.deepEqual(runs.workers.shownBest, last);
  assert.deepEqual(runs.page.shownBest, last);
});

test('without workers the colonies run on the page\'s thread and the page says so', async () => {
  const page = await open('?workers=0');
  assert.equal(await page.evaluate(() => document.body.dataset.colonies), 'page');
  await page.evaluate(() => { jpiacoPage.world.setParams({ iterations: 30 }); jpiacoPage.setSpeed(61); });
  await page.click('[data-testid=play]');
  await page.waitForFunction(() => /on the page's thread: the address asks for it/.test(document.querySelector('[data-testid=status]').textContent));
  await untilState(page, 'finished', 60000);
  assert.equal(await page.evaluate(() => jpiacoPage.world.iteration()), 30);
  assert.deepEqual(page.errors, []);
  await page.close();
});
