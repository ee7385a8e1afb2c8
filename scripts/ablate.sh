#!/usr/bin/env bash
# The ablation at scale: `jpiaco suite --ablate`, JPIACO with each switch the defaults turn on
# switched off in turn, first with JPS seeding, then without it (where the colony must search
# on its own), summed over the suite maps. Prints docs/colony-quality.md's ablation table (Markdown, also
# written to docs/suite/ablation.md); each map's line (every colony's mean best / L) goes to
# docs/suite/ablation-rows.txt. `jpiaco suite --ablate --json` has every field per map.
# Usage: scripts/ablate.sh [SEEDS] [SIDES]   (default 3 seeds; sides 50,100,256 and the
# MovingAI maps)
set -euo pipefail
cd "$(dirname "$0")/.."
seeds="${1:-3}"
sides="${2:-50,100,256}"
cargo build --release --quiet --bin jpiaco
mkdir -p docs/suite
target/release/jpiaco suite --ablate --seeds "$seeds" --sides "$sides" \
  2> docs/suite/ablation-rows.txt | tee docs/suite/ablation.md
