// Variants side by side: up to four switch presets, and the page's current settings as a
// variant of their own ("custom", named by how they differ from the defaults), run together
// on a copy of the page's map, endpoints and parameters, from the same seed, each on a
// small board of its own (each variant stepped in a worker of its own where the page can
// start workers, threads.js, else on the page's thread), their best lengths as curves on one
// chart, and the paper's Table 2 for them (means over seeds 1..N) computed in a worker
// (table2-worker.js) so the page stays responsive. Which variant runs with which parameters is Rust's (`setVariants`,
// `colony::preset_variants`); this module steps, draws and lists.

import { Board } from './render.js';
import { Chart, Y_LABEL } from './chart.js';
import { BoardView, ThreadBoardView } from './world.js';
import { Threads, noWorkersReason, spareCore } from './threads.js';
import { STEP_BUDGET_MS } from './controller.js';
import { $, fmt, plural } from './view.js';
import { offThread, table2Worker } from './table2.js';
import { wasmFiles } from './assets.js';

/** The variant that is the page's current settings (Rust's `colony::CUSTOM`). */
const CUSTOM = 'custom';

/**
 * With the variants in workers, a whole draw (every board, one a frame, then the chart) is
 * begun at most every this many ms (30 a second with a core to spare beside the workers,
 * else ten), and no sooner than this many times what the last took:
 * the page's thread keeps its frames and leaves the cores to the workers.
 */
const THREADED_DRAW_MS = { spare: 33, none: 100 };
const DRAW_COST_FACTOR = 4;

/** Tallest a variant's board is drawn, in CSS pixels. */
const BOARD_MAX_PX = 240;
/** Seeds per row of Table 2 unless the field says otherwise. */
export const TABLE_SEEDS = 5;

export class Variants {
  constructor({ world, wasm, layers, pauseMain }) {
    this.world = world;
    this.wasm = wasm;
    this.layers = layers;
    this.pauseMain = pauseMain;
    this.presets = Array.from(wasm.Planner.switchPresets());
    /** A variant's name on its board, its curve and its row: a preset's short name, the custom one's by Rust (`describeParams`). */
    this.label = Object.fromEntries(this.presets.map((p) => [p.name, p.short]));
    /** The planner of the run shown (null before the first). */
    this.planner = null;
    this.running = false;
    this.names = [];
    this.boards = {};
    this.history = {};
    /** The last Table 2, as `compareBoards` returned it (parsed), or null. */
    this.table = null;
    this.worker = null;
    this.tableId = 0;
    this.chart = null;
    /** The last frame's time stepping and drawing, in ms (the page benchmark reads them). */
    this.stepMs = 0;
    this.drawMs = 0;
    this.scheduled = false;
    /** The variants' workers (one per variant of the run shown), or null on the page's thread. */
    this.threads = null;
    /** Why the variants step on the page's thread, or null while they have workers. */
    this.sameThreadReason = noWorkersReason();
    /** A worker posted something not drawn yet. */
    this.dirty = false;
    this.frame = this.frame.bind(this);
    this.buildChoice();
  }

  /** One checkbox per switch preset (from Rust), all on; then the page's current settings, off. */
  buildChoice() {
    const box = $('variant-choice');
    const add = (name, text, title, checked) => {
      const label = document.createElement('label');
      const input = document.createElement('input');
      input.type = 'checkbox';
      input.value = name;
      input.checked = checked;
      input.dataset.testid = `variant-${name}`;
      label.title = title;
      const words = document.createElement('span');
      words.textContent = text;
      label.append(input, ' ', words);
      box.append(label);
      return words;
    };
    for (const p of this.presets) add(p.name, p.short, p.label, true);
    this.customText = add(CUSTOM, '', 'The switches and parameters set on this page now, as a variant beside the presets', false);
    this.customText.dataset.testid = 'variant-custom-label';
    this.nameCustom();
    this.world.onParams(() => this.nameCustom());
  }

