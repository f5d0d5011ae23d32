#!/usr/bin/env bash
# The exact reference under rolling shutters and a measured curve, against 65,536 Sobol'
# samples a pixel, and how far each rolling frame lies from the global shutter's: the table of
# docs/rolling-shutter.md. About four minutes on two cores.
set -euo pipefail
cd "$(dirname "$0")/.."
shutter=build/release/src/shutter
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rmse() { "$shutter" compare "$1" "$2" | awk '$1 == "all" { print $2 }'; }
echo "| scene, frame | readout | shutter | exact s | RMSE against 65,536 Sobol' | RMSE against global |"
echo "|---|---|---|---|---|---|"
while read -r scene frame order skew shutter_options; do
  common=(render "scenes/$scene.toml" --frames "$frame" --resolution 160x90 -q $shutter_options)
  start=$(date +%s.%N)
  "$shutter" "${common[@]}" --integrator exact --rolling-shutter "$order" \
    --rolling-duration "$skew" -o "$work/exact_%d.exr"
  seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
  "$shutter" "${common[@]}" --spp 65536 --rolling-shutter "$order" --rolling-duration "$skew" \
    -o "$work/sobol_%d.exr"
  "$shutter" "${common[@]}" --integrator exact --rolling-shutter none -o "$work/global_%d.exr"
  printf '| %s %s | %s %s | %s | %.2f | %s | %s |\n' "$scene" "$frame" "$order" "$skew" \
    "$shutter_options" "$seconds" "$(rmse "$work/exact_$frame.exr" "$work/sobol_$frame.exr")" \
    "$(rmse "$work/exact_$frame.exr" "$work/global_$frame.exr")"
done <<'CASES'
wagon_wheel 40 top-to-bottom 1 --shutter-angle=0
wagon_wheel 40 left-to-right 0.75 --shutter-angle=180
wagon_wheel 40 top-to-bottom 0.75 --shutter-angle=360 --shutter-shape=tent
picket_fence 20 left-to-right 1 --shutter-angle=180
picket_fence 20 bottom-to-top 0.5 --shutter-angle=360 --shutter-curve=scenes/leaf_shutter.csv
propeller 10 top-to-bottom 0.75 --shutter-angle=0
propeller 10 top-to-bottom 0.75 --shutter-angle=180
CASES
