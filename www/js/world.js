// The page's one session: a wasm `Planner.comparison` that holds the map, the endpoints, the
// parameters and the exact search (which board runs which colony is Rust's rule,
// `experiment::comparison`). The colonies step in a worker each where the page can start
// workers (threads.js; the run is the same), else in this planner on the page's thread.
// This module keeps what the page shows over time: the curves, the timings, the smoothed
// paths.

import { Threads, noWorkersReason } from './threads.js';
import { restoreMap } from './restore.js';

/** Recovery not reached yet since the last edit. */
export const RECOVERY_PENDING = 'pending';
/** The boards as the chart's legend names them. */
const BOARD_LABELS = Object.freeze({ aco: 'classic ACO', jpiaco: 'JPIACO' });
/** Iterations averaged for "time per iteration". */
const TIMING_WINDOW = 20;

/**
 * One board's views for drawing (`Board.draw`): the session's map and endpoints, this
 * board's pheromone, paths and seed cells.
 */
export class BoardView {
  constructor(planner, name) {
    this.planner = planner;
    this.name = name;
  }
  cells() { return this.planner.cells(); }
  /** The costs the board draws: the robot's (the painted terrain, with nav2's margin when set). */
  costs() { return this.planner.planningCosts(); }
  start() { return this.planner.start(); }
  goal() { return this.planner.goal(); }
  pheromone() { return this.planner.pheromone(this.name); }
  bestPath() { return this.planner.bestPath(this.name); }
  antPaths() { return this.planner.antPaths(this.name); }
  seedCells() { return this.planner.seedCells(this.name); }
  params() { return this.planner.boardParams(this.name); }
  /**
   * A view of the cells the robot cannot stand on (1 each), or null for a point robot. The
   * planner keeps them in step with every painted cell, so reading it allocates nothing.
   */
  closedCells() { return this.planner.params().robotRadius > 0 ? this.planner.closedCells() : null; }
}

/**
 * One board's views while its colony runs in a worker: the map and endpoints from the
 * page's planner, the colony's from what its worker last posted (threads.js).
 */
export class ThreadBoardView extends BoardView {
  constructor(planner, name, threads) {
    super(planner, name);
    this.threads = threads;
  }
  get posted() { return this.threads.boards[this.name]; }
  pheromone() { return this.posted.pheromone; }
  bestPath() { return this.posted.best; }
  antPaths() { return this.posted.ants; }
  seedCells() { return this.posted.seeds; }
}

export class World {
  #switches;
  #schema;

  constructor(wasm) {
    this.wasm = wasm;
    this.planner = wasm.Planner.comparison(20, 20);
    this.#switches = Object.freeze(Array.from(wasm.Planner.switches()));
    this.#schema = Object.freeze(Array.from(wasm.Planner.paramSchema()));
    /** The boards' names from Rust, in order: `aco` (classic) and `jpiaco`. */
    this.names = Array.from(this.planner.boards());
    /** A drawing view per board, by name. */
    this.localViews = Object.freeze(Object.fromEntries(this.names.map((n) => [n, new BoardView(this.planner, n)])));
    this.views = this.localViews;
    /** Why the colonies step on the page's thread, or null while they have workers. */
    this.sameThreadReason = noWorkersReason();
    this.threads = null;
    if (!this.sameThreadReason) {
      try {
        this.threads = new Threads(this.names, {
          onProgress: (name, msg) => this.tookProgress(name, msg),
          onEdited: () => {},
          onFail: (message) => this.threadsFailed(message),
        });
        this.threadViews = Object.freeze(Object.fromEntries(this.names.map((n) => [n, new ThreadBoardView(this.planner, n, this.threads)])));
      } catch (e) {
        this.sameThreadReason = `the workers could not start (${e.message})`;
      }
    }
    /** Whether the current run steps in the workers. */
    this.threaded = false;
    /** Called when a worker posted something new (the page draws and shows the stats). */
    this.onThreadProgress = null;
    /** Called with a message when the workers failed. */
    this.onThreadFail = null;
    /** The map, endpoints and terrain the workers' colonies run on (a change is handed on when it differs). */
    this.sentMap = null;
    /** Changes of map waiting for both boards to stand at their target (`pump`), in order. */
    this.editQueue = [];
    /** The iteration the page has asked the workers to run to (`grant`). */
    this.wanted = 0;
    /** Questions to the workers under way (`held`): they are let run no further meanwhile. */
    this.holds = 0;
    this.paramsListeners = [];
    /** The run before the current one (`clearRun`), for the chart: null until there is one. */
    this.previous = null;
    this.clearRun();
  }

