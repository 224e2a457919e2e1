#include "prep/grain_counts.h"

#include <algorithm>
#include <cmath>

#include "prep/packing_prep.h"

namespace granbox::prep {
namespace {

constexpr double pi = 3.14159265358979323846;

double disk_area(double diameter) { return pi * 0.25 * diameter * diameter; }

int round_count(double x) { return static_cast<int>(std::lround(std::max(0.0, x))); }

// Share of large grains in number that a share f of the grain area gives.
double large_count_share(const GrainSpec& g) {
  if (g.split == SizeSplit::by_count) return g.large_fraction;
  const double f = g.large_fraction;
  const double a_small = disk_area(g.small_diameter);
  const double a_large = disk_area(g.large_diameter);
  return f * a_small / (f * a_small + (1.0 - f) * a_large);
}

// Counts that cover grain_area (m^2) with the requested split: the large count is rounded
// first, then the small count fills the remaining area as closely as possible.
GrainCounts counts_for_area(const GrainSpec& g, double grain_area) {
  const double a_small = disk_area(g.small_diameter);
  const double a_large = disk_area(g.large_diameter);
  const double share = large_count_share(g);
  const double mean_area = share * a_large + (1.0 - share) * a_small;
  GrainCounts c;
  if (share >= 1.0) {
    c.large = round_count(grain_area / a_large);
    return c;
  }
  c.large = round_count(share * grain_area / mean_area);
  c.small = round_count((grain_area - c.large * a_large) / a_small);
  return c;
}

GrainCounts counts_for_number(const GrainSpec& g, int count) {
  GrainCounts c;
  c.large = std::clamp(round_count(large_count_share(g) * count), 0, std::max(0, count));
  c.small = std::max(0, count) - c.large;
  return c;
}

}  // namespace

double intruder_area(const Scene& scene) {
  return static_cast<double>(intruder_positions(scene).size()) *
         disk_area(scene.intruders.diameter);
}

GrainCounts grain_counts(const Scene& scene) {
  const GrainSpec& g = scene.grains;
  const double cell_area = scene.cell.length_x * scene.cell.length_y;
  const double a_intruders = intruder_area(scene);
  GrainCounts c;
  if (g.count) {
    c = counts_for_number(g, *g.count);
  } else {
    const double phi = g.packing_fraction.value_or(0.0);
    c = counts_for_area(g, std::max(0.0, phi * cell_area - a_intruders));
  }
  const double area =
      a_intruders + c.small * disk_area(g.small_diameter) + c.large * disk_area(g.large_diameter);
  c.packing_fraction = area / cell_area;
  return c;
}

}  // namespace granbox::prep
