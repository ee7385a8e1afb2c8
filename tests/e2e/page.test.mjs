// End-to-end tests of the built page (dist/) in headless Chromium.
// Run by scripts/test.sh after `trunk build`; screenshots go to tests/e2e/screenshots/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';
import { afterLoad, afterSave, alertOf, untilSettled, untilState } from './hooks.mjs';
import { opener, text, num, cellPoint, drag, cellsOf, loadPreset, openMap, LONG_RUN } from './page-kit.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const dist = join(here, '..', '..', 'dist');
const shots = join(here, 'screenshots');
mkdirSync(shots, { recursive: true });

let server;
/** The browser context and the served page's URL, filled by `before`; `open` and `fresh` read them. */
const at = {};
const { open, fresh } = opener(at);

before(async () => {
  ({ server, url: at.url } = await serve(dist));
  at.ctx = await launch();
});

after(async () => {
  await at.ctx?.close();
  server?.close();
});

test('painting a wall by dragging blocks those cells on both maps', async () => {
  const page = await fresh();
  await loadPreset(page, 'empty', 20, 20);
  // Few intermediate events: the pointer skips cells, paintLine must fill them.
  await drag(page, 'grid', [3, 10], [16, 10], 3);
  for (const which of ['jpiaco', 'aco']) {
    const cells = await cellsOf(page, which);
    for (let x = 3; x <= 16; x++) assert.equal(cells[10 * 20 + x], 1, `${which}: cell (${x},10) not blocked`);
    assert.equal(cells.reduce((a, b) => a + b, 0), 14, `${which}: only the stroke is blocked`);
  }
  // A stroke that starts on a wall erases.
  await drag(page, 'grid', [5, 10], [8, 10], 2);
  const cells = await cellsOf(page, 'jpiaco');
  for (let x = 5; x <= 8; x++) assert.equal(cells[10 * 20 + x], 0, `cell (${x},10) not erased`);
  // Dragging the goal marker moves it.
  await drag(page, 'grid', [19, 19], [15, 17], 4);
  assert.deepEqual(await page.evaluate(() => jpiacoPage.world.goal()), [15, 17]);
  await page.screenshot({ path: join(shots, 'painted.png'), fullPage: true });
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('play advances both colonies and the chart; pause and step', async () => {
  const page = await fresh();
  assert.equal(await num(page, 'iteration-aco'), 0);
  assert.ok(Math.abs((await num(page, 'optimal-length')) - 37.8995) < 1e-4);
  await page.click('[data-testid=play]');
  // Both boards past 15 (in workers each board shows its own iteration; the faster may be a few ahead).
  await page.waitForFunction(() => ['aco', 'jpiaco'].every((b) => Number(document.querySelector(`[data-testid=iteration-${b}]`).textContent) >= 15), null, { timeout: 15000 });
  const points = Number(await page.getAttribute('[data-testid=chart]', 'data-points'));
  assert.ok(points >= 30, `chart has ${points} points`);
  await page.click('[data-testid=pause]');
  await untilSettled(page);
  const a = await num(page, 'iteration-aco');
  const j = await num(page, 'iteration-jpiaco');
  assert.equal(a, j, 'colonies run in lockstep');
  assert.ok((await num(page, 'best-length-jpiaco')) >= 37.8995 - 1e-4);
  assert.ok((await num(page, 'best-length-aco')) >= 37.8995 - 1e-4);
  await page.screenshot({ path: join(shots, 'running.png'), fullPage: true });
  await page.click('[data-testid=step]');
  await untilSettled(page);
  assert.equal(await num(page, 'iteration-aco'), a + 1);
  await page.keyboard.press('ArrowRight');
  await untilSettled(page);
  assert.equal(await num(page, 'iteration-jpiaco'), a + 2);
  // The chart is drawn at the next frame after the steps: wait for it, not for a sleep.
  await page.waitForFunction((p) => Number(document.querySelector('[data-testid=chart]').dataset.points) > p, points, { timeout: 5000 });
  await page.click('[data-testid=reset]');
  assert.equal(await num(page, 'iteration-jpiaco'), 0);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('presets, files, reload and bad input', async () => {
  const page = await fresh();
  await loadPreset(page, 'arena');
  assert.deepEqual(await page.evaluate(() => [jpiacoPage.world.width(), jpiacoPage.world.height()]), [49, 49]);
  await loadPreset(page, 'maze', 31, 25);
  assert.deepEqual(await page.evaluate(() => [jpiacoPage.world.width(), jpiacoPage.world.height()]), [31, 25]);
  assert.ok((await num(page, 'optimal-length')) > 0);

  // Open a map file through the picker.
  const map = 'type octile\nheight 4\nwidth 6\nmap\n......\n.@@@@.\n......\n@@@@@.\n';
  await openMap(page, 'small.map', map);
  assert.match(await text(page, 'status'), /^Opened small\.map/);
  const opened = await cellsOf(page, 'jpiaco');
  assert.equal(opened.length, 24);
  assert.deepEqual(opened.slice(6, 12), [0, 1, 1, 1, 1, 0]);

  // Drop a file on a board.
  await afterLoad(page, () => page.evaluate(() => {
    const dt = new DataTransfer();
    dt.items.add(new File(['0000000\n0111110\n0000000\n'], 'dropped.txt', { type: 'text/plain' }));
    document.querySelector('[data-testid=grid]').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }));
  assert.match(await text(page, 'status'), /^Opened dropped\.txt/);
  assert.deepEqual(await page.evaluate(() => [jpiacoPage.world.width(), jpiacoPage.world.height()]), [7, 3]);
  // Reload once the map is saved: it is kept.
  assert.equal(await afterSave(page, () => openMap(page, 'small.map', map)), 'saved');
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  assert.deepEqual(await cellsOf(page, 'jpiaco'), opened);

  // A bad file shows a message and keeps the map.
  await openMap(page, 'bad.map', 'type octile\nheight 2\nwidth 2\nmap\n..\n.X\n');
  assert.match(await alertOf(page, 'file'), /^bad\.map was not loaded: .*line 6/);
  assert.deepEqual(await cellsOf(page, 'jpiaco'), opened);
  // It stays through routine messages until dismissed.
  await page.click('[data-testid=new-seed]');
  assert.match(await text(page, 'status'), /^New seed/);
  assert.match(await alertOf(page, 'file'), /^bad\.map/);
  await page.click('[data-testid=dismiss-file]');
  assert.equal(await alertOf(page, 'file'), null);

  // A bad parameter shows a message next to its field and is not applied.
  await page.fill('#param-alpha', '-1');
  await page.dispatchEvent('#param-alpha', 'change');
  assert.match(await page.textContent('#param-alpha-error'), /alpha: must be a number in \[0, 20\]/);
  assert.equal(await page.evaluate(() => jpiacoPage.world.params().alpha), 1);
  await page.fill('#param-ants', '12');
  await page.dispatchEvent('#param-ants', 'change');
  assert.equal(await page.evaluate(() => jpiacoPage.world.views.aco.params().ants), 12);

  // An unreachable goal is an alert, and Play says why it cannot start; a map that joins
  // S and G clears it.
  await openMap(page, 'walled.txt', '00100\n00100\n00100\n');
  assert.match(await alertOf(page, 'unreachable'), /unreachable/i);
  await page.click('[data-testid=play]');
  assert.match(await alertOf(page, 'unreachable'), /^Goal unreachable: no path from start \(0,0\) to goal \(4,2\)/);
  assert.equal(await page.textContent('[data-testid=state]'), 'idle');
  await openMap(page, 'open.txt', '00000\n00100\n00100\n');
  assert.equal(await alertOf(page, 'unreachable'), null);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a shared link opens the same map; a broken link keeps the current one', async () => {
  const page = await fresh();
  await loadPreset(page, 'random', 30, 20);
  const link = await page.evaluate(() => jpiacoPage.world.toLink());
  const cells = await cellsOf(page, 'jpiaco');
  const other = await open('#' + encodeURIComponent(link));
  assert.deepEqual(await cellsOf(other, 'jpiaco'), cells);
  await other.close();
  const broken = await open('#' + encodeURIComponent(link.slice(0, link.length / 2)));
  assert.match(await alertOf(broken, 'restore'), /link is broken/);
  assert.equal((await cellsOf(broken, 'jpiaco')).length, cells.length, 'kept the saved map');
  assert.deepEqual(broken.errors, []);
  await broken.close();
  await page.close();
});

test('generated presets always join S and G; a carved passage is reported', async () => {
  const page = await fresh();
  // Random obstacles at 100x100 and the default density: an optimal length, never "unreachable".
  assert.equal(await page.inputValue('#density'), '25');
  await loadPreset(page, 'random', 100, 100);
  for (let i = 0; i < 4; i++) {
    // Again, with another random seed.
    if (i > 0) await afterLoad(page, () => page.click('#apply-preset'));
    const status = await text(page, 'status');
    assert.match(status, /^Loaded preset Random obstacles \(100x100\), optimal length \d+\.\d{4}/);
    assert.doesNotMatch(status, /unreachable/i);
    assert.ok((await num(page, 'optimal-length')) > 0);
  }
  // A seed whose map cut the goal off: the preset with that seed says what it carved.
  const seed = await page.evaluate(() => {
    for (let s = 0; s < 200; s++) if (jpiacoPage.loadRandom(100, 100, 0.25, s) > 0) return s;
    return null;
  });
  assert.notEqual(seed, null, 'no seed in 0..200 needed a passage');
  await page.evaluate((s) => { Math.random = () => s / 2 ** 31; }, seed);
  await afterLoad(page, () => page.click('#apply-preset'));
  assert.match(await text(page, 'status'), /optimal length \d+\.\d{4} — carved a passage through \d+ walls? to connect S and G\.$/);
  const cells = await cellsOf(page, 'jpiaco');
  assert.deepEqual(await cellsOf(page, 'aco'), cells, 'both boards carved alike');
  // S and G on (or next to) the corners, as for every preset.
  const [s, g] = await page.evaluate(() => [jpiacoPage.world.start(), jpiacoPage.world.goal()]);
  assert.ok(s[0] + s[1] <= 4 && g[0] + g[1] >= 194, `S ${s}, G ${g}`);
  await page.screenshot({ path: join(shots, 'carved.png'), fullPage: true });

  // Block obstacles follow the density slider; rooms have walls and a path.
  await page.fill('#density', '40');
  await loadPreset(page, 'blocks', 80, 60);
  assert.match(await text(page, 'status'), /^Loaded preset Block obstacles \(80x60\), optimal length/);
  const blocks = await cellsOf(page, 'jpiaco');
  const share = blocks.reduce((a, b) => a + b, 0) / blocks.length;
  assert.ok(share > 0.3 && share < 0.45, `wall share ${share}`);
  await loadPreset(page, 'rooms', 70, 50);
  assert.match(await text(page, 'status'), /^Loaded preset Rooms \(70x50\), optimal length/);
  const rooms = await cellsOf(page, 'jpiaco');
  assert.ok(rooms.reduce((a, b) => a + b, 0) > 100, 'rooms have walls');
  await page.screenshot({ path: join(shots, 'rooms.png'), fullPage: true });

  // The speed control: its largest value means "max".
  const max = await page.getAttribute('[data-testid=speed]', 'max');
  await page.fill('[data-testid=speed]', max);
  assert.equal(await page.textContent('#speed-out'), 'max');
  await page.fill('[data-testid=speed]', '5');
  assert.equal(await page.textContent('#speed-out'), '5 it/s');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the random preset at 256 and 512: both colonies show a best length after 100 iterations', { timeout: 120000 }, async () => {
  const page = await fresh();
  for (const side of [256, 512]) {
    await loadPreset(page, 'random', side, side);
    assert.ok((await num(page, 'optimal-length')) > 0, `${side}: optimal length`);
    assert.ok(Number(await text(page, 'fewest-turns')) > 0, `${side}: fewest turns`);
    await page.evaluate(() => jpiacoPage.setSpeed(61));
    await page.click('[data-testid=play]');
    // The run stops by itself after its 100 iterations (the default K).
    await untilState(page, 'finished', 100000);
    assert.equal(await num(page, 'iteration-jpiaco'), 100);
    for (const c of ['aco', 'jpiaco']) {
      const best = Number(await text(page, `best-length-${c}`));
      assert.ok(best >= (await num(page, 'optimal-length')) - 1e-6, `${side} ${c}: best length ${best}`);
    }
    // JPIACO within 1% (2% at 512) of the optimum, as the quality suite holds it.
    const ratio = Number(await text(page, 'best-length-jpiaco')) / (await num(page, 'optimal-length'));
    assert.ok(ratio <= (side > 256 ? 1.02 : 1.01), `${side}: jpiaco ratio ${ratio}`);
  }
  await page.close();
});

test('the parameter form and the switches are built from Planner.paramSchema()', async () => {
  const page = await fresh();
  const found = await page.evaluate(() => {
    const schema = Array.from(window.wasmBindings.Planner.paramSchema());
    return schema.map((s) => {
      const field = document.getElementById(`param-${s.name}`);
      const box = document.getElementById(`sw-${s.name}`);
      return {
        name: s.name, kind: s.kind, label: s.label, allowed: s.allowed, def: s.default,
        field: field && { tag: field.tagName, title: field.title, min: field.min, max: field.max,
          options: field.tagName === 'SELECT' ? Array.from(field.options, (o) => o.value) : null,
          label: document.querySelector(`label[for=param-${s.name}]`)?.textContent },
        box: box && { checked: box.checked, label: box.parentElement.textContent.trim() },
        choices: s.choices ? Array.from(s.choices) : null,
      };
    });
  });
  assert.ok(found.length >= 26, `schema has ${found.length} parameters`);
  for (const s of found) {
    if (s.kind === 'switch') {
      assert.ok(s.box, `${s.name} has a checkbox`);
      assert.equal(s.box.checked, s.def, `${s.name} checkbox shows its default`);
      assert.equal(s.box.label, s.label);
      assert.equal(s.field, null);
      continue;
    }
    assert.ok(s.field, `${s.name} has a field`);
    assert.equal(s.field.label, s.label);
    assert.ok(s.field.title.includes(s.allowed), `${s.name} title says ${s.allowed}`);
    if (s.kind === 'choice') assert.deepEqual(s.field.options, s.choices);
    else assert.equal(s.field.tag, 'INPUT');
  }
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('"New seed" draws a fresh seed for both colonies and shows it in the form', async () => {
  const page = await fresh();
  const seedOf = () => page.evaluate(() => [jpiacoPage.world.views.jpiaco.params().seed, jpiacoPage.world.views.aco.params().seed, Number(document.getElementById('param-seed').value)]);
  const before = await seedOf();
  await page.click('[data-testid=new-seed]');
  const first = await seedOf();
  await page.click('[data-testid=new-seed]');
  const second = await seedOf();
  for (const s of [first, second]) {
    assert.equal(s[0], s[1], 'both colonies share the seed');
    assert.equal(s[0], s[2], 'the form shows it');
    assert.ok(Number.isInteger(s[0]) && s[0] >= 0 && s[0] <= Number.MAX_SAFE_INTEGER);
  }
  assert.notEqual(first[0], before[0]);
  assert.notEqual(first[0], second[0]);
  assert.match(await text(page, 'status'), /New seed \d+/);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the smoothed layer draws and its length is at most the grid length', async () => {
  const page = await fresh();
  await page.check('[data-testid=layer-smooth]');
  // Before a run the JPIACO board shows the smoothed JPS path.
  const before = await page.evaluate(() => jpiacoPage.world.jpsSmoothed && jpiacoPage.world.jpsSmoothed.length);
  assert.ok(before > 0 && before <= (await page.evaluate(() => jpiacoPage.world.optimal())) + 1e-9);
  for (let i = 0; i < 5; i++) await page.click('[data-testid=step]');
  await untilSettled(page);
  for (const name of ['aco', 'jpiaco']) {
    const smoothed = Number(await text(page, `smoothed-length-${name}`));
    const best = Number(await text(page, `best-length-${name}`));
    assert.ok(Number.isFinite(smoothed) && smoothed > 0, `${name}: ${smoothed}`);
    assert.ok(smoothed <= best + 1e-4, `${name}: smoothed ${smoothed} > grid ${best}`);
  }
  // The layer is drawn: the smoothed colour appears on the JPIACO board.
  const drawn = await page.evaluate(() => {
    const c = document.querySelector('#grid');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    for (let i = 0; i < d.length; i += 4) if (d[i] === 10 && d[i + 1] === 143 && d[i + 2] === 112) return true;
    return false;
  });
  assert.ok(drawn, 'the smoothed path is on the board');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('undo and redo, one stroke at a time, also during a run', async () => {
  const page = await fresh();
  const box = await page.locator('[data-testid=grid]').boundingBox();
  const click = async (x, y) => page.mouse.click(box.x + ((x + 0.5) / 20) * box.width, box.y + ((y + 0.5) / 20) * box.height);
  const cell = (x, y) => page.evaluate(([x, y]) => jpiacoPage.world.cells()[y * 20 + x], [x, y]);
  assert.equal(await page.isDisabled('[data-testid=undo]'), true);
  await click(15, 1);
  assert.equal(await cell(15, 1), 1);
  await page.click('[data-testid=undo]');
  assert.equal(await cell(15, 1), 0, 'undo frees the painted cell');
  await page.keyboard.press('Control+Shift+Z');
  assert.equal(await cell(15, 1), 1, 'redo paints it again');
  // During a run: the run goes on through undo, on both planners alike.
  await page.click('[data-testid=step]');
  await page.click('[data-testid=step]');
  await click(16, 1);
  await page.keyboard.press('Control+Z');
  assert.equal(await cell(16, 1), 0);
  assert.equal(await page.evaluate(() => jpiacoPage.world.views.aco.cells()[1 * 20 + 16]), 0);
  await page.click('[data-testid=step]');
  await untilSettled(page);
  assert.equal(await text(page, 'iteration-jpiaco'), '3', 'the run went on');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the curves export as CSV: a header and one line per iteration', async () => {
  const page = await fresh();
  for (let i = 0; i < 6; i++) await page.click('[data-testid=step]');
  await untilSettled(page);
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid=export-csv]')]);
  assert.equal(dl.suggestedFilename(), 'jpiaco-curves.csv');
  const { readFileSync } = await import('node:fs');
  const lines = readFileSync(await dl.path(), 'utf8').trim().split('\n');
  assert.equal(lines[0], 'iteration,aco_best,jpiaco_best,optimal');
  assert.equal(lines.length, 1 + 6, 'one line per iteration');
  const optimal = await page.evaluate(() => jpiacoPage.world.optimal());
  lines.slice(1).forEach((l, k) => {
    const [it, , jp, opt] = l.split(',');
    assert.equal(Number(it), k + 1);
    assert.ok(Math.abs(Number(opt) - optimal) < 1e-9, l);
    assert.ok(Number(jp) >= optimal - 1e-9, l);
  });
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a wall across the JPIACO best path while it runs: both runs go on around it, the chart moves the optimum, undo brings the old map back', async () => {
  const page = await fresh();
  await page.evaluate((k) => { jpiacoPage.world.setParams({ iterations: k }); jpiacoPage.setSpeed(15); }, LONG_RUN);
  await page.click('[data-testid=play]');
  await page.waitForFunction(() => Number(document.querySelector('[data-testid=iteration-jpiaco]').textContent) >= 5);
  const before = await page.evaluate(() => ({
    cells: Array.from(jpiacoPage.world.cells()),
    best: Array.from(jpiacoPage.world.views.jpiaco.bestPath()),
    optimal: jpiacoPage.world.optimal(),
  }));
  assert.ok(before.best.length > 4, 'JPIACO has a best path');
  // A vertical wall of up to five cells through the middle of that path.
  const mid = before.best[Math.floor(before.best.length / 2)];
  const [x, y] = [mid % 20, Math.floor(mid / 20)];
  const [top, bottom] = [Math.max(0, y - 2), Math.min(19, y + 2)];
  const p0 = await cellPoint(page, 'grid', x, y);
  const p1 = await cellPoint(page, 'grid', x, top);
  const p2 = await cellPoint(page, 'grid', x, bottom);
  await page.mouse.move(...p0);
  await page.mouse.down();
  await page.mouse.move(...p1, { steps: 4 });
  await page.mouse.move(...p2, { steps: 8 });
  await page.mouse.up();
  const wall = await page.evaluate(([x, top, bottom]) => {
    const c = jpiacoPage.world.cells();
    const out = [];
    for (let y = top; y <= bottom; y++) if (c[y * 20 + x]) out.push(y * 20 + x);
    return out;
  }, [x, top, bottom]);
  assert.ok(wall.includes(mid), 'the wall crosses the best path');
  assert.equal(await text(page, 'state'), 'running', 'the run goes on');
  const it0 = await num(page, 'iteration-jpiaco');
  await page.waitForFunction((k) => ['iteration-jpiaco', 'iteration-aco'].every((id) => Number(document.querySelector(`[data-testid=${id}]`).textContent) >= k + 5), it0);
  // The chart marks the edit and draws the new optimum, which is A*'s on the new map.
  const chart = await page.evaluate(() => ({ ...document.querySelector('[data-testid=chart]').dataset }));
  const astar = await page.evaluate(() => jpiacoPage.world.planner.astar().length);
  assert.equal(chart.edits, '1');
  assert.equal(chart.optima, '2', 'the optimum line steps at the edit');
  assert.equal(chart.optimal, astar.toFixed(4));
  assert.equal(await text(page, 'optimal-length'), astar.toFixed(4));
  // The page's optimum comes from JPS+ (its table kept up to date as the map is painted).
  assert.equal(await page.evaluate(() => jpiacoPage.world.jps.algo), 'jpsplus');
  assert.ok(astar >= before.optimal - 1e-9);
  // The JPIACO best path now goes around the wall.
  await page.waitForFunction(() => jpiacoPage.world.views.jpiaco.bestPath().length > 0);
  const after = await page.evaluate(() => Array.from(jpiacoPage.world.views.jpiaco.bestPath()));
  assert.ok(after.every((c) => !wall.includes(c)), 'the best path avoids the wall');
  assert.notDeepEqual(after, before.best);
  // Undo: the wall-free map is back and the run goes on.
  await page.click('[data-testid=undo]');
  assert.deepEqual(await page.evaluate(() => Array.from(jpiacoPage.world.cells())), before.cells);
  assert.equal(await text(page, 'state'), 'running');
  const it1 = await num(page, 'iteration-jpiaco');
  await page.waitForFunction((k) => Number(document.querySelector('[data-testid=iteration-jpiaco]').textContent) >= k + 3, it1);
  const back = await page.evaluate(() => ({ ...document.querySelector('[data-testid=chart]').dataset }));
  assert.equal(back.edits, '2');
  assert.equal(back.optimal, before.optimal.toFixed(4));
  assert.deepEqual(page.errors, []);
  await page.close();
});

/** Downloads what clicking `testid` saves; resolves to [file name, bytes]. */
async function downloaded(page, testid) {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click(`[data-testid=${testid}]`)]);
  const { readFileSync } = await import('node:fs');
  return [dl.suggestedFilename(), readFileSync(await dl.path())];
}

/** Hands the page a file through the `open-report` picker. */
function openReportFile(page, name, text) {
  return page.evaluate(({ name, text }) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], name, { type: 'application/json' }));
    const input = document.querySelector('[data-testid=open-report]');
    input.files = dt.files;
    input.dispatchEvent(new Event('change'));
  }, { name, text });
}

test('a saved run report reopens to the same run, matches the CLI replay, and bad reports change nothing', async () => {
  const page = await fresh();
  for (let i = 0; i < 10; i++) await page.click('[data-testid=step]');
  // A wall painted during the run is part of the report.
  const [px, py] = await cellPoint(page, 'grid', 10, 4);
  await page.mouse.click(px, py);
  for (let i = 0; i < 8; i++) await page.click('[data-testid=step]');
  const [name, bytes] = await downloaded(page, 'export-report');
  assert.equal(name, 'jpiaco-run.json');
  const report = JSON.parse(bytes.toString('utf8'));
  assert.equal(report.format, 'jpiaco-run-report');
  assert.equal(report.iterations.length, 18);
  assert.equal(report.events.length, 1);
  const before = await page.evaluate(() => ({
    aco: Array.from(jpiacoPage.world.views.aco.bestPath()),
    jpiaco: Array.from(jpiacoPage.world.views.jpiaco.bestPath()),
    lengths: [document.querySelector('[data-testid=best-length-aco]').textContent, document.querySelector('[data-testid=best-length-jpiaco]').textContent],
  }));
  // The CLI runs the page's report again and finds it the same.
  const { writeFileSync, mkdtempSync } = await import('node:fs');
  const { tmpdir } = await import('node:os');
  const { execFileSync } = await import('node:child_process');
  const file = join(mkdtempSync(join(tmpdir(), 'jpiaco-report-')), 'run.json');
  writeFileSync(file, bytes);
  const root = join(here, '..', '..');
  const cli = execFileSync('cargo', ['run', '--release', '--quiet', '--bin', 'jpiaco', '--', 'replay', file, '--json'], { cwd: root, encoding: 'utf8' });
  assert.equal(JSON.parse(cli).reproduced, true, cli);
  // Another page, another map: opening the report brings the run back, exactly.
  const other = await fresh();
  await other.evaluate(() => jpiacoPage.loadRandom(30, 30, 0.2, 5));
  await afterLoad(other, () => openReportFile(other, 'run.json', bytes.toString('utf8')));
  assert.match(await text(other, 'status'), /^Opened run\.json: 18 iterations run again, reproduced exactly/);
  assert.equal(await text(other, 'iteration-jpiaco'), '18');
  assert.equal(await text(other, 'iteration-aco'), '18');
  const after = await other.evaluate(() => ({
    aco: Array.from(jpiacoPage.world.views.aco.bestPath()),
    jpiaco: Array.from(jpiacoPage.world.views.jpiaco.bestPath()),
    lengths: [document.querySelector('[data-testid=best-length-aco]').textContent, document.querySelector('[data-testid=best-length-jpiaco]').textContent],
  }));
  assert.deepEqual(after, before);
  assert.equal(await other.evaluate(() => document.querySelector('[data-testid=chart]').dataset.edits), '1');
  // Bad reports: each refused with a message; the reopened run stays as it is.
  const good = bytes.toString('utf8');
  const hostile = [
    ['cut.json', good.slice(0, good.length / 2), /cut short/],
    ['v9.json', good.replace('"version": 1', '"version": 9'), /version 9/],
    ['huge.json', good.replace('"width": 20', '"width": 1e308'), /not valid/],
    ['markup.json', good.replace(/"link": "[^"]*"/, '"link": "<img src=x onerror=alert(1)>"'), /link/],
    ['other.json', '{"hello": "<b>world</b>"}', /not a run report/],
  ];
  for (const [fname, body, says] of hostile) {
    await afterLoad(other, () => openReportFile(other, fname, body));
    const refused = await alertOf(other, 'report');
    assert.ok(refused.startsWith(`${fname} was not opened`), refused);
    assert.match(refused, says, fname);
    assert.match(refused, /kept/, fname);
    assert.equal(await text(other, 'iteration-jpiaco'), '18', fname);
  }
  assert.equal(await other.evaluate(() => document.querySelectorAll('img').length), 0, 'markup stays text');
  // A 50 MB file is refused before it is read.
  await afterLoad(other, () => other.evaluate(() => {
    const dt = new DataTransfer();
    dt.items.add(new File([new Uint8Array(50 * 1024 * 1024).fill(32)], 'big.json'));
    const input = document.querySelector('[data-testid=open-report]');
    input.files = dt.files;
    input.dispatchEvent(new Event('change'));
  }));
  assert.match(await alertOf(other, 'report'), /^big\.json is 50\.0 MB/);
  // The good report again: reproduced, and the refusal goes.
  await afterLoad(other, () => openReportFile(other, 'run.json', good));
  assert.equal(await alertOf(other, 'report'), null);
  // The reopened run goes on in the workers, each from its board's part of the report, as
  // the run that wrote it goes on: two Steps more on each page give the same report.
  assert.equal(await other.evaluate(() => jpiacoPage.world.threaded), true, 'the reopened run goes on in the workers');
  for (const p of [page, other]) {
    for (let i = 0; i < 2; i++) {
      await p.click('[data-testid=step]');
      await untilSettled(p);
    }
  }
  assert.equal(await text(other, 'iteration-aco'), '20');
  const [first, again] = await Promise.all([page, other].map((p) => p.evaluate(() => jpiacoPage.world.runReport())));
  assert.equal(again, first, 'the reopened run went on as the original did');
  assert.deepEqual(page.errors, []);
  assert.deepEqual(other.errors, []);
  await page.close();
  await other.close();
});

test('the chart exports as SVG and PNG, each board as PNG', async () => {
  const page = await fresh();
  for (let i = 0; i < 5; i++) await page.click('[data-testid=step]');
  await untilSettled(page);
  const [svgName, svg] = await downloaded(page, 'export-chart-svg');
  assert.equal(svgName, 'jpiaco-chart.svg');
  const s = svg.toString('utf8');
  assert.match(s, /^<svg xmlns="http:\/\/www\.w3\.org\/2000\/svg"/);
  assert.equal((s.match(/<polyline /g) || []).length, 3, 'two colonies and the optimum');
  assert.match(s, /JPIACO/);
  const PNG = [0x89, 0x50, 0x4e, 0x47];
  for (const [id, want] of [['export-chart-png', 'jpiaco-chart.png'], ['export-board-aco', 'jpiaco-board-aco.png'], ['export-board-jpiaco', 'jpiaco-board-jpiaco.png']]) {
    const [fname, png] = await downloaded(page, id);
    assert.equal(fname, want);
    assert.deepEqual(Array.from(png.subarray(0, 4)), PNG, id);
    assert.ok(png.length > 500, `${id}: ${png.length} bytes`);
  }
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('explain a move: the candidates of the chosen cell, probabilities summing to 1, the pick is the ant\'s next cell', async () => {
  const page = await fresh();
  for (let i = 0; i < 3; i++) await page.click('[data-testid=step]');
  await untilSettled(page);
  await page.click('[data-testid=explain]');
  await page.waitForSelector('[data-testid=explain-panel]:not([hidden])', { timeout: 5000 });
  const antPath = (board, ant) => page.evaluate(([b, a]) => {
    const { cells, offsets } = jpiacoPage.world.views[b].antPaths();
    return Array.from(cells.subarray(offsets[a], offsets[a + 1]));
  }, [board, ant]);
  const shown = () => page.evaluate(() => {
    const panel = document.querySelector('[data-testid=explain-panel]');
    const rows = Array.from(document.querySelectorAll('[data-testid=explain-candidate]'));
    return {
      board: panel.dataset.board, ant: Number(panel.dataset.ant), move: Number(panel.dataset.move), kind: panel.dataset.kind,
      candidates: rows.map((r) => ({ x: Number(r.dataset.x), y: Number(r.dataset.y), p: Number(r.dataset.p), picked: r.dataset.picked === 'true' })),
    };
  });
  // The colony answers from its worker a moment later.
  const answered = () => page.waitForSelector('[data-testid=explain-panel]:not([data-busy])');
  await answered();
  const w = 20;
  const path = await antPath('jpiaco', 0);
  // Walk the first ant on, move by move: each pick is its next cell.
  for (let k = 0; k < 8 && k + 1 < path.length; k++) {
    const s = await shown();
    assert.equal(s.board, 'jpiaco');
    assert.equal(s.move, k);
    if (s.kind === 'step') {
      const sum = s.candidates.reduce((a, c) => a + c.p, 0);
      assert.ok(Math.abs(sum - 1) < 1e-6, `p sum to ${sum}`);
      const picked = s.candidates.filter((c) => c.picked);
      assert.equal(picked.length, 1);
      assert.equal(picked[0].y * w + picked[0].x, path[k + 1], `move ${k}: the pick is the ant's next cell`);
    }
    await page.click('[data-testid=explain-next]');
    await answered();
  }
  assert.ok((await page.textContent('#explain-formula')).includes('p(i'), 'the formula with its values');
  // Typeset: block formulas the browser lays out (MathML: the choice rule, the heuristic and,
  // for the default detour heuristic with turns, the detour and the turn term), each term in
  // the same notation.
  assert.equal(await page.locator('#explain-formula math[display=block]').count(), 4);
  const box = await page.locator('#explain-formula mfrac').first().boundingBox();
  assert.ok(box && box.height > 20, `the fraction is laid out as one: ${JSON.stringify(box)}`);
  const terms = await page.locator('#explain-terms dt').evaluateAll((dts) => dts.map((d) => [d.dataset.term, d.querySelectorAll('math').length]));
  for (const t of ['p(i->j)', 'tau_j', 'eta_ij']) assert.ok(terms.some(([n, m]) => n === t && m === 1), `the formula's term ${t} is defined under it: ${terms}`);
  // A click on a cell of an ant's path on the classic board explains that ant's move there.
  const aco = await antPath('aco', 0);
  const cell = aco[Math.min(3, aco.length - 2)];
  await page.locator('[data-testid=grid-aco]').scrollIntoViewIfNeeded();
  const [px, py] = await cellPoint(page, 'grid-aco', cell % w, Math.floor(cell / w));
  const cellsBefore = await page.evaluate(() => Array.from(jpiacoPage.world.cells()));
  await page.mouse.click(px, py);
  await answered();
  const s = await shown();
  assert.equal(s.board, 'aco', await text(page, 'status'));
  assert.deepEqual(await page.evaluate(() => Array.from(jpiacoPage.world.cells())), cellsBefore, 'picking a cell paints nothing');
  const ant = s.ant;
  const p = await antPath('aco', ant);
  const at = p.lastIndexOf(cell);
  assert.ok(at >= 0, 'the ant walked through the clicked cell');
  if (s.kind === 'step') {
    const picked = s.candidates.find((c) => c.picked);
    assert.equal(picked.y * w + picked.x, p[at + 1]);
    assert.ok(Math.abs(s.candidates.reduce((a, c) => a + c.p, 0) - 1) < 1e-6);
  }
  // Stepping on closes the panel (its ants are gone).
  await page.click('[data-testid=step]');
  await page.waitForFunction(() => document.querySelector('[data-testid=explain-panel]').hidden);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('painting cell after cell during a run: the optimum (JPS+, updated in place) always equals A*', async () => {
  const page = await fresh();
  await page.evaluate((k) => { jpiacoPage.loadRandom(40, 40, 0.2, 3); jpiacoPage.world.setParams({ iterations: k }); jpiacoPage.setSpeed(20); }, LONG_RUN);
  await page.click('[data-testid=play]');
  await page.waitForFunction(() => Number(document.querySelector('[data-testid=iteration-jpiaco]').textContent) >= 2);
  const cells = [[10, 10], [11, 10], [12, 11], [20, 5], [20, 6], [20, 7], [30, 30], [5, 35], [35, 5], [25, 25]];
  for (const [x, y] of cells) {
    const [px, py] = await cellPoint(page, 'grid', x, y);
    await page.mouse.click(px, py);
    const [shown, astar, algo] = await page.evaluate(() => [
      document.querySelector('[data-testid=optimal-length]').textContent,
      jpiacoPage.world.planner.astar(),
      jpiacoPage.world.jps.algo,
    ]);
    assert.equal(algo, 'jpsplus');
    assert.equal(shown, astar.found ? astar.length.toFixed(4) : '-', `after (${x},${y})`);
  }
  assert.equal(await text(page, 'state'), 'running');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the lesson: each step sets its map, switches and text, runs, and adds its measured row; a bad lesson is refused naming the field; a lesson link opens its step', { timeout: 240000 }, async () => {
  const page = await fresh();
  await page.click('[data-testid=lesson-start]');
  await page.waitForFunction(() => document.body.dataset.lessonStep === '1');
  const steps = await page.evaluate(async () => {
    const text = await (await fetch('lessons/paper.json')).text();
    return jpiacoPage.world.wasm.Planner.parseLesson(text).steps;
  });
  assert.ok(steps.length >= 6, `${steps.length} steps`);
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  for (let k = 0; k < steps.length; k++) {
    const step = steps[k];
    await page.waitForFunction((n) => document.body.dataset.lessonStep === String(n), k + 1);
    assert.equal(await text(page, 'lesson-step-title'), step.title);
    assert.equal(await text(page, 'lesson-text'), step.text);
    assert.equal(await text(page, 'lesson-count'), `step ${k + 1} of ${steps.length}`);
    // The step's parameters are the planner's, and the switches on the page show them.
    assert.deepEqual(await page.evaluate(() => jpiacoPage.world.params()), step.params, `step ${k + 1}`);
    const boxes = await page.evaluate(() => Object.fromEntries(jpiacoPage.world.switches.map((s) => [s, document.getElementById(`sw-${s}`).checked])));
    for (const [name, on] of Object.entries(boxes)) assert.equal(on, step.params[name], `step ${k + 1}: ${name}`);
    assert.equal(await page.evaluate(() => jpiacoPage.world.width()), 20, 'classic20');
    await page.click('[data-testid=lesson-run]');
    await untilState(page, 'finished', 60000);
    // Its row: L of the run, the right board's best, best / L, turns and stabilized-at, the
    // classic board's best / L (the control), and how many of its claims held.
    const row = await page.locator(`[data-testid=lesson-rows] tr[data-step="${k + 1}"] td`).allTextContents();
    const last = await page.evaluate(() => jpiacoPage.world.last.jpiaco);
    const L = await page.evaluate(() => jpiacoPage.world.optimal());
    assert.equal(row[0], `${k + 1}. ${step.title}`);
    assert.equal(row[1].split(' → ').pop(), L.toFixed(4));
    assert.equal(row[2], last.bestLength.toFixed(4));
    assert.equal(row[3], (last.bestLength / L).toFixed(4));
    assert.equal(row[4], String(last.bestTurns));
    assert.equal(row[5], String(last.stabilizedAt));
    assert.equal(row[6], (await page.evaluate(() => jpiacoPage.world.last.aco.bestLength) / L).toFixed(4), 'the classic board, the control');
    assert.equal(row[7], `${step.claims.length} of ${step.claims.length}`, 'the shipped lesson\'s claims hold for seed 1');
    if (step.eventCount > 0) {
      // The wall the step drops is on the map, and the run took it as an edit.
      const edits = await page.evaluate(() => jpiacoPage.world.edits.length);
      assert.ok(edits >= 1, 'the scripted wall was an edit of the run');
      const wall = await page.evaluate(() => [2, 5, 9].map((y) => jpiacoPage.world.cells()[y * 20 + 10]));
      assert.deepEqual(wall, [1, 1, 1]);
    }
    if (k < steps.length - 1) await page.click('[data-testid=lesson-next]');
  }
  // Every step run: the table shows a row for each.
  assert.equal(await page.locator('[data-testid=lesson-rows] tr').count(), steps.length);

  // A lesson file with a bad field is refused, naming the step and the field; nothing changes.
  const bad = (await (await fetch(`${at.url}lessons/paper.json`)).text()).replace('"preset": "classic"', '"preset": "classic", "params": { "rho": 2 }');
  await page.setInputFiles('[data-testid=lesson-file]', { name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(bad) });
  await page.waitForFunction(() => document.querySelector('[data-testid=alert-lesson]'));
  const alert = await alertOf(page, 'lesson');
  assert.match(alert, /^bad\.json was not opened: step 1 \(.*\): params\.rho: must be/, alert);
  assert.equal(await page.evaluate(() => document.body.dataset.lessonStep), String(steps.length));

  // "Copy lesson link" names the lesson and the step; the link opens that step. A save still
  // waiting runs first (Saver.flush), so it does not put the state's link over the lesson's.
  await page.click('[data-testid=lesson-link]');
  // Past the saver's delay: the address bar still holds the lesson's link.
  await page.waitForTimeout(400);
  assert.equal(await page.evaluate(() => location.hash), `#lesson=paper&step=${steps.length}`);
  const linked = await open('#lesson=paper&step=3');
  await linked.waitForFunction(() => document.body.dataset.lessonStep === '3');
  assert.equal(await text(linked, 'lesson-step-title'), steps[2].title);
  assert.deepEqual(page.errors, []);
  assert.deepEqual(linked.errors, []);
  await linked.close();
  await page.close();
});

test('switch presets set the JPIACO board from Rust; "Reset to defaults" brings every parameter back', async () => {
  const page = await fresh();
  const presets = await page.evaluate(() => jpiacoPage.world.wasm.Planner.switchPresets().map((p) => p.name));
  for (const name of presets) {
    await page.click(`[data-testid=switch-preset-${name}]`);
    const [got, want] = await page.evaluate((n) => {
      const w = jpiacoPage.world;
      return [w.params(), w.planner.presetParams(n)];
    }, name);
    assert.deepEqual(got, want, name);
    const boxes = await page.evaluate(() => Object.fromEntries(jpiacoPage.world.switches.map((s) => [s, document.getElementById(`sw-${s}`).checked])));
    for (const [s, on] of Object.entries(boxes)) assert.equal(on, want[s], `${name}: ${s}`);
  }
  assert.equal(await page.evaluate(() => jpiacoPage.world.params().fieldHeuristic), true, 'the oracle preset, last, reads the field');
  await page.click('[data-testid=switch-preset-defaults]');
  const [params, defaults] = await page.evaluate(() => [jpiacoPage.world.params(), Object.fromEntries(jpiacoPage.world.schema.map((s) => [s.name, s.default]))]);
  assert.deepEqual(params, defaults);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the text says what is true now: Press Play first, paused, painting while paused, the loaded size, plurals', { timeout: 120000 }, async () => {
  const page = await fresh();
  assert.match(await text(page, 'status'), /^Press Play to run both colonies\. The dashed path is the optimum by JPS\+ \(exact\): optimal length \d+\.\d{4}, fewest turns \d+/);
  // The size fields show the loaded map; a label that has the size already gets it once.
  assert.deepEqual([await page.inputValue('#map-w'), await page.inputValue('#map-h')], ['20', '20']);
  await loadPreset(page, 'arena');
  assert.match(await text(page, 'status'), /^Loaded preset MovingAI arena \(49x49\), optimal/);
  assert.deepEqual([await page.inputValue('#map-w'), await page.inputValue('#map-h')], ['49', '49']);
  await loadPreset(page, 'classic20');

  // Paused: the status says so, and what Play and Step do; painting keeps the run, and says Play goes on.
  await page.evaluate((n) => jpiacoPage.world.setParams({ iterations: n }), LONG_RUN);
  await page.evaluate(() => jpiacoPage.setSpeed(20));
  await page.click('[data-testid=play]');
  await page.waitForFunction(() => jpiacoPage.world.iteration() >= 3);
  await page.click('[data-testid=pause]');
  await untilState(page, 'paused');
  assert.match(await text(page, 'status'), /^Paused at iteration \d+: Play goes on, Step runs one iteration/);
  const free = await page.evaluate(() => { const c = jpiacoPage.world.cells(); for (let i = 0; i < c.length; i++) if (!c[i] && i > 0 && i < c.length - 1) return i; return -1; });
  const [px, py] = await cellPoint(page, 'grid', free % 20, Math.floor(free / 20));
  await page.mouse.click(px, py);
  // The run took the edit (the chart's hook), then the status says what Play does now.
  await page.waitForFunction(() => document.querySelector('[data-testid=chart]').dataset.edits === '1');
  assert.match(await text(page, 'status'), /Play goes on from here on the changed map\.$/);
  assert.equal(await page.textContent('[data-testid=state]'), 'paused');

  // A run of one iteration: "1 iteration", not "1 iterations".
  await page.click('[data-testid=reset]');
  await page.evaluate(() => { jpiacoPage.world.setParams({ iterations: 1 }); });
  await page.click('[data-testid=step]');
  await untilState(page, 'finished');
  assert.match(await text(page, 'status'), /^Finished 1 iteration: /);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the chart: a y-axis label, round ticks, the legend above the curves with the edit mark once the map changed', { timeout: 120000 }, async () => {
  const page = await fresh();
  const chartSvg = async () => String((await downloaded(page, 'export-chart-svg'))[1]);
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  await page.click('[data-testid=play]');
  await untilState(page, 'finished', 60000);
  let svg = await chartSvg();
  assert.match(svg, />best length \(cells\)</);
  assert.doesNotMatch(svg, />map edited</, 'no edit mark in the legend before an edit');
  // The y ticks (right-aligned texts) are round: one step of 1, 2 or 5 times a power of ten.
  const ends = [...svg.matchAll(/<text x="([\d.]+)"[^>]*text-anchor="end"[^>]*>([-\d.]+)</g)];
  const ticks = ends.filter((m) => m[1] === ends[0][1]).map((m) => Number(m[2]));
  assert.ok(ticks.length >= 3, `${ticks.length} ticks`);
  const step = ticks[1] - ticks[0];
  const m = step / 10 ** Math.floor(Math.log10(step));
  assert.ok([1, 2, 5].some((r) => Math.abs(m - r) < 1e-6), `tick step ${step}`);
  for (let k = 1; k < ticks.length; k++) assert.ok(Math.abs(ticks[k] - ticks[k - 1] - step) < 1e-6, `ticks ${ticks}`);
  // The legend sits above the plot: every legend text is above the plot's frame.
  const frameTop = Number(svg.match(/<rect x="[\d.]+" y="([\d.]+)" width="[\d.]+" height="[\d.]+" fill="none"/)[1]);
  const legendY = [...svg.matchAll(/<text x="[\d.]+" y="([\d.]+)"[^>]*>(classic ACO|JPIACO|optimal \(exact\))</g)].map((m) => Number(m[1]));
  assert.equal(legendY.length, 3);
  for (const y of legendY) assert.ok(y < frameTop, `legend at y ${y}, the plot starts at ${frameTop}`);
  // After an edit during a run, the edit mark is in the legend.
  await page.click('[data-testid=reset]');
  await page.evaluate((n) => jpiacoPage.world.setParams({ iterations: n }), LONG_RUN);
  await page.click('[data-testid=play]');
  await page.waitForFunction(() => jpiacoPage.world.iteration() >= 3);
  await page.click('[data-testid=pause]');
  await untilState(page, 'paused');
  const free = await page.evaluate(() => { const c = jpiacoPage.world.cells(); for (let i = 1; i < c.length - 1; i++) if (!c[i]) return i; return -1; });
  const [px, py] = await cellPoint(page, 'grid', free % 20, Math.floor(free / 20));
  await page.mouse.click(px, py);
  await page.waitForFunction(() => document.querySelector('[data-testid=chart]').dataset.edits === '1');
  svg = await chartSvg();
  assert.match(svg, />map edited</);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the boards from the keyboard: Tab to a board, arrows move a cursor, Enter toggles a wall (one undoable stroke); the cell readout names the cell', async () => {
  const page = await fresh();
  await page.focus('[data-testid=grid]');
  assert.match(await text(page, 'cell-info'), /^JPIACO board, cell \(0, 0\): the start S\./);
  // Find a free cell right of the start, reached with arrow keys.
  const target = await page.evaluate(() => { const c = jpiacoPage.world.cells(); for (let x = 1; x < 20; x++) if (!c[20 + x]) return x; return -1; });
  assert.ok(target > 0);
  await page.keyboard.press('ArrowDown');
  for (let k = 0; k < target; k++) await page.keyboard.press('ArrowRight');
  assert.match(await text(page, 'cell-info'), new RegExp(`cell \\(${target}, 1\\): free\\.`));
  assert.equal(await page.textContent('[data-testid=state]'), 'idle', 'the arrow keys did not step the run');
  await page.keyboard.press('Enter');
  const at = 20 + target;
  assert.equal(await page.evaluate((i) => jpiacoPage.world.cells()[i], at), 1, 'Enter walls the cell');
  assert.match(await text(page, 'cell-info'), /: a wall\./);
  await page.keyboard.press('Enter');
  assert.equal(await page.evaluate((i) => jpiacoPage.world.cells()[i], at), 0, 'Enter again toggles it back');
  assert.equal(await page.textContent('[data-testid=state]'), 'idle', 'Enter on a board does not play');
  // (Space on a board plays and pauses, and paints nothing: state.test.mjs.)
  await page.click('[data-testid=undo]');
  assert.equal(await page.evaluate((i) => jpiacoPage.world.cells()[i], at), 1, 'each toggle is one stroke for undo');
  // The pointer reads a cell too.
  const [px, py] = await cellPoint(page, 'grid-aco', 19, 19);
  await page.mouse.move(px, py);
  assert.match(await text(page, 'cell-info'), /^Classic ACO board, cell \(19, 19\): the goal G\./);
  assert.deepEqual(page.errors, []);
  await page.close();
});

/** axe-core's WCAG 2.1 A/AA and best-practice violations on the page as it is now. */
async function axeViolations(page) {
  const { readFileSync } = await import('node:fs');
  if (!(await page.evaluate(() => typeof window.axe === 'object'))) {
    // Through the devtools protocol, which the page's Content-Security-Policy does not cover.
    await page.evaluate(readFileSync(join(here, 'node_modules', 'axe-core', 'axe.min.js'), 'utf8'));
  }
  return page.evaluate(async () => {
    const r = await window.axe.run(document, { runOnly: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice'] });
    return r.violations.map((v) => `${v.id} (${v.impact}): ${v.help} at ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
  });
}

test('axe-core finds no violation on the page, with the explain panel open, in the lesson and in the variants view', { timeout: 120000 }, async () => {
  const page = await fresh();
  assert.deepEqual(await axeViolations(page), [], 'the page');
  await page.click('[data-testid=step]');
  await page.click('[data-testid=explain]');
  await page.waitForSelector('[data-testid=explain-panel]:not([hidden])');
  assert.deepEqual(await axeViolations(page), [], 'the explain panel open');
  await page.click('[data-testid=lesson-start]');
  await page.waitForFunction(() => document.body.dataset.lessonStep === '1');
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  await page.click('[data-testid=lesson-run]');
  await untilState(page, 'finished', 60000);
  assert.deepEqual(await axeViolations(page), [], 'the lesson with a measured row');
  await page.fill('[data-testid=variant-seeds]', '1');
  await page.click('[data-testid=variants-run]');
  await page.click('[data-testid=variants-table]');
  await page.waitForSelector('[data-testid=variants-table2][data-state=done]', { timeout: 60000 });
  await page.waitForSelector('[data-testid=variants][data-state=finished]', { timeout: 60000 });
  assert.deepEqual(await axeViolations(page), [], 'the variants side by side with their Table 2');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('every stats row explains itself: a tooltip on its header and an entry in "What the rows mean"', async () => {
  const page = await fresh();
  const rows = await page.evaluate(() => [...document.querySelectorAll('#stats tbody th')].map((th) => [th.textContent, th.title]));
  assert.ok(rows.length >= 9);
  const terms = await page.evaluate(() => [...document.querySelectorAll('[data-testid=glossary] dt')].map((dt) => dt.textContent));
  for (const [name, title] of rows) {
    assert.ok(title.length > 20, `${name}: no tooltip`);
    assert.ok(terms.includes(name), `${name}: not in the glossary`);
  }
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('four variants run side by side, and their Table 2 from the worker equals `jpiaco compare --variants`', { timeout: 180000 }, async () => {
  const page = await fresh();
  await page.evaluate(() => jpiacoPage.loadRandom(30, 30, 0.2, 3));
  await page.evaluate(() => jpiacoPage.world.setParams({ ants: 20, iterations: 40 }));
  await page.click('[data-testid=variants-run]');
  await page.waitForSelector('[data-testid=variants][data-state=finished]', { timeout: 60000 });
  // One board per preset, in preset order, and one curve each on the chart.
  const boards = await page.evaluate(() => [...document.querySelectorAll('#variant-boards canvas')].map((c) => c.dataset.testid));
  assert.deepEqual(boards, ['variant-board-classic', 'variant-board-paper', 'variant-board-jpiaco', 'variant-board-oracle']);
  assert.equal(await page.getAttribute('[data-testid=variants-chart]', 'data-points'), String(4 * 40));
  for (const name of ['classic', 'paper', 'jpiaco', 'oracle']) assert.match(await text(page, `variant-best-${name}`), /^best \d+\.\d{4}$/);
  // The main run is untouched: the variants ran on a copy.
  assert.equal(await page.evaluate(() => jpiacoPage.world.iteration()), 0);
  // Table 2 in the worker, while the page keeps answering.
  await page.fill('[data-testid=variant-seeds]', '3');
  await page.click('[data-testid=variants-table]');
  await page.waitForSelector('[data-testid=variants-table2][data-state=done]', { timeout: 120000 });
  const table = await page.evaluate(() => jpiacoPage.variants.table);
  assert.equal((await page.$$('[data-testid=variants-table2-rows] tr')).length, 4);
  // The CLI on the same map, endpoints and shared settings, for the same presets and seeds.
  const { writeFileSync, mkdtempSync } = await import('node:fs');
  const { tmpdir } = await import('node:os');
  const { execFileSync } = await import('node:child_process');
  const map = await page.evaluate(() => jpiacoPage.world.toMapText('movingai'));
  const [[sx, sy], [gx, gy]] = await page.evaluate(() => [jpiacoPage.world.start(), jpiacoPage.world.goal()]);
  const file = join(mkdtempSync(join(tmpdir(), 'jpiaco-variants-')), 'map.map');
  writeFileSync(file, map);
  const root = join(here, '..', '..');
  const cli = execFileSync('cargo', ['run', '--release', '--quiet', '--bin', 'jpiaco', '--', 'compare', file,
    '--from', `${sx},${sy}`, '--to', `${gx},${gy}`, '--variants', 'classic,paper,jpiaco,oracle',
    '--seeds', '3', '--ants', '20', '--iters', '40', '--no-timings', '--json'], { cwd: root, encoding: 'utf8' });
  assert.deepEqual(table, JSON.parse(cli));
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('every movement rule from the parameter form: under 4 and one both colonies run, and the page names the search that ran', { timeout: 60000 }, async () => {
  const page = await fresh();
  const options = await page.$$eval('#param-rule option', (os) => os.map((o) => o.value));
  assert.deepEqual(options, ['strict', 'cut', '4', 'one']);
  for (const [rule, algo, optimal] of [['4', 'jps', '42.0000'], ['one', 'astar', '34.3848'], ['strict', 'jpsplus', '37.8995']]) {
    await page.selectOption('#param-rule', rule);
    await page.waitForFunction((o) => document.querySelector('[data-testid=optimal-length]').textContent === o, optimal);
    assert.equal(await page.evaluate(() => jpiacoPage.world.jps.algo), algo, rule);
    for (let i = 0; i < 3; i++) await page.click('[data-testid=step]');
    await untilSettled(page);
    for (const board of ['aco', 'jpiaco']) {
      const best = await num(page, `best-length-${board}`);
      assert.ok(best >= Number(optimal) - 1e-4, `${rule}, ${board}: best ${best} under the optimum ${optimal}`);
    }
    await page.click('[data-testid=reset]');
  }
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a map with terrain from a matrix file: the terrain is drawn and in the legend, the exact search (A*) and JPIACO go round the mud', { timeout: 90000 }, async () => {
  const page = await fresh();
  // 40x21, a field of cost-9 mud across the middle; the way round costs less.
  const rows = Array.from({ length: 21 }, (_, y) => Array.from({ length: 40 }, (_, x) => (x >= 12 && x < 28 && y >= 3 && y < 18 ? '9' : '0')).join(''));
  await openMap(page, 'mud.txt', rows.join('\n') + '\n');
  // The legend follows the map at the next frame drawn after the load.
  await page.waitForSelector('[data-testid=legend-terrain]', { state: 'visible', timeout: 5000 });
  const exact = await page.evaluate(() => ({ algo: jpiacoPage.world.jps.algo, length: jpiacoPage.world.jps.length }));
  assert.equal(exact.algo, 'astar', 'with cell costs the exact search is A*');
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  await page.click('[data-testid=play]');
  await untilState(page, 'finished', 60000);
  const run = await page.evaluate(() => {
    const costs = jpiacoPage.world.costs();
    const best = Array.from(jpiacoPage.world.views.jpiaco.bestPath());
    return { mud: best.filter((c) => costs[c] === 9).length, length: Number(document.querySelector('[data-testid=best-length-jpiaco]').textContent), exactMud: Array.from(jpiacoPage.world.jps.path).filter((c) => costs[c] === 9).length };
  });
  assert.equal(run.exactMud, 0, 'the exact path goes round');
  assert.equal(run.mud, 0, 'JPIACO goes round');
  assert.ok(run.length <= exact.length * 1.01 + 1e-4, `JPIACO ${run.length} vs ${exact.length}`);
  // No any-angle form across terrain: the smoothed length is not shown.
  assert.equal(await text(page, 'smoothed-length-jpiaco'), '-');
  // The readout names a cell's cost.
  const [px, py] = await cellPoint(page, 'grid', 20, 10);
  await page.mouse.move(px, py);
  assert.match(await text(page, 'cell-info'), /terrain of cost 9/);
  await page.screenshot({ path: join(shots, 'terrain.png'), fullPage: false });
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the terrain brush paints a cost during a run, the run goes round it, undo takes it back; the terrain presets and the explain panel\'s step cost', { timeout: 90000 }, async () => {
  const page = await fresh();
  await loadPreset(page, 'empty', 30, 20);
  const optimal = Number(await text(page, 'optimal-length'));
  await page.selectOption('[data-testid=tool]', 'terrain');
  await page.selectOption('[data-testid=terrain-cost]', '9');
  // A band of deep water across the middle but for a ford at the bottom: the way round
  // costs more than the straight way did, less than swimming.
  for (let x = 10; x <= 12; x++) await drag(page, 'grid', [x, 0], [x, 16], 3);
  const painted = await page.evaluate(() => {
    const c = jpiacoPage.world.costs();
    return c && Array.from(c).filter((v) => v === 9).length;
  });
  assert.equal(painted, 3 * 17, 'every cell of the strokes costs 9, walls none');
  assert.equal(Array.from(await cellsOf(page, 'jpiaco')).some((c) => c), false, 'the brush paints no walls');
  await page.waitForSelector('[data-testid=legend-terrain]', { state: 'visible', timeout: 5000 });
  const exact = await page.evaluate(() => ({ algo: jpiacoPage.world.jps.algo, length: jpiacoPage.world.jps.length }));
  assert.equal(exact.algo, 'astar');
  assert.ok(exact.length > optimal + 1, `the way round (${exact.length}) costs more than the straight way did (${optimal})`);
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  await page.click('[data-testid=play]');
  await untilState(page, 'finished', 60000);
  const run = await page.evaluate(() => {
    const costs = jpiacoPage.world.costs();
    return { water: Array.from(jpiacoPage.world.views.jpiaco.bestPath()).filter((c) => costs[c] === 9).length, length: Number(document.querySelector('[data-testid=best-length-jpiaco]').textContent) };
  });
  assert.equal(run.water, 0, 'JPIACO takes the ford');
  assert.ok(run.length <= exact.length * 1.01 + 1e-4, `JPIACO ${run.length} vs ${exact.length}`);
  // The explain panel: each candidate's step cost is its length times the cell's cost.
  await page.click('[data-testid=explain]');
  await page.waitForSelector('[data-testid=explain-panel]:not([hidden]):not([data-busy])');
  const rows = await page.locator('[data-testid=explain-candidate]').evaluateAll((trs) => trs.map((r) => ({ x: Number(r.dataset.x), y: Number(r.dataset.y), cost: Number(r.dataset.cost), stepCost: Number(r.dataset.stepCost), text: r.children[1].textContent })));
  assert.ok(rows.length > 0);
  const costs = await page.evaluate(() => Array.from(jpiacoPage.world.costs()));
  for (const r of rows) {
    assert.equal(r.cost, costs[r.y * 30 + r.x]);
    assert.ok([1, Math.SQRT2].some((len) => Math.abs(r.stepCost - len * r.cost) < 1e-9), JSON.stringify(r));
    assert.equal(r.text.startsWith(r.stepCost.toFixed(2)), true, r.text);
  }
  await page.click('[data-testid=explain-close]');
  // Cost 1 clears terrain; undo brings it back, redo clears it again.
  await page.selectOption('[data-testid=terrain-cost]', '1');
  await drag(page, 'grid', [11, 0], [11, 16], 3);
  const water = () => page.evaluate(() => { const c = jpiacoPage.world.costs(); return c ? Array.from(c).filter((v) => v === 9).length : 0; });
  assert.equal(await water(), 2 * 17);
  await page.click('[data-testid=undo]');
  assert.equal(await water(), 3 * 17, 'undo brings the terrain back');
  // The terrain presets: costs drawn and in the legend, the exact search A*.
  for (const preset of ['mud', 'river']) {
    await loadPreset(page, preset, 60, 60);
    assert.ok(await page.evaluate(() => jpiacoPage.world.costs() != null), preset);
    assert.equal(await page.evaluate(() => jpiacoPage.world.jps.algo), 'astar', preset);
    await page.waitForSelector('[data-testid=legend-terrain]', { state: 'visible', timeout: 5000 });
  }
  // Back to a map without terrain: the legend goes.
  await loadPreset(page, 'empty', 20, 20);
  await page.waitForSelector('[data-testid=legend-terrain]', { state: 'hidden', timeout: 5000 });
  await page.screenshot({ path: join(shots, 'terrain-brush.png'), fullPage: false });
  assert.deepEqual(page.errors, []);
  await page.close();
});
