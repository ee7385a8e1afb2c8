// The lesson in the page: its claims under the step's text, decided after the run by the
// same Rust code as `jpiaco lesson check` (the page's verdicts equal the CLI's for the same
// seed), the boards titled by the colony each runs, the scripted wall at the iteration the
// text names, and the step's text and claims on screen with the boards on a laptop and a
// phone, the results table not making the phone page scroll sideways.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';
import { opener, text } from './page-kit.mjs';
import { untilState } from './hooks.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
const LESSON = join(root, 'www', 'lessons', 'paper.json');
/** The native CLI (`cargo test --release` builds it); JPIACO_BIN names another. */
const BIN = process.env.JPIACO_BIN || join(process.env.CARGO_TARGET_DIR || join(root, 'target'), 'release', 'jpiaco');

const LAPTOP = { width: 1280, height: 800 };
const PHONE = { width: 390, height: 844 };

let server;
const at = {};
const phoneAt = {};
const { fresh } = opener(at);
const phoneKit = opener(phoneAt);

before(async () => {
  ({ server, url: at.url } = await serve(join(root, 'dist')));
  phoneAt.url = at.url;
  at.ctx = await launch({ viewport: LAPTOP });
  phoneAt.ctx = await launch({ viewport: PHONE, hasTouch: true, isMobile: true });
});

after(async () => {
  await at.ctx?.close();
  await phoneAt.ctx?.close();
  server?.close();
});

/** `jpiaco lesson check` of the shipped lesson for one seed, as JSON (it exits 0: every claim holds). */
function cliCheck(seed) {
  assert.ok(existsSync(BIN), `${BIN}: build it with cargo build --release (or set JPIACO_BIN)`);
  return JSON.parse(execFileSync(BIN, ['lesson', 'check', LESSON, '--seed', String(seed), '--json'], { encoding: 'utf8' }));
}

async function startLesson(page) {
  await page.click('[data-testid=lesson-start]');
  await page.waitForFunction(() => document.body.dataset.lessonStep === '1');
}

/** Goes to step `n` (1-based) with Next. */
async function toStep(page, n) {
  for (;;) {
    const k = Number(await page.evaluate(() => document.body.dataset.lessonStep));
    if (k === n) return;
    await page.click(k < n ? '[data-testid=lesson-next]' : '[data-testid=lesson-prev]');
    await page.waitForFunction((m) => document.body.dataset.lessonStep === String(m), k < n ? k + 1 : k - 1);
  }
}

/** The claims shown under the step's text: [{text, holds, verdict}]. */
const shownClaims = (page) => page.evaluate(() => Array.from(document.querySelectorAll('[data-testid=lesson-claims] li'), (li) => ({
  text: li.querySelector('.claim-text').textContent,
  holds: li.dataset.holds,
  verdict: li.querySelector('.verdict').textContent,
})));

/** Runs the current step with run seed `seed` and waits for its claims to be decided. */
async function runWithSeed(page, seed) {
  // The seed field of the parameters form, as a teacher sets it.
  await page.evaluate((s) => {
    const input = document.getElementById('param-seed');
    input.value = String(s);
    input.dispatchEvent(new Event('change'));
  }, seed);
  assert.equal((await page.evaluate(() => jpiacoPage.world.params())).seed, seed);
  await page.click('[data-testid=lesson-run]');
  try {
    await untilState(page, 'finished', 60000);
  } catch (e) {
    const why = await page.evaluate(() => ({ state: document.getElementById('state').textContent, it: jpiacoPage.world.iteration(), status: document.getElementById('status').textContent, alerts: document.getElementById('alerts').textContent, step: document.body.dataset.lessonStep }));
    throw new Error(`${e.message}: ${JSON.stringify(why)}`);
  }
  await page.waitForSelector('[data-testid=lesson-claims][data-state=decided]');
}

