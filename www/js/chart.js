// The convergence chart: best length so far per iteration for both colonies, with the
// optimal JPS length as a dashed reference line. The chart is laid out once as a list of
// shapes (`scene`), then drawn on the canvas or written as SVG (the "Chart as SVG"
// export): both show the same figure. It can plot best / L (each colony's best over the
// optimum of its map, so colonies whose lengths are far apart share one readable axis) on
// a linear or log axis, and keeps the previous run's curves, faded, beside the current.

const COLOURS = { optimal: '#1b8a3a', edit: '#8a5a9e', frame: '#c8cdd5', axis: '#5d6675', text: '#1d2330' };
/** A curve's colour per board name: the comparison's two boards, the switch presets and the custom variant. */
export const SERIES_COLOURS = Object.freeze({ aco: '#d9822b', classic: '#d9822b', jpiaco: '#1f5fd6', paper: '#c81e6e', oracle: '#7a7f8a', custom: '#138a7e' });
/** Dashed curves: the oracle's, so that a curve it lies on (JPIACO's, often) shows through. */
const SERIES_DASH = Object.freeze({ oracle: [6, 4] });
const FONT = '11px system-ui, sans-serif';
/** Room round the plot: the y-axis label and ticks left, the legend above, the x-axis below. */
const PAD = { l: 52, r: 10, t: 22, b: 24 };
/** Height of a legend row, when the legend takes more than one. */
const LEGEND_ROW = 15;
/** The page's two boards, with their legend labels. */
const COMPARISON = [['aco', 'classic ACO'], ['jpiaco', 'JPIACO']];

/** The y axis's label on a map without and with terrain. */
export const Y_LABEL = Object.freeze({ plain: 'best length (cells)', terrain: 'best cost (length × terrain)' });
/** The y axis's label when it plots best / L. */
const RATIO_LABEL = Object.freeze({ plain: 'best / L (1 = optimal)', terrain: 'best cost / optimal cost' });
/** How faint the previous run's curves are drawn. */
const PREVIOUS_ALPHA = 0.35;
/**
 * The best / L axis runs up to this many times the nearest colony's final best / L (at least
 * to this ratio): colonies near the optimum stay readable beside one far from it (classic ACO
 * at 7 L on a 256x256 map), whose curve runs along the top edge with its value written there.
 */
const RATIO_TOP = 2;

const OPTIONS_KEY = 'jpiaco.chart.v1';
/**
 * What the charts plot, kept in this browser like the page's map: `ratio` (best / L
 * instead of the length) and `log` (a log axis). Shared by the page's chart and the
 * variants' chart.
 */
export const chartOptions = (() => {
  const o = { ratio: false, log: false };
  try {
    const saved = JSON.parse(window.localStorage.getItem(OPTIONS_KEY) || '{}');
    for (const k of Object.keys(o)) if (typeof saved[k] === 'boolean') o[k] = saved[k];
  } catch { /* no storage: the defaults */ }
  return o;
})();

/** Sets option `name` of `chartOptions` and keeps it (storage that fails keeps it for the page). */
export function setChartOption(name, on) {
  chartOptions[name] = on;
  try { window.localStorage.setItem(OPTIONS_KEY, JSON.stringify(chartOptions)); } catch { /* kept in the page */ }
}

export class Chart {
  /** `series`: the boards drawn, `[name, legend label]` each, coloured by SERIES_COLOURS. */
  constructor(canvas, series = COMPARISON) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.last = null;
    this.series = series;
    /** What the y axis measures: lengths, or on a map with terrain their costs. */
    this.yLabel = Y_LABEL.plain;
    /** What is plotted (`ratio`, `log`): the page's shared options unless set. */
    this.options = chartOptions;
    /**
     * The previous run, drawn faded: `{ history, optimumPoints, series }`, `series` its
     * boards as `[name, legend label]` (the label says what changed since), or null.
     */
    this.previous = null;
  }

  /**
   * `optimal`: the optimum of the current map; `optimumPoints`: the run's optimum over time,
   * `[iteration, length]` from that iteration on (a step line; an edit moves it);
   * `edits`: the iterations at which the map changed during the run (marked by a line).
   */
  draw(history, optimal, iterations, edits = [], optimumPoints = []) {
    const c = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const cssW = c.clientWidth || 300;
    const cssH = c.clientHeight || 180;
    if (c.width !== Math.floor(cssW * dpr)) c.width = Math.floor(cssW * dpr);
    if (c.height !== Math.floor(cssH * dpr)) c.height = Math.floor(cssH * dpr);
    const ctx = this.ctx;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, cssW, cssH);
    ctx.font = FONT;
    const terrain = this.yLabel === Y_LABEL.terrain;
    const yLabel = this.options.ratio ? RATIO_LABEL[terrain ? 'terrain' : 'plain'] : this.yLabel;
    const scene = layout({ series: this.series, history, optimal, iterations, edits, optimumPoints, yLabel, options: this.options, previous: this.previous }, cssW, cssH, (s) => ctx.measureText(s).width);
    Object.assign(c.dataset, scene.data);
    this.last = scene;
    paintCanvas(ctx, scene.shapes);
  }

  /** The chart as last drawn, as an SVG document. */
  toSvg() {
    const s = this.last;
    if (!s) return '';
    return svgOf(s.shapes, s.width, s.height);
  }
}

