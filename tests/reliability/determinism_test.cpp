// Determinism (Box2D-style): the final state of a fixed scene, hashed bit for bit, must match a
// golden value for each engine and thread count. A changed hash means the physics changed:
// if that was intended, regenerate with GRANBOX_REGENERATE_GOLDEN=1 and say why in the commit.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "engines/engine.h"
#include "prep/packing_prep.h"
#include "scene/scene_io.h"

using namespace granbox;

namespace {

std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n; ++k) h = (h ^ p[k]) * 1099511628211ULL;
  return h;
}

std::uint64_t hash_state(const Snapshot& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const BodyState& b : s.bodies)
    for (double v : {b.position.x(), b.position.y(), b.angle, b.velocity.x(), b.velocity.y(),
                     b.omega, b.contact_force.x(), b.contact_force.y()})
      h = fnv1a(h, &v, sizeof v);
  return h;
}

std::uint64_t run_and_hash(const std::string& engine, int threads, int steps) {
  Scene scene =
      read_scene_file(std::string(GRANBOX_SOURCE_DIR) + "/scenes/small.toml",
                      {"run.engine=\"" + engine + "\"", "run.threads=" + std::to_string(threads)});
  const Packing packing = prepare_packing(scene);
  auto e = make_engine(scene, packing);
  for (int k = 0; k < steps; ++k) e->step();
  Snapshot s;
  e->snapshot(s, false);
  return hash_state(s);
}

void expect_golden(const std::string& name, std::uint64_t got, std::uint64_t golden) {
  if (std::getenv("GRANBOX_REGENERATE_GOLDEN")) {
    std::printf("golden %s = 0x%016llxULL\n", name.c_str(), static_cast<unsigned long long>(got));
    return;
  }
  EXPECT_EQ(got, golden) << name << ": got 0x" << std::hex << got;
}

}  // namespace

// Golden hashes: x86-64, GCC 12, -ffp-contract=off, Release and sanitizer builds alike.
constexpr std::uint64_t kBox2dGolden = 0xe67ab36b707a9765ULL;
// dem: changed 2026-12-14 when the engine began keeping the disks in locality order (the sums
// over a disk's contacts run in another order; same physics, other rounding), and again
// 2026-12-21 when a disk the plate holds below its limit is set to rest exactly instead of to
// the rounded sum of its forces (basal_force.h; a rounding-level change).
constexpr std::uint64_t kDemGolden1 = 0xe0e1a0b50e764aedULL;
constexpr std::uint64_t kDemGolden2 = 0xe0e1a0b50e764aedULL;

TEST(Determinism, Box2dFinalStateMatchesGolden) {
  const std::uint64_t a = run_and_hash("box2d", 1, 500);
  EXPECT_EQ(a, run_and_hash("box2d", 1, 500)) << "two runs in one process differ";
  expect_golden("box2d", a, kBox2dGolden);
}

TEST(Determinism, DemFinalStateMatchesGoldenForOneAndTwoThreads) {
  const std::uint64_t one = run_and_hash("dem", 1, 20000);
  const std::uint64_t two = run_and_hash("dem", 2, 20000);
  EXPECT_EQ(one, run_and_hash("dem", 1, 20000)) << "two 1-thread runs differ";
  EXPECT_EQ(two, run_and_hash("dem", 2, 20000)) << "two 2-thread runs differ";
  expect_golden("dem 1 thread", one, kDemGolden1);
  expect_golden("dem 2 threads", two, kDemGolden2);
}
