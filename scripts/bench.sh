#!/usr/bin/env bash
# Runs `shutter bench` and draws its charts into docs/bench/ (PNG and SVG).
# Usage: scripts/bench.sh [--full]   (the default matrix takes minutes; --full is the one the
# charts of docs/performance.md come from)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh >/dev/null
mkdir -p docs/bench
name=bench${1:+-full}
build/release/src/shutter bench "$@" -o "docs/bench/$name.csv"
for term in png svg; do
  gnuplot -e "csv='docs/bench/$name.csv'; out='docs/bench/$name'; term='$term'" scripts/plot_bench.gp
done
echo "bench: docs/bench/$name.csv and its charts docs/bench/${name}_{seconds,samples,flicker}.{png,svg}"
