// The drag formula (docs/physical-setup.md, "Driving") on synthetic forces.
#include "measure/drag.h"

#include <gtest/gtest.h>

#include <cmath>

namespace granbox {
namespace {

TEST(Drag, VelocityModeIsTheMediumForceAgainstTheMotion) {
  BodyState b;
  b.contact_force = Vec2(-3.0, 1.0);
  b.basal_force = Vec2(-0.5, 0.2);
  b.drive_force = Vec2(3.5, -1.2);  // the constraint force does not enter
  DrivingSpec d;
  d.mode = DrivingMode::velocity;
  EXPECT_DOUBLE_EQ(intruder_drag(b, d), 3.5);
}

TEST(Drag, ThrustModeUsesTheResultantMinusThrust) {
  BodyState b;
  b.contact_force = Vec2(-0.5, 0.3);
  b.basal_force = Vec2(-0.1, -0.1);
  b.drive_force = Vec2(0.8, 0.0);
  DrivingSpec d;
  d.mode = DrivingMode::thrust;
  d.thrust = 0.8;
  // F = contact + basal + thrust = (0.2, 0.2); F_D = sqrt((0.2 - 0.8)^2 + 0.2^2).
  EXPECT_NEAR(intruder_drag(b, d), std::sqrt(0.36 + 0.04), 1e-15);
}

}  // namespace
}  // namespace granbox
