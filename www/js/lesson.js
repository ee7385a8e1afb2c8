// Lesson mode: a guided sequence of runs a teacher steps through in class. A lesson is one
// JSON file (www/lessons/paper.json is the paper's improvements one at a time); Rust reads
// and checks it (Planner.parseLesson), so a teacher's own file loads whole or is refused
// with the step and field to fix. Each step loads its map and parameters, says what to
// watch, runs, and adds its measured row (JPIACO board) against the step before.

import * as storage from './storage.js';
import { $, fmt } from './view.js';
import { fetchText } from './assets.js';

/** The lessons that ship with the page, by name (`www/lessons/NAME.json`). */
const BUILT_IN = 'paper';

export class Lesson {
  /** `files`: loads each step's map; `controller`: runs it and says when it finished. */
  constructor({ world, view, controller, files }) {
    this.world = world;
    this.view = view;
    this.controller = controller;
    this.files = files;
    /** The open lesson (`Planner.parseLesson`'s object) or null. */
    this.lesson = null;
    /** Where it came from: `{name}` for a built-in one, `{text}` for a file. */
    this.source = null;
    this.index = 0;
    /** Measured rows by step index: {best, turns, stabilized, optimal}. */
    this.rows = [];
    /** The step whose run is on (its scripted changes are taken), else -1. */
    this.running = -1;
    controller.beforeStep = (k) => this.beforeStep(k);
    controller.onFinish = () => this.finished();
  }

  /** Opens the built-in lesson. */
  async startBuiltIn(step = 0) {
    const file = `lessons/${BUILT_IN}.json`;
    try {
      return await this.open(await fetchText(file), { name: BUILT_IN }, step);
    } catch (e) {
      this.view.alerts.raise('lesson', `The lesson was not opened: ${e.message}.`);
      return false;
    }
  }

  /** A lesson file picked by the teacher; a bad one is refused, naming what to fix. */
  async openFile(file) {
    if (!file) return false;
    return this.open(await file.text(), { text: null }, 0, file.name);
  }

  /** Reads `text` (Rust checks it whole) and shows step `step`; false when refused. */
  async open(text, source, step = 0, fileName = 'The lesson') {
    let lesson;
    try {
      lesson = this.world.wasm.Planner.parseLesson(text);
    } catch (e) {
      this.view.alerts.raise('lesson', `${fileName} was not opened: ${e.message}. Nothing was changed.`);
      return false;
    }
    this.view.alerts.clear('lesson');
    this.lesson = lesson;
    this.source = source.name ? source : { text };
    this.rows = [];
    $('lesson-body').hidden = false;
    $('lesson-title').textContent = lesson.title;
    return this.go(Math.min(Math.max(step, 0), lesson.steps.length - 1));
  }

  /** Shows step `k`: its map and parameters loaded, its text, its place in the lesson. */
  async go(k) {
    const step = this.lesson.steps[k];
    this.index = k;
    this.running = -1;
    this.controller.send('reset');
    const m = step.map;
    const loaded = await this.files.loadPreset(m.preset, m);
    if (!loaded) return false;
    try {
      this.world.setParams(step.params);
    } catch (e) {
      this.view.alerts.raise('lesson', `Step ${k + 1} could not set its parameters: ${e.message}.`);
      return false;
    }
    this.view.showParams();
    this.controller.mapChanged();
    $('lesson-count').textContent = `step ${k + 1} of ${this.lesson.steps.length}`;
    $('lesson-step-title').textContent = step.title;
    $('lesson-text').textContent = step.text;
    $('lesson-prev').disabled = k === 0;
    $('lesson-next').disabled = k === this.lesson.steps.length - 1;
    document.body.dataset.lessonStep = String(k + 1);
    this.view.setStatus(`Lesson step ${k + 1}: ${step.title}. Press "Run this step" (or Play) and watch the JPIACO board.`, 'ok');
    return true;
  }

  /** Runs the current step from its first iteration. */
  run() {
    if (!this.lesson) return;
    this.controller.send('reset');
    this.running = this.index;
    this.controller.send('play');
  }

  next() { if (this.lesson && this.index < this.lesson.steps.length - 1) this.go(this.index + 1); }

