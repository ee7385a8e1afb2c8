// Lesson mode: a guided sequence of runs a teacher steps through in class. A lesson is one
// JSON file (www/lessons/paper.json is the paper's improvements one at a time); Rust reads
// and checks it (Planner.parseLesson), so a teacher's own file loads whole or is refused
// with the step and field to fix. Each step loads its map and parameters, says what to
// watch and its claims (data, shown over the boards), runs, and then shows whether each
// claim held, decided by Rust on the run (Planner.lessonVerdicts, the code `jpiaco lesson
// check` runs), and adds its measured row (the right board: L, best, best/L).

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
    /** The lesson's text, for Rust to decide its claims on a run. */
    this.text = null;
    /** Measured rows by step index: {startL, L, best, turns, stabilized, classic}. */
    this.rows = [];
    /** L when the step's run started (it changes when a scripted wall falls). */
    this.startL = null;
    /** The step whose run is on (its scripted changes are taken), else -1. */
    this.running = -1;
    controller.beforeStep = (k) => this.beforeStep(k);
    controller.nextStop = (k) => this.nextStop(k);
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
    this.text = text;
    this.source = source.name ? source : { text };
    this.rows = [];
    this.showRows();
    $('lesson-body').hidden = false;
    $('lesson-step').hidden = false;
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
    this.showClaims(step, null);
    $('lesson-prev').disabled = k === 0;
    $('lesson-next').disabled = k === this.lesson.steps.length - 1;
    document.body.dataset.lessonStep = String(k + 1);
    // The step's text sits over the boards: they take what it leaves.
    this.view.layout();
    this.view.setStatus(`Lesson step ${k + 1}: ${step.title}. Press "Run this step" (or Play); its claims are decided when the run ends.`, 'ok');
    return true;
  }

  /**
   * The step's claims under its text; with `verdicts` (Rust's, one per claim) whether each
   * held and what was measured, else that the run will tell.
   */
  showClaims(step, verdicts) {
    const list = $('lesson-claims');
    list.replaceChildren();
    list.hidden = step.claims.length === 0;
    step.claims.forEach((c, i) => {
      const li = document.createElement('li');
      const v = verdicts && verdicts[i];
      li.dataset.holds = v ? String(v.holds) : 'pending';
      const what = document.createElement('span');
      what.className = 'claim-text';
      what.textContent = c.text;
      const verdict = document.createElement('span');
      verdict.className = 'verdict';
      verdict.dataset.testid = 'claim-verdict';
      verdict.textContent = v ? `${v.holds ? '✓ held' : '✗ did not hold'}: ${v.measured}.` : '(decided when the run ends)';
      li.append(what, ' ', verdict);
      list.append(li);
    });
    list.dataset.state = verdicts ? 'decided' : 'pending';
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
    $('lesson-step').hidden = true;
    this.view.layout();
    delete document.body.dataset.lessonStep;
    this.view.setStatus('Lesson closed; the map and parameters of its last step stay.', 'ok');
  }

  /** "Copy lesson link": the built-in lesson by name, a file's lesson whole, and the step. */
  async share() {
    if (!this.lesson) return;
    const what = this.source.name
      ? `lesson=${this.source.name}`
      : `lessondata=${btoa(unescape(encodeURIComponent(this.source.text)))}`;
    // A save still waiting would put the state's link over the lesson's a moment later.
    this.controller.saver.flush();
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

  /**
   * The first iteration after `k` before which `beforeStep` changes something: 1 (a step's
   * run begins) or an iteration the running step's script names; Infinity with no lesson.
   * The page's workers stand still only there.
   */
  nextStop(k) {
    if (!this.lesson) return Infinity;
    if (k < 1) return 1;
    if (this.running < 0) return Infinity;
    const later = this.lesson.steps[this.running].eventIterations.filter((i) => i > k);
    return later.length ? Math.min(...later) : Infinity;
  }

  /** Before iteration `k` of a step's run: the changes its script makes there. */
  beforeStep(k) {
    if (!this.lesson) return;
    // A run from its first iteration (Run this step, or Play) is the step's run.
    if (k === 1) {
      this.running = this.index;
      this.startL = this.world.optimal();
      this.showClaims(this.lesson.steps[this.index], null);
    }
    if (this.running < 0) return;
    const step = this.lesson.steps[this.running];
    // Only the iterations the script names: the script is not read again every iteration.
    if (!step.eventIterations.includes(k)) return;
    try {
      // The script's iteration is the one the change comes before: the status says so.
      if (this.world.takeEvents(step.events, k) > 0) this.controller.send('edited', 'The lesson changed the map', `before iteration ${k}`);
    } catch (e) {
      this.view.alerts.raise('lesson', `Step ${this.running + 1}: ${e.message}.`);
    }
  }

  /** A run finished: whether each claim held (decided by Rust on the run), and the step's row. */
  async finished() {
    if (this.running < 0 || !this.lesson) return;
    const k = this.running;
    const step = this.lesson.steps[k];
    this.running = -1;
    // The run as it ended, read before Rust decides (with the workers, an answer later).
    const s = this.world.last.jpiaco;
    const control = this.world.last.aco;
    const row = {
      startL: this.startL,
      L: this.world.optimal(),
      best: s ? s.bestLength : null,
      turns: s ? s.bestTurns : null,
      stabilized: s ? s.stabilizedAt : null,
      classic: control ? control.bestLength : null,
      claims: step.claims.length,
    };
    let verdicts = null;
    try {
      verdicts = await this.world.lessonVerdicts(this.text, k);
    } catch (e) {
      this.view.alerts.raise('lesson', `Step ${k + 1}: its claims could not be decided: ${e.message}.`);
    }
    if (k === this.index) {
      this.showClaims(step, verdicts);
      this.view.layout();
    }
    this.rows[k] = { ...row, held: verdicts ? verdicts.filter((v) => v.holds).length : null };
    this.showRows();
  }

  /** The results table: one row per step run, lengths against L of that run. */
  showRows() {
    const body = $('lesson-rows');
    body.replaceChildren();
    const heads = Array.from($('lesson-results').querySelectorAll('thead th'), (th) => th.textContent);
    this.rows.forEach((r, k) => {
      if (!r) return;
      const tr = document.createElement('tr');
      tr.dataset.step = String(k + 1);
      const L = r.startL != null && r.L != null && Math.abs(r.startL - r.L) > 1e-9 ? `${fmt(r.startL)} → ${fmt(r.L)}` : fmt(r.L);
      const ratio = (v) => (v == null || r.L == null ? '-' : fmt(v / r.L));
      const claims = r.held == null ? '-' : `${r.held} of ${r.claims}`;
      const cells = [`${k + 1}. ${this.lesson.steps[k].title}`, L, fmt(r.best), ratio(r.best), r.turns ?? '-', r.stabilized ?? '-', ratio(r.classic), claims];
      cells.forEach((v, i) => {
        const td = document.createElement('td');
        td.textContent = String(v);
        // On a phone each row is a card, each value under its heading.
        td.dataset.label = heads[i];
        tr.append(td);
      });
      body.append(tr);
    });
  }
}
