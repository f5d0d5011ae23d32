#!/usr/bin/env bash
# Runs `shutter bench` and draws its charts into docs/bench/ (PNG and SVG).
# Usage: scripts/bench.sh [--full | --against-cycles]   (the default matrix takes minutes;
# --full is the one the charts of docs/performance.md come from; --against-cycles runs Blender's
# Cycles beside shutter, about half an hour, for docs/cycles.md)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh >/dev/null
mkdir -p docs/bench
if [ "${1:-}" = --against-cycles ]; then
  build/release/src/shutter bench "$@" -o docs/bench/against_cycles.md
  for term in png svg; do
    gnuplot -e "csv='docs/bench/against_cycles.csv'; out='docs/bench/against_cycles'; term='$term'" \
      scripts/plot_cycles.gp
  done
  echo "bench: docs/bench/against_cycles.{md,csv} and its chart docs/bench/against_cycles.{png,svg}"
  exit
fi
name=bench${1:+-full}
build/release/src/shutter bench "$@" -o "docs/bench/$name.csv"
for term in png svg; do
  gnuplot -e "csv='docs/bench/$name.csv'; out='docs/bench/$name'; term='$term'" scripts/plot_bench.gp
done
echo "bench: docs/bench/$name.csv and its charts docs/bench/${name}_{seconds,samples,flicker}.{png,svg}"
