// Two planners in lockstep on one map: classic ACO and JPIACO. Every edit goes to both;
// the shared parameters go to both; the four improvements only to JPIACO.

/**
 * The switches that make JPIACO of the classic colony, from Rust (`params::SWITCHES`),
 * filled in when the first World is built: the classic board runs with all of them off.
 */
export let SWITCHES = [];
/**
 * Every parameter from Rust's one table (`params::PARAMS`, through `Planner.paramSchema()`):
 * name, label, group, kind, range or choices, default, meaning. Filled in with `SWITCHES`.
 */
export let SCHEMA = [];
/** Every switch off: the classic colony. */
const classicSwitches = () => Object.fromEntries(SWITCHES.map((k) => [k, false]));
/** A colony is back when its best is within this factor of the new optimum (as `jpiaco dynamic`). */
const RECOVERY_FACTOR = 1.01;
/** Recovery not reached yet since the last edit. */
export const RECOVERY_PENDING = 'pending';
/** Iterations averaged for "time per iteration". */
const TIMING_WINDOW = 20;

export class World {
  constructor(wasm) {
    this.wasm = wasm;
    this.jp = new wasm.Planner(20, 20);
    this.aco = new wasm.Planner(20, 20);
    SWITCHES = Array.from(wasm.Planner.switches());
    SCHEMA = Array.from(wasm.Planner.paramSchema());
    this.aco.setParams(classicSwitches());
    this.clearRun();
  }

  get planners() {
    return [this.aco, this.jp];
  }

  /**
   * Forgets the run: history, last stats, JPS result. The history of a colony is the
   * iterations run (`n`) and the points where its best length changed (`points`, pairs of
   * iteration and length): a run left going for hours stays small.
   */
  clearRun() {
    this.history = { aco: { n: 0, points: [] }, jp: { n: 0, points: [] } };
    this.last = { aco: null, jp: null };
    this.times = { aco: [], jp: [] };
    this.jps = null;
    /** The optimum over the run: [iteration, length] from that iteration on. */
    this.optimumPoints = [];
    /** Iterations at which the map changed during this run. */
    this.edits = [];
    /** Per colony: iterations from the last edit until its best was within 1% of the new optimum. */
    this.recovery = { aco: null, jp: null };
    /** The any-angle smoothed best path of each colony (`smoothPath`), kept from its last improvement. */
    this.smoothed = { aco: null, jp: null };
    this.jpsSmoothed = null;
  }

  width() { return this.jp.width; }
  height() { return this.jp.height; }
  start() { return Array.from(this.jp.start()); }
  goal() { return Array.from(this.jp.goal()); }
  iteration() { return this.last.jp ? this.last.jp.iteration : 0; }
  iterations() { return this.jp.params().iterations; }

  /** Runs `f` on JPIACO first (which validates and throws, changing nothing), then on ACO. */
  both(f) {
    const r = f(this.jp);
    f(this.aco);
    this.clearRun();
    // A new map: undo and redo snapshots of the old one no longer apply.
    this.mapGeneration = (this.mapGeneration || 0) + 1;
    return r;
  }

  /** The same, for an edit during a run: the run (history, stats) is kept. */
  bothKeepingRun(f) {
    const r = f(this.jp);
    f(this.aco);
    return r;
  }

  setCell(x, y, blocked) { return this.bothKeepingRun((p) => p.setCell(x, y, blocked)); }

  /** The map and endpoints, for undo and redo. */
  snapshot() {
    return { cells: Uint8Array.from(this.jp.cells()), start: this.start(), goal: this.goal(), gen: this.mapGeneration || 0 };
  }

  /**
   * Brings the map and endpoints back to `snap` (same size) cell by cell, so a run keeps
   * going: walls first freed, then the endpoints moved, then walls blocked. Returns the
   * cells changed.
   */
  restore(snap) {
    const cur = this.jp.cells();
    const w = this.width();
    const differ = [];
    for (let i = 0; i < snap.cells.length; i++) if (cur[i] !== snap.cells[i]) differ.push(i);
    let changed = 0;
    for (const i of differ) if (!snap.cells[i]) changed += this.setCell(i % w, Math.floor(i / w), false) ? 1 : 0;
    this.setStart(...snap.start);
    this.setGoal(...snap.goal);
    for (const i of differ) if (snap.cells[i]) changed += this.setCell(i % w, Math.floor(i / w), true) ? 1 : 0;
    return changed;
  }

  /** Notes that the map changed at the current iteration (the chart marks it). */
  markEdit() {
    this.edits.push(this.iteration());
    this.recovery = { aco: RECOVERY_PENDING, jp: RECOVERY_PENDING };
    // A best on the old map may be gone; its smoothed form comes back with the next best.
    this.smoothed = { aco: null, jp: null };
  }

