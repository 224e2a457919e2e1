#!/usr/bin/env bash
# Installs the dependencies, builds granbox and runs the default scene (scenes/small.toml),
# writing its outputs (time series, snapshots, summary, frames) to runs/small.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh release
./build/release/src/app/granbox run scenes/small.toml -o runs/small --force "$@"
echo "outputs: $(pwd)/runs/small"
