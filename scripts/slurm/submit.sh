#!/usr/bin/env bash
# Renders a scene on a Slurm cluster: a job array of TASKS tasks of PER frames each from frame
# FIRST, into the shared folder OUTDIR, then a job that waits for the whole array to succeed
# and assembles VIDEO with shutter encode, which checks that every frame is there once.
#   scripts/slurm/submit.sh SCENE OUTDIR VIDEO TASKS PER [FIRST [render options...]]
# Prints the two job ids. Environment: SHUTTER (the binary, on a path every node sees; default
# shutter), SBATCH_OPTIONS (more sbatch options for both jobs, e.g. --partition=render).
set -euo pipefail
if (($# < 5)); then
  sed -n '2,8p' "$0" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
scene=$1 out=$2 video=$3 tasks=$4 per=$5 first=${6:-0}
shift $(($# >= 6 ? 6 : 5))
last=$((first + tasks * per - 1))
shutter=${SHUTTER:-shutter}
mkdir -p "$out/logs"
# shellcheck disable=SC2086  # SBATCH_OPTIONS is a list of options
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array="0-$((tasks - 1))" \
  --output="$out/logs/render-%A_%a.log" --export="ALL,SHUTTER=$shutter" \
  "$here/render-array.sbatch" "$scene" "$out" "$first" "$per" "$last" "$@")
# shellcheck disable=SC2086
encode=$(sbatch --parsable ${SBATCH_OPTIONS:-} --dependency="afterok:${array%%;*}" \
  --job-name=shutter-encode --output="$out/logs/encode-%j.log" \
  --wrap="'$shutter' encode '$out/frame_%04d.exr' --frames $first-$last -o '$video'")
echo "$array $encode"
