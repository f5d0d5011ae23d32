#!/usr/bin/env bash
# Regenerates the regression goldens in tests/golden/ from tests/golden/cases.txt, and shows
# what changed: for every case, the per-frame RMSE of the new frames against the old ones.
# The only way goldens change; the tests never write them. Usage: scripts/update-golden.sh [NAME...]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
shutter=build/release/src/shutter
staging=$(mktemp -d)
trap 'rm -rf "$staging"' EXIT

# Each case's render arguments are the words after its fourth column, as the test reads them.
while read -r name _rmse _fraction _exact arguments; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  if [[ $# -gt 0 && ! " $* " =~ " $name " ]]; then continue; fi
  mkdir -p "$staging/$name"
  # shellcheck disable=SC2086 # the arguments are words
  "$shutter" render $arguments -q -o "$staging/$name/frame_%04d.exr"
  golden="tests/golden/$name"
  if [[ -d "$golden" ]]; then
    echo "== $name: new frames against the old goldens"
    "$shutter" compare "$staging/$name/frame_%04d.exr" "$golden/frame_%04d.exr" || true
  else
    echo "== $name: new"
  fi
  rm -rf "$golden"
  mv "$staging/$name" "$golden"
done < tests/golden/cases.txt
# The CPU design they were made on, as tests/golden_cases.cpp this_cpu() reads it: frames are
# bit-identical to them there.
awk -F': ' '/^vendor_id/ {v = $2} /^cpu family/ {f = $2} /^model\t/ {m = $2} /^$/ {exit}
            END {print v " family " f " model " m}' /proc/cpuinfo > tests/golden/cpu.txt
echo "goldens written to tests/golden/ (on $(cat tests/golden/cpu.txt)); review with git diff --stat tests/golden before committing"
