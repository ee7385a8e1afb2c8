// The run's controller: it owns the controls' state machine (machine.js) and says, per
// state, what each control does (HANDLERS). Play, Pause, Step, Reset, a stroke on a board,
// Undo and Redo, "Explain a move" and the frame's tick all go through `send`, the one place
// that looks at the state; the handlers change the world and ask the view to show it.

import { Machine } from './machine.js';
import { exactName, fmt, plural } from './view.js';

/** How long the JPS phase is shown before the colonies start, in ms. */
const JPS_PHASE_MS = 700;
/** The share of a 60 Hz frame spent stepping, in ms (at any speed; the variants view). */
export const STEP_BUDGET_MS = 10;
/**
 * What one frame of the main run may spend on the page's own work, stepping and drawing,
 * in ms: most of a 60 Hz frame, the rest left to the browser. A frame steps for what is
 * left of it; a draw that would not fit after the stepping waits for the start of the next
 * frame, which then steps for what the draw left.
 */
export const FRAME_WORK_MS = 14;
/** The least a running frame steps, in ms, however long its draw took. */
const MIN_STEP_MS = 2;
/** Most iterations a set speed may be behind (after a long pause, say). */
const MAX_STEPS_PER_FRAME = 60;
/**
 * How far ahead of the iteration the colonies stand at the page lets its workers run at
 * speed max, in ms of their work, beyond what a board may have run since it last posted
 * (`Threads.postEveryMs`): enough that a slow frame leaves no worker idle, little enough
 * that a pause takes effect soon after (a change of map stops the boards at once).
 */
const LEAD_MS = 100;
/** Most iterations the workers are let run ahead at speed max (a tiny map's are µs each). */
const MAX_LEAD = 50;
/** What `stepOnce` did: an iteration ended, its ants walk on next frame, the run stopped. */
const STEPPED = 'stepped';
const WALKING = 'walking';
const STOPPED = 'stopped';

/**
 * Per state, the controller's method for each event; an event a state does not list does
 * nothing there. Events: play, pause, toggle (Space), step, reset, edit (a stroke begins),
 * edited (a stroke ended or an undo or redo changed the map), undo, redo, explain (open the
 * panel), pick (a press on a board while it is open), tick (a frame).
 */
const HANDLERS = {
  idle: {
    play: 'startPlaying', toggle: 'startPlaying', step: 'startStepping', reset: 'reset',
    edit: 'beginStroke', edited: 'editedFresh', undo: 'undo', redo: 'redo',
  },
  running: {
    pause: 'pause', toggle: 'pause', reset: 'reset', tick: 'tick',
    edit: 'beginRunStroke', edited: 'editedRun', undo: 'undo', redo: 'redo',
  },
  paused: {
    play: 'resume', toggle: 'resume', step: 'stepOn', reset: 'reset',
    edit: 'beginRunStroke', edited: 'editedRun', undo: 'undo', redo: 'redo',
    explain: 'explainFirst', pick: 'explainAt',
  },
  finished: {
    reset: 'reset', edit: 'beginStroke', edited: 'editedFresh', undo: 'undo', redo: 'redo',
    explain: 'explainFirst', pick: 'explainAt',
  },
  // Mid-stroke: a second pointer's stroke ends with the first; undo waits for the stroke's end.
  editing: { reset: 'reset', edit: 'beginStroke' },
};

export class Controller {
  /**
   * `world`: the session; `view`: what is shown; `history`: undo and redo; `saver`: saving
   * the map; `explain`: the "Explain a move" panel.
   */
  constructor({ world, view, history, saver, explain }) {
    this.world = world;
    this.view = view;
    this.history = history;
    this.saver = saver;
    this.explain = explain;
    /** When the JPS phase of the run started by Play ends (performance.now() time). */
    this.jpsPhaseUntil = 0;
    /** Iterations owed to the next frame at a set speed (fractions carried over). */
    this.carry = 0;
    this.announcedRun = false;
    /** The state a stroke begun mid-run goes back to ('running' or 'paused'), else null. */
    this.strokeFrom = null;
    this.lastFrame = performance.now();
    this.frameTimes = [];
    /** Time the last running frame spent stepping the colonies, in ms. */
    this.stepMs = 0;
    /** Called with the iteration about to run, before it runs (a lesson's scripted changes). */
    this.beforeStep = null;
    /** Called when a run has finished its iterations (a lesson records its row). */
    this.onFinish = null;
    /** The iteration a lesson's `beforeStep` last ran before (the workers wait at each stop). */
    this.beforeAt = 0;
    /** The next iteration after `k` before which `beforeStep` must run (a lesson's scripted changes), or Infinity. */
    this.nextStop = null;
    /** A pause asked of the workers: the status says where once they stand still. */
    this.pausing = false;
    world.onThreadProgress = (name) => this.threadProgress(name);
    world.onThreadFail = (message) => this.threadsFailed(message);
    this.frame = this.frame.bind(this);
    this.machine = new Machine((state) => this.view.showState(state, (b) => this.machine.can(b)));
    this.machine.onChange(this.machine.state);
  }