test('the page decides each claim as `jpiaco lesson check` does for the same seed', { timeout: 240000 }, async () => {
  const page = await fresh();
  await startLesson(page);
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  const steps = await page.evaluate(async () => jpiacoPage.world.wasm.Planner.parseLesson(await (await fetch('lessons/paper.json')).text()).steps);
  // Step 2 compares with step 1 (run with the same seed), the last step has the scripted wall.
  const wall = steps.findIndex((s) => s.eventCount > 0);
  const stabilizes = steps.findIndex((s) => s.claims.some((c) => c.kind === 'stabilizesEarlier'));
  assert.ok(wall > 0 && stabilizes > 0);
  for (const seed of [3, 7]) {
    const cli = cliCheck(seed);
    assert.equal(cli.passes, true);
    for (const k of [0, stabilizes, wall]) {
      await toStep(page, k + 1);
      const before = await shownClaims(page);
      assert.deepEqual(before.map((c) => c.text), steps[k].claims.map((c) => c.text), `step ${k + 1}: each claim under the text`);
      assert.ok(before.every((c) => c.holds === 'pending'), 'not decided before the run');
      await page.evaluate(() => {
        // Every status line the run shows, for the scripted change's.
        window.statusLog = [];
        new MutationObserver(() => window.statusLog.push(document.getElementById('status').textContent)).observe(document.getElementById('status'), { childList: true, characterData: true, subtree: true });
      });
      await runWithSeed(page, seed);
      const shown = await shownClaims(page);
      const want = cli.steps[k].claims.map((c) => c.seeds[0]);
      assert.equal(shown.length, want.length);
      shown.forEach((c, i) => {
        assert.equal(c.holds, String(want[i].holds), `seed ${seed}, step ${k + 1}, claim ${i + 1}: ${c.text}`);
        assert.equal(c.verdict, `${want[i].holds ? '✓ held' : '✗ did not hold'}: ${want[i].measured}.`);
      });
      if (k === wall) {
        // The script says 30, the text says 30, and so does the status when the wall falls.
        const it = steps[k].eventIterations[0];
        assert.match(steps[k].events, new RegExp(`^${it} block`));
        assert.match(steps[k].text, new RegExp(`iteration ${it}\\b`));
        const said = await page.evaluate(() => window.statusLog);
        assert.ok(said.some((t) => t.startsWith(`The lesson changed the map before iteration ${it}:`)), said.join(' | '));
        // Its row: L of the run, which changed when the wall fell, and best / L.
        const row = await page.locator(`[data-testid=lesson-rows] tr[data-step="${k + 1}"] td`).allTextContents();
        assert.match(row[1], /^\d+\.\d{4} → \d+\.\d{4}$/, row[1]);
        const L = Number(row[1].split(' → ')[1]);
        assert.equal(L.toFixed(4), (await page.evaluate(() => jpiacoPage.world.optimal())).toFixed(4));
        assert.equal(row[3], (Number(row[2]) / L).toFixed(4));
      }
    }
  }
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('each board is titled by the colony it runs, in the lesson and out of it', { timeout: 120000 }, async () => {
  const page = await fresh();
  const read = async () => [await text(page, 'board-title-aco'), await text(page, 'board-title-jpiaco')];
  assert.deepEqual(await read(), ['Classic ACO', 'JPIACO']);
  await page.click('#sw-jpsSeed');
  await page.waitForFunction(() => document.getElementById('board-title-jpiaco').textContent === 'JPIACO, JPS seeding off');
  await startLesson(page);
  // Step 1 runs the classic colony on both boards.
  await page.waitForFunction(() => document.getElementById('board-title-jpiaco').textContent === 'Classic ACO');
  assert.deepEqual(await read(), ['Classic ACO', 'Classic ACO']);
  const steps = await page.evaluate(async () => jpiacoPage.world.wasm.Planner.parseLesson(await (await fetch('lessons/paper.json')).text()).steps);
  const paper = steps.findIndex((s) => s.preset === 'paper');
  await toStep(page, paper + 1);
  assert.deepEqual(await read(), ['Classic ACO', "Paper's JPIACO"]);
  // No doubled step numbers: the page numbers the steps, the titles do not.
  for (const s of steps) assert.doesNotMatch(s.title, /^\d/, s.title);
  assert.equal(await text(page, 'lesson-count'), `step ${paper + 1} of ${steps.length}`);
  assert.deepEqual(page.errors, []);
  await page.close();
});

/** The box of `selector` in the window, the page not scrolled sideways: [left, top, right, bottom]. */
const box = (page, selector) => page.evaluate((s) => {
  const r = document.querySelector(s).getBoundingClientRect();
  return [r.left, r.top, r.right, r.bottom];
}, selector);

/**
 * The step's title, text and claims and both boards are inside the window together, above
 * the run controls where those stay at the bottom (the phone), with the page at its top.
 */
async function assertStepWithBoards(page, what) {
  await page.evaluate(() => window.scrollTo(0, 0));
  const { w, h, bottom } = await page.evaluate(() => {
    const c = document.getElementById('controls');
    const sticky = getComputedStyle(c).position === 'sticky';
    return { w: window.innerWidth, h: window.innerHeight, bottom: sticky ? Math.min(window.innerHeight, c.getBoundingClientRect().top) : window.innerHeight };
  });
  for (const s of ['#lesson-step-title', '#lesson-text', '#lesson-claims', '[data-testid=grid-aco]', '[data-testid=grid]']) {
    const [l, t, r, b] = await box(page, s);
    assert.ok(r > l && b > t, `${what}: ${s} has no size`);
    assert.ok(l >= 0 && t >= 0 && r <= w && b <= bottom, `${what}: ${s} at [${[l, t, r, b].map(Math.round)}] is not on the ${w}x${h} screen (above ${Math.round(bottom)})`);
  }
}

async function assertNoHorizontalScroll(page, what) {
  const [scrollWidth, innerWidth] = await page.evaluate(() => [document.documentElement.scrollWidth, window.innerWidth]);
  assert.ok(scrollWidth <= innerWidth, `${what}: the page is ${scrollWidth}px wide in a ${innerWidth}px window`);
}

for (const [name, kit] of [['1280x800', { fresh }], ['390x844', phoneKit]]) {
  test(`${name}: every step's text and claims are on screen with the boards, before and after its run; the results table does not scroll the page sideways`, { timeout: 240000 }, async () => {
    const page = await kit.fresh();
    await startLesson(page);
    await page.evaluate(() => jpiacoPage.setSpeed(61));
    const n = Number((await text(page, 'lesson-count')).match(/of (\d+)$/)[1]);
    for (let k = 1; k <= n; k++) {
      await toStep(page, k);
      await assertStepWithBoards(page, `step ${k}`);
      // The first, the longest-claimed and the last are run: the verdicts make the text longer.
      if (k === 1 || k === 2 || k === n) {
        await page.click('[data-testid=lesson-run]');
        await untilState(page, 'finished', 60000);
        await page.waitForSelector('[data-testid=lesson-claims][data-state=decided]');
        await assertStepWithBoards(page, `step ${k} run`);
      }
    }
    await page.locator('[data-testid=lesson-results]').scrollIntoViewIfNeeded();
    assert.equal(await page.locator('[data-testid=lesson-rows] tr').count(), 3);
    await assertNoHorizontalScroll(page, 'the lesson with its results');
    const [l, , r] = await box(page, '[data-testid=lesson-results]');
    assert.ok(l >= 0 && r <= (await page.evaluate(() => window.innerWidth)), `the results table at ${Math.round(l)}..${Math.round(r)}`);
    assert.deepEqual(page.errors, []);
    await page.close();
  });
}
