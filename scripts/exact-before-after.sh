#!/usr/bin/env bash
# Exact search before and after: the CLI of a base commit REV (default HEAD~1, the commit
# before this one; the targets' "baseline JPS" is 9adb884, see docs/bench/performance.md) and
# of the working tree, alternately, on the maps and queries of scripts/bench.sh.
# Each run is `jpiaco scen MAP SCEN --algo ... --rule RULE --repeat 3` (median pass, on a warm
# searcher); the table keeps each figure's fastest round, which the VM's load cannot make
# faster. Old commits timed a cold searcher (a fresh node store per pass); their
# run_scenarios gets the same untimed first pass as today's, so both sides measure the same.
# With LANDMARKS=K in the environment, today's CLI runs with `--landmarks K` (its heuristic
# bounded by K landmarks, built before the queries) and the old one as it was.
# After the table, the spread of each side's JPS rounds (slowest / fastest) shows how much the
# host moved them.
# Usage: [LANDMARKS=K] scripts/exact-before-after.sh [ROUNDS] [RULE] [REV]   (about 2 minutes per round)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
rounds="${1:-5}"
rule="${2:-strict}"
rev="${3:-HEAD~1}"
landmarks="${LANDMARKS:-0}"
old_src="target/before-$(git rev-parse --short "$rev")"
maps=bench-out/maps

# The maps and queries of scripts/bench.sh.
cargo build --release --quiet --bin jpiaco
new=target/release/jpiaco
scripts/bench-maps.sh

# The old CLI, in its own worktree and build directory.
if [ ! -x "$old_src/target/release/jpiaco" ]; then
  rm -rf "$old_src"
  git worktree prune
  git worktree add --detach "$old_src" "$rev" > /dev/null
  # Trees of before src/experiment/ timed a cold searcher: warm theirs up.
  if [ -f "$old_src/src/experiment.rs" ] && ! grep -q "untimed pass" "$old_src/src/experiment.rs"; then
    python3 - "$old_src/src/experiment.rs" <<'EOF'
import sys
p = sys.argv[1]
s = open(p).read()
cold = "    let mut searcher = Searcher::new();\n    let mut solved = 0;"
warm = """    let mut searcher = Searcher::new();
    // One untimed pass first (added by scripts/exact-before-after.sh).
    for &(s, g, _) in &queries {
        std::hint::black_box(match algo {
            Exact::Jps => searcher.jps(grid, s, g, rule),
            Exact::Astar => searcher.astar(grid, s, g, rule),
        });
    }
    let mut solved = 0;"""
if cold not in s:
    sys.exit(f"{p}: run_scenarios is not in the form this script can warm up")
open(p, "w").write(s.replace(cold, warm, 1))
EOF
  fi
  (cd "$old_src" && CARGO_TARGET_DIR=target cargo build --release --quiet --bin jpiaco)
fi
old="$old_src/target/release/jpiaco"
old_algos=$($old scen --help | grep -q "jpsplus" && echo all || echo both)

runs=$(mktemp)
for r in $(seq "$rounds"); do
  for m in random512 rooms512 maze512 losttemple; do
    for side in old new; do
      bin=${!side}
      algos=$([ $side = old ] && echo "$old_algos" || echo all)
      extra=$([ $side = new ] && [ "$landmarks" != 0 ] && echo "--landmarks $landmarks" || true)
      $bin scen $maps/$m.map $maps/$m.scen --algo "$algos" --rule "$rule" --repeat 3 $extra |
        awk -v m=$m -v s=$side '$1 ~ /^(jps|jps2|jpsplus|jps2plus|astar)$/ {print m, s, $1, $4, $5}' >> "$runs"
    done
  done
done

echo "rule $rule, $rounds rounds, fastest round, us per query (expanded per query); before = $rev$([ "$landmarks" != 0 ] && echo ", now with $landmarks landmarks" || true)"
echo
echo "| map | JPS before | JPS now | JPS now / before | JPS2 | JPS+ | JPS2+ | best table variant / JPS before | A* before | A* now |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
awk '
  { k = $1 " " $2 " " $3; if (!(k in t) || $4 < t[k]) t[k] = $4; e[k] = $5 }
  END {
    n = split("random512 rooms512 maze512 losttemple", maps, " ")
    for (i = 1; i <= n; i++) {
      m = maps[i]
      jb = t[m " old jps"]; jn = t[m " new jps"]
      best = t[m " new jpsplus"]; if (t[m " new jps2plus"] < best) best = t[m " new jps2plus"]
      printf "| %s | %.2f | %.2f (%.0f) | %.2fx | %.2f (%.0f) | %.2f (%.0f) | %.2f (%.0f) | %.2fx | %.1f | %.1f |\n",
        m, jb, jn, e[m " new jps"], jb / jn, t[m " new jps2"], e[m " new jps2"],
        t[m " new jpsplus"], e[m " new jpsplus"], t[m " new jps2plus"], e[m " new jps2plus"],
        jb / best, t[m " old astar"], t[m " new astar"]
    }
  }' "$runs"

# How much the host moved the rounds: a ratio near a target means little when one side's
# rounds spread as widely as this.
echo
echo "JPS per round, slowest / fastest: before, now"
awk '
  $3 == "jps" { k = $1 " " $2; if (!(k in lo) || $4 < lo[k]) lo[k] = $4; if ($4 > hi[k]) hi[k] = $4 }
  END {
    n = split("random512 rooms512 maze512 losttemple", maps, " ")
    for (i = 1; i <= n; i++) {
      m = maps[i]
      printf "%s: %.2f, %.2f\n", m, hi[m " old"] / lo[m " old"], hi[m " new"] / lo[m " new"]
    }
  }' "$runs"
rm -f "$runs"
