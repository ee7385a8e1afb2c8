// The variants' Table 2, off the page's thread: a module worker that loads the same wasm
// glue as the page and runs `Planner.compareBoards` (the rows `jpiaco compare --variants`
// prints) on a copy of the page's map (table2.js). One message in, one out:
//   in:  { id, glue, wasm, link, names, seeds }  (glue and wasm: the page's own file URLs)
//   out: { id, json } or { id, error }
import { table2Json } from './table2.js';

let bindings = null;

self.onmessage = async (ev) => {
  const { id, glue, wasm } = ev.data;
  try {
    if (!bindings) {
      bindings = import(glue).then(async (m) => {
        await m.default({ module_or_path: wasm });
        return m;
      });
    }
    const m = await bindings;
    self.postMessage({ id, json: table2Json(m.Planner, ev.data) });
  } catch (e) {
    self.postMessage({ id, error: e && e.message ? e.message : String(e) });
  }
};
