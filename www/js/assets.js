// The page's own files (map presets, lessons): fetched from beside the page (relative URLs,
// so any sub-path of any static host serves them), or, in the one-file page
// (jpiaco-offline.html, scripts/offline.mjs), read from what that file embeds.

/** The text of the page's file `path` (as `maps/classic20.txt`); throws naming it when missing. */
export async function fetchText(path) {
  const embedded = globalThis.jpiacoEmbedded;
  if (embedded && Object.hasOwn(embedded, path)) return embedded[path];
  const res = await fetch(path);
  if (!res.ok) throw new Error(`could not fetch ${path} (${res.status})`);
  return res.text();
}

/** Whether this is the one-file page, which has no files beside it (no workers from disk). */
export const isOnePage = () => document.documentElement.dataset.build === 'offline';

/** The URLs of the page's wasm glue and module, as trunk's loader names them (a worker loads the same). */
export function wasmFiles() {
  const glue = document.querySelector('link[rel=modulepreload][href*=".js"]');
  const wasm = document.querySelector('link[rel=preload][href$=".wasm"]');
  if (!glue || !wasm) throw new Error('the page does not name its wasm files');
  return { glue: glue.href, wasm: wasm.href };
}
