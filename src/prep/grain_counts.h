#pragma once
// How many small and large grains a scene asks for (from phi or from a count).
#include "core/scene.h"

namespace granbox::prep {

struct GrainCounts {
  int small = 0;                // number of small grains
  int large = 0;                // number of large grains
  double packing_fraction = 0;  // disk area / cell area that these counts give, intruders
                                // included, non-dimensional
};

// Area of the intruder disks, m^2.
double intruder_area(const Scene& scene);

// Integer counts for the scene's grains section. With a packing fraction, the counts put phi
// as close to the request as integers allow (within half a small grain's area); the split
// follows grains.split and grains.large_fraction. No validation (see
// validate_packing_request).
GrainCounts grain_counts(const Scene& scene);

}  // namespace granbox::prep
