#!/usr/bin/env bash
# Measures the seed-to-seed spread of both engines on the compare suite's scenes: each scene
# with seeds 1..N through `granbox compare` (one packing per seed, both engines), then a table
# (tests/compare/seed_spread.py) of every judged quantity: dem mean and spread over seeds,
# box2d mean and spread, and the box2d - dem difference of each seed. The suite's tolerances
# (README.md) are chosen from these figures.
# Usage: bash tests/compare/seed_spread.sh BUILD_DIR OUT_DIR [SEEDS] [SCENE...]
set -euo pipefail
build=${1:?build dir}; out=${2:?output dir}; seeds=${3:-3}; shift 3 || true
here=$(cd "$(dirname "$0")" && pwd)
scenes=("$@")
[ ${#scenes[@]} -eq 0 ] && scenes=("$here"/*.toml)
mkdir -p "$out"
for scene in "${scenes[@]}"; do
  name=$(basename "$scene" .toml)
  for seed in $(seq 1 "$seeds"); do
    dir="$out/$name/seed$seed"
    [ -f "$dir/compare.json" ] && continue
    "$build/src/app/granbox" compare "$scene" --set run.seed=$seed --set compare.drag=-1 \
      -o "$dir" --force --quiet --frames 0 > /dev/null || true
    echo "$name seed $seed: $(grep -o '"verdict": "[a-z]*"' "$dir/compare.json" || echo failed)"
  done
done
/usr/bin/python3 "$here/seed_spread.py" "$out"
