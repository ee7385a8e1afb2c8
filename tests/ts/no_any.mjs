// Fails if the Node package's declarations (pkg/nodejs/jpiaco.d.ts) use `any` anywhere
// outside comments: every argument and result of the JavaScript API has a real type
// (src/wasm.rs: unchecked_param_type / unchecked_return_type and the custom TS section).
// Run after scripts/package.sh nodejs: node tests/ts/no_any.mjs [file.d.ts]   (part of
// scripts/test.sh; the file defaults to pkg/nodejs/jpiaco.d.ts)
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const file =
  process.argv[2] ?? fileURLToPath(new URL('../../pkg/nodejs/jpiaco.d.ts', import.meta.url));
const text = readFileSync(file, 'utf8')
  // Blank out comments, keeping line breaks so line numbers stay right.
  .replace(/\/\*[\s\S]*?\*\//g, (c) => c.replace(/[^\n]/g, ' '))
  .replace(/\/\/.*$/gm, '');
const hits = text
  .split('\n')
  .map((line, i) => [i + 1, line])
  .filter(([, line]) => /\bany\b/.test(line));
if (hits.length > 0) {
  for (const [n, line] of hits) console.error(`${file}:${n}: ${line.trim()}`);
  console.error(`${hits.length} line(s) of the declarations use \`any\``);
  process.exit(1);
}
if (!/export class Planner/.test(text)) {
  console.error(`${file}: no Planner class`);
  process.exit(1);
}
console.log(`${file}: no \`any\``);
