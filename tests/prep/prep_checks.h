#pragma once
// Scenes built in code and brute-force geometry checks, independent of the code under test.
#include <algorithm>
#include <cmath>

#include "core/packing.h"
#include "core/scene.h"

namespace granbox::test {

// 0.1 m x 0.1 m cell, phi = 0.76, one intruder in the left half.
inline Scene small_cell_scene(std::uint64_t seed = 7) {
  Scene s;
  s.cell.length_x = 0.1;
  s.cell.length_y = 0.1;
  s.intruders.arrangement = Arrangement::single;
  s.intruders.start = Vec2(0.03, 0.05);
  s.grains.packing_fraction = 0.76;
  s.run.seed = seed;
  return s;
}

struct Geometry {
  double worst_pair = -1.0;      // largest disk-disk overlap / smaller radius
  double worst_intruder = -1.0;  // largest grain-intruder overlap / grain radius
  double worst_wall = -1.0;      // largest disk-wall overlap / disk radius
};

// Every pair, by brute force, with the minimum image along a periodic x.
inline Geometry measure_geometry(const Packing& p) {
  Geometry g;
  const std::size_t n = p.disks.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Disk& a = p.disks[i];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Disk& b = p.disks[j];
      double dx = b.position.x() - a.position.x();
      if (p.periodic_x) dx -= p.length_x * std::round(dx / p.length_x);
      const double dy = b.position.y() - a.position.y();
      const double overlap = a.radius + b.radius - std::sqrt(dx * dx + dy * dy);
      const bool a_in = a.kind == BodyKind::intruder, b_in = b.kind == BodyKind::intruder;
      if (a_in && b_in) continue;
      if (a_in || b_in) {
        g.worst_intruder = std::max(g.worst_intruder, overlap / (a_in ? b.radius : a.radius));
      } else {
        g.worst_pair = std::max(g.worst_pair, overlap / std::min(a.radius, b.radius));
      }
    }
    double wall = std::max(a.radius - a.position.y(), a.position.y() + a.radius - p.length_y);
    if (!p.periodic_x)
      wall = std::max({wall, a.radius - a.position.x(), a.position.x() + a.radius - p.length_x});
    g.worst_wall = std::max(g.worst_wall, wall / a.radius);
  }
  return g;
}

inline int count_kind(const Packing& p, BodyKind k) {
  return static_cast<int>(
      std::count_if(p.disks.begin(), p.disks.end(), [k](const Disk& d) { return d.kind == k; }));
}

}  // namespace granbox::test
