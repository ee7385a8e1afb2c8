// What the page shows, read from the world: the status line and the alerts, the stats, the
// controls' state, the boards' size, the parameters and switches, and the drawing of the
// boards and the chart. It writes the DOM only; it never changes the session or the run.

import { RECOVERY_PENDING } from './world.js';
import { Board, drawLegend, drawTerrainLegend } from './render.js';
import { Chart, Y_LABEL } from './chart.js';
import { ParamsPanel } from './params.js';
import { spareCore } from './threads.js';

export const $ = (id) => document.getElementById(id);
/** How the status line names the exact search Rust ran (`exact().algo`). */
export const EXACT_NAMES = Object.freeze({ jps: 'JPS', jps2: 'JPS2', jpsplus: 'JPS+', jps2plus: 'JPS2+', astar: 'A*' });
export const exactName = (r) => EXACT_NAMES[r.algo] || r.algo;
export const fmt = (v, d = 4) => (v == null || Number.isNaN(v) ? '-' : Number(v).toFixed(d));

/** `n` and its noun, plural when n is not 1 (`1 iteration`, `2 iterations`). */
export const plural = (n, noun) => `${n} ${noun}${n === 1 ? '' : 's'}`;

/** The speed slider's top position means "as fast as the machine allows". */
const SPEED_MAX_POSITION = 61;
const UNREACHABLE = 'Goal unreachable: no path joins S and G. Erase a wall or move a marker.';
/**
 * The run controls whose availability follows the state machine. They are marked
 * `aria-disabled`, not `disabled`: a disabled button drops the focus to the page, so Enter
 * on Play would leave the keyboard user nowhere; an unavailable one keeps it, and a press
 * does nothing (the controller ignores what the state does not handle).
 */
const RUN_BUTTONS = ['play', 'pause', 'step', 'reset'];
/**
 * The least time between two draws of a run whose colonies are in workers, by map size: from
 * 512x512 cells ten draws a second (a board's draw uploads every cell).
 */
const DRAW_INTERVALS = Object.freeze([[512 * 512, 100]]);
/**
 * The least time between two draws of a run in workers on any map, in ms: 30 a second with
 * a core to spare beside the workers; else ten (`node tests/e2e/measure.mjs 256` on 2 cores,
 * one of them busy: at 30 draws a second the browser's drawing took the workers' time, both
 * colonies ran at 0.65 of the native pair's rate; at ten, 0.79).
 */
const THREADED_DRAW_MS = { spare: 33, none: 100 };
/**
 * A run in workers is drawn at most every this many times what a whole draw (both boards,
 * the chart, the stats) took: the page's thread then spends at most an eighth of a core on
 * it, the rest of the machine goes to the colonies.
 */
const DRAW_COST_FACTOR = 8;
const LAYERS = { pheromone: 'layer-pheromone', jps: 'layer-jps', ants: 'layer-ants', best: 'layer-best', smooth: 'layer-smooth' };

export class View {
  /**
   * `alerts`: the page's Alerts (what the user must act on, by kind: storage, unreachable,
   * paused, file, report, export, restore, error).
   */
  constructor(world, alerts) {
    this.world = world;
    this.alerts = alerts;
    this.boards = { aco: new Board($('grid-aco')), jpiaco: new Board($('grid')) };
    this.chart = new Chart($('chart'));
    this.params = new ParamsPanel($('params-form'), world);
    /** Updates the chart's controls to what is drawn (set by `bindChartControls`). */
    this.chartControls = null;
    this.buildPresets();
    this.buildSwitches();
    /** Something changed since the last draw. */
    this.dirty = true;
    /** Everything is to be drawn (else only the boards in `boardsDue`, and the chart). */
    this.all = true;
    this.boardsDue = new Set();
    /** A draw spread over frames (one board a frame) is under way. */
    this.partial = false;
    /** What the last whole draw took over its frames, in ms. */
    this.cycleMs = 0;
    /** Time the last draw took, in ms. */
    this.drawMs = 0;
    /** The exact search the unreachable alert was last raised for (see showReach). */
    this.reachFor = null;
    window.addEventListener('resize', () => this.layout());
    // The header grows when a long status line wraps: the boards move down and shrink to fit.
    new ResizeObserver(() => this.layout()).observe(document.querySelector('header'));
  }

  /** Asks for a draw of everything at the next frame. */
  invalidate() {
    this.dirty = true;
    this.all = true;
  }

  /** Asks for a draw of board `name` (and the chart) at the next frame: the other board is as drawn. */
  invalidateBoard(name) {
    this.dirty = true;
    this.boardsDue.add(name);
  }

  /**
   * The least time between two draws of a run whose colonies step in workers, in ms: every
   * frame on a small map; on a big one the rate the eye needs, and the cores go to the
   * colonies (a draw of a 512x512 board uploads a quarter of a million cells).
   */
  drawInterval() {
    const cells = this.world.width() * this.world.height();
    const tier = DRAW_INTERVALS.find(([least]) => cells >= least);
    const spare = spareCore(this.world.names.length);
    return Math.max(tier ? tier[1] : 0, THREADED_DRAW_MS[spare ? 'spare' : 'none'], this.cycleMs * DRAW_COST_FACTOR);
  }