/** A round step near `raw`: 1, 2 or 5 times a power of ten. */
function niceStep(raw) {
  const p = 10 ** Math.floor(Math.log10(raw));
  const m = raw / p;
  return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * p;
}

/** The optimum a run's iteration `k` ran on: an edit after iteration i applies from i + 1. */
function optimumAt(optima, k) {
  let v = optima.length ? optima[0][1] : null;
  for (const [i, len] of optima) if (i < k) v = len;
  return v;
}

/**
 * A best-so-far curve (`points`, change points `[iteration, best]`) over the optimum of its
 * map (`optima`): the ratio changes where the best or the optimum does.
 */
function ratioPoints(points, optima) {
  if (!points.length || !optima.length) return [];
  const ks = new Set(points.map((p) => p[0]));
  for (const [i] of optima) if (i + 1 > points[0][0]) ks.add(i + 1);
  const out = [];
  let j = 0;
  for (const k of [...ks].sort((a, b) => a - b)) {
    while (j + 1 < points.length && points[j + 1][0] <= k) j++;
    const y = points[j][1] / optimumAt(optima, k);
    if (!out.length || out[out.length - 1][1] !== y) out.push([k, y]);
  }
  return out;
}

/** Ticks of a log axis over [lo, hi]: 1, 2 and 5 times powers of ten, or round linear steps when fewer than two fall inside. */
function logTicks(lo, hi) {
  const ticks = [];
  for (let e = Math.floor(Math.log10(lo)); e <= Math.ceil(Math.log10(hi)); e++) {
    for (const m of [1, 2, 5]) {
      const v = m * 10 ** e;
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push(v);
    }
  }
  if (ticks.length >= 2) return ticks;
  const step = niceStep((hi - lo) / 4);
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(v);
  return out;
}

