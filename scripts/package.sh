#!/usr/bin/env bash
# Builds the npm package of the JavaScript API (src/wasm/mod.rs): jpiaco.js, jpiaco_bg.wasm,
# jpiaco.d.ts and package.json, for Node (CommonJS, loads the wasm synchronously) and/or
# for the web (an ES module whose default export, init(), fetches the wasm).
#   pkg/nodejs   wasm-pack --target nodejs   (require('./pkg/nodejs/jpiaco.js'))
#   pkg/web      wasm-pack --target web      (import init, { Planner } from './pkg/web/jpiaco.js')
# The `cli` default feature (clap, serde) is native only, hence --no-default-features.
# Usage: scripts/package.sh [nodejs|web|both]   (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

case "${1:-both}" in
  nodejs) targets="nodejs" ;;
  web) targets="web" ;;
  both) targets="nodejs web" ;;
  *) echo "usage: scripts/package.sh [nodejs|web|both]" >&2; exit 2 ;;
esac

command -v wasm-pack >/dev/null 2>&1 || scripts/setup.sh wasm

for t in $targets; do
  echo "== package: wasm-pack build --release --target $t --out-dir pkg/$t"
  wasm-pack build --release --target "$t" --out-dir "pkg/$t" -- --no-default-features
done
