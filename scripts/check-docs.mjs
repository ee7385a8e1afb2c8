// The documents' own check (run by scripts/test.sh). Exits 1 naming each miss:
//  1. README.md stays a README (at most MAX_README_LINES lines).
//  2. Every relative link in README.md and docs/**/*.md resolves to a file of the repository
//     (and, with #anchor, to a heading of it).
//  3. Every repository path named in prose resolves: in README.md and docs/**/*.md (all their
//     text), and in the comments of Cargo.toml, src/**/*.rs, www/js/*.js, scripts/*,
//     benches/**, tests/*.rs and tests/e2e/*.mjs, a word that starts with one of PATH_ROOTS
//     (`src/`, `www/`, `tests/`, `docs/`, `scripts/`, ...) names a file or folder that exists.
//     Not checked: a word with a glob or placeholder in it (`*`, `{`, `$`, `<`, `NAME` in
//     capitals), and one right after `/` or `.` (a path inside another tree or a URL), and GENERATED
//     (folders a command makes).
//  4. Every Rust module path in a doc comment (`///`, `//!`) of src/**/*.rs resolves. A path
//     is `a::b::c` whose first segment is `crate`, `jpiaco`, `self`, `super` or lower case and
//     not an outside crate or a primitive (EXTERNAL). From its first module (the crate root for
//     `crate`/`jpiaco`; else any module of that name under src/, since imports make the
//     scope hard to know), each segment is walked down while it names a child module (a
//     file `x.rs` or `x/mod.rs`); the first segment that is not a module is an item, and it
//     must appear as a word in the last module's file (which covers `pub use` re-exports);
//     what follows an item (a method, a variant, a field) is not checked. An item re-exported
//     by `pub use x::*;` is looked for in module x too.
import { readFileSync, readdirSync, existsSync, statSync } from 'node:fs';
import { basename, dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const MAX_README_LINES = 300;
const root = join(dirname(fileURLToPath(import.meta.url)), '..');

function markdownFiles(dir) {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) return markdownFiles(p);
    return name.endsWith('.md') ? [p] : [];
  });
}

// GitHub's anchor of a heading: lower case, punctuation dropped, spaces to dashes.
const anchor = (heading) =>
  heading.trim().toLowerCase().replace(/[^\p{L}\p{N} _-]/gu, '').replace(/ /g, '-');

