#pragma once
// A prepared initial configuration: where every disk starts. Produced by src/prep,
// consumed by the engines; saved to and loaded from a packing file.
#include <cstdint>
#include <vector>

#include "core/byte_codec.h"
#include "core/snapshot.h"
#include "core/vec2.h"

namespace granbox {

struct Disk {
  Vec2 position{0, 0};                    // centre, m
  double radius = 0.0;                    // m
  BodyKind kind = BodyKind::small_grain;  // small/large grain or intruder
};

struct Packing {
  double length_x = 0.0;    // cell size along x, m
  double length_y = 0.0;    // cell size along y, m
  bool periodic_x = false;  // periodic along x
  std::uint64_t seed = 0;   // seed it was generated with
  int intruder_count = 0;   // disks[0..intruder_count) are the intruders
  std::vector<Disk> disks;  // intruders first, then grains

  // Disk area / cell area, intruders included (as the paper counts).
  double packing_fraction() const;
};

// A fingerprint of everything a packing says (cell, periodicity, seed, every disk's kind,
// centre and radius, bit for bit): checkpoints record the packing they continue.
inline std::uint64_t packing_fingerprint(const Packing& p) {
  ByteWriter w;
  w.value(p.length_x), w.value(p.length_y), w.value(p.periodic_x), w.value(p.seed);
  w.value(p.intruder_count);
  for (const Disk& d : p.disks) {
    w.value(d.position.x()), w.value(d.position.y()), w.value(d.radius);
    w.value(static_cast<int>(d.kind));
  }
  return fnv1a64(w.take());
}

}  // namespace granbox
