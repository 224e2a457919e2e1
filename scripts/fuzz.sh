#!/usr/bin/env bash
# Fuzzes the scene reader + validator with libFuzzer (clang, Debian packages).
# Usage: bash scripts/fuzz.sh [runs] [seconds]   (default 1000000 executions, no time limit;
#        runs -1: until the time limit. CI: bash scripts/fuzz.sh -1 60)
# New corpus entries land in build/fuzz/corpus-new; a crash input is written to
# tests/fuzz/crashes/ so that the regression test replays it from then on.
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-1000000}"
seconds="${2:-0}"  # 0: no time limit
CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DGRANBOX_FUZZ=ON -DGRANBOX_BUILD_TESTS=OFF -DGRANBOX_BUILD_BENCH=OFF -DGRANBOX_BUILD_RENDER=OFF >/dev/null
cmake --build build/fuzz --target scene_fuzz -j "${GRANBOX_JOBS:-$(nproc)}"
mkdir -p build/fuzz/corpus-new tests/fuzz/crashes
build/fuzz/tests/fuzz/scene_fuzz -runs="$runs" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
  -artifact_prefix=tests/fuzz/crashes/ build/fuzz/corpus-new tests/fuzz/corpus