  /** Does what `event` does in the current state (nothing when it does nothing there); returns the handler's result. */
  send(event, ...args) {
    const name = HANDLERS[this.machine.state][event];
    return name ? this[name](...args) : undefined;
  }

  /** Whether `event` does something in the current state. */
  handles(event) { return event in HANDLERS[this.machine.state]; }

  /** "Explain a move": opens the panel when the state allows it, else says why not. */
  explainMove() {
    if (!this.send('explain')) this.view.setStatus('Pause the run (or step once) to explain a move of the last iteration.', 'error');
  }

  /** The frame loop: a tick of the run, then a draw if anything changed. */
  run() { requestAnimationFrame(this.frame); }

  frame(now) {
    const dt = now - this.lastFrame;
    this.lastFrame = now;
    this.frameTimes.push(now);
    while (this.frameTimes.length && this.frameTimes[0] < now - 1000) this.frameTimes.shift();
    this.frameStart = performance.now();
    const threadedRun = this.machine.state === 'running' && this.world.threaded;
    if (this.statsDue && !threadedRun) {
      this.statsDue = false;
      this.view.showStats();
    }
    // A draw the last frame had no room for comes first.
    if (this.drawDeferred) this.drawNow();
    this.send('tick', now, dt);
    if (threadedRun) this.threadedFrame(now);
    else if (this.view.dirty) {
      // While running, a draw that would take the frame past its work goes to the next one.
      const spent = performance.now() - this.frameStart;
      if (this.machine.state === 'running' && spent + this.view.drawMs > FRAME_WORK_MS) this.drawDeferred = true;
      else this.drawNow(now);
    }
    requestAnimationFrame(this.frame);
  }

  /**
   * A frame of a run whose colonies are in workers: the stats and the boards are shown at
   * most every `drawInterval()` (the rate the eye needs; on a big map less often, so the
   * page's thread leaves the cores to the workers), one board a frame, so no frame holds
   * two boards' draws.
   */
  threadedFrame(now) {
    const v = this.view;
    if (!v.partial && now - (this.lastDraw ?? -Infinity) < v.drawInterval()) return;
    if (v.dirty) this.drawNow(now, 1);
    else this.lastDraw = now;
    // The stats with the chart's last part: both say the same iteration.
    if (!v.partial && this.statsDue) {
      this.statsDue = false;
      v.showStats();
    }
  }

  /** Draws what changed (with `maxBoards`, that many boards now, the rest in the next frames). */
  drawNow(now, maxBoards) {
    this.drawDeferred = false;
    if (!this.view.partial) this.lastDraw = now ?? performance.now();
    if (!this.view.dirty) return;
    // A panel of ants that have walked on (a step, a run, a change of map) closes.
    const e = this.explain;
    if (e.open && (!this.explainable() || e.shownAt !== this.world.iteration() || e.generation !== this.world.mapGeneration)) e.hide();
    this.view.draw(e, maxBoards);
  }

  /** Frames drawn in the last second. */
  fps() { return this.frameTimes.length; }

  // ---- changes from outside the run ----

  /**
   * The map, the endpoints or the parameters changed outside a run: the run is gone (unless
   * a stroke is in progress, whose end decides), the exact search reruns, the map is saved.
   */
  mapChanged(message) {
    this.machine.send('reset');
    // The run is gone: so is the pause it waited in.
    this.view.alerts.clear('paused');
    try {
      this.world.runJps();
    } catch (e) {
      this.view.alerts.raise('error', e.message);
    }
    this.view.showMapSize();
    this.view.params.showMetres();
    this.view.showStats();
    this.view.layout();
    this.saver.persist();
    if (message) this.view.setStatus(message, 'ok');
    else this.view.showJpsStatus();
  }

  /** A run report took the session's place: its run stands paused (or finished) at its last iteration. */
  reportOpened() {
    this.machine.send('reset');
    this.machine.send('step');
    if (this.world.iteration() >= this.world.iterations()) this.machine.send('finish');
    this.view.showParams();
    this.history.forget();
    this.view.layout();
    this.saver.persist();
    this.view.showStats();
    this.view.invalidate();
  }

