// JPS seeding you can see: the chart keeps the previous run's curves, faded and labelled by
// what changed, on a best / L or log axis; the variants view runs the page's current
// settings as a variant beside the presets, and its Table 2 row is `jpiaco compare`'s; on
// a phone Table 2 reflows and nothing scrolls sideways. The chart is read through its
// data-* hooks (data-curves: every curve as plotted, in the axis's unit), never its pixels.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { writeFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { execFileSync } from 'node:child_process';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';
import { untilState } from './hooks.mjs';
import { opener, text, num, loadPreset } from './page-kit.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
const PHONE = { width: 390, height: 844 };

let server;
const at = {};
const { fresh } = opener(at);
const phoneAt = {};
const phone = opener(phoneAt);

before(async () => {
  ({ server, url: at.url } = await serve(join(root, 'dist')));
  phoneAt.url = at.url;
  at.ctx = await launch();
  phoneAt.ctx = await launch({ viewport: PHONE, hasTouch: true, isMobile: true });
});

after(async () => {
  await at.ctx?.close();
  await phoneAt.ctx?.close();
  server?.close();
});

/** The chart's hooks: its axis, scale, previous run's labels and every curve as plotted. */
const chartData = (page) => page.evaluate(() => {
  const d = document.querySelector('[data-testid=chart]').dataset;
  return { axis: d.axis, scale: d.scale, previous: d.previous, curves: JSON.parse(d.curves || '{}') };
});
const last = (points) => points[points.length - 1][1];

/** Plays a whole run (the default 100 iterations) as fast as the page goes. */
async function playToEnd(page, timeout) {
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  // The click event on the button itself: a status line that changes height as the
  // switch's message comes may move Play between a pointer click's aim and its press.
  await page.dispatchEvent('[data-testid=play]', 'click');
  try {
    await untilState(page, 'finished', timeout);
  } catch (e) {
    const at = await page.evaluate(() => ({ state: jpiacoPage.machine.state, iteration: jpiacoPage.world.iteration(), status: document.getElementById('status').textContent, fps: jpiacoPage.fps() }));
    throw new Error(`the run did not finish: ${JSON.stringify(at)}`, { cause: e });
  }
}

/** Switches JPS seeding off in the improvements panel, as a teacher does; the run is dropped. */
async function seedingOff(page) {
  await page.uncheck('#sw-jpsSeed');
  await page.waitForFunction(() => jpiacoPage.world.params().jpsSeed === false);
  await untilState(page, 'idle');
}

/**
 * Runs with JPS seeding, switches it off and runs again; checks the seeded run's curves stay
 * on the chart, faded and labelled, as they were; returns both runs' JPIACO curves.
 */
async function seededThenNot(page, timeout) {
  await playToEnd(page, timeout);
  const first = (await chartData(page)).curves;
  const seededBest = await num(page, 'best-length-jpiaco');
  assert.equal(await page.isDisabled('[data-testid=chart-clear]'), true, 'nothing to clear before a second run');
  await seedingOff(page);
  await playToEnd(page, timeout);
  const after = await chartData(page);
  assert.match(after.previous, /JPIACO, before JPS seeding off/);
  assert.match(after.previous, /classic ACO, previous run/, 'the classic colony did not change');
  // The previous run's curves are the first run's, point for point.
  assert.deepEqual(after.curves['previous:jpiaco'], first.jpiaco);
  assert.deepEqual(after.curves['previous:aco'], first.aco);
  assert.equal(await page.isDisabled('[data-testid=chart-clear]'), false);
  return { after, seededBest, unseededBest: await num(page, 'best-length-jpiaco') };
}

