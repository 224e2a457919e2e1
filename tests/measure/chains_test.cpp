// Force chains: the load-bearing split and the percolation of the load-bearing network.
#include "measure/chains.h"

#include <gtest/gtest.h>

#include "lattices.h"

namespace granbox {
namespace {

TEST(Chains, SplitAtTheMeanForceMagnitude) {
  Snapshot s;
  for (int k = 0; k < 6; ++k) s.bodies.push_back(test::disk(k, 0.01 * k, 0.0, 0.002));
  // |f| = 1, 5, 2, 10, 2: mean 4; above it: 5 and 10 (15 of 20 N).
  s.contacts = {test::contact(0, 1, {1, 0}, 1, 0), test::contact(1, 2, {1, 0}, 3, 4),
                test::contact(2, 3, {1, 0}, 2, 0), test::contact(3, 4, {1, 0}, 8, -6),
                test::contact(4, 5, {1, 0}, 2, 0)};
  const ChainStats c = chain_stats(s);
  EXPECT_EQ(c.contacts, 5);
  EXPECT_DOUBLE_EQ(c.mean_force, 4.0);
  EXPECT_EQ(c.load_bearing, 2);
  EXPECT_EQ(c.dissipative, 3);
  EXPECT_DOUBLE_EQ(c.load_bearing_force_fraction, 0.75);
  EXPECT_DOUBLE_EQ(c.dissipative_force_fraction, 0.25);
  const std::vector<char> expected = {0, 1, 0, 1, 0};
  EXPECT_EQ(load_bearing_flags(s.contacts), expected);
}

// Intruders 0 and 1, grains 2..7 in a row along x. Strong contacts 0-2-3-4-5 (and the
// second intruder through 1-3); the last link to the right wall is strong or weak. Many
// weak contacts elsewhere keep the mean low.
Snapshot chain(bool strong_to_wall) {
  Snapshot s;
  s.intruder_count = 2;
  s.bodies = {test::disk(0, 0.02, 0.1, 0.008, BodyKind::intruder),
              test::disk(1, 0.04, 0.13, 0.008, BodyKind::intruder)};
  for (int k = 2; k < 12; ++k) s.bodies.push_back(test::disk(k, 0.03 + 0.004 * k, 0.1, 0.002));
  const double strong = 10.0, weak = 0.1;
  s.contacts = {test::contact(0, 2, {1, 0}, strong),
                test::contact(2, 3, {1, 0}, strong),
                test::contact(3, 4, {1, 0}, strong),
                test::contact(4, 5, {1, 0}, strong),
                test::contact(1, 3, {0, -1}, strong),
                test::contact(5, wall_right, {1, 0}, strong_to_wall ? strong : weak)};
  for (int k = 6; k < 11; ++k) {
    s.contacts.push_back(test::contact(k, k + 1, {1, 0}, weak));
    s.contacts.push_back(test::contact(k, wall_bottom, {0, -1}, weak));
  }
  s.contacts.push_back(test::contact(0, wall_left, {-1, 0}, weak));
  return s;
}

TEST(Chains, PercolationReachesTheWallOnlyThroughLoadBearingContacts) {
  const ChainStats touching = chain_stats(chain(true));
  EXPECT_TRUE(touching.intruders_connected);
  EXPECT_FALSE(touching.intruder_to_wall[wall_index(wall_left)]);  // weak contact only
  EXPECT_TRUE(touching.intruder_to_wall[wall_index(wall_right)]);
  EXPECT_FALSE(touching.intruder_to_wall[wall_index(wall_bottom)]);
  EXPECT_FALSE(touching.intruder_to_wall[wall_index(wall_top)]);

  const ChainStats short_chain = chain_stats(chain(false));
  EXPECT_TRUE(short_chain.intruders_connected);
  EXPECT_FALSE(short_chain.intruder_to_wall[wall_index(wall_right)]);
}

TEST(Chains, IntrudersInSeparateClustersAreNotConnected) {
  Snapshot s = chain(true);
  s.contacts[4].normal_force = 0.1;  // break 1-3
  EXPECT_FALSE(chain_stats(s).intruders_connected);
}

TEST(Chains, UnionFindJoinsTransitively) {
  UnionFind u(5);
  u.unite(0, 1);
  u.unite(3, 4);
  u.unite(1, 4);
  EXPECT_EQ(u.find(0), u.find(3));
  EXPECT_NE(u.find(2), u.find(0));
}

}  // namespace
}  // namespace granbox
