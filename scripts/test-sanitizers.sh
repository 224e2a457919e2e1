#!/usr/bin/env bash
# Builds the whole project with AddressSanitizer + UBSan and runs the default test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --preset asan -j "${GRANBOX_JOBS:-$(nproc)}"
