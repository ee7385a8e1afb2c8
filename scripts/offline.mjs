// The one-file page: jpiaco-offline.html beside the built index.html, with everything inside
// (the page's modules and the wasm glue bundled into one module script by esbuild, the wasm
// as base64, the styles, the map presets and lessons), so it runs opened from disk (file://,
// where browsers load no module files) with no network at all. Its policy allows its inline
// script and style by hash and nothing else (scripts/csp.mjs). Called by scripts/post-build.mjs.
import { readFileSync, readdirSync, writeFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { withPolicy } from './csp.mjs';

/** The one-file page's name, beside index.html. */
export const ONE_PAGE = 'jpiaco-offline.html';
/** The folders of the built page whose files the page fetches (presets, lessons). */
const EMBEDDED_DIRS = ['maps', 'lessons'];

/** `re`'s first match in `html`, or an error naming what the build lacks. */
function find(html, re, what) {
  const m = html.match(re);
  if (!m) throw new Error(`${ONE_PAGE}: the built index.html has no ${what}`);
  return m;
}

async function bundler() {
  try {
    return await import('esbuild');
  } catch {
    throw new Error(`${ONE_PAGE} needs esbuild (scripts/node_modules): run scripts/setup.sh wasm`);
  }
}

/** Writes the one-file page made from `dir`'s built `html`; resolves to its name, size and embedded file count. */
export async function writeOnePage(dir, html) {
  // Trunk's loader: imports the glue, starts the wasm, hands the bindings to the page.
  const loader = find(html, /<script type="module">\s*import init, \* as bindings from '([^']+\.js)';[\s\S]*?<\/script>/, "trunk loader script");
  const glue = loader[1];
  const wasmHref = find(html, /<link rel="preload" href="([^"]+\.wasm)"[^>]*>/, 'wasm preload link')[1];
  const cssLink = find(html, /<link rel="stylesheet" href="([^"]+\.css)"[^>]*>/, 'stylesheet link');
  const mainScript = find(html, /<script type="module" src="([^"]+)"><\/script>/, 'page module script');

  const files = {};
  for (const sub of EMBEDDED_DIRS) {
    for (const name of readdirSync(join(dir, sub))) {
      if (statSync(join(dir, sub, name)).isFile()) files[`${sub}/${name}`] = readFileSync(join(dir, sub, name), 'utf8');
    }
  }
  const wasm = readFileSync(join(dir, wasmHref)).toString('base64');
  // The entry: the page's modules wait for `wasmBindings` (or trunk's start event), which it
  // sets once the embedded wasm is compiled; the embedded files are there before either.
  const entry = `
import init, * as bindings from ${JSON.stringify(glue)};
import ${JSON.stringify(`./${mainScript[1].replace(/^\.\//, '')}`)};
globalThis.jpiacoEmbedded = ${JSON.stringify(files)};
const bytes = Uint8Array.from(atob(${JSON.stringify(wasm)}), (c) => c.charCodeAt(0));
const wasm = await init({ module_or_path: bytes });
window.wasmBindings = bindings;
dispatchEvent(new CustomEvent('TrunkApplicationStarted', { detail: { wasm } }));
`;
  const { build } = await bundler();
  const out = await build({
    stdin: { contents: entry, resolveDir: dir, sourcefile: 'one-page-entry.js', loader: 'js' },
    bundle: true,
    format: 'esm',
    target: 'es2022',
    write: false,
    logLevel: 'warning',
  });
  // Inside an inline script "</script" would end it: the same string, escaped.
  const script = out.outputFiles[0].text.replace(/<\/(script)/gi, '<\\/$1');
  const css = readFileSync(join(dir, cssLink[1]), 'utf8');

  let page = html
    .replace(loader[0], '')
    .replace(/\s*<link rel="modulepreload"[^>]*>/g, '')
    .replace(/\s*<link rel="preload"[^>]*>/g, '')
    .replace(cssLink[0], () => `<style>${css}</style>`)
    .replace(mainScript[0], () => `<script type="module">${script}</script>`)
    .replace(/<html([^>]*)>/, '<html$1 data-build="offline">');
  page = withPolicy(page, { onePage: true });
  const file = join(dir, ONE_PAGE);
  writeFileSync(file, page);
  return { file, bytes: Buffer.byteLength(page), embedded: Object.keys(files).length };
}
