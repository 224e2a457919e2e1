#include "app/runaway.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace granbox;

namespace {
Snapshot two_grains() {
  Snapshot s;
  s.step = 42;
  for (int k = 0; k < 2; ++k) {
    BodyState b;
    b.id = k;
    b.radius = 0.002;
    b.position = {0.1 + 0.004 * k, 0.2};
    s.bodies.push_back(b);
  }
  return s;
}
}  // namespace

TEST(Runaway, HealthyStatePasses) {
  Scene scene;
  EXPECT_FALSE(find_runaway(two_grains(), scene, runaway_limits(scene)).has_value());
}

TEST(Runaway, NanIsReportedWithBodyAndStep) {
  Scene scene;
  Snapshot s = two_grains();
  s.bodies[1].velocity.x() = std::numeric_limits<double>::quiet_NaN();
  const auto msg = find_runaway(s, scene, runaway_limits(scene));
  ASSERT_TRUE(msg.has_value());
  EXPECT_NE(msg->find("grain 1 at step 42"), std::string::npos) << *msg;
  EXPECT_NE(msg->find("time step"), std::string::npos) << *msg;
}

TEST(Runaway, SpeedAboveWaveSpeedIsReported) {
  Scene scene;
  const RunawayLimits limits = runaway_limits(scene);
  EXPECT_NEAR(limits.max_speed, std::sqrt(4.14e6 / 1280.0), 1e-9);
  Snapshot s = two_grains();
  s.bodies[0].velocity = {limits.max_speed * 1.01, 0.0};
  EXPECT_TRUE(find_runaway(s, scene, limits).has_value());
  s.bodies[0].velocity = {limits.max_speed * 0.99, 0.0};
  EXPECT_FALSE(find_runaway(s, scene, limits).has_value());
}

TEST(Runaway, LeavingTheCellIsReported) {
  Scene scene;
  Snapshot s = two_grains();
  s.bodies[0].position = {0.5, 0.2};  // cell is 0.4 m wide
  const auto msg = find_runaway(s, scene, runaway_limits(scene));
  ASSERT_TRUE(msg.has_value());
  EXPECT_NE(msg->find("left the cell"), std::string::npos);
  scene.cell.periodic_x = true;  // periodic along x: x is not bounded
  EXPECT_FALSE(find_runaway(s, scene, runaway_limits(scene)).has_value());
}

TEST(Runaway, DeepOverlapIsReported) {
  Scene scene;
  Snapshot s = two_grains();
  ContactRecord c;
  c.i = 0;
  c.j = 1;
  c.overlap = 0.09 * 0.002;
  s.contacts.push_back(c);
  EXPECT_FALSE(find_runaway(s, scene, runaway_limits(scene)).has_value());
  s.contacts[0].overlap = 0.11 * 0.002;
  EXPECT_TRUE(find_runaway(s, scene, runaway_limits(scene)).has_value());
}
