// The page's layout at a laptop's size (1280x800) and a phone's (390x844): what is seen
// without scrolling, square cells at any map size, touch painting, the keyboard focus, the
// pheromone legend. Takes the documents' screenshots: into tests/e2e/screenshots/ (not kept),
// or, with UPDATE_SCREENSHOTS=1, into docs/screenshots/ where README.md and docs/page.md show them.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';
import { untilSettled } from './hooks.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
const shots = process.env.UPDATE_SCREENSHOTS ? join(root, 'docs', 'screenshots') : join(here, 'screenshots');
mkdirSync(shots, { recursive: true });

const LAPTOP = { width: 1280, height: 800 };
const PHONE = { width: 390, height: 844 };

let server;
let url;
let laptop;
let phone;

before(async () => {
  ({ server, url } = await serve(join(root, 'dist')));
  laptop = await launch({ viewport: LAPTOP });
  phone = await launch({ viewport: PHONE, hasTouch: true, isMobile: true });
});

after(async () => {
  await laptop?.close();
  await phone?.close();
  server?.close();
});

/** A page of `ctx` with storage cleared, on the default map (classic20). */
async function fresh(ctx) {
  const page = await ctx.newPage();
  page.errors = [];
  page.on('pageerror', (e) => page.errors.push(e.message));
  await page.goto(url);
  await page.waitForSelector('body[data-ready=true]', { timeout: 15000 });
  // The start saves the map it loaded: a save after the clear would bring it back.
  await page.waitForFunction(() => document.body.dataset.save !== 'pending');
  await page.evaluate(() => localStorage.clear());
  await page.goto(url);
  await page.waitForSelector('body[data-ready=true]', { timeout: 15000 });
  return page;
}

async function assertNoHorizontalScroll(page, what) {
  const [scrollWidth, innerWidth] = await page.evaluate(() => [document.documentElement.scrollWidth, window.innerWidth]);
  assert.ok(scrollWidth <= innerWidth, `${what}: the page is ${scrollWidth}px wide in a ${innerWidth}px window`);
}

/** Asserts that `selector` is wholly inside the window with the page not scrolled. */
async function assertInView(page, selector) {
  const { box, scrollY, w, h } = await page.evaluate((s) => {
    const r = document.querySelector(s).getBoundingClientRect();
    return { box: [r.left, r.top, r.right, r.bottom], scrollY: window.scrollY, w: window.innerWidth, h: window.innerHeight };
  }, selector);
  assert.equal(scrollY, 0);
  const [l, t, r, b] = box;
  assert.ok(r > l && b > t, `${selector} has no size`);
  assert.ok(l >= 0 && t >= 0 && r <= w && b <= h, `${selector} at [${box.map(Math.round)}] is not inside ${w}x${h}`);
}

/** Each board's CSS size against the map's: square cells within a pixel. */
async function assertSquareCells(page, what) {
  const boards = await page.evaluate(() => {
    const w = jpiacoPage.world.width();
    const h = jpiacoPage.world.height();
    return ['grid-aco', 'grid'].map((id) => {
      const r = document.getElementById(id).getBoundingClientRect();
      return { id, w, h, cssW: r.width, cssH: r.height };
    });
  });
  for (const b of boards) {
    assert.ok(Math.abs(b.cssW - (b.cssH * b.w) / b.h) <= 1, `${what}: ${b.id} is ${b.cssW}x${b.cssH} CSS px for a ${b.w}x${b.h} map`);
  }
  return boards;
}

const AT_A_GLANCE = ['[data-testid=play]', '[data-testid=iteration-aco]', '[data-testid=iteration-jpiaco]', '#stats table', '[data-testid=grid-aco]', '[data-testid=grid]'];

