#!/bin/sh
# Peer comparison of the dem engine with LIGGGHTS 3.8 (Debian package liggghts) and LAMMPS
# (Debian package lammps, GRANULAR package), outside the default test suite. Needs a build
# with the dem_peer target, e.g.
#   cmake --build build --target dem_peer
#   bench/peers/run_liggghts_comparison.sh build [work_dir] [duration_s] [peers]
# peers: "liggghts lammps" (default), or one of them; a peer whose binary (liggghts, lmp) is
# missing is skipped with a note. Writes work_dir/{packing.data, granbox_drag.csv,
# liggghts.log, lammps.log} and prints the comparison (compare_drag.py).
set -eu
build=${1:?usage: run_liggghts_comparison.sh BUILD_DIR [WORK_DIR] [DURATION_S] [PEERS]}
work=${2:-peer_run}
duration=${3:-0.2}
peers=${4:-liggghts lammps}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
"$build/bench/dem_peer" "$work" "$duration"
steps=$(python3 -c "print(round($duration / 3.2e-6))")
logs=""
for peer in $peers; do
  case $peer in
    liggghts) bin=liggghts; name=LIGGGHTS ;;
    lammps) bin=lmp; name=LAMMPS ;;
    *) echo "unknown peer $peer" >&2; exit 2 ;;
  esac
  if ! command -v "$bin" > /dev/null; then
    echo "note: $bin not found, $name skipped" >&2
    continue
  fi
  cp "$here/in.intruder_drag.$peer" "$work/in.$peer"
  start=$(date +%s)
  (cd "$work" && "$bin" -in "in.$peer" -var steps "$steps" -log "$peer.log" > "$peer.out")
  echo "$name: $(( $(date +%s) - start )) s wall" >&2
  logs="$logs $name=$work/$peer.log"
done
# shellcheck disable=SC2086 # logs is a list of NAME=PATH words
python3 "$here/compare_drag.py" "$work/granbox_drag.csv" $logs
