// Where maps and runs come from and go to: the presets, map files (the picker or a drop),
// the downloads (map, matrix, curves, chart and board images, the run report), opening a
// run report, the share link, and the map restored at the start from the link or storage.

import * as storage from './storage.js';
import { $, fmt, plural } from './view.js';

/** Largest file the page reads (the parser's own limit is the same). */
const MAX_FILE_BYTES = 40 * 1024 * 1024;

/** Counts a finished load (a preset, a map file, a run report; loaded or refused) for tests. */
function countLoad() {
  document.body.dataset.loads = String(Number(document.body.dataset.loads || 0) + 1);
}

/** The status line's note on a passage carved to join S and G ('' when none was). */
const carvedNote = (n) => (n > 0 ? ` — carved a passage through ${n} wall${n === 1 ? '' : 's'} to connect S and G` : '');

function downloadBlob(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

export const downloadText = (text, name) => downloadBlob(new Blob([text], { type: 'text/plain' }), name);

export class Files {
  /** `controller`: told of every map loaded (`mapChanged`) and run report opened (`reportOpened`). */
  constructor({ world, view, controller, saver }) {
    this.world = world;
    this.view = view;
    this.alerts = view.alerts;
    this.controller = controller;
    this.saver = saver;
  }

  /** The map size fields' values. */
  size() { return [Number($('map-w').value), Number($('map-h').value)]; }

  /** The presets the page offers (the options of the preset menu). */
  presetNames() { return Array.from($('preset').options, (o) => o.value); }

  /**
   * Loads preset `name`; `opts` (a lesson's map) may set `width`, `height`, `density` and
   * `seed` of a generated map, which else come from the map form and a fresh seed.
   */
  async loadPreset(name, opts = {}) {
    const world = this.world;
    let carved = 0;
    try {
      if (!this.presetNames().includes(name)) throw new Error(`no preset "${name}"; the presets are ${this.presetNames().join(', ')}`);
      if (opts.width != null) $('map-w').value = String(opts.width);
      if (opts.height != null) $('map-h').value = String(opts.height);
      if (opts.density != null) $('density').value = String(Math.round(opts.density * 100));
      $('preset').value = name;
      // Rust makes every preset (the two map files are built into it), so a lesson's map
      // is the one `jpiaco lesson check` runs on.
      const [w, h] = this.size();
      const seed = opts.seed ?? Math.floor(Math.random() * 2 ** 31);
      carved = world.loadPreset(name, w, h, opts.density ?? Number($('density').value) / 100, seed);
      this.controller.mapChanged();
      this.alerts.clear('file');
      const opt = world.optimal();
      const label = $('preset').selectedOptions[0].textContent.replace(/\s*\(\d+x\d+\)$/, '');
      this.view.setStatus(`Loaded preset ${label} (${world.width()}x${world.height()})${opt == null ? ' — goal unreachable' : `, optimal length ${opt.toFixed(4)}`}${carvedNote(carved)}.`, 'ok');
      return true;
    } catch (e) {
      this.alerts.raise('file', `Preset not loaded: ${e.message}. The current map is kept.`);
      return false;
    } finally {
      countLoad();
    }
  }

  /** A `.map` or matrix file (picked or dropped); a bad one is refused and the map kept. */
  async openFile(file) {
    if (!file) return;
    try {
      if (file.size > MAX_FILE_BYTES) {
        this.alerts.raise('file', `${file.name} is ${(file.size / 1048576).toFixed(1)} MB; the largest map file accepted is 40 MB. The current map is kept.`);
        return;
      }
      try {
        this.world.loadText(await file.text());
      } catch (e) {
        this.alerts.raise('file', `${file.name} was not loaded: ${e.message}. The current map is kept.`);
        return;
      }
      this.controller.mapChanged();
      this.alerts.clear('file');
      this.view.setStatus(`Opened ${file.name} (${this.world.width()}x${this.world.height()}).`, 'ok');
    } finally {
      countLoad();
    }
  }

  downloadMap() {
    downloadText(this.world.toMapText('movingai'), 'jpiaco.map');
    // The .map form has no letter for a cost: say what the file leaves out.
    if (this.world.costs()) this.view.setStatus('Saved jpiaco.map without the terrain: the .map form has no costs ("Download matrix" keeps them).', 'info');
  }

  downloadMatrix() { downloadText(this.world.toMapText('matrix'), 'jpiaco.txt'); }

  exportCsv() { downloadText(this.world.curveCsv(), 'jpiaco-curves.csv'); }

  exportChartSvg() { downloadBlob(new Blob([this.view.chart.toSvg()], { type: 'image/svg+xml' }), 'jpiaco-chart.svg'); }

  /** A canvas (the chart, a board) as a PNG file. */
  savePng(canvas, name) {
    canvas.toBlob((b) => (b ? downloadBlob(b, name) : this.alerts.raise('export', `${name} could not be made.`)), 'image/png');
  }

  async exportReport() {
    try {
      downloadBlob(new Blob([await this.world.runReport()], { type: 'application/json' }), 'jpiaco-run.json');
      this.alerts.clear('export');
      this.view.setStatus(`Saved the run report (${plural(this.world.iteration(), 'iteration')}); "Open run report" runs it again exactly.`, 'ok');
    } catch (e) {
      this.alerts.raise('export', `No run report: ${e.message}`);
    }
  }

  async openReport(file) {
    if (!file) return;
    try {
      await this.reopen(file);
    } finally {
      countLoad();
    }
  }

  async reopen(file) {
    const world = this.world;
    const limit = world.wasm.Planner.maxReportBytes();
    if (file.size > limit) {
      this.alerts.raise('report', `${file.name} is ${(file.size / 1048576).toFixed(1)} MB; the largest run report accepted is ${limit / 1048576} MB. The current map and run are kept.`);
      return;
    }
    let check;
    try {
      check = world.openReport(await file.text());
    } catch (e) {
      this.alerts.raise('report', `${file.name} was not opened: ${e.message}. The current map and run are kept.`);
      return;
    }
    this.controller.reportOpened();
    const bests = world.names.map((n) => `${n} best ${fmt(world.last[n] && world.last[n].bestLength)}`).join(', ');
    if (check.reproduced) {
      this.alerts.clear('report');
      this.view.setStatus(`Opened ${file.name}: ${plural(check.iterations, 'iteration')} run again, reproduced exactly (${bests}).`, 'ok');
    } else {
      this.alerts.raise('report', `Opened ${file.name}: run again, but it differs from the report: ${check.difference}.`);
      this.view.setStatus(`Opened ${file.name}: ${plural(check.iterations, 'iteration')} run again (${bests}).`);
    }
  }

  /** "Copy share link": the link goes in the address bar and, where allowed, the clipboard. */
  async share() {
    if (await storage.shareHash(this.world.toLink())) this.view.setStatus('Share link copied to the clipboard.', 'ok');
    else this.view.setStatus('The share link is in the address bar (the clipboard is not available here).', 'ok');
  }

  /**
   * At the start: the map from the link, else the saved one, else the classic map. A link or
   * saved map that cannot be read raises `restore`, which only a dismiss clears.
   */
  async restore() {
    const unread = [];
    let fromLink = false;
    const hash = storage.readHash();
    // A lesson link opens its lesson after the map is restored (lesson.js).
    if (hash && !/^(lesson|lessondata)=/.test(hash)) {
      try {
        this.world.loadLink(hash);
        fromLink = true;
      } catch (e) {
        unread.push(`The link is broken (${e.message}); it was not loaded.`);
      }
    }
    if (!fromLink) {
      const saved = storage.load();
      // The save that follows fails too: one storage warning.
      if (saved.error) this.saver.warn(saved.error);
      if (saved.link) {
        try {
          this.world.loadLink(saved.link);
        } catch (e) {
          await this.loadPreset('classic20');
          unread.push(`The saved map could not be read (${e.message}); loaded the classic map.`);
        }
      } else {
        await this.loadPreset('classic20');
      }
    }
    if (unread.length) this.alerts.raise('restore', unread.join(' '));
    this.view.showParams();
    this.controller.mapChanged();
    if (fromLink) this.view.setStatus('Loaded the map from the link.', 'ok');
  }
}
