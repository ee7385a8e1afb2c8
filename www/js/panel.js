// The page's inputs bound to what they do: the run controls and keys to the controller, the
// map and export buttons and file pickers to files, the layers and speed to the view, the
// pointer on each board to strokes (or to "Explain a move" picks). It binds only and keeps
// no state; the one document `keydown` listener is here.

import { attachPointer } from './pointer.js';
import { $ } from './view.js';

/** Fields whose own keys S, → and R are (typing, a slider's arrows, a list). */
const FIELDS = new Set(['INPUT', 'SELECT', 'TEXTAREA']);
/**
 * The fields that take Space themselves: text fields (typing), lists and check boxes (whose
 * only key Space is). Anywhere else (a board, a button, a slider, the page) Space plays and
 * pauses.
 */
const SPACE_INPUTS = new Set(['text', 'number', 'search', 'email', 'url', 'tel', 'password', 'checkbox', 'radio', 'file']);
const ownsKey = (el, key) => {
  if (!el) return false;
  if (el.isContentEditable) return true;
  if (key !== ' ') return FIELDS.has(el.tagName);
  return el.tagName === 'SELECT' || el.tagName === 'TEXTAREA' || (el.tagName === 'INPUT' && SPACE_INPUTS.has(el.type));
};

export function bindPanel({ world, view, controller, files, lesson, variants }) {
  const click = (id, f) => { const el = $(id); if (el) el.addEventListener('click', f); };

  // ---- run controls and keys ----
  for (const event of ['play', 'pause', 'step', 'reset']) click(event, () => controller.send(event));
  click('explain', () => controller.explainMove());
  click('undo', () => controller.send('undo'));
  click('redo', () => controller.send('redo'));
  document.addEventListener('keydown', (ev) => {
    // Undo and redo (Ctrl+Z; Ctrl+Shift+Z or Ctrl+Y), in any field too.
    if ((ev.ctrlKey || ev.metaKey) && (ev.key === 'z' || ev.key === 'Z' || ev.key === 'y')) {
      ev.preventDefault();
      controller.send(ev.key === 'y' || ev.shiftKey ? 'redo' : 'undo');
      return;
    }
    if (ownsKey(ev.target, ev.key)) return;
    const event = { ' ': 'toggle', s: 'step', S: 'step', ArrowRight: 'step', r: 'reset', R: 'reset' }[ev.key];
    if (!event) return;
    ev.preventDefault();
    // A held Space would play and pause at the key's repeat rate.
    if (ev.repeat && event === 'toggle') return;
    controller.send(event);
  });
  $('speed').addEventListener('input', () => { view.showSpeed(); controller.speedChanged(); });
  for (const id of ['layer-pheromone', 'layer-jps', 'layer-ants', 'layer-best', 'layer-smooth']) {
    $(id).addEventListener('change', () => view.invalidate());
  }

  // ---- the boards: strokes, marker drags, explain picks ----
  const hooks = (name) => ({
    tool: () => $('tool').value,
    cost: () => Number($('terrain-cost').value),
    begin: () => controller.send('edit'),
    changed: () => controller.strokeChanged(),
    end: () => controller.strokeEnded(),
    error: (e) => view.alerts.raise('error', e.message),
    pick: (x, y) => controller.send('pick', name, x, y),
    hover: (x, y, note) => view.showCell(name, x, y, note),
    redraw: () => view.invalidate(),
  });
  for (const name of world.names) attachPointer(view.boards[name], world, hooks(name));

  // ---- parameters and switches ----
  view.params.bind(() => controller.mapChanged());
  click('new-seed', () => {
    const seed = world.wasm.Planner.freshSeed();
    world.setParams({ seed });
    view.params.refresh();
    controller.mapChanged(`New seed ${seed} for both colonies.`);
  });
  for (const k of world.switches) {
    $(`sw-${k}`).addEventListener('change', (ev) => {
      world.setParams({ [k]: ev.target.checked });
      controller.mapChanged(`${ev.target.parentElement.textContent.trim()} ${ev.target.checked ? 'on' : 'off'} for JPIACO.`);
    });
  }

  // ---- switch presets, every parameter back to its default ----
  for (const b of $('switch-presets').querySelectorAll('button')) {
    b.addEventListener('click', () => {
      const name = b.dataset.preset;
      const p = name === 'defaults'
        ? Object.fromEntries(world.schema.map((s) => [s.name, s.default]))
        : world.planner.presetParams(name);
      world.setParams(p);
      view.showParams();
      controller.mapChanged(name === 'defaults' ? 'Every parameter is back to its default.' : `${b.title}: set for JPIACO.`);
    });
  }

  // ---- variants side by side ----
  click('variants-run', () => variants.start());
  click('variants-stop', () => variants.stop());
  click('variants-table', () => variants.computeTable());
  window.addEventListener('resize', () => { variants.layout(); variants.draw(); });
  for (const id of ['layer-pheromone', 'layer-jps', 'layer-ants', 'layer-best', 'layer-smooth']) {
    $(id).addEventListener('change', () => variants.draw());
  }

  // ---- the lesson ----
  click('lesson-start', () => lesson.startBuiltIn());
  $('lesson-file').addEventListener('change', (ev) => {
    lesson.openFile(ev.target.files[0]);
    ev.target.value = '';
  });
  click('lesson-run', () => lesson.run());
  click('lesson-next', () => lesson.next());
  click('lesson-prev', () => lesson.prev());
  click('lesson-close', () => lesson.close());
  click('lesson-link', () => lesson.share());

  // ---- maps ----
  $('density').addEventListener('input', () => { $('density-out').textContent = `${$('density').value}%`; });
  $('preset').addEventListener('change', () => files.loadPreset($('preset').value));
  click('apply-preset', () => files.loadPreset($('preset').value));
  $('file').addEventListener('change', (ev) => {
    files.openFiles(ev.target.files);
    ev.target.value = '';
  });
  for (const el of [$('grid'), $('grid-aco'), $('drop')]) {
    el.addEventListener('dragover', (ev) => { ev.preventDefault(); el.classList.add('drag-over'); });
    el.addEventListener('dragleave', () => el.classList.remove('drag-over'));
    el.addEventListener('drop', (ev) => {
      ev.preventDefault();
      el.classList.remove('drag-over');
      files.openFiles(ev.dataTransfer.files);
    });
  }
  click('clear', () => { world.clear(); controller.mapChanged('Walls and terrain cleared.'); });
  click('download-map', () => files.downloadMap());
  click('download-matrix', () => files.downloadMatrix());
  click('download-ros', () => files.downloadRos());
  click('export-world-csv', () => files.exportWorldCsv());
  click('export-world-path', () => files.exportWorldPath());
  click('share', () => files.share());

  // ---- exports for a lab report, and reopening a run ----
  click('export-csv', () => files.exportCsv());
  click('export-chart-svg', () => files.exportChartSvg());
  click('export-chart-png', () => files.savePng($('chart'), 'jpiaco-chart.png'));
  click('export-board-aco', () => files.savePng($('grid-aco'), 'jpiaco-board-aco.png'));
  click('export-board-jpiaco', () => files.savePng($('grid'), 'jpiaco-board-jpiaco.png'));
  click('export-report', () => files.exportReport());
  const reportInput = $('open-report');
  if (reportInput) {
    reportInput.addEventListener('change', (ev) => {
      files.openReport(ev.target.files[0]);
      ev.target.value = '';
    });
  }
}
