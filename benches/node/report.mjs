// Turns the benchmark's JSON (bench-out/native.json, node.json, page.json) into the tables
// of bench-out/report.md and the plot docs/bench/colony-cost.svg.
// Usage: node benches/node/report.mjs
import { readFileSync, writeFileSync, mkdirSync, existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { cpus } from 'node:os';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const load = (f) => JSON.parse(readFileSync(join(root, 'bench-out', f), 'utf8'));
const native = load('native.json');
const node = load('node.json');
const page = existsSync(join(root, 'bench-out', 'page.json')) ? load('page.json') : null;
const threads = existsSync(join(root, 'bench-out', 'threads.json')) ? load('threads.json') : null;
const f = (v, d = 1) => (v == null ? '-' : Number(v).toFixed(d));
const e = (v) => (v < 1e-12 ? '0' : v.toExponential(1));
const pct = (v) => `${(v * 100).toFixed(2)}%`;
const lines = [];
const say = (s = '') => lines.push(s);

say(`Machine: ${cpus().length} cores, ${cpus()[0].model}; Node ${node.node}.`);
say();
say('### Exact search: time per query (median of repeated passes over all queries)');
say();
say('| map | queries | native JPS µs | native A* µs | A* / JPS (native) | wasm JPS µs | PF.js JPS µs | PF.js A* µs | PF.js JPS / wasm JPS | PF.js JPS, default heuristic µs | its max error | PF.js grid clone µs |');
say('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |');
for (const n of node.search) {
  const s = native.search.find((r) => r.map === n.map);
  say(`| ${n.map} | ${n.queries} | ${f(s?.jps_us)} | ${f(s?.astar_us)} | ${f(s && s.astar_us / s.jps_us)}x | ${f(n.wasm_jps_us)} | ${f(n.pf_jps_us)} | ${f(n.pf_astar_us)} | **${f(n.speedup_vs_pf_jps)}x** | ${f(n.pf_jps_default_heuristic_us)} | ${pct(n.pf_jps_default_heuristic_max_rel_error)} | ${f(n.pf_clone_us)} |`);
}
say();
say('Largest relative error against the scenario files\' optimal lengths: ' + node.search.map((n) => {
  const s = native.search.find((r) => r.map === n.map);
  return `${n.map}: ours ${e(n.wasm_jps_max_rel_error)} (native ${e(s?.jps_max_rel_error ?? 0)}), PF.js JPS octile ${e(n.pf_jps_max_rel_error)}, PF.js A* ${e(n.pf_astar_max_rel_error)}`;
}).join('; ') + '. (The arena file rounds to 5 decimals, hence 3.9e-6 for every exact search.)');
say();
say('### Colony: one iteration (ms), natively and in wasm under Node, same runs');
say();
say('| run | side | ants | native ms | wasm ms | wasm / native |');
say('| --- | --- | --- | --- | --- | --- |');
for (const c of node.colony) say(`| ${c.run} | ${c.side} | ${c.ants} | ${f(c.native_ms_per_iter, 3)} | ${f(c.wasm_ms_per_iter, 3)} | ${f(c.wasm_over_native, 2)} |`);
if (threads) {
  say();
  say('### Experiments over the cores (rayon)');
  say();
  say(`\`${threads.command}\`: ${f(threads.one_thread_s, 2)} s on one thread, ${f(threads.all_cores_s, 2)} s on ${threads.cores} cores: **${f(threads.speedup, 2)}x**.`);
}
if (page) {
  say();
  say('### The page (headless Chromium, both colonies with 50 ants, speed "max")');
  say();
  say('| map | frames / s | iterations / s per colony | step ms / frame | draw ms / frame |');
  say('| --- | --- | --- | --- | --- |');
  for (const r of page.page) say(`| ${r.map} | ${f(r.fps)} | ${f(r.itPerS, 0)} | ${r.stepMs == null ? '-' : f(r.stepMs, 2)} | ${f(r.drawMs, 2)} |`);
  say();
  say(`Release wasm: ${page.wasm.bytes} bytes (${page.wasm.gzip_bytes} gzipped).`);
}
mkdirSync(join(root, 'bench-out'), { recursive: true });
writeFileSync(join(root, 'bench-out', 'report.md'), lines.join('\n') + '\n');
console.log(lines.join('\n'));

// ---- plot: ms per iteration against map cells (50 ants) and against ants (100x100) ----
function svgPlot() {
  const W = 760, H = 300, pad = 46, gap = 60, pw = (W - 2 * pad - gap) / 2, ph = H - 2 * pad;
  const bySide = ['jpiaco', 'aco'].map((v) => ({
    name: v,
    pts: node.colony.filter((c) => c.run.startsWith(v + ' ') && c.ants === 50 && !c.run.includes(' ants')).map((c) => [c.side * c.side, c.native_ms_per_iter, c.wasm_ms_per_iter]),
  }));
  const byAnts = node.colony.filter((c) => c.run.includes(' ants')).map((c) => [c.ants, c.native_ms_per_iter, c.wasm_ms_per_iter]);
  const out = [`<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" font-family="sans-serif" font-size="11">`, `<rect width="${W}" height="${H}" fill="white"/>`];
  const panel = (x0, title, series, xlabel, logx) => {
    const xs = series.flatMap((s) => s.pts.map((p) => p[0]));
    const ys = series.flatMap((s) => s.pts.flatMap((p) => [p[1], p[2]]));
    const lx = (v) => (logx ? Math.log10(v) : v);
    const [x1, x2] = [Math.min(...xs.map(lx)), Math.max(...xs.map(lx))];
    const [y1, y2] = [0, Math.max(...ys) * 1.1];
    const X = (v) => x0 + ((lx(v) - x1) / (x2 - x1 || 1)) * pw;
    const Y = (v) => pad + ph - ((v - y1) / (y2 - y1)) * ph;
    out.push(`<text x="${x0}" y="${pad - 18}" font-weight="bold">${title}</text>`);
    out.push(`<rect x="${x0}" y="${pad}" width="${pw}" height="${ph}" fill="none" stroke="#999"/>`);
    for (let t = 0; t <= 4; t++) {
      const v = y1 + ((y2 - y1) * t) / 4;
      out.push(`<text x="${x0 - 4}" y="${Y(v) + 4}" text-anchor="end">${v.toFixed(2)}</text>`);
    }
    for (const v of [...new Set(xs)]) out.push(`<text x="${X(v)}" y="${pad + ph + 14}" text-anchor="middle">${v}</text>`);
    out.push(`<text x="${x0 + pw / 2}" y="${pad + ph + 30}" text-anchor="middle">${xlabel}</text>`);
    const colours = { native: '#1f5fd6', wasm: '#d9822b' };
    let ly = pad + 12;
    for (const s of series) {
      for (const [k, which] of [[1, 'native'], [2, 'wasm']]) {
        const d = s.pts.map((p, i) => `${i ? 'L' : 'M'}${X(p[0]).toFixed(1)},${Y(p[k]).toFixed(1)}`).join(' ');
        const dash = s.name === 'aco' ? ' stroke-dasharray="5,3"' : '';
        out.push(`<path d="${d}" fill="none" stroke="${colours[which]}" stroke-width="2"${dash}/>`);
        for (const p of s.pts) out.push(`<circle cx="${X(p[0]).toFixed(1)}" cy="${Y(p[k]).toFixed(1)}" r="2.5" fill="${colours[which]}"/>`);
        out.push(`<text x="${x0 + 8}" y="${ly}" fill="${colours[which]}">${s.name} ${which}${s.name === 'aco' ? ' (dashed)' : ''}</text>`);
        ly += 13;
      }
    }
    out.push(`<text x="${x0 - 36}" y="${pad + ph / 2}" transform="rotate(-90 ${x0 - 36} ${pad + ph / 2})" text-anchor="middle">ms per iteration</text>`);
  };
  panel(pad, 'One iteration, 50 ants, random maps (20% walls)', bySide, 'cells (log scale): 20x20 is classic20', true);
  panel(pad + pw + gap, 'One JPIACO iteration on 100x100, by ants', [{ name: 'jpiaco', pts: byAnts }], 'ants', false);
  out.push('</svg>');
  return out.join('\n');
}
mkdirSync(join(root, 'docs', 'bench'), { recursive: true });
writeFileSync(join(root, 'docs', 'bench', 'colony-cost.svg'), svgPlot());
console.log('\nwrote bench-out/report.md and docs/bench/colony-cost.svg');