  // ---- the run ----

  /** A fresh run on both colonies; false (with the reason shown) when it cannot start. */
  freshRun() {
    this.beforeAt = 0;
    try {
      this.world.reset();
    } catch (e) {
      this.view.cannotRun(e);
      return false;
    }
    const r = this.world.jps;
    this.view.setStatus(`${exactName(r)} found the optimal path (length ${r.length.toFixed(4)}, ${r.jumpPoints.length} jump points); seeding JPIACO…`);
    return true;
  }

  /**
   * One iteration of both colonies, or with `budgetMs` as much of it as fits in that time.
   * Returns STEPPED (an iteration ended), WALKING (its ants walk on at the next call) or
   * STOPPED (the run paused, failed or finished).
   */
  stepOnce(budgetMs) {
    const world = this.world;
    try {
      // A script's changes at iteration k come before k's first ant walks.
      if (this.beforeStep && !world.roundUnderWay()) this.beforeStep(world.iteration() + 1);
      if (!world.step(budgetMs)) return WALKING;
    } catch (e) {
      if (world.iteration() > 0 && e.kind === 'unreachable') {
        // An edit cut the goal off mid-run: the run waits, whole, for an edit that joins
        // them again (then Play goes on from the same iteration).
        this.view.alerts.raise('paused', `The goal is cut off from the start: the run is paused at iteration ${world.iteration()}. Erase a wall to go on.`);
        this.machine.send('pause');
        return STOPPED;
      }
      this.view.alerts.raise('error', e.message);
      this.machine.send('fail');
      return STOPPED;
    }
    if (world.iteration() >= world.iterations()) {
      this.finishRun();
      return STOPPED;
    }
    return STEPPED;
  }

  /** The run has run its iterations. */
  finishRun() {
    const world = this.world;
    this.machine.send('finish');
    const a = world.last.aco;
    const j = world.last.jpiaco;
    this.view.setStatus(`Finished ${plural(world.iteration(), 'iteration')}: classic ACO best ${fmt(a.bestLength)}, JPIACO best ${fmt(j.bestLength)}, optimal ${fmt(world.optimal())}.`, 'ok');
    if (this.onFinish) this.onFinish();
  }

  // ---- the colonies in workers (world.threaded) ----

  /** The goal was cut off mid-run: the run waits, whole, for an edit that joins them again. */
  cutOff() {
    this.view.alerts.raise('paused', `The goal is cut off from the start: the run is paused at iteration ${this.world.iteration()}. Erase a wall to go on.`);
    this.machine.send('pause');
  }

  /**
   * Lets the workers run to iteration `want`, no further than a lesson's next scripted
   * change: its `beforeStep` runs once both boards stand just before it.
   */
  grantThreads(want) {
    const world = this.world;
    let target = want;
    while (this.beforeStep) {
      // The first iteration after the last one `beforeStep` ran before that it must run before.
      const stop = this.nextStop ? this.nextStop(this.beforeAt) : this.beforeAt + 1;
      if (stop === Infinity) break;
      if (world.granted() < stop - 1) {
        target = Math.min(target, stop - 1);
        break;
      }
      // Let run to just before the stop: it runs once both boards stand there.
      if (!world.pump() || world.iteration() !== stop - 1) return;
      this.beforeAt = stop;
      this.beforeStep(stop);
    }
    world.grant(target);
  }

  /** A worker posted: the stats and its board are shown at the next frame; a run at its end finishes. */
  threadProgress(name) {
    this.statsDue = true;
    this.view.invalidateBoard(name);
    const world = this.world;
    if (!world.pump()) return;
    const state = this.machine.state;
    const ended = world.iteration() >= world.iterations();
    // Standing still at a pause or the run's end: the stats say so before the state does
    // (while playing they come with the chart, threadedFrame).
    if (state !== 'running' || ended) {
      this.statsDue = false;
      this.view.showStats();
    }
    if ((state === 'running' || state === 'paused') && ended) {
      this.finishRun();
      return;
    }
    if (state === 'paused' && this.pausing) {
      this.pausing = false;
      this.showPaused();
    }
    // A lesson's next stop waits for both boards to stand still before it.
    if (state === 'running' && this.beforeStep) this.grantThreads(world.granted());
  }

  threadsFailed(message) {
    this.machine.send('fail');
    this.view.alerts.raise('error', `The colonies stopped: ${message}. Reset runs them again, on the page's thread.`);
  }

