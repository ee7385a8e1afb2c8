// Times `jpiaco compare` (classic20, 20 seeds, every row of Table 2) on one thread and on
// every core: the speedup of spreading runs over the cores with rayon.
// Usage: node benches/node/threads.mjs [OUT.json]   (after cargo build --release)
import { spawnSync } from 'node:child_process';
import { writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { cpus } from 'node:os';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const out = process.argv[2] || join(root, 'bench-out', 'threads.json');
const bin = join(root, 'target', 'release', 'jpiaco');
const args = ['compare', join(root, 'maps', 'classic20.txt'), '--from', '0,0', '--to', '19,19', '--seeds', '20', '--json'];
const REPEATS = 3;

/** Median wall-clock seconds of the command with `threads` rayon threads (null: default). */
function seconds(threads) {
  const env = { ...process.env };
  delete env.JPIACO_THREADS;
  if (threads == null) delete env.RAYON_NUM_THREADS;
  else env.RAYON_NUM_THREADS = String(threads);
  const t = [];
  for (let k = 0; k < REPEATS; k++) {
    const t0 = process.hrtime.bigint();
    const r = spawnSync(bin, args, { env, encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`jpiaco compare failed: ${r.stderr}`);
    t.push(Number(process.hrtime.bigint() - t0) / 1e9);
  }
  return t.sort((a, b) => a - b)[REPEATS >> 1];
}

const one = seconds(1);
const all = seconds(null);
const res = { command: `jpiaco ${args.slice(0, 1).concat('maps/classic20.txt', args.slice(2)).join(' ')}`, cores: cpus().length, one_thread_s: one, all_cores_s: all, speedup: one / all };
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, JSON.stringify(res, null, 2));
console.log(JSON.stringify(res, null, 2));
