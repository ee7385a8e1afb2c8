// The page's colonies off its thread: one module worker per board of the comparison
// (colony-worker.js), each a planner of that board alone on a copy of the page's map. The
// boards run in step: each runs up to the iteration the page grants (`grant`), and the
// page hands a change of map to both at the same iteration, once both stand at their
// target (`settled`), so the run is the comparison's bit for bit (Rust's
// `Boards::OfComparison`, tests/report.rs). What a frame draws comes back as copies
// transferred with each progress message; the page never waits on a worker.

import { isOnePage, wasmFiles } from './assets.js';

/**
 * How often at most a worker posts a run under way, in ms: with a core to spare beside the
 * workers 30 (a draw each frame or two); else 100, as often as the page then draws (each
 * post copies the board's pheromone and ant paths, garbage the page's thread collects).
 */
const POST_EVERY_MS = { spare: 30, none: 100 };

/** Whether the machine has a core beside `workers` workers and the page's thread. */
export const spareCore = (workers) => (navigator.hardwareConcurrency || 1) > workers + 1;

const NO_CELLS = new Uint32Array(0);
const NO_PHEROMONE = new Float32Array(0);

/**
 * Why the colonies cannot run in workers here, or null when they can: no Worker, the
 * one-file page (its policy starts none), or `?workers=0` in the page's address (the
 * same-thread stepping, for a comparison or a test).
 */
export function noWorkersReason() {
  if (typeof Worker !== 'function') return 'this browser has no Web Workers';
  if (isOnePage()) return 'the one-file page starts no worker';
  if (new URLSearchParams(location.search).get('workers') === '0') return 'the address asks for it (workers=0)';
  return null;
}

/** What one board last posted, for drawing and the stats. */
function freshBoard() {
  return {
    iteration: 0, settled: false, seq: 0, pheromone: NO_PHEROMONE, best: NO_CELLS, seeds: NO_CELLS,
    ants: { cells: NO_CELLS, offsets: new Uint32Array([0]), arrived: new Uint8Array(0) },
    smoothed: null, recovery: null,
  };
}

export class Threads {
  /**
   * Workers for boards `names`: of the comparison, or (`kind` "variant") switch presets of
   * the variants view. `onProgress(name, msg)`: a board posted rows and views;
   * `onEdited(name, record)`: a board took a change; `onFail(message)`: a worker failed.
   */
  constructor(names, { onProgress, onEdited = () => {}, onFail, kind = 'comparison' }) {
    this.names = names;
    this.onProgress = onProgress;
    this.onEdited = onEdited;
    this.onFail = onFail;
    /** Why the workers stopped working (a load or a run failed), or null. */
    this.broken = null;
    this.epoch = 0;
    /** Whether a run is on in the workers. */
    this.on = false;
    /** The iteration every board may run to. */
    this.granted = 0;
    this.boards = Object.fromEntries(names.map((n) => [n, freshBoard()]));
    this.calls = new Map();
    this.nextCall = 1;
    /** How often at most a board under way posts: what the page knows of it is this old at most. */
    this.postEveryMs = POST_EVERY_MS[spareCore(names.length) ? 'spare' : 'none'];
    const files = wasmFiles();
    this.workers = Object.fromEntries(names.map((name) => {
      const w = new Worker(new URL('./colony-worker.js', import.meta.url), { type: 'module' });
      w.onmessage = (ev) => this.take(name, ev.data);
      w.onerror = (ev) => this.fail(`the worker of board ${name} failed: ${ev.message || 'it could not start'}`);
      w.postMessage({ type: 'init', ...files, board: name, kind, postEveryMs: this.postEveryMs });
      return [name, w];
    }));
  }

  post(msg) {
    for (const n of this.names) this.workers[n].postMessage(msg);
  }

  /** A fresh run of every board on the state `link` describes (the page's share link). */
  start(link) {
    this.stop();
    this.epoch += 1;
    this.on = true;
    this.granted = 0;
    this.holding = false;
    this.seq = 0;
    this.boards = Object.fromEntries(this.names.map((n) => [n, freshBoard()]));
    this.post({ type: 'start', epoch: this.epoch, link });
  }

