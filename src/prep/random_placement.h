#pragma once
// Random sequential placement: grains dropped one by one at uniformly random spots of the box,
// a spot kept only if the grain overlaps neither a placed disk nor a wall.
#include "prep/random_stream.h"
#include "prep/soft_disks.h"

namespace granbox::prep {

// Places disks [fixed_count, size) of `disks` (radii set, positions overwritten); the fixed
// disks are already in place. A grain that finds no free spot within max_attempts tries is
// left at its last try (the relaxation then removes the overlap); returns how many did.
int place_at_random(SoftDisks& disks, RandomStream& random, int max_attempts);

}  // namespace granbox::prep
