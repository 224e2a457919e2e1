// Contact network: Z, rattlers, fabric and anisotropy on hand-built contact sets.
#include "measure/network.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lattices.h"

namespace granbox {
namespace {

NetworkStats whole(const Snapshot& s, const NetworkOptions& o = {}) {
  return network_stats(s, build_contact_graph(s, o), Region::cell());
}

TEST(Network, SquareLatticeHasZ4AndNoAnisotropy) {
  const NetworkStats n = whole(test::square_lattice(10, 0.002));
  EXPECT_EQ(n.particles, 100);
  EXPECT_DOUBLE_EQ(n.coordination, 4.0);
  EXPECT_EQ(n.non_rattlers, 100);
  EXPECT_EQ(n.rattlers, 0);
  EXPECT_DOUBLE_EQ(n.coordination_nr, 4.0);
  EXPECT_NEAR(n.r11, 0.5, 1e-12);
  EXPECT_NEAR(n.r22, 0.5, 1e-12);
  EXPECT_NEAR(n.anisotropy, 0.0, 1e-12);
}

TEST(Network, HexagonalLatticeHasZ6AndNoAnisotropy) {
  const NetworkStats n = whole(test::hexagonal_lattice(8, 6, 0.002));
  EXPECT_EQ(n.particles, 48);
  EXPECT_DOUBLE_EQ(n.coordination, 6.0);
  EXPECT_EQ(n.non_rattlers, 48);
  EXPECT_NEAR(n.r11 + n.r22, 1.0, 1e-12);
  EXPECT_NEAR(n.anisotropy, 0.0, 1e-12);
}

// Periodic square lattice with every horizontal bond and every other row of vertical
// bonds: each disk has 2 horizontal and 1 vertical contact, R = diag(2/3, 1/3), rho = 1/3.
// Rotating every normal by an angle leaves rho unchanged and fills R12.
Snapshot anisotropic_set(int n, double angle) {
  Snapshot s;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      s.bodies.push_back(test::disk(j * n + i, 0.01 * i, 0.01 * j, 0.004));
  const Vec2 ex(std::cos(angle), std::sin(angle)), ey(-std::sin(angle), std::cos(angle));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      s.contacts.push_back(test::contact(j * n + i, j * n + (i + 1) % n, ex));
      if (j % 2 == 0) s.contacts.push_back(test::contact(j * n + i, (j + 1) * n + i, ey));
    }
  return s;
}

TEST(Network, AnisotropicSetHasKnownRho) {
  const NetworkStats n = whole(anisotropic_set(6, 0.0));
  EXPECT_DOUBLE_EQ(n.coordination, 3.0);
  EXPECT_NEAR(n.r11, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(n.r22, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(n.r12, 0.0, 1e-12);
  EXPECT_NEAR(n.anisotropy, 1.0 / 3.0, 1e-12);

  const double a = 0.5;  // rad
  const NetworkStats r = whole(anisotropic_set(6, a));
  const double c = std::cos(a), sn = std::sin(a);
  EXPECT_NEAR(r.r11, (2 * c * c + sn * sn) / 3, 1e-12);
  EXPECT_NEAR(r.r12, (2 * c * sn - c * sn) / 3, 1e-12);
  EXPECT_NEAR(r.anisotropy, 1.0 / 3.0, 1e-12);
}

// Triangle 0-1-2 (a rigid core), a tail 2-3-4, a lone disk 5, and disk 6 wedged in a
// corner (two wall contacts).
Snapshot rattler_set() {
  Snapshot s;
  for (int k = 0; k < 7; ++k) s.bodies.push_back(test::disk(k, 0.1 + 0.01 * k, 0.1, 0.002));
  s.contacts = {test::contact(0, 1, {1, 0}),           test::contact(1, 2, {1, 0}),
                test::contact(2, 0, {-1, 0}),          test::contact(2, 3, {1, 0}),
                test::contact(3, 4, {1, 0}),           test::contact(6, wall_left, {-1, 0}),
                test::contact(6, wall_bottom, {0, -1})};
  return s;
}

TEST(Network, RattlerRemovalIteratesToAFixedPoint) {
  const Snapshot s = rattler_set();
  const ContactGraph g = build_contact_graph(s);
  // 4 has one contact; once it goes, 3 has one; 2 keeps two (0 and 1).
  const std::vector<char> expected = {1, 1, 1, 0, 0, 0, 1};
  EXPECT_EQ(g.non_rattler, expected);
  const NetworkStats n = network_stats(s, g, Region::cell());
  EXPECT_EQ(n.non_rattlers, 4);
  EXPECT_EQ(n.rattlers, 3);
  // Z counts every contact of every particle: (2+2+3+2+1+0+2)/7.
  EXPECT_DOUBLE_EQ(n.coordination, 12.0 / 7.0);
  // Backbone: 0,1,2 with 2 contacts each among themselves, 6 with two wall contacts.
  EXPECT_DOUBLE_EQ(n.coordination_nr, 2.0);
}

TEST(Network, WallContactsCanBeLeftOut) {
  NetworkOptions o;
  o.count_wall_contacts = false;
  const NetworkStats n = whole(rattler_set(), o);
  EXPECT_EQ(n.non_rattlers, 3);
  EXPECT_DOUBLE_EQ(n.coordination, 10.0 / 7.0);
}

TEST(Network, RegionCountsParticlesByCentre) {
  const Snapshot s = test::square_lattice(10, 0.002);  // centres 0.002 .. 0.038
  const ContactGraph g = build_contact_graph(s);
  // Square of side 0.0121 centred on (0.02, 0.02): centres 0.014..0.026 -> 4 x 4 disks,
  // with 0.01395 and 0.02605 as its edges.
  const NetworkStats n = network_stats(s, g, Region::square(Vec2(0.02, 0.02), 0.0121));
  EXPECT_EQ(n.particles, 16);
  EXPECT_DOUBLE_EQ(n.coordination, 4.0);  // contacts with outside particles count
  EXPECT_TRUE(Region::square(Vec2(0, 0), 2.0).contains(Vec2(1.0, -1.0)));  // edge is inside
}

TEST(Network, MovingRoiFollowsTheIntruders) {
  Snapshot s;
  s.intruder_count = 2;
  s.bodies = {test::disk(0, 0.1, 0.18, 0.008, BodyKind::intruder),
              test::disk(1, 0.12, 0.22, 0.008, BodyKind::intruder)};
  const Region r = moving_roi(s, 0.04, 0.016);
  EXPECT_NEAR(r.centre.x(), 0.11, 1e-15);
  EXPECT_NEAR(r.centre.y(), 0.20, 1e-15);
  EXPECT_NEAR(r.side, 0.04 + 0.048, 1e-15);
}

}  // namespace
}  // namespace granbox