  /** Routine text (and the reply to a click that could not be done): the next one replaces it. */
  setStatus(text, kind = 'info') {
    const el = $('status');
    el.textContent = text;
    // The line shows a fixed number of lines (style.css): the whole text on hover.
    el.title = text;
    el.className = kind;
  }

  /** The controls' state, and which run controls it allows (`allowed(button)`). */
  showState(state, allowed) {
    $('state').textContent = state;
    $('state').dataset.state = state;
    for (const b of RUN_BUTTONS) $(b).setAttribute('aria-disabled', String(!allowed(b)));
    this.invalidate();
  }

  showHistory(canUndo, canRedo) {
    // As the run controls: unavailable, not disabled, so the focus stays on the button pressed.
    $('undo').setAttribute('aria-disabled', String(!canUndo));
    $('redo').setAttribute('aria-disabled', String(!canRedo));
  }

  /** Iterations per second from the slider; Infinity at its top ("max"). */
  speed() {
    const v = Number($('speed').value);
    return v >= SPEED_MAX_POSITION ? Infinity : v;
  }

  showSpeed() {
    $('speed-out').textContent = this.speed() === Infinity ? 'max' : `${this.speed()} it/s`;
  }

  layers() {
    return Object.fromEntries(Object.entries(LAYERS).map(([k, id]) => [k, $(id).checked]));
  }

  /** One button per switch preset (from Rust) and one that sets every parameter back to its default. */
  buildPresets() {
    const box = $('switch-presets');
    const presets = [...this.world.wasm.Planner.switchPresets(), { name: 'defaults', short: 'Reset to defaults', label: 'Every parameter back to its default' }];
    for (const { name, short, label } of presets) {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'small';
      b.id = `switch-preset-${name}`;
      b.dataset.testid = `switch-preset-${name}`;
      b.dataset.preset = name;
      b.title = label;
      b.textContent = short;
      box.append(b);
    }
  }

  /** One checkbox per switch, labelled from the schema. */
  buildSwitches() {
    const { schema, switches } = this.world;
    for (const spec of schema.filter((s) => switches.includes(s.name))) {
      const label = document.createElement('label');
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.id = `sw-${spec.name}`;
      box.dataset.param = spec.name;
      label.title = spec.meaning;
      label.append(box, ` ${spec.label}`);
      $('improvements').append(label);
    }
  }

  /** The parameters form and the switches show the planner's current values. */
  showParams() {
    this.params.refresh();
    const p = this.world.params();
    for (const k of this.world.switches) $(`sw-${k}`).checked = p[k];
  }

  // Each board gets its figure's width; beside each other (laptop, tablet) the boards also
  // end at the window's bottom edge, legend included, so they are seen whole without
  // scrolling; one above the other (phone), each takes at most 70% of the window's height.
  layout() {
    const row = $('boards').querySelector('.board-row');
    const canvas = this.boards.jpiaco.canvas;
    const stacked = getComputedStyle(row).flexDirection === 'column';
    const maxW = Math.max(100, canvas.parentElement.clientWidth);
    let maxH = window.innerHeight * 0.7;
    if (!stacked) {
      const top = canvas.getBoundingClientRect().top + window.scrollY;
      const below = $('boards').getBoundingClientRect().bottom - row.getBoundingClientRect().bottom;
      maxH = window.innerHeight - top - below - 12; // 12: main's bottom padding
    }
    for (const b of Object.values(this.boards)) b.layout(this.world.width(), this.world.height(), maxW, Math.max(160, maxH));
    drawLegend($('pheromone-legend'));
    drawTerrainLegend($('terrain-legend'));
    this.invalidate();
  }

  /** The cell under the pointer or the keyboard cursor, in words: its coordinates and what it is. */
  showCell(name, x, y, note = '') {
    const w = this.world;
    const [sx, sy] = w.start();
    const [gx, gy] = w.goal();
    const i = y * w.width() + x;
    const costs = w.costs();
    const cost = costs && costs[i] > 1 ? `, terrain of cost ${costs[i]} (a step into it costs ${costs[i]} times its length)` : '';
    const what = (x === sx && y === sy ? 'the start S' : x === gx && y === gy ? 'the goal G' : w.cells()[i] ? 'a wall' : 'free') + cost;
    $('cell-info').textContent = `${name === 'aco' ? 'Classic ACO' : 'JPIACO'} board, cell (${x}, ${y}): ${what}. x runs 0 to ${w.width() - 1} left to right, y 0 to ${w.height() - 1} top to bottom.${note ? ` ${note}` : ''}`;
  }

  /** The size fields show the map loaded (they are also the size of the next generated one). */
  showMapSize() {
    $('map-w').value = String(this.world.width());
    $('map-h').value = String(this.world.height());
  }

