// Table 2 for the variants: the rows `jpiaco compare --variants` prints, computed from a copy
// of the page's map (its share link). Off the page's thread in a module worker
// (table2-worker.js); in the one-file page, which may start no worker (opened from disk, its
// policy has no worker-src), on the page's thread behind the same messages.
import { isOnePage } from './assets.js';

/** Table 2's JSON for `link`'s map and settings, variants `names`, `seeds` seeds per row. */
export function table2Json(Planner, { link, names, seeds }) {
  const planner = new Planner(1, 1);
  try {
    planner.loadLink(link);
    planner.setVariants(names);
    return planner.compareBoards(seeds);
  } finally {
    planner.free();
  }
}

/** How long the same-thread stand-in waits before it takes the thread: the page paints its "Computing" status first. */
const PAINT_FIRST_MS = 50;

/** Answers a worker's messages on the page's thread, a moment after each message. */
class SameThread {
  constructor(Planner) {
    this.Planner = Planner;
    this.onmessage = null;
    this.onerror = null;
    this.ended = false;
  }

  postMessage(data) {
    setTimeout(() => {
      if (this.ended) return;
      let reply;
      try {
        reply = { id: data.id, json: table2Json(this.Planner, data) };
      } catch (e) {
        reply = { id: data.id, error: e && e.message ? e.message : String(e) };
      }
      if (!this.ended && this.onmessage) this.onmessage({ data: reply });
    }, PAINT_FIRST_MS);
  }

  terminate() { this.ended = true; }
}

/** Whether Table 2 runs off the page's thread here. */
export const offThread = () => !isOnePage();

/** A worker for Table 2 (messages as table2-worker.js takes them), or its same-thread stand-in. */
export function table2Worker(wasm) {
  if (!offThread()) return new SameThread(wasm.Planner);
  return new Worker(new URL('./table2-worker.js', import.meta.url), { type: 'module' });
}
