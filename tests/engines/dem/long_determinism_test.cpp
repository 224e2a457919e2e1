// Long (label "long"): the paper-sized 0.4 m cell with a fast intruder and many Verlet-list
// rebuilds gives bit-identical states for 1 and 2 threads, with and without periodic x.
#include <gtest/gtest.h>

#include <cstring>

#include "dem_test_util.h"

namespace granbox {
namespace {

struct Outcome {
  std::uint64_t hash = 0;
  std::int64_t rebuilds = 0;
};

Outcome run(int threads, bool periodic) {
  Scene scene = dem_test::free_scene(0.4, 0.4, 3.2e-6);
  scene.basal.gravity = 9.81;
  scene.cell.periodic_x = periodic;
  scene.driving = {DrivingMode::velocity, 0.5, 0.8, true};
  scene.run.threads = threads;
  const Packing packing = dem_test::lattice_packing(scene, 0.0047, 21, {Vec2(0.1, 0.2)});
  auto engine = make_dem_engine(scene, packing);
  for (int n = 0; n < 4000; ++n) engine->step();
  Snapshot s;
  engine->snapshot(s, false);
  Outcome o;
  std::uint64_t h = 1469598103934665603ull;
  for (const BodyState& b : s.bodies)
    for (double v : {b.position.x(), b.position.y(), b.velocity.x(), b.velocity.y(), b.omega}) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
  o.hash = h;
  o.rebuilds = dem_engine_info(*engine).list_rebuilds;
  return o;
}

TEST(LongDeterminism, PaperCellOneAndTwoThreads) {
  for (bool periodic : {false, true}) {
    const Outcome one = run(1, periodic), two = run(2, periodic);
    EXPECT_EQ(one.hash, two.hash) << "periodic " << periodic;
    EXPECT_GT(one.rebuilds, 5);
  }
}

}  // namespace
}  // namespace granbox
