#!/usr/bin/env bash
# The benchmark maps and queries in bench-out/maps, for scripts/bench.sh and
# scripts/exact-before-after.sh: 512x512 random (25% walls), rooms (of 15) and maze maps from
# `jpiaco gen`, losttemple, and 100 random connected queries each (`jpiaco queries`). A map
# is written again when today's generator makes another one (a map left by an older
# generator would time other queries), and its queries with it.
# Usage: scripts/bench-maps.sh   (after `cargo build --release --bin jpiaco`)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=target/release/jpiaco
maps=bench-out/maps
mkdir -p $maps
fresh() { # NAME GEN-ARGS...: the map NAME from `jpiaco gen GEN-ARGS`
  local name=$1; shift
  $bin gen "$@" > $maps/$name.map.new
  if cmp -s $maps/$name.map.new $maps/$name.map; then
    rm $maps/$name.map.new
  else
    mv $maps/$name.map.new $maps/$name.map
    rm -f $maps/$name.scen
  fi
}
fresh random512 random --size 512x512 --density 0.25 --seed 1
fresh rooms512 rooms --size 512x512 --room 15 --seed 1
fresh maze512 maze --size 512x512 --seed 1
if ! cmp -s maps/losttemple.map $maps/losttemple.map; then
  cp maps/losttemple.map $maps/
  rm -f $maps/losttemple.scen
fi
for m in random512 rooms512 maze512 losttemple; do
  [ -f $maps/$m.scen ] || (cd $maps && ../../$bin queries $m.map --n 100 --seed 1 > $m.scen)
done
