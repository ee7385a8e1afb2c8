#!/usr/bin/env node
// The library's modules import only downward: this reads src/ (test modules and comments
// left out), finds every `crate::` / `super::` path, and fails on a cycle between modules
// or between the folders (layers). A folder's mod.rs (and lib.rs) only re-exports, so a path
// through it counts as a use of the module the item comes from.
//   node scripts/check-modules.mjs           check; print the layers in order
//   node scripts/check-modules.mjs --graph   also print every module's imports
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative, sep } from 'node:path';

const root = join(new URL('.', import.meta.url).pathname, '..', 'src');
const showGraph = process.argv.includes('--graph');

/** Every library source file (src/bin is the CLI, outside the library's layers). */
function files(dir) {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return name === 'bin' ? [] : files(path);
    return name.endsWith('.rs') ? [path] : [];
  });
}

/** `grid/bits.rs` -> `grid::bits`, `grid/mod.rs` -> `grid`, `lib.rs` -> `` (the crate). */
function moduleOf(path) {
  const parts = relative(root, path).replace(/\.rs$/, '').split(sep);
  if (parts.at(-1) === 'mod' || parts.at(-1) === 'lib') parts.pop();
  return parts.join('::');
}

/** The code without comments, string literals and `#[cfg(test)]` items. */
function code(text) {
  let out = '';
  for (let i = 0; i < text.length; ) {
    if (text.startsWith('//', i)) {
      i = text.indexOf('\n', i);
      if (i < 0) break;
    } else if (text.startsWith('/*', i)) {
      i = text.indexOf('*/', i) + 2;
    } else if (text[i] === '"') {
      for (i++; i < text.length && text[i] !== '"'; i++) if (text[i] === '\\') i++;
      i++;
      out += '""';
    } else if (/r#*"/y.test(text.slice(i, i + 8)) && !/\w/.test(text[i - 1] ?? '')) {
      const hashes = text.slice(i + 1).match(/^#*/)[0];
      const end = text.indexOf('"' + hashes, i + 2 + hashes.length);
      i = end + 1 + hashes.length;
      out += '""';
    } else if (text[i] === "'" && /^'(\\.|[^\\'])'/.test(text.slice(i, i + 12))) {
      i += text.slice(i).match(/^'(\\.|[^\\'])+'/)[0].length;
    } else {
      out += text[i++];
    }
  }
  // Drop each #[cfg(test)] item: up to the end of its braces, or its `;`.
  for (;;) {
    const at = out.indexOf('#[cfg(test)]');
    if (at < 0) return out;
    let j = at + '#[cfg(test)]'.length;
    while (j < out.length && out[j] !== '{' && out[j] !== ';') j++;
    if (out[j] === '{') {
      for (let depth = 0; j < out.length; j++) {
        if (out[j] === '{') depth++;
        else if (out[j] === '}' && --depth === 0) break;
      }
    }
    out = out.slice(0, at) + out.slice(j + 1);
  }
}

/** Every path written in `code`, each as a list of segments, `crate` or `super` first. */
function paths(code) {
  const found = [];
  // `use` trees, with groups: `use crate::{a::{b, c}, d};`
  for (const m of code.matchAll(/\buse\s+((?:crate|super|self)\b[^;]*);/g)) {
    expand(m[1].replace(/\s+as\s+/g, ' as ').replace(/\s+(?!as )/g, ''), found);
  }
  // Paths in expressions and types: `crate::grid::Grid`, `super::Thing`.
  for (const m of code.replace(/\buse\s+[^;]*;/g, '').matchAll(/\b(crate|super)((?:::\w+)+)/g)) {
    found.push([m[1], ...m[2].split('::').filter(Boolean)]);
  }
  return found;
}

function expand(tree, out, prefix = [], withAlias = false) {
  const brace = tree.indexOf('{');
  if (brace < 0) {
    const [path, alias] = tree.split(' as ');
    const segs = [...prefix, ...path.split('::').filter(Boolean)];
    if (segs.at(-1) === 'self') segs.pop();
    out.push(withAlias ? { segs, alias } : segs);
    return;
  }
  const head = tree.slice(0, brace).split('::').filter(Boolean);
  const body = tree.slice(brace + 1, tree.lastIndexOf('}'));
  let depth = 0;
  let start = 0;
  for (let i = 0; i <= body.length; i++) {
    const c = body[i];
    if (c === '{') depth++;
    else if (c === '}') depth--;
    else if ((c === ',' || i === body.length) && depth === 0) {
      const part = body.slice(start, i);
      if (part) expand(part, out, [...prefix, ...head], withAlias);
      start = i + 1;
    }
  }
}

const modules = new Map(); // module path -> { code, facade, items }
for (const file of files(root)) {
  const text = code(readFileSync(file, 'utf8'));
  const isModFile = file.endsWith(`${sep}mod.rs`) || file.endsWith(`${sep}lib.rs`);
  // A facade declares its children and re-exports them, nothing else.
  const rest = text
    .replace(/#!?\[[^\]]*\]/g, '')
    .replace(/\b(pub(\([^)]*\))?\s+)?(mod\s+\w+|use\s+[^;]*);/g, '')
    .trim();
  const items = new Set(
    [...text.matchAll(/\bpub(?:\([^)]*\))?\s+(?:unsafe\s+)?(?:const|static|fn|struct|enum|type|trait|mod)\s+(\w+)/g)].map(
      (m) => m[1],
    ),
  );
  modules.set(moduleOf(file), { code: text, facade: isModFile && rest === '', items });
}

