// The page: boots the planner, wires the controls, and runs the frame loop.

import { Machine } from './machine.js';
import { World, SWITCHES, SCHEMA, RECOVERY_PENDING } from './world.js';
import { Board, drawLegend } from './render.js';
import { Chart } from './chart.js';
import { attachPointer } from './pointer.js';
import { ParamsPanel } from './params.js';
import { ExplainPanel } from './explain.js';
import * as storage from './storage.js';
import { Alerts } from './alerts.js';

/** Largest file the page reads (the parser's own limit is the same). */
const MAX_FILE_BYTES = 40 * 1024 * 1024;
/** How long the JPS phase is shown before the colonies start, in ms. */
const JPS_PHASE_MS = 700;
/** At "max" speed, the share of a 60 Hz frame spent stepping, in ms. */
const MAX_SPEED_BUDGET_MS = 10;
/** Most iterations one frame runs at a set speed (after a long pause, say). */
const MAX_STEPS_PER_FRAME = 60;
/** The speed slider's top position means "as fast as the machine allows". */
const SPEED_MAX_POSITION = 61;
const SAVE_DELAY_MS = 300;

const $ = (id) => document.getElementById(id);
/** How the status line names the exact search Rust ran (`exact().algo`). */
const EXACT_NAMES = { jps: 'JPS', jps2: 'JPS2', jpsplus: 'JPS+', jps2plus: 'JPS2+', astar: 'A*' };

function bindings() {
  return new Promise((resolve) => {
    if (window.wasmBindings && window.wasmBindings.Planner) resolve(window.wasmBindings);
    else addEventListener('TrunkApplicationStarted', () => resolve(window.wasmBindings), { once: true });
  });
}

/** Routine text (and the reply to a click that could not be done): the next one replaces it. */
function setStatus(text, kind = 'info') {
  const el = $('status');
  el.textContent = text;
  el.className = kind;
}

/**
 * What the user must act on, by kind (the README's "Messages" lists them): storage,
 * unreachable, paused, file, report, export, restore, error.
 */
const alerts = new Alerts($('alerts'));
const UNREACHABLE = 'Goal unreachable: no path joins S and G. Erase a wall or move a marker.';

/** Counts a finished load (a preset, a map file, a run report; loaded or refused) for tests. */
function countLoad() {
  document.body.dataset.loads = String(Number(document.body.dataset.loads || 0) + 1);
}

const fmt = (v, d = 4) => (v == null || Number.isNaN(v) ? '-' : Number(v).toFixed(d));

