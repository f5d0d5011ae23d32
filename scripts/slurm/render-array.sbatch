#!/usr/bin/env bash
#SBATCH --job-name=shutter-render
#SBATCH --cpus-per-task=2
# One task of a Slurm job array (scripts/slurm/submit.sh submits it):
#   sbatch --array=0-(TASKS-1) render-array.sbatch SCENE OUTDIR FIRST PER LAST [render options]
# Task i renders frames FIRST + i*PER to FIRST + (i+1)*PER - 1 (at most LAST) of SCENE into
# OUTDIR/frame_NNNN.exr. Frames depend only on scene, options, seed and frame number, so the
# shards equal a single run's frames bit for bit; --resume makes a requeued task render only
# what is missing. SHUTTER names the binary (default: shutter on PATH).
set -euo pipefail
scene=$1 out=$2 first=$3 per=$4 last=$5
shift 5
task=${SLURM_ARRAY_TASK_ID:?run me as a job array (sbatch --array)}
from=$((first + task * per))
to=$((from + per - 1))
if ((to > last)); then to=$last; fi
if ((from > last)); then
  echo "task $task: no frames left to render"
  exit 0
fi
mkdir -p "$out"
exec "${SHUTTER:-shutter}" render "$scene" --frames "$from-$to" \
  --threads "${SLURM_CPUS_PER_TASK:-0}" -q --resume -o "$out/frame_%04d.exr" "$@"