  loadText(text) { this.both((p) => { p.loadMapText(text); p.resetEndpoints(); }); }
  loadEmpty(w, h) { this.both((p) => { p.loadEmpty(w, h); p.resetEndpoints(); }); }
  loadMaze(w, h, seed) { this.both((p) => { p.loadMaze(w, h, seed); p.resetEndpoints(); }); }
  /**
   * A generated map that can cut S off from G: S and G go on the free cells nearest the
   * top-left and bottom-right corners (an empty map of the new size with its corners as
   * endpoints first, which the load keeps), then the planner carves the fewest walls that
   * join them. Returns the number of walls carved (the same on both planners).
   */
  loadJoined(w, h, load) { return this.both((p) => { p.loadEmpty(w, h); p.resetEndpoints(); return load(p); }); }
  loadRandom(w, h, density, seed) { return this.loadJoined(w, h, (p) => p.loadRandom(w, h, density, seed)); }
  loadBlocks(w, h, density, seed) { return this.loadJoined(w, h, (p) => p.loadBlocks(w, h, density, seed)); }
  loadRooms(w, h, seed) { return this.loadJoined(w, h, (p) => p.loadRooms(w, h, seed)); }
  // Painting and moving markers keep the planners' runs going (they take the change at
  // their next step); the page clears its history itself when no run is on.
  paintLine(x0, y0, x1, y1, blocked) { return this.bothKeepingRun((p) => p.paintLine(x0, y0, x1, y1, blocked)); }
  setStart(x, y) { this.bothKeepingRun((p) => p.setStart(x, y)); }
  setGoal(x, y) { this.bothKeepingRun((p) => p.setGoal(x, y)); }
  clear() { this.both((p) => p.clear()); }

  toLink() { return this.jp.toLink(); }
  loadLink(link) {
    this.both((p) => p.loadLink(link));
    this.aco.setParams(classicSwitches());
  }

  /** Sets parameters by name; the switches go to JPIACO only. Throws (changing nothing) on a bad value. */
  setParams(obj) {
    this.jp.setParams(obj);
    const shared = { ...obj };
    for (const k of SWITCHES) delete shared[k];
    this.aco.setParams(shared);
    this.clearRun();
  }

  params() { return this.jp.params(); }

  /** JPS on the current map; also the reference line of the chart. */
  runJps() {
    this.jps = this.jp.jps();
    // T of "optimal length L, fewest turns T": the exact fewest-turn optimal path.
    this.fewestTurns = this.jps.found ? this.jp.fewestTurns().turns : null;
    this.jpsSmoothed = this.jps.found ? this.jp.smoothPath(this.jps.path) : null;
    if (this.jps.found) this.optimumPoints.push([this.iteration(), this.jps.length]);
    return this.jps;
  }

  /**
   * The convergence curves as CSV: per iteration run, each colony's best length so far and
   * the optimum of the map it ran on (empty where there is none yet).
   */
  curveCsv() {
    const n = Math.max(this.history.aco.n, this.history.jp.n);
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
    const rows = ['iteration,aco_best,jpiaco_best,optimal'];
    for (let k = 1; k <= n; k++) rows.push(`${k},${at(this.history.aco.points, k)},${at(this.history.jp.points, k)},${optimum(k)}`);
    return rows.join('\n') + '\n';
  }

  optimal() { return this.jps && this.jps.found ? this.jps.length : null; }

  /** A fresh run on both colonies. Throws a readable Error when it cannot start. */
  reset() {
    this.clearRun();
    const r = this.runJps();
    if (!r.found) {
      const [sx, sy] = this.start();
      const [gx, gy] = this.goal();
      throw new Error(`Goal unreachable: no path from start (${sx},${sy}) to goal (${gx},${gy}) under the ${this.params().rule} rule.`);
    }
    this.aco.reset();
    this.jp.reset();
  }

  /** One iteration of each colony. */
  step() {
    for (const [name, p] of [['aco', this.aco], ['jp', this.jp]]) {
      const t0 = performance.now();
      const s = p.step();
      const dt = performance.now() - t0;
      const times = this.times[name];
      times.push(dt);
      if (times.length > TIMING_WINDOW) times.shift();
      this.last[name] = s;
      // Smoothing walks the best path once: only when it changed.
      if (s.improved) this.smoothed[name] = p.smoothPath(p.bestPath());
      const opt = this.optimal();
      if (this.recovery[name] === RECOVERY_PENDING && s.bestLength != null && opt != null && s.bestLength <= opt * RECOVERY_FACTOR) {
        this.recovery[name] = s.iteration - this.edits[this.edits.length - 1];
      }
      const h = this.history[name];
      h.n = s.iteration;
      const prev = h.points.length ? h.points[h.points.length - 1][1] : null;
      if (s.bestLength != null && s.bestLength !== prev) h.points.push([s.iteration, s.bestLength]);
    }
  }

  msPerIteration(name) {
    const t = this.times[name];
    return t.length ? t.reduce((a, b) => a + b, 0) / t.length : null;
  }
}
