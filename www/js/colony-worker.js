// One board of the page's comparison, or one variant of its variants view, stepped off the
// page's thread: a module worker that loads the page's wasm glue and runs a planner of that
// board alone (`keepBoard`: the classic colony or JPIACO, named and run as in the
// comparison; `setVariants([name])`: one switch preset) on a copy of the page's map. The
// page (threads.js) says how far to run; the worker walks its ants in short slices, so a
// message is read between them, and posts what a frame draws (copies, transferred) at most
// every `postEveryMs` and whenever it reaches its target. Messages in (each with the run's
// `epoch`; one of another epoch is of a run gone and is dropped):
//   init   { glue, wasm, board, kind, postEveryMs }  load the wasm, the board to run
//                                         (`kind`: "comparison" or "variant"), how often
//                                         at most a run under way posts
//   start  { epoch, link }                a fresh run on the link's map, endpoints, parameters
//   resume { epoch, report }              the board's part of a run report, run again to
//                                         its end (the run goes on from there)
//   target { epoch, target }              run up to iteration `target` (raised only)
//   hold   { epoch }                      stand still at the iteration run (the page then
//                                         places a change of map: `edit`)
//   edit   { epoch, at, cells, costs, start, goal }  the page's map, taken once iteration
//                                         `at` has run (a round under way then is dropped,
//                                         as `applyEdits` does), before any later one
//   call   { epoch, id, method, args }    a planner method's answer at the target (explain,
//                                         the run report): { type: 'reply', id, value | error }
//   stop   {}                             the run is gone
// `target` and `hold` carry the page's `seq`, and each progress the last seq taken: a
// progress says where the board stands after the page's last word only when its seq is it.
// Out: ready; progress { epoch, seq, iteration, rows, pheromone, ants, best?, smoothed?,
// seeds?, recovery, settled }; edited { epoch, record }; error { epoch, message, kind }; reply.

import { restoreMap } from './restore.js';

/** The longest slice of ant walking between two looks at the messages, in ms. */
const SLICE_MS = 12;
/** How often, at most, the progress of a run under way is posted, in ms (the page's `postEveryMs`). */
let postEveryMs = 30;

let planner = null;
let board = null;
let kind = 'comparison';
let bindings = null;
let epoch = -1;
/** The page's last `seq` taken. */
let seq = 0;
let target = 0;
let stepping = false;
/** Changes of map to take, in order, each once its iteration `at` has run. */
let edits = [];
/** Calls that came while the run was short of its target: answered once it is there. */
let calls = [];
/** Stats of the iterations run since the last post. */
let rows = [];
let bestChanged = false;
let seedsChanged = false;
let lastPost = 0;
/** A macrotask without setTimeout's clamping: the next slice after the messages queued. */
const channel = new MessageChannel();
channel.port1.onmessage = () => slice();

/** A copy of a value for posting: typed arrays out of wasm memory copied (a view would clone the whole memory). */
function detached(v) {
  if (ArrayBuffer.isView(v)) return v.slice();
  if (Array.isArray(v)) return v.map(detached);
  if (v && typeof v === 'object') return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, detached(x)]));
  return v;
}

function fail(e) {
  stepping = false;
  self.postMessage({ type: 'error', epoch, message: e && e.message ? e.message : String(e), kind: e && e.kind });
}

/** Posts what a frame draws: the rows run since the last post, pheromone, ants, and the best path when it changed. */
function post(settled) {
  const msg = { type: 'progress', epoch, seq, iteration: planner.iteration, rows, settled };
  const transfer = [];
  const pheromone = planner.pheromone(board).slice();
  msg.pheromone = pheromone;
  transfer.push(pheromone.buffer);
  const ants = planner.antPaths(board);
  msg.ants = { cells: ants.cells.slice(), offsets: ants.offsets.slice(), arrived: ants.arrived.slice() };
  transfer.push(msg.ants.cells.buffer, msg.ants.offsets.buffer, msg.ants.arrived.buffer);
  if (bestChanged) {
    const best = planner.bestPath(board).slice();
    msg.best = best;
    // Smoothing walks the best path once: only when it changed, and here, off the page's thread.
    msg.smoothed = best.length ? detached(planner.smoothPath(best)) : null;
    transfer.push(best.buffer);
  }
  if (seedsChanged) {
    msg.seeds = planner.seedCells(board).slice();
    transfer.push(msg.seeds.buffer);
  }
  const edits = planner.edits();
  msg.recovery = edits.length ? edits[edits.length - 1].recovery[0] : null;
  rows = [];
  bestChanged = false;
  seedsChanged = false;
  lastPost = performance.now();
  self.postMessage(msg, transfer);
}

