#pragma once
// Runaway detection: a state no physical run of this system reaches. Checked at every sample;
// the run stops with the message (naming the body, the step and the likely cause).
#include <optional>
#include <string>

#include "core/scene.h"
#include "core/snapshot.h"

namespace granbox {

struct RunawayLimits {
  double max_speed = 0.0;          // m/s: the grain material's elastic wave speed sqrt(E/rho)
  double max_overlap_ratio = 0.1;  // overlap / smaller radius of the pair, non-dimensional
  double outside_margin = 0.0;     // how far a centre may leave the cell, m (one grain diameter)
};

RunawayLimits runaway_limits(const Scene& scene);

// The first problem found, or nothing. Contacts are checked when the snapshot has them.
std::optional<std::string> find_runaway(const Snapshot& snapshot, const Scene& scene,
                                        const RunawayLimits& limits);

}  // namespace granbox
