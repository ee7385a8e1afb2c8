#!/usr/bin/env bash
# The benchmark: every figure of docs/bench/performance.md, measured in one run.
#   1. generated 512x512 maps (random, rooms, maze) and queries for them and losttemple
#   2. native: cargo bench --bench core (JPS, A*, colony)     -> bench-out/native.json
#   2b. compare on one thread and on every core (rayon)       -> bench-out/threads.json
#   3. Node: wasm JPS and colony, PathFinding.js 0.4.18        -> bench-out/node.json
#   4. the page in headless Chromium (100, 256, 512 a side)    -> bench-out/page.json
#   5. tables in bench-out/report.md, plot docs/bench/colony-cost.svg
# Usage: scripts/bench.sh [--quick]   (about 10 minutes on 2 cores; --quick: fewer repeats)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
quick="${1:-}"
scripts/setup.sh wasm
[ -d benches/node/node_modules/pathfinding ] || (cd benches/node && npm install --no-audit --no-fund --silent)

cargo build --release --quiet --bin jpiaco
scripts/bench-maps.sh

echo "== native"
cargo bench --bench core -- --out bench-out/native.json $quick
echo "== compare on one thread and on every core"
node benches/node/threads.mjs bench-out/threads.json
echo "== wasm and PathFinding.js under Node"
wasm-pack build --target nodejs --release --out-dir target/pkg-node --no-typescript --no-pack -- --no-default-features
node benches/node/node-bench.mjs bench-out/node.json $quick
echo "== the page"
trunk build --release --offline
node tests/e2e/measure.mjs 100 256 512
echo "== report"
node benches/node/report.mjs
