#!/usr/bin/env bash
# Builds the libFuzzer target for the scene loader with clang and runs it, seeded with the
# scenes and fuzz/corpus/. Usage: scripts/fuzz.sh [SECONDS] (default 300). New inputs go to
# build/fuzz/corpus; a crash, leak or hang leaves its input in build/fuzz/findings: add it to
# fuzz/corpus/ once fixed, so the replay test keeps it fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-300}
scripts/deps.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
mkdir -p build/fuzz/corpus build/fuzz/findings
build/fuzz/fuzz/scene_loader_fuzzer -max_total_time="$seconds" -max_len=8192 -timeout=5 \
  -rss_limit_mb=2048 -dict=fuzz/scene.dict -artifact_prefix=build/fuzz/findings/ \
  -print_final_stats=1 build/fuzz/corpus fuzz/corpus scenes
