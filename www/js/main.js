// Boots the page: waits for the wasm module, builds the world, the view, the history and
// the controller, binds the page's inputs to them (panel.js), restores the map and starts
// the frame loop. What the controls do is in controller.js, what is shown in view.js.

import { World } from './world.js';
import { View, $ } from './view.js';
import { Alerts } from './alerts.js';
import { History } from './history.js';
import { ExplainPanel } from './explain.js';
import { Saver } from './storage.js';
import { Controller } from './controller.js';
import { Files } from './files.js';
import { bindPanel } from './panel.js';
import { Lesson } from './lesson.js';
import { Variants } from './variants.js';
import { bindChartControls } from './chart-controls.js';

function bindings() {
  return new Promise((resolve) => {
    if (window.wasmBindings && window.wasmBindings.Planner) resolve(window.wasmBindings);
    else addEventListener('TrunkApplicationStarted', () => resolve(window.wasmBindings), { once: true });
  });
}

/** What the user must act on, by kind (docs/page.md, "Messages"); made first so a failed start shows. */
const alerts = new Alerts($('alerts'));

async function main() {
  const wasm = await bindings();
  const world = new World(wasm);
  const view = new View(world, alerts);
  const saver = new Saver(world, alerts);
  const history = new History(world, (canUndo, canRedo) => view.showHistory(canUndo, canRedo));
  const explain = new ExplainPanel(world, $('explain-panel'), () => view.invalidate());
  const controller = new Controller({ world, view, history, saver, explain });
  explain.onError = (e) => alerts.raise('error', e.message);
  // Where the colonies step (tests and the console read it): "workers", or "page" and why.
  document.body.dataset.colonies = world.sameThreadReason ? 'page' : 'workers';
  const files = new Files({ world, view, controller, saver });
  const lesson = new Lesson({ world, view, controller, files });
  const pauseMain = () => { if (controller.machine.state === 'running') controller.send('pause'); };
  const variants = new Variants({ world, wasm, layers: () => view.layers(), pauseMain });
  bindPanel({ world, view, controller, files, lesson, variants });
  view.chartControls = bindChartControls({ world, redraw: () => { view.invalidate(); variants.draw(); } });
  await files.restore();
  if (Lesson.linked()) await lesson.openLinked();

  // Hooks for tests and the console.
  const loaded = (n) => { controller.mapChanged(); return n; };
  window.jpiacoPage = {
    world,
    lesson,
    variants,
    machine: controller.machine,
    fps: () => controller.fps(),
    drawMs: () => view.drawMs,
    /**
     * Whether the run stands where the page asked and the stats show it: with the colonies
     * in workers, a Step or a pause is answered a moment later (tests wait on this).
     */
    settled: () => world.settled() && !controller.statsDue && !view.dirty,
    /** Time the last running frame spent stepping the colonies, in ms. */
    stepMs: () => controller.stepMs,
    /** Loads a generated random map (as the preset does, with a chosen seed); returns the walls carved. */
    loadRandom: (w, h, density, seed) => loaded(world.loadRandom(w, h, density, seed)),
    /** The same for the block obstacles, rooms and terrain presets. */
    loadBlocks: (w, h, density, seed) => loaded(world.loadBlocks(w, h, density, seed)),
    loadRooms: (w, h, seed) => loaded(world.loadRooms(w, h, seed)),
    loadMud: (w, h, seed) => loaded(world.loadMud(w, h, seed)),
    loadRiver: (w, h, seed) => loaded(world.loadRiver(w, h, seed)),
    setSpeed: (v) => { $('speed').value = String(v); $('speed').dispatchEvent(new Event('input')); },
  };
  document.body.dataset.ready = 'true';
  // The start watchdog (index.html) may have said "not started yet" on a slow machine.
  if ($('boot-failure').dataset.kind === 'slow') {
    $('boot-failure').hidden = true;
    delete document.body.dataset.boot;
  }
  controller.run();
}

main().catch((e) => alerts.raise('error', `The planner could not start: ${e.message}`));