function anchors(file) {
  return new Set(
    readFileSync(file, 'utf8')
      .split('\n')
      .filter((l) => /^#+ /.test(l))
      .map((l) => anchor(l.replace(/^#+ /, ''))),
  );
}

const misses = [];
const files = [join(root, 'README.md'), ...markdownFiles(join(root, 'docs'))];
for (const file of files) {
  const text = readFileSync(file, 'utf8');
  const name = relative(root, file);
  // Links and images outside code spans: [text](target).
  const prose = text.replace(/```[\s\S]*?```/g, '').replace(/`[^`\n]*`/g, '');
  for (const [, target] of prose.matchAll(/\]\(([^)\s]+)\)/g)) {
    if (/^[a-z]+:/.test(target)) continue; // http:, https:, mailto:
    const [path, hash] = target.split('#');
    const dest = path ? join(dirname(file), path) : file;
    if (!existsSync(dest)) {
      misses.push(`${name}: link to ${target}: no such file`);
    } else if (hash && dest.endsWith('.md') && !anchors(dest).has(hash)) {
      misses.push(`${name}: link to ${target}: no such heading`);
    }
  }
}

// --- 3. Repository paths named in prose and comments.
const PATH_ROOTS = ['src', 'www', 'tests', 'docs', 'scripts', 'benches', 'maps', 'examples', '.ci'];
// Paths that exist only once a command has run (git ignores them).
const GENERATED = ['tests/e2e/screenshots', 'tests/e2e/node_modules', 'benches/node/node_modules'];

function walk(dir, keep) {
  if (!existsSync(dir)) return [];
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    if (name === 'node_modules' || name === 'target') return [];
    if (statSync(p).isDirectory()) return walk(p, keep);
    return keep(p) ? [p] : [];
  });
}

/** The comment text of a source file, line by line (other lines empty, so numbers hold). */
function commentLines(file, text) {
  const hash = /\.(sh|toml)$/.test(file) || !/\.[a-z]+$/.test(basename(file));
  let inBlock = false;
  return text.split('\n').map((line) => {
    const t = line.trim();
    if (hash) {
      if (t.startsWith('#')) return t;
      const i = line.indexOf(' # ');
      return i >= 0 ? line.slice(i) : '';
    }
    if (inBlock) {
      if (t.includes('*/')) inBlock = false;
      return t;
    }
    if (t.startsWith('/*')) {
      inBlock = !t.includes('*/');
      return t;
    }
    if (t.startsWith('//')) return t;
    const i = line.indexOf(' // ');
    return i >= 0 ? line.slice(i) : '';
  });
}

const pathWord = new RegExp(`(?<![\\w/.$-])(?:${PATH_ROOTS.map((r) => r.replace('.', '\\.')).join('|')})/[\\w./*{}$<>-]*`, 'g');
const prose = [join(root, 'README.md'), ...markdownFiles(join(root, 'docs'))];
const commented = [
  join(root, 'Cargo.toml'),
  ...walk(join(root, 'src'), (p) => p.endsWith('.rs')),
  ...walk(join(root, 'www', 'js'), (p) => p.endsWith('.js')),
  ...walk(join(root, 'scripts'), (p) => !p.endsWith('.json')),
  ...walk(join(root, 'benches'), (p) => /\.(rs|mjs)$/.test(p)),
  ...readdirSync(join(root, 'tests')).filter((n) => n.endsWith('.rs')).map((n) => join(root, 'tests', n)),
  ...walk(join(root, 'tests', 'e2e'), (p) => p.endsWith('.mjs')),
];
let pathsSeen = 0;
for (const file of [...prose, ...commented]) {
  const text = readFileSync(file, 'utf8');
  const lines = prose.includes(file) ? text.split('\n') : commentLines(relative(root, file), text);
  lines.forEach((line, n) => {
    for (const [word] of line.matchAll(pathWord)) {
      if (/[*{}$<>]|[A-Z]{3,}/.test(word)) continue;
      const path = word.replace(/[.,:;]+$/, '');
      if (GENERATED.some((g) => path.startsWith(g))) continue;
      pathsSeen++;
      if (!existsSync(join(root, path))) {
        misses.push(`${relative(root, file)}:${n + 1}: names ${path}: no such file or folder`);
      }
    }
  });
}

// --- 4. Rust module paths in doc comments.
const EXTERNAL = new Set([
  'std', 'core', 'alloc', 'serde', 'serde_json', 'clap', 'rayon', 'libm', 'rand_core',
  'rand_xoshiro', 'getrandom', 'wasm_bindgen', 'wasm_bindgen_test', 'js_sys', 'proptest',
  'u8', 'u16', 'u32', 'u64', 'u128', 'usize', 'i8', 'i16', 'i32', 'i64', 'i128', 'isize',
  'f32', 'f64', 'str', 'char', 'bool',
]);
const src = join(root, 'src');

/** A module: its file and the folder its children are in. */
const moduleAt = (file, dir) => ({ file, dir });
const crateRoot = moduleAt(join(src, 'lib.rs'), src);
function child(m, name) {
  const flat = join(m.dir, `${name}.rs`);
  if (existsSync(flat)) return moduleAt(flat, join(m.dir, name));
  const folder = join(m.dir, name, 'mod.rs');
  if (existsSync(folder)) return moduleAt(folder, join(m.dir, name));
  return null;
}
/** The module a source file is, and the crate root it belongs to. */
function moduleOfFile(file) {
  const name = basename(file);
  const dir = dirname(file);
  const m = name === 'mod.rs' || name === 'lib.rs' || name === 'main.rs'
    ? moduleAt(file, dir)
    : moduleAt(file, join(dir, name.replace(/\.rs$/, '')));
  const bin = relative(src, file).match(/^bin\/[^/]+/);
  const top = bin ? moduleAt(join(src, bin[0], 'main.rs'), join(src, bin[0])) : crateRoot;
  return { m, top };
}
function parentOf(m) {
  const up = basename(m.file) === 'mod.rs' ? dirname(m.dir) : dirname(m.file);
  const file = ['mod.rs', 'lib.rs', 'main.rs'].map((n) => join(up, n)).find(existsSync) || `${up}.rs`;
  return moduleAt(file, up);
}
/** Every module of the library and the CLI, by its name. */
const modulesByName = new Map();
for (const file of walk(src, (p) => p.endsWith('.rs'))) {
  const name = basename(file) === 'mod.rs' ? basename(dirname(file)) : basename(file, '.rs');
  if (['lib', 'main'].includes(name)) continue;
  if (!modulesByName.has(name)) modulesByName.set(name, []);
  modulesByName.get(name).push(moduleOfFile(file).m);
}

/** Whether `segs` (after the first module) resolve from module `m`. */
function resolves(m, segs) {
  for (const seg of segs) {
    const c = child(m, seg);
    if (c) {
      m = c;
      continue;
    }
    return hasItem(m, seg);
  }
  return true;
}
/** Whether item `word` is named in module `m`'s file or in a module it glob re-exports. */
function hasItem(m, word) {
  const text = readFileSync(m.file, 'utf8');
  if (new RegExp(`\\b${word}\\b`).test(text)) return true;
  return [...text.matchAll(/^pub use (?:self::)?(\w+)::\*;/gm)].some(([, name]) => {
    const c = child(m, name);
    return c && hasItem(c, word);
  });
}

const rustPath = /(?<![\w:])([a-z_][a-z0-9_]*)((?:::[A-Za-z_][A-Za-z0-9_]*)+)/g;
let modulePathsSeen = 0;
for (const file of walk(src, (p) => p.endsWith('.rs'))) {
  const { m: here, top } = moduleOfFile(file);
  readFileSync(file, 'utf8').split('\n').forEach((line, n) => {
    const t = line.trim();
    if (!t.startsWith('///') && !t.startsWith('//!')) return;
    for (const [whole, first, rest] of t.matchAll(rustPath)) {
      if (EXTERNAL.has(first)) continue;
      const segs = rest.slice(2).split('::');
      let starts;
      if (first === 'crate') starts = [top];
      else if (first === 'jpiaco') starts = [crateRoot];
      else if (first === 'self') starts = [here];
      else if (first === 'super') starts = [parentOf(here)];
      else starts = modulesByName.get(first) || [];
      modulePathsSeen++;
      if (!starts.some((m) => resolves(m, segs))) {
        misses.push(`${relative(root, file)}:${n + 1}: names ${whole}: ${starts.length ? 'no such module or item' : `no module ${first} under src/`}`);
      }
    }
  });
}

const failing = misses;

const readmeLines = readFileSync(join(root, 'README.md'), 'utf8').split('\n').length - 1;
if (readmeLines > MAX_README_LINES) {
  failing.push(`README.md: ${readmeLines} lines, at most ${MAX_README_LINES}`);
}
for (const m of failing) console.error(m);
console.log(
  `docs: ${files.length} files, README ${readmeLines} lines, ${pathsSeen} paths and ` +
    `${modulePathsSeen} module paths named, ${failing.length} misses`,
);
process.exit(failing.length ? 1 : 0);
