#!/usr/bin/env bash
# The colony quality suite: `jpiaco suite` (five colonies, default parameters, every map
# kind at 20..512 cells wide and the MovingAI maps, both rules, 10 seeds), then the suite
# table of docs/colony-quality.md and the plot docs/suite/suite.svg from its JSON.
# It runs in two parts, each its own JSON, so one can be rerun alone:
#   small  20..256 wide and the MovingAI maps -> docs/suite/suite.json      (about 25 minutes on 2 cores)
#   large  512 wide                           -> docs/suite/suite-512.json  (a row takes minutes: about an hour)
# The table and plot are made from both files (those present).
# Usage: scripts/suite.sh [all|small|large]   (default all)
set -euo pipefail
cd "$(dirname "$0")/.."
part="${1:-all}"
case "$part" in all|small|large) ;; *) echo "usage: $0 [all|small|large]" >&2; exit 2 ;; esac
cargo build --release --quiet --bin jpiaco
mkdir -p docs/suite
if [ "$part" != large ]; then
  target/release/jpiaco suite --json --sides 20,50,100,256 > docs/suite/suite.json.new
  mv docs/suite/suite.json.new docs/suite/suite.json
fi
if [ "$part" != small ]; then
  target/release/jpiaco suite --json --sides 512 --no-movingai > docs/suite/suite-512.json.new
  mv docs/suite/suite-512.json.new docs/suite/suite-512.json
fi
files=(docs/suite/suite.json)
[ -f docs/suite/suite-512.json ] && files+=(docs/suite/suite-512.json)
node benches/node/suite-report.mjs "${files[@]}"
