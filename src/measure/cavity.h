#pragma once
// The grain-free region (cavity) behind each intruder and the compaction in front of it,
// measured on a fine occupancy grid. Rules: docs/measurements.md, "Cavity".
#include <vector>

#include "core/scene.h"
#include "core/snapshot.h"

namespace granbox {

// An axis-aligned rectangle, m.
struct Box {
  double x0 = 0, y0 = 0;  // lower-left corner, m
  double x1 = 0, y1 = 0;  // upper-right corner, m
};

struct CavityOptions {
  double resolution = 2.5e-4;    // occupancy-grid spacing, m (d_small / 16)
  double probe_radius = 1.0e-3;  // a free point counts when a probe disk of this radius
                                 // fits there without touching a disk or wall, m
  double behind_length = 0.032;  // window behind the intruder surface along -x, m (2 d_int)
  double front_length = 0.016;   // window ahead of the intruder surface along +x, m (d_int)
};

// Area of the points of `window` that a probe disk of radius probe_radius can reach without
// overlapping any disk of the snapshot or leaving the cell (morphological opening of the
// free space), m^2.
double accessible_free_area(const Snapshot& snapshot, const CellSpec& cell, const Box& window,
                            const CavityOptions& options = {});

struct IntruderCavity {
  double cavity_area = 0.0;             // accessible free area behind the intruder, m^2
  double front_packing_fraction = 0.0;  // grain area fraction ahead of it, 1
};

// Behind window: x in [x - r - behind_length, x], y in [y - r, y + r]; front window:
// x in [x, x + r + front_length], same y; the intruder's own area is left out of the front
// fraction's denominator.
std::vector<IntruderCavity> intruder_cavities(const Snapshot& snapshot, const CellSpec& cell,
                                              const CavityOptions& options = {});

}  // namespace granbox
