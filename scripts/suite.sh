#!/usr/bin/env bash
# The colony quality suite: `jpiaco suite` (five colonies, default parameters, every map
# kind at 20..512 cells wide and the MovingAI maps, both rules, 10 seeds), then the
# suite table of docs/colony-quality.md and the plot docs/suite/suite.svg from its JSON.
# Over an hour on 2 cores (five colonies; a 512 row takes 4 to 10 minutes). Extra arguments
# go to `jpiaco suite` (e.g. --sides 20,50).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet --bin jpiaco
mkdir -p docs/suite
target/release/jpiaco suite --json "$@" > docs/suite/suite.json
node bench/suite-report.mjs docs/suite/suite.json
