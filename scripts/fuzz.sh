#!/usr/bin/env bash
# Fuzzes one of granbox's readers with libFuzzer (clang, Debian packages): the scene reader +
# validator (scene, the default), or the checkpoint, packing or snapshot reader
# (tests/fuzz/readers.h).
# Usage: bash scripts/fuzz.sh [runs] [seconds] [scene|checkpoint|packing|snapshot]
#        (default 1000000 executions, no time limit; runs -1: until the time limit.
#        CI: bash scripts/fuzz.sh -1 40, then -1 20 for each of the other three)
# New corpus entries land in build/fuzz/corpus-new-<target>; a crash input is written to
# tests/fuzz/crashes/ (scene) or tests/fuzz/crashes-<target>/, so that the regression test
# replays it from then on.
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-1000000}"
seconds="${2:-0}"  # 0: no time limit
target="${3:-scene}"
case "$target" in
  scene) corpus=tests/fuzz/corpus; crashes=tests/fuzz/crashes ;;
  checkpoint|packing|snapshot) corpus=tests/fuzz/corpus-$target; crashes=tests/fuzz/crashes-$target ;;
  *) echo "error: unknown fuzz target '$target' (scene, checkpoint, packing, snapshot)" >&2; exit 2 ;;
esac
CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DGRANBOX_FUZZ=ON -DGRANBOX_BUILD_TESTS=OFF -DGRANBOX_BUILD_BENCH=OFF -DGRANBOX_BUILD_RENDER=OFF >/dev/null
cmake --build build/fuzz --target "${target}_fuzz" -j "${GRANBOX_JOBS:-$(nproc)}"
mkdir -p "build/fuzz/corpus-new-$target" "$crashes"
"build/fuzz/tests/fuzz/${target}_fuzz" -runs="$runs" -max_total_time="$seconds" -max_len=4096 \
  -timeout=10 -artifact_prefix="$crashes/" "build/fuzz/corpus-new-$target" "$corpus"
