#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test: once optimised (build/release), then
# again under AddressSanitizer and UndefinedBehaviorSanitizer (build/sanitize), where any report
# (memory error, leak, undefined behaviour) fails the run; then builds the libFuzzer target.
# Ends with one line saying what passed.
set -euo pipefail
shopt -s inherit_errexit  # a failing ctest inside $(passed ...) stops the script
cd "$(dirname "$0")/.."
start=$SECONDS
log=$(mktemp)
trap 'rm -f "$log"' EXIT

# Runs a ctest preset and prints how many of its tests passed, e.g. "323/323". Extra ctest
# arguments follow the preset.
passed() {
  ctest --preset "$@" -j "$(nproc)" | tee "$log" >&2
  sed -n 's/.*tests passed, \([0-9]*\) tests failed out of \([0-9]*\)/\2 \1/p' "$log" |
    awk '{print $1 - $2 "/" $1}'
}

scripts/deps.sh
scripts/build.sh -DSHUTTER_WERROR=ON
release=$(passed release)

cmake --preset sanitize -DSHUTTER_WERROR=ON >/dev/null
cmake --build --preset sanitize -j "$(nproc)"
# LeakSanitizer's exit-time tracer itself crashes now and then ("Tracer caught signal 11",
# "LeakSanitizer has encountered a fatal error"; once in three clean runs here): a test that
# fails is run once more, and must pass then.
sanitize=$(passed sanitize --repeat until-pass:2)

# The fuzz target is only built here, so that it keeps compiling; scripts/fuzz.sh runs it.
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

echo "scripts/test.sh: passed: release $release tests, sanitizers $sanitize, fuzz target built;" \
  "$(((SECONDS - start) / 60)) min $(((SECONDS - start) % 60)) s"
