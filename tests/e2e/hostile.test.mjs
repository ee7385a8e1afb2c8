// The page under hostile input: huge and malformed files, file names with markup, broken
// links, storage full or disabled, injected scripts (CSP), edits during a run.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';
import { afterLoad, afterSave, alertOf, untilSettled, untilState } from './hooks.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
let server;
let url;
let ctx;

before(async () => {
  ({ server, url } = await serve(join(root, 'dist')));
  ctx = await launch();
});
after(async () => {
  await ctx?.close();
  server?.close();
});

/** A page with `init` run before any of its scripts; collects errors and CSP violations. */
async function open({ init, hash = '' } = {}) {
  const page = await ctx.newPage();
  await page.addInitScript(() => {
    window.__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(e.violatedDirective));
  });
  if (init) await page.addInitScript(init);
  page.errors = [];
  page.on('pageerror', (e) => page.errors.push(e.message));
  await page.goto(url + hash);
  await page.waitForSelector('body[data-ready=true]', { timeout: 15000 });
  return page;
}

const status = (page) => page.textContent('[data-testid=status]');
const cells = (page) => page.evaluate(() => Array.from(jpiacoPage.world.cells()));
const cellAt = (page, x, y) => page.evaluate(([x, y]) => jpiacoPage.world.cells()[y * jpiacoPage.world.width() + x], [x, y]);
const alertCount = (page) => page.evaluate(() => document.querySelectorAll('[data-testid=alerts] li').length);

async function paintCell(page, x, y) {
  // In view first: a click on a control further down may have scrolled the board away.
  await page.locator('[data-testid=grid]').scrollIntoViewIfNeeded();
  const box = await page.locator('[data-testid=grid]').boundingBox();
  const { w, h } = await page.evaluate(() => ({ w: jpiacoPage.world.width(), h: jpiacoPage.world.height() }));
  await page.mouse.click(box.x + ((x + 0.5) / w) * box.width, box.y + ((y + 0.5) / h) * box.height);
}

/** Hands the page a File through the picker's change event (no transfer of the bytes over CDP). */
function dropFile(page, name, size, fill) {
  return page.evaluate(({ name, size, fill }) => {
    const bytes = new Uint8Array(size).fill(fill.charCodeAt(0));
    const dt = new DataTransfer();
    dt.items.add(new File([bytes], name, { type: 'text/plain' }));
    const input = document.querySelector('[data-testid=file]');
    input.files = dt.files;
    input.dispatchEvent(new Event('change'));
  }, { name, size, fill });
}

