#!/usr/bin/env bash
# Renders a matrix of scenes, integrators, patterns, filters and shutters with two shutter
# binaries and reports every output that is not bit-identical: the check that a refactoring
# changed no frame. Usage: scripts/bit-identity.sh OLD_SHUTTER NEW_SHUTTER [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
old=$1 new=$2
work=${3:-$(mktemp -d)}
mkdir -p "$work"
failures=0 checked=0

# Renders one case with both binaries and compares every frame (RMSE 0 and no NaN).
check() {
  local name=$1; shift
  for side in old new; do
    local bin=$old; [[ $side == new ]] && bin=$new
    mkdir -p "$work/$side/$name"
    "$bin" render "$@" --resolution 48x27 -q -o "$work/$side/$name/f_%04d.exr"
  done
  if "$new" compare "$work/new/$name/f_%04d.exr" "$work/old/$name/f_%04d.exr" --max-rmse 0 \
      >/dev/null 2>&1; then
    checked=$((checked + 1))
  else
    echo "DIFFERS: $name ($*)"
    failures=$((failures + 1))
  fi
}

patterns=(regular random jittered semi-jittered n-rooks multi-jittered poisson-disk
          best-candidate hammersley halton larcher-pillichshammer sobol)
for scene in wagon_wheel picket_fence spinning_wheel checkerboard; do
  s=scenes/$scene.toml
  for p in "${patterns[@]}"; do
    check "$scene-$p" "$s" --frames 0-2 --spp 9 --pattern "$p" --shutter-angle 180 --seed 7
    check "$scene-$p-padded" "$s" --frames 3 --spp 8 --pattern "$p" --padded --shutter-angle 360
  done
  for f in box tent gaussian mitchell; do
    check "$scene-filter-$f" "$s" --frames 1 --spp 16 --filter "$f" --shutter-angle 270
  done
  for shape in box trapezoid; do
    check "$scene-shape-$shape" "$s" --frames 2 --spp 16 --shutter-shape "$shape" \
      --shutter-open -0.25 --shutter-close 0.5
  done
  check "$scene-corners" "$s" --frames 0-1 --integrator adaptive --refiner corners --max-level 3
  check "$scene-corners-jitter" "$s" --frames 2 --integrator adaptive --refiner corners \
    --min-level 1 --max-level 2 --jitter-initial --criteria contrast,object
  check "$scene-progressive" "$s" --frames 0-1 --integrator adaptive --refiner progressive \
    --pattern sobol --max-spp 32
  check "$scene-progressive-variance" "$s" --frames 2 --integrator adaptive \
    --refiner progressive --pattern halton --initial-spp 2 --max-spp 64 \
    --criteria contrast,variance --filter gaussian
  if [[ $scene != checkerboard ]]; then  # the one scene the exact integrator refuses
    check "$scene-exact" "$s" --frames 0-1 --integrator exact --shutter-angle 180
  fi
done

# The pattern points themselves, every pattern in 2D and 3D.
for p in "${patterns[@]}"; do
  for dims in 2 3; do
    for side in old new; do
      bin=$old; [[ $side == new ]] && bin=$new
      "$bin" samples --pattern "$p" --dims "$dims" --n 27 --pixel 3,5 \
        -o "$work/$side/samples-$p-$dims.csv" >/dev/null
    done
    if cmp -s "$work/old/samples-$p-$dims.csv" "$work/new/samples-$p-$dims.csv"; then
      checked=$((checked + 1))
    else
      echo "DIFFERS: samples $p ${dims}D"
      failures=$((failures + 1))
    fi
  done
done
echo "bit-identity: $checked identical, $failures differ (outputs in $work)"
[[ $failures -eq 0 ]]
