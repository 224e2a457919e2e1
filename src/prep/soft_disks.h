#pragma once
// Soft-disk energy minimisation used to prepare packings: harmonic repulsion between
// overlapping disks and against the walls, minimised with FIRE (Bitzek et al., PRL 97,
// 170201, 2006). Geometry only: unit stiffness and unit masses, pseudo-time. Disks
// [0, fixed_count) (the intruders) never move. Positions live in box coordinates
// [0, width] x [0, height]; x is periodic when periodic_x.
#include <vector>

namespace granbox::prep {

struct SoftDisks {
  std::vector<double> x;       // centre x, m
  std::vector<double> y;       // centre y, m
  std::vector<double> radius;  // m
  int fixed_count = 0;         // disks [0, fixed_count) are held in place
  double width = 0.0;          // box size along x, m
  double height = 0.0;         // box size along y, m
  bool periodic_x = false;     // periodic along x (walls only at y = 0 and y = height)
  double skin = 0.0;           // every radius counts as radius + skin while relaxing, m: a relaxed
                               // state (inflated overlaps below skin) has no true overlap at all
};

struct RelaxResult {
  bool converged = false;    // the largest inflated overlap fell below the tolerance
  int iterations = 0;        // FIRE iterations taken
  double max_overlap = 0.0;  // largest inflated overlap (disk-disk or disk-wall) at the end, m
};

// Scales the box and every position by ratio about the box's origin corner (so the box
// centre maps to the new box centre): an affine compression when ratio < 1.
void scale_box(SoftDisks& disks, double ratio);

// Minimises until the largest inflated overlap is below tolerance (m) or max_iterations.
RelaxResult relax(SoftDisks& disks, double tolerance, int max_iterations);

}  // namespace granbox::prep
