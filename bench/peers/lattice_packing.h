#pragma once
// Packings for the dem benchmark and the peer comparison, built without src/prep: a jittered
// bidisperse triangular lattice (4 and 5 mm grains, N_large / N_small ~ 0.64) with one
// intruder at scene.intruders.start, relaxed with strongly damped contacts so that runs start
// from a quiet packing.
#include <cmath>
#include <cstdint>
#include <random>

#include "core/packing.h"
#include "core/scene.h"
#include "core/snapshot.h"
#include "engines/dem/dem_engine.h"

namespace granbox::dem_bench {

inline Packing lattice(const Scene& s, double spacing, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Packing p;
  p.length_x = s.cell.length_x, p.length_y = s.cell.length_y, p.intruder_count = 1;
  const Vec2 intruder = s.intruders.start;
  const double ri = 0.5 * s.intruders.diameter;
  p.disks.push_back({intruder, ri, BodyKind::intruder});
  const double row = spacing * std::sqrt(3.0) / 2;
  for (int j = 0; (j + 1) * row <= s.cell.length_y; ++j)
    for (int i = 0; (i + 1) * spacing <= s.cell.length_x; ++i) {
      const Vec2 c((i + 0.5 + 0.5 * (j % 2)) * spacing + 0.2e-3 * (u(rng) - 0.5),
                   (j + 0.5) * row + 0.2e-3 * (u(rng) - 0.5) + 0.25 * spacing);
      if (c.x() > s.cell.length_x - 0.5 * spacing || c.y() > s.cell.length_y - 0.5 * spacing)
        continue;
      if ((c - intruder).norm() < ri + 0.45 * spacing) continue;  // grains touch it
      const bool large = u(rng) < 0.39;
      p.disks.push_back(
          {c, large ? 0.0025 : 0.002, large ? BodyKind::large_grain : BodyKind::small_grain});
    }
  return p;
}

// The lattice whose packing fraction (intruder included) is closest to phi, by adjusting the
// spacing.
inline Packing lattice_at_fraction(const Scene& s, double phi, std::uint64_t seed) {
  double spacing = 4.8e-3;
  Packing best = lattice(s, spacing, seed);
  for (int iteration = 0; iteration < 8; ++iteration) {
    spacing *= std::sqrt(best.packing_fraction() / phi);
    const Packing next = lattice(s, spacing, seed);
    if (std::fabs(next.packing_fraction() - phi) < std::fabs(best.packing_fraction() - phi))
      best = next;
  }
  return best;
}

// Lets the lattice's overlaps relax with strongly damped contacts (e = 0.05), so that the
// timed run starts from a quiet packing like a prepared one.
inline Packing relaxed(const Scene& scene, Packing packing, int steps, int threads) {
  Scene damped = scene;
  damped.pairs.grain_grain.restitution = damped.pairs.grain_wall.restitution = 0.05;
  damped.pairs.grain_intruder.restitution = 0.05;
  damped.driving.velocity = 0.0;
  damped.run.threads = threads;
  auto engine = make_dem_engine(damped, packing);
  for (int n = 0; n < steps; ++n) engine->step();
  Snapshot s;
  engine->snapshot(s, false);
  for (std::size_t i = 0; i < packing.disks.size(); ++i)
    packing.disks[i].position = s.bodies[i].position;
  return packing;
}

}  // namespace granbox::dem_bench
