// Where a teacher puts the page: under a sub-path of a plain static server, as one file
// opened from disk with no network, and what the page says when it cannot start (opened as
// a file, a script or the wasm missing). Run after `trunk build` (scripts/test.sh).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';
import { afterLoad } from './hooks.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const dist = join(here, '..', '..', 'dist');
/** Two levels below the site's root, as a school's web space serves a course's files. */
const SUB_PATH = '/courses/planning/jpiaco/';
/** How long the page may take to say it cannot start ("within seconds"). */
const SAYS_WITHIN_MS = 5000;

let server;
let url;
let ctx;

before(async () => {
  ({ server, url } = await serve(dist, 0, { prefix: SUB_PATH }));
  ctx = await launch();
});

after(async () => {
  await ctx?.close();
  server?.close();
});

/** A new page that records its failed requests, errors and policy violations. */
async function watched(context = ctx) {
  const page = await context.newPage();
  page.failed = [];
  page.errors = [];
  page.requests = [];
  page.on('request', (r) => page.requests.push(r.url()));
  page.on('requestfailed', (r) => page.failed.push(r.url()));
  page.on('response', (r) => { if (r.status() >= 400) page.failed.push(`${r.status()} ${r.url()}`); });
  page.on('pageerror', (e) => page.errors.push(e.message));
  await page.addInitScript(() => {
    window.violations = [];
    addEventListener('securitypolicyviolation', (e) => window.violations.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  return page;
}

/** Plays until both colonies have run `n` iterations; returns the JPIACO board's best length. */
async function playsTo(page, n) {
  await page.click('[data-testid=play]');
  await page.waitForFunction((k) => Number(document.querySelector('[data-testid=iteration-jpiaco]').textContent) >= k
    && Number(document.querySelector('[data-testid=iteration-aco]').textContent) >= k, n, { timeout: 30000 });
  await page.click('[data-testid=pause]');
  return Number(await page.textContent('[data-testid=best-length-jpiaco]'));
}

/** The optimal length of classic20, the map the page opens on. */
const CLASSIC20_L = 37.8995;

test('the release page runs under a two-level sub-path of a plain static server', async () => {
  const page = await watched();
  await page.goto(url);
  await page.waitForSelector('body[data-ready=true]', { timeout: 15000 });
  // Styled (the stylesheet came from the sub-path), the default map fetched from maps/.
  assert.equal(await page.evaluate(() => getComputedStyle(document.querySelector('header')).display), 'flex', 'styled');
  assert.ok(Math.abs(Number(await page.textContent('[data-testid=optimal-length]')) - CLASSIC20_L) < 1e-4);
  const best = await playsTo(page, 5);
  assert.ok(best >= CLASSIC20_L - 1e-4, `best ${best}`);
  // The lesson comes from lessons/ beside the page.
  await page.click('[data-testid=lesson-start]');
  await page.waitForSelector('[data-testid=lesson-body]:not([hidden])');
  for (const u of page.requests) assert.ok(u.startsWith(url) || /^(data|blob):/.test(u), `a request outside the sub-path: ${u}`);
  assert.deepEqual(page.failed, []);
  assert.deepEqual(page.errors, []);
  assert.deepEqual(await page.evaluate(() => window.violations), []);
  assert.equal(await page.isVisible('[data-testid=boot-failure]'), false);
  await page.close();
});

test('jpiaco-offline.html runs opened from disk with every network request refused', async () => {
  const offline = await launch({ offline: true });
  try {
    await offline.route('**/*', (route) => (route.request().url().startsWith('file:') ? route.continue() : route.abort()));
    const page = await watched(offline);
    const file = pathToFileURL(join(dist, 'jpiaco-offline.html')).href;
    await page.goto(file);
    await page.waitForSelector('body[data-ready=true]', { timeout: 20000 });
    assert.ok(Math.abs(Number(await page.textContent('[data-testid=optimal-length]')) - CLASSIC20_L) < 1e-4, 'classic20 from the embedded maps');
    await playsTo(page, 5);
    // The other file preset and the lesson, from what the file embeds.
    await afterLoad(page, () => page.selectOption('[data-testid=preset]', 'arena'));
    assert.match(await page.textContent('[data-testid=status]'), /^Loaded preset/);
    await page.click('[data-testid=lesson-start]');
    await page.waitForSelector('[data-testid=lesson-body]:not([hidden])');
    // Table 2 with no worker: on the page's thread, the same table.
    await page.evaluate(() => { jpiacoPage.loadRandom(20, 20, 0.2, 3); jpiacoPage.world.setParams({ ants: 10, iterations: 10 }); });
    await page.fill('[data-testid=variant-seeds]', '2');
    await page.click('[data-testid=variants-table]');
    await page.waitForSelector('[data-testid=variants-table2][data-state=done]', { timeout: 60000 });
    const rows = await page.evaluate(() => jpiacoPage.variants.table.rows.length);
    assert.ok(rows >= 1, `${rows} rows`);
    assert.deepEqual(page.requests.filter((u) => u !== file && !/^(data|blob):/.test(u)), [], 'the one file asked for nothing else');
    assert.deepEqual(page.failed, []);
    assert.deepEqual(page.errors, []);
    assert.deepEqual(await page.evaluate(() => window.violations), []);
    // Styled, from its inline styles.
    assert.equal(await page.evaluate(() => getComputedStyle(document.querySelector('header')).display), 'flex', 'styled');
    await page.close();
  } finally {
    await offline.close();
  }
});

/** Waits for the start watchdog's message; returns its kind and text. */
async function failure(page) {
  await page.waitForSelector('[data-testid=boot-failure]:not([hidden])', { timeout: SAYS_WITHIN_MS });
  return page.evaluate(() => ({
    kind: document.querySelector('[data-testid=boot-failure]').dataset.kind,
    text: document.querySelector('[data-testid=boot-failure]').textContent.replace(/\s+/g, ' '),
    status: document.querySelector('[data-testid=status]').textContent,
  }));
}

test('dist/index.html opened as a file says why it cannot run and what to open instead', async () => {
  const page = await watched();
  const t0 = Date.now();
  await page.goto(pathToFileURL(join(dist, 'index.html')).href);
  const f = await failure(page);
  assert.equal(f.kind, 'file');
  assert.match(f.text, /opened as a file/);
  assert.match(f.text, /jpiaco-offline\.html/);
  assert.match(f.text, /scripts\/serve\.sh/);
  assert.equal(f.status, 'The planner did not start.');
  assert.ok(Date.now() - t0 < SAYS_WITHIN_MS);
  await page.close();
});

/** The built index.html with a policy that refuses wasm (no 'wasm-unsafe-eval'). */
async function refusingWasm(route) {
  const res = await route.fetch();
  route.fulfill({ response: res, body: (await res.text()).replace(" 'wasm-unsafe-eval'", '') });
}

test('a missing wasm file or page script, or wasm refused, is said on the page, not "Loading" forever', async () => {
  const cases = [
    ['the wasm missing', /\.wasm$/, (route) => route.fulfill({ status: 404, body: 'not found' }), ['missing', 'error']],
    ['the page script missing', /js\/main\.js$/, (route) => route.fulfill({ status: 404, body: 'not found' }), ['missing', 'error']],
    ['wasm refused by the policy', /jpiaco\/$/, refusingWasm, ['refused', 'error']],
  ];
  for (const [what, pattern, answer, kinds] of cases) {
    const page = await watched();
    await page.route(pattern, answer);
    await page.goto(url);
    const f = await failure(page);
    assert.ok(kinds.includes(f.kind), `${what}: ${f.kind} (${f.text})`);
    assert.match(f.text, /did not start/, what);
    assert.equal(await page.evaluate(() => document.body.dataset.ready), undefined, what);
    await page.close();
  }
});
