// Times, in the built page (headless Chromium), what a robot radius costs the page itself:
// reading the closed cells' view and tinting them once (a board's share of a frame), and one
// painted cell with the radius set (the session's update of the robot's map).
// Usage: node tests/e2e/measure-robot.mjs [SIDE] (default 1024): the block obstacles preset
// (20%, seed 1) at radius 1 cell. Prints JSON.
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';

const side = Number(process.argv[2] || 1024);
const TINTS = 20;
const PAINTS = 200;
const here = dirname(fileURLToPath(import.meta.url));
const { server, url } = await serve(join(here, '..', '..', 'dist'));
const ctx = await launch();
const page = await ctx.newPage();
await page.goto(url);
await page.waitForSelector('body[data-ready=true]');
await page.evaluate((side) => jpiacoPage.loadBlocks(side, side, 0.2, 1), side);
await page.fill('#param-robotRadius', '1');
await page.dispatchEvent('#param-robotRadius', 'change');
const r = await page.evaluate(({ side, TINTS, PAINTS }) => {
  const v = jpiacoPage.world.views.jpiaco;
  const px = new Uint32Array(side * side);
  const t0 = performance.now();
  for (let k = 0; k < TINTS; k++) {
    const c = v.closedCells();
    for (let i = 0; i < c.length; i++) if (c[i]) px[i] = 0xffa0d0fa;
  }
  const t1 = performance.now();
  const p = jpiacoPage.world.planner;
  const c = side >> 1;
  for (let k = 0; k < PAINTS; k++) p.setCell(c + (k % 20), c + Math.floor(k / 20), k % 2 === 0);
  const t2 = performance.now();
  return { side, radiusCells: 1, tintMsPerFrame: (t1 - t0) / TINTS, paintMsPerCell: (t2 - t1) / PAINTS };
}, { side, TINTS, PAINTS });
console.log(JSON.stringify(r));
await ctx.close();
server.close();
