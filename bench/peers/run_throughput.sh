#!/bin/sh
# Throughput side by side, in one run: LIGGGHTS 3.8 (1 process) and granbox dem (dem_bench, 1
# and 2 threads in separate processes, alternated) on 0.4 m x 0.4 m, phi ~ 0.76 packings,
# with and without basal friction.
#   bench/peers/run_throughput.sh BUILD_DIR [WORK_DIR] [liggghts_steps=400] [rounds=5]
#                                 [dem_steps=3000]
# LIGGGHTS figure: particle-steps per CPU-second from its "Loop time" (1 process, 1 thread), on
# the lattice packing that dem_peer writes. granbox figures: the median over the rounds of
# particle-steps per CPU-second (1 thread) and per wall-second (2 threads), and the 2-thread
# speed-up (median over rounds of wall(1 thread) / wall(2 threads), each round's two processes
# run back to back), for the lattice packing and the paper's prepared packing.
set -eu
build=${1:?usage: run_throughput.sh BUILD_DIR [WORK_DIR] [STEPS] [ROUNDS] [DEM_STEPS]}
work=${2:-throughput_run}
steps=${3:-400}
rounds=${4:-5}
dem_steps=${5:-3000}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')," \
  "load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u '+%Y-%m-%d %H:%M UTC')"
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
: > "$work/dem_rounds.txt"
for packing in lattice paper; do
  for r in $(seq "$rounds"); do
    for threads in 1 2; do
      "$build/bench/dem_bench" "$dem_steps" 500 0.4 $threads 1 $packing |
        awk -v p=$packing '/^\| [12] \|/ {print p, $0}' >> "$work/dem_rounds.txt"
    done
  done
done
python3 - "$work/dem_rounds.txt" <<'PY'
import statistics as st, sys
rows = {}
for line in open(sys.argv[1]):
    packing, rest = line.split(" ", 1)
    f = [c.strip() for c in rest.strip().strip("|").split("|")]
    rows.setdefault(packing, {1: [], 2: []})[int(f[0])].append(
        (float(f[1]), float(f[2]), float(f[3]), float(f[4]), f[6]))
for packing, r in rows.items():
    one, two = r[1], r[2]
    ratios = [a[0] / b[0] for a, b in zip(one, two)]
    print(f"granbox dem, {packing} packing, basal friction on, {len(one)} rounds: "
          f"1 thread {st.median(a[3] for a in one):.3g} particle-steps/CPU s "
          f"(min {min(a[3] for a in one):.3g}, max {max(a[3] for a in one):.3g}); "
          f"2 threads {st.median(b[2] for b in two):.3g} particle-steps/wall s; "
          f"speed-up median {st.median(ratios):.2f}x (min {min(ratios):.2f}, "
          f"max {max(ratios):.2f}); memory {one[0][4]} B/particle")
PY
