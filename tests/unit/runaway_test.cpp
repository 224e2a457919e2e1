#include "run/runaway.h"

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
  // 12 % of a grain radius: what Hertz gives for a steel intruder meeting a grain at 2 m/s.
  c.overlap = 0.12 * 0.002;
  s.contacts.push_back(c);
  EXPECT_FALSE(find_runaway(s, scene, runaway_limits(scene)).has_value());
  s.contacts[0].overlap = 0.49 * 0.002;
  EXPECT_FALSE(find_runaway(s, scene, runaway_limits(scene)).has_value());
  s.contacts[0].overlap = 0.51 * 0.002;  // half a radius: no longer two disks
  const auto msg = find_runaway(s, scene, runaway_limits(scene));
  ASSERT_TRUE(msg.has_value());
  EXPECT_NE(msg->find("50% of the smaller radius"), std::string::npos) << *msg;
}

TEST(Runaway, KineticEnergyCountsTranslationAndRotation) {
  Snapshot s = two_grains();
  s.bodies[0].mass = 2.0;
  s.bodies[0].velocity = {3.0, 4.0};  // 0.5 * 2 * 25 = 25 J
  s.bodies[1].inertia = 0.5;
  s.bodies[1].omega = 2.0;  // 0.5 * 0.5 * 4 = 1 J
  EXPECT_DOUBLE_EQ(kinetic_energy(s), 26.0);
  ContactRecord c;
  c.normal_force = 3.0;
  c.overlap = 0.01;
  s.contacts.push_back(c);
  EXPECT_DOUBLE_EQ(elastic_energy_bound(s), 0.03);
}

TEST(Runaway, DrivePowerCountsOnlyEnergyGiven) {
  EnergyLedger ledger;
  BodyState pushed;
  pushed.drive_force = {0.8, 0.0};
  pushed.velocity = {2.0, 1.0};  // 1.6 W
  BodyState braking;
  braking.drive_force = {0.8, 0.0};
  braking.velocity = {-1.0, 0.0};  // the drive takes energy out: not counted as given
  ledger.add_drive_power({pushed, braking}, 0.5);
  EXPECT_DOUBLE_EQ(ledger.drive_work, 0.8);
  ledger.initial = 0.2;
  EXPECT_DOUBLE_EQ(ledger.supplied(), 1.0);
}

TEST(Runaway, EnergyCreatedFromNothingIsReported) {
  Scene scene;
  const RunawayLimits limits = runaway_limits(scene);
  // The floor is one large grain (5 mm, 3.2 mm, 1280 kg/m^3) at 1 m/s.
  EXPECT_NEAR(limits.energy_floor, 0.5 * 1280 * M_PI * 0.0025 * 0.0025 * 0.0032, 1e-12);
  Snapshot s = two_grains();
  s.bodies[0].mass = 1e-3;
  EnergyLedger ledger;
  ledger.initial = 1e-3;
  // Allowed: 2 x (1e-3 J + floor). 1.9e-3 J passes, 2.2e-3 J does not.
  s.bodies[0].velocity = {std::sqrt(2 * 1.9e-3 / 1e-3), 0.0};
  EXPECT_FALSE(find_runaway(s, scene, limits, &ledger).has_value());
  s.bodies[0].velocity = {std::sqrt(2 * 2.2e-3 / 1e-3), 0.0};
  const auto msg = find_runaway(s, scene, limits, &ledger);
  ASSERT_TRUE(msg.has_value());
  EXPECT_NE(msg->find("kinetic energy"), std::string::npos) << *msg;
  // The same state is sound once the driving has done the work.
  ledger.drive_work = 1e-3;
  EXPECT_FALSE(find_runaway(s, scene, limits, &ledger).has_value());
}
