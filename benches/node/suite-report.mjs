// Turns `jpiaco suite --json` output (docs/suite/suite.json) into docs/colony-quality.md's suite table
// (between the markers <!-- suite:begin --> and <!-- suite:end -->) and the plot
// docs/suite/suite.svg (mean best / optimum and final arrival against map side).
// Usage: node benches/node/suite-report.mjs [docs/suite/suite.json ...]
// Several files (runs of the same build split by --sides, e.g. the 512 rows apart) are one
// suite: their rows in the order given; their seeds and iterations must agree.
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const srcs = process.argv.length > 2 ? process.argv.slice(2) : [join(root, 'docs', 'suite', 'suite.json')];
const parts = srcs.map((p) => JSON.parse(readFileSync(p, 'utf8')));
for (const p of parts) {
  if (p.seeds !== parts[0].seeds || p.iterations !== parts[0].iterations) {
    throw new Error(`suite files disagree: ${p.seeds} seeds x ${p.iterations} iterations against ${parts[0].seeds} x ${parts[0].iterations}`);
  }
}
const suite = { ...parts[0], rows: parts.flatMap((p) => p.rows) };
const f = (v, d) => (v == null ? '-' : Number(v).toFixed(d));
const pct = (v) => `${Math.round(v * 100)}%`;

// The table: one line per map and rule, the suite's colonies side by side.
const lines = [
  `${suite.seeds} seeds x ${suite.iterations} iterations per map, rule and colony; default parameters.`,
  '',
  '| map | rule | L | T | aco best / L | aco found | aco ms/iter | jpiaco best / L | jpiaco turns | jpiaco final arrival | jpiaco stabilized | jpiaco ms/iter | no seed best / L | no seed stabilized | paper best / L | oracle best / L | targets |',
  '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |',
];
for (const r of suite.rows) {
  const a = r.aco, j = r.jpiaco, n = r.jpiaco_no_seed, p = r.jpiaco_paper, o = r.oracle;
  lines.push(`| ${r.map} | ${r.rule} | ${f(r.optimal, 2)} | ${r.optimal_turns} | ${f(a.ratio, 3)} | ${a.runs_found}/${a.runs} | ${f(a.ms_per_iter, 2)} | ${f(j.ratio, 4)} | ${f(j.mean_turns, 1)} | ${pct(j.final_arrival_rate)} | ${f(j.mean_stabilized, 1)} | ${f(j.ms_per_iter, 2)} | ${f(n.ratio, 4)} | ${f(n.mean_stabilized, 1)} | ${f(p.ratio, 3)} | ${f(o.ratio, 4)} | ${r.misses.length ? `missed: ${r.misses.join('; ')}` : 'met'} |`);
}
const missed = suite.rows.filter((r) => r.misses.length).length;
lines.push('', missed ? `**${missed} of ${suite.rows.length} rows miss a target.**` : `All ${suite.rows.length} rows meet every target.`);
const table = lines.join('\n');

const readme = join(root, 'docs', 'colony-quality.md');
const text = readFileSync(readme, 'utf8');
const begin = '<!-- suite:begin -->', end = '<!-- suite:end -->';
const i = text.indexOf(begin), k = text.indexOf(end);
if (i < 0 || k < i) throw new Error(`docs/colony-quality.md has no ${begin} ... ${end} section`);
writeFileSync(readme, `${text.slice(0, i + begin.length)}\n${table}\n${text.slice(k)}`);

