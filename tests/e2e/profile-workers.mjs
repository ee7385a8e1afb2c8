// CPU profile of every thread of the built page (dist/): the page's and each colony worker's,
// both colonies at speed "max" on a random map (20% walls, seed 1), over 4 s after 2.5 s of
// warm-up, from Chrome's tracing (`disabled-by-default-v8.cpu_profiler`, one profile per
// thread). Prints self time per profile (one a thread: the page's runs draw and
// putImageData, a worker's run the colony) and function; a worker's "(idle)" is its waiting.
// Usage: node tests/e2e/profile-workers.mjs [SIDE]   (default 256; after trunk build --release)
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
await page.waitForTimeout(2500);
const cdp = await ctx.newCDPSession(page);
const events = [];
cdp.on('Tracing.dataCollected', (d) => events.push(...d.value));
const done = new Promise((resolve) => cdp.once('Tracing.tracingComplete', resolve));
await cdp.send('Tracing.start', { categories: 'disabled-by-default-v8.cpu_profiler', transferMode: 'ReportEvents' });
await page.waitForTimeout(4000);
await cdp.send('Tracing.end');
await done;
const nodes = new Map();
const self = new Map();
for (const e of events) {
  if (e.name !== 'ProfileChunk') continue;
  // A chunk's thread is its profiler's: the profile id tells the page's and each worker's apart.
  const thread = `profile ${e.id}`;
  const key = `${e.pid}:${e.tid}:${e.id}`;
  if (!nodes.has(key)) nodes.set(key, new Map());
  const byId = nodes.get(key);
  const { cpuProfile = {}, timeDeltas = [] } = e.args.data;
  for (const n of cpuProfile.nodes || []) byId.set(n.id, n);
  (cpuProfile.samples || []).forEach((id, i) => {
    const n = byId.get(id);
    const fn = n ? `${n.callFrame.functionName || '(anon)'} ${(n.callFrame.url || '').split('/').pop()}` : '?';
    const k = `${thread} | ${fn}`;
    self.set(k, (self.get(k) || 0) + (timeDeltas[i] || 0));
  });
}
for (const [k, v] of [...self].sort((a, b) => b[1] - a[1]).slice(0, 30)) console.log(`${(v / 1000).toFixed(0).padStart(6)} ms  ${k.slice(0, 150)}`);
await ctx.close();
server.close();
