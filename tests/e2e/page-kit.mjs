// What the page's browser tests share: opening the page, reading its stats, pointing at
// cells, strokes, presets and map files. Each test file launches its own browser and server.
import assert from 'node:assert/strict';
import { afterLoad } from './hooks.mjs';

/**
 * `open(path)` and `fresh()` for the context and URL in `at` (`{ ctx, url }`, filled by the
 * test file's `before`): `open` waits for the page to be ready and collects its errors in
 * `page.errors`; `fresh` opens it with storage cleared.
 */
export function opener(at) {
  async function open(path = '') {
    const page = await at.ctx.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(at.url + path);
    await page.waitForSelector('body[data-ready=true]', { timeout: 15000 });
    page.errors = errors;
    return page;
  }
  async function fresh() {
    const page = await open();
    // The start saves the map it loaded: a save after the clear would bring it back.
    await page.waitForFunction(() => document.body.dataset.save !== 'pending');
    await page.evaluate(() => localStorage.clear());
    await page.goto(at.url);
    await page.waitForSelector('body[data-ready=true]', { timeout: 15000 });
    return page;
  }
  return { open, fresh };
}

export const text = (page, id) => page.textContent(`[data-testid=${id}]`);
export const num = async (page, id) => Number(await text(page, id));

/** Page coordinates of the centre of cell (x, y) on a board canvas. */
export async function cellPoint(page, testid, x, y) {
  // In view first: a click on a control further down may have scrolled the board away.
  await page.locator(`[data-testid=${testid}]`).scrollIntoViewIfNeeded();
  const box = await page.locator(`[data-testid=${testid}]`).boundingBox();
  const { w, h } = await page.evaluate(() => ({ w: jpiacoPage.world.width(), h: jpiacoPage.world.height() }));
  return [box.x + ((x + 0.5) / w) * box.width, box.y + ((y + 0.5) / h) * box.height];
}

/** A stroke with the mouse on board `testid` from cell `from` to cell `to`, in `steps` moves. */
export async function drag(page, testid, from, to, steps) {
  const [x0, y0] = await cellPoint(page, testid, ...from);
  const [x1, y1] = await cellPoint(page, testid, ...to);
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.mouse.move(x1, y1, { steps });
  await page.mouse.up();
}

export const cellsOf = (page, which) => page.evaluate((w) => Array.from(jpiacoPage.world.views[w].cells()), which);

export async function loadPreset(page, name, w, h) {
  if (w) await page.fill('#map-w', String(w));
  if (h) await page.fill('#map-h', String(h));
  await afterLoad(page, () => page.selectOption('[data-testid=preset]', name));
  assert.match(await text(page, 'status'), /^Loaded preset/, name);
}

/** Opens a file through the map picker; resolves once the page has loaded or refused it. */
export const openMap = (page, name, body) => afterLoad(page, () => page.setInputFiles('[data-testid=file]', { name, mimeType: 'text/plain', buffer: Buffer.from(body) }));

/**
 * Iterations of a run that must still be running when a test checks (the default 100 ends
 * in seconds at the speeds used, sooner than a test on a loaded machine may look).
 */
export const LONG_RUN = 100000;
