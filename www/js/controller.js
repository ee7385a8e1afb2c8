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
    // A draw the last frame had no room for comes first.
    if (this.drawDeferred) this.drawNow();
    this.send('tick', now, dt);
    if (this.view.dirty) {
      // While running, a draw that would take the frame past its work goes to the next one.
      const spent = performance.now() - this.frameStart;
      if (this.machine.state === 'running' && spent + this.view.drawMs > FRAME_WORK_MS) this.drawDeferred = true;
      else this.drawNow();
    }
    requestAnimationFrame(this.frame);
  }

  /** Draws what changed. */
  drawNow() {
    this.drawDeferred = false;
    if (!this.view.dirty) return;
    // A panel of ants that have walked on (a step, a run, a change of map) closes.
    const e = this.explain;
    if (e.open && (!this.explainable() || e.shownAt !== this.world.iteration() || e.generation !== this.world.mapGeneration)) e.hide();
    this.view.draw(e);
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
      this.machine.send('finish');
      const a = world.last.aco;
      const j = world.last.jpiaco;
      this.view.setStatus(`Finished ${plural(world.iteration(), 'iteration')}: classic ACO best ${fmt(a.bestLength)}, JPIACO best ${fmt(j.bestLength)}, optimal ${fmt(world.optimal())}.`, 'ok');
      if (this.onFinish) this.onFinish();
      return STOPPED;
    }
    return STEPPED;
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
    if (this.machine.send('play')) this.carry = 0;
  }

  pause() {
    this.machine.send('pause');
    this.view.setStatus(`Paused at iteration ${this.world.iteration()}: Play goes on, Step runs one iteration, "Explain a move" shows why an ant moved.`);
  }

  /** Step when idle: a fresh run, then its first iteration. */
  startStepping() {
    if (this.freshRun()) this.stepOn();
  }

  /** Step when paused: one iteration more. */
  stepOn() {
    this.machine.send('step');
    this.stepOnce();
    this.view.showStats();
    this.view.invalidate();
  }

  reset() {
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
      this.view.setStatus('Both colonies are running from the same seed, one iteration each per step.');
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
      // The colonies take the change now: the chart marks it with the new optimum.
      if (r.found) world.applyEdits();
      const next = this.machine.state === 'paused' ? 'Play goes on from here on the changed map.' : 'the run goes on.';
      const at = when ?? `at iteration ${world.iteration()}`;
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
    try {
      this.explain.show('jpiaco', 0, 0);
      this.view.setStatus('Explaining ant 1 of JPIACO: "Next move" walks it on; click a cell of any ant\'s path on either board to explain that move.');
    } catch (e) {
      this.view.alerts.raise('error', e.message);
    }
    return true;
  }

  /** A press on board `name` at (x, y) while the panel is open; false lets it paint. */
  explainAt(name, x, y) {
    if (!this.explain.open || !this.explainable()) return false;
    try {
      if (!this.explain.showAt(name, x, y)) this.view.setStatus(`No ant of the last iteration walked through (${x}, ${y}) on this board.`, 'error');
      else this.view.setStatus(`Explaining ant ${this.explain.move.ant + 1} of ${name === 'aco' ? 'classic ACO' : 'JPIACO'} at (${x}, ${y}): "Next move" walks it on.`);
    } catch (e) {
      this.view.alerts.raise('error', e.message);
    }
    return true;
  }
}
