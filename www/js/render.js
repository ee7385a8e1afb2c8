// Draws one colony's map: the cells and the pheromone as one image (one putImageData and
// one scaled drawImage per frame, whatever the map size), then the paths and markers.

const WALL = [43, 47, 56];
const FREE = [255, 255, 255];
/** A colour as one little-endian RGBA word. */
const rgba32 = ([r, g, b]) => ((255 << 24) | (b << 16) | (g << 8) | r) >>> 0;
const WALL32 = rgba32(WALL);
const FREE32 = rgba32(FREE);
/** A free cell closed to the robot (within its radius of a wall): light orange, never a wall's dark. */
const CLOSED = [250, 208, 160];
const CLOSED32 = rgba32(CLOSED);
/**
 * Ant trails: arrived ants magenta, lost ants grey, as [rgb, alpha] (magenta is on no part
 * of the pheromone scale, which has the greens).
 */
const ANT_ARRIVED = [[190, 40, 140], 0.35];
const ANT_LOST = [[90, 90, 90], 0.25];
/**
 * Below this many CSS pixels per cell, ant trails go into the map image (one pixel per
 * visited cell) instead of one canvas line per step: on a 256x256 map the classic colony's
 * lost ants walk a hundred thousand cells per iteration, and stroking them cost more than
 * the iteration itself.
 */
const ANT_LINE_MIN_CELL_PX = 6;
/**
 * Below this many CSS pixels per cell, the best path too goes into the map image (its
 * cells in its blue) instead of a stroked line: a cell is then about as wide as the line
 * would be, and stroking the classic colony's wandering best (thousands of cells on a
 * 256x256 map) cost a third of the frame in a browser without a GPU.
 */
const BEST_LINE_MIN_CELL_PX = 3;
/** The seeded cells and the cells the exact search generated (A* on terrain: most of the map). */
const SEEDED = [120, 60, 200];
const GENERATED = [150, 110, 230];
/** The best path's blue. */
const BEST = [31, 95, 214];
const BEST32 = rgba32(BEST);
/** Free cells sampled for the pheromone scale's base (their median is white). */
const BASE_SAMPLES = 2048;

/** Terrain (a cell of cost 2 to 9): brown, more opaque the dearer, over the pheromone. */
const TERRAIN = [139, 94, 52];
/** The terrain's costs: 2 (the cheapest tinted) to 9. */
const TERRAIN_COSTS = [2, 3, 4, 5, 6, 7, 8, 9];
/**
 * The terrain's opacity by cost (index 0 and 1 unused: a plain cell is not tinted), from
 * 0.2 to 0.76: the cheapest still shows over the darkest pheromone, the dearest leaves
 * the pheromone under it readable.
 */
const TERRAIN_ALPHA = Array.from({ length: 10 }, (_, c) => (c < 2 ? 0 : 0.2 + 0.08 * (c - 2)));

/**
 * Blends colour `rgb` at opacity `a` into the pixels `cells[from..to)` of `data` (RGBA
 * bytes), its factors worked out once: an ant's walk (on a 256x256 map the classic
 * colony's lost ants walk a hundred thousand cells an iteration), the seeded cells, the
 * cells the exact search generated (A* on a map with terrain: most of it).
 */
function tintRun(data, cells, from, to, [r, g, b], a) {
  const keep = 1 - a;
  const [ra, ga, ba] = [r * a, g * a, b * a];
  for (let k = from; k < to; k++) {
    const p = cells[k] * 4;
    data[p] = data[p] * keep + ra;
    data[p + 1] = data[p + 1] * keep + ga;
    data[p + 2] = data[p + 2] * keep + ba;
  }
}

/**
 * The pheromone scale, low to high: white (no more than the least-marked free cell), then
 * viridis read backwards from its yellow end to its blue (0.25) stop. Viridis is
 * perceptually uniform and its lightness falls monotonically, so it reads the same with any
 * colour vision and in grey; stopping at blue keeps the strongest trails apart from the
 * walls (dark grey) and the start (green) and goal (red) markers.
 */
/** The smallest radius of the S and G markers, in CSS px. */
const MARKER_MIN_RADIUS = 7;

