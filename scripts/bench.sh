#!/usr/bin/env bash
# Runs `shutter bench` and draws its charts into docs/bench/ (PNG and SVG).
# Usage: scripts/bench.sh [--full | --against-cycles | --alternatives]   (the default matrix
# takes minutes; --full is the one the charts of docs/performance.md come from;
# --against-cycles runs Blender's Cycles beside shutter, about 11 minutes, for docs/cycles.md;
# --alternatives, vector blur and TAA against supersampling, a few minutes, for
# docs/alternatives.md)
set -euo pipefail
case "${1:-}" in
  "" | --full | --against-cycles | --alternatives) ;;
  # Anything else would go to the default matrix's files and overwrite them.
  *) echo "scripts/bench.sh: no mode $1 (--full, --against-cycles or --alternatives; the other" \
       "benches write their tables with shutter bench, see its --help)" >&2; exit 2 ;;
esac
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh >/dev/null
mkdir -p docs/bench
# The modes that write a markdown table, a CSV beside it and one chart: name, plot script.
table_mode() {
  local name=$1 plot=$2
  shift 2
  build/release/src/shutter bench "$@" -o "docs/bench/$name.md"
  for term in png svg; do
    gnuplot -e "csv='docs/bench/$name.csv'; out='docs/bench/$name'; term='$term'" "$plot"
  done
  echo "bench: docs/bench/$name.{md,csv} and its chart docs/bench/$name.{png,svg}"
}
case "${1:-}" in
  --against-cycles) table_mode against_cycles scripts/plot_cycles.gp "$@"; exit ;;
  --alternatives) table_mode alternatives scripts/plot_alternatives.gp "$@"; exit ;;
esac
name=bench${1:+-full}
build/release/src/shutter bench "$@" -o "docs/bench/$name.csv"
for term in png svg; do
  gnuplot -e "csv='docs/bench/$name.csv'; out='docs/bench/$name'; term='$term'" scripts/plot_bench.gp
done
echo "bench: docs/bench/$name.csv and its charts docs/bench/${name}_{seconds,samples,flicker}.{png,svg}"
