#pragma once
// Scenes and packings built in code for the box2d engine tests (SI units).
#include <cmath>
#include <vector>

#include "core/packing.h"
#include "core/scene.h"
#include "engines/box2d/box2d_engine.h"

namespace granbox::box2d_test {

inline constexpr double kPi = 3.14159265358979323846;

inline Scene open_plate_scene(double length_x = 0.2, double length_y = 0.2) {
  Scene scene;
  scene.name = "box2d_test";
  scene.cell.length_x = length_x;
  scene.cell.length_y = length_y;
  return scene;
}

inline Disk grain(double x, double y, bool large = false) {
  return Disk{Vec2(x, y), large ? 0.0025 : 0.002,
              large ? BodyKind::large_grain : BodyKind::small_grain};
}

inline Disk intruder(double x, double y) { return Disk{Vec2(x, y), 0.008, BodyKind::intruder}; }

inline Packing packing_of(const Scene& scene, std::vector<Disk> disks) {
  Packing p;
  p.length_x = scene.cell.length_x;
  p.length_y = scene.cell.length_y;
  p.disks = std::move(disks);
  for (const Disk& d : p.disks) p.intruder_count += d.kind == BodyKind::intruder ? 1 : 0;
  return p;
}

inline double grain_mass(const Scene& s, double radius) {
  return disk_mass(s.grains.material.density, radius, s.grains.height);
}
inline double intruder_mass(const Scene& s) {
  return disk_mass(s.intruders.material.density, 0.5 * s.intruders.diameter, s.intruders.height);
}

// A 0.16 m x 0.06 m cell: one intruder (d = 16 mm) at x = 20 mm, and in front of it a
// hexagonal block of small grains (lattice spacing 4.02 mm) from x = 30 mm to 80 mm over
// the whole height; the block can slide towards the open right part of the cell.
inline Packing intruder_and_block(const Scene& scene) {
  std::vector<Disk> disks{intruder(0.020, 0.030)};
  const double spacing = 0.00402;
  const double row_height = spacing * std::sqrt(3.0) / 2.0;
  for (int row = 0;; ++row) {
    const double y = 0.00201 + row * row_height;
    if (y > scene.cell.length_y - 0.00201) break;
    const double shift = (row % 2) * 0.5 * spacing;
    for (double x = 0.0305 + shift; x < 0.080; x += spacing) disks.push_back(grain(x, y));
  }
  return packing_of(scene, disks);
}

// Runs n steps.
inline void run_steps(Engine& engine, int n) {
  for (int k = 0; k < n; ++k) engine.step();
}

inline BodyState body_state(const Engine& engine, int id) {
  Snapshot s;
  engine.snapshot(s, false);
  return s.bodies.at(id);
}

}  // namespace granbox::box2d_test
