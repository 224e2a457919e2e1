// Same scene + same packing = identical state, for 1 and 2 threads (the dem engine's results do
// not depend on the thread count at all: every pair writes its own slot and every body sums
// its slots in a fixed order).
#include <gtest/gtest.h>

#include <cstring>

#include "dem_test_util.h"
#include "engines/dem/dem_settings.h"

namespace granbox {
namespace {

std::uint64_t hash_state(const Snapshot& s) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  };
  for (const BodyState& b : s.bodies) {
    mix(b.position.x()), mix(b.position.y()), mix(b.velocity.x()), mix(b.velocity.y());
    mix(b.omega), mix(b.angle), mix(b.contact_force.x()), mix(b.contact_force.y());
  }
  return h;
}

std::uint64_t run_hash(int threads, bool periodic) {
  Scene scene = dem_test::free_scene(0.1, 0.1, 3.2e-6);
  scene.basal.gravity = 9.81;
  scene.cell.periodic_x = periodic;
  scene.driving = {DrivingMode::velocity, 0.2, 0.8, true};
  scene.run.threads = threads;
  dem_settings(scene.run).skin = 0.0002;  // several rebuilds in the run
  const Packing packing = dem_test::lattice_packing(scene, 0.0046, 9, {Vec2(0.025, 0.05)});
  auto engine = make_dem_engine(scene, packing);
  for (int n = 0; n < 600; ++n) engine->step();
  EXPECT_GT(dem_engine_info(*engine).list_rebuilds, 2);
  Snapshot s;
  engine->snapshot(s, false);
  return hash_state(s);
}

TEST(Determinism, SameAnswerForOneAndTwoThreads) {
  const std::uint64_t one = run_hash(1, false);
  EXPECT_EQ(one, run_hash(1, false));
  EXPECT_EQ(one, run_hash(2, false));
}

// More ranges than cores (3, 5): each thread's range still moves with the measured speeds.
TEST(Determinism, SameAnswerForMoreThreadsThanCores) {
  const std::uint64_t one = run_hash(1, false);
  EXPECT_EQ(one, run_hash(3, false));
  EXPECT_EQ(one, run_hash(5, false));
}

TEST(Determinism, SameAnswerForOneAndTwoThreadsPeriodic) {
  EXPECT_EQ(run_hash(1, true), run_hash(2, true));
}

}  // namespace
}  // namespace granbox

namespace granbox {
namespace {

TEST(Checkpoint, RestoredEngineContinuesBitForBit) {
  Scene scene = dem_test::free_scene(0.05, 0.05, 3.2e-6);
  scene.basal.gravity = 9.81;
  scene.driving = {DrivingMode::velocity, 0.2, 0.8, true};
  dem_settings(scene.run).skin = 0.0002;
  const Packing packing = dem_test::lattice_packing(scene, 0.0046, 4, {Vec2(0.012, 0.025)});
  auto engine = make_dem_engine(scene, packing);
  ASSERT_TRUE(engine->supports_checkpoints());
  for (int n = 0; n < 300; ++n) engine->step();
  const std::string state = engine->save_state();
  for (int n = 0; n < 300; ++n) engine->step();
  Snapshot a, b;
  engine->snapshot(a, false);
  auto restored = make_dem_engine(scene, packing);
  restored->restore_state(state);
  EXPECT_EQ(restored->steps(), 300);
  for (int n = 0; n < 300; ++n) restored->step();
  restored->snapshot(b, false);
  EXPECT_EQ(hash_state(a), hash_state(b));
  EXPECT_EQ(a.time, b.time);
  EXPECT_THROW(restored->restore_state("garbage"), std::runtime_error);
}

}  // namespace
}  // namespace granbox
