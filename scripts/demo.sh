#!/usr/bin/env bash
# Installs what is missing, builds, and renders the wagon-wheel demonstration into videos/:
# the wheel through an instantaneous shutter at 1 sample per pixel (it strobes, stops and turns
# backwards), through a 360° shutter with 16 jittered space-time samples (it blurs, as a camera
# sees it), and the two side by side.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh

shutter=build/release/src/shutter
work=build/demo
mkdir -p "$work" videos
scene=scenes/wagon_wheel.toml

# Lossless intermediates, so the side-by-side video is encoded once from exact frames.
"$shutter" render "$scene" --resolution 640x360 --spp 1 --pattern random --shutter-angle 0 \
  -o "$work/strobing.mkv"
"$shutter" render "$scene" --resolution 640x360 --spp 16 --pattern jittered --shutter-angle 360 \
  -o "$work/motion_blur.mkv"

"$shutter" encode "$work/strobing.mkv" --crf 20 -o videos/wagon_wheel_strobing.mp4
"$shutter" encode "$work/motion_blur.mkv" --crf 20 -o videos/wagon_wheel_motion_blur.mp4
"$shutter" montage "$work/strobing.mkv" "$work/motion_blur.mkv" --crf 20 \
  -o videos/wagon_wheel_side_by_side.mp4
ls -l videos/*.mp4
