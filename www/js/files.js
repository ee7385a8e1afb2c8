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

/**
 * A PNG map image as the bytes of a binary PGM (P5, 8 bits), the form Rust reads: each
 * pixel's grey is the mean of its red, green and blue (map images are grey already).
 */
async function pngAsPgm(file) {
  const bitmap = await createImageBitmap(file);
  const canvas = document.createElement('canvas');
  canvas.width = bitmap.width;
  canvas.height = bitmap.height;
  const ctx = canvas.getContext('2d');
  ctx.drawImage(bitmap, 0, 0);
  const rgba = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
  const header = new TextEncoder().encode(`P5\n${bitmap.width} ${bitmap.height}\n255\n`);
  const out = new Uint8Array(header.length + bitmap.width * bitmap.height);
  out.set(header);
  for (let i = 0, j = header.length; i < rgba.length; i += 4, j++) out[j] = Math.round((rgba[i] + rgba[i + 1] + rgba[i + 2]) / 3);
  return out;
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

  /**
   * The files picked or dropped together: a ROS map (its YAML and the image it names, or
   * the YAML now and the image next), else the first file as a `.map` or matrix file.
   */
  async openFiles(files) {
    const list = Array.from(files || []);
    const yaml = list.find((f) => /\.ya?ml$/i.test(f.name));
    const image = list.find((f) => /\.(pgm|png)$/i.test(f.name));
    if (yaml || (image && this.pendingRos)) return this.openRos(yaml, image);
    return this.openFile(list[0]);
  }

  /**
   * A ROS map_server map: `yaml` (null: the one opened before, waiting for its image) and
   * `image` (PGM, or PNG decoded by the browser; null: ask for the one the YAML names).
   * A bad file is refused, naming what is wrong, and the current map kept.
   */
  async openRos(yaml, image) {
    try {
      for (const f of [yaml, image]) {
        if (f && f.size > MAX_FILE_BYTES) {
          this.alerts.raise('file', `${f.name} is ${(f.size / 1048576).toFixed(1)} MB; the largest map file accepted is 40 MB. The current map is kept.`);
          return;
        }
      }
      const ros = yaml ? { name: yaml.name, text: await yaml.text() } : this.pendingRos;
      let wanted;
      try {
        wanted = this.world.wasm.Planner.rosImageName(ros.text);
      } catch (e) {
        this.pendingRos = null;
        this.alerts.raise('file', `${ros.name} was not loaded: ${e.message}. The current map is kept.`);
        return;
      }
      if (!image) {
        this.pendingRos = ros;
        this.view.setStatus(`${ros.name} names the image ${wanted}: open it next (or both files together).`, 'info');
        return;
      }
      this.pendingRos = null;
      const unknown = $('ros-unknown-free').checked ? 'free' : 'blocked';
      try {
        const pgm = /\.png$/i.test(image.name) ? await pngAsPgm(image) : new Uint8Array(await image.arrayBuffer());
        const n = this.world.loadRos(ros.text, pgm, unknown);
        const p = this.world.placement();
        this.controller.mapChanged();
        this.alerts.clear('file');
        this.view.setStatus(`Opened ${ros.name} and ${image.name} (${this.world.width()}x${this.world.height()}, ${p.resolution} m a cell; ${plural(n, 'unknown cell')} ${unknown === 'free' ? 'free' : 'as walls'}).`, 'ok');
      } catch (e) {
        this.alerts.raise('file', `${ros.name} with ${image.name} was not loaded: ${e.message}. The current map is kept.`);
      }
    } finally {
      countLoad();
    }
  }

  /** The map as a ROS map: jpiaco.yaml and the jpiaco.pgm it names. */
  downloadRos() {
    try {
      const { yaml, pgm } = this.world.toRosMap('jpiaco.pgm');
      downloadText(yaml, 'jpiaco.yaml');
      downloadBlob(new Blob([pgm], { type: 'image/x-portable-graymap' }), 'jpiaco.pgm');
      this.alerts.clear('export');
    } catch (e) {
      this.alerts.raise('export', `No ROS map: ${e.message}`);
    }
  }

  /** The robot's path (JPIACO's best, else the optimum) in metres, or why there is none. */
  robotPoses() {
    if (!this.world.placement()) throw new Error('the path in metres needs a ROS map (its resolution and origin); open one first');
    const path = this.world.robotPath();
    if (path.length === 0) throw new Error('there is no path yet');
    return { path, poses: this.world.worldPoses(path) };
  }

  /** One row per path cell: `col,row,x,y,yaw` (metres, radians). */
  exportWorldCsv() {
    try {
      const { path, poses } = this.robotPoses();
      const w = this.world.width();
      const rows = Array.from(path, (c, k) => `${c % w},${Math.floor(c / w)},${poses[3 * k]},${poses[3 * k + 1]},${poses[3 * k + 2]}`);
      downloadText(['col,row,x_m,y_m,yaw_rad', ...rows].join('\n') + '\n', 'jpiaco-path.csv');
      this.alerts.clear('export');
    } catch (e) {
      this.alerts.raise('export', `No path in metres: ${e.message}.`);
    }
  }

  /** The path shaped as a ROS `nav_msgs/Path` (frame `map`; yaw as a quaternion about z). */
  exportWorldPath() {
    try {
      const { path, poses } = this.robotPoses();
      const header = { frame_id: 'map', stamp: { sec: 0, nanosec: 0 } };
      const msg = {
        header,
        poses: Array.from(path, (_, k) => {
          const yaw = poses[3 * k + 2];
          return {
            header,
            pose: {
              position: { x: poses[3 * k], y: poses[3 * k + 1], z: 0 },
              orientation: { x: 0, y: 0, z: Math.sin(yaw / 2), w: Math.cos(yaw / 2) },
            },
          };
        }),
      };
      downloadBlob(new Blob([JSON.stringify(msg, null, 1)], { type: 'application/json' }), 'jpiaco-path.json');
      this.alerts.clear('export');
    } catch (e) {
      this.alerts.raise('export', `No path in metres: ${e.message}.`);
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