  /** A frame while the workers run: they are let run on as the speed asks; the frame never waits on them. */
  tickThreads(dt) {
    const world = this.world;
    this.stepMs = 0;
    if (world.jps && !world.jps.found) {
      this.cutOff();
      return;
    }
    world.pump();
    const s = this.view.speed();
    let want;
    if (s === Infinity) {
      const ms = Math.max(...world.names.map((n) => world.msPerIteration(n) || 1));
      // The slowest board's last post may be postEveryMs old: it has run on since.
      const lead = LEAD_MS + world.threads.postEveryMs;
      want = world.iteration() + Math.min(MAX_LEAD, Math.max(1, Math.ceil(lead / ms)));
    } else {
      this.carry = Math.min(this.carry + (dt * s) / 1000, MAX_STEPS_PER_FRAME);
      const due = Math.floor(this.carry);
      this.carry -= due;
      want = Math.min(world.granted() + due, world.iteration() + MAX_STEPS_PER_FRAME);
    }
    this.grantThreads(want);
  }

  showPaused() {
    this.view.setStatus(`Paused at iteration ${this.world.iteration()}: Play goes on, Step runs one iteration, "Explain a move" shows why an ant moved.`);
  }

  // ---- handlers (HANDLERS names them per state) ----

  /** Play when idle: a fresh run, its JPS phase shown first, then the colonies go. */
  startPlaying() {
    if (!this.freshRun()) return;
    this.jpsPhaseUntil = performance.now() + JPS_PHASE_MS;
    this.announcedRun = false;
    this.resume();
  }

  /** Play when paused: the run goes on from its iteration. */
  resume() {
    this.pausing = false;
    if (this.machine.send('play')) this.carry = 0;
  }

  pause() {
    this.machine.send('pause');
    const world = this.world;
    // The workers end the iterations they were let run: the status says where, once they have.
    if (world.threaded && !world.pump()) {
      this.pausing = true;
      this.view.setStatus(`Pausing: both colonies end iteration ${world.granted()}…`);
      return;
    }
    this.showPaused();
  }

  /** Step when idle: a fresh run, then its first iteration. */
  startStepping() {
    if (this.freshRun()) this.stepOn();
  }

  /** Step when paused: one iteration more. */
  stepOn() {
    this.machine.send('step');
    if (this.world.threaded) {
      if (this.world.jps && !this.world.jps.found) this.cutOff();
      else this.grantThreads(this.world.granted() + 1);
      return;
    }
    this.stepOnce();
    this.view.showStats();
    this.view.invalidate();
  }

  reset() {
    this.beforeAt = 0;
    this.pausing = false;
    this.machine.send('reset');
    this.view.alerts.clear('paused');
    try {
      this.world.reset();
      this.view.showJpsStatus();
    } catch (e) {
      this.view.cannotRun(e);
    }
    this.view.showStats();
    this.view.invalidate();
  }

  /**
   * A new speed: iterations owed at the old one are not run at the new one (a big map at
   * speed 60 falls behind; set to 1, it must not catch up at full pace).
   */
  speedChanged() {
    this.carry = Math.min(this.carry, 1);
  }

  /** A frame while running: after the JPS phase, as many iterations as the speed asks for. */
  tick(now, dt) {
    if (now < this.jpsPhaseUntil) return;
    if (!this.announcedRun) {
      this.announcedRun = true;
      // A run report of other boards than the comparison's two, opened from a file, was run again here and goes on here.
      const why = this.world.sameThreadReason || 'the run opened from a report goes on where it was run again';
      const where = this.world.threaded ? 'each in a worker of its own' : `on the page's thread: ${why}`;
      this.view.setStatus(`Both colonies are running from the same seed, one iteration each per step, ${where}.`);
    }
    if (this.world.threaded) {
      this.tickThreads(dt);
      return;
    }
    const s = this.view.speed();
    const t0 = performance.now();
    // What is left of the frame's work after a draw it began with, and at least MIN_STEP_MS.
    const budget = Math.max(MIN_STEP_MS, FRAME_WORK_MS - (t0 - (this.frameStart ?? t0)));
    const left = () => budget - (performance.now() - t0);
    // At a set speed, the iterations due (at most MAX_STEPS_PER_FRAME behind); at max,
    // as many as fit. Either way the frame steps for its budget at most (one ant per board
    // more), so a big map's iteration spreads over frames and keys stay answered.
    const max = s === Infinity;
    if (!max) this.carry = Math.min(this.carry + (dt * s) / 1000, MAX_STEPS_PER_FRAME);
    let changed = false;
    // The time left is read once per step: read again after the test it could be below 0
    // (a busy machine), which the session refuses.
    for (let rest = left(); (max || this.carry >= 1) && rest > 0; rest = left()) {
      const r = this.stepOnce(rest);
      if (r !== WALKING) changed = true;
      if (r !== STEPPED) break;
      if (!max) this.carry -= 1;
    }
    this.stepMs = performance.now() - t0;
    // A frame whose ants are still walking has nothing new to show: no draw.
    if (!changed) return;
    this.view.showStats();
    this.view.invalidate();
  }

