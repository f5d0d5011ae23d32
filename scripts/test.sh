#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test: once optimised (build/release), then
# again under AddressSanitizer and UndefinedBehaviorSanitizer (build/sanitize), where any report
# (memory error, leak, undefined behaviour) fails the run; then builds the libFuzzer target.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh -DSHUTTER_WERROR=ON
ctest --preset release -j "$(nproc)"

cmake --preset sanitize -DSHUTTER_WERROR=ON >/dev/null
cmake --build --preset sanitize -j "$(nproc)"
ctest --preset sanitize -j "$(nproc)"

# The fuzz target is only built here, so that it keeps compiling; scripts/fuzz.sh runs it.
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
