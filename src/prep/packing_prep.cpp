// The paper's preparation protocol (see packing_prep.h). While relaxing, every radius counts
// as radius + skin; stopping once the inflated overlaps are below the skin leaves every true
// overlap negative, so the packing has no overlap at all.
#include "prep/packing_prep.h"

#include <cmath>

#include "prep/grain_counts.h"
#include "prep/random_placement.h"
#include "prep/random_stream.h"
#include "prep/soft_disks.h"

namespace granbox {
namespace {

constexpr int compression_steps = 30;          // affine steps from the spread box to the cell
constexpr double skin_share = 0.002;           // relaxation skin / smallest radius
constexpr double step_tolerance_share = 0.02;  // overlap allowed between steps / smallest radius
constexpr int step_iterations = 4000;          // FIRE iterations at most per compression step
constexpr int final_iterations = 30000;        // FIRE iterations at most in the final relaxation
constexpr int placement_attempts = 2000;       // random tries per grain

// Grain kinds in a random order (Fisher-Yates driven by the packing's own stream).
std::vector<BodyKind> shuffled_kinds(const prep::GrainCounts& counts, prep::RandomStream& rng) {
  std::vector<BodyKind> kinds(static_cast<std::size_t>(counts.small), BodyKind::small_grain);
  kinds.insert(kinds.end(), static_cast<std::size_t>(counts.large), BodyKind::large_grain);
  for (std::size_t i = kinds.size(); i > 1; --i) std::swap(kinds[i - 1], kinds[rng.below(i)]);
  return kinds;
}

double grain_radius(const GrainSpec& g, BodyKind kind) {
  return 0.5 * (kind == BodyKind::large_grain ? g.large_diameter : g.small_diameter);
}

// Intruders at their centres scaled by `scale` (box coordinates), then the grains' radii.
prep::SoftDisks initial_disks(const Scene& scene, const std::vector<Vec2>& intruders,
                              const std::vector<BodyKind>& kinds) {
  const double spread = scene.prep.initial_spread;
  prep::SoftDisks d;
  d.width = spread * scene.cell.length_x;
  d.height = spread * scene.cell.length_y;
  d.periodic_x = scene.cell.periodic_x;
  d.fixed_count = static_cast<int>(intruders.size());
  for (const Vec2& p : intruders) {
    d.x.push_back(spread * p.x());
    d.y.push_back(spread * p.y());
    d.radius.push_back(0.5 * scene.intruders.diameter);
  }
  for (BodyKind k : kinds) {
    d.x.push_back(0.0);
    d.y.push_back(0.0);
    d.radius.push_back(grain_radius(scene.grains, k));
  }
  const double smallest = 0.5 * std::min(scene.grains.small_diameter, scene.grains.large_diameter);
  d.skin = skin_share * smallest;
  return d;
}

// Last compression step: the box becomes the cell exactly and the intruders sit exactly at
// their centres (no rounding left over from the product of step ratios).
void snap_to_cell(prep::SoftDisks& d, const Scene& scene, const std::vector<Vec2>& intruders) {
  d.width = scene.cell.length_x;
  d.height = scene.cell.length_y;
  for (std::size_t i = 0; i < intruders.size(); ++i) {
    d.x[i] = intruders[i].x();
    d.y[i] = intruders[i].y();
  }
  if (!d.periodic_x) return;
  for (double& x : d.x) x -= d.width * std::floor(x / d.width);
}

void compress(prep::SoftDisks& d, const Scene& scene, const std::vector<Vec2>& intruders,
              const std::function<void(double)>& progress) {
  const double ratio = std::pow(scene.prep.initial_spread, -1.0 / compression_steps);
  const double tolerance = step_tolerance_share * d.skin / skin_share;
  for (int step = 1; step <= compression_steps; ++step) {
    prep::scale_box(d, ratio);
    if (step == compression_steps) snap_to_cell(d, scene, intruders);
    prep::relax(d, tolerance, step_iterations);
    if (progress) progress(static_cast<double>(step) / (compression_steps + 1));
  }
}

Packing to_packing(const Scene& scene, const prep::SoftDisks& d,
                   const std::vector<BodyKind>& kinds) {
  Packing p;
  p.length_x = scene.cell.length_x;
  p.length_y = scene.cell.length_y;
  p.periodic_x = scene.cell.periodic_x;
  p.seed = scene.run.seed;
  p.intruder_count = d.fixed_count;
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    const bool intruder = static_cast<int>(i) < d.fixed_count;
    const BodyKind kind = intruder ? BodyKind::intruder : kinds[i - d.fixed_count];
    p.disks.push_back(Disk{Vec2(d.x[i], d.y[i]), d.radius[i], kind});
  }
  return p;
}

}  // namespace

Packing prepare_packing(const Scene& scene, const std::function<void(double)>& progress) {
  validate_packing_request(scene);
  const std::vector<Vec2> intruders = intruder_positions(scene);
  prep::RandomStream rng(scene.run.seed);
  const std::vector<BodyKind> kinds = shuffled_kinds(prep::grain_counts(scene), rng);
  prep::SoftDisks d = initial_disks(scene, intruders, kinds);
  prep::place_at_random(d, rng, placement_attempts);
  compress(d, scene, intruders, progress);
  const prep::RelaxResult final_state = prep::relax(d, d.skin, final_iterations);
  if (!final_state.converged)
    throw InputError(scene.source_path, 0,
                     scene.grains.count ? "grains.count" : "grains.packing_fraction",
                     "the grains jam before they fill the cell: packing fraction " +
                         std::to_string(prep::grain_counts(scene).packing_fraction) +
                         " left overlaps of " + std::to_string(final_state.max_overlap) +
                         " m after " + std::to_string(final_state.iterations) +
                         " relaxation iterations; ask for less (walls lower the jamming "
                         "point below 0.84)");
  if (progress) progress(1.0);
  return to_packing(scene, d, kinds);
}

}  // namespace granbox
