#!/usr/bin/env bash
# Ablations at scale: JPIACO with each change of ours switched off in turn, on the suite
# maps where they matter, against the defaults (`jpiaco suite --json` per row, JPIACO's
# columns kept). Prints a Markdown table.
# Usage: scripts/ablate.sh [SEEDS] [MAPS]   (default 3 seeds; rooms_100,rooms_256,maze_256)
set -euo pipefail
cd "$(dirname "$0")/.."
seeds="${1:-3}"
maps="${2:-rooms_100,rooms_256,maze_256}"
cargo build --release --quiet --bin jpiaco
echo "| JPIACO | map | rule | mean best / L | mean turns (T) | final arrival | stabilized at | ms / iter |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for off in "" detour-heuristic seed-at-bounds loop-erasure p-best-bounds; do
  flags=(); name="defaults"
  if [ -n "$off" ]; then flags=(--"$off" off); name="--$off off"; fi
  target/release/jpiaco suite --maps "$maps" --seeds "$seeds" --json "${flags[@]}" 2>/dev/null |
    node -e '
      const name = process.argv[1];
      const s = JSON.parse(require("fs").readFileSync(0, "utf8"));
      const f = (v, d) => (v == null ? "-" : Number(v).toFixed(d));
      for (const r of s.rows) {
        const j = r.jpiaco;
        console.log(`| ${name} | ${r.map} | ${r.rule} | ${f(j.ratio, 4)} | ${f(j.mean_turns, 1)} (${r.optimal_turns}) | ${Math.round(j.final_arrival_rate * 100)}% | ${f(j.mean_stabilized, 1)} | ${f(j.ms_per_iter, 2)} |`);
      }' "$name"
done
