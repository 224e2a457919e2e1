#!/usr/bin/env bash
# Installs the dependencies, builds granbox and runs the default test suite
# (everything except the "long" physics runs; those: ctest --preset long).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/install-test-tools.sh
bash scripts/build.sh release
ctest --preset release -j "${GRANBOX_JOBS:-$(nproc)}"