  prev() { if (this.lesson && this.index > 0) this.go(this.index - 1); }

  close() {
    this.lesson = null;
    this.running = -1;
    $('lesson-body').hidden = true;
    delete document.body.dataset.lessonStep;
    this.view.setStatus('Lesson closed; the map and parameters of its last step stay.', 'ok');
  }

  /** "Copy lesson link": the built-in lesson by name, a file's lesson whole, and the step. */
  async share() {
    if (!this.lesson) return;
    const what = this.source.name
      ? `lesson=${this.source.name}`
      : `lessondata=${btoa(unescape(encodeURIComponent(this.source.text)))}`;
    if (await storage.shareHash(`${what}&step=${this.index + 1}`)) this.view.setStatus('Lesson link copied to the clipboard.', 'ok');
    else this.view.setStatus('The lesson link is in the address bar (the clipboard is not available here).', 'ok');
  }

  /** Whether the page was opened on a lesson link (`#lesson=NAME&step=K` or `#lessondata=...`). */
  static linked() {
    return /^(lesson|lessondata)=/.test(window.location.hash.slice(1));
  }

  /** Opens the lesson a link names, at its step. */
  async openLinked() {
    const q = new URLSearchParams(window.location.hash.slice(1));
    const step = Math.max(Number(q.get('step') || 1) - 1, 0);
    if (q.get('lessondata')) {
      let text;
      try {
        text = decodeURIComponent(escape(atob(q.get('lessondata'))));
      } catch {
        this.view.alerts.raise('lesson', 'The lesson link is broken; no lesson was opened.');
        return false;
      }
      return this.open(text, { text }, step, 'The linked lesson');
    }
    if (q.get('lesson') !== BUILT_IN) {
      this.view.alerts.raise('lesson', `No lesson "${q.get('lesson')}"; the page has "${BUILT_IN}".`);
      return false;
    }
    return this.startBuiltIn(step);
  }

  /** Before iteration `k` of a step's run: the changes its script makes there. */
  beforeStep(k) {
    if (this.running < 0 || !this.lesson) return;
    const step = this.lesson.steps[this.running];
    // Only the iterations the script names: the script is not read again every iteration.
    if (!step.eventIterations.includes(k)) return;
    try {
      if (this.world.takeEvents(step.events, k) > 0) this.controller.send('edited', `The lesson changed the map`);
    } catch (e) {
      this.view.alerts.raise('lesson', `Step ${this.running + 1}: ${e.message}.`);
    }
  }

  /** A run finished: the step's row, measured on the JPIACO board. */
  finished() {
    if (this.running < 0 || !this.lesson) return;
    const s = this.world.last.jpiaco;
    const control = this.world.last.aco;
    this.rows[this.running] = {
      best: s ? s.bestLength : null,
      turns: s ? s.bestTurns : null,
      stabilized: s ? s.stabilizedAt : null,
      classic: control ? control.bestLength : null,
    };
    this.running = -1;
    this.showRows();
  }

  /** The results table: one row per step run, each against the step before it (if run). */
  showRows() {
    const body = $('lesson-rows');
    body.replaceChildren();
    this.rows.forEach((r, k) => {
      if (!r) return;
      const before = this.rows[k - 1];
      const tr = document.createElement('tr');
      tr.dataset.step = String(k + 1);
      const against = !before || before.best == null || r.best == null
        ? '-'
        : `length ${signed(r.best - before.best)}, turns ${signed(r.turns - before.turns, 0)}, stabilized ${signed(r.stabilized - before.stabilized, 0)}`;
      for (const v of [this.lesson.steps[k].title, fmt(r.best), r.turns ?? '-', r.stabilized ?? '-', against, fmt(r.classic)]) {
        const td = document.createElement('td');
        td.textContent = String(v);
        tr.append(td);
      }
      body.append(tr);
    });
  }
}

/** A difference with its sign (`+0.4142`, `-3`, `±0`). */
function signed(d, digits = 4) {
  if (d == null || Number.isNaN(d)) return '-';
  if (Math.abs(d) < 1e-9) return '±0';
  return `${d > 0 ? '+' : '−'}${Math.abs(d).toFixed(digits)}`;
}