  /** The switches that make JPIACO of the classic colony, from Rust (`params::SWITCHES`). */
  get switches() { return this.#switches; }

  /**
   * Every parameter from Rust's one table (`params::PARAMS`, through `Planner.paramSchema()`):
   * name, label, group, kind, range or choices, default, meaning.
   */
  get schema() { return this.#schema; }

  /** A record per board name. */
  perBoard(f) {
    return Object.fromEntries(this.names.map((n) => [n, f(n)]));
  }

  /**
   * Forgets the run: history, last stats, JPS result. The history of a colony is the
   * iterations run (`n`) and the points where its best length changed (`points`, pairs of
   * iteration and length): a run left going for hours stays small.
   */
  clearRun() {
    // A run that got anywhere becomes the previous run, which the chart keeps, faded.
    if (this.history && this.names.some((n) => this.history[n].n > 0) && this.runParams) {
      this.previous = { history: this.history, optimumPoints: this.optimumPoints, params: this.runParams, gen: this.runGen };
    }
    if (this.threaded) {
      this.threads.stop();
      this.threaded = false;
      this.views = this.localViews;
      this.editQueue = [];
    }
    this.history = this.perBoard(() => ({ n: 0, points: [] }));
    this.last = this.perBoard(() => null);
    this.times = this.perBoard(() => []);
    this.jps = null;
    /** The optimum over the run: [iteration, length] from that iteration on. */
    this.optimumPoints = [];
    /** Iterations at which the map changed during this run. */
    this.edits = [];
    /** The any-angle smoothed best path of each colony (`smoothPath`), kept from its last improvement. */
    this.smoothed = this.perBoard(() => null);
    this.jpsSmoothed = null;
    this.labelPrevious();
  }

  /**
   * The run is over for good (the map changed with no run going on, or after its last
   * iteration): Rust drops the colonies too, so the boards show the map alone and no best
   * path, pheromone or recovery of the old run is drawn over the changed map.
   */
  endRun() {
    this.planner.endRun();
    this.clearRun();
  }

  /**
   * Each board's parameters now and the map's generation: what the run about to start
   * runs with, kept so that its curves, once they are the previous run's, say what changed.
   */
  markRun() {
    this.runParams = this.perBoard((n) => this.planner.boardParams(n));
    this.runGen = this.mapGeneration || 0;
  }

  /**
   * Names the previous run's curves by what changed since, per board, in Rust's words
   * (`Planner.describeChange`): "JPIACO, before JPS seeding off"; "classic ACO, previous
   * run" when its colony did not change.
   */
  labelPrevious() {
    const prev = this.previous;
    if (!prev) return;
    const another = prev.gen !== (this.mapGeneration || 0);
    prev.series = this.names.map((n) => {
      const changed = [this.wasm.Planner.describeChange(prev.params[n], this.planner.boardParams(n))];
      if (another) changed.push('another map');
      const what = changed.filter(Boolean).join(', ');
      return [n, `${BOARD_LABELS[n] || n}, ${what ? `before ${what}` : 'previous run'}`];
    });
  }

  /** Forgets the previous run (the chart's Clear). */
  clearPrevious() { this.previous = null; }

  width() { return this.planner.width; }
  height() { return this.planner.height; }
  start() { return Array.from(this.planner.start()); }
  goal() { return Array.from(this.planner.goal()); }
  cells() { return this.planner.cells(); }
  /** Each cell's traversal cost (a view), or null on a map without costs. */
  costs() { return this.planner.costs(); }
  iteration() { return this.threaded ? this.threads.iteration() : this.planner.iteration; }
  iterations() { return this.planner.params().iterations; }

  /**
   * Per board: iterations from the last edit until its best was within 1% of the new
   * optimum (Rust's record), `RECOVERY_PENDING` while not yet, `null` with no edit.
   */
  get recovery() {
    if (this.threaded) {
      return this.perBoard((n) => {
        if (!this.edits.length) return null;
        const k = this.threads.boards[n].recovery;
        return k == null ? RECOVERY_PENDING : k;
      });
    }
    const all = this.planner.hasColony ? this.planner.edits() : [];
    const last = all[all.length - 1];
    return this.perBoard((n) => {
      if (!last) return null;
      const k = last.recovery[this.names.indexOf(n)];
      return k == null ? RECOVERY_PENDING : k;
    });
  }

  /** A change of map that drops the run (history, stats); undo snapshots no longer apply. */
  replaced(r) {
    this.mapGeneration = (this.mapGeneration || 0) + 1;
    this.clearRun();
    // A link or a run report brings its own parameters.
    for (const f of this.paramsListeners) f();
    return r;
  }

  setCell(x, y, blocked) { return this.planner.setCell(x, y, blocked); }

  /** The map (walls and terrain) and endpoints, for undo and redo. */
  snapshot() {
    const costs = this.planner.costs();
    return { cells: Uint8Array.from(this.planner.cells()), costs: costs && Uint8Array.from(costs), start: this.start(), goal: this.goal(), gen: this.mapGeneration || 0 };
  }

  /** Brings the map and endpoints back to `snap` (same size) so a run keeps going (restore.js); returns the cells changed. */
  restore(snap) { return restoreMap(this.planner, snap); }

  /**
   * Hands the edits to the run now (Rust reruns the exact search once and records the
   * change): the chart gets the edit mark and the new optimum. Throws (kind `unreachable`)
   * when the goal is cut off; the run then waits, whole.
   */
  applyEdits() {
    const rec = this.threaded ? this.handEdits() : this.planner.applyEdits();
    if (rec) {
      this.edits.push(rec.iteration);
      this.optimumPoints.push([rec.iteration, rec.optimal]);
      // A best on the old map may be gone; its smoothed form comes back with the next best,
      // and a board whose best is gone shows none until it finds one.
      this.smoothed = this.perBoard(() => null);
      for (const name of this.names) {
        const s = this.last[name];
        if (s && s.bestLength != null && this.views[name].bestPath().length === 0) {
          this.last[name] = { ...s, bestLength: null, bestTurns: null, bestTotalTurnDeg: null, bestMaxTurnDeg: null };
        }
      }
    }
    return rec;
  }

  /** The map, endpoints and terrain now, as the workers take them (copies). */
  mapNow() {
    const costs = this.planner.costs();
    return { cells: Uint8Array.from(this.planner.cells()), costs: costs && Uint8Array.from(costs), start: this.start(), goal: this.goal() };
  }

  /**
   * `applyEdits` while the workers run: the change goes to both boards at one iteration,
   * where both stand still (at once when both stand at the iteration they were let run to,
   * else once both have stopped, at the further one: `pump`). Its record as far as the page
   * knows it: the iteration (`exact` when placed already, else the iteration run so far,
   * put right once placed) and the new optimum; null when the map is what the colonies
   * have. The caller has checked that the goal is reachable.
   */
  handEdits() {
    const now = this.mapNow();
    const same = (a, b) => (a == null ? b == null : b != null && a.length === b.length && a.every((v, i) => v === b[i]));
    const was = this.sentMap;
    if (same(now.cells, was.cells) && same(now.costs, was.costs) && same(now.start, was.start) && same(now.goal, was.goal)) return null;
    this.sentMap = now;
    // Where `applyEdits` puts the record's iteration and optimum: put right when placed.
    this.editQueue.push({ map: now, edit: this.edits.length, point: this.optimumPoints.length });
    this.pump();
    const placed = !this.editQueue.length;
    return { iteration: placed ? this.threads.granted : this.iteration(), optimal: this.jps.length, exact: placed };
  }

  /**
   * The workers' side of a frame: changes of map waiting are placed once both boards stand
   * still (asked to, `hold`, unless they stand at their target). Returns whether both
   * stand at the iteration asked for, nothing waiting.
   */
  pump() {
    if (!this.threaded) return true;
    if (this.editQueue.length) {
      const t = this.threads;
      const at = t.settled() ? t.granted : t.standing() ? t.furthest() : null;
      if (at === null) {
        t.hold();
        return false;
      }
      // Each change as the page made it, one after the other, as `applyEdits` takes them.
      t.place(at, this.editQueue.map((e) => e.map));
      for (const e of this.editQueue) {
        if (e.edit < this.edits.length) this.edits[e.edit] = at;
        if (e.point < this.optimumPoints.length) this.optimumPoints[e.point][0] = at;
      }
      this.editQueue = [];
      this.release();
      return false;
    }
    return this.threads.settled();
  }

  /**
   * Lets the workers run to iteration `target` (at most the run's last): at once, or once
   * a change of map waiting has been handed on and no question (`held`) is under way.
   */
  grant(target) {
    if (!this.threaded) return;
    this.wanted = Math.max(this.wanted, Math.min(target, this.iterations()));
    this.release();
  }

  release() {
    if (this.threaded && !this.editQueue.length && !this.holds) this.threads.grant(this.wanted);
  }

  /**
   * `f()`'s answer with the workers let run no further meanwhile: a question to both boards
   * (the run report) is answered with both at one iteration, even while the run plays.
   */
  async held(f) {
    this.holds += 1;
    try {
      return await f();
    } finally {
      this.holds -= 1;
      this.release();
    }
  }

  /** Whether a run is on (its colonies in the workers or in the page's planner). */
  hasRun() { return this.threaded || this.planner.hasColony; }

  /**
   * Whether the run stands still where the page asked: on the page's thread always; with
   * workers, once both boards stand at the iteration asked for, no change of map waiting.
   */
  settled() {
    return !this.threaded || (this.threads.settled() && !this.editQueue.length && this.wanted === this.threads.granted);
  }

  /** The iteration the workers may run to (the current one on the page's thread). */
  granted() { return this.threaded ? this.wanted : this.iteration(); }

  /** A board's worker posted: its iterations go into the history, its stats and views are the page's. */
  tookProgress(name, msg) {
    const times = this.times[name];
    for (const s of msg.rows) {
      times.push(s.ms);
      if (times.length > TIMING_WINDOW) times.shift();
      this.last[name] = s;
      this.record(name, s.iteration, s.bestLength);
    }
    if (msg.best) {
      this.smoothed[name] = msg.smoothed;
      // A best on the old map may be gone after a change: none is shown until one is found.
      const s = this.last[name];
      if (msg.best.length === 0 && s && s.bestLength != null) {
        this.last[name] = { ...s, bestLength: null, bestTurns: null, bestTotalTurnDeg: null, bestMaxTurnDeg: null };
      }
    }
    if (this.onThreadProgress) this.onThreadProgress(name);
  }

  /** The workers failed: the run is gone, and runs from now on step on the page's thread. */
  threadsFailed(message) {
    this.sameThreadReason = `the workers failed (${message})`;
    this.threaded = false;
    this.views = this.localViews;
    if (this.onThreadFail) this.onThreadFail(message);
  }

  /**
   * Board `board`'s planner answers `method(...args)`: in its worker (once it stands at its
   * target) or here. For the explain panel: `explainMove`, `explainAt`, `explainFormula`.
   */
  async colonyCall(board, method, ...args) {
    if (this.threaded) return this.held(() => this.threads.call(board, method, args));
    return this.planner[method](...args);
  }

  /**
   * Map preset `name` as Rust makes it (`loadPreset`: the same maps `jpiaco lesson check`
   * runs on); returns the walls carved to join S and G.
   */
  loadPreset(name, w, h, density, seed) { return this.replaced(this.planner.loadPreset(name, w, h, density, seed)); }
  loadText(text) { this.replaced(this.planner.loadMapText(text)); this.planner.resetEndpoints(); }
  /** A ROS map (the YAML's text, the PGM's bytes, "blocked" or "free"); returns the unknown cells. */
  loadRos(yaml, pgm, unknown) {
    const n = this.replaced(this.planner.loadRosMap(yaml, pgm, unknown));
    this.planner.resetEndpoints();
    return n;
  }
  /** A ROS map's resolution and origin, or null (any other map). */
  placement() { return this.planner.placement(); }
  /** `x, y, yaw` per cell of `path`, in metres and radians (null without a placement). */
  worldPoses(path) { return this.planner.worldPoses(path); }
  /** The map as a ROS map, `{yaml, pgm}`, the YAML naming `image`. */
  toRosMap(image) { return this.planner.toRosMap(image); }
  /**
   * The path the robot exports: the last board's best (JPIACO's) when a run found one,
   * else the exact optimum's; empty when there is neither.
   */
  robotPath() {
    const last = this.names[this.names.length - 1];
    const best = this.views && this.views[last] ? this.views[last].bestPath() : new Uint32Array(0);
    if (best.length > 0) return best;
    return this.jps && this.jps.found ? this.jps.path : new Uint32Array(0);
  }
  loadEmpty(w, h) { this.replaced(this.planner.loadEmpty(w, h)); this.planner.resetEndpoints(); }
  loadMaze(w, h, seed) { this.replaced(this.planner.loadMaze(w, h, seed)); this.planner.resetEndpoints(); }
  /**
   * A generated map that can cut S off from G: S and G go on the free cells nearest the
   * top-left and bottom-right corners (an empty map of the new size with its corners as
   * endpoints first, which the load keeps), then the planner carves the fewest walls that
   * join them. Returns the number of walls carved.
   */
  loadJoined(w, h, load) {
    this.planner.loadEmpty(w, h);
    this.planner.resetEndpoints();
    return this.replaced(load(this.planner));
  }
  loadRandom(w, h, density, seed) { return this.loadJoined(w, h, (p) => p.loadRandom(w, h, density, seed)); }
  loadBlocks(w, h, density, seed) { return this.loadJoined(w, h, (p) => p.loadBlocks(w, h, density, seed)); }
  loadRooms(w, h, seed) { return this.loadJoined(w, h, (p) => p.loadRooms(w, h, seed)); }
  loadMud(w, h, seed) { return this.loadJoined(w, h, (p) => p.loadMud(w, h, seed)); }
  loadRiver(w, h, seed) { return this.loadJoined(w, h, (p) => p.loadRiver(w, h, seed)); }
  // Painting and moving markers keep the run going (the colonies take the change at their
  // next step, or at `applyEdits`); the page clears its history itself when no run is on.
  paintLine(x0, y0, x1, y1, blocked) { return this.planner.paintLine(x0, y0, x1, y1, blocked); }
  paintCostLine(x0, y0, x1, y1, cost) { return this.planner.paintCostLine(x0, y0, x1, y1, cost); }
  setStart(x, y) { this.planner.setStart(x, y); }
  /** A change script's events before iteration `k` (a lesson's wall), taken like painting; returns how many. */
  takeEvents(script, k) { return this.planner.takeEvents(script, k); }
  setGoal(x, y) { this.planner.setGoal(x, y); }
  clear() { this.replaced(this.planner.clear()); }

  toLink() { return this.planner.toLink(); }
  toMapText(format) { return this.planner.toMapText(format); }
  loadLink(link) { this.replaced(this.planner.loadLink(link)); }

  /** Sets parameters by name (Rust gives the classic board every switch off). Throws, changing nothing, on a bad value. */
  setParams(obj) {
    this.planner.setParams(obj);
    this.clearRun();
    for (const f of this.paramsListeners) f();
  }

  /** Calls `f` after every change of the parameters (the variants view names the custom variant by them). */
  onParams(f) { this.paramsListeners.push(f); }

  params() { return this.planner.params(); }

  /** Each board's title: the colony it runs, by how it differs from the defaults (Rust's `describe`). */
  boardTitles() { return this.planner.boardTitles(); }

  /** Whether each claim of step `k` of lesson `text` held on the run just finished (Rust decides). */
  async lessonVerdicts(text, k) {
    if (!this.threaded) return this.planner.lessonVerdicts(text, k);
    return this.wasm.Planner.lessonVerdictsOf(text, k, await this.runReport());
  }

  /**
   * The optimum of the current map, by the session's exact search (Rust's `SESSION_EXACT`:
   * JPS+, kept up to date while the map is painted); also the reference line of the chart.
   */
  runJps() {
    this.jps = this.planner.exact();
    // T of "optimal length L, fewest turns T": the exact fewest-turn optimal path.
    this.fewestTurns = this.jps.found ? this.planner.fewestTurns().turns : null;
    this.jpsSmoothed = this.jps.found ? this.planner.smoothPath(this.jps.path) : null;
    return this.jps;
  }

  /**
   * The convergence curves as CSV: per iteration run, each colony's best length so far and
   * the optimum of the map it ran on (empty where there is none yet).
   */
  curveCsv() {
    const n = Math.max(...this.names.map((b) => this.history[b].n));
    const at = (points, k) => {
      let v = '';
      for (const [i, len] of points) if (i <= k) v = len;
      return v;
    };
    // An edit after iteration i applies from iteration i + 1.
    const optimum = (k) => {
      let v = '';
      for (const [i, len] of this.optimumPoints) if (i < k) v = len;
      return v;
    };
    const rows = [`iteration,${this.names.map((b) => `${b}_best`).join(',')},optimal`];
    for (let k = 1; k <= n; k++) rows.push(`${k},${this.names.map((b) => at(this.history[b].points, k)).join(',')},${optimum(k)}`);
    return rows.join('\n') + '\n';
  }

  optimal() { return this.jps && this.jps.found ? this.jps.length : null; }

  /** The current run as run-report JSON (Rust's `session::report`); throws without a run. */
  async runReport() {
    if (!this.threaded) return this.planner.runReport();
    // Each worker's report of its board, side by side (Rust's `RunReport::merge`).
    const parts = await this.held(() => Promise.all(this.names.map((n) => this.threads.call(n, 'runReport'))));
    return this.wasm.Planner.mergeReports(parts);
  }

  /**
   * Opens a run report: Rust reads it, runs it again from its first state and takes that
   * session's place (a bad report throws and changes nothing). The page's history, chart
   * and stats are then rebuilt from the report's iterations. Returns Rust's check
   * (`{iterations, events, reproduced, difference}`).
   */
  openReport(text) {
    const check = this.replaced(this.planner.openReport(text));
    this.markRun();
    const report = JSON.parse(text);
    report.iterations.forEach((row) => {
      row.boards.forEach((b, k) => this.record(this.names[k], row.iteration, b.bestLength));
    });
    this.optimumPoints = [[0, report.optimal], ...report.events.map((e) => [e.iteration, e.optimal])];
    this.edits = report.events.map((e) => e.iteration);
    const last = this.planner.lastStats();
    this.names.forEach((n, k) => {
      this.last[n] = last[k] || null;
      const best = this.planner.bestPath(n);
      this.smoothed[n] = best.length ? this.planner.smoothPath(best) : null;
    });
    this.runJps();
    if (this.threads && !this.sameThreadReason && report.boards.join() === this.names.join()) this.resumeInThreads(text);
    return check;
  }

  /**
   * The run just opened from report `text` goes on in the workers: each takes its board's
   * part (`Planner.reportPart`) and runs it again to where the report ends, as the page
   * did; the boards show the page's replay meanwhile (`Threads.resume`).
   */
  resumeInThreads(text) {
    const at = this.planner.iteration;
    this.sentMap = this.mapNow();
    this.wanted = at;
    this.threaded = true;
    this.views = this.threadViews;
    this.threads.resume(this.names.map((n) => this.wasm.Planner.reportPart(text, n)), at, this.localViews);
    this.planner.endRun();
  }

  /** A fresh run on both colonies. Throws a readable Error when it cannot start. */
  reset() {
    this.clearRun();
    const r = this.runJps();
    if (!r.found) {
      const [sx, sy] = this.start();
      const [gx, gy] = this.goal();
      throw new Error(`Goal unreachable: no path from start (${sx},${sy}) to goal (${gx},${gy}) under the ${this.params().rule} rule.`);
    }
    this.optimumPoints.push([0, r.length]);
    this.markRun();
    if (this.threads && !this.sameThreadReason) {
      // The page's planner holds no colony: the workers do.
      this.planner.endRun();
      this.sentMap = this.mapNow();
      this.wanted = 0;
      this.threaded = true;
      this.views = this.threadViews;
      this.threads.start(this.planner.toLink());
    } else {
      this.planner.reset();
    }
  }

  /**
   * One iteration of each colony (one call into Rust), or, given `budgetMs`, the ants of
   * that iteration walked for about that long: returns whether the iteration ended (a big
   * map's iteration then takes a few frames, each one short; the run is the same).
   */
  step(budgetMs) {
    const stats = budgetMs === undefined ? this.planner.stepBoards() : this.planner.stepBoardsFor(budgetMs);
    if (stats === null) return false;
    stats.forEach((s, k) => {
      const name = this.names[k];
      const times = this.times[name];
      times.push(s.ms);
      if (times.length > TIMING_WINDOW) times.shift();
      this.last[name] = s;
      // Smoothing walks the best path once: only when it changed.
      if (s.improved) this.smoothed[name] = this.planner.smoothPath(this.planner.bestPath(name));
      this.record(name, s.iteration, s.bestLength);
    });
    return true;
  }

  /** Some ants of the next iteration have walked (`step(budgetMs)`), and it has not ended. */
  roundUnderWay() { return this.threaded ? false : this.planner.roundUnderWay(); }

  /** Board `name` ran `iteration` with this best so far: a point where the best changed. */
  record(name, iteration, bestLength) {
    const h = this.history[name];
    h.n = iteration;
    const prev = h.points.length ? h.points[h.points.length - 1][1] : null;
    if (bestLength != null && bestLength !== prev) h.points.push([iteration, bestLength]);
  }

  msPerIteration(name) {
    const t = this.times[name];
    return t.length ? t.reduce((a, b) => a + b, 0) / t.length : null;
  }
}
