// Basal friction: sliding decelerates at mu_d g and stops (no reversal), spin decays at the
// basal torque, static hold below mu_s m g, break-away above it.
#include <gtest/gtest.h>

#include "dem_test_util.h"

namespace granbox {
namespace {

Scene plate_scene() {
  Scene s = dem_test::free_scene(0.4, 0.4, 5e-6);
  s.basal.gravity = 9.81;
  return s;
}

TEST(BasalFriction, SlidingDiskDeceleratesAtMuDgAndStops) {
  Scene scene = plate_scene();
  const double v0 = 0.05, g = scene.basal.gravity, mu = scene.basal.grain.dynamic_coefficient;
  auto engine = make_dem_engine(scene, dem_test::packing_of(scene, {dem_test::grain(0.1, 0.2)}));
  set_dem_body_velocity(*engine, 0, Vec2(v0, 0), 0);
  const double stop_time = v0 / (mu * g);
  Snapshot s;
  bool checked_half = false;
  while (engine->time() < 1.5 * stop_time) {
    engine->step();
    engine->snapshot(s, false);
    const BodyState& b = s.bodies[0];
    ASSERT_GE(b.velocity.x(), 0.0) << "velocity reversed at t = " << s.time;
    EXPECT_EQ(b.velocity.y(), 0.0);
    if (!checked_half && s.time >= 0.5 * stop_time) {
      EXPECT_NEAR(b.velocity.x(), v0 - mu * g * s.time, 1e-3 * v0);
      EXPECT_NEAR(b.basal_force.x(), -mu * b.mass * g, 1e-9);
      checked_half = true;
    }
  }
  const BodyState& b = s.bodies[0];
  EXPECT_NEAR(b.velocity.x(), 0.0, 1e-15 * v0);
  const double distance = v0 * v0 / (2 * mu * g);
  EXPECT_NEAR(b.position.x() - 0.1, distance, 5e-3 * distance);
  // Once stopped it stays exactly where it is.
  const double x = b.position.x();
  for (int n = 0; n < 100; ++n) engine->step();
  engine->snapshot(s, false);
  EXPECT_EQ(s.bodies[0].position.x(), x);
}

TEST(BasalFriction, SpinDecaysAtBasalTorque) {
  Scene scene = plate_scene();
  const double w0 = 20.0, g = scene.basal.gravity, mu = scene.basal.grain.dynamic_coefficient;
  auto engine = make_dem_engine(scene, dem_test::packing_of(scene, {dem_test::grain(0.1, 0.2)}));
  set_dem_body_velocity(*engine, 0, Vec2(0, 0), w0);
  Snapshot s;
  engine->snapshot(s, false);
  const double r = s.bodies[0].radius;
  const double alpha = mu * s.bodies[0].mass * g * (2.0 / 3.0) * r / s.bodies[0].inertia;
  const double stop_time = w0 / alpha;
  while (engine->time() < 0.5 * stop_time) engine->step();
  engine->snapshot(s, false);
  EXPECT_NEAR(s.bodies[0].omega, w0 - alpha * s.time, 1e-3 * w0);
  EXPECT_EQ(s.bodies[0].velocity.norm(), 0.0);
  while (engine->time() < 1.2 * stop_time) {
    engine->step();
    engine->snapshot(s, false);
    ASSERT_GE(s.bodies[0].omega, -1e-12 * w0);  // no reversal beyond round-off
  }
  EXPECT_NEAR(s.bodies[0].omega, 0.0, 1e-12 * w0);
}

// A thrust-driven intruder (the only external in-plane force the scene offers).
std::unique_ptr<Engine> pushed_intruder(Scene& scene, double thrust_over_limit) {
  scene = plate_scene();
  scene.basal.intruder = {0.7, 0.4};
  const Packing packing = dem_test::packing_of(scene, {dem_test::intruder(0.1, 0.2)}, 1);
  const double mass = disk_mass(scene.intruders.material.density, 0.008, scene.intruders.height);
  scene.driving.thrust = thrust_over_limit * 0.7 * mass * scene.basal.gravity;
  return make_dem_engine(scene, packing);
}

TEST(BasalFriction, StaticHoldBelowMuSmg) {
  Scene scene;
  auto engine = pushed_intruder(scene, 0.9);
  for (int n = 0; n < 5000; ++n) engine->step();
  std::vector<BodyState> b;
  engine->intruders(b);
  EXPECT_EQ(b[0].position.x(), 0.1);
  EXPECT_EQ(b[0].velocity.x(), 0.0);
  EXPECT_DOUBLE_EQ(b[0].basal_force.x(), -scene.driving.thrust);
  EXPECT_DOUBLE_EQ(b[0].drive_force.x(), scene.driving.thrust);
}

TEST(BasalFriction, BreaksAwayAboveMuSmgThenSlidesAtMuD) {
  Scene scene;
  auto engine = pushed_intruder(scene, 1.1);
  std::vector<BodyState> b;
  engine->intruders(b);
  const double g = scene.basal.gravity, m = b[0].mass, vt = scene.basal.threshold_speed;
  const double static_acc = scene.driving.thrust / m - 0.7 * g;
  const double sliding_acc = scene.driving.thrust / m - 0.4 * g;
  const double t_break = vt / static_acc, t_end = 0.05;
  while (engine->time() < t_end) engine->step();
  engine->intruders(b);
  const double expected = vt + sliding_acc * (engine->time() - t_break);
  EXPECT_NEAR(b[0].velocity.x(), expected, 2e-3 * expected);
  EXPECT_NEAR(b[0].basal_force.x(), -0.4 * m * g, 1e-12);
}

TEST(BasalFriction, ImposedVelocityIntruderFeelsMuDmgAndDriveBalancesIt) {
  Scene scene = plate_scene();
  scene.driving = {DrivingMode::velocity, 2.7e-3, 0.8, true};
  const Packing packing = dem_test::packing_of(
      scene, {dem_test::intruder(0.4 - 0.012 + 1e-6, 0.2), dem_test::grain(0.4 - 0.002, 0.2)}, 1);
  auto engine = make_dem_engine(scene, packing);
  std::vector<BodyState> b;
  for (int n = 0; n < 2000; ++n) engine->step();
  engine->intruders(b);
  const double mu_d_n = scene.basal.intruder.dynamic_coefficient * b[0].mass * scene.basal.gravity;
  EXPECT_EQ(b[0].velocity.x(), 2.7e-3);
  EXPECT_EQ(b[0].velocity.y(), 0.0);
  EXPECT_EQ(b[0].omega, 0.0);
  EXPECT_DOUBLE_EQ(b[0].basal_force.x(), -mu_d_n);
  EXPECT_LT(b[0].contact_force.x(), 0.0);  // the grain ahead, held by the wall, resists
  EXPECT_DOUBLE_EQ(b[0].drive_force.x(), -(b[0].contact_force.x() + b[0].basal_force.x()));
  EXPECT_NEAR(b[0].position.x(), 0.4 - 0.012 + 1e-6 + 2.7e-3 * engine->time(), 1e-12);
}

}  // namespace
}  // namespace granbox
