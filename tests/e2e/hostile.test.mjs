// The page under hostile input: huge and malformed files, file names with markup, broken
// links, storage full or disabled, injected scripts (CSP), edits during a run.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';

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

async function paintCell(page, x, y) {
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
  await dropFile(page, 'huge.map', 50 * 1024 * 1024, '.');
  await page.waitForFunction(() => document.querySelector('[data-testid=status]').textContent.includes('huge.map'));
  assert.match(await status(page), /50\.0 MB; the largest map file accepted is 40 MB/);
  assert.deepEqual(await cells(page), before);
  // Just under the limit but not a map: the parser's error, the map kept.
  await dropFile(page, 'junk.txt', 1024 * 1024, 'z');
  await page.waitForFunction(() => document.querySelector('[data-testid=status]').textContent.includes('junk.txt'));
  assert.match(await status(page), /line 1: column 1: unexpected 'z'/);
  assert.deepEqual(await cells(page), before);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('user text is shown as text, never as markup', async () => {
  const page = await open();
  const name = '<img src=x onerror="window.__owned=1">.map';
  await page.setInputFiles('[data-testid=file]', { name, mimeType: 'text/plain', buffer: Buffer.from('<b>not a map</b>\n') });
  await page.waitForFunction(() => document.querySelector('[data-testid=status]').textContent.includes('was not loaded'));
  assert.ok((await status(page)).includes(name), 'the name appears literally');
  assert.equal(await page.evaluate(() => document.querySelectorAll('#status *').length), 0);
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

test('localStorage full: a message, and the map stays in the page', async () => {
  const page = await open({
    init: () => {
      Storage.prototype.setItem = () => { throw new DOMException('quota', 'QuotaExceededError'); };
    },
  });
  await paintCell(page, 10, 2);
  await page.waitForFunction(() => document.querySelector('[data-testid=status]').textContent.includes('Could not save'));
  assert.match(await status(page), /QuotaExceededError/);
  assert.equal((await cells(page))[2 * 20 + 10], 1);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('localStorage disabled: the page starts, says so, and works', async () => {
  const page = await open({
    init: () => {
      Object.defineProperty(window, 'localStorage', { get() { throw new DOMException('denied', 'SecurityError'); } });
    },
  });
  assert.match(await status(page), /unavailable|Could not save/);
  await paintCell(page, 10, 2);
  assert.equal((await cells(page))[2 * 20 + 10], 1);
  await page.click('[data-testid=step]');
  assert.equal(await page.textContent('[data-testid=iteration-aco]'), '1');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('broken and garbled links keep the saved map', async () => {
  const first = await open();
  await paintCell(first, 12, 3);
  await first.waitForTimeout(500);
  const saved = await cells(first);
  await first.close();
  for (const hash of ['#v1;20x20;s=0,0', '#%E0%A4%A', '#v1;3x3;s=0,0;g=2,2;m=r9;p=;c=0', '#' + 'x'.repeat(100000)]) {
    const page = await open({ hash });
    assert.match(await status(page), /link is broken/, hash.slice(0, 30));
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
  await page.waitForFunction(() => /iterations/.test(document.querySelector('[data-testid=recovery-jpiaco]').textContent));
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('an edit that cuts the goal off mid-run pauses it, and erasing lets it go on', async () => {
  const page = await open();
  await page.click('[data-testid=step]');
  await page.click('[data-testid=step]');
  assert.equal(await page.textContent('[data-testid=state]'), 'paused');
  // Wall the goal corner (19,19) in: (18,19), (18,18), (19,18).
  for (const [x, y] of [[18, 19], [18, 18], [19, 18]]) await paintCell(page, x, y);
  assert.equal(await page.textContent('[data-testid=state]'), 'paused');
  await page.click('[data-testid=step]');
  assert.match(await page.textContent('[data-testid=status]'), /cut off/);
  assert.equal(await page.textContent('[data-testid=iteration-jpiaco]'), '2', 'nothing lost, nothing run');
  // Erase one of the walls: the run goes on from iteration 3.
  await paintCell(page, 19, 18);
  await page.click('[data-testid=step]');
  assert.equal(await page.textContent('[data-testid=iteration-jpiaco]'), '3');
  assert.deepEqual(page.errors, []);
  await page.close();
});