// The plot: two panels over log2(side); per colony and rule, the mean over the maps of
// that side (generated kinds only, so every side has the same mix).
const gen = suite.rows.filter((r) => /_\d+$/.test(r.map));
const sides = [...new Set(gen.map((r) => r.side))].sort((a, b) => a - b);
const series = [];
for (const colony of ['aco', 'jpiaco', 'jpiaco_no_seed']) {
  for (const rule of ['strict', 'cut']) {
    const pts = sides.map((s) => {
      const rs = gen.filter((r) => r.side === s && r.rule === rule && r[colony].ratio != null);
      const mean = (g) => rs.reduce((x, r) => x + g(r), 0) / Math.max(rs.length, 1);
      return { side: s, ratio: mean((r) => r[colony].ratio), arrival: mean((r) => r[colony].final_arrival_rate) };
    });
    series.push({ colony, rule, pts });
  }
}
const W = 900, H = 360, pad = 50, pw = (W - 3 * pad) / 2, ph = H - 2 * pad;
const lx = (s) => Math.log2(s), x0 = lx(sides[0]), x1 = lx(sides[sides.length - 1]);
const X = (s, left) => left + ((lx(s) - x0) / Math.max(x1 - x0, 1e-9)) * pw;
const maxRatio = Math.max(...series.flatMap((s) => s.pts.map((p) => p.ratio)));
const Yr = (v) => pad + ph - ((Math.log(v) - 0) / Math.log(maxRatio)) * ph;
const Ya = (v) => pad + ph - v * ph;
const colour = { aco: '#c0392b', jpiaco: '#2471a3', jpiaco_no_seed: '#b9770e' };
let svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" font-family="sans-serif" font-size="12">\n<rect width="100%" height="100%" fill="white"/>\n`;
const panel = (left, title, Y, ticks, fmt, key) => {
  svg += `<text x="${left + pw / 2}" y="${pad - 20}" text-anchor="middle" font-weight="bold">${title}</text>\n`;
  svg += `<rect x="${left}" y="${pad}" width="${pw}" height="${ph}" fill="none" stroke="#888"/>\n`;
  for (const t of ticks) svg += `<line x1="${left}" x2="${left + pw}" y1="${Y(t)}" y2="${Y(t)}" stroke="#eee"/><text x="${left - 5}" y="${Y(t) + 4}" text-anchor="end">${fmt(t)}</text>\n`;
  for (const s of sides) svg += `<text x="${X(s, left)}" y="${pad + ph + 16}" text-anchor="middle">${s}</text>\n`;
  svg += `<text x="${left + pw / 2}" y="${pad + ph + 34}" text-anchor="middle">map side (cells)</text>\n`;
  for (const s of series) {
    const d = s.pts.map((p, n) => `${n ? 'L' : 'M'}${X(p.side, left).toFixed(1)},${Y(p[key]).toFixed(1)}`).join(' ');
    svg += `<path d="${d}" fill="none" stroke="${colour[s.colony]}" stroke-width="2" ${s.rule === 'cut' ? 'stroke-dasharray="6 4"' : ''}/>\n`;
  }
};
const rticks = [1, 1.5, 2, 3, 5, 8, 12].filter((t) => t <= maxRatio * 1.01);
panel(pad, 'mean best / optimum (log scale)', Yr, rticks, (t) => `${t}x`, 'ratio');
panel(2 * pad + pw, 'ants arriving in the last iteration', Ya, [0, 0.25, 0.5, 0.75, 1], (t) => `${t * 100}%`, 'arrival');
let ly = H - 8;
svg += `<text x="${pad}" y="${ly}" fill="${colour.aco}">classic ACO</text><text x="${pad + 90}" y="${ly}" fill="${colour.jpiaco}">JPIACO</text><text x="${pad + 150}" y="${ly}" fill="${colour.jpiaco_no_seed}">JPIACO, seeding off</text><text x="${pad + 290}" y="${ly}">solid: strict, dashed: cut; mean over the ${new Set(gen.map((r) => r.map.replace(/_\d+$/, ''))).size} generated kinds per side</text>\n</svg>\n`;
writeFileSync(join(root, 'docs', 'suite', 'suite.svg'), svg);
console.log(`docs/colony-quality.md suite table: ${suite.rows.length} rows (${missed} missing a target); plot docs/suite/suite.svg`);