  // A stroke (or a marker drag) during a run (running or paused) keeps it going: the
  // colonies take the changed map at their next step, the exact search reruns and the
  // chart's optimum line moves. Any other stroke starts the next run fresh.

  /** A stroke begins outside a run. */
  beginStroke() {
    this.history.record();
    this.strokeFrom = null;
    this.machine.send('edit');
  }

  /** A stroke begins mid-run: the run goes back to its state at the stroke's end. */
  beginRunStroke() {
    const from = this.machine.state;
    this.beginStroke();
    if (this.world.iteration() > 0) this.strokeFrom = from;
  }

  /** The stroke changed the map. */
  strokeChanged() {
    // A stroke outside a run (idle, or after the run's last iteration) ends what is left
    // of the old run, in Rust too: its best path may cross the new wall.
    if (!this.strokeFrom) this.world.endRun();
    this.view.invalidate();
  }

  strokeEnded() {
    const from = this.strokeFrom;
    if (!from) {
      this.machine.send('done');
      this.mapChanged();
      return;
    }
    this.strokeFrom = null;
    this.machine.send(from === 'running' ? 'resume' : 'resumePaused');
    this.send('edited', 'Map changed');
  }

  /**
   * After a change of map or endpoints mid-run: the run goes on if it has begun. `when` says
   * when it came (a lesson's script: "before iteration 30"), else "at iteration N".
   */
  editedRun(what, when) {
    const world = this.world;
    if (world.iteration() === 0) {
      this.editedFresh(what);
      return;
    }
    try {
      const r = world.runJps();
      // The colonies take the change now (workers: once both stand at the iteration they
      // were let run to): the chart marks it with the new optimum.
      const rec = r.found ? world.applyEdits() : null;
      const next = this.machine.state === 'paused' ? 'Play goes on from here on the changed map.' : 'the run goes on.';
      // With the colonies in workers mid-play, both take it a moment later, where both stand.
      const at = when ?? (rec && rec.exact === false ? 'during the run' : `at iteration ${rec ? rec.iteration : world.iteration()}`);
      this.view.setStatus(r.found
        ? `${what} ${at}: the optimum is now ${r.length.toFixed(4)}; ${next}`
        : `${what} ${at}: no path from S to G.`, r.found ? 'ok' : 'info');
    } catch (e) {
      this.view.alerts.raise('error', e.message);
    }
    this.saver.persist();
    this.view.showStats();
    this.view.invalidate();
  }

  /** After a change of map or endpoints with no run on: the next run starts fresh. */
  editedFresh(what) {
    this.world.endRun();
    this.mapChanged(`${what}.`);
  }

  undo() { if (this.history.undo()) this.send('edited', 'Undone'); }

  redo() { if (this.history.redo()) this.send('edited', 'Redone'); }

  // "Explain a move": when paused (or finished) the panel opens on JPIACO's first ant; while
  // it is open, a press on a board explains the move an ant of that board made there.

  /** Whether the state allows explaining (and an iteration has run). */
  explainable() { return this.handles('explain') && this.world.iteration() > 0; }

  /** Opens the panel on JPIACO's first ant; false when no iteration has run. */
  explainFirst() {
    if (!this.explainable()) return false;
    this.explain.show('jpiaco', 0, 0).then(
      () => this.view.setStatus('Explaining ant 1 of JPIACO: "Next move" walks it on; click a cell of any ant\'s path on either board to explain that move.'),
      (e) => this.view.alerts.raise('error', e.message),
    );
    return true;
  }

  /** A press on board `name` at (x, y) while the panel is open; false lets it paint. */
  explainAt(name, x, y) {
    if (!this.explain.open || !this.explainable()) return false;
    this.explain.showAt(name, x, y).then((shown) => {
      if (!shown) this.view.setStatus(`No ant of the last iteration walked through (${x}, ${y}) on this board.`, 'error');
      else this.view.setStatus(`Explaining ant ${this.explain.move.ant + 1} of ${name === 'aco' ? 'classic ACO' : 'JPIACO'} at (${x}, ${y}): "Next move" walks it on.`);
    }, (e) => this.view.alerts.raise('error', e.message));
    return true;
  }
}
