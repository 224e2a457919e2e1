#pragma once
// The snapshot files of a run directory, checked against their run before any is used
// (granbox analyze, granbox render, granbox run --resume): every one must be this run's (the
// identity it carries: scene, packing, engine, build format; for files of older layouts,
// which carry none, the packing's body count, intruders and radii), named for the step it
// holds, in order, none missing (every output.contacts_interval from step 0; only the last
// may fall between, the run's final sample; as many as summary.json says were written), each
// whole and undamaged. Anything else is refused before any output is written.
#include <string>
#include <vector>

#include "core/packing.h"
#include "core/scene.h"

namespace granbox {

// The snapshot files of run_dir (sorted by step) after the checks above, with the run's
// scene (its scene.toml) and packing (its packing.txt). Throws InputError (exit code 2)
// naming the first few that fail and why, and how many fail.
std::vector<std::string> checked_run_snapshots(const std::string& run_dir, const Scene& scene,
                                               const Packing& packing);

}  // namespace granbox
