#!/usr/bin/env bash
# The colony before and after: the colony rows of `cargo bench --bench core` (one iteration,
# 50 ants: classic20, random maps of 100, 256 and 512 a side, the quality suite's
# noise20_256) natively, and the same runs in wasm under Node (`benches/node/node-bench.mjs
# --colony-only`), for a base commit REV (required: the commit before the change measured,
# e.g. HEAD~1 or `git merge-base main HEAD`) and for the working tree, one after the other.
# Prints one table: per run, ms per iteration natively and in wasm, before and after.
# Usage: scripts/colony-before-after.sh REV [--quick]   (about 15 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
rev="${1:?usage: scripts/colony-before-after.sh REV [--quick] (REV: the base commit, e.g. HEAD~1)}"
quick="${2:-}"
old_src="target/before-$rev"
[ -d benches/node/node_modules/pathfinding ] || (cd benches/node && npm install --no-audit --no-fund --silent)
if [ ! -d "$old_src" ]; then
  git worktree prune
  git worktree add --detach "$old_src" "$rev" > /dev/null
fi
# The Node half of the benchmarks is benches/node/ (bench/ in older trees).
old_node=benches/node
[ -d "$old_src/$old_node" ] || old_node=bench
ln -sfn "$PWD/benches/node/node_modules" "$old_src/$old_node/node_modules"
# Old trees' node-bench.mjs looked for its maps outside the repository; point it at the old
# tree's own maps/ (every tree carries arena and classic20 there).
sed -i "s#^const shared = .*#const shared = join(root, 'maps');#" "$old_src/$old_node/node-bench.mjs"

# One tree's native and wasm rows (its Node benchmarks in $2): bench-out/native.json and bench-out/node.json in it.
measure() {
  (
    cd "$1"
    mkdir -p bench-out
    CARGO_TARGET_DIR=target cargo bench --quiet --bench core -- --out bench-out/native.json $quick > /dev/null
    CARGO_TARGET_DIR=target wasm-pack --quiet build --target nodejs --release --out-dir target/pkg-node \
      --no-typescript --no-pack -- --no-default-features > /dev/null 2>&1
    node "$2/node-bench.mjs" bench-out/node.json --colony-only $quick 2> /dev/null
  )
}
echo "measuring $rev (before) in $old_src ..." >&2
measure "$old_src" "$old_node"
echo "measuring the working tree (after) ..." >&2
measure . benches/node
node -e '
  const fs = require("fs");
  const [oldDir, rev] = process.argv.slice(1);
  const read = (d) => JSON.parse(fs.readFileSync(d + "/bench-out/node.json", "utf8")).colony;
  const before = new Map(read(oldDir).map((r) => [r.run, r]));
  const f = (v) => (v == null ? "-" : v.toFixed(3));
  console.log(`| run (50 ants) | native before (${rev}) | native after | wasm before | wasm after |`);
  console.log("| --- | --- | --- | --- | --- |");
  for (const r of read(".")) {
    const b = before.get(r.run) || {};
    console.log(`| ${r.run} | ${f(b.native_ms_per_iter)} | ${f(r.native_ms_per_iter)} | ${f(b.wasm_ms_per_iter)} | ${f(r.wasm_ms_per_iter)} |`);
  }' "$old_src" "$rev"