  /** The custom variant's name: the page's parameters by how they differ from the defaults. */
  nameCustom() {
    this.label[CUSTOM] = this.wasm.Planner.describeParams(this.world.params());
    this.customText.textContent = `Current settings: ${this.label[CUSTOM]}`;
  }

  /** The variants ticked, in Rust's order (presets, then custom). */
  chosen() {
    return Array.from($('variant-choice').querySelectorAll('input:checked'), (i) => i.value);
  }

  seeds() {
    const n = Number($('variant-seeds').value);
    return Number.isInteger(n) && n >= 1 && n <= 20 ? n : null;
  }

  status(text, kind = 'info') {
    const el = $('variants-status');
    el.textContent = text;
    el.className = kind;
  }

  /** A fresh run of the ticked presets on the page's map, endpoints and parameters. */
  start() {
    this.nameCustom();
    const names = this.chosen();
    if (!names.length) {
      this.status('Tick at least one variant to run.', 'error');
      return false;
    }
    const p = new this.wasm.Planner(1, 1);
    try {
      p.loadLink(this.world.planner.toLink());
      p.setVariants(names);
      p.reset();
    } catch (e) {
      p.free();
      this.status(`Cannot run the variants: ${e.message}`, 'error');
      return false;
    }
    this.stop();
    if (this.planner) this.planner.free();
    this.planner = p;
    this.names = Array.from(p.boards());
    this.jps = p.jps();
    this.startThreads();
    this.history = Object.fromEntries(this.names.map((n) => [n, { n: 0, points: [] }]));
    // Running first: the boards and the chart take room (and are sized) from then on.
    this.running = true;
    $('variants').dataset.state = 'running';
    this.buildBoards();
    this.chart = new Chart($('variants-chart'), this.names.map((n) => [n, this.label[n]]));
    if (this.pauseMain) this.pauseMain();
    this.status(`${plural(this.names.length, 'variant')} running on a copy of the map (${p.width}x${p.height}), seed ${p.params().seed}.`);
    this.draw();
    this.schedule();
    return true;
  }

  /**
   * Workers for the variants of this run (those of the last run kept when the same), each
   * started on the page's map; the page's copy then holds the map alone. False (and the
   * run steps on the page's thread) where no worker can start.
   */
  startThreads() {
    if (this.sameThreadReason) return false;
    const same = this.threads && this.threads.names.join() === this.names.join() && !this.threads.broken;
    if (!same) {
      if (this.threads) this.threads.terminate();
      try {
        this.threads = new Threads(this.names, {
          kind: 'variant',
          onProgress: (name, msg) => this.tookProgress(name, msg),
          onFail: (message) => this.threadsFailed(message),
        });
      } catch (e) {
        this.threads = null;
        this.sameThreadReason = `the workers could not start (${e.message})`;
        return false;
      }
    }
    this.planner.endRun();
    this.queue = [];
    this.threads.start(this.planner.toLink());
    this.threads.grant(this.planner.params().iterations);
    return true;
  }

  /** Whether this run's variants step in workers. */
  get threaded() { return !!(this.threads && this.threads.on); }

  /** The iteration every variant has run. */
  iteration() { return this.threaded ? this.threads.iteration() : (this.planner ? this.planner.iteration : 0); }

  tookProgress(name, msg) {
    for (const s of msg.rows) this.record(name, s);
    this.dirty = true;
  }

  threadsFailed(message) {
    this.sameThreadReason = `the workers failed (${message})`;
    this.stop();
    this.status(`The variants stopped: ${message}. Run them again: they run on the page's thread.`, 'error');
  }

  /** The next frame of the run, once: a run started again before that frame has one loop. */
  schedule() {
    if (this.scheduled) return;
    this.scheduled = true;
    requestAnimationFrame(this.frame);
  }

  stop() {
    if (!this.running) return;
    this.running = false;
    if (this.threads) this.threads.stop();
    $('variants').dataset.state = 'stopped';
  }

