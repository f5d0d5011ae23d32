#!/usr/bin/env bash
# Installs what is missing, builds, and renders the wagon-wheel demonstration into videos/,
# saying what it is doing as it goes and, at the end, what it made and how long it took.
#   wagon_wheel_side_by_side.mp4  instantaneous 1 spp | 360° shutter, 16 space-time spp
#   wagon_wheel_demo.mp4          four labelled panels with the true and the apparent speed:
#                                 instantaneous 1 spp; 360° box with regular time samples;
#                                 360° box with the default space-time samples; a tent shutter
#                                 over two frame intervals with the same samples
#   wagon_wheel_speed.png         apparent against true speed, measured on those renders
#   wagon_wheel_contrast.png      how visible the spokes stay, against the shutters' transfer
#   alternatives_demo.mp4         the wagon wheel as people render it instead of supersampling:
#                                 instantaneous 1 spp; vector blur of a 4-spp instant along its
#                                 motion vectors over a 360° shutter; TAA at 1 spp a frame;
#                                 shutter's default, 360° box with 16 space-time samples
#   picket_fence_demo.mp4         the picket fence, the same four ways
#   propeller_demo.mp4            a propeller filmed by a phone's rolling shutter: a global
#                                 shutter; the rolling one, instantaneous (bent, broken
#                                 blades); the rolling one open for 180°
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
step=0
steps=23
say() {  # what the next step does
  step=$((step + 1))
  printf '[%2d/%d %3ds] %s\n' "$step" "$steps" "$((SECONDS - start))" "$*" >&2
}
say "installing what is missing"
scripts/deps.sh
say "building the renderer (the shutter target alone: no tests or benchmarks)"
scripts/build.sh -- --target shutter

shutter=build/release/src/shutter
work=build/demo
mkdir -p "$work" videos
scene=scenes/wagon_wheel.toml
common=(--resolution 640x360 -q)

# The four ways every scene is shown: instantaneous at 1 spp; a 360° box shutter with regular
# samples (the lecture's lattice, as space-time cubes); the same with the default space-time
# samples (auto's points shaped to each pixel's motion); a tent over two frame intervals.
# Lossless intermediates, so every video is encoded once from exact frames.
render_four_ways() {  # scene, prefix of the outputs in $work
  local scene=$1 prefix=$2
  say "rendering $scene: instantaneous, 1 spp"
  "$shutter" render "$scene" "${common[@]}" --spp 1 --pattern random --shutter-angle 0 \
    -o "$work/${prefix}instantaneous.mkv"
  say "rendering $scene: 360° box shutter, 16 regular samples"
  "$shutter" render "$scene" "${common[@]}" --spp 16 --pattern regular --space-time cube \
    --shutter-angle 360 \
    -o "$work/${prefix}regular.mkv"
  say "rendering $scene: 360° box shutter, 16 samples"
  "$shutter" render "$scene" "${common[@]}" --spp 16 --shutter-angle 360 \
    -o "$work/${prefix}sobol.mkv"
  say "rendering $scene: tent shutter over two frames"
  "$shutter" render "$scene" "${common[@]}" --spp 16 \
    --shutter-open -0.5 --shutter-close 1.5 --shutter-shape tent -o "$work/${prefix}tent.mkv"
}
labels=(--label "instantaneous shutter, 1 spp"
        --label "360 deg box shutter, 16 regular samples"
        --label "360 deg box shutter, 16 (x,y,t) samples"
        --label "tent shutter over 2 frames, 16 (x,y,t) samples")

# The videos people download: encoded after the renders, with no render to share the cores
# with, so at x264's veryfast (files about half the size of the default ultrafast's).
small=(--x264-preset veryfast)
render_four_ways "$scene" ""
say "encoding videos/wagon_wheel_side_by_side.mp4"
"$shutter" montage "$work/instantaneous.mkv" "$work/sobol.mkv" --crf 20 "${small[@]}" \
  "${labels[0]}" "${labels[1]}" "${labels[4]}" "${labels[5]}" \
  -o videos/wagon_wheel_side_by_side.mp4
say "encoding videos/wagon_wheel_demo.mp4 (four panels, with the analyser's readout)"
"$shutter" montage "$work/instantaneous.mkv" "$work/regular.mkv" "$work/sobol.mkv" \
  "$work/tent.mkv" --columns 2 --readout "$scene" --crf 24 "${labels[@]}" "${small[@]}" \
  -o videos/wagon_wheel_demo.mp4

say "rendering $scene: vector blur of a 4-spp instant over a 360° shutter"
"$shutter" render "$scene" "${common[@]}" --integrator vector-blur --spp 4 --shutter-angle 360 \
  -o "$work/vector_blur.mkv"
