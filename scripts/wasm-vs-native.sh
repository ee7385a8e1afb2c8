#!/usr/bin/env bash
# Every exact search in WebAssembly against native, the same code, maps and rows: ROUNDS
# rounds of `cargo bench --bench core -- --exact-only` (native) then
# `wasm-pack test --node --release -- --bench wasm_timing` (wasm, V8 warmed up), back to back.
# Each round reports its median pass; the table keeps each side's fastest round, which a busy
# host cannot make faster, and the ratio of those, with the range of the per-round ratios, and
# the fastest JPS+ table build of each side. RULE is the diagonal rule of every search:
# strict (the default) or cut.
# Usage: scripts/wasm-vs-native.sh [ROUNDS] [RULE]   (about 3 minutes per round on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
rounds="${1:-3}"
rule="${2:-strict}"
case "$rule" in strict | cut) ;; *) echo "RULE must be strict or cut, got '$rule'" >&2; exit 2 ;; esac

# The maps and queries the native bench reads (the wasm test makes the same ones itself).
cargo build --release --quiet --bin jpiaco
scripts/bench-maps.sh

runs=$(mktemp)
for r in $(seq "$rounds"); do
  cargo bench --quiet --bench core -- --exact-only --rule "$rule" 2>/dev/null |
    awk -v r="$r" -F' *\\| *' '$2 ~ /^(losttemple|random512|maze512)$/ && $3 ~ /^(jps|jps2|jpsplus|jps2plus|astar)$/ {print r, "native", $2, $3, $4, $6}' >> "$runs"
  JPIACO_TIMING_RULE="$rule" wasm-pack test --node --release -- --bench wasm_timing -- --nocapture 2>/dev/null |
    awk -v r="$r" -F' *\\| *' '$2 ~ /^(losttemple|random512|maze512)\.map$/ {sub(/\.map$/, "", $2); print r, "wasm", $2, $3, $4, $6}' >> "$runs"
done

echo "rule $rule, $rounds rounds; us per query, fastest round's median pass; wasm / native of the fastest rounds (range over rounds)"
echo
echo "| map | algo | native | wasm | wasm / native | per round | JPS+ table build ms, native / wasm |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
awk '
  { k = $3 " " $4; v[$1 " " $2 " " k] = $5
    if (!((k " " $2) in best) || $5 < best[k " " $2]) best[k " " $2] = $5
    if ($6 > 0 && (!((k " " $2) in build) || $6 < build[k " " $2])) build[k " " $2] = $6
    keys[k] = 1; if ($1 > n) n = $1 }
  END {
    split("losttemple random512 maze512", maps, " "); split("jps jps2 jpsplus jps2plus astar", algos, " ")
    for (i = 1; i <= 3; i++) for (j = 1; j <= 5; j++) {
      k = maps[i] " " algos[j]
      if (!(k in keys)) continue
      lo = 1e9; hi = 0
      for (r = 1; r <= n; r++) {
        a = v[r " native " k]; b = v[r " wasm " k]
        if (a > 0 && b > 0) { q = b / a; if (q < lo) lo = q; if (q > hi) hi = q }
      }
      b = (k " native") in build ? sprintf("%.1f / %.1f", build[k " native"], build[k " wasm"]) : "-"
      printf "| %s | %s | %.2f | %.2f | %.2f | %.2f-%.2f | %s |\n", maps[i], algos[j],
        best[k " native"], best[k " wasm"], best[k " wasm"] / best[k " native"], lo, hi, b
    }
  }' "$runs"
rm -f "$runs"