  /**
   * A run opened from a report goes on here: each board's worker takes its part of the
   * report (`parts`, in board order) and runs it again to iteration `at`. Until a board
   * has, it shows what `views` (the page's replay of the same run) show.
   */
  resume(parts, at, views) {
    this.stop();
    this.epoch += 1;
    this.on = true;
    this.granted = at;
    this.holding = false;
    this.seq = 0;
    this.boards = Object.fromEntries(this.names.map((n) => {
      const v = views[n];
      const ants = v.antPaths();
      return [n, {
        ...freshBoard(), iteration: at, pheromone: v.pheromone().slice(), best: v.bestPath().slice(), seeds: v.seedCells().slice(),
        ants: { cells: ants.cells.slice(), offsets: ants.offsets.slice(), arrived: ants.arrived.slice() },
      }];
    }));
    this.names.forEach((n, k) => this.workers[n].postMessage({ type: 'resume', epoch: this.epoch, report: parts[k] }));
  }

  /** The run is gone: the workers drop it, calls waiting on it are refused. */
  stop() {
    if (!this.on) return;
    this.on = false;
    this.epoch += 1;
    this.post({ type: 'stop' });
    for (const [, c] of this.calls) c.reject(new Error('the run the question was about is gone'));
    this.calls.clear();
  }

  /** Lets every board run up to iteration `target` (a target is never lowered). */
  grant(target) {
    if (!this.on || target <= this.granted) return;
    this.granted = target;
    this.post({ type: 'target', epoch: this.epoch, seq: this.nextSeq(), target });
  }

  /**
   * A new word to the boards (a target, a hold, a change): a board's progress says where it
   * stands after it only once it carries this seq (one posted before says where it stood).
   */
  nextSeq() {
    this.seq += 1;
    return this.seq;
  }

  /** The iteration every board has run. */
  iteration() {
    return Math.min(...this.names.map((n) => this.boards[n].iteration));
  }

  /** Whether every board stands at the granted iteration, no ant under way. */
  settled() {
    return this.standing() && this.names.every((n) => this.boards[n].iteration === this.granted);
  }

  /** Asks every board to stand still at the iteration it has run (`standing` says when all do). */
  hold() {
    if (this.holding) return;
    this.holding = true;
    this.post({ type: 'hold', epoch: this.epoch, seq: this.nextSeq() });
  }

  /** Whether every board stands still after the page's last word, each at the iteration it has run. */
  standing() {
    return this.on && this.names.every((n) => this.boards[n].settled && this.boards[n].seq === this.seq);
  }

  /** The most iterations a board has run. */
  furthest() {
    return Math.max(...this.names.map((n) => this.boards[n].iteration));
  }

  /**
   * Hands the page's maps to every board, each taken once iteration `at` has run: the
   * boards behind run up to it first. Only when every board stands still, none past `at`.
   */
  place(at, maps) {
    this.holding = false;
    this.granted = at;
    // The changes first: a board standing at `at` takes them before it says it stands there.
    // Only the target counts as the word: a board's progress says where it stands once it has it.
    for (const map of maps) this.post({ type: 'edit', epoch: this.epoch, at, ...map });
    this.post({ type: 'target', epoch: this.epoch, seq: this.nextSeq(), target: at });
  }

  /** Board `name`'s planner answers `method(...args)` once it stands at its target (explain, the run report). */
  call(name, method, args = []) {
    if (!this.on) return Promise.reject(new Error('no run in the workers'));
    const id = this.nextCall++;
    return new Promise((resolve, reject) => {
      this.calls.set(id, { resolve, reject });
      this.workers[name].postMessage({ type: 'call', epoch: this.epoch, id, method, args });
    });
  }

  take(name, msg) {
    if (msg.type === 'reply') {
      const c = this.calls.get(msg.id);
      if (!c) return;
      this.calls.delete(msg.id);
      if (msg.error === undefined) c.resolve(msg.value);
      else c.reject(Object.assign(new Error(msg.error), { kind: msg.kind }));
      return;
    }
    if (msg.type === 'ready' || msg.epoch !== this.epoch || !this.on) return;
    const b = this.boards[name];
    if (msg.type === 'progress') {
      b.iteration = msg.iteration;
      b.settled = msg.settled;
      b.seq = msg.seq;
      b.pheromone = msg.pheromone;
      b.ants = msg.ants;
      if (msg.best) {
        b.best = msg.best;
        b.smoothed = msg.smoothed;
      }
      if (msg.seeds) b.seeds = msg.seeds;
      b.recovery = msg.recovery;
      this.onProgress(name, msg);
    } else if (msg.type === 'edited') {
      this.onEdited(name, msg.record);
    } else if (msg.type === 'error') {
      this.fail(`board ${name}: ${msg.message}`);
    }
  }

  /** Ends the workers (a variants view run with other variants). */
  terminate() {
    this.stop();
    for (const n of this.names) this.workers[n].terminate();
  }

  fail(message) {
    if (!this.broken) this.broken = message;
    this.stop();
    this.onFail(message);
  }
}
