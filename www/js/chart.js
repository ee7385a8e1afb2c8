// The convergence chart: best length so far per iteration for both colonies, with the
// optimal JPS length as a dashed reference line.

const COLOURS = { aco: '#d9822b', jpiaco: '#1f5fd6', optimal: '#1b8a3a', edit: '#8a5a9e' };

export class Chart {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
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
    const n = Math.max(history.aco.n, history.jpiaco.n);
    c.dataset.points = String(history.aco.n + history.jpiaco.n);
    const values = [...history.aco.points, ...history.jpiaco.points].map((p) => p[1]);
    // Without a run, the current optimum is the whole line.
    const optima = optimumPoints.length ? optimumPoints : (optimal != null ? [[0, optimal]] : []);
    for (const [, v] of optima) values.push(v);
    c.dataset.optimal = optima.length ? optima[optima.length - 1][1].toFixed(4) : '';
    c.dataset.optima = String(optima.length);
    const pad = { l: 44, r: 8, t: 8, b: 22 };
    const W = cssW - pad.l - pad.r;
    const H = cssH - pad.t - pad.b;
    ctx.strokeStyle = '#c8cdd5';
    ctx.lineWidth = 1;
    ctx.strokeRect(pad.l, pad.t, W, H);
    ctx.fillStyle = '#5d6675';
    ctx.font = '11px system-ui, sans-serif';
    if (!values.length) {
      ctx.fillText('best length per iteration appears here', pad.l + 8, pad.t + 16);
      return;
    }
    let lo = Math.min(...values);
    let hi = Math.max(...values);
    if (hi - lo < 1e-9) { lo -= 1; hi += 1; }
    const span = hi - lo;
    lo -= span * 0.05;
    hi += span * 0.05;
    const xmax = Math.max(n, iterations || 1, 2);
    const X = (k) => pad.l + ((k - 1) / (xmax - 1)) * W;
    const Y = (v) => pad.t + (1 - (v - lo) / (hi - lo)) * H;
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (let t = 0; t <= 4; t++) {
      const v = lo + ((hi - lo) * t) / 4;
      ctx.fillText(v.toFixed(1), pad.l - 4, Y(v));
    }
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    ctx.fillText('1', X(1), pad.t + H + 4);
    ctx.fillText(String(xmax), X(xmax), pad.t + H + 4);
    ctx.fillText('iteration', pad.l + W / 2, pad.t + H + 4);
    if (optima.length) {
      ctx.strokeStyle = COLOURS.optimal;
      ctx.setLineDash([5, 4]);
      ctx.beginPath();
      optima.forEach(([k, v], j) => {
        const x0 = X(Math.max(k, 1));
        const x1 = j + 1 < optima.length ? X(Math.max(optima[j + 1][0], 1)) : pad.l + W;
        if (j === 0) ctx.moveTo(x0, Y(v)); else ctx.lineTo(x0, Y(v));
        ctx.lineTo(x1, Y(v));
      });
      ctx.stroke();
      ctx.setLineDash([]);
    }
    ctx.strokeStyle = COLOURS.edit;
    ctx.lineWidth = 1;
    ctx.setLineDash([2, 3]);
    for (const k of edits) {
      ctx.beginPath();
      ctx.moveTo(X(Math.max(k, 1)), pad.t);
      ctx.lineTo(X(Math.max(k, 1)), pad.t + H);
      ctx.stroke();
    }
    ctx.setLineDash([]);
    c.dataset.edits = String(edits.length);
    for (const name of ['aco', 'jpiaco']) {
      // Best-so-far is a step function: draw it from its change points to the last iteration.
      const { n: last, points } = history[name];
      if (!points.length) continue;
      ctx.strokeStyle = COLOURS[name];
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.moveTo(X(points[0][0]), Y(points[0][1]));
      for (let k = 1; k < points.length; k++) {
        ctx.lineTo(X(points[k][0]), Y(points[k - 1][1]));
        ctx.lineTo(X(points[k][0]), Y(points[k][1]));
      }
      ctx.lineTo(X(Math.max(last, points[points.length - 1][0])), Y(points[points.length - 1][1]));
      ctx.stroke();
    }
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    const legend = [['classic ACO', COLOURS.aco], ['JPIACO', COLOURS.jpiaco], ['optimal (JPS)', COLOURS.optimal]];
    let lx = pad.l + 6;
    for (const [label, colour] of legend) {
      ctx.fillStyle = colour;
      ctx.fillRect(lx, pad.t + 5, 10, 3);
      ctx.fillStyle = '#1d2330';
      ctx.fillText(label, lx + 13, pad.t + 1);
      lx += ctx.measureText(label).width + 26;
    }
  }
}