export const PHEROMONE_STOPS = [
  [255, 255, 255], [253, 231, 37], [170, 220, 50], [94, 201, 98], [40, 174, 128],
  [33, 145, 140], [44, 114, 142], [59, 82, 139],
];
/** The scale as a 256-entry RGB lookup table, interpolated between the stops. */
export const PHEROMONE_LUT = (() => {
  const stops = PHEROMONE_STOPS;
  const lut = new Uint8ClampedArray(256 * 3);
  for (let i = 0; i < 256; i++) {
    const t = (i / 255) * (stops.length - 1);
    const k = Math.min(Math.floor(t), stops.length - 2);
    const f = t - k;
    for (let c = 0; c < 3; c++) lut[i * 3 + c] = stops[k][c] + (stops[k + 1][c] - stops[k][c]) * f;
  }
  return lut;
})();
const PHEROMONE32 = Uint32Array.from({ length: 256 }, (_, i) => rgba32(PHEROMONE_LUT.subarray(i * 3, i * 3 + 3)));
/**
 * The pheromone scale with each cost's terrain blended over it, by cost (1: the plain
 * scale): one lookup a cell draws pheromone and terrain together, so a map with terrain
 * draws as fast as one without. Level 0 is white, the free cell with no trail.
 */
const TERRAIN32 = TERRAIN_ALPHA.map((a, c) => (c < 2 ? PHEROMONE32 : Uint32Array.from({ length: 256 }, (_, i) => {
  const under = PHEROMONE_LUT.subarray(i * 3, i * 3 + 3);
  return rgba32(TERRAIN.map((t, k) => Math.round(under[k] * (1 - a) + t * a)));
})));

/** Draws the pheromone scale, low (left) to high, across `canvas` (the legend by the boards). */
export function drawLegend(canvas) {
  if (!canvas) return;
  const { width, height } = canvas;
  const ctx = canvas.getContext('2d');
  const img = ctx.createImageData(width, height);
  for (let x = 0; x < width; x++) {
    const i = Math.round((x / Math.max(1, width - 1)) * 255) * 3;
    for (let y = 0; y < height; y++) {
      const p = (y * width + x) * 4;
      img.data[p] = PHEROMONE_LUT[i];
      img.data[p + 1] = PHEROMONE_LUT[i + 1];
      img.data[p + 2] = PHEROMONE_LUT[i + 2];
      img.data[p + 3] = 255;
    }
  }
  ctx.putImageData(img, 0, 0);
  canvas.dataset.scale = 'viridis';
}

/**
 * Draws the terrain scale, cost 2 (left) to 9, across `canvas`: each cost's tint as the
 * boards blend it, over a cell with no pheromone (top half) and over the most pheromone
 * (bottom half), so the legend reads as the boards do under any trail.
 */
export function drawTerrainLegend(canvas) {
  if (!canvas) return;
  const { width, height } = canvas;
  const ctx = canvas.getContext('2d');
  const img = ctx.createImageData(width, height);
  const px = new Uint32Array(img.data.buffer);
  for (let y = 0; y < height; y++) {
    const level = y < height / 2 ? 0 : 255;
    for (let x = 0; x < width; x++) {
      const cost = TERRAIN_COSTS[Math.min(TERRAIN_COSTS.length - 1, Math.floor((x / width) * TERRAIN_COSTS.length))];
      px[y * width + x] = TERRAIN32[cost][level];
    }
  }
  ctx.putImageData(img, 0, 0);
}

