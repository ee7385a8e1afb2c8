// CPU profile of the built page (dist/) running both colonies at speed "max" on a random map
// (20% walls, seed 1): self time per function over 4 s, after 1.5 s of warm-up.
// Usage: node tests/e2e/profile.mjs [SIDE]   (default 256; after trunk build --release)
import { serve } from './server.mjs';
import { launch } from './browser.mjs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const side = Number(process.argv[2] || 256);
const dist = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'dist');
const { server, url } = await serve(dist);
const ctx = await launch();
const page = await ctx.newPage();
await page.goto(url);
await page.waitForSelector('body[data-ready=true]');
await page.evaluate((side) => { jpiacoPage.loadRandom(side, side, 0.2, 1); }, side);
await page.evaluate(() => jpiacoPage.setSpeed(61));
await page.fill('#param-iterations', '1000000');
await page.dispatchEvent('#param-iterations', 'change');
await page.click('[data-testid=play]');
await page.waitForTimeout(1500);
const cdp = await ctx.newCDPSession(page);
await cdp.send('Profiler.enable');
await cdp.send('Profiler.start');
await page.waitForTimeout(4000);
const { profile } = await cdp.send('Profiler.stop');
const self = new Map();
const byId = new Map(profile.nodes.map((n) => [n.id, n]));
const dt = profile.timeDeltas; let total = 0;
for (let i = 0; i < profile.samples.length; i++) {
  const n = byId.get(profile.samples[i]); const k = `${n.callFrame.functionName || '(anon)'} ${n.callFrame.url.split('/').pop()}:${n.callFrame.lineNumber}`;
  self.set(k, (self.get(k) || 0) + dt[i]); total += dt[i];
}
const rows = [...self].sort((a, b) => b[1] - a[1]).slice(0, 25);
for (const [k, v] of rows) console.log((v / 1000).toFixed(0).padStart(6), 'ms', (100 * v / total).toFixed(1).padStart(5) + '%', k);
await ctx.close(); server.close();
