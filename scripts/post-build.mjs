// Trunk's post-build hook (Trunk.toml), so every build and every --dist gets both:
//   1. jpiaco-offline.html, the whole page in one file (scripts/offline.mjs), made from the
//      built index.html;
//   2. the Content-Security-Policy in index.html (scripts/csp.mjs).
// Usage: node scripts/post-build.mjs [DIR]   (default: $TRUNK_STAGING_DIR, else dist)
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { withPolicy } from './csp.mjs';
import { writeOnePage } from './offline.mjs';

const dir = process.argv[2] || process.env.TRUNK_STAGING_DIR || 'dist';
const index = join(dir, 'index.html');
const html = readFileSync(index, 'utf8');
const one = await writeOnePage(dir, html);
console.log(`post-build: ${one.file}: ${(one.bytes / 1e6).toFixed(2)} MB, ${one.embedded} files embedded`);
writeFileSync(index, withPolicy(html));
console.log(`post-build: ${index}: Content-Security-Policy added`);
