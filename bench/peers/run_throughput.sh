#!/bin/sh
# Throughput side by side, in one run: LIGGGHTS 3.8 (1 process) and granbox dem (dem_bench, 1
# and 2 threads in separate processes, alternated) on 0.4 m x 0.4 m, phi ~ 0.76 packings,
# with and without basal friction.
#   bench/peers/run_throughput.sh BUILD_DIR [WORK_DIR] [liggghts_steps=400] [rounds=5]
#                                 [dem_steps=3000]
# LIGGGHTS figure: particle-steps per CPU-second from its "Loop time" (1 process, 1 thread), on
# the lattice packing that dem_peer writes. granbox figures, for the lattice packing and the
# paper's prepared packing: medians over the rounds of particle-steps per CPU-second (1 thread,
# pinned to each core in turn, since a VM's cores need not be equally fast) and per wall-second
# (2 threads), the 2-thread speed-up against each core, and the 2-thread throughput as a
# fraction of the two cores' 1-thread throughputs added.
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
# Each round: 1 thread pinned to core 0, 1 thread pinned to core 1 (when taskset is there; the
# cores of a VM need not be equally fast), then 2 threads.
for packing in lattice paper; do
  for r in $(seq "$rounds"); do
    for run in 0 1 2; do
      threads=1; core=$run; cmd=""
      if [ $run = 2 ]; then threads=2; core=-; fi
      if [ $run != 2 ] && command -v taskset > /dev/null && [ "$(nproc)" -ge 2 ]; then
        cmd="taskset -c $core"
      fi
      $cmd "$build/bench/dem_bench" "$dem_steps" 500 0.4 $threads 1 $packing |
        awk -v p=$packing -v c=$core '/^\| [12] \|/ {print p, c, $0}' >> "$work/dem_rounds.txt"
    done
  done
done
python3 - "$work/dem_rounds.txt" <<'PY'
import statistics as st, sys
rows = {}
for line in open(sys.argv[1]):
    packing, core, rest = line.split(" ", 2)
    f = [c.strip() for c in rest.strip().strip("|").split("|")]
    # wall s, CPU s, particle-steps / wall s, particle-steps / CPU s, memory B/particle
    rows.setdefault(packing, {}).setdefault(core, []).append(
        (float(f[1]), float(f[2]), float(f[3]), float(f[4]), f[6]))
for packing, r in rows.items():
    two = r["-"]
    ones = {c: v for c, v in r.items() if c != "-"}
    one_all = [a for v in ones.values() for a in v]
    t2 = st.median(b[0] for b in two)
    print(f"granbox dem, {packing} packing, basal friction on, {len(two)} rounds, memory "
          f"{two[0][4]} B/particle:")
    print(f"  1 thread: {st.median(a[3] for a in one_all):.3g} particle-steps/CPU s median "
          f"(min {min(a[3] for a in one_all):.3g}, max {max(a[3] for a in one_all):.3g})")
    for c, v in sorted(ones.items()):
        print(f"    on core {c}: {st.median(a[3] for a in v):.3g} particle-steps/CPU s, "
              f"wall {st.median(a[0] for a in v):.3f} s")
    print(f"  2 threads: {st.median(b[2] for b in two):.3g} particle-steps/wall s, "
          f"wall {t2:.3f} s")
    t1 = [st.median(a[0] for a in v) for v in ones.values()]
    print(f"  speed-up on 2 threads (median wall, 1 thread / 2 threads): "
          + ", ".join(f"{t / t2:.2f}x vs core {c}" for c, t in zip(sorted(ones), [st.median(a[0] for a in ones[c]) for c in sorted(ones)]))
          + f"; vs the mean core {st.mean(t1) / t2:.2f}x")
    if len(t1) == 2:
        print(f"  2 threads / (sum of the two cores' 1-thread throughputs): "
              f"{(1 / t2) / sum(1 / t for t in t1):.2f}")
PY