const reexported = new Map();

/** A module's `pub use` re-exports: item name -> path, and the paths re-exported whole. */
function reexports(name) {
  if (!reexported.has(name)) reexported.set(name, readReexports(name));
  return reexported.get(name);
}

function readReexports(name) {
  const named = new Map();
  const globs = [];
  for (const m of modules.get(name).code.matchAll(/\bpub(?:\([^)]*\))?\s+use\s+([^;]*);/g)) {
    const found = [];
    expand(m[1].replace(/\s+as\s+/g, ' as ').replace(/\s+(?!as )/g, ''), found, [], true);
    for (const { segs, alias } of found) {
      if (segs.at(-1) === '*') globs.push(segs.slice(0, -1));
      else named.set(alias ?? segs.at(-1), segs);
    }
  }
  return { named, globs };
}

const unresolved = new Set();

/** The module that defines what `segs` names, seen from module `from`. */
function resolve(from, segs, depth = 0) {
  let base = from.split('::').filter(Boolean);
  const rest = [...segs];
  if (rest[0] === 'crate') {
    base = [];
    rest.shift();
  } else if (rest[0] === 'super' || rest[0] === 'self') {
    // In a.rs or a/mod.rs, `self` is a and `super` its parent.
    while (rest[0] === 'super' || rest[0] === 'self') if (rest.shift() === 'super') base.pop();
  } else if (!modules.has([...base, rest[0]].join('::'))) {
    return null; // a path into another crate
  }
  let i = 0;
  while (i < rest.length && modules.has([...base, ...rest.slice(0, i + 1)].join('::'))) i++;
  const mod = [...base, ...rest.slice(0, i)].join('::');
  const item = rest[i];
  return item === undefined ? mod : through(mod, item, depth);
}

/** The module `item` of module `mod` comes from, following re-exports. */
function through(mod, item, depth) {
  const m = modules.get(mod);
  if (m.items.has(item) || depth > 16) return mod;
  const { named, globs } = reexports(mod);
  if (named.has(item)) return resolve(mod, named.get(item), depth + 1) ?? mod;
  for (const g of globs) {
    const source = resolve(mod, g, depth + 1);
    if (source === null || !modules.has(source)) continue;
    const found = through(source, item, depth + 1);
    if (found !== source || modules.get(source).items.has(item) || reexports(source).named.has(item)) {
      return found;
    }
  }
  if (m.facade) unresolved.add(`${mod}::${item}`);
  return mod;
}

// Module -> the modules it imports (facades are not nodes: they only re-export).
const graph = new Map();
for (const [name, m] of modules) {
  if (m.facade) continue;
  const deps = new Set();
  for (const p of paths(m.code)) {
    const to = resolve(name, p);
    if (to !== null && to !== name && !modules.get(to)?.facade) deps.add(to);
  }
  graph.set(name, deps);
}

function cycle(g) {
  const state = new Map();
  const stack = [];
  const visit = (n) => {
    state.set(n, 1);
    stack.push(n);
    for (const d of g.get(n) ?? []) {
      if (state.get(d) === 1) return [...stack.slice(stack.indexOf(d)), d];
      if (!state.has(d)) {
        const c = visit(d);
        if (c) return c;
      }
    }
    stack.pop();
    state.set(n, 2);
    return null;
  };
  for (const n of g.keys()) {
    if (!state.has(n)) {
      const c = visit(n);
      if (c) return c;
    }
  }
  return null;
}

const layerOf = (name) => (name.includes('::') ? name.split('::')[0] : name);
const layers = new Map();
for (const [name, deps] of graph) {
  const from = layerOf(name);
  if (!layers.has(from)) layers.set(from, new Set());
  for (const d of deps) if (layerOf(d) !== from) layers.get(from).add(layerOf(d));
}

if (unresolved.size) {
  console.error(`check-modules: cannot tell where these come from: ${[...unresolved].sort().join(', ')}`);
  process.exit(1);
}
if (showGraph) {
  for (const [name, deps] of [...graph].sort()) console.log(`${name}: ${[...deps].sort().join(' ')}`);
}
let failed = false;
for (const [what, g] of [
  ['modules', graph],
  ['layers (folders)', layers],
]) {
  const c = cycle(g);
  if (c) {
    console.error(`check-modules: an import cycle between ${what}: ${c.join(' -> ')}`);
    failed = true;
  }
}
if (failed) process.exit(1);

// The layers bottom-up, each after everything it imports.
const order = [];
const placed = new Set();
while (order.length < layers.size) {
  for (const [l, deps] of [...layers].sort()) {
    if (!placed.has(l) && [...deps].every((d) => placed.has(d))) {
      order.push(l);
      placed.add(l);
    }
  }
}
console.log(`check-modules: ${graph.size} modules, no import cycle; layers bottom-up:`);
for (const l of order) console.log(`  ${l}${layers.get(l).size ? ` <- ${[...layers.get(l)].sort().join(', ')}` : ''}`);
