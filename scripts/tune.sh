#!/usr/bin/env bash
# Shows why the JPIACO defaults are what they are: jpiaco compare on classic20, (0,0) to
# (19,19), 20 seeds, for each rule and a grid of seed mode, gau, turn weight and pau_max.
# Prints one row per setting: JPIACO's mean best length, its ratio to the optimum, mean
# turns and mean stabilized-at iteration. Usage: scripts/tune.sh [MAP]
set -euo pipefail
cd "$(dirname "$0")/.."
map="${1:-maps/classic20.txt}"
cargo build --release --quiet --bin jpiaco
bin=target/release/jpiaco
printf '%-7s %-10s %5s %5s %6s | %10s %8s %6s %6s\n' rule seedMode gau turnW pauMax meanBest ratio turns stab
for rule in strict cut; do
  for mode in jumpPoints path; do
    for gau in 2 5 10 20; do
      for tw in 1 3; do
        for pm in 10 30; do
          "$bin" compare "$map" --from 0,0 --to 19,19 --seeds 20 --rule "$rule" --json \
            --seed-mode "$mode" --gau "$gau" --turn-weight "$tw" --pau-max "$pm" |
          python3 -c '
import json, sys
d = json.load(sys.stdin)
r = next(x for x in d["rows"] if x["name"] == "jpiaco")
a = sys.argv[1:]
print("%-7s %-10s %5s %5s %6s | %10.4f %8.4f %6.2f %6.1f" % (*a, r["mean_best"], r["ratio"], r["mean_turns"], r["mean_stabilized"]))
' "$rule" "$mode" "$gau" "$tw" "$pm"
        done
      done
    done
  done
done
