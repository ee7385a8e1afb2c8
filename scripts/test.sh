#!/usr/bin/env bash
# The one command that runs every test; it installs what is missing first.
#   0. docs:    README.md at most 300 lines, every link in it and in docs/ resolves, every
#               file path and Rust module path named in the docs and comments exists;
#      modules: no import cycle between the library's modules or its layers (folders)
#   1. native:  cargo test --release (unit, property, CLI, determinism fixture, doc examples),
#               cargo doc with warnings as errors, cargo clippy with warnings as errors
#               (natively, and for wasm32, where src/wasm/mod.rs and the JS API tests live)
#   2. wasm:    the JS API tests (tests/wasm_api.rs) in Node and in headless Chrome
#   2b. node:   the npm package (scripts/package.sh nodejs) and its quickstart example
#   2c. types:  the package's .d.ts has no `any`, and tests/ts/example.ts type-checks (tsc)
#   3. page:    trunk build, then the end-to-end tests in headless Chromium (playwright-core)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
scripts/setup.sh all

echo "== docs: README length, links, and the paths the docs and comments name (scripts/check-docs.mjs)"
node scripts/check-docs.mjs

echo "== modules: no import cycle in src/ (scripts/check-modules.mjs)"
node scripts/check-modules.mjs

echo "== native: cargo test --release"
cargo test --release

echo "== native: cargo doc --no-deps (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps

echo "== native: cargo clippy --release --all-targets (warnings are errors)"
cargo clippy --release --all-targets -- -D warnings
# src/wasm/mod.rs and tests/wasm_api.rs compile for wasm32 only: the native pass never sees them.
echo "== wasm: cargo clippy --release --target wasm32-unknown-unknown --lib --tests (warnings are errors)"
cargo clippy --release --target wasm32-unknown-unknown --lib --tests -- -D warnings

echo "== wasm in Node: wasm-pack test --node"
wasm-pack test --node -- --test wasm_api

echo "== wasm in headless Chrome: wasm-pack test --headless --chrome"
WASM_BINDGEN_USE_BROWSER=1 wasm-pack test --headless --chrome \
  --chromedriver "$(command -v chromedriver)" -- --test wasm_api

echo "== node package: scripts/package.sh nodejs, then examples/node/quickstart.mjs"
node --test tests/node_example.test.mjs

# After the step above, which builds pkg/nodejs (and its jpiaco.d.ts) with scripts/package.sh.
echo "== TypeScript: tsc --noEmit on tests/ts"
node tests/ts/no_any.mjs
tests/e2e/node_modules/.bin/tsc -p tests/ts

echo "== page: trunk build --release, then end-to-end tests in headless Chromium"
trunk build --release --offline
# Every browser test file: tests/e2e/*.test.mjs.
(cd tests/e2e && node --test *.test.mjs)
