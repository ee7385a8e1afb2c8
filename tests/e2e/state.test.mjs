// The page says what is true and stays put: after every edit, undo and redo (mid-run and
// after the run's last iteration) no best path is drawn through a wall and the pheromone,
// ant paths and recovery belong to the map shown; Play moves nothing (the boards, the run
// controls, the status line); Space plays wherever the focus is but a text field; the
// control pressed keeps the focus; S and G are picked up and put down by keyboard.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';
import { opener, cellPoint, num, text } from './page-kit.mjs';
import { untilSettled, untilState } from './hooks.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
/** The laptop of the issue: the boards beside the sidebar. */
const LAPTOP = { width: 1280, height: 800 };
/** A run short enough to finish at "max" speed in a test, long enough for JPIACO's best. */
const SHORT_RUN = 8;

const at = {};
let server;

before(async () => {
  ({ server, url: at.url } = await serve(join(root, 'dist')));
  at.ctx = await launch({ viewport: LAPTOP });
});

after(async () => {
  await at.ctx?.close();
  server?.close();
});

const { fresh } = opener(at);

/**
 * Two animation frames once the run stands where the page asked (the colonies in workers
 * answer a moment later): whatever a key or click started has been handled and drawn.
 */
const frames = async (page) => {
  await untilSettled(page);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
};

/** Sets parameter `name` through its field, as a user does. */
async function setParam(page, name, value) {
  await page.fill(`#param-${name}`, String(value));
  await page.dispatchEvent(`#param-${name}`, 'change');
}

/**
 * What the boards show against the map shown, read through the page's views: per board the
 * best path's cells on walls, the ant paths' cells on walls, whether the best path joins S
 * to G, the pheromone's length, and the stats the page shows beside them.
 */
function shown(page) {
  return page.evaluate(() => {
    const { world } = jpiacoPage;
    const cells = world.cells();
    const w = world.width();
    const [sx, sy] = world.start();
    const [gx, gy] = world.goal();
    const out = { hasColony: world.hasRun(), iteration: world.iteration(), boards: {} };
    for (const name of world.names) {
      const v = world.views[name];
      const best = Array.from(v.bestPath());
      const ants = v.antPaths();
      out.boards[name] = {
        best,
        bestOnWalls: best.filter((i) => cells[i]),
        joins: best.length === 0 || (best[0] === sy * w + sx && best[best.length - 1] === gy * w + gx),
        antsOnWalls: Array.from(ants.cells).filter((i) => cells[i]).length,
        pheromone: v.pheromone().length,
        pheromoneOnWalls: Array.from(v.pheromone()).filter((t, i) => cells[i] && t > 0).length,
        bestShown: document.getElementById(`best-length-${name}`).textContent,
        iterationShown: document.getElementById(`iteration-${name}`).textContent,
        recoveryShown: document.getElementById(`recovery-${name}`).textContent,
      };
    }
    return out;
  });
}

/** Asserts the boards are true to the map shown, and the stats to the boards. */
async function assertTrue(page, what) {
  const s = await shown(page);
  for (const [name, b] of Object.entries(s.boards)) {
    const where = `${what}, ${name}`;
    assert.deepEqual(b.bestOnWalls, [], `${where}: the best path crosses walls`);
    assert.ok(b.joins, `${where}: the best path does not join S to G`);
    assert.equal(b.antsOnWalls, 0, `${where}: ant paths cross walls`);
    assert.equal(b.pheromoneOnWalls, 0, `${where}: pheromone on walls`);
    // The stats say what the board draws: a best length exactly when a best path is drawn.
    assert.equal(b.bestShown === '-', b.best.length === 0, `${where}: best length "${b.bestShown}" with ${b.best.length} cells drawn`);
    assert.equal(Number(b.iterationShown), s.iteration, `${where}: the iteration shown`);
    if (!s.hasColony) {
      assert.equal(b.pheromone, 0, `${where}: no run, yet pheromone is drawn`);
      assert.equal(b.recoveryShown, '-', `${where}: no run, yet a recovery is shown`);
    }
  }
  return s;
}