function answer({ id, method, args }) {
  try {
    self.postMessage({ type: 'reply', id, value: detached(planner[method](...args)) });
  } catch (e) {
    self.postMessage({ type: 'reply', id, error: e && e.message ? e.message : String(e), kind: e && e.kind });
  }
}

/** The run at its target: what is new is posted, the calls waiting are answered. */
function settle() {
  stepping = false;
  post(true);
  const waiting = calls;
  calls = [];
  waiting.forEach(answer);
}

/** Where the run stops next: its target, or the iteration a change of map waits for. */
const stopAt = () => (edits.length ? Math.min(target, edits[0].at) : target);

/** Takes the changes of map due at the iteration run. */
function takeDue() {
  while (edits.length && edits[0].at <= planner.iteration) {
    const e = edits.shift();
    if (e.at < planner.iteration) throw new Error(`a change of map for iteration ${e.at} came after iteration ${planner.iteration}`);
    restoreMap(planner, e);
    const record = planner.applyEdits();
    bestChanged = true;
    seedsChanged = true;
    self.postMessage({ type: 'edited', epoch, record: detached(record) });
  }
}

/** One slice of the run: ants walk for up to SLICE_MS; the next slice comes after the messages. */
function slice() {
  if (!stepping) return;
  try {
    takeDue();
    const t0 = performance.now();
    while (planner.iteration < stopAt() && performance.now() - t0 < SLICE_MS) {
      const stats = planner.stepBoardsFor(Math.max(0, SLICE_MS - (performance.now() - t0)));
      if (stats === null) continue;
      const s = stats[0];
      rows.push(s);
      if (s.improved) bestChanged = true;
    }
    takeDue();
  } catch (e) {
    fail(e);
    return;
  }
  if (planner.iteration >= stopAt()) settle();
  else {
    // Only an iteration ended has something new to draw (the ants of one under way change nothing yet).
    if (rows.length && performance.now() - lastPost >= postEveryMs) post(false);
    channel.port2.postMessage(null);
  }
}

function go() {
  takeDue();
  if (planner.iteration >= stopAt()) settle();
  else if (!stepping) {
    stepping = true;
    channel.port2.postMessage(null);
  }
}

const HANDLERS = {
  async init({ glue, wasm, board: name, kind: k, postEveryMs: every }) {
    if (every > 0) postEveryMs = every;
    bindings = import(glue).then(async (m) => {
      await m.default({ module_or_path: wasm });
      return m;
    });
    const m = await bindings;
    board = name;
    kind = k || 'comparison';
    if (kind === 'variant') {
      planner = new m.Planner(1, 1);
    } else {
      planner = m.Planner.comparison(1, 1);
      planner.keepBoard(board);
    }
    self.postMessage({ type: 'ready' });
  },
  start(msg) {
    epoch = msg.epoch;
    seq = 0;
    target = 0;
    stepping = false;
    calls = [];
    rows = [];
    edits = [];
    planner.loadLink(msg.link);
    // A variant runs on the link's shared settings, as the variants view's boards do.
    if (kind === 'variant') planner.setVariants([board]);
    planner.reset();
    bestChanged = true;
    seedsChanged = true;
    post(true);
  },
  resume(msg) {
    epoch = msg.epoch;
    seq = 0;
    stepping = false;
    calls = [];
    rows = [];
    edits = [];
    // The board's part of a report the page opened and ran again: run again here too.
    const check = planner.openReport(msg.report);
    if (!check.reproduced) throw new Error(`its part of the run report, run again, differs: ${check.difference}`);
    target = planner.iteration;
    bestChanged = true;
    seedsChanged = true;
    post(true);
  },
  target(msg) {
    seq = msg.seq;
    target = Math.max(target, msg.target);
    go();
  },
  hold(msg) {
    seq = msg.seq;
    target = planner.iteration;
    go();
  },
  edit(msg) {
    edits.push(msg);
    go();
  },
  call(msg) {
    if (stepping) calls.push(msg);
    else answer(msg);
  },
  stop() {
    epoch = -1;
    stepping = false;
    calls = [];
    edits = [];
    planner.endRun();
  },
};

/** Messages are taken one after the other (init loads the wasm first). */
let queue = Promise.resolve();

async function take(msg) {
  if (msg.epoch !== undefined && msg.type !== 'start' && msg.type !== 'resume' && msg.epoch !== epoch) return;
  try {
    await HANDLERS[msg.type](msg);
  } catch (e) {
    if (msg.type === 'call') self.postMessage({ type: 'reply', id: msg.id, error: e.message, kind: e.kind });
    else fail(e);
  }
}

self.onmessage = (ev) => {
  queue = queue.then(() => take(ev.data));
};
