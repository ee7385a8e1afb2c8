// The documents' own check (run by scripts/test.sh): README.md stays a README (at most
// MAX_README_LINES lines), and every relative link in README.md and docs/**/*.md resolves to a
// file of the repository (and, with #anchor, to a heading of it). Exits 1 naming each miss.
import { readFileSync, readdirSync, existsSync, statSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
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
const readmeLines = readFileSync(join(root, 'README.md'), 'utf8').split('\n').length - 1;
if (readmeLines > MAX_README_LINES) {
  misses.push(`README.md: ${readmeLines} lines, at most ${MAX_README_LINES}`);
}
for (const m of misses) console.error(m);
console.log(`docs: ${files.length} files, README ${readmeLines} lines, ${misses.length} misses`);
process.exit(misses.length ? 1 : 0);