/** A click on cell (x, y) of board `testid`: a one-cell stroke. */
async function clickCell(page, testid, x, y) {
  const [px, py] = await cellPoint(page, testid, x, y);
  await page.mouse.click(px, py);
}

/** A cell in the middle of JPIACO's best path (neither S nor G). */
async function midBest(page) {
  return page.evaluate(() => {
    const best = jpiacoPage.world.views.jpiaco.bestPath();
    const i = best[best.length >> 1];
    const w = jpiacoPage.world.width();
    return [i % w, Math.floor(i / w)];
  });
}

async function undoRedo(page, what) {
  await page.click('[data-testid=undo]');
  await frames(page);
  await assertTrue(page, `${what}, undone`);
  await page.click('[data-testid=redo]');
  await frames(page);
  return assertTrue(page, `${what}, redone`);
}

test('after the last iteration, a wall on the best path, undo and redo draw no path through a wall', async () => {
  const page = await fresh();
  await setParam(page, 'iterations', SHORT_RUN);
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  await page.click('[data-testid=play]');
  await untilState(page, 'finished');
  const done = await assertTrue(page, 'finished');
  assert.ok(done.boards.jpiaco.best.length > 0, 'JPIACO has a best path');
  const [x, y] = await midBest(page);
  await clickCell(page, 'grid', x, y);
  await frames(page);
  assert.equal(await page.evaluate(([cx, cy]) => jpiacoPage.world.cells()[cy * jpiacoPage.world.width() + cx], [x, y]), 1, 'the wall is painted');
  let s = await assertTrue(page, 'a wall on the best path after the run');
  assert.equal(s.hasColony, false, 'the finished run is over: the next starts fresh');
  s = await undoRedo(page, 'after the run');
  assert.equal(s.hasColony, false);
  // Undo again and Redo again: the same.
  await undoRedo(page, 'after the run, twice');
  // The next run starts fresh on the map shown.
  await page.click('[data-testid=step]');
  await page.waitForFunction(() => jpiacoPage.world.iteration() === 1);
  s = await assertTrue(page, 'a fresh step');
  assert.ok(s.boards.jpiaco.best.length > 0);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('mid-run, a wall on the best path, undo and redo keep the run true to the map', async () => {
  const page = await fresh();
  await page.click('[data-testid=step]');
  await page.click('[data-testid=step]');
  await page.waitForFunction(() => jpiacoPage.world.iteration() === 2);
  await untilState(page, 'paused');
  await assertTrue(page, 'paused');
  const [x, y] = await midBest(page);
  await clickCell(page, 'grid', x, y);
  await frames(page);
  let s = await assertTrue(page, 'a wall on the best path, paused');
  assert.equal(s.hasColony, true, 'the run goes on');
  assert.equal(s.boards.jpiaco.best.length, 0, 'the old best crossed the wall: it is gone');
  s = await undoRedo(page, 'paused');
  assert.equal(s.iteration, 2, 'undo and redo keep the run');
  await page.click('[data-testid=step]');
  await page.waitForFunction(() => jpiacoPage.world.iteration() === 3);
  s = await assertTrue(page, 'a step after redo');
  assert.ok(s.boards.jpiaco.best.length > 0, 'JPIACO finds a best on the new map');
  assert.notEqual(s.boards.jpiaco.recoveryShown, '-', 'the recovery of the edit is shown');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('nothing moves when Play is pressed: the boards, the run controls, the status line', async () => {
  const page = await fresh();
  await setParam(page, 'iterations', SHORT_RUN);
  const boxes = () => page.evaluate(() => Object.fromEntries(['grid', 'grid-aco', 'controls', 'status', 'play', 'stats'].map((id) => {
    // Page coordinates: the click on Play may scroll the window, which moves nothing.
    const r = document.getElementById(id).getBoundingClientRect();
    return [id, [r.x + scrollX, r.y + scrollY, r.width, r.height].map((v) => Math.round(v * 10) / 10)];
  })));
  const before = await boxes();
  // Every frame from Play to the end of the run, each box against its place before Play
  // (the status changes three times on the way: JPS phase, running, finished).
  await page.evaluate((start) => {
    window.shifts = [];
    window.statuses = new Set();
    const ids = Object.keys(start);
    const watch = () => {
      window.statuses.add(document.getElementById('status').textContent);
      for (const id of ids) {
        const r = document.getElementById(id).getBoundingClientRect();
        const now = [r.x + scrollX, r.y + scrollY, r.width, r.height].map((v) => Math.round(v * 10) / 10);
        if (id !== 'stats' && now.some((v, k) => v !== start[id][k])) window.shifts.push(`${id}: ${start[id]} -> ${now}`);
      }
      if (jpiacoPage.machine.state !== 'finished') requestAnimationFrame(watch);
    };
    requestAnimationFrame(watch);
  }, before);
  await page.click('[data-testid=play]');
  await untilState(page, 'finished');
  await frames(page);
  const { shifts, statuses } = await page.evaluate(() => ({ shifts: window.shifts, statuses: Array.from(window.statuses) }));
  assert.ok(statuses.length >= 3, `the status changed on the way: ${statuses.join(' | ')}`);
  assert.deepEqual(shifts.slice(0, 5), [], 'boxes moved after Play');
  const after = await boxes();
  for (const id of ['grid', 'grid-aco', 'controls', 'status', 'play']) assert.deepEqual(after[id], before[id], `${id} after the run`);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('Space with a board focused plays and pauses, and toggles no wall', async () => {
  const page = await fresh();
  await page.evaluate(() => jpiacoPage.setSpeed(1));
  await page.focus('[data-testid=grid]');
  // The cursor starts on S; one step right is a free cell of classic20.
  await page.keyboard.press('ArrowRight');
  const cellsBefore = await page.evaluate(() => Array.from(jpiacoPage.world.cells()));
  await page.keyboard.press(' ');
  await untilState(page, 'running');
  await page.keyboard.press(' ');
  await untilState(page, 'paused');
  assert.deepEqual(await page.evaluate(() => Array.from(jpiacoPage.world.cells())), cellsBefore, 'Space painted');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'grid', 'the board keeps the focus');
  // Space in a text field types: no play.
  await page.focus('#param-ants');
  await page.keyboard.press(' ');
  await frames(page);
  assert.equal(await page.evaluate(() => jpiacoPage.machine.state), 'paused');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the control pressed keeps the focus: Enter on Play, Space on Play, Undo to the last', async () => {
  const page = await fresh();
  await page.evaluate(() => jpiacoPage.setSpeed(1));
  await page.focus('[data-testid=play]');
  await page.keyboard.press('Enter');
  await untilState(page, 'running');
  await frames(page);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'play', 'focus after Enter on Play');
  assert.equal(await page.getAttribute('[data-testid=play]', 'aria-disabled'), 'true', 'Play is shown unavailable while running');
  // Enter on Play while running does nothing; Space pauses once (not paused and played again).
  await page.keyboard.press('Enter');
  await frames(page);
  assert.equal(await page.evaluate(() => jpiacoPage.machine.state), 'running');
  await page.keyboard.press(' ');
  await untilState(page, 'paused');
  await frames(page);
  assert.equal(await page.evaluate(() => jpiacoPage.machine.state), 'paused');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'play');
  // One stroke, then Undo by keyboard until there is nothing to undo: the focus stays on it.
  await clickCell(page, 'grid', 4, 4);
  await page.focus('[data-testid=undo]');
  await page.keyboard.press('Enter');
  await frames(page);
  assert.equal(await page.getAttribute('[data-testid=undo]', 'aria-disabled'), 'true');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'undo', 'focus after the last undo');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('S and G are picked up and put down by keyboard, undone as one move, and a run uses them', async () => {
  const page = await fresh();
  const readout = () => text(page, 'cell-info');
  const ends = () => page.evaluate(() => [jpiacoPage.world.start(), jpiacoPage.world.goal()]);
  assert.deepEqual(await ends(), [[0, 0], [19, 19]]);
  await page.focus('[data-testid=grid]');
  // The cursor starts on S: Enter picks it up.
  await page.keyboard.press('Enter');
  assert.match(await readout(), /Picked up S/);
  // (2, 1) is a wall of classic20: S cannot go there, and stays carried.
  for (const k of ['ArrowRight', 'ArrowRight', 'ArrowDown']) await page.keyboard.press(k);
  assert.match(await readout(), /cell \(2, 1\): a wall.*Carrying S: it cannot go on a wall/);
  await page.keyboard.press('Enter');
  assert.deepEqual((await ends())[0], [0, 0], 'S on a wall');
  // (2, 3) is free: Enter puts S down there.
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  assert.match(await readout(), /Carrying S: Enter puts it down here/);
  await page.keyboard.press('Enter');
  assert.deepEqual((await ends())[0], [2, 3]);
  assert.match(await readout(), /S put down at \(2, 3\)/);
  // G: Shift moves five cells. From (2, 3) to (19, 19), pick up, one left, put down.
  for (let k = 0; k < 3; k++) await page.keyboard.press('Shift+ArrowRight');
  for (let k = 0; k < 2; k++) await page.keyboard.press('ArrowRight');
  for (let k = 0; k < 3; k++) await page.keyboard.press('Shift+ArrowDown');
  for (let k = 0; k < 1; k++) await page.keyboard.press('ArrowDown');
  assert.match(await readout(), /cell \(19, 19\): the goal G/);
  await page.keyboard.press('Enter');
  assert.match(await readout(), /Picked up G/);
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('Enter');
  assert.deepEqual(await ends(), [[2, 3], [18, 19]]);
  // Escape puts a picked-up marker back.
  await page.keyboard.press('Enter');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('Escape');
  assert.match(await readout(), /G stays where it was/);
  await page.keyboard.press('Enter');
  assert.deepEqual(await ends(), [[2, 3], [18, 19]], 'Escape, then Enter toggled (18, 18), not G');
  await page.keyboard.press('Enter');
  // Undo takes back the wall toggled twice, then G's move, then S's: one move each.
  await page.click('[data-testid=undo]');
  await page.click('[data-testid=undo]');
  await page.click('[data-testid=undo]');
  assert.deepEqual(await ends(), [[2, 3], [19, 19]], 'G back');
  await page.click('[data-testid=redo]');
  assert.deepEqual(await ends(), [[2, 3], [18, 19]]);
  // A run starts at S and ends at G where the keyboard put them.
  await page.click('[data-testid=step]');
  await page.waitForFunction(() => jpiacoPage.world.iteration() === 1);
  const run = await page.evaluate(() => {
    const { world } = jpiacoPage;
    const w = world.width();
    const best = Array.from(world.views.jpiaco.bestPath());
    const jps = Array.from(world.jps.path);
    const xy = (i) => [i % w, Math.floor(i / w)];
    return { best: [xy(best[0]), xy(best[best.length - 1])], jps: [xy(jps[0]), xy(jps[jps.length - 1])] };
  });
  assert.deepEqual(run.jps, [[2, 3], [18, 19]], 'the exact search');
  assert.deepEqual(run.best, [[2, 3], [18, 19]], "JPIACO's best path");
  assert.ok(await num(page, 'iteration-jpiaco') === 1);
  assert.deepEqual(page.errors, []);
  await page.close();
});