say "rendering $scene: TAA, 1 spp a frame"
"$shutter" render "$scene" "${common[@]}" --integrator taa --spp 1 -o "$work/taa.mkv"
say "encoding videos/alternatives_demo.mp4 (what people use instead, four panels)"
"$shutter" montage "$work/instantaneous.mkv" "$work/vector_blur.mkv" "$work/taa.mkv" \
  "$work/sobol.mkv" --columns 2 --readout "$scene" --crf 24 "${small[@]}" \
  --label "instantaneous shutter, 1 spp" \
  --label "vector blur of a 4-spp instant, 360 deg" \
  --label "TAA, 1 jittered spp a frame" \
  --label "360 deg box shutter, 16 (x,y,t) samples" -o videos/alternatives_demo.mp4

say "measuring the apparent speed and contrast, and charting them"
for method in instantaneous regular sobol tent; do
  "$shutter" analyze wheel "$work/$method.mkv" --scene "$scene" --csv "$work/$method.csv" >/dev/null
  cp "$work/$method.csv" "videos/wagon_wheel_$method.csv"
done
gnuplot -e "dir='$work'; out='videos/wagon_wheel_speed.png'" scripts/plot_wagon_wheel.gp
# The instantaneous render's mean contrast is the level the shutters' transfer curves start from.
c0=$(awk -F, 'NR > 1 { s += $6; n++ } END { printf "%.2f", s / n }' "$work/instantaneous.csv")
gnuplot -e "dir='$work'; out='videos/wagon_wheel_contrast.png'; c0=$c0" \
  scripts/plot_wagon_wheel_contrast.gp
# The picket fence from near it, receding and moving 0.92 of a picket spacing per frame: the same
# four ways. The analyser looks where the pickets are 12 pixels apart, on screen and below.
fence=scenes/picket_fence_near.toml
fence_window=440,120,520,240
render_four_ways "$fence" fence_
say "encoding videos/picket_fence_demo.mp4"
"$shutter" montage "$work/fence_instantaneous.mkv" "$work/fence_regular.mkv" \
  "$work/fence_sobol.mkv" "$work/fence_tent.mkv" --columns 2 "${labels[@]}" --crf 24 \
  --fence-window "$fence_window" --fence-period 12 "${small[@]}" -o videos/picket_fence_demo.mp4
say "measuring the picket fence's creep and flicker"
for method in instantaneous regular sobol tent; do
  "$shutter" analyze fence "$work/fence_$method.mkv" --window "$fence_window" --period 12 \
    --csv "videos/picket_fence_$method.csv" | tail -1 | sed "s/^/picket fence, $method: /"
done
# The propeller at 2460 rpm through a rolling shutter reading rows top to bottom in 3/4 of a
# frame: its straight blades, each row seen a little later than the one above.
propeller=scenes/propeller.toml
small_panel=(--resolution 480x270 -q --spp 16)
say "rendering $propeller: a global shutter, instantaneous"
"$shutter" render "$propeller" "${small_panel[@]}" --rolling-shutter none \
  -o "$work/propeller_global.mkv"
say "rendering $propeller: the rolling shutter, instantaneous"
"$shutter" render "$propeller" "${small_panel[@]}" -o "$work/propeller_rolling.mkv"
say "rendering $propeller: the rolling shutter open for 180°"
"$shutter" render "$propeller" "${small_panel[@]}" --shutter-angle 180 \
  -o "$work/propeller_rolling_180.mkv"
say "encoding videos/propeller_demo.mp4"
"$shutter" montage "$work/propeller_global.mkv" "$work/propeller_rolling.mkv" \
  "$work/propeller_rolling_180.mkv" --crf 24 "${small[@]}" \
  --label "global shutter, instantaneous" \
  --label "rolling shutter, rows top to bottom in 3/4 frame" \
  --label "the same rolling shutter, open 180 deg" -o videos/propeller_demo.mp4
say "measuring the blades' bend against the rolling-shutter prediction"
"$shutter" analyze propeller "$work/propeller_rolling.mkv" --scene "$propeller" \
  --csv videos/propeller_rolling.csv | tail -1 | sed "s/^/propeller, rolling: /"
"$shutter" analyze propeller "$work/propeller_global.mkv" --scene "$propeller" \
  --rolling-shutter none | tail -1 | sed "s/^/propeller, global (against a global prediction): /"
echo "made in $((SECONDS - start)) s, in videos/ (the lossless renders are in $work/):"
ls -l videos/ | awk 'NR > 1 { printf "  %-36s %6.1f MB\n", $9, $5 / 1e6 }'