test('1280x800: boards, Play, the counters and the stats without scrolling; square cells at every map size', async () => {
  const page = await fresh(laptop);
  await assertNoHorizontalScroll(page, 'classic20');
  for (const s of AT_A_GLANCE) await assertInView(page, s);
  // Controls, stats and chart beside the boards, not under them.
  const [grid, play, chart] = await page.evaluate(() => ['grid', 'play', 'chart'].map((id) => document.getElementById(id).getBoundingClientRect().toJSON()));
  assert.ok(play.left >= grid.right && chart.left >= grid.right, 'the run controls and the chart are right of the boards');
  // The boards take the free space: each well over a quarter of the window's width.
  const [square] = await assertSquareCells(page, 'classic20');
  assert.ok(square.cssW >= 0.3 * LAPTOP.width, `a board is only ${square.cssW}px wide`);
  for (const [w, h] of [[100, 40], [40, 100], [512, 512], [10, 10]]) {
    await page.evaluate(([w, h]) => jpiacoPage.loadRandom(w, h, 0.2, 1), [w, h]);
    await assertSquareCells(page, `${w}x${h}`);
    await assertNoHorizontalScroll(page, `${w}x${h}`);
    for (const s of AT_A_GLANCE) await assertInView(page, s);
  }
  // A status line far too long for its lines: the header keeps its height (the line is cut
  // with an ellipsis, docs/page.md "Messages"), so a tall map's boards stay where they were.
  await page.evaluate(() => jpiacoPage.loadRandom(40, 100, 0.2, 1));
  const header = () => page.evaluate(() => document.querySelector('header').getBoundingClientRect().height);
  const tall = await header();
  await page.evaluate(() => { document.querySelector('[data-testid=status]').textContent = 'A long status line. '.repeat(30); });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  assert.equal(await header(), tall, 'the header kept its height');
  for (const s of AT_A_GLANCE) await assertInView(page, s);
  await assertSquareCells(page, 'after a long status line');
  assert.deepEqual(page.errors, []);
  await page.close();

  // The screenshot: classic20 after ten iterations.
  const shot = await fresh(laptop);
  for (let i = 0; i < 10; i++) await shot.click('[data-testid=step]');
  await untilSettled(shot);
  assert.equal(await shot.textContent('[data-testid=iteration-jpiaco]'), '10');
  await shot.screenshot({ path: join(shots, 'laptop-1280x800.png') });
  assert.deepEqual(shot.errors, []);
  await shot.close();
});

