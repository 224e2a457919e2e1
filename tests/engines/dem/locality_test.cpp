// The dem engine keeps its disks in locality order (engines/dem/dem_setup.h): the order is a
// permutation with the intruders first and the grains by cells; the outside sees body ids as in
// the packing; and the motion does not depend on the order the packing lists its grains in.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "dem_test_util.h"
#include "engines/dem/dem_settings.h"
#include "engines/dem/dem_setup.h"

namespace granbox {
namespace {

Scene locality_scene(int threads) {
  Scene scene = dem_test::free_scene(0.06, 0.04, 3.2e-6);  // no plate friction: smooth motion
  scene.driving = {DrivingMode::velocity, 0.3, 0.8, true};
  scene.run.threads = threads;
  dem_settings(scene.run).skin = 0.0002;  // rebuilds during the run
  return scene;
}

// The packing with its grains (not its intruders) in a random order; perm[new] = old index.
Packing shuffled(const Packing& p, std::vector<int>& perm) {
  perm.resize(p.disks.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937_64 rng(42);
  std::shuffle(perm.begin() + p.intruder_count, perm.end(), rng);
  Packing out = p;
  for (std::size_t k = 0; k < perm.size(); ++k) out.disks[k] = p.disks[perm[k]];
  return out;
}

TEST(Locality, OrderIsAPermutationWithIntrudersFirstAndGrainsByCells) {
  const Scene scene = locality_scene(1);
  std::vector<int> perm;
  const Packing p = shuffled(
      dem_test::lattice_packing(scene, 0.0046, 3, {Vec2(0.015, 0.02), Vec2(0.04, 0.02)}), perm);
  const std::vector<int> order = dem::locality_order(p);
  ASSERT_EQ(order.size(), p.disks.size());
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], static_cast<int>(k));
  EXPECT_EQ(order[0], 0);
  EXPECT_EQ(order[1], 1);
  // The cell is wider than tall: the slow index runs along x, by cells of one grain diameter.
  const double cell = 2 * 0.0025;
  for (std::size_t k = p.intruder_count + 1; k < order.size(); ++k) {
    const Vec2 a = p.disks[order[k - 1]].position, b = p.disks[order[k]].position;
    const auto key = [&](const Vec2& c) {
      return std::pair(std::floor(c.x() / cell), std::floor(c.y() / cell));
    };
    ASSERT_LE(key(a), key(b)) << "at " << k;
  }
}

TEST(Locality, SnapshotKeepsThePackingsBodyIds) {
  const Scene scene = locality_scene(1);
  std::vector<int> perm;
  const Packing p =
      shuffled(dem_test::lattice_packing(scene, 0.0046, 5, {Vec2(0.015, 0.02)}), perm);
  auto engine = make_dem_engine(scene, p);
  Snapshot s;
  engine->snapshot(s, true);
  ASSERT_EQ(s.bodies.size(), p.disks.size());
  for (std::size_t k = 0; k < p.disks.size(); ++k) {
    EXPECT_EQ(s.bodies[k].id, static_cast<int>(k));
    EXPECT_EQ(s.bodies[k].position, p.disks[k].position) << k;
    EXPECT_EQ(s.bodies[k].radius, p.disks[k].radius) << k;
    EXPECT_EQ(s.bodies[k].kind, p.disks[k].kind) << k;
  }
  ASSERT_FALSE(s.contacts.empty());
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    const ContactRecord& c = s.contacts[k];
    if (c.j >= 0) {
      EXPECT_LT(c.i, c.j);
      // The normal points from i to j.
      const Vec2 d = s.bodies[c.j].position - s.bodies[c.i].position;
      EXPECT_GT(d.dot(c.normal), 0.0);
    }
    if (k > 0) {
      const ContactRecord& b = s.contacts[k - 1];
      EXPECT_TRUE(b.i < c.i || (b.i == c.i && b.j < c.j)) << "contacts not in body-id order";
    }
  }
}

// Same grains listed in another order: the same motion, body by body, to rounding (the sums
// over a disk's contacts may run in another order). No plate friction, whose static/sliding
// switch would turn rounding into finite differences.
TEST(Locality, MotionDoesNotDependOnTheGrainOrderOfThePacking) {
  for (int threads : {1, 2}) {
    const Scene scene = locality_scene(threads);
    const Packing p = dem_test::lattice_packing(scene, 0.0046, 7, {Vec2(0.015, 0.02)});
    std::vector<int> perm;
    const Packing q = shuffled(p, perm);
    auto a = make_dem_engine(scene, p);
    auto b = make_dem_engine(scene, q);
    for (int n = 0; n < 1500; ++n) a->step(), b->step();
    EXPECT_GT(dem_engine_info(*a).list_rebuilds, 1);
    Snapshot sa, sb;
    a->snapshot(sa, true);
    b->snapshot(sb, true);
    double max_dx = 0, max_dv = 0, max_v = 0;
    for (std::size_t k = 0; k < q.disks.size(); ++k) {
      const BodyState& x = sb.bodies[k];
      const BodyState& y = sa.bodies[perm[k]];
      max_dx = std::max(max_dx, (x.position - y.position).norm());
      max_dv = std::max(max_dv, (x.velocity - y.velocity).norm());
      max_v = std::max(max_v, y.velocity.norm());
    }
    EXPECT_GT(max_v, 0.01) << "the intruder set grains moving";
    EXPECT_LT(max_dx, 1e-12) << threads << " threads";  // m
    EXPECT_LT(max_dv, 1e-9 * max_v) << threads << " threads";
    EXPECT_EQ(sa.contacts.size(), sb.contacts.size());
  }
}

}  // namespace
}  // namespace granbox