  /** The exact search's line in the status. */
  showJpsStatus() {
    const r = this.world.jps;
    if (!r) return;
    if (!r.found) this.setStatus(`${exactName(r)} (exact): no path from S to G.`);
    else this.setStatus(`Press Play to run both colonies. The dashed path is the optimum by ${exactName(r)} (exact): optimal length ${r.length.toFixed(4)}, fewest turns ${this.world.fewestTurns} (${r.jumpPoints.length} jump points, ${r.expanded} cells expanded).`);
  }

  // The unreachable and paused alerts follow the exact search: raised once per search that
  // finds no path (so a dismissed one stays dismissed), cleared by one that finds a path.
  showReach() {
    const r = this.world.jps;
    if (!r) return;
    if (r.found) {
      this.alerts.clear('unreachable');
      this.alerts.clear('paused');
    } else if (r !== this.reachFor) {
      this.alerts.raise('unreachable', UNREACHABLE);
    }
    this.reachFor = r;
  }

  /** A run that cannot start: no path (world.reset says it in full) or another error. */
  cannotRun(e) {
    if (this.world.jps && !this.world.jps.found) {
      this.reachFor = this.world.jps;
      this.alerts.raise('unreachable', e.message);
    } else {
      this.alerts.raise('error', e.message);
    }
  }

  /** Each board's title names the colony it runs (in a lesson's first step both run the classic one). */
  showBoardTitles() {
    this.world.boardTitles().forEach((t, i) => {
      const el = $(`board-title-${this.world.names[i]}`);
      if (el && el.textContent !== t) el.textContent = t;
    });
  }

  showStats() {
    this.showReach();
    this.showBoardTitles();
    const world = this.world;
    const opt = world.optimal();
    $('optimal-length').textContent = opt == null ? '-' : opt.toFixed(4);
    $('fewest-turns').textContent = opt == null || world.fewestTurns == null ? '-' : String(world.fewestTurns);
    const r = world.jps;
    $('jps-info').textContent = r && r.found ? `(the ${exactName(r)} path has ${r.turns} turns; ${r.expanded} cells expanded)` : '';
    const recovery = world.recovery;
    for (const name of world.names) {
      const s = world.last[name];
      $(`iteration-${name}`).textContent = String(s ? s.iteration : 0);
      $(`best-length-${name}`).textContent = s && s.bestLength != null ? s.bestLength.toFixed(4) : '-';
      const rec = recovery[name];
      $(`recovery-${name}`).textContent = rec == null ? '-' : (rec === RECOVERY_PENDING ? 'not yet' : plural(rec, 'iteration'));
      const sm = world.smoothed[name];
      $(`smoothed-length-${name}`).textContent = sm ? sm.length.toFixed(4) : '-';
      $(`turns-${name}`).textContent = s && s.bestTurns != null ? String(s.bestTurns) : '-';
      $(`angles-${name}`).textContent = s && s.bestTurns != null ? `${s.bestTotalTurnDeg}° / ${s.bestMaxTurnDeg}°` : '-';
      $(`stabilized-${name}`).textContent = s && s.stabilizedAt != null ? String(s.stabilizedAt) : '-';
      $(`ants-${name}`).textContent = s ? `${s.arrived} / ${s.lost}` : '-';
      const ms = world.msPerIteration(name);
      $(`ms-${name}`).textContent = ms == null ? '-' : `${ms.toFixed(2)} ms`;
    }
  }

  /**
   * Draws the boards that changed, the explained ant over its board (when `explain` is
   * open), and the chart; with `maxBoards`, at most that many boards now, the rest (and the
   * chart) at the next calls.
   */
  draw(explain, maxBoards = Infinity) {
    const t0 = performance.now();
    if (!this.partial) this.cycleMs = 0;
    const world = this.world;
    const l = this.layers();
    const due = world.names.filter((name) => this.all || this.boardsDue.has(name) || (explain.open && explain.board === name));
    const now = due.slice(0, maxBoards);
    if (now.includes('aco')) this.boards.aco.draw(world.views.aco, { ...l, jps: false }, null, world.smoothed.aco);
    if (now.includes('jpiaco')) this.boards.jpiaco.draw(world.views.jpiaco, l, l.jps ? world.jps : null, world.smoothed.jpiaco || world.jpsSmoothed);
    if (explain.open && now.includes(explain.board)) explain.overlay(this.boards[explain.board]);
    if (now.length < due.length) {
      // The other boards at the next frame.
      this.all = false;
      this.boardsDue = new Set(due.slice(maxBoards));
      this.partial = true;
      this.drawMs = performance.now() - t0;
      this.cycleMs += this.drawMs;
      return;
    }
    this.partial = false;
    const terrain = world.costs() != null;
    if ($('legend-terrain').hidden === terrain) $('legend-terrain').hidden = !terrain;
    this.chart.yLabel = terrain ? Y_LABEL.terrain : Y_LABEL.plain;
    this.chart.previous = world.previous;
    if (this.chartControls) this.chartControls();
    this.chart.draw(world.history, world.optimal(), world.iterations(), world.edits, world.optimumPoints);
    this.drawMs = performance.now() - t0;
    this.cycleMs += this.drawMs;
    this.dirty = false;
    this.all = false;
    this.boardsDue.clear();
  }
}