test('a 50 MB file is refused with a message and the map is kept', async () => {
  const page = await open();
  const before = await cells(page);
  await afterLoad(page, () => dropFile(page, 'huge.map', 50 * 1024 * 1024, '.'));
  assert.match(await alertOf(page, 'file'), /huge\.map is 50\.0 MB; the largest map file accepted is 40 MB/);
  assert.deepEqual(await cells(page), before);
  // Just under the limit but not a map: the parser's error, in the same alert; the map kept.
  await afterLoad(page, () => dropFile(page, 'junk.txt', 1024 * 1024, 'z'));
  assert.match(await alertOf(page, 'file'), /junk\.txt was not loaded: line 1: column 1: unexpected 'z'/);
  assert.equal(await page.locator('[data-testid=alert-file]').count(), 1, 'one alert per kind');
  assert.deepEqual(await cells(page), before);
  // A map that loads clears it.
  await afterLoad(page, () => page.setInputFiles('[data-testid=file]', { name: 'ok.txt', mimeType: 'text/plain', buffer: Buffer.from('000\n010\n000\n') }));
  assert.equal(await alertOf(page, 'file'), null);
  assert.match(await status(page), /Opened ok\.txt/);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('user text is shown as text, never as markup', async () => {
  const page = await open();
  const name = '<img src=x onerror="window.__owned=1">.map';
  await afterLoad(page, () => page.setInputFiles('[data-testid=file]', { name, mimeType: 'text/plain', buffer: Buffer.from('<b>not a map</b>\n') }));
  assert.ok((await alertOf(page, 'file')).includes(`${name} was not loaded`), 'the name appears literally');
  assert.equal(await page.evaluate(() => document.querySelectorAll('#status *, [data-testid=alerts] .alert-text *, img').length), 0);
  assert.equal(await page.evaluate(() => window.__owned), undefined);
  for (const f of readdirSync(join(root, 'www', 'js'))) {
    const src = readFileSync(join(root, 'www', 'js', f), 'utf8');
    assert.doesNotMatch(src, /innerHTML|outerHTML|insertAdjacentHTML|document\.write/, `${f} writes markup`);
  }
  await page.close();
});

test('the Content-Security-Policy allows the page and blocks injected scripts', async () => {
  const page = await open();
  const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', 'content');
  assert.match(csp, /script-src 'self' 'wasm-unsafe-eval' 'sha256-/);
  assert.doesNotMatch(csp, /'unsafe-inline'|'unsafe-eval'/);
  await page.click('[data-testid=step]');
  await untilSettled(page);
  assert.equal(await page.textContent('[data-testid=iteration-jpiaco]'), '1');
  const ran = await page.evaluate(() => {
    const s = document.createElement('script');
    s.textContent = 'window.__injected = 1';
    document.head.append(s);
    return window.__injected;
  });
  assert.equal(ran, undefined, 'an injected inline script ran');
  const violations = await page.evaluate(() => window.__csp);
  assert.deepEqual(violations.filter((d) => !d.startsWith('script-src')), [], 'only the injected script was blocked');
  assert.ok(violations.length >= 1);
  assert.deepEqual(page.errors, []);
  await page.close();
});

// Storage that fails while window.__storageFails is true: full (every write throws) or off
// (reaching localStorage at all throws, as with storage disabled); false, it works again.
const STORAGE = {
  full: () => {
    window.__storageFails = true;
    const setItem = Storage.prototype.setItem;
    Storage.prototype.setItem = function (key, value) {
      if (window.__storageFails) throw new DOMException('quota', 'QuotaExceededError');
      return setItem.call(this, key, value);
    };
  },
  off: () => {
    window.__storageFails = true;
    const real = window.localStorage;
    Object.defineProperty(window, 'localStorage', {
      get() {
        if (window.__storageFails) throw new DOMException('denied', 'SecurityError');
        return real;
      },
    });
  },
};
/** The run length of the test below: it finishes by itself. */
const RUN = 10;

for (const [mode, says] of [['full', /Could not save the map .*QuotaExceededError/], ['off', /Saved maps are unavailable .*SecurityError/]]) {
  test(`localStorage ${mode}: the warning stays through a stroke, a preset and a run, and goes once a save works or on Dismiss`, async () => {
    const page = await open({ init: STORAGE[mode] });
    try {
      // Full: the first save (just after the start) fails; off: reading the saved map already did.
      await page.waitForSelector('[data-testid=alert-storage]');
      assert.match(await alertOf(page, 'storage'), says);
      const stays = async (what) => assert.match(await alertOf(page, 'storage') ?? 'no warning', says, `after ${what}`);

      // A stroke: the map changes in the page, the status line gives the exact search, the save fails.
      const was = await cellAt(page, 10, 2);
      assert.equal(await afterSave(page, () => paintCell(page, 10, 2)), 'failed');
      assert.equal(await cellAt(page, 10, 2), 1 - was, 'the stroke is on the map');
      assert.match(await status(page), /\(exact\): optimal length/);
      await stays('a stroke');

      // A preset load.
      assert.equal(await afterSave(page, () => afterLoad(page, () => page.selectOption('[data-testid=preset]', 'empty'))), 'failed');
      assert.match(await status(page), /^Loaded preset Empty/);
      await stays('a preset load');

      // A run of RUN iterations, to its end.
      await afterSave(page, async () => {
        await page.fill('#param-iterations', String(RUN));
        await page.dispatchEvent('#param-iterations', 'change');
      });
      await page.evaluate(() => jpiacoPage.setSpeed(61));
      await page.click('[data-testid=play]');
      await untilState(page, 'finished');
      assert.equal(await page.textContent('[data-testid=iteration-jpiaco]'), String(RUN));
      assert.match(await status(page), new RegExp(`^Finished ${RUN} iterations`));
      await stays(`a run of ${RUN} iterations`);

      // Storage works again: the next save clears the warning.
      await page.evaluate(() => { window.__storageFails = false; });
      assert.equal(await afterSave(page, () => paintCell(page, 5, 5)), 'saved');
      assert.equal(await alertOf(page, 'storage'), null, 'a save that works clears the warning');
      assert.equal(await page.isHidden('[data-testid=alerts]'), true, 'the empty list is hidden');

      // It fails again: warned again; Dismiss clears it, and it stays dismissed while saves fail.
      await page.evaluate(() => { window.__storageFails = true; });
      assert.equal(await afterSave(page, () => paintCell(page, 6, 5)), 'failed');
      assert.match(await alertOf(page, 'storage'), /Could not save the map/);
      await page.click('[data-testid=dismiss-storage]');
      assert.equal(await alertOf(page, 'storage'), null, 'dismissed');
      assert.equal(await afterSave(page, () => paintCell(page, 7, 5)), 'failed');
      assert.equal(await alertOf(page, 'storage'), null, 'stays dismissed');
      assert.equal(await alertCount(page), 0);
      assert.deepEqual(page.errors, []);
    } finally {
      // The other tests share this context's storage: leave it empty (they start on the classic map).
      await page.evaluate(() => { window.__storageFails = false; localStorage.clear(); });
      await page.close();
    }
  });
}

test('broken and garbled links keep the saved map', async () => {
  const first = await open();
  assert.equal(await afterSave(first, () => paintCell(first, 12, 3)), 'saved');
  const saved = await cells(first);
  await first.close();
  for (const hash of ['#v1;20x20;s=0,0', '#%E0%A4%A', '#v1;3x3;s=0,0;g=2,2;m=r9;p=;c=0', '#' + 'x'.repeat(100000)]) {
    const page = await open({ hash });
    assert.match(await alertOf(page, 'restore'), /link is broken/, hash.slice(0, 30));
    assert.deepEqual(await cells(page), saved, 'kept the saved map');
    assert.deepEqual(page.errors, []);
    await page.close();
  }
});

test('editing during a run keeps it going on the new map, marks the chart and measures recovery', async () => {
  const page = await open();
  await page.evaluate(() => jpiacoPage.setSpeed(5));
  await page.click('[data-testid=play]');
  await page.waitForFunction(() => Number(document.querySelector('[data-testid=iteration-jpiaco]').textContent) >= 3);
  const before = Number(await page.textContent('[data-testid=iteration-jpiaco]'));
  await paintCell(page, 15, 1);
  assert.equal(await page.textContent('[data-testid=state]'), 'running', 'the run goes on');
  assert.equal((await cells(page))[1 * 20 + 15], 1);
  await page.waitForFunction((k) => Number(document.querySelector('[data-testid=iteration-jpiaco]').textContent) >= k + 3, before);
  assert.ok(Number(await page.textContent('[data-testid=iteration-jpiaco]')) > before, 'the iteration counter kept going');
  assert.equal(await page.evaluate(() => document.querySelector('[data-testid=chart]').dataset.edits), '1');
  // No ant of either colony, and neither best path, crosses the new wall.
  const crossed = await page.evaluate(() => {
    const w = jpiacoPage.world;
    const wall = 1 * 20 + 15;
    return Object.values(w.views).some((p) => Array.from(p.antPaths().cells).includes(wall) || Array.from(p.bestPath()).includes(wall));
  });
  assert.equal(crossed, false);
  await page.waitForFunction(() => /^\d+ iterations?$/.test(document.querySelector('[data-testid=recovery-jpiaco]').textContent));
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('an edit that cuts the goal off mid-run pauses it, and erasing lets it go on', async () => {
  const page = await open();
  await page.click('[data-testid=step]');
  await page.click('[data-testid=step]');
  await untilSettled(page);
  assert.equal(await page.textContent('[data-testid=state]'), 'paused');
  // Wall the goal corner (19,19) in: (18,19), (18,18), (19,18).
  for (const [x, y] of [[18, 19], [18, 18], [19, 18]]) await paintCell(page, x, y);
  assert.equal(await page.textContent('[data-testid=state]'), 'paused');
  assert.match(await alertOf(page, 'unreachable'), /Goal unreachable/);
  await page.click('[data-testid=step]');
  assert.match(await alertOf(page, 'paused'), /cut off from the start: the run is paused at iteration 2/);
  assert.equal(await page.textContent('[data-testid=iteration-jpiaco]'), '2', 'nothing lost, nothing run');
  // Routine text does not replace them.
  await page.click('#share');
  await page.waitForFunction(() => /share link/i.test(document.querySelector('[data-testid=status]').textContent));
  assert.ok(await alertOf(page, 'unreachable') && await alertOf(page, 'paused'), 'both alerts stay');
  // Erase one of the walls: both alerts go and the run goes on from iteration 3.
  await paintCell(page, 19, 18);
  assert.equal(await alertCount(page), 0);
  await page.click('[data-testid=step]');
  await untilSettled(page);
  assert.equal(await page.textContent('[data-testid=iteration-jpiaco]'), '3');
  assert.deepEqual(page.errors, []);
  await page.close();
});