test('1280x800 during a run on a random 100x100 map: still all in view', async () => {
  const page = await fresh(laptop);
  // 30 iterations a second, paused mid-run from inside the page: a frame runs at most 60
  // iterations (MAX_STEPS_PER_FRAME in main.js), so the first frame that sees 40 pauses the
  // run before its 100th iteration ends it, however slow the machine.
  await page.evaluate(() => { jpiacoPage.loadRandom(100, 100, 0.2, 1); jpiacoPage.setSpeed(30); });
  await page.click('[data-testid=play]');
  const at = await page.evaluate(() => new Promise((resolve) => {
    const look = () => {
      if (jpiacoPage.world.iteration() < 40) { requestAnimationFrame(look); return; }
      document.querySelector('[data-testid=pause]').click();
      resolve(jpiacoPage.world.iteration());
    };
    look();
  }));
  assert.equal(await page.textContent('[data-testid=state]'), 'paused');
  assert.ok(at >= 40 && at < 100, `paused at iteration ${at}`);
  // Long numbers in the stats table wrap inside the sidebar.
  await assertNoHorizontalScroll(page, 'running');
  for (const s of AT_A_GLANCE) await assertInView(page, s);
  await assertSquareCells(page, '100x100');
  await page.screenshot({ path: join(shots, 'run-1280x800.png') });
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('390x844: both boards side by side and Play on the first screen, the rest below, no horizontal scroll, a tap paints a wall', async () => {
  const page = await fresh(phone);
  await assertNoHorizontalScroll(page, 'classic20');
  await assertSquareCells(page, 'classic20');
  for (const s of ['[data-testid=grid-aco]', '[data-testid=grid]', '[data-testid=play]']) await assertInView(page, s);
  const order = await page.evaluate(() => ['grid-aco', 'grid', 'play', 'stats', 'exports', 'params'].map((id) => document.getElementById(id).getBoundingClientRect().toJSON()));
  const [aco, board] = order;
  assert.ok(Math.abs(aco.top - board.top) <= 1 && board.left >= aco.right - 1, 'the boards side by side');
  for (let k = 3; k < order.length; k++) assert.ok(order[k].top >= order[k - 1].bottom - 1, `item ${k} of the phone order is not below item ${k - 1}`);
  assert.ok(order[2].top >= board.bottom - 1, 'Play under the boards');
  assert.ok(board.width >= (PHONE.width - 40) / 2, `the JPIACO board is ${board.width}px wide on a ${PHONE.width}px phone`);
  // Touch targets of at least 44 px, no keyboard hint on a touch screen.
  const small = await page.evaluate(() => [...document.querySelectorAll('button')].filter((b) => b.offsetParent && b.getBoundingClientRect().height < 44).map((b) => b.id || b.textContent));
  assert.deepEqual(small, []);
  assert.equal(await page.evaluate(() => getComputedStyle(document.querySelector('.keys')).display), 'none');
  // Play, Step and Undo in the bar that stays at the bottom while the page scrolls.
  const bar = await page.evaluate(() => {
    const c = document.getElementById('controls');
    return { sticky: getComputedStyle(c).position, has: ['play', 'step', 'undo'].every((id) => c.contains(document.getElementById(id))) };
  });
  assert.deepEqual(bar, { sticky: 'sticky', has: true });
  await page.screenshot({ path: join(shots, 'phone-390x844.png') });

  // A tap on a free cell of the JPIACO board paints it, on both boards.
  const target = await page.evaluate(() => {
    const w = jpiacoPage.world.width();
    const h = jpiacoPage.world.height();
    const cells = jpiacoPage.world.cells();
    const [s, g] = [jpiacoPage.world.start(), jpiacoPage.world.goal()];
    for (let y = Math.floor(h / 2); y < h; y++) {
      for (let x = 0; x < w; x++) {
        const endpoint = (x === s[0] && y === s[1]) || (x === g[0] && y === g[1]);
        if (!cells[y * w + x] && !endpoint) return { x, y, w, h };
      }
    }
    return null;
  });
  assert.ok(target, 'classic20 has a free cell');
  const grid = page.locator('[data-testid=grid]');
  await grid.scrollIntoViewIfNeeded();
  const box = await grid.boundingBox();
  await page.touchscreen.tap(box.x + ((target.x + 0.5) / target.w) * box.width, box.y + ((target.y + 0.5) / target.h) * box.height);
  const i = target.y * target.w + target.x;
  assert.equal(await page.evaluate((i) => jpiacoPage.world.cells()[i], i), 1, `cell (${target.x},${target.y}) not painted by the tap`);
  assert.equal(await page.evaluate((i) => jpiacoPage.world.views.aco.cells()[i], i), 1, 'the classic board has the wall too');

  // A touch drag paints a stroke and does not scroll the page.
  const run = await page.evaluate(() => {
    const w = jpiacoPage.world.width();
    const cells = jpiacoPage.world.cells();
    const [s, g] = [jpiacoPage.world.start(), jpiacoPage.world.goal()];
    const free = (x, y) => !cells[y * w + x] && !(x === s[0] && y === s[1]) && !(x === g[0] && y === g[1]);
    for (let y = 1; y < jpiacoPage.world.height(); y++) {
      for (let x = 0; x + 3 < w; x++) if ([0, 1, 2, 3].every((d) => free(x + d, y))) return { x, y };
    }
    return null;
  });
  assert.ok(run, 'classic20 has four free cells in a row');
  const at = (x, y) => ({ x: box.x + ((x + 0.5) / target.w) * box.width, y: box.y + ((y + 0.5) / target.h) * box.height });
  const scrolled = await page.evaluate(() => window.scrollY);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [at(run.x, run.y)] });
  for (let d = 1; d <= 3; d++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [at(run.x + d, run.y)] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  const row = await page.evaluate(({ x, y, w }) => Array.from(jpiacoPage.world.cells().slice(y * w + x, y * w + x + 4)), { ...run, w: target.w });
  assert.deepEqual(row, [1, 1, 1, 1], `the touch stroke along row ${run.y} from x=${run.x}`);
  assert.equal(await page.evaluate(() => window.scrollY), scrolled, 'the drag did not scroll the page');

  for (const [w, h] of [[100, 40], [40, 100]]) {
    await page.evaluate(([w, h]) => jpiacoPage.loadRandom(w, h, 0.2, 1), [w, h]);
    await assertSquareCells(page, `phone ${w}x${h}`);
    await assertNoHorizontalScroll(page, `phone ${w}x${h}`);
  }
  // The explain panel open: its table scrolls inside the panel, the page does not.
  await page.click('[data-testid=step]');
  await page.click('[data-testid=explain]');
  await page.waitForSelector('[data-testid=explain-panel]:not([hidden])');
  await assertNoHorizontalScroll(page, 'the explain panel open');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('every control is reached by Tab and shows where the focus is', async () => {
  const page = await fresh(laptop);
  // The controls a user can operate now: enabled and shown.
  const controls = await page.evaluate(() => Array.from(
    document.querySelectorAll('button, input, select, summary, textarea, [tabindex]'),
    (el) => (el.disabled || el.closest('[hidden]') || !el.getClientRects().length ? null : el.id || el.textContent.trim()),
  ).filter(Boolean));
  assert.ok(controls.length > 40, `${controls.length} controls`);
  const reached = new Set();
  let playAt = -1;
  for (let k = 0; k < controls.length + 10; k++) {
    await page.keyboard.press('Tab');
    const f = await page.evaluate(() => {
      const el = document.activeElement;
      if (!el || el === document.body) return null;
      const cs = getComputedStyle(el);
      return {
        key: el.id || el.textContent.trim(),
        outline: cs.outlineStyle !== 'none' && parseFloat(cs.outlineWidth) >= 2,
        shadow: cs.boxShadow !== 'none',
        focusVisible: el.matches(':focus-visible'),
      };
    });
    if (!f) continue;
    reached.add(f.key);
    assert.ok(f.focusVisible, `${f.key} is focused without :focus-visible`);
    assert.ok(f.outline || f.shadow, `${f.key} has no visible focus ring`);
    if (f.key === 'play' && playAt < 0) playAt = k;
  }
  // Page order is reading order: the boards' two buttons, then Play.
  assert.ok(playAt >= 0 && playAt <= 4, `Tab reaches Play at press ${playAt + 1}`);
  const missed = controls.filter((c) => !reached.has(c));
  assert.deepEqual(missed, [], 'controls Tab never reached');
  // Enter on the focused Play button starts the run.
  await page.focus('[data-testid=play]');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => jpiacoPage.machine.state === 'running');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the pheromone legend: a light low end, a dark high end, next to the boards', async () => {
  const page = await fresh(laptop);
  await assertInView(page, '[data-testid=pheromone-legend]');
  const legend = await page.evaluate(() => {
    const c = document.querySelector('[data-testid=pheromone-legend]');
    const d = c.getContext('2d').getImageData(0, 0, c.width, 1).data;
    const lum = (p) => 0.2126 * d[p] + 0.7152 * d[p + 1] + 0.0722 * d[p + 2];
    const l = [];
    for (let x = 0; x < c.width; x++) l.push(lum(x * 4));
    return { scale: c.dataset.scale, lum: l, text: document.querySelector('[data-testid=legend]').textContent };
  });
  assert.equal(legend.scale, 'viridis');
  assert.ok(legend.lum[0] > 240, `low end luminance ${legend.lum[0]}`);
  assert.ok(legend.lum[legend.lum.length - 1] < 100, `high end luminance ${legend.lum.at(-1)}`);
  // Lightness falls monotonically: the scale reads the same in grey and with any colour vision.
  for (let x = 1; x < legend.lum.length; x++) assert.ok(legend.lum[x] <= legend.lum[x - 1] + 0.5, `luminance rises at ${x}`);
  assert.match(legend.text, /low/);
  assert.match(legend.text, /high/);
  assert.match(legend.text, /wall/);
  // The hook elements are on the page: exports, run reports, explain a move (panel hidden).
  for (const id of ['export-csv', 'export-report', 'export-chart-svg', 'export-chart-png', 'export-board-aco', 'export-board-jpiaco', 'open-report', 'explain']) {
    assert.ok(await page.isVisible(`[data-testid=${id}]`), `${id} is shown`);
  }
  assert.equal(await page.getAttribute('[data-testid=open-report]', 'type'), 'file');
  assert.match(await page.getAttribute('[data-testid=open-report]', 'accept'), /\.json/);
  assert.equal(await page.isHidden('[data-testid=explain-panel]'), true);
  assert.equal(await page.locator('[data-testid=explain-panel] [data-testid=explain-next]').count(), 1);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the terrain legend: dearer is darker over no trail and over the strongest; a river map at 1280x800 (screenshot)', { timeout: 120000 }, async () => {
  const page = await fresh(laptop);
  assert.equal(await page.isHidden('[data-testid=legend-terrain]'), true, 'no terrain, no terrain legend');
  await page.evaluate(() => { jpiacoPage.loadRiver(80, 80, 2); jpiacoPage.setSpeed(30); });
  await page.waitForSelector('[data-testid=legend-terrain]', { state: 'visible', timeout: 5000 });
  await assertInView(page, '[data-testid=terrain-legend]');
  const rows = await page.evaluate(() => {
    const c = document.querySelector('[data-testid=terrain-legend]');
    const ctx = c.getContext('2d');
    // The colour in the middle of each of the eight costs' stretches.
    const row = (y) => {
      const d = ctx.getImageData(0, y, c.width, 1).data;
      return Array.from({ length: 8 }, (_, k) => {
        const p = Math.floor(((k + 0.5) / 8) * c.width) * 4;
        return [d[p], d[p + 1], d[p + 2]];
      });
    };
    return { top: row(1), bottom: row(c.height - 2) };
  });
  const lum = ([r, g, b]) => 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const apart = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  // Over plain ground each cost is darker than the one before, by a visible step.
  for (let k = 1; k < 8; k++) assert.ok(lum(rows.top[k]) < lum(rows.top[k - 1]) - 8, `cost ${k + 2} not darker than cost ${k + 1}: ${JSON.stringify(rows.top)}`);
  // Over the strongest trail (dark blue, about as dark as the brown) the costs go from blue
  // to brown: each apart from the one before, and the cheapest apart from the bare trail.
  const strongest = [59, 82, 139];
  assert.ok(apart(rows.bottom[0], strongest) > 15, `cost 2 over the strongest trail: ${rows.bottom[0]}`);
  for (let k = 1; k < 8; k++) assert.ok(apart(rows.bottom[k], rows.bottom[k - 1]) > 5, `cost ${k + 2} too near cost ${k + 1} over the strongest trail: ${JSON.stringify(rows.bottom)}`);
  await page.selectOption('[data-testid=tool]', 'terrain');
  await page.selectOption('[data-testid=terrain-cost]', '5');
  await page.click('[data-testid=play]');
  await page.evaluate(() => new Promise((resolve) => {
    const look = () => {
      if (jpiacoPage.world.iteration() < 30) { requestAnimationFrame(look); return; }
      document.querySelector('[data-testid=pause]').click();
      resolve();
    };
    look();
  }));
  await assertNoHorizontalScroll(page, 'terrain');
  for (const s of AT_A_GLANCE) await assertInView(page, s);
  await page.screenshot({ path: join(shots, 'terrain-1280x800.png') });
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('1280x800: the lesson under the boards, a step run with its row (screenshot)', { timeout: 120000 }, async () => {
  const page = await fresh(laptop);
  await page.click('[data-testid=lesson-start]');
  await page.waitForFunction(() => document.body.dataset.lessonStep === '1');
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  for (let k = 1; k <= 2; k++) {
    await page.click('[data-testid=lesson-run]');
    await page.waitForSelector(`[data-testid=lesson-rows] tr[data-step="${k}"]`, { timeout: 60000 });
    if (k < 2) {
      await page.click('[data-testid=lesson-next]');
      await page.waitForFunction(() => document.body.dataset.lessonStep === '2');
    }
  }
  await assertNoHorizontalScroll(page, 'the lesson open');
  await page.screenshot({ path: join(shots, 'lesson-1280x800.png'), fullPage: true });
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the four variants side by side fit the panels at 1280x800 and at 390x844 (screenshot)', { timeout: 120000 }, async () => {
  for (const [ctx, name] of [[laptop, 'laptop'], [phone, 'phone']]) {
    const page = await fresh(ctx);
    await page.evaluate(() => jpiacoPage.world.setParams({ iterations: 60 }));
    await page.click('[data-testid=variants-run]');
    await page.waitForSelector('[data-testid=variants][data-state=finished]', { timeout: 60000 });
    await assertNoHorizontalScroll(page, `${name}: the variants run`);
    // Every board inside the section, square cells, none overlapping the next.
    const boxes = await page.evaluate(() => {
      const s = document.getElementById('variants').getBoundingClientRect();
      return { section: [s.left, s.right], boards: [...document.querySelectorAll('#variant-boards canvas')].map((c) => { const r = c.getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; }) };
    });
    assert.equal(boxes.boards.length, 4);
    for (const [l, , w, h] of boxes.boards) {
      assert.ok(l >= boxes.section[0] && l + w <= boxes.section[1], `${name}: a board leaves the section`);
      assert.ok(w >= 100 && Math.abs(w - h) <= 1, `${name}: board ${w}x${h}`);
    }
    if (name === 'laptop') {
      // All four in one row at a laptop's width.
      assert.equal(new Set(boxes.boards.map((b) => Math.round(b[1]))).size, 1, 'one row of boards');
      await page.fill('[data-testid=variant-seeds]', '3');
      await page.click('[data-testid=variants-table]');
      await page.waitForSelector('[data-testid=variants-table2][data-state=done]', { timeout: 120000 });
      await page.locator('[data-testid=variants]').screenshot({ path: join(shots, 'variants-1280x800.png') });
    }
    assert.deepEqual(page.errors, []);
    await page.close();
  }
});

test('on a 390x844 phone with the lesson (run, its results table shown) and Table 2 open together, nothing scrolls sideways', { timeout: 180000 }, async () => {
  const page = await fresh(phone);
  await page.click('[data-testid=lesson-start]');
  await page.waitForFunction(() => document.body.dataset.lessonStep === '1');
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  await page.click('[data-testid=lesson-run]');
  await page.waitForSelector('[data-testid=lesson-rows] tr', { timeout: 120000 });
  await assertNoHorizontalScroll(page, 'lesson with its results');
  await page.fill('[data-testid=variant-seeds]', '1');
  await page.evaluate(() => jpiacoPage.world.setParams({ iterations: 10 }));
  await page.click('[data-testid=variants-table]');
  await page.waitForSelector('[data-testid=variants-table2][data-state=done]', { timeout: 120000 });
  await page.locator('[data-testid=variants-table2]').scrollIntoViewIfNeeded();
  await assertNoHorizontalScroll(page, 'lesson and Table 2');
  // Nothing in them is wider than the window either (a box that scrolls inside would be).
  const wide = await page.evaluate(() => [...document.querySelectorAll('[data-testid=lesson] *, [data-testid=lesson-step] *, [data-testid=variants] *')]
    .filter((el) => el.getBoundingClientRect().right > window.innerWidth + 0.5 && el.offsetParent !== null)
    .map((el) => `${el.tagName}#${el.id || el.dataset.testid || ''}`).slice(0, 5));
  assert.deepEqual(wide, []);
  await page.screenshot({ path: join(shots, 'phone-lesson-table2.png'), fullPage: true });
  assert.deepEqual(page.errors, []);
  await page.close();
});