async function main() {
  const wasm = await bindings();
  const world = new World(wasm);
  const boards = { aco: new Board($('grid-aco')), jpiaco: new Board($('grid')) };
  const chart = new Chart($('chart'));
  const layers = () => ({
    pheromone: $('layer-pheromone').checked,
    jps: $('layer-jps').checked,
    ants: $('layer-ants').checked,
    best: $('layer-best').checked,
    smooth: $('layer-smooth').checked,
  });
  let dirty = true;
  let jpsPhaseUntil = 0;
  let carry = 0;
  let lastFrame = performance.now();
  let drawMs = 0;
  let stepMs = 0;
  let announcedRun = false;
  const frameTimes = [];

  const machine = new Machine((state) => {
    $('state').textContent = state;
    $('state').dataset.state = state;
    for (const b of ['play', 'pause', 'step', 'reset']) $(b).disabled = !machine.can(b);
    dirty = true;
  });
  machine.onChange('idle');

  // ---- saving ----
  // For tests: body[data-save] is "pending" from a change until its save ran, then "saved"
  // or "failed"; body[data-saves] counts the saves run.
  let saveTimer = null;
  let storageWarned = false;
  function persist() {
    clearTimeout(saveTimer);
    document.body.dataset.save = 'pending';
    saveTimer = setTimeout(() => {
      const link = world.toLink();
      storage.writeHash(link);
      const err = storage.save(link);
      document.body.dataset.save = err ? 'failed' : 'saved';
      document.body.dataset.saves = String(Number(document.body.dataset.saves || 0) + 1);
      if (!err) {
        storageWarned = false;
        alerts.clear('storage');
      } else if (!storageWarned) {
        // Once until storage works again (a dismissed warning stays dismissed): the map is
        // still in the page and in the link.
        storageWarned = true;
        alerts.raise('storage', err);
      }
    }, SAVE_DELAY_MS);
  }

  // ---- layout ----
  // Each board gets its figure's width; beside each other (laptop, tablet) the boards also
  // end at the window's bottom edge, legend included, so they are seen whole without
  // scrolling; one above the other (phone), each takes at most 70% of the window's height.
  function layout() {
    const row = $('boards').querySelector('.board-row');
    const canvas = boards.jpiaco.canvas;
    const stacked = getComputedStyle(row).flexDirection === 'column';
    const maxW = Math.max(100, canvas.parentElement.clientWidth);
    let maxH = window.innerHeight * 0.7;
    if (!stacked) {
      const top = canvas.getBoundingClientRect().top + window.scrollY;
      const below = $('boards').getBoundingClientRect().bottom - row.getBoundingClientRect().bottom;
      maxH = window.innerHeight - top - below - 12; // 12: main's bottom padding
    }
    for (const b of Object.values(boards)) b.layout(world.width(), world.height(), maxW, Math.max(160, maxH));
    drawLegend($('pheromone-legend'));
    dirty = true;
  }
  window.addEventListener('resize', layout);
  // The header grows when a long status line wraps: the boards move down and shrink to fit.
  new ResizeObserver(() => layout()).observe(document.querySelector('header'));

  // ---- state changes ----
  function mapChanged(message) {
    if (machine.state !== 'editing') machine.send('reset');
    // The run is gone: so is the pause it waited in.
    alerts.clear('paused');
    try {
      world.runJps();
    } catch (e) {
      alerts.raise('error', e.message);
    }
    showStats();
    layout();
    persist();
    if (message) setStatus(message, 'ok');
    else showJpsStatus();
  }

  function showJpsStatus() {
    const r = world.jps;
    if (!r) return;
    const name = EXACT_NAMES[r.algo] || r.algo;
    if (!r.found) setStatus(`${name} (exact): no path from S to G.`);
    else setStatus(`${name} (exact): optimal length ${r.length.toFixed(4)}, fewest turns ${world.fewestTurns}; ${r.jumpPoints.length} jump points on the path, ${r.generated.length} generated, ${r.expanded} expanded.`);
  }

  // The unreachable and paused alerts follow the exact search: raised once per search that
  // finds no path (so a dismissed one stays dismissed), cleared by one that finds a path.
  let reachFor = null;
  function showReach() {
    const r = world.jps;
    if (!r) return;
    if (r.found) {
      alerts.clear('unreachable');
      alerts.clear('paused');
    } else if (r !== reachFor) {
      alerts.raise('unreachable', UNREACHABLE);
    }
    reachFor = r;
  }

  /** A run that cannot start: no path (world.reset says it in full) or another error. */
  function cannotRun(e) {
    if (world.jps && !world.jps.found) {
      reachFor = world.jps;
      alerts.raise('unreachable', e.message);
    } else {
      alerts.raise('error', e.message);
    }
  }

  function showStats() {
    showReach();
    const opt = world.optimal();
    $('optimal-length').textContent = opt == null ? '-' : opt.toFixed(4);
    $('fewest-turns').textContent = opt == null || world.fewestTurns == null ? '-' : String(world.fewestTurns);
    const r = world.jps;
    $('jps-info').textContent = r && r.found ? `(the ${EXACT_NAMES[r.algo] || r.algo} path has ${r.turns} turns; ${r.expanded} nodes expanded)` : '';
    const recovery = world.recovery;
    for (const name of world.names) {
      const s = world.last[name];
      $(`iteration-${name}`).textContent = String(s ? s.iteration : 0);
      $(`best-length-${name}`).textContent = s && s.bestLength != null ? s.bestLength.toFixed(4) : '-';
      const rec = recovery[name];
      $(`recovery-${name}`).textContent = rec == null ? '-' : (rec === RECOVERY_PENDING ? 'not yet' : `${rec} iterations`);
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

  // ---- running ----
  function startRun() {
    try {
      world.reset();
    } catch (e) {
      cannotRun(e);
      return false;
    }
    const r = world.jps;
    setStatus(`${EXACT_NAMES[r.algo] || r.algo} found the optimal path (length ${r.length.toFixed(4)}, ${r.jumpPoints.length} jump points); seeding JPIACO…`);
    return true;
  }

  function stepOnce() {
    try {
      world.step();
    } catch (e) {
      if (world.iteration() > 0 && e.kind === 'unreachable') {
        // An edit cut the goal off mid-run: the run waits, whole, for an edit that joins
        // them again (then Play goes on from the same iteration).
        alerts.raise('paused', `The goal is cut off from the start: the run is paused at iteration ${world.iteration()}. Erase a wall to go on.`);
        machine.send('pause');
        return false;
      }
      alerts.raise('error', e.message);
      machine.send('fail');
      return false;
    }
    if (world.iteration() >= world.iterations()) {
      machine.send('finish');
      const a = world.last.aco;
      const j = world.last.jpiaco;
      setStatus(`Finished ${world.iteration()} iterations: classic ACO best ${fmt(a.bestLength)}, JPIACO best ${fmt(j.bestLength)}, optimal ${fmt(world.optimal())}.`, 'ok');
    }
    return true;
  }

  function play() {
    if (machine.state === 'idle') {
      if (!startRun()) return;
      jpsPhaseUntil = performance.now() + JPS_PHASE_MS;
      announcedRun = false;
    }
    if (machine.send('play')) carry = 0;
  }

  function pause() {
    machine.send('pause');
  }

  function step() {
    if (!machine.can('step')) return;
    if (machine.state === 'idle' && !startRun()) return;
    machine.send('step');
    stepOnce();
    showStats();
    dirty = true;
  }

  function reset() {
    machine.send('reset');
    alerts.clear('paused');
    try {
      world.reset();
      showJpsStatus();
    } catch (e) {
      cannotRun(e);
    }
    showStats();
    dirty = true;
  }

  function speed() {
    const v = Number($('speed').value);
    return v >= SPEED_MAX_POSITION ? Infinity : v;
  }
  $('speed').addEventListener('input', () => {
    $('speed-out').textContent = speed() === Infinity ? 'max' : `${speed()} it/s`;
  });

  function frame(now) {
    const dt = now - lastFrame;
    lastFrame = now;
    frameTimes.push(now);
    while (frameTimes.length && frameTimes[0] < now - 1000) frameTimes.shift();
    if (machine.state === 'running' && now >= jpsPhaseUntil) {
      if (!announcedRun) {
        announcedRun = true;
        setStatus('Both colonies are running from the same seed, one iteration each per step.');
      }
      const s = speed();
      const t0 = performance.now();
      if (s === Infinity) {
        do {
          if (!stepOnce()) break;
        } while (machine.state === 'running' && performance.now() - t0 < MAX_SPEED_BUDGET_MS);
      } else {
        carry += (dt * s) / 1000;
        let n = Math.min(Math.floor(carry), MAX_STEPS_PER_FRAME);
        carry -= Math.floor(carry);
        while (n-- > 0 && machine.state === 'running') if (!stepOnce()) break;
      }
      stepMs = performance.now() - t0;
      showStats();
      dirty = true;
    }
    if (dirty) {
      const t0 = performance.now();
      const l = layers();
      boards.aco.draw(world.views.aco, { ...l, jps: false }, null, world.smoothed.aco);
      boards.jpiaco.draw(world.views.jpiaco, l, l.jps ? world.jps : null, world.smoothed.jpiaco || world.jpsSmoothed);
      // The explained ant's path so far and its candidates, over its board; a panel of
      // ants that have walked on (a step, a run, a change of map) closes.
      if (explain.open && (!canExplain() || explain.shownAt !== world.iteration() || explain.generation !== world.mapGeneration)) explain.hide();
      if (explain.open) explain.overlay(boards[explain.board]);
      chart.draw(world.history, world.optimal(), world.iterations(), world.edits, world.optimumPoints);
      drawMs = performance.now() - t0;
      dirty = false;
    }
    requestAnimationFrame(frame);
  }

  // ---- controls ----
  $('play').addEventListener('click', play);
  $('pause').addEventListener('click', pause);
  $('step').addEventListener('click', step);
  $('reset').addEventListener('click', reset);
  document.addEventListener('keydown', (ev) => {
    const t = ev.target;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA')) return;
    if (ev.key === ' ') {
      ev.preventDefault();
      if (machine.state === 'running') pause(); else play();
    } else if (ev.key === 's' || ev.key === 'S' || ev.key === 'ArrowRight') {
      ev.preventDefault();
      step();
    } else if (ev.key === 'r' || ev.key === 'R') {
      ev.preventDefault();
      reset();
    }
  });
  for (const id of ['layer-pheromone', 'layer-jps', 'layer-ants', 'layer-best', 'layer-smooth']) {
    $(id).addEventListener('change', () => { dirty = true; });
  }

  // ---- editing ----
  // A stroke during a run (running or paused) keeps it going: the colonies take the changed
  // map at their next step, the exact search reruns and the chart's optimum line moves.
  let strokeFrom = null;
  // Undo and redo, one stroke (or marker drag) at a time: snapshots of map and endpoints.
  const undoStack = [];
  const redoStack = [];
  const MAX_UNDO = 200;
  function syncUndo() {
    $('undo').disabled = !undoStack.length;
    $('redo').disabled = !redoStack.length;
  }
  function forgetHistory() {
    undoStack.length = 0;
    redoStack.length = 0;
    syncUndo();
  }
  /** After a change of map or endpoints: the run goes on if there is one, else a fresh start. */
  function edited(what) {
    if (world.iteration() > 0 && ['running', 'paused'].includes(machine.state)) {
      try {
        const r = world.runJps();
        // The colonies take the change now: the chart marks it with the new optimum.
        if (r.found) world.applyEdits();
        setStatus(r.found
          ? `${what} at iteration ${world.iteration()}: the optimum is now ${r.length.toFixed(4)}; the run goes on.`
          : `${what} at iteration ${world.iteration()}: no path from S to G.`, r.found ? 'ok' : 'info');
      } catch (e) {
        alerts.raise('error', e.message);
      }
      persist();
      showStats();
      dirty = true;
    } else {
      world.clearRun();
      mapChanged(`${what}.`);
    }
  }
  function undoRedo(from, to, what) {
    if (!from.length || machine.state === 'editing') return;
    if (from[from.length - 1].gen !== (world.mapGeneration || 0)) {
      forgetHistory();
      return;
    }
    const snap = from.pop();
    to.push(world.snapshot());
    world.restore(snap);
    syncUndo();
    edited(what);
  }
  const undo = () => undoRedo(undoStack, redoStack, 'Undone');
  const redo = () => undoRedo(redoStack, undoStack, 'Redone');
  $('undo').addEventListener('click', undo);
  $('redo').addEventListener('click', redo);
  document.addEventListener('keydown', (ev) => {
    if (!(ev.ctrlKey || ev.metaKey) || (ev.key !== 'z' && ev.key !== 'Z' && ev.key !== 'y')) return;
    ev.preventDefault();
    if (ev.key === 'y' || ev.shiftKey) redo(); else undo();
  });
  const pointerHooks = {
    tool: () => $('tool').value,
    begin: () => {
      const now = world.snapshot();
      if (undoStack.length && undoStack[undoStack.length - 1].gen !== now.gen) forgetHistory();
      undoStack.push(now);
      if (undoStack.length > MAX_UNDO) undoStack.shift();
      redoStack.length = 0;
      syncUndo();
      strokeFrom = world.iteration() > 0 && ['running', 'paused'].includes(machine.state) ? machine.state : null;
      machine.send('edit');
    },
    changed: () => { if (!strokeFrom) world.clearRun(); dirty = true; },
    end: () => {
      if (!strokeFrom) {
        machine.send('done');
        mapChanged();
        return;
      }
      machine.send(strokeFrom === 'running' ? 'resume' : 'resumePaused');
      strokeFrom = null;
      edited('Map changed');
    },
    error: (e) => alerts.raise('error', e.message),
  };
  // ---- explain a move ----
  // When paused (or finished), "Explain a move" opens the panel on JPIACO's first ant; while
  // it is open, a click on a board explains the move an ant of that board made there.
  const explain = new ExplainPanel(world, $('explain-panel'), () => { dirty = true; });
  const canExplain = () => ['paused', 'finished'].includes(machine.state) && world.iteration() > 0;
  $('explain').addEventListener('click', () => {
    if (!canExplain()) {
      setStatus('Pause the run (or step once) to explain a move of the last iteration.', 'error');
      return;
    }
    try {
      explain.show('jpiaco', 0, 0);
      setStatus('Explaining ant 1 of JPIACO: "Next move" walks it on; click a cell of any ant\'s path on either board to explain that move.');
    } catch (e) {
      alerts.raise('error', e.message);
    }
  });
  const pickOn = (name) => (x, y) => {
    if (!explain.open || !canExplain()) return false;
    try {
      if (!explain.showAt(name, x, y)) setStatus(`No ant of the last iteration walked through (${x}, ${y}) on this board.`, 'error');
    } catch (e) {
      alerts.raise('error', e.message);
    }
    return true;
  };
  attachPointer(boards.jpiaco, world, { ...pointerHooks, pick: pickOn('jpiaco') });
  attachPointer(boards.aco, world, { ...pointerHooks, pick: pickOn('aco') });

  // ---- parameters ----
  const panel = new ParamsPanel($('params-form'), world, () => mapChanged());
  $('new-seed').addEventListener('click', () => {
    const seed = wasm.Planner.freshSeed();
    world.setParams({ seed });
    panel.refresh();
    mapChanged(`New seed ${seed} for both colonies.`);
  });
  // One checkbox per switch, labelled from the schema.
  for (const spec of SCHEMA.filter((s) => SWITCHES.includes(s.name))) {
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.id = `sw-${spec.name}`;
    box.dataset.param = spec.name;
    label.title = spec.meaning;
    label.append(box, ` ${spec.label}`);
    $('improvements').append(label);
  }
  function syncSwitches() {
    const p = world.params();
    for (const k of SWITCHES) $(`sw-${k}`).checked = p[k];
  }
  for (const k of SWITCHES) {
    $(`sw-${k}`).addEventListener('change', (ev) => {
      world.setParams({ [k]: ev.target.checked });
      mapChanged(`${ev.target.parentElement.textContent.trim()} ${ev.target.checked ? 'on' : 'off'} for JPIACO.`);
    });
  }

  // ---- maps ----
  const size = () => [Number($('map-w').value), Number($('map-h').value)];
  $('density').addEventListener('input', () => { $('density-out').textContent = `${$('density').value}%`; });

  /** The status line's note on a passage carved to join S and G ('' when none was). */
  const carvedNote = (n) => (n > 0 ? ` — carved a passage through ${n} wall${n === 1 ? '' : 's'} to connect S and G` : '');

  async function loadPreset(name) {
    let carved = 0;
    try {
      if (name === 'classic20' || name === 'arena') {
        const file = name === 'classic20' ? 'maps/classic20.txt' : 'maps/arena.map';
        const res = await fetch(file);
        if (!res.ok) throw new Error(`could not fetch ${file} (${res.status})`);
        world.loadText(await res.text());
      } else {
        const [w, h] = size();
        const seed = Math.floor(Math.random() * 2 ** 31);
        const density = Number($('density').value) / 100;
        if (name === 'empty') world.loadEmpty(w, h);
        else if (name === 'random') carved = world.loadRandom(w, h, density, seed);
        else if (name === 'blocks') carved = world.loadBlocks(w, h, density, seed);
        else if (name === 'rooms') carved = world.loadRooms(w, h, seed);
        else if (name === 'maze') world.loadMaze(w, h, seed);
      }
      mapChanged();
      alerts.clear('file');
      const opt = world.optimal();
      setStatus(`Loaded preset ${$('preset').selectedOptions[0].textContent} (${world.width()}x${world.height()})${opt == null ? ' — goal unreachable' : `, optimal length ${opt.toFixed(4)}`}${carvedNote(carved)}.`, 'ok');
    } catch (e) {
      alerts.raise('file', `Preset not loaded: ${e.message}. The current map is kept.`);
    } finally {
      countLoad();
    }
  }
  $('preset').addEventListener('change', () => loadPreset($('preset').value));
  $('apply-preset').addEventListener('click', () => loadPreset($('preset').value));

  async function openFile(file) {
    if (!file) return;
    try {
      if (file.size > MAX_FILE_BYTES) {
        alerts.raise('file', `${file.name} is ${(file.size / 1048576).toFixed(1)} MB; the largest map file accepted is 40 MB. The current map is kept.`);
        return;
      }
      try {
        world.loadText(await file.text());
      } catch (e) {
        alerts.raise('file', `${file.name} was not loaded: ${e.message}. The current map is kept.`);
        return;
      }
      mapChanged();
      alerts.clear('file');
      setStatus(`Opened ${file.name} (${world.width()}x${world.height()}).`, 'ok');
    } finally {
      countLoad();
    }
  }
  $('file').addEventListener('change', (ev) => {
    openFile(ev.target.files[0]);
    ev.target.value = '';
  });
  for (const el of [$('grid'), $('grid-aco'), $('drop')]) {
    el.addEventListener('dragover', (ev) => { ev.preventDefault(); el.classList.add('drag-over'); });
    el.addEventListener('dragleave', () => el.classList.remove('drag-over'));
    el.addEventListener('drop', (ev) => {
      ev.preventDefault();
      el.classList.remove('drag-over');
      openFile(ev.dataTransfer.files[0]);
    });
  }

  function download(text, name) {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([text], { type: 'text/plain' }));
    a.download = name;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }
  $('export-csv').addEventListener('click', () => download(world.curveCsv(), 'jpiaco-curves.csv'));
  // ---- exports for a lab report, and reopening a run ----
  function downloadBlob(blob, name) {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = name;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }
  const savePng = (canvas, name) => canvas.toBlob((b) => (b ? downloadBlob(b, name) : alerts.raise('export', `${name} could not be made.`)), 'image/png');
  const on = (id, f) => { const el = $(id); if (el) el.addEventListener('click', f); };
  on('export-chart-svg', () => downloadBlob(new Blob([chart.toSvg()], { type: 'image/svg+xml' }), 'jpiaco-chart.svg'));
  on('export-chart-png', () => savePng($('chart'), 'jpiaco-chart.png'));
  on('export-board-aco', () => savePng($('grid-aco'), 'jpiaco-board-aco.png'));
  on('export-board-jpiaco', () => savePng($('grid'), 'jpiaco-board-jpiaco.png'));
  on('export-report', () => {
    try {
      downloadBlob(new Blob([world.runReport()], { type: 'application/json' }), 'jpiaco-run.json');
      alerts.clear('export');
      setStatus(`Saved the run report (${world.iteration()} iterations); "Open run report" runs it again exactly.`, 'ok');
    } catch (e) {
      alerts.raise('export', `No run report: ${e.message}`);
    }
  });
  async function openReport(file) {
    if (!file) return;
    try {
      await reopen(file);
    } finally {
      countLoad();
    }
  }
  async function reopen(file) {
    const limit = wasm.Planner.maxReportBytes();
    if (file.size > limit) {
      alerts.raise('report', `${file.name} is ${(file.size / 1048576).toFixed(1)} MB; the largest run report accepted is ${limit / 1048576} MB. The current map and run are kept.`);
      return;
    }
    let check;
    try {
      check = world.openReport(await file.text());
    } catch (e) {
      alerts.raise('report', `${file.name} was not opened: ${e.message}. The current map and run are kept.`);
      return;
    }
    machine.send('reset');
    machine.send('step');
    if (world.iteration() >= world.iterations()) machine.send('finish');
    panel.refresh();
    syncSwitches();
    forgetHistory();
    layout();
    persist();
    showStats();
    dirty = true;
    const bests = world.names.map((n) => `${n} best ${fmt(world.last[n] && world.last[n].bestLength)}`).join(', ');
    if (check.reproduced) {
      alerts.clear('report');
      setStatus(`Opened ${file.name}: ${check.iterations} iterations run again, reproduced exactly (${bests}).`, 'ok');
    } else {
      alerts.raise('report', `Opened ${file.name}: run again, but it differs from the report: ${check.difference}.`);
      setStatus(`Opened ${file.name}: ${check.iterations} iterations run again (${bests}).`);
    }
  }
  const reportInput = $('open-report');
  if (reportInput) {
    reportInput.addEventListener('change', (ev) => {
      openReport(ev.target.files[0]);
      ev.target.value = '';
    });
  }
  $('download-map').addEventListener('click', () => download(world.toMapText('movingai'), 'jpiaco.map'));
  $('download-matrix').addEventListener('click', () => download(world.toMapText('matrix'), 'jpiaco.txt'));
  $('clear').addEventListener('click', () => { world.clear(); mapChanged('Walls cleared.'); });
  $('share').addEventListener('click', async () => {
    const url = `${location.origin}${location.pathname}#${world.toLink()}`;
    storage.writeHash(world.toLink());
    try {
      await navigator.clipboard.writeText(url);
      setStatus('Share link copied to the clipboard.', 'ok');
    } catch {
      setStatus('The share link is in the address bar (the clipboard is not available here).', 'ok');
    }
  });

  // ---- restore ----
  // A link or saved map that cannot be read raises `restore`, which only a dismiss clears.
  const unread = [];
  let fromLink = false;
  const hash = storage.readHash();
  if (hash) {
    try {
      world.loadLink(hash);
      fromLink = true;
    } catch (e) {
      unread.push(`The link is broken (${e.message}); it was not loaded.`);
    }
  }
  if (!fromLink) {
    const saved = storage.load();
    if (saved.error) {
      // The save that follows fails too: one storage warning.
      storageWarned = true;
      alerts.raise('storage', saved.error);
    }
    if (saved.link) {
      try {
        world.loadLink(saved.link);
      } catch (e) {
        await loadPreset('classic20');
        unread.push(`The saved map could not be read (${e.message}); loaded the classic map.`);
      }
    } else {
      await loadPreset('classic20');
    }
  }
  if (unread.length) alerts.raise('restore', unread.join(' '));
  panel.refresh();
  syncSwitches();
  mapChanged();
  if (fromLink) setStatus('Loaded the map from the link.', 'ok');

  // Hooks for tests and the console.
  window.jpiacoPage = {
    world, machine,
    fps: () => frameTimes.length,
    drawMs: () => drawMs,
    /** Time the last running frame spent stepping the colonies, in ms. */
    stepMs: () => stepMs,
    /** Loads a generated random map (as the preset does, with a chosen seed); returns the walls carved. */
    loadRandom: (w, h, density, seed) => { const n = world.loadRandom(w, h, density, seed); mapChanged(); return n; },
    /** The same for the block obstacles and rooms presets. */
    loadBlocks: (w, h, density, seed) => { const n = world.loadBlocks(w, h, density, seed); mapChanged(); return n; },
    loadRooms: (w, h, seed) => { const n = world.loadRooms(w, h, seed); mapChanged(); return n; },
    setSpeed: (v) => { $('speed').value = String(v); $('speed').dispatchEvent(new Event('input')); },
  };
  document.body.dataset.ready = 'true';
  requestAnimationFrame(frame);
}

main().catch((e) => alerts.raise('error', `The planner could not start: ${e.message}`));
