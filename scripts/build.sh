#!/usr/bin/env bash
# Configures and builds the release preset (build/release). Used by test.sh and demo.sh; any
# arguments go to the configure step (test.sh passes -DSHUTTER_WERROR=ON), and further ones
# after -- to the build (demo.sh builds only --target shutter).
set -euo pipefail
cd "$(dirname "$0")/.."
configure=() build=()
while [[ $# -gt 0 && $1 != -- ]]; do configure+=("$1"); shift; done
[[ $# -gt 0 ]] && shift && build=("$@")
cmake --preset release "${configure[@]}" >/dev/null
cmake --build --preset release -j "$(nproc)" "${build[@]}"