/** The figure as shapes: lines (`pts`, `colour`, `width`, `dash`, `alpha`), rects, texts. */
function layout({ series: SERIES, history, optimal, iterations, edits, optimumPoints, yLabel, options = {}, previous = null }, cssW, cssH, measure) {
  const shapes = [];
  // Without a run, the current optimum is the whole line.
  const optima = optimumPoints.length ? optimumPoints : (optimal != null ? [[0, optimal]] : []);
  // Each curve in the axis's unit: its length, or its length over the optimum of its run.
  const inUnit = (points, runOptima) => (options.ratio ? ratioPoints(points, runOptima) : points);
  const curves = SERIES.filter(([k]) => history[k]).map(([k, label]) => ({ key: k, name: k, label, n: history[k].n, points: inUnit(history[k].points, optima), faded: false }));
  if (previous) {
    const prevOptima = previous.optimumPoints || [];
    for (const [k, label] of previous.series) {
      const h = previous.history[k];
      if (!h || !h.points.length) continue;
      curves.push({ key: `previous:${k}`, name: k, label, n: h.n, points: inUnit(h.points, prevOptima), faded: true });
    }
  }
  // The legend above the plot, clear of the curves, in rows as wide as the chart; the edit
  // mark only once there is one.
  const legend = [...curves.filter((c) => !c.faded).map((c) => [c.label, SERIES_COLOURS[c.name], 1]),
    ...curves.filter((c) => c.faded).map((c) => [c.label, SERIES_COLOURS[c.name], PREVIOUS_ALPHA]),
    ['optimal (exact)', COLOURS.optimal, 1]];
  if (edits.length) legend.push(['map edited', COLOURS.edit, 1]);
  const legendAt = [];
  let lx = PAD.l;
  let row = 0;
  for (const [label] of legend) {
    const w = measure(label) + 26;
    if (lx > PAD.l && lx + w - 13 > cssW - PAD.r) { row++; lx = PAD.l; }
    legendAt.push([lx, row]);
    lx += w;
  }
  const pad = { ...PAD, t: PAD.t + row * LEGEND_ROW };
  const n = Math.max(...curves.map((c) => c.n), 0);
  const values = curves.flatMap((c) => c.points.map((p) => p[1]));
  // The optimum's line: 1 on the best / L axis.
  const refLine = options.ratio ? (optima.length ? [[0, 1]] : []) : optima;
  for (const [, v] of refLine) values.push(v);
  const data = {
    points: String(SERIES.reduce((a, [k]) => a + (history[k] ? history[k].n : 0), 0)),
    optimal: optima.length ? optima[optima.length - 1][1].toFixed(4) : '',
    optima: String(optima.length),
    edits: String(edits.length),
    axis: options.ratio ? 'ratio' : 'length',
    scale: options.log ? 'log' : 'linear',
    previous: curves.filter((c) => c.faded).map((c) => c.label).join('; '),
    // Every curve as plotted, in the axis's unit: the tests read the figure from here.
    curves: JSON.stringify(Object.fromEntries(curves.map((c) => [c.key, c.points]))),
  };
  const W = cssW - pad.l - pad.r;
  const H = cssH - pad.t - pad.b;
  const text = (x, y, s, align, baseline, colour = COLOURS.axis) => shapes.push({ kind: 'text', x, y, s, align, baseline, colour });
  shapes.push({ kind: 'rect', x: pad.l, y: pad.t, w: W, h: H, colour: COLOURS.frame, fill: false });
  if (!values.length) {
    text(pad.l + 8, pad.t + 16, 'best length per iteration appears here', 'left', 'alphabetic');
    return { shapes, data, width: cssW, height: cssH };
  }
  let lo = Math.min(...values);
  let hi = Math.max(...values);
  if (options.ratio) {
    const finals = curves.filter((c) => c.points.length).map((c) => c.points[c.points.length - 1][1]);
    if (finals.length) hi = Math.min(hi, RATIO_TOP * Math.max(1, Math.min(...finals)));
  }
  let ticks;
  let Y;
  if (options.log && lo > 0) {
    if (hi / lo < 1 + 1e-9) { lo /= 1.05; hi *= 1.05; }
    ticks = logTicks(lo, hi);
    const l0 = Math.log10(lo);
    const l1 = Math.log10(hi);
    Y = (v) => pad.t + (1 - (Math.log10(v) - l0) / (l1 - l0)) * H;
  } else {
    const span = options.ratio ? 0.01 : 1;
    if (hi - lo < 1e-9) { lo -= span; hi += span; }
    // Round ticks: a step of 1, 2 or 5 times a power of ten, about four of them.
    const step = niceStep((hi - lo) / 4);
    lo = Math.floor(lo / step) * step;
    hi = Math.ceil(hi / step) * step;
    ticks = [];
    for (let v = lo; v <= hi + step / 2; v += step) ticks.push(v);
    Y = (v) => pad.t + (1 - (v - lo) / (hi - lo)) * H;
  }
  const xmax = Math.max(n, iterations || 1, 2);
  const X = (k) => pad.l + ((k - 1) / (xmax - 1)) * W;
  const gaps = ticks.slice(1).map((v, i) => v - ticks[i]);
  const finest = gaps.length ? Math.min(...gaps) : 1;
  const digits = finest < 1 ? Math.min(4, Math.ceil(-Math.log10(finest) - 1e-9)) : 0;
  for (const v of ticks) text(pad.l - 4, Y(v), v.toFixed(digits), 'right', 'middle');
  shapes.push({ kind: 'text', x: 10, y: pad.t + H / 2, s: yLabel, align: 'center', baseline: 'middle', colour: COLOURS.axis, rotate: -90 });
  text(X(1), pad.t + H + 4, '1', 'left', 'top');
  text(X(xmax), pad.t + H + 4, String(xmax), 'right', 'top');
  text(pad.l + W / 2, pad.t + H + 4, 'iteration', 'center', 'top');
  if (refLine.length) {
    const pts = [];
    refLine.forEach(([k, v], j) => {
      const x1 = j + 1 < refLine.length ? X(Math.max(refLine[j + 1][0], 1)) : pad.l + W;
      pts.push([X(Math.max(k, 1)), Y(v)], [x1, Y(v)]);
    });
    shapes.push({ kind: 'line', pts, colour: COLOURS.optimal, width: 1, dash: [5, 4] });
  }
  for (const k of edits) {
    const x = X(Math.max(k, 1));
    shapes.push({ kind: 'line', pts: [[x, pad.t], [x, pad.t + H]], colour: COLOURS.edit, width: 1, dash: [2, 3] });
  }
  // A curve above the axis's top (on best / L only) runs along it, its last value written there.
  const clippedAt = [];
  const yOf = (v) => Y(Math.min(v, hi));
  // The previous run's curves first, so the current ones are drawn over them.
  for (const c of [...curves.filter((c) => c.faded), ...curves.filter((c) => !c.faded)]) {
    // Best-so-far is a step function: drawn from its change points to the last iteration.
    const { n: last, points } = c;
    if (!points.length) continue;
    const end = points[points.length - 1][1];
    if (end > hi * (1 + 1e-12)) {
      clippedAt.push(c.key);
      text(pad.l + W - 4, pad.t + 3 + (clippedAt.length - 1) * LEGEND_ROW, `${c.label} ${end.toFixed(2)} ↑`, 'right', 'top', SERIES_COLOURS[c.name]);
    }
    const pts = [[X(points[0][0]), yOf(points[0][1])]];
    for (let k = 1; k < points.length; k++) {
      pts.push([X(points[k][0]), yOf(points[k - 1][1])], [X(points[k][0]), yOf(points[k][1])]);
    }
    pts.push([X(Math.max(last, points[points.length - 1][0])), yOf(points[points.length - 1][1])]);
    shapes.push({ kind: 'line', pts, colour: SERIES_COLOURS[c.name], width: 2, dash: SERIES_DASH[c.name] || [], alpha: c.faded ? PREVIOUS_ALPHA : 1 });
  }
  data.clipped = clippedAt.join(' ');
  legend.forEach(([label, colour, alpha], k) => {
    const [x, r] = legendAt[k];
    const y = 3 + r * LEGEND_ROW;
    shapes.push({ kind: 'rect', x, y: y + 4, w: 10, h: 3, colour, fill: true, alpha });
    text(x + 13, y, label, 'left', 'top', COLOURS.text);
  });
  return { shapes, data, width: cssW, height: cssH };
}