export class Board {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.off = document.createElement('canvas');
    this.offCtx = this.off.getContext('2d');
    this.image = null;
    this.sample = new Float64Array(BASE_SAMPLES);
    this.cell = 1;
    this.w = 0;
    this.h = 0;
    /** The keyboard cursor's cell ([x, y]) while the board has focus, else null. */
    this.cursor = null;
    /** The marker picked up by keyboard and carried by the cursor ('start' or 'goal'), else null. */
    this.carrying = null;
  }

  /**
   * Fits a w x h map into maxW x maxH CSS pixels with square cells (below one CSS pixel
   * a cell when the map is larger than the space: the board never overflows or stretches).
   */
  layout(w, h, maxW, maxH) {
    const fit = Math.min(maxW / w, maxH / h);
    // Whole CSS pixels, the shorter side first and the longer one from it, so the cells stay
    // square to under a pixel over the whole board (small boards of long maps included).
    let cssW;
    let cssH;
    if (w >= h) {
      cssH = Math.floor(h * fit);
      cssW = Math.floor((cssH * w) / h);
    } else {
      cssW = Math.floor(w * fit);
      cssH = Math.floor((cssW * h) / w);
    }
    const cell = cssW / w;
    this.cell = cell;
    this.w = w;
    this.h = h;
    const dpr = window.devicePixelRatio || 1;
    this.canvas.style.width = `${cssW}px`;
    this.canvas.style.height = `${cssH}px`;
    this.canvas.width = Math.floor(cssW * dpr);
    this.canvas.height = Math.floor(cssH * dpr);
    this.dpr = dpr;
    if (this.off.width !== w || this.off.height !== h) {
      this.off.width = w;
      this.off.height = h;
      this.image = this.offCtx.createImageData(w, h);
      this.pixels = new Uint32Array(this.image.data.buffer);
    }
  }

  /** The cell under a pointer event, or null outside the map. */
  cellAt(ev) {
    const r = this.canvas.getBoundingClientRect();
    const x = Math.floor(((ev.clientX - r.left) / r.width) * this.w);
    const y = Math.floor(((ev.clientY - r.top) / r.height) * this.h);
    if (x < 0 || y < 0 || x >= this.w || y >= this.h) return null;
    return [x, y];
  }

  /**
   * Draws `planner`'s state. `layers` says which overlays to show; `jps` is the JPS result
   * to show (or null); `smoothed` the any-angle form of the path shown (or null).
   */
  draw(planner, layers, jps, smoothed = null) {
    const { w, h } = this;
    const data = this.image.data;
    const cells = planner.cells();
    const tau = layers.pheromone ? planner.pheromone() : null;
    // The scale runs from the typical free cell (white: the median of a sample, so the
    // untouched bulk of the map stays white whatever its level) to the most-marked one; a
    // uniform field (the classic colony before its first deposit) is all white.
    let max = 0;
    let base = 0;
    if (tau && tau.length === cells.length) {
      const sample = this.sample;
      const stride = Math.max(1, Math.ceil(cells.length / BASE_SAMPLES));
      let n = 0;
      for (let i = 0; i < tau.length; i++) {
        if (cells[i]) continue;
        if (tau[i] > max) max = tau[i];
        if (i % stride === 0 && n < sample.length) sample[n++] = tau[i];
      }
      base = n ? sample.subarray(0, n).sort()[n >> 1] : 0;
    }
    // One 32-bit write per cell (RGBA bytes in little-endian order, as every browser has).
    // Terrain, where the map has costs, is drawn over the pheromone in the same write.
    const px = this.pixels;
    const costs = planner.costs ? planner.costs() : null;
    if (max > base) {
      const inv = 1 / (max - base);
      const level = (i) => {
        const t = tau[i] - base;
        return t > 0 ? Math.round(Math.sqrt(t * inv) * 255) : 0;
      };
      if (costs) for (let i = 0; i < cells.length; i++) px[i] = cells[i] ? WALL32 : TERRAIN32[costs[i]][level(i)];
      else for (let i = 0; i < cells.length; i++) px[i] = cells[i] ? WALL32 : PHEROMONE32[level(i)];
    } else if (costs) {
      for (let i = 0; i < cells.length; i++) px[i] = cells[i] ? WALL32 : TERRAIN32[costs[i]][0];
    } else {
      for (let i = 0; i < cells.length; i++) px[i] = cells[i] ? WALL32 : FREE32;
    }
    // The cells the robot cannot stand on, over whatever the cell showed: no ant goes there.
    const closed = planner.closedCells ? planner.closedCells() : null;
    if (closed) for (let i = 0; i < closed.length; i++) if (closed[i]) px[i] = CLOSED32;
    if (layers.jps) {
      // Seed cells and every generated jump point go into the image too: one pixel each,
      // not one canvas call each (a 512x512 map generates tens of thousands).
      const seeds = planner.seedCells();
      tintRun(data, seeds, 0, seeds.length, SEEDED, 0.45);
      if (jps && jps.found) tintRun(data, jps.generated, 0, jps.generated.length, GENERATED, 0.5);
    }
    const antPixels = layers.ants && this.cell < ANT_LINE_MIN_CELL_PX;
    if (antPixels) {
      const { cells: ac, offsets, arrived } = planner.antPaths();
      for (let a = 0; a + 1 < offsets.length; a++) {
        const [rgb, alpha] = arrived[a] ? ANT_ARRIVED : ANT_LOST;
        tintRun(data, ac, offsets[a], offsets[a + 1], rgb, alpha);
      }
    }
    const bestPixels = layers.best && this.cell < BEST_LINE_MIN_CELL_PX;
    if (bestPixels) for (const i of planner.bestPath()) px[i] = BEST32;
    this.offCtx.putImageData(this.image, 0, 0);
    const ctx = this.ctx;
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(this.off, 0, 0, w * this.cell, h * this.cell);

    if (layers.jps) {
      if (jps && jps.found) {
        ctx.strokeStyle = '#6a2fc9';
        ctx.lineWidth = Math.max(1, this.cell * 0.12);
        this.polyline(jps.path, '#6a2fc9', [4, 3]);
        ctx.fillStyle = '#6a2fc9';
        for (const i of jps.jumpPoints) this.dot(i, 0.32);
      }
    }
    if (layers.ants && !antPixels) {
      const { cells: ac, offsets, arrived } = planner.antPaths();
      ctx.lineWidth = Math.max(0.5, this.cell * 0.08);
      for (let a = 0; a + 1 < offsets.length; a++) {
        const [[r, g, b], alpha] = arrived[a] ? ANT_ARRIVED : ANT_LOST;
        ctx.strokeStyle = `rgba(${r}, ${g}, ${b}, ${alpha})`;
        this.strokeRange(ac, offsets[a], offsets[a + 1]);
      }
    }
    if (layers.best && !bestPixels) {
      // Blue with a white casing: it stands out on every colour of the pheromone scale.
      const best = planner.bestPath();
      const width = Math.max(1.5, this.cell * 0.3);
      ctx.lineJoin = 'round';
      ctx.lineWidth = width + Math.max(1.5, this.cell * 0.12);
      this.polyline(best, 'rgba(255, 255, 255, 0.85)', []);
      ctx.lineWidth = width;
      this.polyline(best, `rgb(${BEST.join(', ')})`, []);
    }
    if (layers.smooth && smoothed) {
      // Straight segments between cell centres: the any-angle shortcut of the path.
      ctx.lineWidth = Math.max(1.5, this.cell * 0.22);
      this.polyline(smoothed.waypoints, '#0a8f70', [6, 3]);
    }
    const [sx, sy] = planner.start();
    const [gx, gy] = planner.goal();
    this.marker(sx, sy, '#1b8a3a', 'S');
    this.marker(gx, gy, '#c0392b', 'G');
    if (this.cursor && this.carrying) {
      // A marker picked up by keyboard (pointer.js) shows, faded, where Enter would put it.
      const [x, y] = this.cursor;
      ctx.globalAlpha = 0.55;
      if (this.carrying === 'start') this.marker(x, y, '#1b8a3a', 'S');
      else this.marker(x, y, '#c0392b', 'G');
      ctx.globalAlpha = 1;
    }
    if (this.cursor) {
      // The keyboard cursor: a dark frame with a white casing, at least 8 CSS px.
      const c = this.cell;
      const side = Math.max(8, c);
      const [x, y] = this.cursor;
      const left = (x + 0.5) * c - side / 2;
      const top = (y + 0.5) * c - side / 2;
      ctx.lineWidth = 3;
      ctx.strokeStyle = '#fff';
      ctx.strokeRect(left, top, side, side);
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = '#1d2330';
      ctx.strokeRect(left, top, side, side);
    }
  }

  centre(i) {
    const x = i % this.w;
    const y = (i - x) / this.w;
    return [(x + 0.5) * this.cell, (y + 0.5) * this.cell];
  }

  dot(i, r) {
    const [cx, cy] = this.centre(i);
    this.ctx.beginPath();
    this.ctx.arc(cx, cy, Math.max(1, this.cell * r), 0, 2 * Math.PI);
    this.ctx.fill();
  }

  /**
   * Strokes the path through the centres of `cells[from..to)`. Only the cells where the
   * heading changes (and the ends) become vertices: the line is the same, and the stroker
   * has far fewer joins to work out on a long wandering path (the classic colony's best on
   * a 256x256 map has thousands of cells).
   */
  strokeRange(cells, from, to) {
    if (to - from < 2) return;
    const ctx = this.ctx;
    const w = this.w;
    // The step from cell a to cell b as one number (dx + 3 dy: distinct for every move).
    const step = (a, b) => ((b % w) - (a % w)) + 3 * (Math.floor(b / w) - Math.floor(a / w));
    ctx.beginPath();
    ctx.moveTo(...this.centre(cells[from]));
    for (let k = from + 1; k < to - 1; k++) {
      if (step(cells[k - 1], cells[k]) !== step(cells[k], cells[k + 1])) ctx.lineTo(...this.centre(cells[k]));
    }
    ctx.lineTo(...this.centre(cells[to - 1]));
    ctx.stroke();
  }

  polyline(cells, colour, dash) {
    if (!cells || cells.length < 2) return;
    this.ctx.strokeStyle = colour;
    this.ctx.setLineDash(dash);
    this.strokeRange(cells, 0, cells.length);
    this.ctx.setLineDash([]);
  }

  // A marker is drawn last and at least MARKER_MIN_RADIUS CSS px, ringed in white, so S
  // and G stay visible and labelled on any map size (a 512 map has sub-pixel cells).
  marker(x, y, colour, label) {
    const ctx = this.ctx;
    const c = this.cell;
    const r = Math.max(MARKER_MIN_RADIUS, c * 0.55);
    const cx = (x + 0.5) * c;
    const cy = (y + 0.5) * c;
    ctx.fillStyle = colour;
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(cx, cy, r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    if (r >= 6) {
      ctx.fillStyle = '#fff';
      ctx.font = `bold ${Math.round(r * 1.2)}px system-ui, sans-serif`;
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      ctx.fillText(label, cx, cy + 0.5);
    }
  }
}
