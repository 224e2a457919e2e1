#!/bin/sh
# Throughput side by side: granbox dem (dem_bench, 1 and 2 threads) and LIGGGHTS 3.8 (1 process)
# on the same kind of 0.4 m x 0.4 m, phi ~ 0.76 packing, with and without basal friction.
#   bench/peers/run_throughput.sh BUILD_DIR [WORK_DIR] [liggghts_steps=400]
# LIGGGHTS figure: particle-steps per CPU-second from its "Loop time" (1 process, 1 thread).
set -eu
build=${1:?usage: run_throughput.sh BUILD_DIR [WORK_DIR] [STEPS]}
work=${2:-throughput_run}
steps=${3:-400}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
"$build/bench/dem_peer" "$work" 0 0.4
cp "$here/in.intruder_drag.liggghts" "$work/in.liggghts"
for basal in 0 1; do
  (cd "$work" && liggghts -in in.liggghts -var L 0.4 -var steps "$steps" -var basal $basal \
     -log liggghts_basal$basal.log > /dev/null)
  python3 - "$work/liggghts_basal$basal.log" $basal <<'PY'
import re, sys
text = open(sys.argv[1]).read()
m = re.search(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps with (\d+) atoms", text)
t, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3))
print(f"LIGGGHTS basal={sys.argv[2]}: {atoms} atoms, {steps} steps, loop {t:.2f} s, "
      f"{atoms * steps / t:.3g} particle-steps/s")
PY
done
"$build/bench/dem_bench" 3000 500