  /** A figure per board, sized to the grid's columns. */
  buildBoards() {
    const grid = $('variant-boards');
    grid.replaceChildren();
    this.boards = {};
    for (const name of this.names) {
      const fig = document.createElement('figure');
      fig.className = 'board variant-board';
      const cap = document.createElement('figcaption');
      const title = document.createElement('span');
      title.textContent = this.label[name];
      const best = document.createElement('span');
      best.className = 'muted';
      best.dataset.testid = `variant-best-${name}`;
      cap.append(title, best);
      const canvas = document.createElement('canvas');
      canvas.dataset.testid = `variant-board-${name}`;
      canvas.setAttribute('role', 'img');
      canvas.setAttribute('aria-label', `${this.label[name]} board`);
      fig.append(cap, canvas);
      grid.append(fig);
      const view = this.threaded ? new ThreadBoardView(this.planner, name, this.threads) : new BoardView(this.planner, name);
      this.boards[name] = { board: new Board(canvas), view, best, fig };
    }
    this.layout();
  }

  layout() {
    if (!this.planner) return;
    const { width: w, height: h } = this.planner;
    for (const { board, fig } of Object.values(this.boards)) {
      board.layout(w, h, Math.max(80, fig.clientWidth - 4), BOARD_MAX_PX);
    }
  }

  /** A frame of the run: the rounds that fit in the frame's step budget, then a draw. */
  frame() {
    this.scheduled = false;
    if (!this.running) return;
    if (this.threaded) {
      // The workers step; a frame draws what they posted, one board a frame, and never
      // waits on them.
      this.stepMs = 0;
      this.drawPart();
      if (this.iteration() >= this.planner.params().iterations) {
        // The run's end, drawn whole.
        this.queue = [];
        this.draw();
        this.finish();
      }
      if (this.running) this.schedule();
      return;
    }
    const t0 = performance.now();
    let changed = false;
    try {
      // The time left is read once per step (read twice it could fall below 0, refused).
      for (let rest = STEP_BUDGET_MS; this.running && rest > 0; rest = STEP_BUDGET_MS - (performance.now() - t0)) {
        const stats = this.planner.stepBoardsFor(rest);
        if (stats === null) break;
        changed = true;
        stats.forEach((s, k) => this.record(this.names[k], s));
        if (stats[0].iteration >= this.planner.params().iterations) this.finish();
      }
    } catch (e) {
      this.stop();
      this.status(`The variants stopped: ${e.message}`, 'error');
    }
    this.stepMs = performance.now() - t0;
    if (changed) this.draw();
    if (this.running) this.schedule();
  }

  record(name, s) {
    const h = this.history[name];
    h.n = s.iteration;
    const prev = h.points.length ? h.points[h.points.length - 1][1] : null;
    if (s.bestLength != null && s.bestLength !== prev) h.points.push([s.iteration, s.bestLength]);
    this.boards[name].best.textContent = `best ${fmt(s.bestLength)}`;
  }

  finish() {
    this.stop();
    $('variants').dataset.state = 'finished';
    const rows = this.names.map((n) => {
      const pts = this.history[n].points;
      return `${this.label[n]} ${fmt(pts.length ? pts[pts.length - 1][1] : null)}`;
    });
    this.status(`Finished ${plural(this.iteration(), 'iteration')}: ${rows.join(', ')}; optimal ${fmt(this.jps.length)}.`, 'ok');
  }

  /** One board of a whole draw under way, or the chart at its end; a new whole draw when one is due. */
  drawPart() {
    const now = performance.now();
    if (!this.queue || !this.queue.length) {
      const least = THREADED_DRAW_MS[spareCore(this.names.length) ? 'spare' : 'none'];
      if (!this.dirty || now - (this.lastDraw ?? -Infinity) < Math.max(least, (this.cycleMs || 0) * DRAW_COST_FACTOR)) return;
      this.dirty = false;
      this.lastDraw = now;
      this.cycleMs = 0;
      this.queue = [...this.names];
    }
    const t0 = performance.now();
    const name = this.queue.shift();
    const { board, view } = this.boards[name];
    board.draw(view, this.layers(), this.jps);
    if (!this.queue.length) this.drawChart();
    this.drawMs = performance.now() - t0;
    this.cycleMs += this.drawMs;
  }

