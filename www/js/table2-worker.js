// The variants' Table 2, off the page's thread: a module worker that loads the same wasm
// glue as the page and runs `Planner.compareBoards` (the rows `jpiaco compare --variants`
// prints) on a copy of the page's map. One message in, one out:
//   in:  { id, glue, wasm, link, names, seeds }  (glue and wasm: the page's own file URLs)
//   out: { id, json } or { id, error }
let bindings = null;

self.onmessage = async (ev) => {
  const { id, glue, wasm, link, names, seeds } = ev.data;
  let planner = null;
  try {
    if (!bindings) {
      bindings = import(glue).then(async (m) => {
        await m.default({ module_or_path: wasm });
        return m;
      });
    }
    const m = await bindings;
    planner = new m.Planner(1, 1);
    planner.loadLink(link);
    planner.setVariants(names);
    self.postMessage({ id, json: planner.compareBoards(seeds) });
  } catch (e) {
    self.postMessage({ id, error: e && e.message ? e.message : String(e) });
  } finally {
    if (planner) planner.free();
  }
};
