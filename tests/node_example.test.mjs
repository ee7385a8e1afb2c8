// The Node package and its quickstart: scripts/package.sh nodejs builds pkg/nodejs (wasm-pack
// takes a fraction of a second when nothing changed), then examples/node/quickstart.mjs must
// run and print the colony converged on classic20's optimum.
// Run: node --test tests/node_example.test.mjs   (part of scripts/test.sh)
import { before, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dirname, join } from 'node:path';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const pkgDir = join(root, 'pkg', 'nodejs');
const CLASSIC20_STRICT = 37.8995; // the optimum under the default strict rule (tests/cli.rs)

// Always build, so the example never runs against a stale package; a failed build fails
// every test below.
before(() => {
  execFileSync(join(root, 'scripts', 'package.sh'), ['nodejs'], { cwd: root, stdio: 'inherit' });
});

test('pkg/nodejs is a package: package.json, the .d.ts and the files it lists', () => {
  const pkg = JSON.parse(readFileSync(join(pkgDir, 'package.json'), 'utf8'));
  assert.equal(pkg.name, 'jpiaco');
  assert.equal(pkg.main, 'jpiaco.js');
  assert.equal(pkg.types, 'jpiaco.d.ts');
  for (const f of pkg.files) {
    assert.ok(existsSync(join(pkgDir, f)) && statSync(join(pkgDir, f)).size > 0, `missing ${f}`);
  }
  assert.match(readFileSync(join(pkgDir, 'jpiaco.d.ts'), 'utf8'), /export class Planner/);
});

test('examples/node/quickstart.mjs runs and the colony reaches the optimal length', () => {
  // From another directory: the example finds the package and the map by itself.
  const r = spawnSync(process.execPath, [join(root, 'examples', 'node', 'quickstart.mjs')], {
    cwd: dirname(root),
    encoding: 'utf8',
    timeout: 30_000,
  });
  const out = `stdout:\n${r.stdout}\nstderr:\n${r.stderr}`;
  assert.equal(r.status, 0, `exit ${r.status}\n${out}`);
  const optimal = Number(/optimal length ([\d.]+)/.exec(r.stdout)?.[1]);
  const m = /colony best ([\d.]+), (\d+) turns/.exec(r.stdout);
  assert.ok(m, `no "colony best" line\n${out}`);
  const [best, turns] = [Number(m[1]), Number(m[2])];
  assert.ok(Math.abs(optimal - CLASSIC20_STRICT) < 1e-4, `optimal ${optimal}\n${out}`);
  assert.ok(Math.abs(best - optimal) < 1e-4, `best ${best} != optimal ${optimal}\n${out}`);
  assert.ok(turns > 0, `turns ${turns}\n${out}`);
});
