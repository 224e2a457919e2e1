#!/usr/bin/env bash
# Optional, independent readers the tests check our files with (Debian packages):
# LAMMPS (read_dump of our dump files), VTK's Python bindings (our .vtp files), ffmpeg (movies),
# and the sweep engines the sweep tests drive for real: GNU parallel, Slurm (slurm-wlm: slurmctld,
# slurmd, sbatch) with munge.
# A test whose reader is absent skips with a message; this script makes them run. With
# GRANBOX_REQUIRE_READERS set (CI) a reader that cannot be installed is an error here, and
# the tests that need it fail rather than skip.
set -uo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
want=()
command -v lmp >/dev/null 2>&1 || want+=(lammps)  # the tests run `lmp`
command -v ffmpeg >/dev/null 2>&1 || want+=(ffmpeg)
if ! command -v pvpython >/dev/null 2>&1 && ! python3 -c "import vtk" >/dev/null 2>&1; then
  want+=(python3-vtk9)
fi
command -v parallel >/dev/null 2>&1 || want+=(parallel)
command -v munged >/dev/null 2>&1 || want+=(munge)
if ! command -v slurmctld >/dev/null 2>&1 || ! command -v slurmd >/dev/null 2>&1; then
  want+=(slurm-wlm)
fi
if [ ${#want[@]} -gt 0 ]; then
  $SUDO apt-get update -qq || true
  $SUDO apt-get install -y -qq --no-install-recommends "${want[@]}" ||
    {
      echo "warning: could not install ${want[*]}; the tests that need them will skip"
      if [ -n "${GRANBOX_REQUIRE_READERS:-}" ]; then
        echo "error: GRANBOX_REQUIRE_READERS is set: ${want[*]} must be installed" >&2
        exit 1
      fi
    }
fi
exit 0
