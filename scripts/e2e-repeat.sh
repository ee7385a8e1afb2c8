#!/usr/bin/env bash
# The flake check: builds the page once, runs the browser tests N times in a row (default 20)
# and prints, per test, in how many of the N runs it failed; exits 1 if any test failed once.
#   scripts/e2e-repeat.sh [N]
# Each run's spec output is kept (run-K.txt) in E2E_REPEAT_LOGS (default: a new dir in /tmp)
# for a failure's details. Needs what scripts/setup.sh installs (trunk, chromium, tests/e2e's
# node_modules).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

runs="${1:-20}"
if ! [[ "$runs" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 [N]   (N >= 1 runs of the browser tests)" >&2
  exit 2
fi
if [[ ! -d tests/e2e/node_modules ]]; then
  echo "tests/e2e/node_modules is missing: run scripts/setup.sh first" >&2
  exit 2
fi
logs="${E2E_REPEAT_LOGS:-$(mktemp -d /tmp/jpiaco-e2e-repeat.XXXXXX)}"
mkdir -p "$logs"

trunk build --release --offline

start=$SECONDS
for ((k = 1; k <= runs; k++)); do
  t0=$SECONDS
  if (cd tests/e2e && node --test \
      --test-reporter=./tally.mjs --test-reporter-destination="$logs/tally-$k.txt" \
      --test-reporter=spec --test-reporter-destination="$logs/run-$k.txt" \
      page.test.mjs hostile.test.mjs layout.test.mjs lesson.test.mjs); then
    result=passed
  else
    result="FAILED (see $logs/run-$k.txt)"
  fi
  echo "run $k of $runs: $result, $((SECONDS - t0)) s"
done

echo
echo "$runs runs in $((SECONDS - start)) s on $(nproc) cores; logs in $logs"
echo
# One row per test, in the order of the first run; "ran" when a run did not reach it.
for ((k = 1; k <= runs; k++)); do cat "$logs/tally-$k.txt"; done | awk -F'\t' -v n="$runs" '
  {
    key = $2 " | " $3
    if (!(key in ran)) order[++rows] = key
    ran[key]++
    if ($1 == "fail") failed[key]++
  }
  END {
    printf "| file | test | failures of %d |\n| --- | --- | --- |\n", n
    for (i = 1; i <= rows; i++) {
      key = order[i]
      note = ran[key] < n ? sprintf(" (ran %d times)", ran[key]) : ""
      printf "| %s | %d%s |\n", key, failed[key], note
      if (failed[key] || ran[key] < n) bad = 1
    }
    exit bad
  }'
