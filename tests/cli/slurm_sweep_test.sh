#!/usr/bin/env bash
# A real one-node Slurm runs a 3-case sweep (granbox sweep --emit slurm):
# munged, slurmctld and slurmd on localhost, every file (key, configuration, state, logs) in a
# temporary directory; sbatch --wait submits the job array; each case's run directory must be
# complete, then a resubmission must skip all three. Exits 77 (ctest: skipped) with the reason
# when Slurm cannot start here (packages missing, not root, daemons refuse).
# Usage: slurm_sweep_test.sh GRANBOX_BINARY
set -uo pipefail
GRANBOX=${1:?usage: slurm_sweep_test.sh GRANBOX_BINARY}
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null 2>&1 ||
    skip "$tool not found (Debian packages slurm-wlm and munge; scripts/install-test-tools.sh)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root to start jobs; run this test as root"

T=$(mktemp -d /tmp/granbox_slurm.XXXXXX)
chmod 700 "$T"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
  [ -n "${KEEP_SLURM_TEST_DIR:-}" ] || rm -rf "$T"
}
trap cleanup EXIT
show_logs() { for f in "$T"/*.log "$T"/munge/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -20 "$f"; }; done; }

# munge: a fresh key, its own socket.
mkdir -p "$T/munge" && chmod 700 "$T/munge"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge/munge.key"
munged --force --key-file="$T/munge/munge.key" --socket="$T/munge/munge.socket" \
  --pid-file="$T/munge/munged.pid" --log-file="$T/munge/munged.log" \
  --seed-file="$T/munge/munged.seed" >"$T/munge/start.out" 2>&1 ||
  { cat "$T/munge/start.out"; skip "munged does not start here"; }
pids+=("$(cat "$T/munge/munged.pid")")

host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
mkdir -p "$T/state" "$T/spool"
cat >"$T/slurm.conf" <<CONF
ClusterName=granboxtest
SlurmctldHost=${host}(127.0.0.1)
SlurmctldPort=${port}
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
NodeName=${host} NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"

slurmctld -D -i >"$T/slurmctld.out" 2>&1 &
pids+=("$!")
slurmd -D -N "$host" >"$T/slurmd.out" 2>&1 &
pids+=("$!")
up=""
for _ in $(seq 60); do
  if sinfo -h -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then up=1; break; fi
  sleep 0.5
done
[ -n "$up" ] || { show_logs; cat "$T"/*.out; skip "slurmctld/slurmd did not bring the node up in 30 s"; }
echo "slurm up: $(sinfo -h -o '%P %D %T %c')"

# The series: three tiny cases (0.1 m cell, 0.2 s), one array task each.
cat >"$T/series.toml" <<'SERIES'
name = "slurm_tiny"
[cell]
Lx = 0.1
Ly = 0.1
[intruders]
arrangement = "type_IV"
dx = 0.0
[driving]
velocity = 7.5e-3
[run]
duration = 0.2
sample_interval = 0.05
[sweep]
parameter = "intruders.dy_d"
values = [1.5, 2.0, 2.5]
SERIES
"$GRANBOX" sweep "$T/series.toml" -o "$T/sw" --emit slurm --slurm-time 00:05:00 ||
  fail "granbox sweep --emit slurm"
timeout 300 sbatch --wait "$T/sw/sweep.sbatch" || { show_logs; fail "sbatch --wait: the array failed"; }
for case in "dy_d=1.5" "dy_d=2" "dy_d=2.5"; do
  [ -f "$T/sw/$case/DONE" ] || { show_logs; cat "$T"/sw/logs/*; fail "$case: no DONE"; }
  grep -q '"status": "completed"' "$T/sw/$case/summary.json" || fail "$case: summary not completed"
done
logs=$(ls "$T"/sw/logs/slurm-*_[123].out | wc -l)
[ "$logs" -eq 3 ] || fail "expected 3 per-task Slurm logs, found $logs"
dy=$(awk '$1 == "dy" { print $3 }' "$T/sw/dy_d=2.5/scene.toml")
[ "$dy" = "0.04" ] || fail "case dy_d=2.5 ran with dy = '$dy', not 0.04 (2.5 x 16 mm)"

# Resubmitted: every task finds its case complete.
before=$(cat "$T"/sw/*/summary.json | md5sum)
timeout 120 sbatch --wait "$T/sw/sweep.sbatch" || fail "resubmission failed"
after=$(cat "$T"/sw/*/summary.json | md5sum)
[ "$before" = "$after" ] || fail "a resubmission reran a complete case"
skipped=$(cat "$T"/sw/logs/slurm-*.out | grep -c 'complete (DONE), skipped')
[ "$skipped" -eq 3 ] || fail "expected 3 skipped tasks on resubmission, found $skipped"
echo "PASS: 3 Slurm array tasks ran 3 cases; a resubmission skipped them"
