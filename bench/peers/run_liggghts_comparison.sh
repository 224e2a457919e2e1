#!/bin/sh
# Peer comparison of the dem engine with LIGGGHTS 3.8 (Debian package liggghts), outside the
# default test suite. Needs a build with the dem_peer target, e.g.
#   cmake --build build --target dem_peer
#   bench/peers/run_liggghts_comparison.sh build [work_dir] [duration_s]
# Writes work_dir/{packing.data, granbox_drag.csv, liggghts.log} and prints the comparison.
set -eu
build=${1:?usage: run_liggghts_comparison.sh BUILD_DIR [WORK_DIR] [DURATION_S]}
work=${2:-peer_run}
duration=${3:-0.2}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
"$build/bench/dem_peer" "$work" "$duration"
steps=$(python3 -c "print(round($duration / 3.2e-6))")
cp "$here/in.intruder_drag.liggghts" "$work/in.liggghts"
(cd "$work" && liggghts -in in.liggghts -var steps "$steps" -log liggghts.log > liggghts.out)
python3 "$here/compare_drag.py" "$work/granbox_drag.csv" "$work/liggghts.log"