  drawChart() {
    this.chart.yLabel = this.planner.costs() ? Y_LABEL.terrain : Y_LABEL.plain;
    this.chart.draw(this.history, this.jps.length, this.planner.params().iterations);
  }

  draw() {
    if (!this.planner) return;
    const t0 = performance.now();
    const layers = this.layers();
    for (const { board, view } of Object.values(this.boards)) board.draw(view, layers, this.jps);
    this.drawChart();
    this.drawMs = performance.now() - t0;
  }

  /**
   * Table 2 for the ticked presets on the page's map, in the worker; the rows replace the
   * table when they come. A new request drops the one under way.
   */
  computeTable() {
    this.nameCustom();
    const names = this.chosen();
    const seeds = this.seeds();
    if (!names.length || seeds === null) {
      this.status(!names.length ? 'Tick at least one variant for Table 2.' : 'Seeds for Table 2: a whole number from 1 to 20.', 'error');
      return;
    }
    let files;
    try {
      files = offThread() ? wasmFiles() : {};
    } catch (e) {
      this.status(`Table 2 cannot run: ${e.message}.`, 'error');
      return;
    }
    if (this.worker) this.worker.terminate();
    this.worker = table2Worker(this.wasm);
    const id = ++this.tableId;
    const table = $('variants-table2');
    table.dataset.state = 'computing';
    this.worker.onmessage = (ev) => {
      if (ev.data.id !== this.tableId) return;
      if (ev.data.error) {
        table.dataset.state = 'failed';
        this.status(`Table 2 failed: ${ev.data.error}`, 'error');
        return;
      }
      this.table = JSON.parse(ev.data.json);
      this.showTable();
      table.dataset.state = 'done';
      this.status(`Table 2: ${plural(this.table.seeds, 'seed')} per row, ${plural(this.table.iterations, 'iteration')} each.`, 'ok');
    };
    this.worker.onerror = (ev) => {
      table.dataset.state = 'failed';
      this.status(`Table 2 failed: ${ev.message || 'the worker did not start'}`, 'error');
    };
    this.worker.postMessage({ id, ...files, link: this.world.planner.toLink(), names, seeds });
    this.status(`Computing Table 2 (${plural(names.length, 'variant')}, ${plural(seeds, 'seed')} each) ${offThread() ? 'in the background' : 'on this page (the one-file page starts no worker; the page waits for it)'}…`);
  }

  showTable() {
    const t = this.table;
    const body = $('variants-table2-rows');
    const heads = Array.from($('variants-table2').querySelectorAll('thead th'), (th) => th.textContent);
    body.replaceChildren();
    for (const r of t.rows) {
      const tr = document.createElement('tr');
      const cells = [
        this.label[r.name] && r.name !== CUSTOM ? this.label[r.name] : r.label,
        fmt(r.mean_best),
        r.ratio == null ? '-' : `${r.ratio.toFixed(3)} x`,
        fmt(r.mean_turns, 1),
        fmt(r.mean_stabilized, 1),
        r.final_arrival_rate == null ? '-' : `${Math.round(r.final_arrival_rate * 100)}%`,
        `${r.runs_found} / ${r.runs}`,
      ];
      cells.forEach((c, k) => {
        const td = document.createElement(k ? 'td' : 'th');
        if (!k) td.scope = 'row';
        // A narrow screen shows each row as a card, each cell under its column's name.
        td.dataset.label = heads[k];
        td.textContent = c;
        tr.append(td);
      });
      body.append(tr);
    }
    $('variants-table2-optimum').textContent = `optimal length L ${fmt(t.optimal)}, fewest turns T ${t.optimal_turns}, rule ${t.rule}`;
  }
}