function paintCanvas(ctx, shapes) {
  for (const s of shapes) {
    ctx.globalAlpha = s.alpha ?? 1;
    if (s.kind === 'rect') {
      if (s.fill) {
        ctx.fillStyle = s.colour;
        ctx.fillRect(s.x, s.y, s.w, s.h);
      } else {
        ctx.strokeStyle = s.colour;
        ctx.lineWidth = 1;
        ctx.strokeRect(s.x, s.y, s.w, s.h);
      }
    } else if (s.kind === 'text') {
      ctx.fillStyle = s.colour;
      ctx.textAlign = s.align;
      ctx.textBaseline = s.baseline;
      if (s.rotate) {
        ctx.save();
        ctx.translate(s.x, s.y);
        ctx.rotate((s.rotate * Math.PI) / 180);
        ctx.fillText(s.s, 0, 0);
        ctx.restore();
      } else {
        ctx.fillText(s.s, s.x, s.y);
      }
    } else {
      ctx.strokeStyle = s.colour;
      ctx.lineWidth = s.width;
      ctx.setLineDash(s.dash);
      ctx.beginPath();
      s.pts.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
      ctx.stroke();
      ctx.setLineDash([]);
    }
  }
  ctx.globalAlpha = 1;
}

const esc = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
const r2 = (v) => Math.round(v * 100) / 100;
const ANCHOR = { left: 'start', center: 'middle', right: 'end' };
const BASELINE = { top: 'hanging', middle: 'central', alphabetic: 'alphabetic' };

function svgOf(shapes, w, h) {
  const out = [`<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}" font-family="system-ui, sans-serif" font-size="11">`,
    `<rect width="${w}" height="${h}" fill="#fff"/>`];
  for (const s of shapes) {
    if (s.kind === 'rect') {
      const op = s.alpha != null && s.alpha < 1 ? ` opacity="${s.alpha}"` : '';
      out.push(`<rect x="${r2(s.x)}" y="${r2(s.y)}" width="${r2(s.w)}" height="${r2(s.h)}" ${s.fill ? `fill="${s.colour}"` : `fill="none" stroke="${s.colour}"`}${op}/>`);
    } else if (s.kind === 'text') {
      const turn = s.rotate ? ` transform="rotate(${s.rotate} ${r2(s.x)} ${r2(s.y)})"` : '';
      out.push(`<text x="${r2(s.x)}" y="${r2(s.y)}" fill="${s.colour}" text-anchor="${ANCHOR[s.align]}" dominant-baseline="${BASELINE[s.baseline]}"${turn}>${esc(s.s)}</text>`);
    } else {
      const dash = s.dash.length ? ` stroke-dasharray="${s.dash.join(' ')}"` : '';
      const op = s.alpha != null && s.alpha < 1 ? ` stroke-opacity="${s.alpha}"` : '';
      out.push(`<polyline fill="none" stroke="${s.colour}" stroke-width="${s.width}"${dash}${op} points="${s.pts.map(([x, y]) => `${r2(x)},${r2(y)}`).join(' ')}"/>`);
    }
  }
  out.push('</svg>');
  return out.join('\n') + '\n';
}