test('the previous run\'s curves stay, faded and labelled "before JPS seeding off", after switching seeding off and running again; Clear forgets them', { timeout: 120000 }, async () => {
  const page = await fresh();
  const { after } = await seededThenNot(page, 60000);
  assert.equal(after.axis, 'length');
  assert.ok(after.curves.jpiaco.length > 0, 'the new run has its own curve');
  await page.click('[data-testid=chart-clear]');
  await page.waitForFunction(() => document.querySelector('[data-testid=chart]').dataset.previous === '');
  const cleared = await chartData(page);
  assert.equal(cleared.curves['previous:jpiaco'], undefined);
  assert.deepEqual(cleared.curves.jpiaco, after.curves.jpiaco, 'Clear keeps the current run');
  assert.equal(await page.isDisabled('[data-testid=chart-clear]'), true);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('on the 256x256 rooms preset, best / L puts both JPIACO curves on one readable axis, and they differ there; a log axis and the choice kept', { timeout: 300000 }, async () => {
  const page = await fresh();
  await loadPreset(page, 'rooms', 256, 256);
  const L = await num(page, 'optimal-length');
  await page.check('[data-testid=chart-ratio]');
  const { after, seededBest, unseededBest } = await seededThenNot(page, 120000);
  assert.equal(after.axis, 'ratio');
  const [seeded, unseeded, classic] = [last(after.curves['previous:jpiaco']), last(after.curves.jpiaco), last(after.curves.aco)];
  // The plotted values are the boards' bests over L.
  assert.ok(Math.abs(seeded - seededBest / L) < 1e-3, `seeded ${seeded} vs ${seededBest}/${L}`);
  assert.ok(Math.abs(unseeded - unseededBest / L) < 1e-3, `unseeded ${unseeded} vs ${unseededBest}/${L}`);
  for (const [k, pts] of Object.entries(after.curves)) {
    for (const [, y] of pts) assert.ok(y >= 1 - 1e-9, `${k}: ${y} below the optimum`);
  }
  // Seeding shows: the seeded JPIACO ends nearer L than the unseeded one, both far from classic.
  assert.ok(unseeded - seeded > 1e-3, `seeded ${seeded}, unseeded ${unseeded}`);
  assert.ok(classic > unseeded, `classic ${classic}`);
  // A log axis plots the same values.
  await page.check('[data-testid=chart-log]');
  await page.waitForFunction(() => document.querySelector('[data-testid=chart]').dataset.scale === 'log');
  assert.deepEqual((await chartData(page)).curves, after.curves);
  // The choice is kept in this browser, like the page's map.
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(await page.isChecked('[data-testid=chart-ratio]'), true);
  assert.equal(await page.isChecked('[data-testid=chart-log]'), true);
  await page.waitForFunction(() => document.querySelector('[data-testid=chart]').dataset.scale === 'log');
  assert.deepEqual(page.errors, []);
  await page.close();
});

/** The box of the element `testid` (null when it takes no room). */
const boxOf = (page, testid) => page.evaluate((t) => {
  const el = document.querySelector(`[data-testid=${t}]`);
  const r = el.getBoundingClientRect();
  return r.height > 0 ? { h: r.height } : null;
}, testid);

test('the current settings run as a variant beside the presets, named by how they differ from the defaults, and its Table 2 row is `jpiaco compare --variants custom`\'s', { timeout: 240000 }, async () => {
  const page = await fresh();
  // Before the first run the view has no empty boards, chart or table.
  for (const t of ['variant-boards', 'variants-chart', 'variants-table2']) assert.equal(await boxOf(page, t), null, `${t} takes room before a run`);
  await page.evaluate(() => jpiacoPage.world.setParams({ ants: 20, iterations: 40 }));
  await seedingOff(page);
  const name = 'JPIACO, ants m 20, JPS seeding off';
  assert.equal(await text(page, 'variant-custom-label'), `Current settings: ${name}`);
  for (const p of ['classic', 'paper', 'oracle']) await page.uncheck(`[data-testid=variant-${p}]`);
  await page.check('[data-testid=variant-custom]');
  await page.click('[data-testid=variants-run]');
  await page.waitForSelector('[data-testid=variants][data-state=finished]', { timeout: 60000 });
  const boards = await page.evaluate(() => [...document.querySelectorAll('#variant-boards figure')].map((f) => [f.querySelector('canvas').dataset.testid, f.querySelector('figcaption span').textContent]));
  assert.deepEqual(boards, [['variant-board-jpiaco', 'JPIACO (default)'], ['variant-board-custom', name]]);
  // The custom board runs the page's settings: its seed cells are none, JPIACO's are the JPS path.
  const seeds = await page.evaluate(() => ['jpiaco', 'custom'].map((b) => jpiacoPage.variants.boards[b].view.seedCells().length));
  assert.ok(seeds[0] > 0 && seeds[1] === 0, `seed cells ${seeds}`);
  await page.fill('[data-testid=variant-seeds]', '3');
  await page.click('[data-testid=variants-table]');
  await page.waitForSelector('[data-testid=variants-table2][data-state=done]', { timeout: 120000 });
  const table = await page.evaluate(() => jpiacoPage.variants.table);
  const rows = await page.$$eval('[data-testid=variants-table2-rows] tr', (trs) => trs.map((tr) => tr.querySelector('th').textContent));
  assert.deepEqual(rows, ['JPIACO (default)', name]);
  // The CLI on the same map, endpoints and settings, with the same switch as a flag.
  const map = await page.evaluate(() => jpiacoPage.world.toMapText('movingai'));
  const [[sx, sy], [gx, gy]] = await page.evaluate(() => [jpiacoPage.world.start(), jpiacoPage.world.goal()]);
  const file = join(mkdtempSync(join(tmpdir(), 'jpiaco-custom-')), 'map.map');
  writeFileSync(file, map);
  const cli = execFileSync('cargo', ['run', '--release', '--quiet', '--bin', 'jpiaco', '--', 'compare', file,
    '--from', `${sx},${sy}`, '--to', `${gx},${gy}`, '--variants', 'jpiaco,custom', '--jps-seed', 'off',
    '--seeds', '3', '--ants', '20', '--iters', '40', '--no-timings', '--json'], { cwd: root, encoding: 'utf8' });
  assert.deepEqual(table, JSON.parse(cli));
  assert.equal(table.rows[1].label, name);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('on a 390x844 phone, Table 2 reflows into the screen: nothing scrolls sideways', { timeout: 180000 }, async () => {
  const page = await phone.fresh();
  await page.evaluate(() => jpiacoPage.world.setParams({ iterations: 20, jpsSeed: false }));
  await page.check('[data-testid=variant-custom]');
  await page.fill('[data-testid=variant-seeds]', '1');
  await page.click('[data-testid=variants-run]');
  await page.click('[data-testid=variants-table]');
  await page.waitForSelector('[data-testid=variants-table2][data-state=done]', { timeout: 120000 });
  await page.waitForSelector('[data-testid=variants][data-state=finished]', { timeout: 60000 });
  await page.locator('[data-testid=variants-table2]').scrollIntoViewIfNeeded();
  const m = await page.evaluate(() => {
    const t = document.querySelector('[data-testid=variants-table2]');
    const cell = t.querySelector('tbody td');
    return {
      page: document.documentElement.scrollWidth, window: window.innerWidth,
      table: t.scrollWidth, box: t.clientWidth, right: t.getBoundingClientRect().right,
      rows: t.querySelectorAll('tbody tr').length,
      cue: getComputedStyle(cell, '::before').content,
    };
  });
  assert.equal(m.rows, 5, 'four presets and the custom variant');
  assert.ok(m.page <= m.window, `the page is ${m.page}px wide in a ${m.window}px window`);
  assert.ok(m.table <= m.box + 1 && m.right <= m.window, `Table 2 is ${m.table}px in a ${m.box}px box ending at ${m.right}`);
  // Each value sits under its column's name.
  assert.equal(m.cue, '"Mean best length"');
  assert.deepEqual(page.errors, []);
  await page.close();
});
