#!/usr/bin/env bash
# A real single-node Slurm cluster on loopback, configured in a temporary folder and stopped
# afterwards: submits scripts/slurm/submit.sh's job array and encode job, waits for them, and
# checks that the video and the frame shards equal a single-process render frame by frame,
# bit for bit. Exits 77 (CTest's skip) with the reason where the scheduler cannot start.
# Usage: array_test.sh SHUTTER_BINARY SOURCE_DIR
set -euo pipefail
shutter=$1 source=$2
skip() { echo "SKIPPED: $*"; exit 77; }
for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (scripts/deps.sh installs Slurm)"
done
[[ $(id -u) == 0 ]] || skip "slurmd must run as root to start jobs"

tmp=$(mktemp -d /tmp/shutter-slurm.XXXXXX)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  [[ -f $tmp/munge/munged.pid ]] && kill "$(cat "$tmp/munge/munged.pid")" 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
show_logs() { tail -n 20 "$tmp"/*.log "$tmp"/out/logs/*.log 2>/dev/null || true; }

# Two ports of our own, away from the defaults a real installation may be using.
port=$((20000 + RANDOM % 20000))
seconds_since() { local ns=$(($(date +%s%N) - $1)); printf '%d.%03d' $((ns / 1000000000)) $((ns / 1000000 % 1000)); }

# munge, on a socket of our own.
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool"
chmod 700 "$tmp/munge"
mungekey --create --keyfile="$tmp/munge/munge.key" >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$tmp/munge/munge.key"
munged --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed" || skip "munged did not start: $(cat "$tmp/munge/munged.log" 2>/dev/null)"

node=$(slurmd -C | head -1 | sed 's/^NodeName=[^ ]*//; s/ UpTime=.*//')
cat > "$tmp/slurm.conf" <<CONF
ClusterName=shuttertest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
NodeName=localhost NodeAddr=127.0.0.1 $node State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N localhost >"$tmp/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 60); do
  [[ $(sinfo -h -o %T 2>/dev/null) == idle ]] && break
  sleep 1
done
[[ $(sinfo -h -o %T 2>/dev/null) == idle ]] || { show_logs; skip "the Slurm node did not come up"; }

# 3 tasks of 2 frames each, then the encode job.
scene=$source/scenes/wagon_wheel.toml
options=(--resolution 64x36 --spp 4 --shutter-angle 180)
start=$(date +%s%N)
read -r array encode < <(SHUTTER=$shutter SBATCH_OPTIONS="--partition=test" \
  "$source/scripts/slurm/submit.sh" "$scene" "$tmp/out" "$tmp/out/video.mkv" 3 2 40 "${options[@]}")
for _ in $(seq 240); do
  [[ -z $(squeue -h 2>/dev/null) ]] && break
  sleep 0.5
done
array_seconds=$(seconds_since "$start")
[[ -z $(squeue -h) ]] || { show_logs; echo "FAILED: jobs $array $encode still queued after 120 s"; exit 1; }
[[ -f $tmp/out/video.mkv ]] || { show_logs; echo "FAILED: the encode job wrote no video"; exit 1; }

start=$(date +%s%N)
"$shutter" render "$scene" --frames 40-45 "${options[@]}" -q -o "$tmp/single_%04d.exr"
single_seconds=$(seconds_since "$start")
"$shutter" encode "$tmp/single_%04d.exr" -o "$tmp/single.mkv"
echo "array of 3 tasks with its encode job: $array_seconds s; one process: $single_seconds s"

# Bit for bit: the shards against the single run, and the two videos frame by frame.
"$shutter" compare "$tmp/out/frame_%04d.exr" "$tmp/single_%04d.exr" --max-rmse 0
"$shutter" compare "$tmp/out/video.mkv" "$tmp/single.mkv" --max-rmse 0 | tee "$tmp/compare.txt"
frames=$(grep -cE '^ +[0-9]+ ' "$tmp/compare.txt")
[[ $frames == 6 ]] || { echo "FAILED: the video has $frames frames, not 6"; exit 1; }
echo "PASSED: 6 frames from the array equal the single-process render"
